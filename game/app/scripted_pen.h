#pragma once
// ScriptedPenSystem: a deterministic pen for the headless smoke run. It moves
// the pen on a 150 mm circle 200 mm in front of the screen, one turn every 2 s,
// pressing the primary button for the first 1.5 s of each turn. A stand-in for
// the tracker input systems, used where no trace file is given.
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"

namespace spatial::game {

struct ScriptedPenSystem {
  static constexpr std::string_view kName = "app.scripted_pen";
  static constexpr frame::Phase kPhase = frame::Phase::Input;
  using Reads = frame::TypeList<>;
  using Writes = frame::TypeList<input::PenState>;

  void run(frame::Context<ScriptedPenSystem>& ctx);
};

}  // namespace spatial::game
