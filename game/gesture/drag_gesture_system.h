#pragma once
// DragGestureSystem (phase Interaction): watches the pen's primary button and
// classifies each drag with a GestureClassifier, publishing the running
// decision in the DragGesture resource for the Clean Up tools (they decide
// what a drag on a selected object does). A lost pen ends the drag.
#include <string>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/gesture/gesture_classifier.h"

namespace spatial::game {

struct DragGesture {
  static constexpr std::string_view kTypeName = "game.DragGesture";
  bool dragging = false;
  double started_s = 0.0;
  Gesture decision = Gesture::Undecided;  // during the drag; the final one after release
  // After release, when the final decision is Move but the drag came close to
  // a copy loop or a delete shake: what the designer is told ("loop not
  // closed: moved", "shake too small: moved", ...; GestureClassifier::fallback,
  // docs/GESTURES.md); empty otherwise, and cleared at the next press.
  std::string fallback;
  struct Finished {
    double started_s, ended_s;
    Gesture gesture;
    double decided_after_s;
  };
  std::vector<Finished> history;  // every finished drag (the replay command prints them)
};

struct DragGestureSystem {
  static constexpr std::string_view kName = "gesture.drag";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState>;
  using Writes = frame::TypeList<DragGesture>;

  void run(frame::Context<DragGestureSystem>& ctx);

 private:
  GestureClassifier classifier_;
  double last_sample_t_ = -1.0;
};

void install_drag_gesture(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::game
