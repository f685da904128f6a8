// The document's own commands. Parameters are JSON; ids are ObjectIds.
// Each command checks its input and reports what is wrong; it changes the
// document only through ctx.tx, so every one of them can be undone.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/matrix.hpp>
#include <limits>

#include "engine/core/format.h"
#include "engine/geom/curve_edit.h"
#include "engine/geom/curve_query.h"
#include "engine/geom/fit.h"
#include "engine/geom/surface_construct.h"
#include "game/document/editor.h"
#include "game/document/ribbon_cage.h"

namespace spatial::document {
namespace {

using nlohmann::json;

// The bounds of the commands' numbers. Every number is checked for NaN and
// infinity too; a refusal names the field and the value.
constexpr double kMaxCoordinateMm = 1e6;                           // |x|, |y|, |z| of a point or offset: a kilometre
constexpr double kMinToleranceMm = 1e-3, kMaxToleranceMm = 100.0;  // stroke.draw's tolerance_mm (fit)
constexpr double kMaxWidthMm = 1000.0;                             // width_mm, widths_mm in (0, 1000]
constexpr std::size_t kMaxSamples = 100'000;                       // per stroke or ribbon: 14 minutes at 120 Hz
constexpr std::size_t kMaxCurvePoints = 10'000;                    // passage points of a curve (and a sweep's path)
constexpr double kMinAxisScale = 1e-3, kMaxAxisScale = 1e3;        // each axis of a matrix (object.move, workspace.set)
constexpr double kMinAxisSine = 1e-3;  // |det| / (product of the axes' lengths): not (nearly) flat

std::string text(const json& v) { return v.is_number() ? format_number(v.get<double>()) : v.dump(); }

// A number parameter: the default when absent, else finite and in [lo, hi].
Result<double> number_param(const json& p, const char* key, double fallback, double lo, double hi) {
  if (!p.contains(key)) return fallback;
  const json& v = p[key];
  if (!v.is_number()) return make_error(std::string(key) + " must be a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi)
    return make_error(std::string(key) + " must be in [" + format_number(lo) + ", " + format_number(hi) + "], got " +
                      format_number(x));
  return x;
}

Result<int> int_param(const json& p, const char* key, int fallback, int lo, int hi) {
  if (!p.contains(key)) return fallback;
  const json& v = p[key];
  if (!v.is_number_integer() || v.get<double>() < lo || v.get<double>() > hi)
    return make_error(std::string(key) + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      "], got " + text(v));
  return v.get<int>();
}

// An index: a non-negative integer (a float, NaN included, is refused, not truncated).
Result<std::size_t> index_param(const json& p, const char* key) {
  const json& v = p.at(key);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0))
    return make_error(std::string(key) + " must be a non-negative integer, got " + text(v));
  return v.get<std::size_t>();
}

// A point [x, y, z]: finite, each coordinate within kMaxCoordinateMm. `what`
// names it in a refusal ("points[3]").
Result<geom::Vec3> point_param(const json& v, const std::string& what) {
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

Result<std::vector<geom::Vec3>> points_param(const json& p, const char* key, std::size_t max_count) {
  const json& a = p.at(key);
  if (!a.is_array()) return make_error(std::string(key) + " must be an array of [x, y, z], got " + text(a));
  if (a.size() > max_count)
    return make_error(std::string(key) + " has " + std::to_string(a.size()) + " points, more than the " +
                      std::to_string(max_count) + " allowed");
  std::vector<geom::Vec3> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto q = point_param(a[i], std::string(key) + "[" + std::to_string(i) + "]");
    if (!q) return q.error();
    out.push_back(*q);
  }
  return out;
}

Result<json> object(CommandContext& ctx, ObjectId id, const char* expected_kind = nullptr) {
  auto j = ctx.doc.get(id);
  if (!j) return make_error("no object " + std::to_string(id));
  if (expected_kind && (*j)["kind"] != expected_kind)
    return make_error("object " + std::to_string(id) + " is a " + (*j)["kind"].get<std::string>() + ", not a " +
                      expected_kind);
  return *j;
}

// An object id: a non-negative integer (a float, NaN included, would be
// truncated: refused, as a bad parameter).
ObjectId checked_id(const json& x, const char* key) {
  if (!x.is_number_unsigned() && !(x.is_number_integer() && x.get<std::int64_t>() >= 0))
    throw json::type_error::create(
        302, std::string(key) + " must be an object id (a non-negative integer), got " + x.dump(), &x);
  return x.get<ObjectId>();
}
ObjectId id_param(const json& p, const char* key) { return checked_id(p.at(key), key); }

std::vector<ObjectId> ids_param(const json& p, const char* key) {
  std::vector<ObjectId> out;
  auto id = [&](const json& x) { return checked_id(x, key); };
  const json& v = p.at(key);
  if (v.is_array())
    for (const json& x : v) out.push_back(id(x));
  else
    out.push_back(id(v));
  return out;
}

// The layer a new object goes on: the given one, else the active one, else a new "Layer 1".
Result<ObjectId> target_layer(CommandContext& ctx) {
  ObjectId layer = ctx.params.contains("layer") ? id_param(ctx.params, "layer") : ObjectId{0};
  if (layer == 0) layer = ctx.doc.settings().active_layer;
  if (layer == 0) {
    layer = ctx.doc.allocate_id();
    if (Status s =
            ctx.tx.put({{"id", layer}, {"kind", kLayer}, {"name", "Layer 1"}, {"visible", true}, {"locked", false}});
        !s)
      return s.error();
    json settings = ctx.doc.settings_json();
    settings["active_layer"] = layer;
    if (Status s = ctx.tx.set_settings(settings); !s) return s.error();
    return layer;
  }
  auto l = object(ctx, layer, kLayer);
  if (!l) return l.error();
  if ((*l)["locked"].get<bool>()) return make_error("layer '" + (*l)["name"].get<std::string>() + "' is locked");
  return layer;
}

// colour [r, g, b, a] in [0, 1] and width_mm in (0, kMaxWidthMm], where given.
Status check_style(const json& p) {
  if (p.contains("colour")) {
    const json& c = p["colour"];
    bool ok = c.is_array() && c.size() == 4;
    for (std::size_t k = 0; ok && k < 4; ++k)
      ok = c[k].is_number() && std::isfinite(c[k].get<double>()) && c[k].get<double>() >= 0.0 &&
           c[k].get<double>() <= 1.0;
    if (!ok) return make_error("colour must be [r, g, b, a], each in [0, 1], got " + c.dump());
  }
  if (p.contains("width_mm")) {
    const json& w = p["width_mm"];
    if (!w.is_number() || !std::isfinite(w.get<double>()) || !(w.get<double>() > 0.0) || w.get<double>() > kMaxWidthMm)
      return make_error("width_mm must be in (0, " + format_number(kMaxWidthMm) + "], got " + text(w));
  }
  return {};
}

Result<json> style_from(const json& p) {
  if (Status st = check_style(p); !st) return st.error();
  json s = {{"colour", {0.1, 0.1, 0.1, 1.0}}, {"width_mm", 1.0}};
  if (p.contains("colour")) s["colour"] = p["colour"];
  if (p.contains("width_mm")) s["width_mm"] = p["width_mm"];
  return s;
}

Status check_unlocked(CommandContext& ctx, const json& obj) {
  if (!obj.contains("layer")) return {};
  auto l = ctx.doc.get(obj["layer"].get<ObjectId>());
  if (l && (*l).value("locked", false))
    return make_error("object " + std::to_string(obj["id"].get<ObjectId>()) + " is on the locked layer '" +
                      (*l)["name"].get<std::string>() + "'");
  return {};
}

// --- layers -----------------------------------------------------------------

Status layer_create(CommandContext& ctx) {
  const ObjectId id = ctx.doc.allocate_id();
  std::size_t layers = 0;  // unnamed: "Layer N", the document's Nth layer (ids are not counts)
  for (const ObjectId other : ctx.doc.ids())
    if (ctx.doc.registry().has<Layer>(ctx.doc.entity(other))) ++layers;
  const std::string name = ctx.params.value("name", "Layer " + std::to_string(layers + 1));
  if (Status s = ctx.tx.put({{"id", id}, {"kind", kLayer}, {"name", name}, {"visible", true}, {"locked", false}}); !s)
    return s;
  ctx.created.push_back(id);
  if (ctx.doc.settings().active_layer == 0 || ctx.params.value("activate", true)) {
    json settings = ctx.doc.settings_json();
    settings["active_layer"] = id;
    return ctx.tx.set_settings(settings);
  }
  return {};
}

Status layer_set(CommandContext& ctx, const char* field) {
  auto l = object(ctx, id_param(ctx.params, "layer"), kLayer);
  if (!l) return l.error();
  json j = *l;
  if (std::string(field) == "name") {
    j["name"] = ctx.params.at("name").get<std::string>();
  } else {
    j[field] = ctx.params.at(field).get<bool>();
  }
  return ctx.tx.put(j);
}
Status layer_set_visible(CommandContext& ctx) { return layer_set(ctx, "visible"); }
Status layer_set_locked(CommandContext& ctx) { return layer_set(ctx, "locked"); }
Status layer_rename(CommandContext& ctx) { return layer_set(ctx, "name"); }

Status layer_set_active(CommandContext& ctx) {
  const ObjectId id = id_param(ctx.params, "layer");
  if (auto l = object(ctx, id, kLayer); !l) return l.error();
  json settings = ctx.doc.settings_json();
  settings["active_layer"] = id;
  return ctx.tx.set_settings(settings);
}

// --- strokes ----------------------------------------------------------------

Result<std::vector<PenSample>> samples_param(const json& p) {
  const json& all = p.at("samples");
  if (!all.is_array()) return make_error("samples must be an array, got " + text(all));
  if (all.size() > kMaxSamples)
    return make_error("samples has " + std::to_string(all.size()) + " samples, more than the " +
                      std::to_string(kMaxSamples) + " allowed");
  std::vector<PenSample> out;
  out.reserve(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const json& r = all[i];
    const std::string what = "samples[" + std::to_string(i) + "]";
    if (!r.is_array() || (r.size() != 4 && r.size() != 8))
      return make_error("each sample is [t, x, y, z] or [t, x, y, z, qw, qx, qy, qz]; " + what + " is " + r.dump());
    for (const json& x : r)
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        return make_error(what + " must be finite numbers, got " + r.dump());
    auto position = point_param(json::array({r[1], r[2], r[3]}), what + "'s position");
    if (!position) return position.error();
    PenSample s{r[0].get<double>(), *position, {1, 0, 0, 0}};
    if (r.size() == 8) {
      s.orientation = glm::dquat(r[4].get<double>(), r[5].get<double>(), r[6].get<double>(), r[7].get<double>());
      if (!(glm::length(s.orientation) > 0.0)) return make_error(what + "'s orientation is a zero quaternion");
    }
    out.push_back(s);
  }
  return out;
}

Result<json> stroke_object(ObjectId id, ObjectId layer, const json& style, const std::vector<PenSample>& samples,
                           double tolerance) {
  std::vector<geom::Vec3> pts;
  for (const PenSample& s : samples) pts.push_back(s.position);
  // Documents from before the bound may hold any tolerance: fitted within it.
  auto fit = geom::approximate(pts, {.tolerance = std::clamp(tolerance, kMinToleranceMm, kMaxToleranceMm)});
  if (!fit) return fit.error();
  return json{{"id", id},
              {"kind", kStroke},
              {"layer", layer},
              {"style", style},
              {"samples", samples_to_json(samples)},
              {"curve", curve_to_json(fit->curve)},
              {"fit_tolerance_mm", tolerance}};
}

Status stroke_draw(CommandContext& ctx) {
  auto samples = samples_param(ctx.params);
  if (!samples) return samples.error();
  auto tolerance = number_param(ctx.params, "tolerance_mm", 0.5, kMinToleranceMm, kMaxToleranceMm);
  if (!tolerance) return tolerance.error();
  auto style = style_from(ctx.params);
  if (!style) return style.error();
  auto layer = target_layer(ctx);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  auto obj = stroke_object(id, *layer, *style, *samples, *tolerance);
  if (!obj) return obj.error();
  ctx.created.push_back(id);
  return ctx.tx.put(*obj);
}

// What remains of n samples after erasing from..to: the runs before and after,
// each [begin, end), those of fewer than 2 samples dropped.
std::vector<std::pair<std::size_t, std::size_t>> kept_pieces(std::size_t from, std::size_t to, std::size_t n) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (auto [b, e] : {std::pair{std::size_t{0}, from}, std::pair{to + 1, n}})
    if (e > b && e - b >= 2) out.emplace_back(b, e);
  return out;
}

// Erases the samples of a stroke between two of its sample indices (the part
// the eraser rubbed), keeping the pieces before and after as new strokes.
Status stroke_erase_part(CommandContext& ctx) {
  const ObjectId id = id_param(ctx.params, "stroke");
  auto obj = object(ctx, id, kStroke);
  if (!obj) return obj.error();
  if (Status s = check_unlocked(ctx, *obj); !s) return s;
  auto from_param = index_param(ctx.params, "from"), to_param = index_param(ctx.params, "to");
  if (!from_param) return from_param.error();
  if (!to_param) return to_param.error();
  const std::size_t from = *from_param, to = *to_param;
  std::vector<PenSample> all;
  for (const json& r : (*obj)["samples"])
    all.push_back({r[0].get<double>(),
                   {r[1].get<double>(), r[2].get<double>(), r[3].get<double>()},
                   glm::dquat(r[4].get<double>(), r[5].get<double>(), r[6].get<double>(), r[7].get<double>())});
  if (from > to || to >= all.size())
    return make_error("erase range " + std::to_string(from) + ".." + std::to_string(to) + " is outside the stroke's " +
                      std::to_string(all.size()) + " samples");
  ctx.tx.erase(id);
  const double tol = obj->value("fit_tolerance_mm", 0.5);
  for (auto [b, e] : kept_pieces(from, to, all.size())) {
    const ObjectId piece = ctx.doc.allocate_id();
    auto p = stroke_object(piece, (*obj)["layer"].get<ObjectId>(), (*obj)["style"],
                           std::vector<PenSample>(all.begin() + static_cast<std::ptrdiff_t>(b),
                                                  all.begin() + static_cast<std::ptrdiff_t>(e)),
                           tol);
    if (!p) return p.error();
    if (Status s = ctx.tx.put(*p); !s) return s;
    ctx.created.push_back(piece);
  }
  return {};
}

// --- ribbons ----------------------------------------------------------------

Status ribbon_draw(CommandContext& ctx) {
  auto samples = samples_param(ctx.params);
  if (!samples) return samples.error();
  const std::vector<double> widths = ctx.params.at("widths_mm").get<std::vector<double>>();
  if (samples->size() < 2)
    return make_error("a ribbon needs at least 2 samples, got " + std::to_string(samples->size()));
  if (widths.size() != samples->size())
    return make_error("widths_mm has " + std::to_string(widths.size()) + " values for " +
                      std::to_string(samples->size()) + " samples");
  for (std::size_t i = 0; i < widths.size(); ++i)
    if (!std::isfinite(widths[i]) || widths[i] <= 0.0 || widths[i] > kMaxWidthMm)
      return make_error("widths_mm[" + std::to_string(i) + "] must be in (0, " + format_number(kMaxWidthMm) +
                        "], got " + format_number(widths[i]));
  auto style = style_from(ctx.params);
  if (!style) return style.error();
  auto layer = target_layer(ctx);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  json cage = json::array();
  for (const geom::Vec3& p : ribbon_cage(*samples, widths)) cage.push_back({p.x, p.y, p.z});
  ctx.created.push_back(id);
  return ctx.tx.put(json{{"id", id},
                         {"kind", kRibbon},
                         {"layer", *layer},
                         {"style", *style},
                         {"samples", samples_to_json(*samples)},
                         {"widths_mm", widths},
                         {"cage", cage}});
}

// Erases samples from..to of a ribbon, keeping the pieces before and after.
Status ribbon_erase_part(CommandContext& ctx) {
  const ObjectId id = id_param(ctx.params, "ribbon");
  auto obj = object(ctx, id, kRibbon);
  if (!obj) return obj.error();
  if (Status s = check_unlocked(ctx, *obj); !s) return s;
  const json& samples = (*obj)["samples"];
  const json& widths = (*obj)["widths_mm"];
  const std::size_t n = samples.size();
  auto from_param = index_param(ctx.params, "from"), to_param = index_param(ctx.params, "to");
  if (!from_param) return from_param.error();
  if (!to_param) return to_param.error();
  const std::size_t from = *from_param, to = *to_param;
  if (from > to || to >= n)
    return make_error("erase range " + std::to_string(from) + ".." + std::to_string(to) + " is outside the ribbon's " +
                      std::to_string(n) + " samples");
  const json& cage = (*obj)["cage"];
  ctx.tx.erase(id);
  for (auto [b, e] : kept_pieces(from, to, n)) {
    const ObjectId piece = ctx.doc.allocate_id();
    json part = *obj;
    part["id"] = piece;
    part["samples"] = json(std::vector<json>(samples.begin() + static_cast<std::ptrdiff_t>(b),
                                             samples.begin() + static_cast<std::ptrdiff_t>(e)));
    part["widths_mm"] = json(std::vector<json>(widths.begin() + static_cast<std::ptrdiff_t>(b),
                                               widths.begin() + static_cast<std::ptrdiff_t>(e)));
    json rows = json::array();
    for (std::size_t row = 0; row < 2; ++row)
      for (std::size_t i = b; i < e; ++i) rows.push_back(cage.at(row * n + i));
    part["cage"] = rows;
    if (Status s = ctx.tx.put(part); !s) return s;
    ctx.created.push_back(piece);
  }
  return {};
}

// --- curves -----------------------------------------------------------------

Result<json> curve_object(ObjectId id, ObjectId layer, const json& style, const std::vector<geom::Vec3>& passage,
                          int degree) {
  auto c = geom::interpolate(passage, {.degree = degree});
  if (!c) return c.error();
  return json{{"id", id},        {"kind", kCurve},           {"layer", layer},
              {"style", style},  {"passage", json::array()}, {"curve", curve_to_json(*c)},
              {"degree", degree}};
}

Status curve_create(CommandContext& ctx) {
  auto points = points_param(ctx.params, "points", kMaxCurvePoints);
  if (!points) return points.error();
  const std::vector<geom::Vec3>& pts = *points;
  auto degree = int_param(ctx.params, "degree", 3, 1, geom::kInterpolationMaxDegree);
  if (!degree) return degree.error();
  auto style = style_from(ctx.params);
  if (!style) return style.error();
  auto layer = target_layer(ctx);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  auto obj = curve_object(id, *layer, *style, pts, *degree);
  if (!obj) return obj.error();
  for (const geom::Vec3& p : pts) (*obj)["passage"].push_back({p.x, p.y, p.z});
  ctx.created.push_back(id);
  return ctx.tx.put(*obj);
}

// The component C of object `id` (of kind `kind`), for commands that read typed
// data rather than JSON; the error names the object and what it is.
template <class C>
Result<const C*> typed(CommandContext& ctx, ObjectId id, const char* kind) {
  if (!ctx.doc.contains(id)) return make_error("no object " + std::to_string(id));
  const ecs::Entity e = ctx.doc.entity(id);
  if (const C* c = ctx.doc.registry().try_get<C>(e)) return c;
  return make_error("object " + std::to_string(id) + " is a " + ctx.doc.registry().get<DocObject>(e).kind +
                    ", not a " + kind);
}

// check_unlocked, from the object's components.
Status check_unlocked(CommandContext& ctx, ObjectId id) {
  const ecs::Registry& r = ctx.doc.registry();
  const auto* ref = r.try_get<LayerRef>(ctx.doc.entity(id));
  if (!ref || !ctx.doc.contains(ref->layer)) return {};
  const auto* layer = r.try_get<Layer>(ctx.doc.entity(ref->layer));
  if (layer && layer->locked)
    return make_error("object " + std::to_string(id) + " is on the locked layer '" + layer->name + "'");
  return {};
}

// A drag's frame: the curve component patched in place (no JSON round trip;
// the entity stays), re-interpolated through its passage points.
Status curve_move_point(CommandContext& ctx) {
  const ObjectId id = id_param(ctx.params, "curve");
  auto curve = typed<Curve>(ctx, id, kCurve);
  if (!curve) return curve.error();
  if (Status s = check_unlocked(ctx, id); !s) return s;
  auto index_or = index_param(ctx.params, "index");
  if (!index_or) return index_or.error();
  const std::size_t index = *index_or;
  if (index >= (*curve)->passage.size())
    return make_error("curve " + std::to_string(id) + " has no passage point " + std::to_string(index));
  auto position = point_param(ctx.params.at("position"), "position");
  if (!position) return position.error();
  std::vector<geom::Vec3> pts = (*curve)->passage;
  pts[index] = *position;
  const json& extra = ctx.doc.registry().get<DocObject>(ctx.doc.entity(id)).extra;
  const json degree = extra.value("degree", json(3));
  auto c = geom::interpolate(pts, {.degree = degree.is_number_integer() ? degree.get<int>() : 3});
  if (!c) return c.error();
  return ctx.tx.patch<Curve>(id, [&](Curve& k) {
    k.passage = std::move(pts);
    k.curve = std::move(*c);
  });
}

// Moves control point (i, j) of a surface. The surface becomes "edited": it
// no longer follows the curves it was made from. Patched in place, as above.
Status surface_move_point(CommandContext& ctx) {
  const ObjectId id = id_param(ctx.params, "surface");
  auto surface = typed<Surface>(ctx, id, kSurface);
  if (!surface) return surface.error();
  if (Status s = check_unlocked(ctx, id); !s) return s;
  const geom::NurbsSurface& ns = (*surface)->surface;
  auto i_param = index_param(ctx.params, "i"), j_param = index_param(ctx.params, "j");
  if (!i_param) return i_param.error();
  if (!j_param) return j_param.error();
  if (*i_param >= static_cast<std::size_t>(ns.count_u) || *j_param >= static_cast<std::size_t>(ns.count_v))
    return make_error("surface " + std::to_string(id) + " has no control point (" + std::to_string(*i_param) + ", " +
                      std::to_string(*j_param) + ")");
  const int i = static_cast<int>(*i_param), j = static_cast<int>(*j_param);
  auto position = point_param(ctx.params.at("position"), "position");
  if (!position) return position.error();
  return ctx.tx.patch<Surface>(id, [&](Surface& k) {
    k.surface.point(i, j) = *position;
    k.construction = "edited";
  });
}

// --- objects ----------------------------------------------------------------

// Applies an affine map to every point-like field of an object's JSON.
void transform_object(json& o, const glm::dmat4& m) {
  auto point = [&](json& p) {
    const glm::dvec4 v = m * glm::dvec4(p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), 1.0);
    p = {v.x, v.y, v.z};
  };
  // The rotation part, for pen orientations: without the scale, and for a
  // mirror (det < 0) the half turn about the mirror's normal that -M is.
  glm::dmat3 linear(m);
  const double det = glm::determinant(linear);
  if (det < 0.0) linear = -linear;
  if (std::abs(det) > 0.0) linear /= std::cbrt(std::abs(det));
  const glm::dquat rot = glm::quat_cast(linear);
  if (o.contains("samples"))
    for (json& s : o["samples"]) {
      const glm::dvec4 v = m * glm::dvec4(s[1].get<double>(), s[2].get<double>(), s[3].get<double>(), 1.0);
      const glm::dquat q = glm::normalize(
          rot * glm::dquat(s[4].get<double>(), s[5].get<double>(), s[6].get<double>(), s[7].get<double>()));
      s = {s[0], v.x, v.y, v.z, q.w, q.x, q.y, q.z};
    }
  for (const char* key : {"passage", "cage", "points"})
    if (o.contains(key) && o[key].is_array())
      for (json& p : o[key]) point(p);
  // The same for a ribbon's two-row cage: swapping its rows keeps its front the front.
  if (det < 0.0 && o.contains("cage") && o["cage"].is_array() && o["cage"].size() % 2 == 0) {
    json& cage = o["cage"];
    const std::size_t n = cage.size() / 2;
    for (std::size_t i = 0; i < n; ++i) std::swap(cage[i], cage[n + i]);
  }
  if (o.contains("curve"))
    for (json& p : o["curve"]["points"]) point(p);
  if (o.contains("surface")) {
    for (json& p : o["surface"]["points"]) point(p);
    // A mirror turns Su x Sv inside out: reversing u keeps the twin's normal
    // the mirror image of the original's (its front stays the front).
    if (det < 0.0)
      if (auto surface = surface_from_json(o["surface"], "surface"); surface)
        o["surface"] = surface_to_json(geom::reverse(*surface, geom::Direction::U));
  }
}

// An affine map that keeps the geometry drawable and undoable: finite, the
// last row [0, 0, 0, 1], each axis scaled within [kMinAxisScale,
// kMaxAxisScale], the axes not (nearly) coplanar (so it is invertible; a
// mirror is fine), the translation within kMaxCoordinateMm.
Status check_matrix(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r]))
        return make_error("matrix[" + std::to_string(4 * c + r) + "] (column " + std::to_string(c) + ", row " +
                          std::to_string(r) + ") is not finite: " + format_number(m[c][r]));
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    return make_error("matrix must be affine (its last row [0, 0, 0, 1]: matrix[3], [7], [11], [15]), got [" +
                      format_number(m[0][3]) + ", " + format_number(m[1][3]) + ", " + format_number(m[2][3]) + ", " +
                      format_number(m[3][3]) + "]");
  double product = 1.0;
  for (int c = 0; c < 3; ++c) {
    const double len = glm::length(glm::dvec3(m[c]));
    if (!(len >= kMinAxisScale && len <= kMaxAxisScale))
      return make_error("matrix column " + std::to_string(c) + " (the " + "xyz"[c] + " axis) scales by " +
                        format_number(len) + ", outside [" + format_number(kMinAxisScale) + ", " +
                        format_number(kMaxAxisScale) + "]");
    product *= len;
  }
  const double det = glm::determinant(glm::dmat3(m));
  if (!(std::abs(det) >= kMinAxisSine * product))
    return make_error("matrix is degenerate: its axes are (nearly) coplanar, determinant " + format_number(det) +
                      " for axis lengths whose product is " + format_number(product));
  for (int r = 0; r < 3; ++r)
    if (std::abs(m[3][r]) > kMaxCoordinateMm)
      return make_error("matrix translation (matrix[" + std::to_string(12 + r) + "]) must be within +-" +
                        format_number(kMaxCoordinateMm) + " mm, got " + format_number(m[3][r]));
  return {};
}

Result<glm::dmat4> matrix_param(const json& p) {
  glm::dmat4 m(1.0);
  if (p.contains("offset")) {
    auto t = point_param(p["offset"], "offset");
    if (!t) return t.error();
    m[3] = glm::dvec4(*t, 1.0);
  } else if (p.contains("matrix")) {
    const json& a = p["matrix"];
    if (!a.is_array() || a.size() != 16) return make_error("matrix must be 16 numbers, column-major, got " + a.dump());
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) {
        const json& v = a[static_cast<std::size_t>(4 * c + r)];
        if (!v.is_number())
          return make_error("matrix[" + std::to_string(4 * c + r) + "] must be a number, got " + v.dump());
        m[c][r] = v.get<double>();
      }
    if (Status s = check_matrix(m); !s) return s.error();
  } else {
    return make_error("needs an \"offset\" [x, y, z] or a \"matrix\" (16 numbers)");
  }
  return m;
}

Status object_transform(CommandContext& ctx) {
  auto m = matrix_param(ctx.params);
  if (!m) return m.error();
  for (ObjectId id : ids_param(ctx.params, "objects")) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    if ((*obj)["kind"] == kLayer) return make_error("object " + std::to_string(id) + " is a layer");
    if (Status s = check_unlocked(ctx, *obj); !s) return s;
    transform_object(*obj, *m);
    if (Status s = ctx.tx.put(*obj); !s) return s;
  }
  return {};
}

Status object_copy(CommandContext& ctx) {
  glm::dmat4 m(1.0);
  if (ctx.params.contains("offset") || ctx.params.contains("matrix")) {
    auto mm = matrix_param(ctx.params);
    if (!mm) return mm.error();
    m = *mm;
  }
  for (ObjectId id : ids_param(ctx.params, "objects")) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    if ((*obj)["kind"] == kLayer) return make_error("object " + std::to_string(id) + " is a layer");
    json copy = *obj;
    copy["id"] = ctx.doc.allocate_id();
    copy.erase("mirror_twin");
    copy.erase("mirror_plane");
    transform_object(copy, m);
    if (Status s = ctx.tx.put(copy); !s) return s;
    ctx.created.push_back(copy["id"].get<ObjectId>());
  }
  return {};
}

// --- mirror twins -------------------------------------------------------------

Result<glm::dmat4> mirror_matrix(const json& plane) {
  if (!plane.is_array() || plane.size() != 4) return make_error("plane must be [nx, ny, nz, d] (n.x = d)");
  for (std::size_t k = 0; k < 4; ++k)
    if (!plane[k].is_number() || !std::isfinite(plane[k].get<double>()))
      return make_error("plane[" + std::to_string(k) + "] must be a finite number, got " + text(plane[k]));
  glm::dvec3 n(plane[0].get<double>(), plane[1].get<double>(), plane[2].get<double>());
  const double len = glm::length(n);
  if (!(len > 0.0) || !std::isfinite(len)) return make_error("the mirror plane's normal is zero (or overflows)");
  if (std::abs(plane[3].get<double>() / len) > kMaxCoordinateMm)
    return make_error("the mirror plane is farther than " + format_number(kMaxCoordinateMm) +
                      " mm from the origin: d = " + format_number(plane[3].get<double>() / len) + " mm");
  const double d = plane[3].get<double>() / len;
  n /= len;
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = (c == r ? 1.0 : 0.0) - 2.0 * n[c] * n[r];
  m[3] = glm::dvec4(2.0 * d * n, 1.0);
  return m;
}

// A surface that reaches the mirror plane within kWeldMm has its control
// points there moved onto it, so it and its twin meet without a gap along
// the car's centre line (a section clicked a millimetre short of the plane
// would otherwise leave a visible slit between the halves).
constexpr double kWeldMm = 4.0;
void weld_to_plane(json& o, const json& plane) {
  if (!o.contains("surface") || !plane.is_array() || plane.size() != 4) return;
  glm::dvec3 n(plane[0].get<double>(), plane[1].get<double>(), plane[2].get<double>());
  const double len = glm::length(n);
  if (!(len > 0.0)) return;
  const double d = plane[3].get<double>() / len;
  n /= len;
  for (json& p : o["surface"]["points"]) {
    const glm::dvec3 v(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    const double off = glm::dot(n, v) - d;
    if (off != 0.0 && std::abs(off) <= kWeldMm) {
      const glm::dvec3 w = v - off * n;
      p = {w.x, w.y, w.z};
    }
  }
}

// A plane [nx, ny, nz, d] (checked by mirror_matrix) with a unit normal, as links keep it.
json unit_plane(const json& plane) {
  const glm::dvec3 n(plane[0].get<double>(), plane[1].get<double>(), plane[2].get<double>());
  const double len = glm::length(n);
  return {n.x / len, n.y / len, n.z / len, plane[3].get<double>() / len};
}

// The plane of a link, as an object's JSON has it (none written: the default).
json link_plane(const json& obj) {
  if (auto it = obj.find("mirror_plane"); it != obj.end()) return *it;
  return json(kDefaultMirrorPlane);
}

// The mirror image of an object (drawn or edited on one side of the car's
// centre plane), linked to it with the plane: editing either one later
// updates the other, in the same transaction (keep_mirror_twins), until unlinked.
Status object_mirror(CommandContext& ctx) {
  const ObjectId id = id_param(ctx.params, "object");
  auto obj = object(ctx, id);
  if (!obj) return obj.error();
  if ((*obj)["kind"] == kLayer) return make_error("object " + std::to_string(id) + " is a layer");
  auto m = mirror_matrix(ctx.params.at("plane"));
  if (!m) return m.error();
  const json plane = unit_plane(ctx.params.at("plane"));
  weld_to_plane(*obj, plane);
  json twin = *obj;
  const ObjectId twin_id = ctx.doc.allocate_id();
  twin["id"] = twin_id;
  transform_object(twin, *m);
  if (ctx.params.value("link", true)) {
    twin["mirror_twin"] = id;
    (*obj)["mirror_twin"] = twin_id;
    twin["mirror_plane"] = (*obj)["mirror_plane"] = plane;
  } else {
    twin.erase("mirror_twin");
    twin.erase("mirror_plane");
  }
  if (Status s = ctx.tx.put(*obj); !s) return s;
  ctx.created.push_back(twin_id);
  return ctx.tx.put(twin);
}

// Rewrites an object's linked twin as its mirror image, about the given plane
// (which the link keeps from then on) or the link's own.
Status object_mirror_update(CommandContext& ctx) {
  const ObjectId id = id_param(ctx.params, "object");
  auto obj = object(ctx, id);
  if (!obj) return obj.error();
  if (!obj->contains("mirror_twin")) return make_error("object " + std::to_string(id) + " has no mirror twin");
  const ObjectId twin_id = (*obj)["mirror_twin"].get<ObjectId>();
  auto twin_now = object(ctx, twin_id);
  if (!twin_now)
    return make_error("object " + std::to_string(id) + "'s mirror twin " + std::to_string(twin_id) + " is gone");
  const bool given = ctx.params.contains("plane");
  auto m = mirror_matrix(given ? ctx.params["plane"] : link_plane(*obj));
  if (!m) return m.error();
  const json plane = given ? unit_plane(ctx.params["plane"]) : link_plane(*obj);  // a link's is kept as it is
  json welded = *obj;
  weld_to_plane(welded, plane);
  if (given) welded["mirror_plane"] = plane;
  if (welded != *obj)
    if (Status s = ctx.tx.put(welded); !s) return s;
  json twin = welded;
  twin["id"] = twin_id;
  twin["mirror_twin"] = id;
  twin["mirror_plane"] = plane;
  transform_object(twin, *m);
  return ctx.tx.put(twin);
}

Status object_unlink_mirror(CommandContext& ctx) {
  for (ObjectId id : ids_param(ctx.params, "objects")) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    if (!obj->contains("mirror_twin")) continue;
    const ObjectId twin_id = (*obj)["mirror_twin"].get<ObjectId>();
    obj->erase("mirror_twin");
    obj->erase("mirror_plane");
    if (Status s = ctx.tx.put(*obj); !s) return s;
    if (auto twin = object(ctx, twin_id)) {
      twin->erase("mirror_twin");
      twin->erase("mirror_plane");
      if (Status s = ctx.tx.put(*twin); !s) return s;
    }
  }
  return {};
}

Status object_delete(CommandContext& ctx) {
  for (ObjectId id : ids_param(ctx.params, "objects")) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    if ((*obj)["kind"] == kLayer) {
      // A layer goes with everything on it.
      for (ObjectId other : ctx.doc.ids())
        if (auto o = ctx.doc.get(other); o && o->value("layer", ObjectId{0}) == id) ctx.tx.erase(other);
      if (ctx.doc.settings().active_layer == id) {
        json settings = ctx.doc.settings_json();
        settings["active_layer"] = 0;
        if (Status s = ctx.tx.set_settings(settings); !s) return s;
      }
    } else if (Status s = check_unlocked(ctx, *obj); !s) {
      return s;
    }
    ctx.tx.erase(id);
  }
  return {};
}

Status object_set_style(CommandContext& ctx) {
  if (Status st = check_style(ctx.params); !st) return st;
  for (ObjectId id : ids_param(ctx.params, "objects")) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    json& style = (*obj)["style"];
    if (style.is_null()) style = *style_from(json::object());
    if (ctx.params.contains("colour")) style["colour"] = ctx.params["colour"];
    if (ctx.params.contains("width_mm")) style["width_mm"] = ctx.params["width_mm"];
    if (Status s = ctx.tx.put(*obj); !s) return s;
  }
  return {};
}

Status object_set_layer(CommandContext& ctx) {
  const ObjectId layer = id_param(ctx.params, "layer");
  if (auto l = object(ctx, layer, kLayer); !l) return l.error();
  for (ObjectId id : ids_param(ctx.params, "objects")) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    (*obj)["layer"] = layer;
    if (Status s = ctx.tx.put(*obj); !s) return s;
  }
  return {};
}

// --- surfaces ---------------------------------------------------------------

Result<geom::NurbsCurve> curve_of(CommandContext& ctx, ObjectId id) {
  auto obj = object(ctx, id);
  if (!obj) return obj.error();
  if (!obj->contains("curve"))
    return make_error("object " + std::to_string(id) + " (" + (*obj)["kind"].get<std::string>() + ") has no curve");
  return curve_from_json((*obj)["curve"], "object " + std::to_string(id));
}

Status surface_create(CommandContext& ctx, const std::string& construction) {
  auto style = style_from(ctx.params);
  if (!style) return style.error();
  std::vector<ObjectId> ids = ids_param(ctx.params, "curves");
  std::vector<geom::NurbsCurve> curves;
  for (ObjectId id : ids) {
    auto c = curve_of(ctx, id);
    if (!c) return c.error();
    curves.push_back(std::move(*c));
  }
  auto need = [&](std::size_t n) -> Status {
    if (curves.size() != n)
      return make_error(construction + " takes " + std::to_string(n) + " curves, got " + std::to_string(curves.size()));
    return {};
  };
  Result<geom::NurbsSurface> s = make_error("unknown construction");
  if (construction == "ruled") {
    if (Status st = need(2); !st) return st;
    s = geom::ruled_surface(curves[0], curves[1]);
  } else if (construction == "loft") {
    auto degree_v = int_param(ctx.params, "degree_v", 3, 1, geom::kInterpolationMaxDegree);
    if (!degree_v) return degree_v.error();
    auto l = geom::loft(curves, {.degree_v = *degree_v});
    if (!l) return l.error();
    s = std::move(l->surface);
  } else if (construction == "sweep" && ctx.params.contains("path")) {
    // The paper's sweep: the basis curve dragged along a path; the path becomes a curve too.
    if (Status st = need(1); !st) return st;
    auto path_points = points_param(ctx.params, "path", kMaxCurvePoints);
    if (!path_points) return path_points.error();
    const std::vector<geom::Vec3>& pts = *path_points;
    auto layer = target_layer(ctx);
    if (!layer) return layer.error();
    const ObjectId path_id = ctx.doc.allocate_id();
    auto path = curve_object(path_id, *layer, *style, pts, 3);
    if (!path) return make_error("the sweep's path: " + path.error().message);
    for (const geom::Vec3& p : pts) (*path)["passage"].push_back({p.x, p.y, p.z});
    auto path_curve = curve_from_json((*path)["curve"], "the sweep's path");
    if (!path_curve) return path_curve.error();
    s = geom::sweep(curves[0], *path_curve);
    if (!s) return s.error();
    if (Status st = ctx.tx.put(*path); !st) return st;
    ctx.created.push_back(path_id);
    ids.push_back(path_id);
  } else if (construction == "sweep") {
    if (Status st = need(2); !st) return st;
    s = geom::sweep(curves[0], curves[1]);
  } else if (construction == "t_type") {
    if (Status st = need(2); !st) return st;
    auto tolerance = number_param(ctx.params, "crossing_tolerance_mm", 2.0, kMinToleranceMm, kMaxCoordinateMm);
    if (!tolerance) return tolerance.error();
    s = geom::t_type_surface(curves[0], curves[1], {.crossing_tolerance = *tolerance});
  } else if (construction == "coons") {
    if (Status st = need(4); !st) return st;
    auto tolerance = number_param(ctx.params, "corner_tolerance_mm", 0.5, kMinToleranceMm, kMaxCoordinateMm);
    if (!tolerance) return tolerance.error();
    s = geom::coons_surface(curves, {.corner_tolerance = *tolerance});
  } else if (construction == "extrude") {
    if (Status st = need(1); !st) return st;
    auto offset = point_param(ctx.params.at("offset"), "offset");
    if (!offset) return offset.error();
    s = geom::extrude(curves[0], *offset);
  }
  if (!s) return s.error();
  auto layer = target_layer(ctx);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  ctx.created.push_back(id);
  json params = ctx.params;
  params.erase("curves");
  params.erase("path");
  return ctx.tx.put({{"id", id},
                     {"kind", kSurface},
                     {"layer", *layer},
                     {"style", *style},
                     {"surface", surface_to_json(*s)},
                     {"construction", construction},
                     {"sources", ids},
                     {"parameters", params}});
}
Status surface_ruled(CommandContext& c) { return surface_create(c, "ruled"); }
Status surface_loft(CommandContext& c) { return surface_create(c, "loft"); }
Status surface_sweep(CommandContext& c) { return surface_create(c, "sweep"); }
Status surface_t_type(CommandContext& c) { return surface_create(c, "t_type"); }
Status surface_coons(CommandContext& c) { return surface_create(c, "coons"); }
Status surface_extrude(CommandContext& c) { return surface_create(c, "extrude"); }

// --- document state -----------------------------------------------------------

Status mirror_toggle(CommandContext& ctx) {
  json settings = ctx.doc.settings_json();
  settings["mirror"] = ctx.params.contains("on") ? ctx.params["on"].get<bool>() : !settings["mirror"].get<bool>();
  return ctx.tx.set_settings(settings);
}

Status workspace_set(CommandContext& ctx) {
  auto m = matrix_param(ctx.params);
  if (!m) return m.error();
  json settings = ctx.doc.settings_json();
  json w = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) w.push_back((*m)[c][r]);
  settings["workspace"] = w;
  return ctx.tx.set_settings(settings);
}

Status guide_create(CommandContext& ctx) {
  auto points = points_param(ctx.params, "points", std::numeric_limits<std::size_t>::max());
  if (!points) return points.error();
  json pts = json::array();
  for (const geom::Vec3& v : *points) pts.push_back({v.x, v.y, v.z});
  if (pts.empty()) return make_error("a guide needs at least one point");
  auto layer = target_layer(ctx);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  ctx.created.push_back(id);
  return ctx.tx.put({{"id", id},
                     {"kind", kGuide},
                     {"layer", *layer},
                     {"shape", ctx.params.value("shape", "polyline")},
                     {"points", pts}});
}

}  // namespace

// editor.h: mirror twins follow whatever a command did to their objects, in its transaction.
Status keep_mirror_twins(Document& doc, Transaction& tx, std::vector<ObjectId>& created, const json& mirror_plane) {
  // What the command did (an object written back unchanged is no change), before the twins add to it.
  std::vector<ObjectId> changed;
  std::vector<json> erased;  // the before states of what it erased
  for (const ObjectChange& c : tx.delta().objects) {
    if (c.before == c.after) continue;
    changed.push_back(c.id);
    if (c.after.is_null() && c.before.json().is_object()) erased.push_back(c.before.json());
  }
  const auto was_changed = [&](ObjectId id) { return std::find(changed.begin(), changed.end(), id) != changed.end(); };
  const auto run = [&](Status (*command)(CommandContext&), const json& params, std::vector<ObjectId>* made) {
    CommandContext ctx{doc, tx, params, {}};
    Status s = command(ctx);
    if (s && made) made->insert(made->end(), ctx.created.begin(), ctx.created.end());
    return s;
  };
  // Linked twins follow their object (unless the command changed both: the mirror itself, a move of both).
  for (const ObjectId id : changed) {
    if (!doc.contains(id)) continue;
    const auto* link = doc.registry().try_get<MirrorTwin>(doc.entity(id));
    const ObjectId twin = link ? link->twin : 0;
    if (twin == 0 || !doc.contains(twin) || was_changed(twin)) continue;
    if (Status s = run(object_mirror_update, {{"object", id}}, nullptr); !s)
      return make_error("object " + std::to_string(id) + "'s mirror twin " + std::to_string(twin) + ": " +
                        s.error().message);
  }
  // A linked twin goes with its object.
  json replaced_plane;  // the plane of the last link erased
  for (const json& before : erased) {
    const ObjectId twin = before.value("mirror_twin", ObjectId{0});
    if (twin == 0 || !doc.contains(twin)) continue;
    replaced_plane = link_plane(before);
    CommandContext ctx{doc, tx, json::object(), {}};
    if (Status s = check_unlocked(ctx, *doc.get(twin)); !s)
      return make_error("object " + std::to_string(before.value("id", ObjectId{0})) +
                        "'s mirror twin: " + s.error().message);
    tx.erase(twin);
  }
  // What replaces a linked object (the pieces the eraser leaves) is mirrored and linked in its
  // place; with mirror drawing, everything the command made.
  if (mirror_plane.is_null() && replaced_plane.is_null()) return {};
  const json& plane = mirror_plane.is_null() ? replaced_plane : mirror_plane;
  const std::vector<ObjectId> made = created;
  for (const ObjectId id : made)
    if (const auto o = doc.get(id); o && (*o)["kind"] != kLayer)
      if (Status s = run(object_mirror, {{"object", id}, {"plane", plane}}, &created); !s)
        return make_error("the mirror image of object " + std::to_string(id) + ": " + s.error().message);
  return {};
}

}  // namespace spatial::document

using namespace spatial::document;
SPATIAL_REGISTER_COMMAND("layer.create", "Create a layer {name, activate}", layer_create)
SPATIAL_REGISTER_COMMAND("layer.set_visible", "Show or hide a layer {layer, visible}", layer_set_visible)
SPATIAL_REGISTER_COMMAND("layer.set_locked", "Lock or unlock a layer {layer, locked}", layer_set_locked)
SPATIAL_REGISTER_COMMAND("layer.rename", "Rename a layer {layer, name}", layer_rename)
SPATIAL_REGISTER_COMMAND("layer.set_active", "Choose the active layer {layer}", layer_set_active)
SPATIAL_REGISTER_COMMAND("stroke.draw",
                         "A rough-sketch line {samples (at most 100000), colour, width_mm (0, 1000], layer, "
                         "tolerance_mm [0.001, 100]}",
                         stroke_draw)
SPATIAL_REGISTER_COMMAND("stroke.erase_part",
                         "Rub out samples from..to of a stroke, keeping the rest {stroke, from, to}", stroke_erase_part)
SPATIAL_REGISTER_COMMAND("ribbon.draw",
                         "A surface-sketch ribbon {samples (with orientations), widths_mm, colour, layer}", ribbon_draw)
SPATIAL_REGISTER_COMMAND("ribbon.erase_part",
                         "Rub out samples from..to of a ribbon, keeping the rest {ribbon, from, to}", ribbon_erase_part)
SPATIAL_REGISTER_COMMAND(
    "curve.create", "An interpolating NURBS curve {points (at most 10000), degree [1, 15], colour, width_mm, layer}",
    curve_create)
SPATIAL_REGISTER_COMMAND("curve.move_point", "Move a passage point {curve, index, position}", curve_move_point)
SPATIAL_REGISTER_COMMAND("surface.move_point", "Move a control point {surface, i, j, position}", surface_move_point)
SPATIAL_REGISTER_COMMAND("object.move", "Move or transform objects {objects, offset | matrix}", object_transform)
SPATIAL_REGISTER_COMMAND("object.copy", "Copy objects {objects, offset | matrix}", object_copy)
SPATIAL_REGISTER_COMMAND("object.mirror",
                         "The mirror image of an object, linked {object, plane: [nx, ny, nz, d], link}", object_mirror)
SPATIAL_REGISTER_COMMAND("object.mirror_update",
                         "Rewrite an object's linked twin as its mirror image {object, plane (default: the link's)}",
                         object_mirror_update)
SPATIAL_REGISTER_COMMAND("object.unlink_mirror", "Unlink mirror twins {objects}", object_unlink_mirror)
SPATIAL_REGISTER_COMMAND("object.delete", "Delete objects (a layer with its contents) {objects}", object_delete)
SPATIAL_REGISTER_COMMAND("object.set_style", "Colour and width {objects, colour, width_mm}", object_set_style)
SPATIAL_REGISTER_COMMAND("object.set_layer", "Move objects to a layer {objects, layer}", object_set_layer)
SPATIAL_REGISTER_COMMAND("surface.create_ruled", "Ruled surface {curves: [a, b]}", surface_ruled)
SPATIAL_REGISTER_COMMAND("surface.create_loft", "Lofted surface {curves: [...], degree_v}", surface_loft)
SPATIAL_REGISTER_COMMAND("surface.create_sweep",
                         "Swept surface {curves: [profile, path]} or {curves: [profile], path: [points]} (the path "
                         "made a curve too)",
                         surface_sweep)
SPATIAL_REGISTER_COMMAND("surface.create_t_type", "T-type surface {curves: [profile, rail]}", surface_t_type)
SPATIAL_REGISTER_COMMAND("surface.create_coons", "Coons surface {curves: [4 boundaries]}", surface_coons)
SPATIAL_REGISTER_COMMAND("surface.create_extrude", "Extrusion {curves: [curve], offset}", surface_extrude)
SPATIAL_REGISTER_COMMAND("mirror.toggle", "Mirror drawing on or off {on}", mirror_toggle)
SPATIAL_REGISTER_COMMAND("workspace.set", "The workspace transform {matrix}", workspace_set)
SPATIAL_REGISTER_COMMAND("guide.create", "A guide line or structure {shape, points}", guide_create)
