#pragma once
// line_sketch: Rough Sketch's Line Sketch. Dragging the pen (primary button)
// draws a 3D line: the samples are collected while the button is held and
// shown live as a B-spline fitted incrementally (geom::StrokeFitter), so fast
// strokes with sparse samples are smooth at once; on release a `stroke.draw`
// command (one undo step) records the samples and the document fits the
// final curve. With mirror on, the twin mirrored about the workbench's mirror
// plane is drawn by a second `stroke.draw` in the same undo step. With
// snapping on, samples near a guide snap onto it.
//
// A frame's work does not grow with the stroke (a designer may hold the pen
// for minutes): the fitter refits only its last few knot spans, and the
// preview re-tessellates only the spans whose control points are not frozen
// yet (LiveStroke::shown_mm, at most the fitter's window). The spans that are
// final are tessellated once and handed, kPartPoints points at a time, to
// LiveStrokePart entities whose drawables are made once and never touched
// again, so neither the preview, nor render.prepare, nor the upload redoes
// what was drawn before.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/geom/fit.h"
#include "engine/input/pen_state.h"
#include "game/document/document.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::line_sketch {

// The commands this tool queued this frame (drained by workbench::Session::apply).
struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "line_sketch.Outbox";
};

// The stroke being drawn (one entity, while the button is held): what is
// still changing (the spans the fitter may still move, after the final points
// not yet handed to a part), in the screen frame.
struct LiveStroke {
  static constexpr std::string_view kTypeName = "line_sketch.LiveStroke";
  std::vector<glm::vec3> shown_mm;
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  float width_mm = 2.0f;
  std::size_t spans_tessellated = 0;  // knot spans tessellated this frame (bounded by the fitter's window)
};

// A finished piece of the stroke being drawn: final when made. Each part's
// first point is the previous part's last, so the pieces join up.
struct LiveStrokePart {
  static constexpr std::string_view kTypeName = "line_sketch.LiveStrokePart";
  std::vector<glm::vec3> points_mm;
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  float width_mm = 2.0f;
  bool shown = false;  // its drawable was made (the frame after it appeared): the preview leaves it alone
};

// Final points are handed to a LiveStrokePart once there are this many.
inline constexpr std::size_t kPartPoints = 256;

struct LineSketchSystem {
  static constexpr std::string_view kName = "line_sketch.draw";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace, workbench::LayerState, document::Guide>;
  using Writes = frame::TypeList<LiveStroke, LiveStrokePart, Outbox>;
  void run(frame::Context<LineSketchSystem>& ctx);

 private:
  struct Sample {
    double t;
    glm::dvec3 p;
    glm::dquat q;
  };
  void finish(frame::Context<LineSketchSystem>& ctx, const workbench::Workbench& bench);
  // Moves the spans the fitter froze since the last frame into final_, and
  // final_ into parts once it is long enough; returns the points still changing.
  std::vector<glm::vec3> update_preview(frame::Context<LineSketchSystem>& ctx, std::size_t& spans_tessellated);
  bool drawing_ = false;
  bool refused_press_ = false;  // this press began on a hidden or locked layer: ignored until released
  std::vector<Sample> samples_;
  geom::StrokeFitter fitter_;
  std::size_t final_spans_ = 0;   // knot spans whose points are in final_ or in parts
  std::vector<glm::vec3> final_;  // final points not yet in a part
  std::vector<glm::vec3> tail_;   // the last frame's changing points
  glm::vec4 colour_{0.0f};
  float width_mm_ = 0.0f;
  bool parts_unshown_ = false;  // a part was made last frame
  std::uint64_t strokes_ = 0;
};

// Knot span k (from 0) of a B-spline as a curve of its own: the same points
// on that span, for tessellating it alone (geom::tessellate works per span).
geom::NurbsCurve span_curve(const geom::NurbsCurve& curve, int k);
// The number of knot spans of a clamped B-spline without repeated interior knots.
int span_count(const geom::NurbsCurve& curve);

void install_line_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::line_sketch
