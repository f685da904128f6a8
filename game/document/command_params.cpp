#include "game/document/command_params.h"

namespace spatial::document::param {
namespace {

using nlohmann::json;

std::string text_of(const json& v) { return v.is_number() ? format_number(v.get<double>()) : v.dump(); }
std::string range_text(const FieldSpec& s) {
  return std::string(s.lo_open ? "(" : "[") + format_number(s.lo) + ", " + format_number(s.hi) + "]";
}
bool in_range(const FieldSpec& s, double x) {
  return std::isfinite(x) && (s.lo_open ? x > s.lo : x >= s.lo) && x <= s.hi;
}
Status refuse(const FieldSpec& s, const std::string& must, const json& got) {
  return make_error(std::string(s.name) + " must be " + must + ", got " + text_of(got));
}
bool is_whole(const json& v) {
  return v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
}
Status too_many(const FieldSpec& s, std::size_t n, const char* what) {
  return make_error(std::string(s.name) + " has " + std::to_string(n) + " " + what + ", more than the " +
                    std::to_string(s.max_items) + " allowed");
}

Result<geom::Vec3> point_at(const json& v, const std::string& what) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    return make_error(what + " must be [x, y, z], got " + v.dump());
  const geom::Vec3 p{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(p[k]) || std::abs(p[k]) > kMaxCoordinateMm)
      return make_error(what + " must have finite coordinates within +-" + format_number(kMaxCoordinateMm) +
                        " mm, got [" + format_number(p.x) + ", " + format_number(p.y) + ", " + format_number(p.z) +
                        "]");
  return p;
}

json id_schema() { return {{"type", "integer"}, {"minimum", 0}, {"maximum", kMaxObjectId}}; }
json number_schema(const FieldSpec& s) {
  json j = {{"type", "number"}};
  if (std::isfinite(s.lo)) j[s.lo_open ? "exclusiveMinimum" : "minimum"] = s.lo;
  if (std::isfinite(s.hi)) j["maximum"] = s.hi;
  return j;
}
json vector_schema(int n, double lo, double hi) {
  json item = {{"type", "number"}};
  if (std::isfinite(lo)) item["minimum"] = lo;
  if (std::isfinite(hi)) item["maximum"] = hi;
  return {{"type", "array"}, {"items", item}, {"minItems", n}, {"maxItems", n}};
}

}  // namespace

json field_schema(const FieldSpec& s) {
  json j;
  switch (s.kind) {
    case Kind::Flag: j = {{"type", "boolean"}}; break;
    case Kind::Text: j = {{"type", "string"}}; break;
    case Kind::Integer:
      j = {{"type", "integer"}, {"minimum", static_cast<long long>(s.lo)}, {"maximum", static_cast<long long>(s.hi)}};
      break;
    case Kind::Number: j = number_schema(s); break;
    case Kind::Index: j = {{"type", "integer"}, {"minimum", 0}}; break;
    case Kind::Id: j = id_schema(); break;
    case Kind::Ids: j = {{"oneOf", {id_schema(), {{"type", "array"}, {"items", id_schema()}}}}}; break;
    case Kind::Point: j = vector_schema(3, -kMaxCoordinateMm, kMaxCoordinateMm); break;
    case Kind::Points:
      j = {{"type", "array"}, {"items", vector_schema(3, -kMaxCoordinateMm, kMaxCoordinateMm)},
           {"maxItems", s.max_items}};
      break;
    case Kind::Numbers: j = {{"type", "array"}, {"items", number_schema(s)}, {"maxItems", s.max_items}}; break;
    case Kind::Colour: j = vector_schema(4, 0.0, 1.0); break;
    case Kind::Plane:
      j = vector_schema(4, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
      break;
    case Kind::Matrix: j = vector_schema(16, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()); break;
    case Kind::Samples:
      j = {{"type", "array"},
           {"items",
            {{"type", "array"}, {"items", {{"type", "number"}}}, {"minItems", 4}, {"maxItems", 8},
             {"description", "[t, x, y, z] or [t, x, y, z, qw, qx, qy, qz]: seconds, mm, the pen's orientation"}}},
           {"maxItems", s.max_items}};
      break;
    case Kind::Any: j = json::object(); break;
  }
  j["description"] = s.doc;
  return j;
}

Status read(const FieldSpec& s, const json& v, bool& out) {
  if (!v.is_boolean()) return refuse(s, "true or false", v);
  out = v.get<bool>();
  return {};
}

Status read(const FieldSpec& s, const json& v, std::string& out) {
  if (!v.is_string()) return refuse(s, "a string", v);
  out = v.get<std::string>();
  return {};
}

Status read(const FieldSpec& s, const json& v, int& out) {
  if (!v.is_number_integer() || v.get<double>() < s.lo || v.get<double>() > s.hi)
    return refuse(s, "an integer in " + range_text(s), v);
  out = v.get<int>();
  return {};
}

Status read(const FieldSpec& s, const json& v, double& out) {
  if (!v.is_number()) return make_error(std::string(s.name) + " must be a number, got " + v.dump());
  const double x = v.get<double>();
  if (!in_range(s, x)) return refuse(s, "in " + range_text(s), v);
  out = x;
  return {};
}

Status read(const FieldSpec& s, const json& v, std::uint64_t& out) {
  if (!is_whole(v))
    return refuse(s, s.kind == Kind::Id ? "an object id (a non-negative integer)" : "a non-negative integer", v);
  out = v.get<std::uint64_t>();
  return {};
}

Status read(const FieldSpec& s, const json& v, std::vector<ObjectId>& out) {
  out.clear();
  if (!v.is_array()) {
    if (!is_whole(v)) return refuse(s, "an object id (a non-negative integer) or a list of them", v);
    out.push_back(v.get<ObjectId>());
    return {};
  }
  for (const json& x : v) {
    if (!is_whole(x))
      return make_error(std::string(s.name) + " must be an object id (a non-negative integer), got " + x.dump() +
                        " (in " + v.dump().substr(0, 80) + ")");
    out.push_back(x.get<ObjectId>());
  }
  return {};
}

Status read(const FieldSpec& s, const json& v, geom::Vec3& out) {
  auto p = point_at(v, s.name);
  if (!p) return p.error();
  out = *p;
  return {};
}

Status read(const FieldSpec& s, const json& v, std::vector<geom::Vec3>& out) {
  if (!v.is_array()) return refuse(s, "an array of [x, y, z]", v);
  if (s.max_items && v.size() > s.max_items) return too_many(s, v.size(), "points");
  out.clear();
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto p = point_at(v[i], std::string(s.name) + "[" + std::to_string(i) + "]");
    if (!p) return p.error();
    out.push_back(*p);
  }
  return {};
}

Status read(const FieldSpec& s, const json& v, std::vector<double>& out) {
  if (!v.is_array()) return refuse(s, "an array of numbers", v);
  if (s.max_items && v.size() > s.max_items) return too_many(s, v.size(), "values");
  out.clear();
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_number() || !in_range(s, v[i].get<double>()))
      return make_error(std::string(s.name) + "[" + std::to_string(i) + "] must be in " + range_text(s) + ", got " +
                        text_of(v[i]));
    out.push_back(v[i].get<double>());
  }
  return {};
}

Status read(const FieldSpec& s, const json& v, std::array<double, 4>& out) {
  if (s.kind == Kind::Plane) {
    if (!v.is_array() || v.size() != 4) return make_error(std::string(s.name) + " must be [nx, ny, nz, d] (n.x = d)");
    for (std::size_t k = 0; k < 4; ++k) {
      if (!v[k].is_number() || !std::isfinite(v[k].get<double>()))
        return make_error(std::string(s.name) + "[" + std::to_string(k) + "] must be a finite number, got " +
                          text_of(v[k]));
      out[k] = v[k].get<double>();
    }
    return {};
  }
  bool ok = v.is_array() && v.size() == 4;
  for (std::size_t k = 0; ok && k < 4; ++k)
    ok = v[k].is_number() && std::isfinite(v[k].get<double>()) && v[k].get<double>() >= 0.0 &&
         v[k].get<double>() <= 1.0;
  if (!ok) return make_error(std::string(s.name) + " must be [r, g, b, a], each in [0, 1], got " + v.dump());
  for (std::size_t k = 0; k < 4; ++k) out[k] = v[k].get<double>();
  return {};
}

Status read(const FieldSpec& s, const json& v, std::array<double, 16>& out) {
  if (!v.is_array() || v.size() != 16)
    return make_error(std::string(s.name) + " must be 16 numbers, column-major, got " + v.dump());
  for (std::size_t k = 0; k < 16; ++k) {
    if (!v[k].is_number())
      return make_error(std::string(s.name) + "[" + std::to_string(k) + "] must be a number, got " + v[k].dump());
    out[k] = v[k].get<double>();
  }
  return {};
}

Status read(const FieldSpec& s, const json& all, std::vector<PenSample>& out) {
  if (!all.is_array()) return refuse(s, "an array", all);
  if (s.max_items && all.size() > s.max_items) return too_many(s, all.size(), "samples");
  out.clear();
  out.reserve(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const json& r = all[i];
    const std::string what = std::string(s.name) + "[" + std::to_string(i) + "]";
    if (!r.is_array() || (r.size() != 4 && r.size() != 8))
      return make_error("each sample is [t, x, y, z] or [t, x, y, z, qw, qx, qy, qz]; " + what + " is " + r.dump());
    for (const json& x : r)
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        return make_error(what + " must be finite numbers, got " + r.dump());
    auto position = point_at(json::array({r[1], r[2], r[3]}), what + "'s position");
    if (!position) return position.error();
    PenSample p{r[0].get<double>(), *position, {1, 0, 0, 0}};
    if (r.size() == 8) {
      p.orientation = glm::dquat(r[4].get<double>(), r[5].get<double>(), r[6].get<double>(), r[7].get<double>());
      if (!(glm::length(p.orientation) > 0.0)) return make_error(what + "'s orientation is a zero quaternion");
    }
    out.push_back(p);
  }
  return {};
}

Status read(const FieldSpec&, const json& v, json& out) {
  out = v;
  return {};
}

Status unknown_parameter(const std::string& key, const std::vector<const char*>& known) {
  std::string list;
  for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
  return make_error("unknown parameter '" + key + "'" +
                    (known.empty() ? std::string(" (it takes none)") : " (it takes: " + list + ")"));
}


nlohmann::json write(bool v) { return v; }
nlohmann::json write(const std::string& v) { return v; }
nlohmann::json write(int v) { return v; }
nlohmann::json write(double v) { return v; }
nlohmann::json write(std::uint64_t v) { return v; }
nlohmann::json write(const std::vector<ObjectId>& v) { return v; }
nlohmann::json write(const geom::Vec3& v) { return {v.x, v.y, v.z}; }
nlohmann::json write(const std::vector<geom::Vec3>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const geom::Vec3& p : v) out.push_back({p.x, p.y, p.z});
  return out;
}
nlohmann::json write(const std::vector<double>& v) { return v; }
nlohmann::json write(const std::array<double, 4>& v) { return v; }
nlohmann::json write(const std::array<double, 16>& v) { return v; }
nlohmann::json write(const std::vector<PenSample>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const PenSample& s : v)
    out.push_back({s.t, s.position.x, s.position.y, s.position.z, s.orientation.w, s.orientation.x, s.orientation.y,
                   s.orientation.z});
  return out;
}

}  // namespace spatial::document::param
