#pragma once
// RegistrationSystem (phase Registration): raw tracker readings in, the
// screen-frame pen and the stereo eye points out, with the calibration
// loaded at start-up (calib::Registration: A, then B; eye points with C).
#include <memory>
#include <string_view>

#include "calib/registration.h"
#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "engine/input/tracker_frame.h"

namespace spatial::game {

// The loaded calibration; a resource.
struct RegistrationSettings {
  static constexpr std::string_view kTypeName = "game.RegistrationSettings";
  std::shared_ptr<const calib::Registration> registration = std::make_shared<calib::Registration>();
};

struct RegistrationSystem {
  static constexpr std::string_view kName = "registration";
  static constexpr frame::Phase kPhase = frame::Phase::Registration;
  using Reads = frame::TypeList<input::RawTrackerFrame, RegistrationSettings>;
  using Writes = frame::TypeList<input::PenState, input::EyePoints>;

  void run(frame::Context<RegistrationSystem>& ctx);
};

// Adds the system and the resources it needs (identity calibration unless
// RegistrationSettings is already there).
void install_registration(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::game
