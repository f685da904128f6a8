#pragma once
// select: Clean Up's Select Object. A click on an object (told by
// command_switch through workbench::PenClick) selects it; dragging on without
// releasing does what the drag gesture says (game::DragGestureSystem): a plain
// drag moves the object by the pen's displacement (`object.move`), a loop at
// the start copies it to where the button is released (`object.copy`), a
// shake deletes it (`object.delete`). Each is one undo step. A click on
// empty space (the start of a new curve) clears the selection. The selected
// object is marked by a highlight at the click point.
#include <glm/vec3.hpp>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/gesture/drag_gesture_system.h"
#include "game/workbench/click.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::select {

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "select.Outbox";
};

struct Selection {
  static constexpr std::string_view kTypeName = "select.Selection";
  document::ObjectId object = 0;
  glm::dvec3 grabbed_at_mm{0.0};  // where it was clicked
  bool dragging = false;
  game::Gesture last_gesture = game::Gesture::Undecided;  // of the last finished drag
};

// The highlight (one tool entity).
struct SelectionMarker {
  static constexpr std::string_view kTypeName = "select.Marker";
  glm::vec3 at_mm{0.0f};
  bool visible = false;
};

struct SelectSystem {
  static constexpr std::string_view kName = "select.drag";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<workbench::PenClick, workbench::Workbench, input::PenState, game::DragGesture>;
  using Writes = frame::TypeList<Selection, SelectionMarker, Outbox>;
  void run(frame::Context<SelectSystem>& ctx);

 private:
  bool marker_made_ = false;
  double min_move_mm_ = 1.0;  // a click without a drag does not move
};

void install_select(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::select
