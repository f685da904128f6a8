#pragma once
// A designer's day, as a document with its whole undo history (issue 16): the
// baseline a document store is measured on. Everything is made through
// Editor::execute with the registered commands, as the tools would post them:
//   - layer.create (a few layers), layer.set_active now and then;
//   - stroke.draw: smooth 3D pen paths of varied length and shape (Bézier
//     sweeps with a slow wobble and a hand's tremor, a minimum-jerk speed
//     profile), the pen's orientation turning slowly, t at 120 Hz with a
//     little jitter, the pen's colour and width changed now and then;
//   - curve.create (section lines, 5-9 passage points) and, from them,
//     surface.create_ruled / surface.create_loft / surface.create_extrude;
//   - drags: curve.move_point (passage points) and surface.move_point
//     (control points), each `drag_frames` executes with one merge key
//     ("point-drag-N", as the select tool posts them);
//   - recolours (object.set_style), erasures (stroke.erase_part of an end or
//     the middle, object.delete of whole strokes);
//   - undos followed by redo, and undos followed by new work (branches).
// The edits are spread over the day at random; the day ends when the
// document holds exactly `strokes` strokes and `surfaces` surfaces. The same
// options (seed included) always make the same document and history.
//
// A command that refuses the generator's input is a bug in the generator:
// it aborts (SPATIAL_ASSERT) naming the command and the refusal.
#include <cstddef>
#include <cstdint>

#include "game/document/editor.h"

namespace spatial::bench {

struct DayOptions {
  std::uint64_t seed = 16;
  int strokes = 2000;            // strokes in the finished document
  int samples_per_stroke = 200;  // pen samples of each drawn stroke (>= 8)
  int surfaces = 50;             // surfaces in the finished document, each from 1-4 new curves
  int extra_curves = 40;         // Clean Up curves that no surface is made from
  int layers = 4;                // sketch layers, plus one for the surfaces
  int curve_drags = 40;          // passage-point drags (curve.move_point)
  int surface_drags = 20;        // control-point drags (surface.move_point)
  int drag_frames = 30;          // executes per drag, one merge key
  int recolours = 120;           // object.set_style on 1-6 recent objects
  int erasures = 80;             // stroke.erase_part (an end or the middle) or object.delete
  int undo_redos = 20;           // undo 1-3 steps, then redo them
  int branches = 12;             // undo 1-6 steps, then draw on: a new alternative
};

// Builds the day on `editor` (normally an empty document; the history grows from
// wherever it is).
void make_day_document(document::Editor& editor, const DayOptions& options = {});

// stroke.draw's parameters for one of the day's strokes ({"samples": ...},
// `samples` pen samples from t0 at 120 Hz): the same seed, the same stroke.
nlohmann::json make_day_stroke(std::uint64_t seed, int samples = 200, double t0 = 0.0);

// What a document and its history hold, to check a generated day.
struct DayCounts {
  std::size_t layers = 0, strokes = 0, curves = 0, surfaces = 0, objects = 0;
  std::size_t samples = 0;          // pen samples over all strokes
  std::size_t history_nodes = 0;    // History::size()
  std::size_t branch_tips = 0;      // History::branch_tips().size(): alternatives
  std::size_t merged_nodes = 0;     // nodes with a merge key (one per drag)
  std::uint64_t document_hash = 0;  // Document::hash()
};
DayCounts count_day(const document::Document& doc, const document::History& history);

}  // namespace spatial::bench
