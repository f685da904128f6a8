#pragma once
// The design document, held in the ECS: every layer, stroke, ribbon, curve,
// surface and guide is an entity with a DocObject component (its stable id
// and kind) and the components of its kind. Entities are recycled; ObjectIds
// never are, so commands, history and files refer to ObjectIds.
//
// Every object has a JSON form (to_json/put); it is what history deltas,
// files and the journal store, and what a canonical hash is taken of. Fields
// and object kinds this version does not know (from newer versions) are kept
// verbatim and written back on save.
//
// Not thread-safe: the document is changed on the main thread, between frames
// or in the interaction phase's command sync point.
#include <array>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/core/result.h"
#include "engine/ecs/registry.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::document {

using ObjectId = std::uint64_t;  // 0 = none
// The largest id: 2^53, so every id is exact in a double (JSON readers in
// other tools) and the id counter can never wrap. Larger ids are refused.
inline constexpr ObjectId kMaxObjectId = ObjectId{1} << 53;

// Kinds this version knows; others are kept opaque.
inline constexpr const char* kLayer = "layer";
inline constexpr const char* kStroke = "stroke";
inline constexpr const char* kRibbon = "ribbon";
inline constexpr const char* kCurve = "curve";
inline constexpr const char* kSurface = "surface";
inline constexpr const char* kGuide = "guide";

struct DocObject {
  static constexpr std::string_view kTypeName = "document.Object";
  ObjectId id = 0;
  std::string kind;
  nlohmann::json extra = nlohmann::json::object();  // unknown fields, kept for re-save
};

struct Layer {
  static constexpr std::string_view kTypeName = "document.Layer";
  std::string name;
  bool visible = true, locked = false;
};

struct LayerRef {
  static constexpr std::string_view kTypeName = "document.LayerRef";
  ObjectId layer = 0;
};

struct Style {
  static constexpr std::string_view kTypeName = "document.Style";
  std::array<float, 4> colour{0.1f, 0.1f, 0.1f, 1.0f};
  double width_mm = 1.0;
};

struct PenSample {
  double t = 0.0;
  geom::Vec3 position{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
};

// A rough-sketch line: the raw samples (kept so it can be refitted) and its B-spline.
struct Stroke {
  static constexpr std::string_view kTypeName = "document.Stroke";
  std::vector<PenSample> samples;
  geom::NurbsCurve curve;
};

// A surface-sketch ribbon: samples, the width at each, and its subdivision cage.
struct Ribbon {
  static constexpr std::string_view kTypeName = "document.Ribbon";
  std::vector<PenSample> samples;
  std::vector<double> widths_mm;
  std::vector<geom::Vec3> cage;  // 2 rows x samples, row-major
};

// A Clean Up curve: the clicked passage points and the interpolating NURBS.
struct Curve {
  static constexpr std::string_view kTypeName = "document.Curve";
  std::vector<geom::Vec3> passage;
  geom::NurbsCurve curve;
};

// A surface with how it was made, so it can be rebuilt when its curves change.
struct Surface {
  static constexpr std::string_view kTypeName = "document.Surface";
  geom::NurbsSurface surface;
  std::string construction;       // "ruled", "loft", "sweep", "t_type", "coons", "extrude", "imported"
  std::vector<ObjectId> sources;  // the curves it was made from
  nlohmann::json parameters = nlohmann::json::object();
};

// A guide line or a known structure (a wheel, the ground line...).
struct Guide {
  static constexpr std::string_view kTypeName = "document.Guide";
  std::string shape;  // "line", "polyline", "box", ...
  std::vector<geom::Vec3> points;
};

// A mirrored twin: the object drawn on the other side of the car's centre plane.
struct MirrorTwin {
  static constexpr std::string_view kTypeName = "document.MirrorTwin";
  ObjectId twin = 0;
};

// Document-wide state.
struct Settings {
  ObjectId active_layer = 0;
  bool mirror = false;
  glm::dmat4 workspace{1.0};  // document -> screen frame (scale, move, rotate by the 3D mouse)
};

class Document {
 public:
  explicit Document(ecs::Registry& registry) : registry_(registry) {}

  ObjectId allocate_id() { return next_id_++; }
  ObjectId next_id() const { return next_id_; }

  // Creates or replaces the object described by `object` (which holds "id"
  // and "kind"). Unknown fields go to DocObject::extra; an unknown kind is kept
  // whole. Errors name the object and the field.
  Status put(const nlohmann::json& object);
  void erase(ObjectId id);
  bool contains(ObjectId id) const { return entities_.contains(id); }
  std::optional<nlohmann::json> get(ObjectId id) const;
  ecs::Entity entity(ObjectId id) const;
  std::vector<ObjectId> ids() const;  // ascending
  std::size_t size() const { return entities_.size(); }

  const Settings& settings() const { return settings_; }
  nlohmann::json settings_json() const;
  Status set_settings(const nlohmann::json& j);

  // {"next_id":..,"settings":{..},"objects":[..]} in id order.
  nlohmann::json to_json() const;
  // Replaces everything. Damaged objects are skipped and reported in
  // `problems` (their raw JSON is kept aside so a re-save does not lose them).
  Status from_json(const nlohmann::json& j, std::vector<std::string>* problems = nullptr);
  void clear();

  // FNV-1a of the canonical JSON (keys sorted, next_id left out): equal
  // documents hash equal.
  std::uint64_t hash() const;

  ecs::Registry& registry() { return registry_; }
  const ecs::Registry& registry() const { return registry_; }

 private:
  ecs::Registry& registry_;
  std::unordered_map<ObjectId, ecs::Entity> entities_;
  Settings settings_;
  ObjectId next_id_ = 1;
  std::vector<nlohmann::json> damaged_;  // objects that could not be read, written back verbatim
};

// JSON of pen samples: [[t, x, y, z, qw, qx, qy, qz], ...].
nlohmann::json samples_to_json(const std::vector<PenSample>& samples);

// JSON of geometry (shared with export and tests).
nlohmann::json curve_to_json(const geom::NurbsCurve& c);
Result<geom::NurbsCurve> curve_from_json(const nlohmann::json& j, const std::string& what);
nlohmann::json surface_to_json(const geom::NurbsSurface& s);
Result<geom::NurbsSurface> surface_from_json(const nlohmann::json& j, const std::string& what);

}  // namespace spatial::document
