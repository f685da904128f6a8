#pragma once
// RegistrationSystem (phase Registration): raw tracker readings in, the
// screen-frame pen and the stereo eye points out, with the calibration
// loaded at start-up (calib::Registration: A, then B; eye points with C).
// The pen and the eye points are then smoothed by 1€ filters in the screen
// frame (pen: min cutoff 1 Hz, beta 0.05 per mm/s, so it is still at rest and
// lags < 5 mm at 0.5 m/s; eyes: min cutoff 0.5 Hz, against stereo shimmer).
// Filters restart after tracking is lost. A pose that is not finite after
// the registration (a correction evaluated far outside its fitted volume, a
// degenerate file) or after the filter is never passed on as tracked: that
// sensor is reported untracked for the frame and counted in
// RegistrationReport.
#include <cstdint>
#include <memory>
#include <string_view>

#include "calib/registration.h"
#include "engine/frame/frame_graph.h"
#include "engine/input/one_euro_filter.h"
#include "engine/input/pen_state.h"
#include "engine/input/tracker_frame.h"

namespace spatial::game {

// The loaded calibration; a resource.
struct RegistrationSettings {
  static constexpr std::string_view kTypeName = "game.RegistrationSettings";
  std::shared_ptr<const calib::Registration> registration = std::make_shared<calib::Registration>();
};

// What the registration refused; a resource.
struct RegistrationReport {
  static constexpr std::string_view kTypeName = "game.RegistrationReport";
  std::uint64_t non_finite = 0;  // readings whose registered pose was not finite
};

struct RegistrationSystem {
  static constexpr std::string_view kName = "registration";
  static constexpr frame::Phase kPhase = frame::Phase::Registration;
  using Reads = frame::TypeList<input::RawTrackerFrame, RegistrationSettings>;
  using Writes = frame::TypeList<input::PenState, input::EyePoints, RegistrationReport>;

  void run(frame::Context<RegistrationSystem>& ctx);

 private:
  input::OneEuroFilter3 pen_position_{{120.0, 1.0, 0.05, 1.0}};
  input::OneEuroRotation pen_rotation_{{120.0, 1.0, 0.3, 1.0}};
  input::OneEuroFilter3 left_eye_{{120.0, 0.5, 0.02, 1.0}}, right_eye_{{120.0, 0.5, 0.02, 1.0}};
};

// Adds the system and the resources it needs (identity calibration unless
// RegistrationSettings is already there).
void install_registration(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::game
