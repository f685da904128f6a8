#include "game/registration/registration_system.h"

#include <cmath>

namespace spatial::game {

namespace {
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::dquat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
}  // namespace

void RegistrationSystem::run(frame::Context<RegistrationSystem>& ctx) {
  const input::RawTrackerFrame& raw = ctx.resource<const input::RawTrackerFrame>();
  // Readings already in the screen frame (desktop, screen-frame traces) skip A and B.
  static const calib::Registration identity;
  const calib::Registration& reg =
      raw.screen_frame ? identity : *ctx.resource<const RegistrationSettings>().registration;
  input::PenState& pen = ctx.resource<input::PenState>();
  input::EyePoints& eyes = ctx.resource<input::EyePoints>();
  RegistrationReport& report = ctx.resource<RegistrationReport>();
  pen.buttons = raw.pen_buttons;
  for (const input::SensorReading& r : raw.readings) {
    if (r.sensor == input::Sensor::Pen) {
      pen.tracked = r.tracked;
      if (r.tracked) {
        const calib::Pose p = reg.to_screen({r.position_mm, r.orientation});
        // Checked before and after the filters: a NaN would also poison the filters' state.
        if (finite(p.position) && finite(p.orientation)) {
          // A pointer (the desktop mouse) is exact to the pixel and has no jitter to
          // smooth: filtering it would only put the pen behind the cursor after a
          // quick move (a click there would land short of where it was aimed).
          const glm::dvec3 position = raw.pointer ? p.position : pen_position_.filter(p.position, r.time_s);
          const glm::dquat orientation = raw.pointer ? p.orientation : pen_rotation_.filter(p.orientation, r.time_s);
          if (finite(position) && finite(orientation)) {
            pen.raw_position_mm = p.position;
            pen.position_mm = position;
            pen.orientation = orientation;
            pen.sample_time_s = r.time_s;
            continue;
          }
        }
        ++report.non_finite;
        pen.tracked = false;
      }
      // Untracked: keep the last good pose; tools see tracked = false.
      pen_position_.reset();
      pen_rotation_.reset();
    } else if (r.sensor == input::Sensor::Aux) {
      pen.aux_tracked = r.tracked;
      if (!r.tracked) continue;
      const glm::dvec3 p = reg.to_screen({r.position_mm, r.orientation}).position;
      if (finite(p)) {
        pen.aux_position_mm = p;
      } else {
        ++report.non_finite;
        pen.aux_tracked = false;
      }
    } else if (r.sensor == input::Sensor::Head) {
      eyes.tracked = r.tracked;
      if (r.tracked) {
        const calib::StereoEyes e = reg.eye_points({r.position_mm, r.orientation});
        if (finite(e.left) && finite(e.right) && std::isfinite(e.screen_offset)) {
          const glm::dvec3 left = left_eye_.filter(e.left, r.time_s), right = right_eye_.filter(e.right, r.time_s);
          if (finite(left) && finite(right)) {
            eyes.left_mm = left;
            eyes.right_mm = right;
            eyes.screen_offset_mm = e.screen_offset;
            continue;
          }
        }
        ++report.non_finite;
        eyes.tracked = false;
      }
      left_eye_.reset();
      right_eye_.reset();
    }
  }
}

void install_registration(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  if (!resources.has<RegistrationSettings>()) resources.emplace<RegistrationSettings>();
  if (!resources.has<input::RawTrackerFrame>()) resources.emplace<input::RawTrackerFrame>();
  if (!resources.has<input::PenState>()) resources.emplace<input::PenState>();
  if (!resources.has<input::EyePoints>()) resources.emplace<input::EyePoints>();
  if (!resources.has<RegistrationReport>()) resources.emplace<RegistrationReport>();
  graph.add(RegistrationSystem{});
}

}  // namespace spatial::game
