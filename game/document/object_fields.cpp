#include "game/document/object_fields.h"

#include <cmath>

#include "game/document/packed_doubles.h"

namespace spatial::document::fields {

using nlohmann::json;


double num(const json& j, const std::string& what) {
  if (!j.is_number()) throw ReadError(what + " must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw ReadError(what + " is not finite");
  return v;
}

double bounded(const json& j, const std::string& what) {
  const double v = num(j, what);
  if (!(std::abs(v) <= kMaxFileValue))
    throw ReadError(what + " is " + j.dump() + ", beyond the +-1e9 a document may hold");
  return v;
}

geom::Vec3 vec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw ReadError(what + " must be [x, y, z]");
  return {bounded(j[0], what), bounded(j[1], what), bounded(j[2], what)};
}

// Rows of numbers built in place (no initializer lists, the arrays reserved):
// a big object's state is made every frame of a drag (Document::state).
json number_row(std::initializer_list<double> values) {
  json row(json::value_t::array);
  auto& a = row.get_ref<json::array_t&>();
  a.reserve(values.size());
  for (double v : values) a.emplace_back(v);
  return row;
}

json vec3_json(const geom::Vec3& v) { return number_row({v.x, v.y, v.z}); }

// An object id: a non-negative integer (JSON written by hand or by other
// tools may store it signed).
bool is_id(const json& j) {
  if (j.is_number_unsigned()) return j.get<std::uint64_t>() <= kMaxObjectId;
  return j.is_number_integer() && j.get<std::int64_t>() >= 0 && j.get<std::int64_t>() <= std::int64_t(kMaxObjectId);
}

namespace {

// Packed arrays (packed_doubles.h: the database loader's), read straight into
// their components with the same checks as the JSON readers below.
void check_finite(double v, const std::string& what, std::size_t i) {
  if (!std::isfinite(v)) throw ReadError(what + "[" + std::to_string(i) + "] is not finite");
}
void check_bounded(double v, const std::string& what, std::size_t i) {
  check_finite(v, what, i);
  if (!(std::abs(v) <= kMaxFileValue))
    throw ReadError(what + "[" + std::to_string(i) + "] holds " + std::to_string(v) + ", beyond the +-1e9 a document may hold");
}
const PackedDoubles& rows_of(const std::optional<PackedDoubles>& p, std::uint32_t columns, const std::string& what,
                             const char* shape) {
  if (p->columns != columns) throw ReadError(what + " must be an array of " + shape);
  return *p;
}

}  // namespace

std::vector<geom::Vec3> vec3s(const json& j, const std::string& what) {
  if (const auto packed = packed_doubles(j)) {
    const PackedDoubles& p = rows_of(packed, 3, what, "[x, y, z]");
    std::vector<geom::Vec3> out(p.rows());
    for (std::size_t r = 0; r < out.size(); ++r)
      for (int c = 0; c < 3; ++c) {
        out[r][c] = p.at(3 * r + static_cast<std::size_t>(c));
        check_bounded(out[r][c], what, r);
      }
    return out;
  }
  if (!j.is_array()) throw ReadError(what + " must be an array");
  std::vector<geom::Vec3> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(vec3(j[i], what + "[" + std::to_string(i) + "]"));
  return out;
}

json vec3s_json(const std::vector<geom::Vec3>& v) {
  json out(json::value_t::array);
  auto& a = out.get_ref<json::array_t&>();
  a.reserve(v.size());
  for (const geom::Vec3& p : v) a.push_back(vec3_json(p));
  return out;
}


std::vector<PenSample> samples(const json& j, const std::string& what) {
  if (const auto packed = packed_doubles(j)) {
    const PackedDoubles& p = rows_of(packed, 8, what, "[t, x, y, z, qw, qx, qy, qz]");
    std::vector<PenSample> out(p.rows());
    for (std::size_t r = 0; r < out.size(); ++r) {
      double v[8];
      for (std::size_t c = 0; c < 8; ++c) {
        v[c] = p.at(8 * r + c);
        if (c >= 1 && c <= 3) check_bounded(v[c], what, r);
        else check_finite(v[c], what, r);
      }
      out[r] = {v[0], {v[1], v[2], v[3]}, glm::dquat(v[4], v[5], v[6], v[7])};
    }
    return out;
  }
  if (!j.is_array()) throw ReadError(what + " must be an array");
  std::vector<PenSample> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& r = j[i];
    const std::string w = what + "[" + std::to_string(i) + "]";
    if (!r.is_array() || r.size() != 8) throw ReadError(w + " must be [t, x, y, z, qw, qx, qy, qz]");
    out.push_back({num(r[0], w),
                   {bounded(r[1], w), bounded(r[2], w), bounded(r[3], w)},
                   glm::dquat(num(r[4], w), num(r[5], w), num(r[6], w), num(r[7], w))});
  }
  return out;
}

std::vector<double> doubles(const json& j, const std::string& what) {
  if (const auto packed = packed_doubles(j)) {
    const PackedDoubles& p = rows_of(packed, 0, what, "numbers");
    std::vector<double> out(p.count);
    for (std::size_t k = 0; k < out.size(); ++k) check_bounded(out[k] = p.at(k), what, k);
    return out;
  }
  if (!j.is_array()) throw ReadError(what + " must be an array");
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(bounded(j[i], what + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace spatial::document::fields
