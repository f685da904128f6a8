#include "game/gesture/drag_gesture_system.h"

namespace spatial::game {

void DragGestureSystem::run(frame::Context<DragGestureSystem>& ctx) {
  const input::PenState& pen = ctx.resource<const input::PenState>();
  DragGesture& drag = ctx.resource<DragGesture>();
  const bool down = pen.tracked && pen.pressed(input::kPenPrimary);
  if (down && !drag.dragging) {
    drag.dragging = true;
    drag.started_s = pen.sample_time_s;
    drag.decision = Gesture::Undecided;
    drag.fallback.clear();
    classifier_.reset();
  }
  if (drag.dragging && down && pen.sample_time_s != last_sample_t_) {
    drag.decision = classifier_.add(pen.sample_time_s, pen.raw_position_mm);
    last_sample_t_ = pen.sample_time_s;
  }
  if (drag.dragging && !down) {
    drag.dragging = false;
    drag.decision = classifier_.finish();
    drag.fallback = classifier_.fallback();
    drag.history.push_back({drag.started_s, last_sample_t_, drag.decision, classifier_.decided_after_s()});
  }
}

void install_drag_gesture(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  if (!resources.has<DragGesture>()) resources.emplace<DragGesture>();
  if (!resources.has<input::PenState>()) resources.emplace<input::PenState>();
  graph.add(DragGestureSystem{});
}

}  // namespace spatial::game
