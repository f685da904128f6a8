#pragma once
// Typed command parameters. A command declares its parameters as a struct
// with a field list; the JSON it is given at the edges (tools' requests,
// `spatial-sketch edit` scripts, history files) is decoded into that struct
// once, before the command runs, and the same list gives the parameters' JSON
// Schema (`spatial-sketch commands`). The command's body works on the struct.
//
//   struct CurveMovePoint {
//     ObjectId curve = 0;
//     std::size_t index = 0;
//     geom::Vec3 position{0.0};
//     static constexpr auto fields() {
//       using P = CurveMovePoint;
//       return std::tuple{param::id("curve", &P::curve, "the curve").required(),
//                         param::index("index", &P::index, "which passage point, from 0").required(),
//                         param::point("position", &P::position, "where it goes").required()};
//     }
//   };
//   Status curve_move_point(CommandContext& ctx, const CurveMovePoint& p);
//   SPATIAL_REGISTER_TYPED_COMMAND("curve.move_point", "Move a passage point", CurveMovePoint, curve_move_point)
//
// Decoding (decode_params) refuses, naming the field: a parameter the struct
// does not have (with the list of those it has), a missing required one, a
// value of the wrong type, a number that is not finite or outside its bounds,
// a list longer than its limit. An absent optional field keeps the struct's
// default (std::optional members: std::nullopt, so "not given" is visible).
#include <array>
#include <concepts>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "engine/core/format.h"
#include "engine/core/result.h"
#include "game/document/document.h"

namespace spatial::document::param {

// The bounds every command shares (a refusal names the field and the value).
inline constexpr double kMaxCoordinateMm = 1e6;      // |x|, |y|, |z| of a point or offset: a kilometre
inline constexpr std::size_t kMaxSamples = 100'000;  // per stroke or ribbon: 14 minutes at 120 Hz

using Rgba = std::array<double, 4>;
using Matrix16 = std::array<double, 16>;

enum class Kind {
  Flag,     // bool
  Text,     // std::string
  Integer,  // int, within [lo, hi]
  Number,   // double, finite, within [lo, hi]
  Index,    // std::size_t: a non-negative integer (a float is refused, not truncated)
  Id,       // ObjectId: an object id (a non-negative integer)
  Ids,      // std::vector<ObjectId>: one id or a list of them
  Point,    // geom::Vec3: [x, y, z], finite, within kMaxCoordinateMm
  Points,   // std::vector<geom::Vec3>: at most max_items points
  Numbers,  // std::vector<double>: finite, each within [lo, hi], at most max_items
  Colour,   // std::array<double, 4>: [r, g, b, a], each in [0, 1]
  Plane,    // std::array<double, 4>: [nx, ny, nz, d] (n.x = d), finite
  Matrix,   // std::array<double, 16>: column-major (the command checks what it needs of it)
  Samples,  // std::vector<PenSample>: [[t, x, y, z(, qw, qx, qy, qz)], ...], at most max_items
  Any,      // nlohmann::json: passed through as it is (the command checks it)
};

template <class S, class T>
struct Field {
  const char* name;
  T S::*member;
  const char* doc;
  Kind kind;
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // (lo, hi] rather than [lo, hi]
  std::size_t max_items = 0;
  bool is_required = false;
  constexpr Field required() const {
    Field f = *this;
    f.is_required = true;
    return f;
  }
};

// The field builders: one per kind, each for the member type that kind fills
// (or std::optional of it).
#define SPATIAL_PARAM_BUILDER(fn, kind_, type_)                                                        \
  template <class S, class T>                                                                          \
  constexpr Field<S, T> fn(const char* name, T S::*member, const char* doc) {                          \
    static_assert(std::is_same_v<T, type_> || std::is_same_v<T, std::optional<type_>>,                 \
                  "param::" #fn " fills a " #type_ " (or std::optional of it)");                       \
    return {name, member, doc, kind_};                                                                 \
  }
SPATIAL_PARAM_BUILDER(flag, Kind::Flag, bool)
SPATIAL_PARAM_BUILDER(text, Kind::Text, std::string)
SPATIAL_PARAM_BUILDER(index, Kind::Index, std::size_t)
SPATIAL_PARAM_BUILDER(id, Kind::Id, ObjectId)
SPATIAL_PARAM_BUILDER(ids, Kind::Ids, std::vector<ObjectId>)
SPATIAL_PARAM_BUILDER(point, Kind::Point, geom::Vec3)
SPATIAL_PARAM_BUILDER(colour, Kind::Colour, Rgba)
SPATIAL_PARAM_BUILDER(plane, Kind::Plane, Rgba)
SPATIAL_PARAM_BUILDER(matrix, Kind::Matrix, Matrix16)
SPATIAL_PARAM_BUILDER(any, Kind::Any, nlohmann::json)
#undef SPATIAL_PARAM_BUILDER

template <class S, class T>
constexpr Field<S, T> integer(const char* name, T S::*member, const char* doc, int lo, int hi) {
  static_assert(std::is_same_v<T, int> || std::is_same_v<T, std::optional<int>>, "param::integer fills an int");
  return {name, member, doc, Kind::Integer, double(lo), double(hi)};
}
// A number in [lo, hi]; above_lo: in (lo, hi].
template <class S, class T>
constexpr Field<S, T> number(const char* name, T S::*member, const char* doc, double lo, double hi,
                             bool above_lo = false) {
  static_assert(std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>,
                "param::number fills a double");
  return {name, member, doc, Kind::Number, lo, hi, above_lo};
}
template <class S, class T>
constexpr Field<S, T> points(const char* name, T S::*member, const char* doc, std::size_t max_items) {
  static_assert(std::is_same_v<T, std::vector<geom::Vec3>> || std::is_same_v<T, std::optional<std::vector<geom::Vec3>>>,
                "param::points fills a std::vector<geom::Vec3>");
  return {name, member, doc, Kind::Points, -kMaxCoordinateMm, kMaxCoordinateMm, false, max_items};
}
template <class S, class T>
constexpr Field<S, T> numbers(const char* name, T S::*member, const char* doc, double lo, double hi,
                              bool above_lo, std::size_t max_items) {
  static_assert(std::is_same_v<T, std::vector<double>>, "param::numbers fills a std::vector<double>");
  return {name, member, doc, Kind::Numbers, lo, hi, above_lo, max_items};
}
template <class S, class T>
constexpr Field<S, T> samples(const char* name, T S::*member, const char* doc) {
  static_assert(std::is_same_v<T, std::vector<PenSample>>, "param::samples fills a std::vector<PenSample>");
  return {name, member, doc, Kind::Samples, 0.0, 0.0, false, kMaxSamples};
}

// What one field's JSON must look like, for the decoder and the schema.
struct FieldSpec {
  const char* name;
  const char* doc;
  Kind kind;
  double lo, hi;
  bool lo_open;
  std::size_t max_items;
  bool required;
};

// The JSON Schema of one field (its "description" the field's doc).
nlohmann::json field_schema(const FieldSpec& spec);
// Reads `v` (the field's JSON) into `out` (a value of the type the kind
// fills); the error names the field.
Status read(const FieldSpec& spec, const nlohmann::json& v, bool& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, std::string& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, int& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, double& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, std::uint64_t& out);  // Index, Id
Status read(const FieldSpec& spec, const nlohmann::json& v, std::vector<ObjectId>& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, geom::Vec3& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, std::vector<geom::Vec3>& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, std::vector<double>& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, std::array<double, 4>& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, std::array<double, 16>& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, std::vector<PenSample>& out);
Status read(const FieldSpec& spec, const nlohmann::json& v, nlohmann::json& out);
template <class T>
Status read(const FieldSpec& spec, const nlohmann::json& v, std::optional<T>& out) {
  T value{};
  if (Status s = read(spec, v, value); !s) return s;
  out = std::move(value);
  return {};
}

template <class S, class T>
constexpr FieldSpec spec_of(const Field<S, T>& f) {
  return {f.name, f.doc, f.kind, f.lo, f.hi, f.lo_open, f.max_items, f.is_required};
}

// A refusal for a parameter the struct does not have: names it and the ones it has.
Status unknown_parameter(const std::string& key, const std::vector<const char*>& known);

// The parameters of a command as P; the JSON must be an object (or null: no parameters).
template <class P>
Result<P> decode_params(const nlohmann::json& j) {
  if (!j.is_null() && !j.is_object()) return make_error("parameters must be a JSON object, got " + j.dump());
  P out{};
  Status status;
  std::vector<const char*> known;
  std::apply([&](const auto&... f) { (known.push_back(f.name), ...); }, P::fields());
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool found = false;
      for (const char* k : known) found = found || it.key() == k;
      if (!found) return unknown_parameter(it.key(), known).error();
    }
  auto one = [&](const auto& f) {
    if (!status) return;
    const FieldSpec spec = spec_of(f);
    if (j.is_object())
      if (const auto it = j.find(f.name); it != j.end()) {
        status = read(spec, *it, out.*(f.member));
        return;
      }
    if (spec.required) status = make_error(std::string("missing parameter '") + f.name + "' (" + f.doc + ")");
  };
  std::apply([&](const auto&... f) { (one(f), ...); }, P::fields());
  if (!status) return status.error();
  return out;
}

// The JSON of one field's value (the inverse of read()).
nlohmann::json write(bool v);
nlohmann::json write(const std::string& v);
nlohmann::json write(int v);
nlohmann::json write(double v);
nlohmann::json write(std::uint64_t v);
nlohmann::json write(const std::vector<ObjectId>& v);
nlohmann::json write(const geom::Vec3& v);
nlohmann::json write(const std::vector<geom::Vec3>& v);
nlohmann::json write(const std::vector<double>& v);
nlohmann::json write(const std::array<double, 4>& v);
nlohmann::json write(const std::array<double, 16>& v);
nlohmann::json write(const std::vector<PenSample>& v);
inline nlohmann::json write(const nlohmann::json& v) { return v; }

// P's parameters as the JSON decode_params reads back into an equal P: the
// required fields always, the others where they differ from P's default (an
// optional where it holds a value). Tools submit typed commands this way.
template <class P>
nlohmann::json encode_params(const P& p) {
  nlohmann::json out = nlohmann::json::object();
  static const P defaults{};
  auto one = [&](const auto& f) {
    const auto& value = p.*(f.member);
    using T = std::remove_cvref_t<decltype(value)>;
    if constexpr (requires { value.has_value(); typename T::value_type; } && !std::is_same_v<T, nlohmann::json>) {
      if (value.has_value()) out[f.name] = write(*value);
    } else {
      if constexpr (std::equality_comparable<T> && !std::is_same_v<T, std::vector<PenSample>>) {  // samples: no ==
        if (f.is_required || !(value == defaults.*(f.member))) out[f.name] = write(value);
      } else {
        out[f.name] = write(value);
      }
    }
  };
  std::apply([&](const auto&... f) { (one(f), ...); }, P::fields());
  return out;
}

// The JSON Schema (draft 2020-12) of P's parameters.
template <class P>
nlohmann::json params_schema() {
  nlohmann::json props = nlohmann::json::object(), required = nlohmann::json::array();
  std::apply(
      [&](const auto&... f) {
        ((props[f.name] = field_schema(spec_of(f)), f.is_required ? required.push_back(f.name) : void()), ...);
      },
      P::fields());
  nlohmann::json s = {{"type", "object"}, {"properties", props}, {"additionalProperties", false}};
  if (!required.empty()) s["required"] = required;
  return s;
}

}  // namespace spatial::document::param
