#include "calib/mixed_correction.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "calib/paper_correction.h"

namespace spatial::calib {

Vec3 MixedCorrection::apply(const Vec3& x) const {
  const double m = mixing_weight(glm::length(x), s_, t_);
  if (m == 1.0) return eye_->apply(x);
  if (m == 0.0) return pen_->apply(x);
  return m * eye_->apply(x) + (1.0 - m) * pen_->apply(x);
}

Mat3 MixedCorrection::jacobian(const Vec3& x) const {
  const double r = glm::length(x);
  const double m = mixing_weight(r, s_, t_);
  if (m == 1.0) return eye_->jacobian(x);
  if (m == 0.0) return pen_->jacobian(x);
  const double dm_dr = -0.5 * std::sin(std::numbers::pi * (r - s_) / t_) * std::numbers::pi / t_;
  return m * eye_->jacobian(x) + (1.0 - m) * pen_->jacobian(x) +
         glm::outerProduct(eye_->apply(x) - pen_->apply(x), dm_dr * x / r);
}

nlohmann::json MixedCorrection::to_json() const {
  return {{"method", "mixed"}, {"s", s_}, {"t", t_}, {"eye", eye_->to_json()}, {"pen", pen_->to_json()}};
}

}  // namespace spatial::calib
