#pragma once
// Eye points from the head sensor (the glasses' tracker).
//
// Start-up procedure (docs/CALIBRATION.md): the user wears the glasses and
// touches the pen tip to the mark printed on the front of the left lens,
// holding still for a moment while both sensors are read, then does the same
// on the right lens. In the head sensor's frame the two marks give the eye
// axis and the midpoint; the eye centres sit `eye_relief` mm behind the marks
// along the sensor's backward axis (the mounting's forward axis is known from
// the glasses' construction; +X by default), spread symmetrically by the
// user's interpupillary distance, which is given to 0.5 mm.
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <utility>

#include "calib/types.h"
#include "engine/core/result.h"

namespace spatial::calib {

struct EyeModel {
  double ipd = 63.0;                 // mm
  Vec3 midpoint_in_head{0.0};        // between the eye centres, head-sensor frame
  Vec3 axis_in_head{0.0, 1.0, 0.0};  // unit, from the left eye to the right eye
};

// Left and right eye points for a head pose (in the pose's frame).
std::pair<Vec3, Vec3> eye_points(const EyeModel& model, const Pose& head);

struct EyeMarkSample {
  Pose head;     // head sensor pose (corrected, same frame as pen_tip)
  Vec3 pen_tip;  // the pen tip on the mark
};

struct EyeFitOptions {
  double ipd = 63.0;         // the user's, to 0.5 mm
  double eye_relief = 12.0;  // mm from the lens mark back to the eye's centre of rotation
  Vec3 forward_in_head{1.0, 0.0, 0.0};
};

// Needs >= 3 samples per mark; refuses marks whose readings scatter by more
// than 3 mm (the head or the pen moved) or that lie implausibly apart.
Result<EyeModel> fit_eye_model(std::span<const EyeMarkSample> left, std::span<const EyeMarkSample> right,
                               const EyeFitOptions& options = {});

nlohmann::json to_json(const EyeModel& m);
Result<EyeModel> eye_model_from_json(const nlohmann::json& j);

}  // namespace spatial::calib
