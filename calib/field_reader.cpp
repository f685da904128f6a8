#include "calib/field_reader.h"

#include <Eigen/Dense>
#include <cmath>

#include "engine/core/format.h"

namespace spatial::calib {

std::string describe_value(const nlohmann::json& v) {
  if (v.is_number()) return format_number(v.get<double>());
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string describe_range(limits::Range range, const char* unit) {
  std::string s = format_number(range.lo) + ".." + format_number(range.hi);
  if (unit && *unit) s += std::string(" ") + unit;
  return s;
}

double checked_number(const nlohmann::json& v, const std::string& field, limits::Range range, const char* unit) {
  // NaN and inf never come from parsed text (nlohmann refuses them), but a
  // value about to be written may hold them: they would be written as null.
  if (!v.is_number() || !std::isfinite(v.get<double>()) || !range.contains(v.get<double>()))
    throw FieldError("field '" + field + "' is " + describe_value(v) + "; expected " +
                     (v.is_number() ? "" : "a number in ") + describe_range(range, unit));
  return v.get<double>();
}

namespace {
Eigen::Vector3d singular_values(const Mat3& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e(r, c) = m[c][r];
  return Eigen::JacobiSVD<Eigen::Matrix3d>(e).singularValues();  // descending
}

void check_last_row(const Mat4& m, const std::string& field) {
  const double want[4] = {0.0, 0.0, 0.0, 1.0};
  for (int c = 0; c < 4; ++c)
    if (!(std::abs(m[c][3] - want[c]) <= limits::kAffineLastRowTolerance))
      throw FieldError("field '" + field + "' has last row " + format_number(m[0][3]) + " " + format_number(m[1][3]) +
                       " " + format_number(m[2][3]) + " " + format_number(m[3][3]) + "; expected 0 0 0 1 (affine)");
}

void check_translation(const Mat4& m, const std::string& field) {
  for (int r = 0; r < 3; ++r)
    if (!limits::kLengthMm.contains(m[3][r]))
      throw FieldError("field '" + field + "' translates by " + format_number(m[3][r]) + " (row " + std::to_string(r) +
                       ", column 3); expected " + describe_range(limits::kLengthMm, "mm"));
}
}  // namespace

void check_linear_gain(const Mat3& linear, const std::string& field) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(linear[c][r])) throw FieldError("field '" + field + "' is not finite");
  const Eigen::Vector3d sv = singular_values(linear);
  if (!limits::kLinearGain.contains(sv(0)) || !limits::kLinearGain.contains(sv(2)))
    throw FieldError("field '" + field + "' has singular values " + format_number(sv(0)) + ", " + format_number(sv(1)) +
                     ", " + format_number(sv(2)) + " (its 3x3 part); expected " +
                     describe_range(limits::kLinearGain, "") +
                     (sv(2) < limits::kLinearGain.lo ? ": it is singular or nearly so" : ": it scales implausibly"));
}

void check_affine(const Mat4& m, const std::string& field) {
  check_last_row(m, field);
  check_translation(m, field);
  check_linear_gain(Mat3(m), field);
}

void check_rigid(const Mat4& m, const std::string& field) {
  check_last_row(m, field);
  check_translation(m, field);
  const Mat3 r(m);
  const Mat3 rtr = glm::transpose(r) * r;
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(rtr[c][k] - (c == k ? 1.0 : 0.0)));
  if (!(worst <= limits::kRotationTolerance))
    throw FieldError("field '" + field + "' is not rigid: its 3x3 part is " + format_number(worst) +
                     " from orthonormal (expected <= " + format_number(limits::kRotationTolerance) + ")");
  if (!(glm::determinant(r) > 0.0))
    throw FieldError("field '" + field + "' has determinant " + format_number(glm::determinant(r)) +
                     " (its 3x3 part); expected a rotation (+1), not a reflection");
}

FieldReader::FieldReader(const nlohmann::json& j, std::string path) : j_(&j), path_(std::move(path)) {
  if (!j.is_object())
    throw FieldError(path_.empty() ? "the file is " + describe_value(j) + ", not a JSON object"
                                   : "field '" + path_ + "' is " + describe_value(j) + "; expected an object");
}

void FieldReader::fail(const std::string& key, const std::string& problem) const {
  throw FieldError("field '" + field(key) + "' " + problem);
}

const nlohmann::json& FieldReader::get(const char* key) const {
  const auto it = j_->find(key);
  if (it == j_->end()) fail(key, "is missing");
  return *it;
}

FieldReader FieldReader::object(const char* key) const { return FieldReader(get(key), field(key)); }

std::string FieldReader::string(const char* key) const {
  const nlohmann::json& v = get(key);
  if (!v.is_string()) fail(key, "is " + describe_value(v) + "; expected a string");
  return v.get<std::string>();
}

double FieldReader::number(const char* key, limits::Range range, const char* unit) const {
  return checked_number(get(key), field(key), range, unit);
}

double FieldReader::number_or(const char* key, double fallback, limits::Range range, const char* unit) const {
  return has(key) ? number(key, range, unit) : fallback;
}

int FieldReader::integer(const char* key, limits::Range range) const {
  const nlohmann::json& v = get(key);
  const double d = checked_number(v, field(key), range, "");
  if (d != std::floor(d)) fail(key, "is " + describe_value(v) + "; expected a whole number");
  return static_cast<int>(d);
}

namespace {
Vec3 vec3_at(const nlohmann::json& v, const std::string& field, limits::Range range, const char* unit) {
  if (!v.is_array() || v.size() != 3)
    throw FieldError("field '" + field + "' is " + describe_value(v) + "; expected [x, y, z]");
  Vec3 out;
  for (int c = 0; c < 3; ++c)
    out[c] = checked_number(v[static_cast<std::size_t>(c)], field + "[" + std::to_string(c) + "]", range, unit);
  return out;
}
}  // namespace

Vec3 FieldReader::vec3(const char* key, limits::Range range, const char* unit) const {
  return vec3_at(get(key), field(key), range, unit);
}

std::vector<Vec3> FieldReader::vec3s(const char* key, limits::Range range, const char* unit, std::size_t min_count,
                                     std::size_t max_count) const {
  const nlohmann::json& v = get(key);
  if (!v.is_array()) fail(key, "is " + describe_value(v) + "; expected an array of [x, y, z]");
  if (v.size() < min_count || v.size() > max_count)
    fail(key, "has " + std::to_string(v.size()) + " entries; expected " + std::to_string(min_count) + ".." +
                  std::to_string(max_count));
  std::vector<Vec3> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(vec3_at(v[i], field(key) + "[" + std::to_string(i) + "]", range, unit));
  return out;
}

Mat4 FieldReader::matrix4(const char* key, limits::Range range) const {
  const nlohmann::json& v = get(key);
  if (!v.is_array() || v.size() != 4) fail(key, "is " + describe_value(v) + "; expected 4 rows of 4 numbers");
  Mat4 m(1.0);
  for (std::size_t r = 0; r < 4; ++r) {
    const nlohmann::json& row = v[r];
    const std::string row_field = field(key) + "[" + std::to_string(r) + "]";
    if (!row.is_array() || row.size() != 4)
      throw FieldError("field '" + row_field + "' is " + describe_value(row) + "; expected a row of 4 numbers");
    for (std::size_t c = 0; c < 4; ++c)
      m[static_cast<int>(c)][static_cast<int>(r)] =
          checked_number(row[c], row_field + "[" + std::to_string(c) + "]", range, "");
  }
  return m;
}

}  // namespace spatial::calib
