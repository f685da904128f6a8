#pragma once
// Registration: everything the application needs to turn raw tracker
// readings into screen-frame poses and stereo eye points (the paper's flow,
// figure 5): A (the tracker correction, magnetic -> optical), B (optical ->
// screen), the eye model, and C (the perceptual depth correction).
//
// Thread-safe for concurrent reads; built once at start-up.
#include <memory>
#include <string>

#include "calib/correction.h"
#include "calib/depth_correction.h"
#include "calib/eye_model.h"
#include "engine/core/result.h"

namespace spatial::calib {

struct StereoEyes {
  Vec3 left{0.0}, right{0.0};  // screen frame, C applied
  double screen_offset = 0.0;  // projection plane offset along X (C)
};

class Registration {
 public:
  // Identity everywhere: the tracker already reports screen-frame millimetres
  // (the desktop fallback), default eye model, no depth correction.
  Registration();
  Registration(std::shared_ptr<const PositionCorrection> correction, const Mat4& optical_to_screen, EyeModel eyes,
               DepthCorrection depth);

  // Files written by spatial-calib (fit, screen, eyes, depth); an empty path
  // keeps that part's identity. Every number is checked against
  // calib/calibration_limits.h; an error names the file, the field and the
  // value, and nothing of a refused calibration is used.
  static Result<Registration> load(const std::string& calibration, const std::string& screen, const std::string& eyes,
                                   const std::string& depth);

  Pose to_screen(const Pose& tracker) const;
  StereoEyes eye_points(const Pose& head_tracker) const;

 private:
  std::shared_ptr<const PositionCorrection> correction_;  // null: identity
  Mat4 optical_to_screen_{1.0};
  Quat screen_rotation_{1.0, 0.0, 0.0, 0.0};
  EyeModel eyes_;
  DepthCorrection depth_;
};

}  // namespace spatial::calib
