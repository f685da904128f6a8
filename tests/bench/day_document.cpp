#include "tests/bench/day_document.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/assert.h"

namespace spatial::bench {
namespace {

using document::Editor;
using document::ObjectId;
using nlohmann::json;

// splitmix64: the same numbers on every compiler and library (std's
// distributions are not specified bit for bit).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int range(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }
  bool chance(double p) { return uniform() < p; }
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
  }
  glm::dvec3 unit() {
    for (;;) {
      const glm::dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      const double l = glm::length(v);
      if (l > 0.05 && l <= 1.0) return v / l;
    }
  }

 private:
  std::uint64_t state_;
};

// The car's box in document mm: length along x, width along y, height along z.
constexpr double kHalfLength = 2300.0, kHalfWidth = 950.0, kHeight = 1400.0;

const std::vector<std::array<double, 4>> kPalette = {{0.10, 0.10, 0.10, 1.0}, {0.85, 0.15, 0.10, 1.0},
                                                     {0.10, 0.35, 0.85, 1.0}, {0.15, 0.60, 0.25, 1.0},
                                                     {0.95, 0.60, 0.05, 1.0}, {0.45, 0.45, 0.50, 0.6}};
const double kWidths[] = {0.5, 0.8, 1.0, 1.5, 2.5};

json colour_json(const std::array<double, 4>& c) { return {c[0], c[1], c[2], c[3]}; }
json point_json(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

// A sweep of the hand, [[t, x, y, z, qw, qx, qy, qz], ...]: a cubic Bézier of
// 60..1500 mm (log-uniform), bowed, somewhere in the car's box, with a slow
// wobble and a tremor of a few tenths of a millimetre; a minimum-jerk pace
// (blended with a steady one so the pen never quite stops); the pen held at
// an angle that turns slowly; t from `t` at 120 Hz with a little jitter
// (`t` is left at the stroke's end).
json pen_samples(Rng& rng, int n, double& t) {
  const double length = std::exp(rng.uniform(std::log(60.0), std::log(1500.0)));
  const glm::dvec3 start(rng.uniform(-kHalfLength, kHalfLength), rng.uniform(-kHalfWidth, kHalfWidth),
                         rng.uniform(0.0, kHeight));
  glm::dvec3 dir = rng.unit();
  dir.z *= 0.5;  // designers draw mostly lengthwise and across
  dir = glm::normalize(dir);
  const glm::dvec3 bow = glm::normalize(glm::cross(dir, rng.unit()));
  const double bend = rng.uniform(-0.35, 0.35) * length, twist = rng.uniform(-0.2, 0.2) * length;
  const glm::dvec3 b0 = start, b3 = start + length * dir;
  const glm::dvec3 b1 = start + 0.33 * length * dir + bend * bow;
  const glm::dvec3 b2 =
      start + 0.66 * length * dir + (bend + twist) * bow + rng.uniform(-0.1, 0.1) * length * rng.unit();
  const glm::dvec3 wobble_axis = glm::normalize(glm::cross(dir, bow));
  const double wobble = rng.uniform(0.0, 0.01) * length, wobble_f = rng.uniform(0.5, 3.0),
               wobble_phase = rng.uniform(0.0, 6.28);
  const glm::dvec3 axis0 = rng.unit(), axis1 = glm::normalize(axis0 + 0.3 * rng.unit());
  const double angle0 = rng.uniform(0.3, 1.2), angle1 = angle0 + rng.uniform(-0.4, 0.4);
  glm::dvec3 tremor(0.0), tremor_v(0.0);
  json samples = json::array();
  for (int k = 0; k < n; ++k) {
    const double u = static_cast<double>(k) / (n - 1);
    const double s = 0.7 * (u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)) + 0.3 * u;
    const double r = 1.0 - s;
    glm::dvec3 p = r * r * r * b0 + 3.0 * r * r * s * b1 + 3.0 * r * s * s * b2 + s * s * s * b3;
    p += wobble * std::sin(2.0 * std::numbers::pi * wobble_f * s + wobble_phase) * wobble_axis;
    tremor_v = 0.8 * tremor_v + 0.02 * glm::dvec3(rng.normal(), rng.normal(), rng.normal());
    tremor = 0.9 * tremor + tremor_v;
    p += tremor;
    const glm::dquat q =
        glm::normalize(glm::angleAxis(angle0 + (angle1 - angle0) * u, glm::normalize((1.0 - u) * axis0 + u * axis1)));
    samples.push_back({t, p.x, p.y, p.z, q.w, q.x, q.y, q.z});
    if (k + 1 < n) t += 1.0 / 120.0 + std::clamp(0.0004 * rng.normal(), -0.002, 0.002);
  }
  return samples;
}

template <class D>
void seed_ids_if_drawn(D& doc, std::uint64_t seed) {
  if constexpr (requires { doc.seed_ids(seed); }) doc.seed_ids(seed);
}

enum class Event { Surface, CurveDrag, SurfaceDrag, Recolour, Erasure, UndoRedo, Branch, ExtraCurve, SwitchLayer };

struct Scheduled {
  int at = 0;  // before drawing stroke number `at`
  Event event;
  int tries = 0;  // an edit with nothing to edit yet is tried again later, at most 20 times
};

class Day {
 public:
  Day(Editor& editor, const DayOptions& o) : editor_(editor), o_(o), rng_(o.seed) {}

  void run() {
    SPATIAL_ASSERT(o_.samples_per_stroke >= 8, "a day's strokes need at least 8 samples");
    // Where ids are drawn at random (a Document with seed_ids), from the day's seed, so the
    // same options make the same ids; counted ids (today's) are the same anyway.
    seed_ids_if_drawn(editor_.document(), o_.seed);
    for (int l = 0; l < o_.layers; ++l) {
      static const char* names[] = {"package", "side view", "wheels", "details", "graphics", "interior"};
      const std::string name = l < 6 ? names[l] : "sketch " + std::to_string(l + 1);
      sketch_layers_.push_back(exec("layer.create", {{"name", name}}).created.at(0));
    }
    surface_layer_ = exec("layer.create", {{"name", "surfaces"}, {"activate", false}}).created.at(0);
    if (!sketch_layers_.empty()) exec("layer.set_active", {{"layer", sketch_layers_.front()}});

    // The edits, spread over the day (surfaces mostly after the first tenth).
    std::vector<Scheduled> plan;
    auto spread = [&](Event e, int count, double from) {
      for (int i = 0; i < count; ++i) plan.push_back({static_cast<int>(rng_.uniform(from, 0.98) * o_.strokes), e});
    };
    spread(Event::Surface, o_.surfaces, 0.1);
    spread(Event::ExtraCurve, o_.extra_curves, 0.05);
    spread(Event::CurveDrag, o_.curve_drags, 0.15);
    spread(Event::SurfaceDrag, o_.surface_drags, 0.2);
    spread(Event::Recolour, o_.recolours, 0.02);
    spread(Event::Erasure, o_.erasures, 0.02);
    spread(Event::UndoRedo, o_.undo_redos, 0.02);
    spread(Event::Branch, o_.branches, 0.05);
    spread(Event::SwitchLayer, std::max(0, o_.layers - 1) * 6, 0.02);
    std::stable_sort(plan.begin(), plan.end(), [](const Scheduled& a, const Scheduled& b) { return a.at < b.at; });

    std::size_t next = 0;
    int drawn = 0;
    for (;;) {
      // Once the document is full, whatever is left of the plan happens now.
      const bool full = live(strokes_) >= static_cast<std::size_t>(o_.strokes);
      while (next < plan.size() && (full || plan[next].at <= drawn)) {
        if (!happen(plan[next].event) && plan[next].tries < 20)  // nothing to edit yet: later
          plan.push_back({drawn + 10, plan[next].event, plan[next].tries + 1});
        ++next;
        if (full) break;  // re-count: an edit may have removed strokes
      }
      const std::size_t strokes = live(strokes_);
      if (next >= plan.size() && strokes >= static_cast<std::size_t>(o_.strokes)) break;
      if (strokes < static_cast<std::size_t>(o_.strokes)) {
        draw_stroke();
        ++drawn;
      }
    }
    // The end of the day: surfaces lost to a branch rebuilt, strokes an erasure split rubbed out.
    while (live(surfaces_) < static_cast<std::size_t>(o_.surfaces)) build_surface();
    while (live(strokes_) > static_cast<std::size_t>(o_.strokes)) delete_stroke(pick_recent(strokes_));
  }

 private:
  Editor::Executed exec(const char* command, const json& params, const std::string& merge_key = {}) {
    auto r = editor_.execute(command, params, merge_key, clock_);
    SPATIAL_ASSERT(static_cast<bool>(r), std::string("the day's generator: ") + command +
                                             " refused: " + (r ? std::string() : r.error().message));
    return *r;
  }

  // The lists hold every id ever made (ids are never reused): an undo can bring any of them back.
  std::vector<ObjectId> alive(const std::vector<ObjectId>& ids) const {
    std::vector<ObjectId> out;
    for (ObjectId id : ids)
      if (editor_.document().contains(id)) out.push_back(id);
    return out;
  }
  std::size_t live(const std::vector<ObjectId>& ids) const {
    return static_cast<std::size_t>(
        std::count_if(ids.begin(), ids.end(), [&](ObjectId id) { return editor_.document().contains(id); }));
  }
  // Edits are mostly on what was drawn lately: the last 40 live objects, sometimes any.
  ObjectId pick_recent(const std::vector<ObjectId>& all) {
    const std::vector<ObjectId> ids = alive(all);
    const std::size_t n = ids.size();
    SPATIAL_ASSERT(n > 0, "nothing to pick");
    if (rng_.chance(0.25)) return ids[static_cast<std::size_t>(rng_.range(0, static_cast<int>(n) - 1))];
    const int window = static_cast<int>(std::min<std::size_t>(n, 40));
    return ids[n - 1 - static_cast<std::size_t>(rng_.range(0, window - 1))];
  }
  void pause(double lo, double hi) { clock_ += rng_.uniform(lo, hi); }

  template <class T>
  const T& component(ObjectId id) {
    document::Document& doc = editor_.document();
    return doc.registry().get<T>(doc.entity(id));
  }

  // --- strokes ---------------------------------------------------------------

  void draw_stroke() {
    if (rng_.chance(0.04)) pen_colour_ = rng_.range(0, static_cast<int>(kPalette.size()) - 1);
    if (rng_.chance(0.03)) pen_width_ = rng_.range(0, 4);
    json params = {{"samples", pen_samples(rng_, o_.samples_per_stroke, clock_)}};
    if (pen_colour_ != 0) params["colour"] = colour_json(kPalette[static_cast<std::size_t>(pen_colour_)]);
    if (pen_width_ != 2) params["width_mm"] = kWidths[pen_width_];
    for (ObjectId id : exec("stroke.draw", params).created) strokes_.push_back(id);
    pause(0.5, 9.0);
  }

  void delete_stroke(ObjectId id) {
    exec("object.delete", {{"objects", {id}}});
    pause(0.5, 3.0);
  }

  bool erase() {
    if (live(strokes_) == 0) return false;
    const ObjectId id = pick_recent(strokes_);
    const std::size_t n = component<document::Stroke>(id).samples.size();
    const double kind = rng_.uniform();
    if (n < 8 || kind < 0.3) {
      delete_stroke(id);
      return true;
    }
    std::size_t from = 0, to = 0;
    const auto part = [&](double lo, double hi) {
      return static_cast<std::size_t>(rng_.uniform(lo, hi) * static_cast<double>(n - 1));
    };
    if (kind < 0.55) {
      from = 0, to = part(0.1, 0.4);  // the start rubbed out
    } else if (kind < 0.8) {
      from = part(0.6, 0.9), to = n - 1;  // the end
    } else {
      from = part(0.3, 0.45), to = part(0.55, 0.7);  // the middle: two pieces stay
    }
    for (ObjectId piece : exec("stroke.erase_part", {{"stroke", id}, {"from", from}, {"to", to}}).created)
      strokes_.push_back(piece);
    pause(0.5, 3.0);
    return true;
  }

  // --- curves and surfaces -----------------------------------------------------

  // A section line across or along the car: 5-9 passage points, smooth.
  std::vector<glm::dvec3> section(const glm::dvec3& origin, const glm::dvec3& along, const glm::dvec3& up,
                                  double length, double crown, int points) {
    std::vector<glm::dvec3> out;
    for (int i = 0; i < points; ++i) {
      const double u = static_cast<double>(i) / (points - 1);
      out.push_back(origin + length * u * along + crown * std::sin(std::numbers::pi * u) * up +
                    glm::dvec3(rng_.normal(), rng_.normal(), rng_.normal()) * 0.5);
    }
    return out;
  }
  ObjectId create_curve(const std::vector<glm::dvec3>& points, ObjectId layer) {
    json pts = json::array();
    for (const glm::dvec3& p : points) pts.push_back(point_json(p));
    json params = {{"points", pts}, {"layer", layer}};
    if (rng_.chance(0.3)) params["colour"] = colour_json(kPalette[2]);
    const ObjectId id = exec("curve.create", params).created.at(0);
    curves_.push_back(id);
    clock_ += 1.0 * static_cast<double>(points.size()) + rng_.uniform(0.5, 2.0);  // a click a second
    return id;
  }

  void build_surface() {
    const glm::dvec3 origin(rng_.uniform(-kHalfLength, kHalfLength - 800), rng_.uniform(-kHalfWidth, 0.0),
                            rng_.uniform(200.0, kHeight - 200));
    const glm::dvec3 along = glm::normalize(glm::dvec3(1.0, rng_.uniform(-0.2, 0.2), rng_.uniform(-0.15, 0.15)));
    const glm::dvec3 up(0.0, 0.0, 1.0), across(0.0, 1.0, 0.0);
    const double length = rng_.uniform(300.0, 1600.0), crown = rng_.uniform(-120.0, 120.0);
    const double gap = rng_.uniform(120.0, 450.0);
    const double kind = rng_.uniform();
    std::vector<ObjectId> curves;
    json params;
    const char* command = nullptr;
    if (kind < 0.4) {  // ruled between two sections
      for (int c = 0; c < 2; ++c)
        curves.push_back(create_curve(section(origin + c * gap * across, along, up, length * rng_.uniform(0.9, 1.1),
                                              crown * rng_.uniform(0.7, 1.3), rng_.range(5, 9)),
                                      surface_layer_));
      command = "surface.create_ruled";
    } else if (kind < 0.8) {  // a loft through 3-4 sections
      const int sections = rng_.range(3, 4);
      for (int c = 0; c < sections; ++c)
        curves.push_back(
            create_curve(section(origin + c * gap * across + rng_.uniform(-30, 30) * up, along, up,
                                 length * rng_.uniform(0.85, 1.15), crown * rng_.uniform(0.6, 1.4), rng_.range(5, 9)),
                         surface_layer_));
      command = "surface.create_loft";
    } else {  // an extrusion of one section
      curves.push_back(create_curve(section(origin, along, up, length, crown, rng_.range(5, 9)), surface_layer_));
      params["offset"] = point_json(gap * across + rng_.uniform(-50, 50) * up);
      command = "surface.create_extrude";
    }
    params["curves"] = curves;
    params["layer"] = surface_layer_;
    if (rng_.chance(0.5)) params["colour"] = colour_json(kPalette[5]);
    surfaces_.push_back(exec(command, params).created.at(0));
    pause(2.0, 10.0);
  }

  bool extra_curve() {
    const glm::dvec3 origin(rng_.uniform(-kHalfLength, kHalfLength - 500), rng_.uniform(-kHalfWidth, kHalfWidth),
                            rng_.uniform(0.0, kHeight));
    const glm::dvec3 along =
        glm::normalize(glm::dvec3(rng_.uniform(-1, 1), rng_.uniform(-1, 1), rng_.uniform(-0.3, 0.3)));
    create_curve(
        section(origin, along, glm::dvec3(0, 0, 1), rng_.uniform(200, 1200), rng_.uniform(-150, 150), rng_.range(5, 9)),
        active_layer());
    return true;
  }
  ObjectId active_layer() const { return editor_.document().settings().active_layer; }

  // --- drags -------------------------------------------------------------------

  // The point follows the pen for drag_frames frames (90 Hz): an eased move of
  // up to 60 mm with the hand's tremor, one merge key for the whole drag.
  void drag(const char* command, json params, const glm::dvec3 from) {  // a copy: the executes replace the object
    const glm::dvec3 move = rng_.uniform(5.0, 60.0) * rng_.unit();
    const std::string key = "point-drag-" + std::to_string(drags_++);
    for (int f = 1; f <= o_.drag_frames; ++f) {
      const double u = static_cast<double>(f) / o_.drag_frames;
      const double e = u * u * (3.0 - 2.0 * u);
      params["position"] = point_json(from + e * move + 0.1 * glm::dvec3(rng_.normal(), rng_.normal(), rng_.normal()));
      exec(command, params, key);
      clock_ += 1.0 / 90.0;
    }
    pause(1.0, 5.0);
  }
  bool curve_drag() {
    if (live(curves_) == 0) return false;
    const ObjectId id = pick_recent(curves_);
    const auto& passage = component<document::Curve>(id).passage;
    const int index = rng_.range(0, static_cast<int>(passage.size()) - 1);
    drag("curve.move_point", {{"curve", id}, {"index", index}}, passage[static_cast<std::size_t>(index)]);
    return true;
  }
  bool surface_drag() {
    if (live(surfaces_) == 0) return false;
    const ObjectId id = pick_recent(surfaces_);
    const geom::NurbsSurface& s = component<document::Surface>(id).surface;
    const int i = rng_.range(0, s.count_u - 1), j = rng_.range(0, s.count_v - 1);
    drag("surface.move_point", {{"surface", id}, {"i", i}, {"j", j}},
         s.points[static_cast<std::size_t>(i * s.count_v + j)]);
    return true;
  }

  // --- the rest ------------------------------------------------------------------

  bool recolour() {
    const bool surface = live(surfaces_) > 0 && rng_.chance(0.15);
    std::vector<ObjectId>& pool = surface ? surfaces_ : (live(curves_) > 0 && rng_.chance(0.15) ? curves_ : strokes_);
    if (live(pool) == 0) return false;
    std::vector<ObjectId> objects;
    const int count = surface ? 1 : rng_.range(1, 6);
    for (int k = 0; k < count; ++k) {
      const ObjectId id = pick_recent(pool);
      if (std::find(objects.begin(), objects.end(), id) == objects.end()) objects.push_back(id);
    }
    json params = {{"objects", objects}, {"colour", colour_json(kPalette[static_cast<std::size_t>(rng_.range(0, 5))])}};
    if (rng_.chance(0.3)) params["width_mm"] = kWidths[rng_.range(0, 4)];
    exec("object.set_style", params);
    pause(1.0, 4.0);
    return true;
  }

  // Undoes 1..max_steps steps (as far as there are).
  int undo_steps(int max_steps) {
    const int steps = rng_.range(1, max_steps);
    int done = 0;
    for (; done < steps && editor_.history().can_undo(); ++done) {
      const auto s = editor_.undo();
      SPATIAL_ASSERT(static_cast<bool>(s), "the day's generator: undo refused");
      clock_ += rng_.uniform(0.3, 1.0);
    }
    return done;
  }
  bool undo_redo() {
    const int done = undo_steps(3);
    for (int k = 0; k < done; ++k) {
      const auto s = editor_.redo();
      SPATIAL_ASSERT(static_cast<bool>(s), "the day's generator: redo refused");
      clock_ += rng_.uniform(0.3, 1.0);
    }
    return done > 0;
  }
  bool branch() {
    if (undo_steps(6) == 0) return false;
    draw_stroke();  // new work after the undos: a new alternative
    return true;
  }
  bool switch_layer() {
    if (sketch_layers_.size() < 2) return false;
    exec("layer.set_active",
         {{"layer",
           sketch_layers_[static_cast<std::size_t>(rng_.range(0, static_cast<int>(sketch_layers_.size()) - 1))]}});
    pause(0.5, 2.0);
    return true;
  }

  bool happen(Event e) {
    switch (e) {
      case Event::Surface:
        build_surface();
        return true;
      case Event::ExtraCurve:
        return extra_curve();
      case Event::CurveDrag:
        return curve_drag();
      case Event::SurfaceDrag:
        return surface_drag();
      case Event::Recolour:
        return recolour();
      case Event::Erasure:
        return erase();
      case Event::UndoRedo:
        return undo_redo();
      case Event::Branch:
        return branch();
      case Event::SwitchLayer:
        return switch_layer();
    }
    return false;
  }

  Editor& editor_;
  const DayOptions& o_;
  Rng rng_;
  double clock_ = 0.0;  // seconds since the session started
  int pen_colour_ = 0, pen_width_ = 2, drags_ = 0;
  std::vector<ObjectId> sketch_layers_, strokes_, curves_, surfaces_;
  ObjectId surface_layer_ = 0;
};

}  // namespace

void make_day_document(document::Editor& editor, const DayOptions& options) { Day(editor, options).run(); }

nlohmann::json make_day_stroke(std::uint64_t seed, int samples, double t0) {
  Rng rng(seed);
  return {{"samples", pen_samples(rng, samples, t0)}};
}

DayCounts count_day(const document::Document& doc, const document::History& history) {
  DayCounts c;
  const ecs::Registry& reg = doc.registry();
  for (ObjectId id : doc.ids()) {
    const ecs::Entity e = doc.entity(id);
    ++c.objects;
    if (reg.has<document::Layer>(e)) ++c.layers;
    if (const auto* s = reg.try_get<document::Stroke>(e)) {
      ++c.strokes;
      c.samples += s->samples.size();
    }
    if (reg.has<document::Curve>(e)) ++c.curves;
    if (reg.has<document::Surface>(e)) ++c.surfaces;
  }
  c.history_nodes = history.size();
  c.branch_tips = history.branch_tips().size();
  for (document::NodeId n = 1; n <= history.size(); ++n)
    if (!history.node(n).merge_key.empty()) ++c.merged_nodes;
  c.document_hash = doc.hash();
  return c;
}

}  // namespace spatial::bench
