// The object kinds this version knows (object_kind.h): layer, stroke, ribbon,
// curve, surface, guide. A new kind goes in its own file, registered with
// SPATIAL_REGISTER_OBJECT_KIND; these are added by the registry itself, so
// they come along wherever the document is linked.
#include <memory>
#include <utility>

#include "engine/geom/fit.h"
#include "game/document/document.h"
#include "game/document/object_fields.h"
#include "game/document/object_kind.h"

namespace spatial::document {

using nlohmann::json;
using namespace fields;

namespace {

// The kind's components come and go together: read() returns a closure that
// emplaces them, remove() removes them all.
template <class... C>
void remove_all(ecs::Registry& r, ecs::Entity e) {
  (r.remove<C>(e), ...);
}

template <class C>
PutComponents emplace(C component) {
  return [c = std::move(component)](ecs::Registry& r, ecs::Entity e) mutable { r.emplace<C>(e, std::move(c)); };
}

// map_onto for a kind of one component C: `to` gets `from`'s C, mapped by map(c, m).
template <class C, class F>
auto map_component(F map) {
  return [map](ecs::Registry& r, ecs::Entity from, ecs::Entity to, const AffineMap& m) {
    C c = r.get<C>(from);  // a copy first: emplacing may move the pool
    map(c, m);
    r.emplace<C>(to, std::move(c));
  };
}

// write and capture for a kind of one component C, from how C is written and hashed.
template <class C>
struct OneComponent {
  void (*write)(const C&, json&);
  void (*hash)(const C&, Fingerprint&);
  void install(ObjectKind& k) const {
    k.write = [w = write](const ecs::Registry& r, ecs::Entity e, json& j) {
      if (const C* c = r.try_get<C>(e)) w(*c, j);
    };
    k.capture = [w = write, h = hash](const ecs::Registry& r, ecs::Entity e) {
      auto copy = std::make_shared<const C>(r.get<C>(e));
      Fingerprint f;
      h(*copy, f);
      return CapturedFields{[w, copy](json& j) { w(*copy, j); }, f.value()};
    };
  }
};

geom::NurbsCurve read_curve(json& rest, const std::string& what) {
  auto c = curve_from_json(rest.value("curve", json()), what + ".curve");
  if (!c) throw ReadError(c.error().message);
  rest.erase("curve");
  return std::move(*c);
}

ObjectKind layer_kind() {
  ObjectKind k;
  k.name = kLayer;
  k.read = [](json& rest, const std::string&) {
    Layer l;
    if (auto it = rest.find("name"); it != rest.end() && it->is_string()) l.name = *it, rest.erase(it);
    if (auto it = rest.find("visible"); it != rest.end() && it->is_boolean()) l.visible = *it, rest.erase(it);
    if (auto it = rest.find("locked"); it != rest.end() && it->is_boolean()) l.locked = *it, rest.erase(it);
    return emplace(std::move(l));
  };
  OneComponent<Layer>{[](const Layer& l, json& j) { j["name"] = l.name, j["visible"] = l.visible, j["locked"] = l.locked; },
                      [](const Layer& l, Fingerprint& f) {
                        f.add(std::string_view(l.name)).add(std::uint64_t{l.visible}).add(std::uint64_t{l.locked});
                      }}
      .install(k);
  k.remove = remove_all<Layer>;
  return k;  // not moved, not exported (IGES takes layers as levels itself)
}

ObjectKind stroke_kind() {
  ObjectKind k;
  k.name = kStroke;
  k.iges_label = "STRK";
  k.read = [](json& rest, const std::string& what) {
    Stroke s;
    s.samples = take<std::vector<PenSample>>(rest, "samples", what, samples);
    s.curve = read_curve(rest, what);
    if (auto it = rest.find("fit_tolerance_mm"); it != rest.end()) {
      s.fit_tolerance_mm = bounded(*it, what + ".fit_tolerance_mm");
      if (!(*s.fit_tolerance_mm > 0.0)) throw ReadError(what + ".fit_tolerance_mm must be above 0, is " + it->dump());
      rest.erase(it);
    }
    return emplace(std::move(s));
  };
  OneComponent<Stroke>{[](const Stroke& s, json& j) {
                         j["samples"] = samples_to_json(s.samples), j["curve"] = curve_to_json(s.curve);
                         if (s.fit_tolerance_mm) j["fit_tolerance_mm"] = *s.fit_tolerance_mm;
                       },
                       [](const Stroke& s, Fingerprint& f) {
                         f.add(s.samples).add(s.curve).add(std::uint64_t{s.fit_tolerance_mm.has_value()});
                         if (s.fit_tolerance_mm) f.add(*s.fit_tolerance_mm);
                       }}
      .install(k);
  k.remove = remove_all<Stroke>;
  k.map_onto = map_component<Stroke>([](Stroke& s, const AffineMap& m) {
    m.map(s.samples);
    m.map(s.curve);
  });
  k.transform = [](json& o, const AffineMap& m) {
    if (o.contains("samples")) m.map_samples(o["samples"]);
    if (o.contains("curve")) m.map_curve(o["curve"]);
  };
  k.export_shapes = [](const ecs::Registry& r, ecs::Entity e) {
    std::vector<geom::Shape> out;
    if (const auto* s = r.try_get<Stroke>(e)) out.emplace_back(s->curve);
    return out;
  };
  return k;
}

ObjectKind ribbon_kind() {
  ObjectKind k;
  k.name = kRibbon;
  k.read = [](json& rest, const std::string& what) {
    Ribbon r;
    r.samples = take<std::vector<PenSample>>(rest, "samples", what, samples);
    r.widths_mm = take<std::vector<double>>(rest, "widths_mm", what, doubles);
    r.cage = take<std::vector<geom::Vec3>>(rest, "cage", what, vec3s);
    if (r.samples.size() < 2) throw ReadError(what + " needs at least 2 samples, has " + std::to_string(r.samples.size()));
    if (r.widths_mm.size() != r.samples.size())
      throw ReadError(what + ".widths_mm has " + std::to_string(r.widths_mm.size()) + " widths for " +
                      std::to_string(r.samples.size()) + " samples");
    if (r.cage.size() != 2 * r.samples.size())
      throw ReadError(what + ".cage has " + std::to_string(r.cage.size()) + " points; a ribbon of " +
                      std::to_string(r.samples.size()) + " samples has 2 x " + std::to_string(r.samples.size()));
    return emplace(std::move(r));
  };
  OneComponent<Ribbon>{[](const Ribbon& r, json& j) {
                         j["samples"] = samples_to_json(r.samples), j["widths_mm"] = r.widths_mm,
                         j["cage"] = vec3s_json(r.cage);
                       },
                       [](const Ribbon& r, Fingerprint& f) { f.add(r.samples).add(r.widths_mm).add(r.cage); }}
      .install(k);
  k.remove = remove_all<Ribbon>;
  k.map_onto = map_component<Ribbon>([](Ribbon& r, const AffineMap& m) {
    m.map(r.samples);
    m.map(r.cage);
    if (m.determinant < 0.0 && r.cage.size() % 2 == 0) {  // as transform: the rows swapped
      const std::size_t n = r.cage.size() / 2;
      for (std::size_t i = 0; i < n; ++i) std::swap(r.cage[i], r.cage[n + i]);
    }
  });
  k.transform = [](json& o, const AffineMap& m) {
    if (o.contains("samples")) m.map_samples(o["samples"]);
    if (!o.contains("cage") || !o["cage"].is_array()) return;
    json& cage = o["cage"];
    m.map_points(cage);
    // A mirror: swapping the cage's two rows keeps the ribbon's front the front.
    if (m.determinant < 0.0 && cage.size() % 2 == 0) {
      const std::size_t n = cage.size() / 2;
      for (std::size_t i = 0; i < n; ++i) std::swap(cage[i], cage[n + i]);
    }
  };
  return k;  // a subdivision surface: not in the NURBS exports
}

ObjectKind curve_kind() {
  ObjectKind k;
  k.name = kCurve;
  k.iges_label = "CURV";
  k.read = [](json& rest, const std::string& what) {
    Curve c;
    c.passage = take<std::vector<geom::Vec3>>(rest, "passage", what, vec3s);
    c.curve = read_curve(rest, what);
    if (auto it = rest.find("degree"); it != rest.end()) {
      if (!it->is_number_integer() || it->get<std::int64_t>() < 1 || it->get<std::int64_t>() > geom::kInterpolationMaxDegree)
        throw ReadError(what + ".degree must be an integer in [1, " + std::to_string(geom::kInterpolationMaxDegree) +
                        "], is " + it->dump());
      c.degree = it->get<int>();
      rest.erase(it);
    }
    return emplace(std::move(c));
  };
  OneComponent<Curve>{[](const Curve& c, json& j) {
                        j["passage"] = vec3s_json(c.passage), j["curve"] = curve_to_json(c.curve);
                        if (c.degree) j["degree"] = *c.degree;
                      },
                      [](const Curve& c, Fingerprint& f) {
                        f.add(c.passage).add(c.curve).add(static_cast<std::uint64_t>(c.degree.value_or(-1)));
                      }}
      .install(k);
  k.remove = remove_all<Curve>;
  k.map_onto = map_component<Curve>([](Curve& c, const AffineMap& m) {
    m.map(c.passage);
    m.map(c.curve);
  });
  k.transform = [](json& o, const AffineMap& m) {
    if (o.contains("passage")) m.map_points(o["passage"]);
    if (o.contains("curve")) m.map_curve(o["curve"]);
  };
  k.export_shapes = [](const ecs::Registry& r, ecs::Entity e) {
    std::vector<geom::Shape> out;
    if (const auto* c = r.try_get<Curve>(e)) out.emplace_back(c->curve);
    return out;
  };
  return k;
}

ObjectKind surface_kind() {
  ObjectKind k;
  k.name = kSurface;
  k.iges_label = "SURF";
  k.read = [](json& rest, const std::string& what) {
    Surface s;
    auto ns = surface_from_json(rest.value("surface", json()), what + ".surface");
    if (!ns) throw ReadError(ns.error().message);
    s.surface = std::move(*ns);
    rest.erase("surface");
    if (auto it = rest.find("construction"); it != rest.end() && it->is_string()) s.construction = *it, rest.erase(it);
    if (auto it = rest.find("sources"); it != rest.end()) {
      if (!it->is_array()) throw ReadError(what + ".sources must be an array of ids");
      for (const json& v : *it) {
        if (!is_id(v)) throw ReadError(what + ".sources must be an array of ids");
        s.sources.push_back(v.get<ObjectId>());
      }
      rest.erase(it);
    }
    if (auto it = rest.find("parameters"); it != rest.end()) s.parameters = *it, rest.erase(it);
    return emplace(std::move(s));
  };
  OneComponent<Surface>{[](const Surface& s, json& j) {
                          j["surface"] = surface_to_json(s.surface);
                          j["construction"] = s.construction;
                          j["sources"] = s.sources;
                          j["parameters"] = s.parameters;
                        },
                        [](const Surface& s, Fingerprint& f) {
                          f.add(s.surface).add(std::string_view(s.construction)).add(s.parameters);
                          f.add(static_cast<std::uint64_t>(s.sources.size()));
                          for (ObjectId id : s.sources) f.add(std::uint64_t{id});
                        }}
      .install(k);
  k.remove = remove_all<Surface>;
  k.map_onto = map_component<Surface>([](Surface& s, const AffineMap& m) { m.map(s.surface); });
  k.transform = [](json& o, const AffineMap& m) {
    if (o.contains("surface")) m.map_surface(o["surface"]);
  };
  k.export_shapes = [](const ecs::Registry& r, ecs::Entity e) {
    std::vector<geom::Shape> out;
    if (const auto* s = r.try_get<Surface>(e)) out.emplace_back(s->surface);
    return out;
  };
  return k;
}

ObjectKind guide_kind() {
  ObjectKind k;
  k.name = kGuide;
  k.read = [](json& rest, const std::string& what) {
    Guide g;
    if (auto it = rest.find("shape"); it != rest.end() && it->is_string()) g.shape = *it, rest.erase(it);
    g.points = take<std::vector<geom::Vec3>>(rest, "points", what, vec3s);
    if (auto it = rest.find("name"); it != rest.end() && it->is_string()) g.name = it->get<std::string>(), rest.erase(it);
    return emplace(std::move(g));
  };
  OneComponent<Guide>{[](const Guide& g, json& j) {
                        j["shape"] = g.shape, j["points"] = vec3s_json(g.points);
                        if (g.name) j["name"] = *g.name;
                      },
                      [](const Guide& g, Fingerprint& f) {
                        f.add(std::string_view(g.shape)).add(g.points).add(std::string_view(g.name.value_or("\x01")));
                      }}
      .install(k);
  k.remove = remove_all<Guide>;
  k.map_onto = map_component<Guide>([](Guide& g, const AffineMap& m) { m.map(g.points); });
  k.transform = [](json& o, const AffineMap& m) {
    if (o.contains("points")) m.map_points(o["points"]);
  };
  return k;  // a reference, not design geometry: not exported
}

}  // namespace

namespace detail {
void add_builtin_kinds() {
  for (ObjectKind (*make)() : {layer_kind, stroke_kind, ribbon_kind, curve_kind, surface_kind, guide_kind})
    ObjectKinds::add(make());
}
}  // namespace detail

}  // namespace spatial::document
