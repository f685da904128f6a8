#pragma once
// Reading an object's fields from its JSON (a file, a command's object, the
// database's packed arrays: packed_doubles.h), with the checks every object
// kind shares: numbers finite, coordinates within +-1e9, ids whole numbers up
// to 2^53. Each reader throws ReadError with `what` (the object and field:
// "stroke 12.samples[3]") in its message; Document::put turns it into the
// refusal. Used by the object kinds' readers (object_kind.h).
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "game/document/document.h"

namespace spatial::document::fields {

struct ReadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Coordinates (mm), knots, weights and widths from a file: finite and within
// 1e9 (1000 km), so no later sum, difference or product of them overflows to
// inf or NaN (the commands themselves stay within 1e6 mm).
inline constexpr double kMaxFileValue = 1e9;

double num(const nlohmann::json& j, const std::string& what);      // a finite number
double bounded(const nlohmann::json& j, const std::string& what);  // and within kMaxFileValue
geom::Vec3 vec3(const nlohmann::json& j, const std::string& what);
nlohmann::json vec3_json(const geom::Vec3& v);
nlohmann::json number_row(std::initializer_list<double> values);  // [a, b, ...], built in place
// An object id: a non-negative integer up to 2^53 (JSON written by hand or by
// other tools may store it signed).
bool is_id(const nlohmann::json& j);
// Arrays of [x, y, z], of [t, x, y, z, qw, qx, qy, qz] and of numbers, plain or packed.
std::vector<geom::Vec3> vec3s(const nlohmann::json& j, const std::string& what);
nlohmann::json vec3s_json(const std::vector<geom::Vec3>& v);
std::vector<PenSample> samples(const nlohmann::json& j, const std::string& what);
std::vector<double> doubles(const nlohmann::json& j, const std::string& what);

// Reads the required field `key` of `rest` with `read` and erases it.
template <class T>
T take(nlohmann::json& rest, const char* key, const std::string& what,
       T (*read)(const nlohmann::json&, const std::string&)) {
  auto it = rest.find(key);
  if (it == rest.end()) throw ReadError(what + ": missing \"" + key + "\"");
  T v = read(*it, what + "." + key);
  rest.erase(it);
  return v;
}

}  // namespace spatial::document::fields
