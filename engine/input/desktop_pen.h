#pragma once
// The desktop fallback, when no wall and no tracker are at hand: the mouse
// moves the pen on a plane in front of the screen (the wheel moves the plane
// in depth), keys stand in for the pen buttons and the switching clicks, and
// a fixed head gives default eye points (interpupillary distance 63 mm). The
// pen sits where the line from the head through the cursor's point on the
// screen meets the plane, so it is drawn under the cursor at any depth.
// Readings come out in the screen frame (RawTrackerFrame::screen_frame).
#include <cstdint>

#include "engine/input/nav_device.h"
#include "engine/input/tracker_frame.h"

namespace spatial::input {

struct DesktopPenOptions {
  double screen_width_mm = 2000.0, screen_height_mm = 1500.0;  // the virtual screen the window shows
  double plane_depth_mm = 250.0;                               // the pen plane's distance in front of the screen (X)
  double wheel_step_mm = 10.0;                                 // one wheel notch
  double min_depth_mm = 0.0, max_depth_mm = 900.0;
  glm::dvec3 head_mm{900.0, 0.0, 100.0};  // where the fixed head is
  double ipd_mm = 63.0;
};

struct DesktopInput {
  double cursor_x = 0.0, cursor_y = 0.0;  // window pixels, origin top-left
  int window_width = 1, window_height = 1;
  double wheel_notches = 0.0;                                    // since the last frame
  bool primary = false, secondary = false, aux_primary = false;  // left button / space, right button, shift+left
  double nib_roll_deg = 0.0;  // the pen turned about its own axis (the ribbon's across direction)
  // Keys standing in for the 3D mouse (added to a real one's axes, clamped to [-1, 1]).
  NavState nav{};
  // How long before this poll the button state above came about (the
  // window's PointerState::button_age_s): a transition that waited in the
  // queue behind a slow frame is stamped when it happened, not when it came,
  // so a double-click keeps its timing. 0: now.
  double event_age_s = 0.0;
};

class DesktopPen {
 public:
  explicit DesktopPen(DesktopPenOptions options = {}) : options_(options), depth_(options.plane_depth_mm) {}
  // Fills the frame with a pen and a head reading for this input.
  void update(const DesktopInput& input, double time_s, RawTrackerFrame& out);
  double depth_mm() const { return depth_; }
  // The default eye points of the fixed head.
  EyePoints eye_points() const;

 private:
  DesktopPenOptions options_;
  double depth_;
};

}  // namespace spatial::input
