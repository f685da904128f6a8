#include "engine/input/desktop_pen.h"

#include <algorithm>

#include "engine/input/pen_state.h"

namespace spatial::input {

void DesktopPen::update(const DesktopInput& in, double t, RawTrackerFrame& out) {
  depth_ = std::clamp(depth_ + in.wheel_notches * options_.wheel_step_mm, options_.min_depth_mm, options_.max_depth_mm);
  const double u = std::clamp(in.cursor_x / std::max(in.window_width, 1), 0.0, 1.0);
  const double v = std::clamp(in.cursor_y / std::max(in.window_height, 1), 0.0, 1.0);
  // The window shows the screen: Y to the right, Z up (pixel y grows downward). The pen is
  // where the line from the head through that screen point meets the pen plane, so it is
  // drawn right under the mouse cursor.
  const glm::dvec3 on_screen(0.0, (u - 0.5) * options_.screen_width_mm, (0.5 - v) * options_.screen_height_mm);
  const glm::dvec3& head = options_.head_mm;
  const double along = head.x > depth_ ? (head.x - depth_) / head.x : 0.0;
  const glm::dvec3 pen = head + (on_screen - head) * along;
  out.readings.clear();
  out.screen_frame = true;
  out.pointer = true;
  out.time_s = t;
  // The pen points into the screen (-X): its local +Z axis turned onto -X.
  const glm::dquat into_screen = glm::angleAxis(-glm::half_pi<double>(), glm::dvec3(0, 1, 0)) *
                                 glm::angleAxis(glm::radians(in.nib_roll_deg), glm::dvec3(0, 0, 1));
  out.readings.push_back({Sensor::Pen, t, pen, into_screen, true});
  out.readings.push_back({Sensor::Head, t, options_.head_mm, glm::dquat(1, 0, 0, 0), true});
  out.pen_buttons =
      (in.primary ? kPenPrimary : 0u) | (in.secondary ? kPenSecondary : 0u) | (in.aux_primary ? kAuxPrimary : 0u);
}

EyePoints DesktopPen::eye_points() const {
  EyePoints e;
  e.left_mm = options_.head_mm - glm::dvec3(0.0, 0.5 * options_.ipd_mm, 0.0);
  e.right_mm = options_.head_mm + glm::dvec3(0.0, 0.5 * options_.ipd_mm, 0.0);
  e.tracked = true;
  return e;
}

}  // namespace spatial::input
