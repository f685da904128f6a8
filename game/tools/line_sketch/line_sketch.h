#pragma once
// line_sketch: Rough Sketch's Line Sketch. Dragging the pen (primary button)
// draws a 3D line: the samples are collected while the button is held and
// shown live as a B-spline fitted incrementally (geom::StrokeFitter), so fast
// strokes with sparse samples are smooth at once; on release a `stroke.draw`
// command (one undo step) records the samples and the document fits the
// final curve. With mirror on, the twin mirrored about the workbench's mirror
// plane is drawn by a second `stroke.draw` in the same undo step. With
// snapping on, samples near a guide snap onto it.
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

// The stroke being drawn (one entity, while the button is held).
struct LiveStroke {
  static constexpr std::string_view kTypeName = "line_sketch.LiveStroke";
  std::vector<glm::vec3> shown_mm;  // the fitted curve, tessellated for display
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  float width_mm = 2.0f;
};

struct LineSketchSystem {
  static constexpr std::string_view kName = "line_sketch.draw";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace, document::Guide>;
  using Writes = frame::TypeList<LiveStroke, Outbox>;
  void run(frame::Context<LineSketchSystem>& ctx);

 private:
  struct Sample {
    double t;
    glm::dvec3 p;
    glm::dquat q;
  };
  void finish(frame::Context<LineSketchSystem>& ctx, const workbench::Workbench& bench);
  bool drawing_ = false;
  bool entity_made_ = false;
  std::vector<Sample> samples_;
  geom::StrokeFitter fitter_;
  std::uint64_t strokes_ = 0;
};

void install_line_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::line_sketch
