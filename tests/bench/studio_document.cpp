#include "tests/bench/studio_document.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <random>

#include "engine/core/assert.h"

namespace spatial::bench {

using document::Editor;
using document::ObjectId;
using nlohmann::json;

namespace {

class Studio {
 public:
  Studio(Editor& editor, const StudioOptions& o) : editor_(editor), o_(o), rng_(o.seed) {}

  void run() {
    editor_.document().seed_ids(o_.seed);
    for (const char* name : {"proportions", "surfaces", "details"})
      layers_.push_back(exec("layer.create", {{"name", name}}).created.at(0));
    exec("layer.set_active", {{"layer", layers_[0]}});
    guides();
    while (editor_.document().size() < static_cast<std::size_t>(o_.objects)) {
      mirror_ = (made_ / 150) % 2 == 1;  // mirror drawing on for every other stretch of work
      const double r = uniform(0.0, 1.0);
      if (r < 0.55) stroke();
      else if (r < 0.70) ribbon();
      else if (r < 0.74) surface();
      else if (r < 0.78) drag_surface();
      else if (r < 0.82) drag_curve();
      else if (r < 0.86) move_or_copy();
      else if (r < 0.88) mirror_old();
      else if (r < 0.93) undo_redo();
      else if (r < 0.95) branch();
      else if (r < 0.97) toggle_layer();
      else recolour();
    }
    for (ObjectId l : layers_) exec("layer.set_visible", {{"layer", l}, {"visible", true}});
  }

 private:
  Editor::Executed exec(const char* command, const json& params, const std::string& key = {}) {
    clock_ += uniform(0.5, 4.0);
    const json plane = mirror_ ? json({1.0, 0.0, 0.0, 0.0}) : json();
    auto r = editor_.execute(command, params, key, clock_, plane);
    SPATIAL_ASSERT(static_cast<bool>(r), std::string("the studio's generator: ") + command +
                                             " refused: " + (r ? std::string() : r.error().message));
    ++made_;
    return *r;
  }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(rng_); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool alive(ObjectId id) { return editor_.document().contains(id); }
  // A live id of the list, the recent ones likelier; 0 if none lives.
  ObjectId pick(const std::vector<ObjectId>& ids) {
    for (int tries = 0; tries < 20 && !ids.empty(); ++tries) {
      const double u = uniform(0.0, 1.0);
      const auto k = static_cast<std::size_t>((1.0 - u * u) * static_cast<double>(ids.size() - 1) + 0.5);
      if (alive(ids[k])) return ids[k];
    }
    return 0;
  }

  // A momentum walk: velocity relaxes towards a drifting mean (mm/s), 90 Hz, some samples dropped.
  json walk(int n, std::vector<double>* speeds = nullptr) {
    glm::dvec3 p(uniform(0.0, 4200.0), uniform(-900.0, 900.0), uniform(0.0, 1400.0));
    glm::dvec3 v = glm::dvec3(normal(), normal(), 0.4 * normal()) * uniform(50.0, 700.0);
    const glm::dvec3 mean = v;
    glm::dquat q = glm::normalize(glm::dquat(normal(), normal(), normal(), normal()));
    json out = json::array();
    double t = clock_;
    for (int k = 0; k < n; ++k) {
      const double dt = (rng_() % 23 == 0 ? 2.0 : 1.0) / 90.0;  // a dropped sample now and then
      v += 1.8 * (mean - v) * dt + 350.0 * std::sqrt(dt) * glm::dvec3(normal(), normal(), normal());
      p += v * dt;
      q = glm::normalize(q * glm::dquat(1.0, 0.01 * normal(), 0.01 * normal(), 0.01 * normal()));
      t += dt;
      out.push_back({t, p.x, p.y, p.z, q.w, q.x, q.y, q.z});
      if (speeds) speeds->push_back(glm::length(v));
    }
    clock_ = t;
    return out;
  }
  int length() { return static_cast<int>(std::round(std::exp(uniform(std::log(8.0), std::log(1200.0))))); }

  void stroke() {
    auto r = exec("stroke.draw", {{"samples", walk(length())}, {"tolerance_mm", uniform(0.2, 2.0)}});
    strokes_.insert(strokes_.end(), r.created.begin(), r.created.end());
  }
  void ribbon() {
    std::vector<double> speeds;
    const json samples = walk(std::max(4, length() / 2), &speeds);
    json widths = json::array();
    for (double s : speeds) widths.push_back(std::clamp(4.0 + 0.05 * s, 2.0, 120.0));
    auto r = exec("ribbon.draw", {{"samples", samples}, {"widths_mm", widths}});
    ribbons_.insert(ribbons_.end(), r.created.begin(), r.created.end());
  }
  void guides() {
    exec("guide.create", {{"shape", "box"}, {"points", {{0, -900, 0}, {4200, 900, 1400}}}});
    for (int k = 0; k < 6; ++k) {
      json pts = json::array();
      for (int i = 0; i < 12; ++i) pts.push_back({350.0 * i, 0.0, 300.0 + 40.0 * k + 20.0 * std::sin(i * 0.7)});
      exec("guide.create", {{"shape", "polyline"}, {"points", pts}});
    }
  }
  // A loft through 6..12 sections of 8..14 points: a big control net.
  void surface() {
    const int sections = integer(6, 12), points = integer(8, 14);
    const glm::dvec3 at(uniform(0.0, 3500.0), uniform(-700.0, 700.0), uniform(200.0, 1200.0));
    const double span = uniform(300.0, 1500.0), depth = uniform(150.0, 600.0);
    json curves = json::array();
    const bool mirror = mirror_;
    mirror_ = false;  // sections are construction curves: not mirrored
    for (int s = 0; s < sections; ++s) {
      json pts = json::array();
      for (int i = 0; i < points; ++i) {
        const double u = static_cast<double>(i) / (points - 1);
        pts.push_back({at.x + span * s / (sections - 1), at.y + depth * (u - 0.5),
                       at.z + 80.0 * std::sin(3.1 * u + 0.4 * s) + 5.0 * normal()});
      }
      const ObjectId c = exec("curve.create", {{"points", pts}}).created.at(0);
      curves_.push_back(c);
      curves.push_back(c);
    }
    mirror_ = mirror;
    auto r = exec("surface.create_loft", {{"curves", curves}, {"layer", layers_[1]}});
    surfaces_.insert(surfaces_.end(), r.created.begin(), r.created.end());
  }
  // A 3-6 s drag at 60 Hz: one undo step.
  void drag_surface() {
    const ObjectId s = pick(surfaces_);
    if (s == 0) return surface();
    const auto& ns = editor_.document().registry().get<document::Surface>(editor_.document().entity(s)).surface;
    const int i = integer(0, ns.count_u - 1), j = integer(0, ns.count_v - 1);
    const glm::dvec3 p0 = ns.point(i, j), d(normal(), normal(), normal());
    const std::string key = "studio-drag-" + std::to_string(made_);
    const int frames = integer(180, 360);
    for (int f = 0; f < frames; ++f)
      exec("surface.move_point", {{"surface", s}, {"i", i}, {"j", j}, {"position", {p0.x + 0.3 * f * d.x,
                                    p0.y + 0.3 * f * d.y, p0.z + 0.3 * f * d.z}}}, key);
  }
  void drag_curve() {
    const ObjectId c = pick(curves_);
    if (c == 0) return stroke();
    const auto& curve = editor_.document().registry().get<document::Curve>(editor_.document().entity(c));
    const std::size_t index = static_cast<std::size_t>(integer(0, static_cast<int>(curve.passage.size()) - 1));
    const glm::dvec3 p0 = curve.passage[index], d(normal(), normal(), normal());
    const std::string key = "studio-curve-drag-" + std::to_string(made_);
    const int frames = integer(180, 360);
    for (int f = 0; f < frames; ++f)
      exec("curve.move_point", {{"curve", c}, {"index", index}, {"position", {p0.x + 0.2 * f * d.x,
                                  p0.y + 0.2 * f * d.y, p0.z + 0.2 * f * d.z}}}, key);
  }
  void move_or_copy() {
    json ids = json::array();
    for (int k = integer(1, 20); k > 0; --k)
      if (ObjectId id = pick(rng_() % 2 ? strokes_ : ribbons_); id != 0 && std::find(ids.begin(), ids.end(), id) == ids.end())
        ids.push_back(id);
    if (ids.empty()) return stroke();
    const json offset = {uniform(-300.0, 300.0), uniform(-300.0, 300.0), uniform(-100.0, 100.0)};
    if (rng_() % 3 == 0) {
      auto r = exec("object.copy", {{"objects", ids}, {"offset", offset}});
      strokes_.insert(strokes_.end(), r.created.begin(), r.created.end());
    } else {
      exec("object.move", {{"objects", ids}, {"offset", offset}});
    }
  }
  void mirror_old() {
    const ObjectId id = pick(strokes_);
    if (id == 0) return;
    const auto* twin = editor_.document().registry().try_get<document::MirrorTwin>(editor_.document().entity(id));
    if (twin) return;
    auto r = exec("object.mirror", {{"object", id}, {"plane", {1.0, 0.0, 0.0, 0.0}}});
    strokes_.insert(strokes_.end(), r.created.begin(), r.created.end());
  }
  void undo_redo() {
    const int n = integer(1, 8);
    int undone = 0;
    for (; undone < n && editor_.history().current() != 0; ++undone) SPATIAL_ASSERT(static_cast<bool>(editor_.undo()), "undo");
    for (int k = 0; k < undone; ++k) SPATIAL_ASSERT(static_cast<bool>(editor_.redo()), "redo");
  }
  void branch() {
    for (int k = integer(1, 10); k > 0 && editor_.history().current() != 0; --k) SPATIAL_ASSERT(static_cast<bool>(editor_.undo()), "undo");
    stroke();
  }
  void toggle_layer() {
    const ObjectId l = layers_[static_cast<std::size_t>(integer(0, static_cast<int>(layers_.size()) - 1))];
    const auto* layer = editor_.document().registry().try_get<document::Layer>(editor_.document().entity(l));
    if (layer) exec("layer.set_visible", {{"layer", l}, {"visible", !layer->visible}});
  }
  void recolour() {
    json ids = json::array();
    for (int k = integer(1, 30); k > 0; --k)
      if (ObjectId id = pick(strokes_); id != 0 && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    if (ids.empty()) return;
    exec("object.set_style", {{"objects", ids}, {"colour", {uniform(0, 1), uniform(0, 1), uniform(0, 1), 1.0}},
                              {"width_mm", uniform(0.5, 12.0)}});
  }

  Editor& editor_;
  StudioOptions o_;
  std::mt19937_64 rng_;
  double clock_ = 0.0;
  bool mirror_ = false;
  std::size_t made_ = 0;
  std::vector<ObjectId> layers_, strokes_, ribbons_, curves_, surfaces_;
};

}  // namespace

void make_studio_document(Editor& editor, const StudioOptions& options) { Studio(editor, options).run(); }

StudioCounts count_studio(const document::Document& doc, const document::History& history) {
  StudioCounts c;
  const ecs::Registry& reg = doc.registry();
  for (ObjectId id : doc.ids()) {
    const ecs::Entity e = doc.entity(id);
    if (const auto* s = reg.try_get<document::Stroke>(e)) ++c.strokes, c.samples += s->samples.size();
    if (const auto* r = reg.try_get<document::Ribbon>(e)) ++c.ribbons, c.samples += r->samples.size();
    if (reg.has<document::Curve>(e)) ++c.curves;
    if (const auto* s = reg.try_get<document::Surface>(e))
      ++c.surfaces, c.largest_surface_points = std::max(c.largest_surface_points, s->surface.points.size());
    if (reg.has<document::Guide>(e)) ++c.guides;
    if (reg.has<document::MirrorTwin>(e)) ++c.twins;
  }
  c.history_nodes = history.size();
  return c;
}

}  // namespace spatial::bench
