#pragma once
// Object kinds: what a kind of document object is made of, and how it is
// stored, moved and exported. Each kind registers itself, from its own file,
// with SPATIAL_REGISTER_OBJECT_KIND; the document, the commands that move or
// mirror objects and the exporters ask the registry, so a new kind is one
// file (plus, for its look, one in game/view: object_drawables.h) and no edit
// of a list elsewhere. The built-in kinds (layer, stroke, ribbon, curve,
// surface, guide) are in builtin_kinds.cpp; an unregistered kind is kept
// whole and opaque (a newer version's object survives a round trip).
//
// Every kind shares the common fields, read by Document::put before the
// kind's own: "layer" (LayerRef), "style" (Style), "mirror_twin" and
// "mirror_plane" (MirrorTwin). The kind reads the rest:
//
//   read(fields, what)   takes its fields out of `fields` (the object's JSON
//                        less id, kind and the common fields), checking them
//                        (fields::ReadError names the field); what is left is
//                        kept verbatim in DocObject::extra. Returns what puts
//                        its components on an entity, called only once the
//                        whole object has read (a damaged object changes nothing).
//   write(r, e, object)  adds its fields to the object's JSON (the inverse of
//                        read: Document::get, the file, the history).
//   remove(r, e)         removes its components (the object became another kind).
//   transform(object, m) maps the object's geometry (its JSON) by an affine
//                        map: object.move / copy and the mirror twins. Unset:
//                        the kind cannot be moved, and those commands refuse it.
//   export_shapes(r, e)  its NURBS for the CAD and mesh exports (IGES, OBJ,
//                        glTF); unset: not exported.
#include <functional>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/ecs/registry.h"
#include "engine/geom/tessellate.h"
#include "game/document/document.h"

namespace spatial::document {

// An affine map of the document frame and what the kinds need of it.
struct AffineMap {
  explicit AffineMap(const glm::dmat4& m);
  glm::dmat4 matrix;
  glm::dquat rotation;  // its rotation (no scale; for a mirror, the half turn about its normal that -M is)
  double determinant;   // < 0: a mirror (surfaces and ribbons turn their front back to the front)
  geom::Vec3 point(const geom::Vec3& p) const;
  // In place, on the JSON forms: [x, y, z]; arrays of them; pen samples [t, x, y, z, qw, qx, qy, qz].
  void map_point(nlohmann::json& p) const;
  void map_points(nlohmann::json& array) const;
  void map_samples(nlohmann::json& samples) const;
  void map_curve(nlohmann::json& curve) const;      // a curve_to_json's control points
  void map_surface(nlohmann::json& surface) const;  // a surface_to_json's, u reversed by a mirror
  // The same on the components' types (map_onto).
  void map(std::vector<geom::Vec3>& points) const;
  void map(std::vector<PenSample>& samples) const;
  void map(geom::NurbsCurve& curve) const;
  void map(geom::NurbsSurface& surface) const;  // u reversed by a mirror
};

// What puts a kind's components on an entity (read()'s result).
using PutComponents = std::function<void(ecs::Registry&, ecs::Entity)>;

// A hash of components' values, for CapturedFields: equal values hash equal
// (-0.0 as 0.0, as JSON compares them); FNV-1a over 64-bit words.
class Fingerprint {
 public:
  Fingerprint& add(std::uint64_t v) {
    h_ = (h_ ^ v) * 1099511628211ull;
    h_ ^= h_ >> 29;
    return *this;
  }
  Fingerprint& add(double v);
  Fingerprint& add(std::string_view s);
  Fingerprint& add(const std::vector<double>& v);
  Fingerprint& add(const std::vector<geom::Vec3>& v);
  Fingerprint& add(const std::vector<PenSample>& v);
  Fingerprint& add(const geom::NurbsCurve& c);
  Fingerprint& add(const geom::NurbsSurface& s);
  Fingerprint& add(const nlohmann::json& j);  // its text
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

// A copy of a kind's components, to write the object's JSON later (a drag's
// frames: the history's states are made only for the frames written), and
// their fingerprint.
struct CapturedFields {
  std::function<void(nlohmann::json& object)> write;  // as ObjectKind::write would have, then
  std::uint64_t fingerprint = 0;
};

struct ObjectKind {
  std::string name;
  // IGES entity labels of its exported shapes: up to 4 letters ("STRK").
  std::string iges_label;
  std::function<PutComponents(nlohmann::json& fields, const std::string& what)> read;
  std::function<void(const ecs::Registry&, ecs::Entity, nlohmann::json& object)> write;
  std::function<void(ecs::Registry&, ecs::Entity)> remove;
  std::function<void(nlohmann::json& object, const AffineMap& m)> transform;
  // Optional, the typed transform: sets `to`'s kind components to `from`'s
  // mapped by m (both of this kind, in one registry): what keeps a mirror
  // twin following its object without a JSON round trip (a drag frame of a
  // mirrored surface). Unset: the twin is rewritten through `transform`.
  std::function<void(ecs::Registry&, ecs::Entity from, ecs::Entity to, const AffineMap& m)> map_onto;
  std::function<std::vector<geom::Shape>(const ecs::Registry&, ecs::Entity)> export_shapes;
  // Optional: a copy of the kind's components (CapturedFields), so that
  // Document::state defers the object's JSON until it is needed. Unset: the
  // state's JSON is made at once.
  std::function<CapturedFields(const ecs::Registry&, ecs::Entity)> capture;
};

class ObjectKinds {
 public:
  // Registers a kind (from a static initialiser: SPATIAL_REGISTER_OBJECT_KIND).
  // A second kind of one name is a programming error (an assertion names it).
  static bool add(ObjectKind kind);
  // The kind of that name, or null (an unknown kind: kept opaque).
  static const ObjectKind* find(std::string_view name);
  // Every registered kind, by name.
  static std::vector<const ObjectKind*> all();
};

// The kind of a document's object (null: no such object, or a kind not registered).
const ObjectKind* kind_of(const Document& doc, std::uint64_t id);
// What the exports take of an object: its kind's export_shapes (none for other kinds).
std::vector<geom::Shape> export_shapes(const Document& doc, std::uint64_t id);

}  // namespace spatial::document

// In the kind's own .cpp: SPATIAL_REGISTER_OBJECT_KIND(stroke, make_stroke_kind());
#define SPATIAL_REGISTER_OBJECT_KIND(tag, ...) \
  static const bool spatial_object_kind_##tag = ::spatial::document::ObjectKinds::add(__VA_ARGS__)
