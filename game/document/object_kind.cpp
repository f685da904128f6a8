#include "game/document/object_kind.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/mat3x3.hpp>
#include <map>

#include "engine/core/assert.h"
#include "engine/geom/curve_edit.h"
#include "game/document/document.h"

namespace spatial::document {

using nlohmann::json;

namespace detail {
void add_builtin_kinds();  // builtin_kinds.cpp
}

AffineMap::AffineMap(const glm::dmat4& m) : matrix(m) {
  // The rotation part, for pen orientations: without the scale, and for a
  // mirror (det < 0) the half turn about the mirror's normal that -M is.
  glm::dmat3 linear(m);
  determinant = glm::determinant(linear);
  if (determinant < 0.0) linear = -linear;
  if (std::abs(determinant) > 0.0) linear /= std::cbrt(std::abs(determinant));
  rotation = glm::quat_cast(linear);
}

geom::Vec3 AffineMap::point(const geom::Vec3& p) const { return geom::Vec3(matrix * glm::dvec4(p, 1.0)); }

void AffineMap::map_point(json& p) const {
  const geom::Vec3 v = point({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
  p = {v.x, v.y, v.z};
}

void AffineMap::map_points(json& array) const {
  if (array.is_array())
    for (json& p : array) map_point(p);
}

void AffineMap::map_samples(json& samples) const {
  if (!samples.is_array()) return;
  for (json& s : samples) {
    const geom::Vec3 v = point({s[1].get<double>(), s[2].get<double>(), s[3].get<double>()});
    const glm::dquat q = glm::normalize(
        rotation * glm::dquat(s[4].get<double>(), s[5].get<double>(), s[6].get<double>(), s[7].get<double>()));
    s = {s[0], v.x, v.y, v.z, q.w, q.x, q.y, q.z};
  }
}

void AffineMap::map_curve(json& curve) const {
  if (curve.is_object() && curve.contains("points")) map_points(curve["points"]);
}

void AffineMap::map_surface(json& surface) const {
  if (!surface.is_object() || !surface.contains("points")) return;
  map_points(surface["points"]);
  // A mirror turns Su x Sv inside out: reversing u keeps the twin's normal
  // the mirror image of the original's (its front stays the front).
  if (determinant < 0.0)
    if (auto s = surface_from_json(surface, "surface"); s) surface = surface_to_json(geom::reverse(*s, geom::Direction::U));
}

void AffineMap::map(std::vector<geom::Vec3>& points) const {
  for (geom::Vec3& p : points) p = point(p);
}

void AffineMap::map(std::vector<PenSample>& samples) const {
  for (PenSample& s : samples) {
    s.position = point(s.position);
    s.orientation = glm::normalize(rotation * s.orientation);
  }
}

void AffineMap::map(geom::NurbsCurve& curve) const { map(curve.points); }

void AffineMap::map(geom::NurbsSurface& surface) const {
  map(surface.points);
  if (determinant < 0.0) surface = geom::reverse(surface, geom::Direction::U);  // as map_surface
}

Fingerprint& Fingerprint::add(double v) {
  if (v == 0.0) v = 0.0;  // -0.0 as 0.0
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  return add(bits);
}

Fingerprint& Fingerprint::add(std::string_view s) {
  add(static_cast<std::uint64_t>(s.size()));
  for (unsigned char c : s) h_ = (h_ ^ c) * 1099511628211ull;
  return *this;
}

Fingerprint& Fingerprint::add(const std::vector<double>& v) {
  add(static_cast<std::uint64_t>(v.size()));
  for (double d : v) add(d);
  return *this;
}

Fingerprint& Fingerprint::add(const std::vector<geom::Vec3>& v) {
  add(static_cast<std::uint64_t>(v.size()));
  for (const geom::Vec3& p : v) add(p.x).add(p.y).add(p.z);
  return *this;
}

Fingerprint& Fingerprint::add(const std::vector<PenSample>& v) {
  add(static_cast<std::uint64_t>(v.size()));
  for (const PenSample& s : v)
    add(s.t).add(s.position.x).add(s.position.y).add(s.position.z).add(s.orientation.w).add(s.orientation.x)
        .add(s.orientation.y).add(s.orientation.z);
  return *this;
}

Fingerprint& Fingerprint::add(const geom::NurbsCurve& c) {
  return add(static_cast<std::uint64_t>(c.degree)).add(c.knots).add(c.points).add(c.weights);
}

Fingerprint& Fingerprint::add(const geom::NurbsSurface& s) {
  add(static_cast<std::uint64_t>(s.degree_u)).add(static_cast<std::uint64_t>(s.degree_v));
  add(static_cast<std::uint64_t>(s.count_u)).add(static_cast<std::uint64_t>(s.count_v));
  return add(s.knots_u).add(s.knots_v).add(s.points).add(s.weights);
}

Fingerprint& Fingerprint::add(const nlohmann::json& j) { return add(std::string_view(j.dump())); }

namespace {

struct Registry {
  std::map<std::string, ObjectKind, std::less<>> kinds;
  bool builtins_added = false;
};

Registry& registry() {
  static Registry r;
  return r;
}

void ensure_builtins() {
  Registry& r = registry();
  if (r.builtins_added) return;
  r.builtins_added = true;  // first: add() below must not come back here
  detail::add_builtin_kinds();
}

}  // namespace

bool ObjectKinds::add(ObjectKind kind) {
  ensure_builtins();
  Registry& r = registry();
  SPATIAL_ASSERT(!kind.name.empty(), "an object kind needs a name");
  SPATIAL_ASSERT(!r.kinds.contains(kind.name), "two object kinds are called the same");
  SPATIAL_ASSERT(kind.read && kind.write && kind.remove, "an object kind needs read, write and remove");
  std::string name = kind.name;
  r.kinds.emplace(std::move(name), std::move(kind));
  return true;
}

const ObjectKind* ObjectKinds::find(std::string_view name) {
  ensure_builtins();
  const Registry& r = registry();
  const auto it = r.kinds.find(name);
  return it == r.kinds.end() ? nullptr : &it->second;
}

std::vector<const ObjectKind*> ObjectKinds::all() {
  ensure_builtins();
  std::vector<const ObjectKind*> out;
  for (const auto& [name, kind] : registry().kinds) out.push_back(&kind);
  return out;
}

const ObjectKind* kind_of(const Document& doc, std::uint64_t id) {
  if (!doc.contains(id)) return nullptr;
  const DocObject* o = doc.registry().try_get<DocObject>(doc.entity(id));
  return o ? ObjectKinds::find(o->kind) : nullptr;
}

std::vector<geom::Shape> export_shapes(const Document& doc, std::uint64_t id) {
  const ObjectKind* k = kind_of(doc, id);
  if (!k || !k->export_shapes) return {};
  return k->export_shapes(doc.registry(), doc.entity(id));
}

}  // namespace spatial::document
