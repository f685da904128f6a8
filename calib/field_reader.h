#pragma once
// Reading a calibration file's JSON fields with the checks of
// calibration_limits.h (calib's loaders only). Every number must be a finite
// JSON number inside its range; matrices are checked as a whole. A refusal is
// a FieldError naming the field by its path in the file
// ("correction.pen.weights[3]") and the value found, e.g.
//   field 'correction.scale' is -1; expected 0.001..100000 mm
// The loaders catch it and return it as an Error (the caller adds the file).
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "calib/calibration_limits.h"
#include "calib/types.h"

namespace spatial::calib {

struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A JSON value for messages: numbers in their shortest exact form, other
// values as JSON, cut to 60 characters.
std::string describe_value(const nlohmann::json& v);
// "a..b unit" for messages.
std::string describe_range(limits::Range range, const char* unit);

// `v` at `field` as a finite number in `range`; throws FieldError.
double checked_number(const nlohmann::json& v, const std::string& field, limits::Range range, const char* unit);
// Throws unless `linear`'s singular values are all within limits::kLinearGain.
void check_linear_gain(const Mat3& linear, const std::string& field);
// Throws unless `m` is affine (last row 0 0 0 1) with an invertible, plausible
// linear part and a translation within limits::kLengthMm.
void check_affine(const Mat4& m, const std::string& field);
// Throws unless `m` is rigid (rotation + translation within kLengthMm).
void check_rigid(const Mat4& m, const std::string& field);

class FieldReader {
 public:
  // `j` is the value at `path` ("" for the top level of a file); throws unless it is an object.
  FieldReader(const nlohmann::json& j, std::string path);

  bool has(const char* key) const { return j_->contains(key); }
  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const nlohmann::json& get(const char* key) const;  // throws when missing
  FieldReader object(const char* key) const;
  std::string string(const char* key) const;
  double number(const char* key, limits::Range range, const char* unit) const;
  // A missing key gives `fallback`; a present one is checked.
  double number_or(const char* key, double fallback, limits::Range range, const char* unit) const;
  int integer(const char* key, limits::Range range) const;
  // [x, y, z], each component in `range`.
  Vec3 vec3(const char* key, limits::Range range, const char* unit) const;
  // An array of [x, y, z] with between `min_count` and `max_count` entries.
  std::vector<Vec3> vec3s(const char* key, limits::Range range, const char* unit, std::size_t min_count,
                          std::size_t max_count) const;
  // 4 rows of 4 numbers (row-major, as the files hold them), entries in `range`.
  Mat4 matrix4(const char* key, limits::Range range) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  const nlohmann::json* j_;
  std::string path_;
};

}  // namespace spatial::calib
