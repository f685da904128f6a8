#pragma once
// Command switching by where the designer clicks, after the paper (section
// 3.3): a pen click near the dominant-side shoulder toggles Rough Sketch and
// Clean Up; a click of the non-dominant hand near its own shoulder toggles the
// Sketch tool and the Eraser; in Clean Up, a click on empty space starts a
// curve (points by click, finished by a double-click) and a click on an
// object selects it. "Near the shoulder" is a sphere around a shoulder point
// estimated from the head, limited to at most `max_forward_mm` in front of
// the eyes (toward the screen) so that ordinary drawing never switches.
// Handedness is a user setting.
#include <functional>

#include "engine/input/tracker_frame.h"

namespace spatial::game {

enum class Mode { RoughSketch, CleanUp };
enum class RoughTool { Sketch, Eraser };
enum class Handedness { Right, Left };

enum class SwitchAction {
  None,
  ToggledMode,
  ToggledTool,
  StartedCurve,
  AddedCurvePoint,
  FinishedCurve,  // the double-click
  Selected,
  Draw,  // a Rough Sketch click away from the shoulders: the active tool works
};
const char* action_name(SwitchAction a);

struct SwitcherOptions {
  Handedness handedness = Handedness::Right;
  // The shoulder relative to the midpoint of the eyes, in the head's frame as
  // seen at the wall (screen frame: X toward the viewer, Y right, Z up): down
  // and to the side.
  double shoulder_down_mm = 230.0;
  double shoulder_side_mm = 190.0;
  double shoulder_back_mm = 60.0;     // shoulders sit a little behind the eyes
  double shoulder_radius_mm = 170.0;  // "near"
  double max_forward_mm = 100.0;      // at most 10 cm in front of the eyes
  double double_click_s = 0.4;
  double double_click_mm = 15.0;
};

class CommandSwitcher {
 public:
  explicit CommandSwitcher(SwitcherOptions options = {}) : options_(options) {}

  Mode mode() const { return mode_; }
  // Follows a mode chosen elsewhere (the menu); a curve in progress is dropped.
  void set_mode(Mode mode) {
    if (mode != mode_) curve_points_ = 0;
    mode_ = mode;
  }
  RoughTool tool() const { return tool_; }
  void set_handedness(Handedness h) { options_.handedness = h; }
  bool drawing_curve() const { return curve_points_ > 0; }

  // A pen (dominant hand) click at `pen` (screen frame) at time t, with the
  // current eye points; `hits_object` says whether the click lands on an
  // object (Clean Up picking).
  SwitchAction pen_click(const glm::dvec3& pen, double t, const input::EyePoints& eyes,
                         const std::function<bool(const glm::dvec3&)>& hits_object);
  // A click of the non-dominant hand's sensor.
  SwitchAction aux_click(const glm::dvec3& aux, const input::EyePoints& eyes);

  // The shoulder points the switcher uses (for the HUD and tests).
  glm::dvec3 shoulder(const input::EyePoints& eyes, bool dominant) const;
  bool near_shoulder(const glm::dvec3& p, const input::EyePoints& eyes, bool dominant) const;

 private:
  SwitcherOptions options_;
  Mode mode_ = Mode::RoughSketch;
  RoughTool tool_ = RoughTool::Sketch;
  int curve_points_ = 0;
  double last_click_t_ = -1e300;
  glm::dvec3 last_click_{0.0};
};

}  // namespace spatial::game
