#include "engine/input/sample_guard.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace spatial::input {

const char* verdict_name(SampleVerdict v) {
  switch (v) {
    case SampleVerdict::Accepted:
      return "accepted";
    case SampleVerdict::NonFinite:
      return "non-finite value";
    case SampleVerdict::OutOfRange:
      return "position outside the tracking volume";
    case SampleVerdict::BadQuaternion:
      return "quaternion not unit length";
    case SampleVerdict::Jump:
      return "jump faster than a hand";
    case SampleVerdict::Reacquired:
      return "re-acquired";
  }
  return "?";
}

SampleVerdict SampleGuard::check(double t, const glm::dvec3& p, const glm::dquat& q, bool speed_limited) {
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(p[c])) return SampleVerdict::NonFinite;
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(t))
    return SampleVerdict::NonFinite;
  for (int c = 0; c < 3; ++c)
    if (std::abs(p[c]) > options_.max_abs_position_mm) return SampleVerdict::OutOfRange;
  if (std::abs(glm::length(q) - 1.0) > options_.quaternion_tolerance) return SampleVerdict::BadQuaternion;
  auto accept = [&](SampleVerdict v) {
    has_last_ = true, last_t_ = t, last_ = p, candidates_ = 0;
    return v;
  };
  if (!has_last_ || t - last_t_ > options_.dropout_timeout_s)
    return accept(has_last_ ? SampleVerdict::Reacquired : SampleVerdict::Accepted);
  const double dt = std::max(t - last_t_, 1e-4);
  if (!speed_limited || glm::length(p - last_) <= options_.max_speed_mm_s * dt) return accept(SampleVerdict::Accepted);
  // A jump: maybe this sample is wrong, maybe the last accepted one was.
  if (candidates_ > 0 && glm::length(p - cand_) <= options_.max_speed_mm_s * std::max(t - cand_t_, 1e-4)) {
    ++candidates_;
  } else {
    candidates_ = 1;
  }
  cand_ = p, cand_t_ = t;
  if (candidates_ >= options_.reacquire_after) return accept(SampleVerdict::Reacquired);
  return SampleVerdict::Jump;
}

}  // namespace spatial::input
