#include "game/registration/registration_system.h"

namespace spatial::game {

void RegistrationSystem::run(frame::Context<RegistrationSystem>& ctx) {
  const input::RawTrackerFrame& raw = ctx.resource<const input::RawTrackerFrame>();
  // Readings already in the screen frame (desktop, screen-frame traces) skip A and B.
  static const calib::Registration identity;
  const calib::Registration& reg =
      raw.screen_frame ? identity : *ctx.resource<const RegistrationSettings>().registration;
  input::PenState& pen = ctx.resource<input::PenState>();
  input::EyePoints& eyes = ctx.resource<input::EyePoints>();
  pen.buttons = raw.pen_buttons;
  for (const input::SensorReading& r : raw.readings) {
    if (r.sensor == input::Sensor::Pen) {
      pen.tracked = r.tracked;
      if (!r.tracked) {  // keep the last good pose; tools see tracked = false
        pen_position_.reset();
        pen_rotation_.reset();
        continue;
      }
      const calib::Pose p = reg.to_screen({r.position_mm, r.orientation});
      pen.raw_position_mm = p.position;
      pen.position_mm = pen_position_.filter(p.position, r.time_s);
      pen.orientation = pen_rotation_.filter(p.orientation, r.time_s);
      pen.sample_time_s = r.time_s;
    } else if (r.sensor == input::Sensor::Aux) {
      pen.aux_tracked = r.tracked;
      if (r.tracked) pen.aux_position_mm = reg.to_screen({r.position_mm, r.orientation}).position;
    } else if (r.sensor == input::Sensor::Head) {
      eyes.tracked = r.tracked;
      if (!r.tracked) {
        left_eye_.reset();
        right_eye_.reset();
        continue;
      }
      const calib::StereoEyes e = reg.eye_points({r.position_mm, r.orientation});
      eyes.left_mm = left_eye_.filter(e.left, r.time_s);
      eyes.right_mm = right_eye_.filter(e.right, r.time_s);
      eyes.screen_offset_mm = e.screen_offset;
    }
  }
}

void install_registration(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  if (!resources.has<RegistrationSettings>()) resources.emplace<RegistrationSettings>();
  if (!resources.has<input::RawTrackerFrame>()) resources.emplace<input::RawTrackerFrame>();
  if (!resources.has<input::PenState>()) resources.emplace<input::PenState>();
  if (!resources.has<input::EyePoints>()) resources.emplace<input::EyePoints>();
  graph.add(RegistrationSystem{});
}

}  // namespace spatial::game
