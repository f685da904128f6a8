#include "game/document/document.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "game/document/object_fields.h"
#include "game/document/object_kind.h"
#include "game/document/packed_doubles.h"

namespace spatial::document {

using nlohmann::json;
using namespace fields;

json samples_to_json(const std::vector<PenSample>& s) {
  json out(json::value_t::array);
  auto& a = out.get_ref<json::array_t&>();
  a.reserve(s.size());
  for (const PenSample& p : s)
    a.push_back(number_row({p.t, p.position.x, p.position.y, p.position.z, p.orientation.w, p.orientation.x,
                            p.orientation.y, p.orientation.z}));
  return out;
}

json curve_to_json(const geom::NurbsCurve& c) {
  json j = {{"degree", c.degree}, {"knots", c.knots}, {"points", vec3s_json(c.points)}};
  if (c.rational()) j["weights"] = c.weights;
  return j;
}

Result<geom::NurbsCurve> curve_from_json(const json& j, const std::string& what) {
  try {
    geom::NurbsCurve c;
    if (!j.is_object() || !j.contains("degree") || !j["degree"].is_number_integer())
      throw ReadError(what + ".degree must be an integer");
    c.degree = j["degree"].get<int>();
    c.knots = doubles(j.value("knots", json::array()), what + ".knots");
    c.points = vec3s(j.value("points", json::array()), what + ".points");
    if (j.contains("weights")) c.weights = doubles(j["weights"], what + ".weights");
    if (Status s = geom::validate(c, what); !s) return s.error();
    return c;
  } catch (const ReadError& e) {
    return make_error(e.what());
  }
}

json surface_to_json(const geom::NurbsSurface& s) {
  json j = {{"degree_u", s.degree_u}, {"degree_v", s.degree_v}, {"count_u", s.count_u},          {"count_v", s.count_v},
            {"knots_u", s.knots_u},   {"knots_v", s.knots_v},   {"points", vec3s_json(s.points)}};
  if (s.rational()) j["weights"] = s.weights;
  return j;
}

Result<geom::NurbsSurface> surface_from_json(const json& j, const std::string& what) {
  try {
    geom::NurbsSurface s;
    auto integer = [&](const char* k) {
      if (!j.contains(k) || !j[k].is_number_integer()) throw ReadError(what + "." + k + " must be an integer");
      return j[k].get<int>();
    };
    s.degree_u = integer("degree_u");
    s.degree_v = integer("degree_v");
    s.count_u = integer("count_u");
    s.count_v = integer("count_v");
    s.knots_u = doubles(j.value("knots_u", json::array()), what + ".knots_u");
    s.knots_v = doubles(j.value("knots_v", json::array()), what + ".knots_v");
    s.points = vec3s(j.value("points", json::array()), what + ".points");
    if (j.contains("weights")) s.weights = doubles(j["weights"], what + ".weights");
    if (Status st = geom::validate(s, what); !st) return st.error();
    return s;
  } catch (const ReadError& e) {
    return make_error(e.what());
  }
}

ecs::Entity Document::entity(ObjectId id) const {
  auto it = entities_.find(id);
  return it == entities_.end() ? ecs::Entity{} : it->second;
}

namespace {

// The fields every kind shares, as Document::get writes them.
json common_json(const DocObject& obj, const LayerRef* layer, const Style* style, const MirrorTwin* twin) {
  json j = obj.extra;
  j["id"] = obj.id;
  j["kind"] = obj.kind;
  if (layer) j["layer"] = layer->layer;
  if (style)
    j["style"] = {{"colour", {style->colour[0], style->colour[1], style->colour[2], style->colour[3]}},
                  {"width_mm", style->width_mm}};
  if (twin) {
    j["mirror_twin"] = twin->twin;
    // Only a plane other than the default is written: links of the centre plane read as before.
    if (twin->plane != kDefaultMirrorPlane) j["mirror_plane"] = {twin->plane[0], twin->plane[1], twin->plane[2], twin->plane[3]};
  }
  return j;
}

// An object as it was when Document::state captured it: its JSON made when
// first read (ObjectState::stored), compared by fingerprint before that.
class CapturedObject final : public JsonSource {
 public:
  CapturedObject(const ecs::Registry& r, ecs::Entity e, const ObjectKind& kind)
      : obj_(r.get<DocObject>(e)), fields_(kind.capture(r, e)) {
    if (const auto* l = r.try_get<LayerRef>(e)) layer_ = *l;
    if (const auto* s = r.try_get<Style>(e)) style_ = *s;
    if (const auto* t = r.try_get<MirrorTwin>(e)) twin_ = *t;
    Fingerprint f;
    f.add(std::uint64_t{obj_.id}).add(std::string_view(obj_.kind)).add(fields_.fingerprint);
    if (!obj_.extra.empty()) f.add(obj_.extra);
    f.add(std::uint64_t{layer_ ? layer_->layer + 1 : 0});
    if (style_) {
      for (float c : style_->colour) f.add(static_cast<double>(c));
      f.add(style_->width_mm);
    }
    if (twin_) {
      f.add(std::uint64_t{twin_->twin});
      for (double p : twin_->plane) f.add(p);
    }
    fingerprint_ = f.value();
  }
  Result<json> read(std::int64_t) const override {
    json j = common_json(obj_, layer_ ? &*layer_ : nullptr, style_ ? &*style_ : nullptr, twin_ ? &*twin_ : nullptr);
    fields_.write(j);
    return j;
  }
  std::optional<std::uint64_t> fingerprint(std::int64_t) const override { return fingerprint_; }
  bool dropped_once_read() const override { return true; }

 private:
  DocObject obj_;
  std::optional<LayerRef> layer_;
  std::optional<Style> style_;
  std::optional<MirrorTwin> twin_;
  CapturedFields fields_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace

ObjectState Document::state(ObjectId id) const {
  if (const auto it = states_.find(id); it != states_.end()) return it->second;
  const ecs::Entity e = entity(id);
  if (!registry_.valid(e)) return nullptr;
  // A kind that can copy its components: the JSON is made only if it is needed (a
  // drag's frames that are written, undo, the file); otherwise it is made now.
  ObjectState s;
  if (const ObjectKind* kind = ObjectKinds::find(registry_.get<DocObject>(e).kind); kind && kind->capture)
    s = ObjectState::stored(std::make_shared<CapturedObject>(registry_, e, *kind), 0);
  else
    s = ObjectState(*get(id));
  states_.emplace(id, s);
  return s;
}

void Document::erase(ObjectId id) {
  states_.erase(id);
  auto it = entities_.find(id);
  if (it == entities_.end()) return;
  registry_.destroy(it->second);
  entities_.erase(it);
}

void Document::clear() {
  for (auto& [id, e] : entities_) registry_.destroy(e);
  entities_.clear();
  states_.clear();
  settings_ = {};
  next_id_ = 1;
  damaged_.clear();
  // A new session (and, until a file says otherwise, a new document): the random source stays.
  site_ = block_ = counter_ = session_block_ = 0;
  block_recorded_ = false;
  used_blocks_.clear();
}

// --- ids (document.h, "Object ids") ------------------------------------------

std::uint64_t Document::draw(std::uint64_t lo, std::uint64_t hi) {
  if (!rng_) {
    std::random_device device;
    rng_.emplace((std::uint64_t{device()} << 32) ^ device());
  }
  return std::uniform_int_distribution<std::uint64_t>(lo, hi)(*rng_);
}

void Document::seed_ids(std::uint64_t seed) { rng_.emplace(seed); }

void Document::open_block() {
  constexpr std::uint64_t kMaxWriter = (std::uint64_t{1} << kIdWriterBits) - 1;
  for (int tries = 0;; ++tries) {
    // A site whose writers are (nearly) all used up, after 2 million sessions, gives way to another.
    if (site_ == 0 || tries == 64) site_ = draw(1, kMaxSite), tries = 0;
    const std::uint64_t block = (site_ << kIdWriterBits) | draw(0, kMaxWriter);
    if (used_blocks_.contains(block) || block == block_) continue;
    block_ = block;
    counter_ = 0;
    block_recorded_ = false;
    if (session_block_ == 0) session_block_ = block;
    return;
  }
}

ObjectId Document::allocate_id() {
  for (;;) {
    if (block_ == 0 || (counter_ >> kIdCounterBits) != 0) open_block();
    if (!block_recorded_) used_blocks_.insert(block_), block_recorded_ = true;
    const ObjectId id = (block_ << kIdCounterBits) | counter_++;
    if (contains(id)) continue;  // only a hand-made file could hold it: skipped
    next_id_ = std::max(next_id_, id + 1);
    return id;
  }
}

std::uint64_t Document::session_block() {
  if (session_block_ == 0) open_block();
  return session_block_;
}

void Document::note_id(ObjectId id) {
  next_id_ = std::max(next_id_, id + 1);
  const std::uint64_t block = id_block(id);
  if (id < kFirstSitedId || id_site(id) > kMaxSite) return;  // the old ids (site 0), and 2^53 itself
  used_blocks_.insert(block);
  // An id from elsewhere (a file, a journal) ahead of the open block's counter: that block is
  // no longer this session's alone, so the next id comes from a fresh one.
  if (block == block_ && (id & ((ObjectId{1} << kIdCounterBits) - 1)) >= counter_) block_ = 0;
}

std::vector<ObjectId> Document::ids() const {
  std::vector<ObjectId> out;
  out.reserve(entities_.size());
  for (const auto& [id, e] : entities_) out.push_back(id);
  std::sort(out.begin(), out.end());
  return out;
}

Status Document::put(const json& in) {
  if (!in.is_object() || !in.contains("id") || !is_id(in["id"]) || !in.contains("kind") || !in["kind"].is_string())
    return make_error("object: needs an \"id\" (a whole number from 1 to 2^53) and a string \"kind\"");
  const ObjectId id = in["id"].get<ObjectId>();
  if (id == 0) return make_error("object: id 0 is reserved");
  const std::string kind = in["kind"];
  const std::string what = kind + " " + std::to_string(id);
  json rest = in;
  rest.erase("id");
  rest.erase("kind");
  // Parse everything first, so a damaged object changes nothing.
  DocObject obj{id, kind, json::object()};
  std::optional<LayerRef> layer_ref;
  std::optional<Style> style;
  std::optional<MirrorTwin> twin;
  PutComponents put_kind;
  // A registered kind (object_kind.h) reads the common fields, then its own; another is kept whole.
  const ObjectKind* known = ObjectKinds::find(kind);
  try {
    if (known) {
      if (auto it = rest.find("layer"); it != rest.end()) {
        if (!is_id(*it)) throw ReadError(what + ".layer must be an object id");
        layer_ref = LayerRef{it->get<ObjectId>()};
        rest.erase(it);
      }
      if (auto it = rest.find("style"); it != rest.end()) {
        Style s;
        const json& c = it->value("colour", json::array({0.1, 0.1, 0.1, 1.0}));
        if (!c.is_array() || c.size() != 4) throw ReadError(what + ".style.colour must be [r, g, b, a]");
        for (std::size_t k = 0; k < 4; ++k) s.colour[k] = static_cast<float>(num(c[k], what + ".style.colour"));
        s.width_mm = num(it->value("width_mm", json(1.0)), what + ".style.width_mm");
        style = s;
        rest.erase(it);
      }
      if (auto it = rest.find("mirror_twin"); it != rest.end()) {
        if (!is_id(*it)) throw ReadError(what + ".mirror_twin must be an object id");
        twin = MirrorTwin{it->get<ObjectId>()};
        rest.erase(it);
        if (auto p = rest.find("mirror_plane"); p != rest.end()) {
          // [nx, ny, nz, d]: a normal that is not zero, d within the document's bounds.
          if (!p->is_array() || p->size() != 4) throw ReadError(what + ".mirror_plane must be [nx, ny, nz, d]");
          for (std::size_t k = 0; k < 4; ++k) twin->plane[k] = bounded((*p)[k], what + ".mirror_plane");
          if (twin->plane[0] == 0.0 && twin->plane[1] == 0.0 && twin->plane[2] == 0.0)
            throw ReadError(what + ".mirror_plane has a zero normal");
          rest.erase(p);
        }
      }
      put_kind = known->read(rest, what);
    }
  } catch (const ReadError& e) {
    return make_error(e.what());
  }
  // What is kept as JSON is plain JSON (a packed array from the loader in an unknown field: made plain).
  if (!unpack_doubles(rest)) return make_error(what + ": holds bytes that are not numbers");
  obj.extra = std::move(rest);
  states_.erase(id);
  // An existing object keeps its entity: its components are replaced, those it no longer has removed.
  const auto found = entities_.find(id);
  const ecs::Entity e = found != entities_.end() ? found->second : registry_.create();
  if (found != entities_.end())  // another kind than it was: the old kind's components go
    if (const std::string& was = registry_.get<DocObject>(e).kind; was != kind)
      if (const ObjectKind* before = ObjectKinds::find(was)) before->remove(registry_, e);
  auto set = [&](auto& component) {
    using C = typename std::remove_reference_t<decltype(component)>::value_type;
    if (component)
      registry_.emplace<C>(e, std::move(*component));
    else
      registry_.remove<C>(e);
  };
  registry_.emplace<DocObject>(e, std::move(obj));
  set(layer_ref);
  set(style);
  set(twin);
  if (put_kind) put_kind(registry_, e);
  entities_[id] = e;
  note_id(id);
  return {};
}

std::optional<json> Document::get(ObjectId id) const {
  const ecs::Entity e = entity(id);
  if (!registry_.valid(e)) return std::nullopt;
  const DocObject& obj = registry_.get<DocObject>(e);
  json j = common_json(obj, registry_.try_get<LayerRef>(e), registry_.try_get<Style>(e), registry_.try_get<MirrorTwin>(e));
  if (const ObjectKind* kind = ObjectKinds::find(obj.kind)) kind->write(registry_, e, j);
  return j;
}

json Document::settings_json() const {
  json w = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) w.push_back(settings_.workspace[c][r]);
  return {{"active_layer", settings_.active_layer}, {"mirror", settings_.mirror}, {"workspace", w}};
}

Status Document::set_settings(const json& j) {
  Settings s;
  try {
    if (!j.is_object()) throw ReadError("settings must be an object");
    if (auto it = j.find("active_layer"); it != j.end()) {
      if (!is_id(*it)) throw ReadError("settings.active_layer must be an object id");
      s.active_layer = it->get<ObjectId>();
    }
    if (auto it = j.find("mirror"); it != j.end()) {
      if (!it->is_boolean()) throw ReadError("settings.mirror must be true or false");
      s.mirror = it->get<bool>();
    }
    if (auto it = j.find("workspace"); it != j.end()) {
      if (!it->is_array() || it->size() != 16) throw ReadError("settings.workspace must be 16 numbers (column-major)");
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          s.workspace[c][r] = num((*it)[static_cast<std::size_t>(c * 4 + r)], "settings.workspace");
    }
  } catch (const ReadError& e) {
    return make_error(e.what());
  }
  settings_ = s;
  return {};
}

json Document::header_json() const {
  json j = {{"next_id", next_id_}, {"settings", settings_json()}};
  if (site_ != 0) j["site"] = site_;
  if (!used_blocks_.empty()) j["id_blocks"] = used_blocks_;
  return j;
}

json Document::to_json() const {
  json objects = json::array();
  for (ObjectId id : ids()) objects.push_back(*get(id));
  for (const json& d : damaged_) objects.push_back(d);
  json j = header_json();
  j["objects"] = std::move(objects);
  return j;
}

Status Document::from_json(const json& j, std::vector<std::string>* problems) {
  if (!j.is_object()) return make_error("document: not an object");
  clear();
  if (auto it = j.find("settings"); it != j.end())
    if (Status s = set_settings(*it); !s && problems) problems->push_back(s.error().message);
  const auto problem = [&](std::string text) {
    if (problems) problems->push_back(std::move(text));
  };
  // The id state (document.h, "Object ids"); a damaged one is replaced by fresh draws, which
  // still never meet an id the document holds.
  const auto whole_in = [](const json& v, std::uint64_t lo, std::uint64_t hi) {
    return v.is_number_unsigned()  ? v.get<std::uint64_t>() >= lo && v.get<std::uint64_t>() <= hi
           : v.is_number_integer() ? v.get<std::int64_t>() >= 0 && std::uint64_t(v.get<std::int64_t>()) >= lo &&
                                         std::uint64_t(v.get<std::int64_t>()) <= hi
                                   : false;
  };
  if (auto it = j.find("site"); it != j.end()) {
    if (whole_in(*it, 1, kMaxSite))
      site_ = it->get<std::uint64_t>();
    else
      problem("site " + it->dump() + " is not a site (a whole number from 1 to " + std::to_string(kMaxSite) +
              "); new objects get a new one");
  }
  if (auto it = j.find("id_blocks"); it != j.end()) {
    constexpr std::uint64_t kLowest = id_block(kFirstSitedId), kHighest = (std::uint64_t{1} << kIdBlockBits) - 1;
    bool bad = !it->is_array();
    for (std::size_t k = 0; !bad && k < it->size(); ++k) {
      if (whole_in((*it)[k], kLowest, kHighest))
        used_blocks_.insert((*it)[k].get<std::uint64_t>());
      else
        bad = true;
    }
    if (bad)
      problem("id_blocks must be a list of id blocks (whole numbers from 2^21 to 2^37 - 1); the rest is skipped");
  }
  if (auto it = j.find("objects"); it != j.end()) {
    if (!it->is_array()) problem("objects must be a list; none were loaded (the file is left as it is until saved)");
    std::unordered_map<ObjectId, std::size_t> first_index;
    for (std::size_t i = 0; it->is_array() && i < it->size(); ++i) {
      const json& o = (*it)[i];
      const std::string where = "objects[" + std::to_string(i) + "]";
      if (o.is_object() && o.contains("id") && is_id(o["id"])) {
        const ObjectId id = o["id"].get<ObjectId>();
        if (auto [at, fresh] = first_index.emplace(id, i); !fresh) {
          // Never replace the first: keep the second aside, written back as it is.
          problem(where + ": id " + std::to_string(id) + " is also used by objects[" + std::to_string(at->second) +
                  "]; this one is kept aside unchanged (not shown) and written back at the next save");
          damaged_.push_back(o);
          note_id(id);
          continue;
        }
      }
      put_loaded(o, where, problems);
    }
  }
  if (auto it = j.find("next_id"); it != j.end()) {
    if (is_id(*it))
      next_id_ = std::max(next_id_, it->get<ObjectId>());
    else
      problem("next_id " + it->dump() + " is not an id (a whole number up to 2^53); new objects are numbered from " +
              std::to_string(next_id_));
  }
  return {};
}

void Document::put_loaded(const json& o, const std::string& where, std::vector<std::string>* problems) {
  const auto problem = [&](std::string text) {
    if (problems) problems->push_back(std::move(text));
  };
  if (o.is_object() && o.contains("id") && is_id(o["id"]) && o.value("kind", json()) == kLayer)
    for (const char* key : {"name", "visible", "locked"})
      if (auto f = o.find(key); f != o.end() && (key[0] == 'n' ? !f->is_string() : !f->is_boolean()))
        problem(where + " (layer " + std::to_string(o["id"].get<ObjectId>()) + "): \"" + key + "\" must be " +
                (key[0] == 'n' ? "a string" : "true or false") + ", not " + f->dump() + "; " +
                (key[0] == 'n' ? "the layer is unnamed" : key[0] == 'v' ? "the layer is shown" : "the layer is unlocked"));
  if (Status s = put(o); !s) {
    problem(where + ": " + s.error().message);
    json kept = o;  // as it came, in plain JSON
    (void)unpack_doubles(kept);
    damaged_.push_back(std::move(kept));
    if (o.is_object() && o.contains("id") && is_id(o["id"])) note_id(o["id"].get<ObjectId>());  // never made again
  }
}

void Document::load_object(const json& o, const std::string& where, std::vector<std::string>* problems) {
  if (o.is_object() && o.contains("id") && is_id(o["id"]) && contains(o["id"].get<ObjectId>())) {
    if (problems)
      problems->push_back(where + ": id " + std::to_string(o["id"].get<ObjectId>()) +
                          " is already loaded; this one is kept aside unchanged (not shown) and written back at the "
                          "next save");
    damaged_.push_back(o);
    return;
  }
  put_loaded(o, where, problems);
}

std::uint64_t Document::hash() const {
  // The content only: next_id, site and id_blocks are the id allocation's
  // state (it never goes back, so ids stay unique across undo and branches)
  // and are left out.
  json j = to_json();
  j.erase("next_id");
  j.erase("site");
  j.erase("id_blocks");
  const std::string text = j.dump();
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace spatial::document
