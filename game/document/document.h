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
// An object keeps its entity for as long as it exists: put() on an existing
// id replaces its components on the same entity, and patch() edits one
// component in place, so whatever refers to the entity (its drawables, a
// selection) stays valid across edits, undo and redo.
//
// Not thread-safe: the document is changed on the main thread, between frames
// or in the interaction phase's command sync point.
#include <array>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/core/result.h"
#include "engine/ecs/registry.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"
#include "game/document/object_state.h"

namespace spatial::document {

using ObjectId = std::uint64_t;  // 0 = none
// The largest id: 2^53, so every id is exact in a double (JSON readers in
// other tools) and the id counter can never wrap. Larger ids are refused.
inline constexpr ObjectId kMaxObjectId = ObjectId{1} << 53;

// Object ids are unique across sessions and sites, so two journals, or two
// walls' copies of one document, can later be merged without renumbering
// anything. A new id is
//
//   bits 52..37  the site: a random number in [1, 65535] chosen once per
//                document (at its first new id) and kept in its file ("site");
//   bits 36..16  the writer: a random number chosen by each session (a
//                Document from its construction or load to the next load)
//                when it first makes an id;
//   bits 15..0   a counter, from 0.
//
// Site and writer together (id >> 16) are an id *block* of 65,536 ids; a
// session that uses all of its block opens another. The blocks a document
// has used (made or seen: every object put, by a command, undo, redo or the
// journal, marks its block) are kept in its file ("id_blocks") and never
// drawn again, so within one document and its history a new id can never
// repeat an old one. Between copies edited at the same time the writers are
// drawn independently: two sessions on copies of one document share a block
// with a chance of 1 in 2^21, on different documents 1 in 2^37.
//
// Every new id is at least 2^37 and below 2^53. The ids of documents made
// before this scheme (a counter from 1) are all below 2^37 (site 0): they
// load and keep their ids, and never meet a new one. The draws come from
// std::random_device, or from seed_ids() where the same input must give the
// same document (replays, tests).
inline constexpr int kIdCounterBits = 16, kIdWriterBits = 21, kIdSiteBits = 16;
inline constexpr std::uint64_t kIdBlockBits = kIdWriterBits + kIdSiteBits;  // id >> kIdCounterBits
inline constexpr std::uint64_t kMaxSite = (std::uint64_t{1} << kIdSiteBits) - 1;
inline constexpr ObjectId kFirstSitedId = ObjectId{1} << (kIdCounterBits + kIdWriterBits);  // 2^37
// The block (site and writer) of an id: id >> 16; 0..2^21-1 are the old ids' (site 0).
constexpr std::uint64_t id_block(ObjectId id) { return id >> kIdCounterBits; }
constexpr std::uint64_t id_site(ObjectId id) { return id >> (kIdCounterBits + kIdWriterBits); }

// The plane a mirror twin link made before links kept their plane is taken
// to be: the car package's centre plane X = -30 mm (workbench::CarPackage's
// default; n.x = d).
inline constexpr std::array<double, 4> kDefaultMirrorPlane{1.0, 0.0, 0.0, -30.0};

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
  // How far the B-spline may stray from the samples (JSON "fit_tolerance_mm";
  // what the pieces the eraser leaves are fitted with). Absent in documents
  // from before it was kept: 0.5 mm.
  std::optional<double> fit_tolerance_mm;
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
  // The degree asked of the interpolation (JSON "degree"; a drag of a passage
  // point interpolates again with it): the curve's own is lower while it has
  // fewer points. Absent in older documents: 3.
  std::optional<int> degree;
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
  std::optional<std::string> name;  // an imported structure's (its file's name: guide.import_obj)
};

// A mirrored twin: the object drawn on the other side of the car's centre
// plane, and that plane ([nx, ny, nz, d], n.x = d; JSON "mirror_twin" and
// "mirror_plane"). The commands keep a linked pair mirrored: whatever a
// command changes of one, the same transaction rewrites the other as its
// mirror image about `plane`; erasing one erases the other (editor.h).
struct MirrorTwin {
  static constexpr std::string_view kTypeName = "document.MirrorTwin";
  ObjectId twin = 0;
  std::array<double, 4> plane = kDefaultMirrorPlane;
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

  // A new id (see "Object ids" above): never one this document holds or has
  // used. Choosing the site and the session's writer when it first needs them.
  ObjectId allocate_id();
  // One more than the largest id this document has held or made (written to
  // the file as "next_id", for older versions, which count on from it).
  ObjectId next_id() const { return next_id_; }
  // The document's site (0 until its first new id or a file that has one).
  std::uint64_t site() const { return site_; }
  // This session's first id block (opened if it has none yet): a number no
  // other session of this document has, for what must be unique to the
  // session (the editor's merge-key prefix).
  std::uint64_t session_block();
  // The random draws (site, writers) from `seed` from now on: the same
  // commands then make the same ids (replays, tests). Kept across loads.
  void seed_ids(std::uint64_t seed);

  // Creates or replaces the object described by `object` (which holds "id"
  // and "kind"). Unknown fields go to DocObject::extra; an unknown kind is kept
  // whole. Errors name the object and the field.
  Status put(const nlohmann::json& object);
  // Edits component C of object `id` in place (the entity and its other
  // components stay as they are): false if there is no such object or it has
  // no C. For commands, through Transaction::patch (which records the change);
  // the edit must leave C valid (what put() would accept).
  template <class C, class F>
  bool patch(ObjectId id, F&& edit) {
    const auto it = entities_.find(id);
    if (it == entities_.end()) return false;
    C* component = registry_.try_get<C>(it->second);
    if (!component) return false;
    states_.erase(id);
    edit(*component);
    return true;
  }
  // Edits object `id`'s components through `edit(registry, entity)` (any of
  // them: a mirror twin rewritten typed); false if there is no such object.
  // The edit must leave the object valid (what put() would accept).
  template <class F>
  bool patch_entity(ObjectId id, F&& edit) {
    const auto it = entities_.find(id);
    if (it == entities_.end()) return false;
    states_.erase(id);
    edit(registry_, it->second);
    return true;
  }
  // The object's JSON (get()) as a shared immutable state, null if there is
  // no such object. Made once per change of the object and kept until the
  // next: a drag's frame finds its before-state made already (the last
  // frame's after).
  ObjectState state(ObjectId id) const;
  void erase(ObjectId id);
  bool contains(ObjectId id) const { return entities_.contains(id); }
  std::optional<nlohmann::json> get(ObjectId id) const;
  ecs::Entity entity(ObjectId id) const;
  std::vector<ObjectId> ids() const;  // ascending
  std::size_t size() const { return entities_.size(); }

  const Settings& settings() const { return settings_; }
  nlohmann::json settings_json() const;
  Status set_settings(const nlohmann::json& j);

  // to_json() without "objects": what the file keeps about the document besides its objects.
  nlohmann::json header_json() const;
  // {"next_id":..,"site":..,"id_blocks":[..],"settings":{..},"objects":[..]}, objects in id order.
  nlohmann::json to_json() const;
  // Replaces everything. Damaged objects are skipped and reported in
  // `problems` (their raw JSON is kept aside so a re-save does not lose them).
  Status from_json(const nlohmann::json& j, std::vector<std::string>* problems = nullptr);
  // One more object of a load, for loaders that read objects one at a time
  // (the document database): put, or, when it cannot be read or its id is
  // taken, kept aside as damaged (written back as it came) with a problem in
  // `problems` that `where` names.
  void load_object(const nlohmann::json& object, const std::string& where, std::vector<std::string>* problems);
  void clear();

  // FNV-1a of the canonical JSON (keys sorted, next_id, site and id_blocks
  // left out): equal documents hash equal.
  std::uint64_t hash() const;

  ecs::Registry& registry() { return registry_; }
  const ecs::Registry& registry() const { return registry_; }

 private:
  ecs::Registry& registry_;
  std::unordered_map<ObjectId, ecs::Entity> entities_;
  mutable std::unordered_map<ObjectId, ObjectState> states_;  // state()'s
  void note_id(ObjectId id);  // an id the document holds or made: next_id_, the used blocks
  void put_loaded(const nlohmann::json& object, const std::string& where, std::vector<std::string>* problems);
  std::uint64_t draw(std::uint64_t lo, std::uint64_t hi);  // uniform in [lo, hi]
  void open_block();
  Settings settings_;
  ObjectId next_id_ = 1;
  std::uint64_t site_ = 0;               // 0: not chosen yet
  std::uint64_t block_ = 0;              // the block new ids come from (0: none open)
  std::uint64_t counter_ = 0;            // the next id's low bits in block_
  bool block_recorded_ = false;          // block_ is in used_blocks_ (once it made an id)
  std::uint64_t session_block_ = 0;      // this session's first block
  std::set<std::uint64_t> used_blocks_;  // blocks (>= 2^21) made or seen; never drawn again
  std::optional<std::mt19937_64> rng_;   // seeded from std::random_device at the first draw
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
