#pragma once
// pen_cursor: where the pen's tip is, drawn as a dot in the current pencil's
// colour with a ring around it (and, at the wall, hidden under the real pen
// only by the glasses' parallax). At the desktop it is the only depth cue of
// the mouse pen: the ring grows as the pen plane comes toward the viewer.
// Hidden while the pen is not tracked and while the eraser shows its own.
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::pen_cursor {

struct PenCursor {
  static constexpr std::string_view kTypeName = "pen_cursor.Cursor";
  glm::vec3 position_mm{0.0f};  // screen frame
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  float dot_mm = 3.0f;
  bool visible = false;
};

struct PenCursorSystem {
  static constexpr std::string_view kName = "pen_cursor.place";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace>;
  using Writes = frame::TypeList<PenCursor>;
  void run(frame::Context<PenCursorSystem>& ctx);

 private:
  bool made_ = false;
};

void install_pen_cursor(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::pen_cursor
