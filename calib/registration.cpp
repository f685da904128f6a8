#include "calib/registration.h"

#include <nlohmann/json.hpp>

#include "calib/calibration_file.h"
#include "calib/screen_registration.h"

namespace spatial::calib {

Registration::Registration() = default;

Registration::Registration(std::shared_ptr<const PositionCorrection> correction, const Mat4& optical_to_screen,
                           EyeModel eyes, DepthCorrection depth)
    : correction_(std::move(correction)),
      optical_to_screen_(optical_to_screen),
      screen_rotation_(glm::quat_cast(Mat3(optical_to_screen))),
      eyes_(eyes),
      depth_(depth) {}

Result<Registration> Registration::load(const std::string& calibration, const std::string& screen,
                                        const std::string& eyes, const std::string& depth) {
  std::shared_ptr<const PositionCorrection> correction;
  if (!calibration.empty()) {
    auto file = read_calibration(calibration);
    if (!file) return file.error();
    auto c = correction_from_json(file->correction);
    if (!c) return make_error("'" + calibration + "': " + c.error().message);
    correction = std::move(*c);
  }
  Mat4 b(1.0);
  if (!screen.empty()) {
    auto j = read_json_file(screen);
    if (!j) return j.error();
    auto s = screen_from_json(*j);
    if (!s) return make_error("'" + screen + "': " + s.error().message);
    b = s->optical_to_screen;
  }
  EyeModel model;
  if (!eyes.empty()) {
    auto j = read_json_file(eyes);
    if (!j) return j.error();
    auto m = eye_model_from_json(*j);
    if (!m) return make_error("'" + eyes + "': " + m.error().message);
    model = *m;
  }
  DepthCorrection c;
  if (!depth.empty()) {
    auto j = read_json_file(depth);
    if (!j) return j.error();
    auto d = depth_from_json(*j);
    if (!d) return make_error("'" + depth + "': " + d.error().message);
    c = *d;
  }
  return Registration(std::move(correction), b, model, c);
}

Pose Registration::to_screen(const Pose& tracker) const {
  const Pose optical = correction_ ? correction_->correct(tracker) : tracker;
  return {Vec3(optical_to_screen_ * glm::dvec4(optical.position, 1.0)),
          glm::normalize(screen_rotation_ * optical.orientation)};
}

StereoEyes Registration::eye_points(const Pose& head_tracker) const {
  const auto [l, r] = calib::eye_points(eyes_, to_screen(head_tracker));
  return {l + depth_.left_offset, r + depth_.right_offset, depth_.screen_offset};
}

}  // namespace spatial::calib
