#pragma once
// A second, independently made day (issue 16's figures on data made
// differently from day_document.h): a studio session whose shapes and habits
// the day's generator does not have, so a figure tuned on one is checked on
// the other. Written without looking at the day's pen model:
//   - strokes from a momentum random walk (Ornstein-Uhlenbeck velocity, 90 Hz
//     with dropped samples), of 8..1,200 samples (log-uniform: many dabs, some
//     very long sweeps), the pen's orientation a random walk too;
//   - ribbons (ribbon.draw) with their widths from the pen's speed;
//   - half the session with mirror drawing on (every new object gets a linked
//     twin about the car's centre plane), and object.mirror of older ones;
//   - large surfaces: lofts through 6..12 sections of 8..14 points each;
//   - long drags (3-6 s at 60 Hz) of surface control points and passage points;
//   - object.move and object.copy of groups of 1..20 objects, guides (boxes,
//     polylines), layer visibility toggles, many undo / redo runs and branches.
// Everything goes through Editor::execute; a refusal aborts naming the command.
// The same seed makes the same document.
#include <cstdint>

#include "game/document/editor.h"

namespace spatial::bench {

struct StudioOptions {
  std::uint64_t seed = 1717;
  int objects = 2000;  // roughly: strokes, ribbons, twins, copies, surfaces and their curves
};

struct StudioCounts {
  std::size_t strokes = 0, ribbons = 0, curves = 0, surfaces = 0, guides = 0, twins = 0;
  std::size_t samples = 0, history_nodes = 0, largest_surface_points = 0;
};

void make_studio_document(document::Editor& editor, const StudioOptions& options = {});
StudioCounts count_studio(const document::Document& doc, const document::History& history);

}  // namespace spatial::bench
