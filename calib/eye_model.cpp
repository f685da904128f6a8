#include "calib/eye_model.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "calib/field_reader.h"
#include "engine/core/format.h"

namespace spatial::calib {

std::pair<Vec3, Vec3> eye_points(const EyeModel& m, const Pose& head) {
  const Vec3 mid = head.position + head.orientation * m.midpoint_in_head;
  const Vec3 axis = head.orientation * m.axis_in_head;
  return {mid - 0.5 * m.ipd * axis, mid + 0.5 * m.ipd * axis};
}

namespace {
Result<Vec3> mark_in_head(std::span<const EyeMarkSample> samples, const char* which) {
  if (samples.size() < 3)
    return make_error(std::string("eye points: ") + std::to_string(samples.size()) + " readings of the " + which +
                      " mark, at least 3 needed");
  std::vector<Vec3> local;
  Vec3 mean(0.0);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const EyeMarkSample& s = samples[k];
    const double values[] = {s.head.position.x, s.head.position.y, s.head.position.z,
                             s.pen_tip.x,       s.pen_tip.y,       s.pen_tip.z};
    for (double v : values)
      if (!limits::kLengthMm.contains(v))
        return make_error(std::string("eye points: reading ") + std::to_string(k) + " of the " + which +
                          " mark has coordinate " + format_number(v) + "; expected a finite number in " +
                          describe_range(limits::kLengthMm, "mm"));
    if (!(std::abs(glm::length(s.head.orientation) - 1.0) <= 1e-3))
      return make_error(std::string("eye points: reading ") + std::to_string(k) + " of the " + which +
                        " mark has a head orientation that is not a unit quaternion");
    local.push_back(glm::inverse(s.head.orientation) * (s.pen_tip - s.head.position));
    mean += local.back();
  }
  mean /= static_cast<double>(local.size());
  double worst = 0.0;
  for (const Vec3& p : local) worst = std::max(worst, glm::length(p - mean));
  if (worst > 3.0)
    return make_error(std::string("eye points: the ") + which + " mark's readings scatter by " +
                      format_number(std::round(worst * 10) / 10) +
                      " mm (the pen or the glasses moved); repeat the step");
  return mean;
}
}  // namespace

Result<EyeModel> fit_eye_model(std::span<const EyeMarkSample> left, std::span<const EyeMarkSample> right,
                               const EyeFitOptions& o) {
  if (!(o.ipd >= 40.0 && o.ipd <= 85.0))
    return make_error("eye points: interpupillary distance " + format_number(o.ipd) + " mm is outside 40..85 mm");
  if (!(o.eye_relief >= 0.0 && o.eye_relief <= 40.0))
    return make_error("eye points: eye relief " + format_number(o.eye_relief) + " mm is outside 0..40 mm");
  auto l = mark_in_head(left, "left");
  if (!l) return l.error();
  auto r = mark_in_head(right, "right");
  if (!r) return r.error();
  const double apart = glm::length(*r - *l);
  if (apart < 40.0 || apart > 90.0)
    return make_error("eye points: the marks are " + format_number(std::round(apart * 10) / 10) +
                      " mm apart (expected 40..90 mm): were the left and right marks swapped or missed?");
  EyeModel m;
  m.ipd = std::round(o.ipd * 2.0) / 2.0;
  m.axis_in_head = (*r - *l) / apart;
  const Vec3 across = o.forward_in_head - glm::dot(o.forward_in_head, m.axis_in_head) * m.axis_in_head;
  if (!(glm::length(across) > 0.1 * glm::length(o.forward_in_head)))
    return make_error("eye points: the glasses' forward axis is (nearly) along the line between the marks");
  const Vec3 forward = glm::normalize(across);
  m.midpoint_in_head = 0.5 * (*l + *r) - o.eye_relief * forward;
  return m;
}

nlohmann::json to_json(const EyeModel& m) {
  return {{"ipd_mm", m.ipd},
          {"midpoint_in_head_mm", {m.midpoint_in_head.x, m.midpoint_in_head.y, m.midpoint_in_head.z}},
          {"axis_in_head", {m.axis_in_head.x, m.axis_in_head.y, m.axis_in_head.z}}};
}

Result<EyeModel> eye_model_from_json(const nlohmann::json& j) {
  try {
    const FieldReader f(j, "");
    EyeModel m;
    m.ipd = f.number("ipd_mm", limits::kIpdMm, "mm");
    m.midpoint_in_head = f.vec3("midpoint_in_head_mm", limits::kEyeMidpointMm, "mm");
    const Vec3 axis = f.vec3("axis_in_head", {-limits::kAxisLength.hi, limits::kAxisLength.hi}, "");
    if (!limits::kAxisLength.contains(glm::length(axis)))
      f.fail("axis_in_head", "has length " + format_number(glm::length(axis)) + "; expected a unit vector (" +
                                 describe_range(limits::kAxisLength, "") + ")");
    m.axis_in_head = glm::normalize(axis);
    return m;
  } catch (const FieldError& e) {
    return make_error(std::string("eye model: ") + e.what());
  }
}

}  // namespace spatial::calib
