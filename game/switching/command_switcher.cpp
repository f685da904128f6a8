#include "game/switching/command_switcher.h"

#include <glm/geometric.hpp>

namespace spatial::game {

const char* action_name(SwitchAction a) {
  switch (a) {
    case SwitchAction::None:
      return "none";
    case SwitchAction::ToggledMode:
      return "toggled mode";
    case SwitchAction::ToggledTool:
      return "toggled tool";
    case SwitchAction::StartedCurve:
      return "started curve";
    case SwitchAction::AddedCurvePoint:
      return "added curve point";
    case SwitchAction::FinishedCurve:
      return "finished curve";
    case SwitchAction::Selected:
      return "selected";
    case SwitchAction::Draw:
      return "draw";
  }
  return "?";
}

glm::dvec3 CommandSwitcher::shoulder(const input::EyePoints& eyes, bool dominant) const {
  const glm::dvec3 mid = 0.5 * (eyes.left_mm + eyes.right_mm);
  glm::dvec3 right = eyes.right_mm - eyes.left_mm;
  right = glm::length(right) > 0.0 ? glm::normalize(right) : glm::dvec3(0, 1, 0);
  const bool right_side = (options_.handedness == Handedness::Right) == dominant;
  const glm::dvec3 up(0, 0, 1),
      back = glm::normalize(glm::cross(right, up));  // toward the viewer's back (+X when facing the screen)
  return mid - options_.shoulder_down_mm * up + (right_side ? 1.0 : -1.0) * options_.shoulder_side_mm * right +
         options_.shoulder_back_mm * back;
}

bool CommandSwitcher::near_shoulder(const glm::dvec3& p, const input::EyePoints& eyes, bool dominant) const {
  if (!eyes.tracked) return false;
  const glm::dvec3 mid = 0.5 * (eyes.left_mm + eyes.right_mm);
  // In front of the eyes = toward the screen = smaller X.
  if (mid.x - p.x > options_.max_forward_mm) return false;
  return glm::length(p - shoulder(eyes, dominant)) <= options_.shoulder_radius_mm;
}

SwitchAction CommandSwitcher::pen_click(const glm::dvec3& pen, double t, const input::EyePoints& eyes,
                                        const std::function<bool(const glm::dvec3&)>& hits_object) {
  if (near_shoulder(pen, eyes, true)) {
    mode_ = mode_ == Mode::RoughSketch ? Mode::CleanUp : Mode::RoughSketch;
    curve_points_ = 0;
    return SwitchAction::ToggledMode;
  }
  if (mode_ == Mode::RoughSketch) return SwitchAction::Draw;
  const bool double_click =
      t - last_click_t_ <= options_.double_click_s && glm::length(pen - last_click_) <= options_.double_click_mm;
  last_click_t_ = t;
  last_click_ = pen;
  if (curve_points_ > 0) {
    if (double_click) {
      curve_points_ = 0;
      last_click_t_ = -1e300;  // a triple click is not a new double-click
      return SwitchAction::FinishedCurve;
    }
    ++curve_points_;
    return SwitchAction::AddedCurvePoint;
  }
  if (hits_object && hits_object(pen)) return SwitchAction::Selected;
  curve_points_ = 1;
  return SwitchAction::StartedCurve;
}

SwitchAction CommandSwitcher::aux_click(const glm::dvec3& aux, const input::EyePoints& eyes) {
  if (!near_shoulder(aux, eyes, false)) return SwitchAction::None;
  tool_ = tool_ == RoughTool::Sketch ? RoughTool::Eraser : RoughTool::Sketch;
  return SwitchAction::ToggledTool;
}

}  // namespace spatial::game
