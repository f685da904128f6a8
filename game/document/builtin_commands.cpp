// The document's own commands. Parameters are JSON; ids are ObjectIds.
// Each command checks its input and reports what is wrong; it changes the
// document only through ctx.tx, so every one of them can be undone.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <glm/matrix.hpp>
#include <limits>
#include <optional>
#include <tuple>

#include "engine/core/format.h"
#include "engine/geom/curve_edit.h"
#include "engine/geom/curve_query.h"
#include "engine/geom/fit.h"
#include "engine/geom/surface_construct.h"
#include "game/document/drawing_commands.h"
#include "game/document/editor.h"
#include "game/document/object_kind.h"
#include "game/document/ribbon_cage.h"

namespace spatial::document {
namespace {

using nlohmann::json;

// The bounds of the commands' numbers. Every number is checked for NaN and
// infinity too; a refusal names the field and the value.
constexpr double kMaxCoordinateMm = param::kMaxCoordinateMm;       // |x|, |y|, |z| of a point or offset: a kilometre
// kMinToleranceMm, kMaxToleranceMm: drawing_commands.h
// kMaxWidthMm, kMaxCurvePoints: drawing_commands.h
constexpr double kMinAxisScale = 1e-3, kMaxAxisScale = 1e3;        // each axis of a matrix (object.move, workspace.set)
constexpr double kMinAxisSine = 1e-3;  // |det| / (product of the axes' lengths): not (nearly) flat

Result<json> object(CommandContext& ctx, ObjectId id, const char* expected_kind = nullptr) {
  auto j = ctx.doc.get(id);
  if (!j) return make_error("no object " + std::to_string(id));
  if (expected_kind && (*j)["kind"] != expected_kind)
    return make_error("object " + std::to_string(id) + " is a " + (*j)["kind"].get<std::string>() + ", not a " +
                      expected_kind);
  return *j;
}

// The layer a new object goes on: the given one, else the active one, else a new "Layer 1".
Result<ObjectId> target_layer(CommandContext& ctx, ObjectId layer) {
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

Status check_unlocked(CommandContext& ctx, ObjectId id);  // below, from the object's components
// The same, for an object of the document as its JSON (get()) has it.
Status check_unlocked(CommandContext& ctx, const json& obj) { return check_unlocked(ctx, obj["id"].get<ObjectId>()); }

// --- parameters (command_params.h): one struct per command ------------------

using param::Rgba;

// NewObject and CurveCreate: drawing_commands.h (tools submit them typed).

struct LayerCreate {
  std::optional<std::string> name;
  bool activate = true;
  static constexpr auto fields() {
    return std::tuple{param::text("name", &LayerCreate::name, "its name (default 'Layer N', N the count)"),
                      param::flag("activate", &LayerCreate::activate, "make it the active layer (default true)")};
  }
};
struct LayerVisible {
  ObjectId layer = 0;
  bool visible = true;
  static constexpr auto fields() {
    return std::tuple{param::id("layer", &LayerVisible::layer, "the layer").required(),
                      param::flag("visible", &LayerVisible::visible, "shown or hidden").required()};
  }
};
struct LayerLocked {
  ObjectId layer = 0;
  bool locked = false;
  static constexpr auto fields() {
    return std::tuple{param::id("layer", &LayerLocked::layer, "the layer").required(),
                      param::flag("locked", &LayerLocked::locked, "locked (nothing on it can change) or not").required()};
  }
};
struct LayerRename {
  ObjectId layer = 0;
  std::string name;
  static constexpr auto fields() {
    return std::tuple{param::id("layer", &LayerRename::layer, "the layer").required(),
                      param::text("name", &LayerRename::name, "its new name").required()};
  }
};
struct LayerActive {
  ObjectId layer = 0;
  static constexpr auto fields() {
    return std::tuple{param::id("layer", &LayerActive::layer, "the layer new objects go on").required()};
  }
};

struct StrokeErase {
  ObjectId stroke = 0;
  std::size_t from = 0, to = 0;
  static constexpr auto fields() {
    return std::tuple{param::id("stroke", &StrokeErase::stroke, "the stroke").required(),
                      param::index("from", &StrokeErase::from, "the first sample rubbed out").required(),
                      param::index("to", &StrokeErase::to, "the last sample rubbed out").required()};
  }
};
struct RibbonErase {
  ObjectId ribbon = 0;
  std::size_t from = 0, to = 0;
  static constexpr auto fields() {
    return std::tuple{param::id("ribbon", &RibbonErase::ribbon, "the ribbon").required(),
                      param::index("from", &RibbonErase::from, "the first sample rubbed out").required(),
                      param::index("to", &RibbonErase::to, "the last sample rubbed out").required()};
  }
};
struct CurveMovePoint {
  ObjectId curve = 0;
  std::size_t index = 0;
  geom::Vec3 position{0.0};
  static constexpr auto fields() {
    return std::tuple{param::id("curve", &CurveMovePoint::curve, "the curve").required(),
                      param::index("index", &CurveMovePoint::index, "which passage point, from 0").required(),
                      param::point("position", &CurveMovePoint::position, "where it goes, mm").required()};
  }
};
struct SurfaceMovePoint {
  ObjectId surface = 0;
  std::size_t i = 0, j = 0;
  geom::Vec3 position{0.0};
  static constexpr auto fields() {
    return std::tuple{param::id("surface", &SurfaceMovePoint::surface, "the surface").required(),
                      param::index("i", &SurfaceMovePoint::i, "the control point's row (u), from 0").required(),
                      param::index("j", &SurfaceMovePoint::j, "the control point's column (v), from 0").required(),
                      param::point("position", &SurfaceMovePoint::position, "where it goes, mm").required()};
  }
};
// An affine map given as an offset or a matrix (object.move, object.copy, workspace.set).
struct Placement {
  std::optional<geom::Vec3> offset;
  std::optional<param::Matrix16> matrix;
  static constexpr auto placement_fields(const char* offset_doc, const char* matrix_doc) {
    return std::tuple{param::point("offset", &Placement::offset, offset_doc),
                      param::matrix("matrix", &Placement::matrix, matrix_doc)};
  }
};
struct ObjectsPlaced : Placement {
  std::vector<ObjectId> objects;
  static constexpr auto fields() {
    return std::tuple_cat(std::tuple{param::ids("objects", &ObjectsPlaced::objects, "what it moves").required()},
                          placement_fields("a translation, mm (this or matrix)",
                                           "an affine map, 16 numbers, column-major (this or offset)"));
  }
};
struct ObjectsCopied : Placement {
  std::vector<ObjectId> objects;
  static constexpr auto fields() {
    return std::tuple_cat(std::tuple{param::ids("objects", &ObjectsCopied::objects, "what it copies").required()},
                          placement_fields("where the copies go, mm (default: in place)",
                                           "an affine map for the copies, 16 numbers, column-major"));
  }
};
struct WorkspaceSet : Placement {
  static constexpr auto fields() {
    return placement_fields("a translation, mm (this or matrix)",
                            "document -> screen frame, 16 numbers, column-major (this or offset)");
  }
};
struct ObjectMirror {
  ObjectId object = 0;
  Rgba plane{};
  bool link = true;
  static constexpr auto fields() {
    return std::tuple{param::id("object", &ObjectMirror::object, "what is mirrored").required(),
                      param::plane("plane", &ObjectMirror::plane, "the mirror plane [nx, ny, nz, d], n.x = d").required(),
                      param::flag("link", &ObjectMirror::link, "keep the two mirrored from now on (default true)")};
  }
};
struct MirrorUpdate {
  ObjectId object = 0;
  std::optional<Rgba> plane;
  static constexpr auto fields() {
    return std::tuple{param::id("object", &MirrorUpdate::object, "the object whose twin is rewritten").required(),
                      param::plane("plane", &MirrorUpdate::plane, "a new plane for the link (default: the link's)")};
  }
};
struct Objects {
  std::vector<ObjectId> objects;
  static constexpr auto fields() {
    return std::tuple{param::ids("objects", &Objects::objects, "the objects").required()};
  }
};
struct SetStyle {
  std::vector<ObjectId> objects;
  std::optional<Rgba> colour;
  std::optional<double> width_mm;
  static constexpr auto fields() {
    return std::tuple{param::ids("objects", &SetStyle::objects, "the objects").required(),
                      param::colour("colour", &SetStyle::colour, "the colour (default: unchanged)"),
                      param::number("width_mm", &SetStyle::width_mm, "width, mm (default: unchanged)", 0.0,
                                    kMaxWidthMm, /*above_lo=*/true)};
  }
};
struct SetLayer {
  std::vector<ObjectId> objects;
  ObjectId layer = 0;
  static constexpr auto fields() {
    return std::tuple{param::ids("objects", &SetLayer::objects, "the objects").required(),
                      param::id("layer", &SetLayer::layer, "the layer they go to").required()};
  }
};
// Every surface construction's parameters; each command lists those it takes.
struct SurfaceCreate : NewObject {
  std::vector<ObjectId> curves;
  int degree_v = 3;
  std::optional<std::vector<geom::Vec3>> path;
  double crossing_tolerance_mm = 2.0, corner_tolerance_mm = 0.5;
  geom::Vec3 offset{0.0};
  static constexpr auto curves_field(const char* doc) {
    return std::tuple{param::ids("curves", &SurfaceCreate::curves, doc).required()};
  }
};
struct SurfaceRuled : SurfaceCreate {
  static constexpr auto fields() { return std::tuple_cat(curves_field("[a, b]: the two curves it joins"), new_object_fields()); }
};
struct SurfaceLoft : SurfaceCreate {
  static constexpr auto fields() {
    return std::tuple_cat(curves_field("the sections, in order (two or more)"),
                          std::tuple{param::integer("degree_v", &SurfaceCreate::degree_v,
                                                    "the degree across the sections (default 3)", 1,
                                                    geom::kInterpolationMaxDegree)},
                          new_object_fields());
  }
};
struct SurfaceSweep : SurfaceCreate {
  static constexpr auto fields() {
    return std::tuple_cat(
        curves_field("[profile, path], or [profile] with path"),
        std::tuple{param::points("path", &SurfaceCreate::path,
                                 "the path as points (it becomes a curve too); with one curve", kMaxCurvePoints)},
        new_object_fields());
  }
};
struct SurfaceTType : SurfaceCreate {
  static constexpr auto fields() {
    return std::tuple_cat(curves_field("[profile, rail]"),
                          std::tuple{param::number("crossing_tolerance_mm", &SurfaceCreate::crossing_tolerance_mm,
                                                   "how far apart the curves may cross, mm (default 2)",
                                                   kMinToleranceMm, kMaxCoordinateMm)},
                          new_object_fields());
  }
};
struct SurfaceCoons : SurfaceCreate {
  static constexpr auto fields() {
    return std::tuple_cat(curves_field("the four boundaries, in order around"),
                          std::tuple{param::number("corner_tolerance_mm", &SurfaceCreate::corner_tolerance_mm,
                                                   "how far apart the corners may be, mm (default 0.5)",
                                                   kMinToleranceMm, kMaxCoordinateMm)},
                          new_object_fields());
  }
};
struct SurfaceExtrude : SurfaceCreate {
  static constexpr auto fields() {
    return std::tuple_cat(curves_field("[curve]"),
                          std::tuple{param::point("offset", &SurfaceCreate::offset, "the extrusion, mm").required()},
                          new_object_fields());
  }
};
struct MirrorToggle {
  std::optional<bool> on;
  static constexpr auto fields() {
    return std::tuple{param::flag("on", &MirrorToggle::on, "on or off (default: the other way)")};
  }
};
struct GuideCreate {
  std::vector<geom::Vec3> points;
  std::string shape = "polyline";
  ObjectId layer = 0;
  static constexpr auto fields() {
    return std::tuple{
        param::points("points", &GuideCreate::points, "its points, mm (a box: two opposite corners)",
                      std::numeric_limits<std::size_t>::max())
            .required(),
        param::text("shape", &GuideCreate::shape, "line, polyline, box or mesh (default polyline)"),
        param::id("layer", &GuideCreate::layer, "the layer it goes on (default: the active layer)")};
  }
};

// The style of a new object, as its JSON holds it.
json style_json(const NewObject& p) {
  const Rgba c = p.colour.value_or(Rgba{0.1, 0.1, 0.1, 1.0});
  return {{"colour", {c[0], c[1], c[2], c[3]}}, {"width_mm", p.width_mm.value_or(1.0)}};
}

glm::dmat4 to_matrix(const param::Matrix16& a) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = a[static_cast<std::size_t>(4 * c + r)];
  return m;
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

// Refused when the object is on a locked layer.
Status check_unlocked(CommandContext& ctx, ObjectId id) {
  const ecs::Registry& r = ctx.doc.registry();
  const auto* ref = r.try_get<LayerRef>(ctx.doc.entity(id));
  if (!ref || !ctx.doc.contains(ref->layer)) return {};
  const auto* layer = r.try_get<Layer>(ctx.doc.entity(ref->layer));
  if (layer && layer->locked)
    return make_error("object " + std::to_string(id) + " is on the locked layer '" + layer->name + "'");
  return {};
}

// --- layers -----------------------------------------------------------------

Status layer_create(CommandContext& ctx, const LayerCreate& p) {
  const ObjectId id = ctx.doc.allocate_id();
  std::size_t layers = 0;  // unnamed: "Layer N", the document's Nth layer (ids are not counts)
  for (const ObjectId other : ctx.doc.ids())
    if (ctx.doc.registry().has<Layer>(ctx.doc.entity(other))) ++layers;
  const std::string name = p.name.value_or("Layer " + std::to_string(layers + 1));
  if (Status s = ctx.tx.put({{"id", id}, {"kind", kLayer}, {"name", name}, {"visible", true}, {"locked", false}}); !s)
    return s;
  ctx.created.push_back(id);
  if (ctx.doc.settings().active_layer == 0 || p.activate) {
    json settings = ctx.doc.settings_json();
    settings["active_layer"] = id;
    return ctx.tx.set_settings(settings);
  }
  return {};
}

// A layer's component, patched in place.
Status layer_patch(CommandContext& ctx, ObjectId layer, const std::function<void(Layer&)>& edit) {
  if (auto l = typed<Layer>(ctx, layer, kLayer); !l) return l.error();
  return ctx.tx.patch<Layer>(layer, edit);
}
Status layer_set_visible(CommandContext& ctx, const LayerVisible& p) {
  return layer_patch(ctx, p.layer, [&](Layer& l) { l.visible = p.visible; });
}
Status layer_set_locked(CommandContext& ctx, const LayerLocked& p) {
  return layer_patch(ctx, p.layer, [&](Layer& l) { l.locked = p.locked; });
}
Status layer_rename(CommandContext& ctx, const LayerRename& p) {
  return layer_patch(ctx, p.layer, [&](Layer& l) { l.name = p.name; });
}

Status layer_set_active(CommandContext& ctx, const LayerActive& p) {
  if (auto l = typed<Layer>(ctx, p.layer, kLayer); !l) return l.error();
  json settings = ctx.doc.settings_json();
  settings["active_layer"] = p.layer;
  return ctx.tx.set_settings(settings);
}

// --- strokes ----------------------------------------------------------------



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

Status stroke_draw(CommandContext& ctx, const StrokeDraw& p) {
  auto layer = target_layer(ctx, p.layer);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  auto obj = stroke_object(id, *layer, style_json(p), p.samples, p.tolerance_mm);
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
Status stroke_erase_part(CommandContext& ctx, const StrokeErase& p) {
  const ObjectId id = p.stroke;
  auto obj = object(ctx, id, kStroke);
  if (!obj) return obj.error();
  if (Status s = check_unlocked(ctx, *obj); !s) return s;
  const std::size_t from = p.from, to = p.to;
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

Status ribbon_draw(CommandContext& ctx, const RibbonDraw& p) {
  const std::vector<PenSample>& samples = p.samples;
  const std::vector<double>& widths = p.widths_mm;
  if (samples.size() < 2) return make_error("a ribbon needs at least 2 samples, got " + std::to_string(samples.size()));
  if (widths.size() != samples.size())
    return make_error("widths_mm has " + std::to_string(widths.size()) + " values for " +
                      std::to_string(samples.size()) + " samples");
  auto layer = target_layer(ctx, p.layer);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  json cage = json::array();
  for (const geom::Vec3& q : ribbon_cage(samples, widths)) cage.push_back({q.x, q.y, q.z});
  ctx.created.push_back(id);
  return ctx.tx.put(json{{"id", id},
                         {"kind", kRibbon},
                         {"layer", *layer},
                         {"style", style_json(p)},
                         {"samples", samples_to_json(samples)},
                         {"widths_mm", widths},
                         {"cage", cage}});
}

// Erases samples from..to of a ribbon, keeping the pieces before and after.
Status ribbon_erase_part(CommandContext& ctx, const RibbonErase& p) {
  const ObjectId id = p.ribbon;
  auto obj = object(ctx, id, kRibbon);
  if (!obj) return obj.error();
  if (Status s = check_unlocked(ctx, *obj); !s) return s;
  const json& samples = (*obj)["samples"];
  const json& widths = (*obj)["widths_mm"];
  const std::size_t n = samples.size();
  const std::size_t from = p.from, to = p.to;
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

Status curve_create(CommandContext& ctx, const CurveCreate& p) {
  auto layer = target_layer(ctx, p.layer);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  auto obj = curve_object(id, *layer, style_json(p), p.points, p.degree);
  if (!obj) return obj.error();
  for (const geom::Vec3& q : p.points) (*obj)["passage"].push_back({q.x, q.y, q.z});
  ctx.created.push_back(id);
  return ctx.tx.put(*obj);
}

// A drag's frame: the curve component patched in place (no JSON round trip;
// the entity stays), re-interpolated through its passage points.
Status curve_move_point(CommandContext& ctx, const CurveMovePoint& p) {
  const ObjectId id = p.curve;
  auto curve = typed<Curve>(ctx, id, kCurve);
  if (!curve) return curve.error();
  if (Status s = check_unlocked(ctx, id); !s) return s;
  if (p.index >= (*curve)->passage.size())
    return make_error("curve " + std::to_string(id) + " has no passage point " + std::to_string(p.index));
  std::vector<geom::Vec3> pts = (*curve)->passage;
  pts[p.index] = p.position;
  auto c = geom::interpolate(pts, {.degree = (*curve)->degree.value_or(3)});
  if (!c) return c.error();
  return ctx.tx.patch<Curve>(id, [&](Curve& k) {
    k.passage = std::move(pts);
    k.curve = std::move(*c);
  });
}

// Moves control point (i, j) of a surface. The surface becomes "edited": it
// no longer follows the curves it was made from. Patched in place, as above.
Status surface_move_point(CommandContext& ctx, const SurfaceMovePoint& p) {
  const ObjectId id = p.surface;
  auto surface = typed<Surface>(ctx, id, kSurface);
  if (!surface) return surface.error();
  if (Status s = check_unlocked(ctx, id); !s) return s;
  const geom::NurbsSurface& ns = (*surface)->surface;
  if (p.i >= static_cast<std::size_t>(ns.count_u) || p.j >= static_cast<std::size_t>(ns.count_v))
    return make_error("surface " + std::to_string(id) + " has no control point (" + std::to_string(p.i) + ", " +
                      std::to_string(p.j) + ")");
  const int i = static_cast<int>(p.i), j = static_cast<int>(p.j);
  return ctx.tx.patch<Surface>(id, [&](Surface& k) {
    k.surface.point(i, j) = p.position;
    k.construction = "edited";
  });
}

// --- objects ----------------------------------------------------------------

// Applies an affine map to an object's geometry: its kind's transform
// (object_kind.h). A kind that has none (an unknown kind kept whole, a kind
// without geometry) is refused, never silently left where it was.
Status transform_object(json& o, const glm::dmat4& m) {
  const std::string kind = o.value("kind", std::string());
  const ObjectKind* k = ObjectKinds::find(kind);
  if (!k || !k->transform)
    return make_error("object " + o.value("id", json()).dump() + " is a " + (kind.empty() ? "thing" : "'" + kind + "'") +
                      (k ? ", which has nothing to move" : ", a kind this version does not know, so it cannot be moved"));
  k->transform(o, AffineMap(m));
  return {};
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

// The map a Placement gives: its offset, or its matrix (checked).
Result<glm::dmat4> placement_matrix(const Placement& p) {
  glm::dmat4 m(1.0);
  if (p.offset && p.matrix) return make_error("give an \"offset\" or a \"matrix\", not both");
  if (p.offset) {
    m[3] = glm::dvec4(*p.offset, 1.0);
  } else if (p.matrix) {
    m = to_matrix(*p.matrix);
    if (Status s = check_matrix(m); !s) return s.error();
  } else {
    return make_error("needs an \"offset\" [x, y, z] or a \"matrix\" (16 numbers)");
  }
  return m;
}

Status object_transform(CommandContext& ctx, const ObjectsPlaced& p) {
  auto m = placement_matrix(p);
  if (!m) return m.error();
  for (ObjectId id : p.objects) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    if ((*obj)["kind"] == kLayer) return make_error("object " + std::to_string(id) + " is a layer");
    if (Status s = check_unlocked(ctx, *obj); !s) return s;
    if (Status s = transform_object(*obj, *m); !s) return s;
    if (Status s = ctx.tx.put(*obj); !s) return s;
  }
  return {};
}

Status object_copy(CommandContext& ctx, const ObjectsCopied& p) {
  glm::dmat4 m(1.0);
  if (p.offset || p.matrix) {
    auto mm = placement_matrix(p);
    if (!mm) return mm.error();
    m = *mm;
  }
  for (ObjectId id : p.objects) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    if ((*obj)["kind"] == kLayer) return make_error("object " + std::to_string(id) + " is a layer");
    json copy = *obj;
    copy["id"] = ctx.doc.allocate_id();
    copy.erase("mirror_twin");
    copy.erase("mirror_plane");
    if (Status s = transform_object(copy, m); !s) return s;
    if (Status s = ctx.tx.put(copy); !s) return s;
    ctx.created.push_back(copy["id"].get<ObjectId>());
  }
  return {};
}

// --- mirror twins -------------------------------------------------------------

Result<glm::dmat4> mirror_matrix(const Rgba& plane) {
  glm::dvec3 n(plane[0], plane[1], plane[2]);
  const double len = glm::length(n);
  if (!(len > 0.0) || !std::isfinite(len)) return make_error("the mirror plane's normal is zero (or overflows)");
  if (std::abs(plane[3] / len) > kMaxCoordinateMm)
    return make_error("the mirror plane is farther than " + format_number(kMaxCoordinateMm) +
                      " mm from the origin: d = " + format_number(plane[3] / len) + " mm");
  const double d = plane[3] / len;
  n /= len;
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = (c == r ? 1.0 : 0.0) - 2.0 * n[c] * n[r];
  m[3] = glm::dvec4(2.0 * d * n, 1.0);
  return m;
}

// A plane as an object's JSON holds it ([nx, ny, nz, d]; Document::put checked it).
Rgba plane_of(const json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()};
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
json unit_plane(const Rgba& plane) {
  const glm::dvec3 n(plane[0], plane[1], plane[2]);
  const double len = glm::length(n);
  return {n.x / len, n.y / len, n.z / len, plane[3] / len};
}

// The plane of a link, as an object's JSON has it (none written: the default).
json link_plane(const json& obj) {
  if (auto it = obj.find("mirror_plane"); it != obj.end()) return *it;
  return json(kDefaultMirrorPlane);
}

// The mirror image of an object (drawn or edited on one side of the car's
// centre plane), linked to it with the plane: editing either one later
// updates the other, in the same transaction (keep_mirror_twins), until unlinked.
Status object_mirror(CommandContext& ctx, const ObjectMirror& p) {
  const ObjectId id = p.object;
  auto obj = object(ctx, id);
  if (!obj) return obj.error();
  if ((*obj)["kind"] == kLayer) return make_error("object " + std::to_string(id) + " is a layer");
  auto m = mirror_matrix(p.plane);
  if (!m) return m.error();
  const json plane = unit_plane(p.plane);
  weld_to_plane(*obj, plane);
  json twin = *obj;
  const ObjectId twin_id = ctx.doc.allocate_id();
  twin["id"] = twin_id;
  if (Status s = transform_object(twin, *m); !s) return s;
  if (p.link) {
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

// object_mirror_update without JSON, for an object and twin of one kind that
// maps its components (ObjectKind::map_onto): the twin's components become the
// object's (its layer, style, unknown fields) with the kind's mapped, and the
// link; the same result as the JSON path below. nullopt: not that case.
std::optional<Status> mirror_update_typed(CommandContext& ctx, const MirrorUpdate& p) {
  Document& doc = ctx.doc;
  if (!doc.contains(p.object)) return std::nullopt;
  ecs::Registry& r = doc.registry();
  const ecs::Entity e = doc.entity(p.object);
  const auto* link = r.try_get<MirrorTwin>(e);
  if (!link || !doc.contains(link->twin)) return std::nullopt;
  const ObjectId twin_id = link->twin;
  const std::string kind_name = r.get<DocObject>(e).kind;
  const ObjectKind* kind = ObjectKinds::find(kind_name);
  if (!kind || !kind->map_onto || r.get<DocObject>(doc.entity(twin_id)).kind != kind_name) return std::nullopt;
  const bool given = p.plane.has_value();
  auto m = mirror_matrix(given ? *p.plane : link->plane);
  if (!m) return m.error();
  const json unit = given ? unit_plane(*p.plane) : json(link->plane);
  const std::array<double, 4> plane{unit[0].get<double>(), unit[1].get<double>(), unit[2].get<double>(),
                                    unit[3].get<double>()};
  // The weld (weld_to_plane) on the surface's control points, typed.
  if (const Surface* s = r.try_get<Surface>(e)) {
    const glm::dvec3 n(plane[0], plane[1], plane[2]);
    geom::NurbsSurface welded = s->surface;
    bool moved = false;
    for (geom::Vec3& q : welded.points) {
      const double off = glm::dot(n, q) - plane[3];
      if (off != 0.0 && std::abs(off) <= kWeldMm) q -= off * n, moved = true;
    }
    if (moved)
      if (Status st = ctx.tx.patch<Surface>(p.object, [&](Surface& k) { k.surface = std::move(welded); }); !st) return st;
  }
  if (given)
    if (Status st = ctx.tx.patch<MirrorTwin>(p.object, [&](MirrorTwin& t) { t.plane = plane; }); !st) return st;
  const AffineMap map(*m);
  return ctx.tx.patch_entity(twin_id, [&](ecs::Registry& reg, ecs::Entity te) {
    DocObject o = reg.get<DocObject>(e);  // copies first: emplacing may move a pool
    o.id = twin_id;
    reg.emplace<DocObject>(te, std::move(o));
    if (const auto* l = reg.try_get<LayerRef>(e)) {
      const LayerRef copy = *l;
      reg.emplace<LayerRef>(te, copy);
    } else {
      reg.remove<LayerRef>(te);
    }
    if (const auto* st = reg.try_get<Style>(e)) {
      const Style copy = *st;
      reg.emplace<Style>(te, copy);
    } else {
      reg.remove<Style>(te);
    }
    kind->map_onto(reg, e, te, map);
    reg.emplace<MirrorTwin>(te, MirrorTwin{p.object, plane});
  });
}

// Rewrites an object's linked twin as its mirror image, about the given plane
// (which the link keeps from then on) or the link's own.
Status object_mirror_update(CommandContext& ctx, const MirrorUpdate& p) {
  if (std::optional<Status> typed = mirror_update_typed(ctx, p)) return *typed;
  const ObjectId id = p.object;
  auto obj = object(ctx, id);
  if (!obj) return obj.error();
  if (!obj->contains("mirror_twin")) return make_error("object " + std::to_string(id) + " has no mirror twin");
  const ObjectId twin_id = (*obj)["mirror_twin"].get<ObjectId>();
  auto twin_now = object(ctx, twin_id);
  if (!twin_now)
    return make_error("object " + std::to_string(id) + "'s mirror twin " + std::to_string(twin_id) + " is gone");
  const bool given = p.plane.has_value();
  auto m = mirror_matrix(given ? *p.plane : plane_of(link_plane(*obj)));
  if (!m) return m.error();
  const json plane = given ? unit_plane(*p.plane) : link_plane(*obj);  // a link's is kept as it is
  json welded = *obj;
  weld_to_plane(welded, plane);
  if (given) welded["mirror_plane"] = plane;
  if (welded != *obj)
    if (Status s = ctx.tx.put(welded); !s) return s;
  json twin = welded;
  twin["id"] = twin_id;
  twin["mirror_twin"] = id;
  twin["mirror_plane"] = plane;
  if (Status s = transform_object(twin, *m); !s) return s;
  return ctx.tx.put(twin);
}

Status object_unlink_mirror(CommandContext& ctx, const Objects& p) {
  for (ObjectId id : p.objects) {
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

Status object_delete(CommandContext& ctx, const Objects& p) {
  for (ObjectId id : p.objects) {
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

Status object_set_style(CommandContext& ctx, const SetStyle& p) {
  for (ObjectId id : p.objects) {
    if (!ctx.doc.contains(id)) return make_error("no object " + std::to_string(id));
    Style style;  // an object without a style gets the default one, then the change
    if (const auto* s = ctx.doc.registry().try_get<Style>(ctx.doc.entity(id))) style = *s;
    if (p.colour)
      for (std::size_t k = 0; k < 4; ++k) style.colour[k] = static_cast<float>((*p.colour)[k]);
    if (p.width_mm) style.width_mm = *p.width_mm;
    if (ctx.doc.registry().has<Style>(ctx.doc.entity(id))) {
      if (Status s = ctx.tx.patch<Style>(id, [&](Style& k) { k = style; }); !s) return s;
      continue;
    }
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    (*obj)["style"] = {{"colour", {style.colour[0], style.colour[1], style.colour[2], style.colour[3]}},
                       {"width_mm", style.width_mm}};
    if (Status s = ctx.tx.put(*obj); !s) return s;
  }
  return {};
}

Status object_set_layer(CommandContext& ctx, const SetLayer& p) {
  if (auto l = typed<Layer>(ctx, p.layer, kLayer); !l) return l.error();
  for (ObjectId id : p.objects) {
    auto obj = object(ctx, id);
    if (!obj) return obj.error();
    (*obj)["layer"] = p.layer;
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

Status surface_create(CommandContext& ctx, const SurfaceCreate& p, const std::string& construction) {
  const json style = style_json(p);
  std::vector<ObjectId> ids = p.curves;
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
    auto l = geom::loft(curves, {.degree_v = p.degree_v});
    if (!l) return l.error();
    s = std::move(l->surface);
  } else if (construction == "sweep" && p.path) {
    // The paper's sweep: the basis curve dragged along a path; the path becomes a curve too.
    if (Status st = need(1); !st) return st;
    const std::vector<geom::Vec3>& pts = *p.path;
    auto layer = target_layer(ctx, p.layer);
    if (!layer) return layer.error();
    const ObjectId path_id = ctx.doc.allocate_id();
    auto path = curve_object(path_id, *layer, style, pts, 3);
    if (!path) return make_error("the sweep's path: " + path.error().message);
    for (const geom::Vec3& q : pts) (*path)["passage"].push_back({q.x, q.y, q.z});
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
    s = geom::t_type_surface(curves[0], curves[1], {.crossing_tolerance = p.crossing_tolerance_mm});
  } else if (construction == "coons") {
    if (Status st = need(4); !st) return st;
    s = geom::coons_surface(curves, {.corner_tolerance = p.corner_tolerance_mm});
  } else if (construction == "extrude") {
    if (Status st = need(1); !st) return st;
    s = geom::extrude(curves[0], p.offset);
  }
  if (!s) return s.error();
  auto layer = target_layer(ctx, p.layer);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  ctx.created.push_back(id);
  json params = ctx.params.is_object() ? ctx.params : json::object();  // as given: what it was made with
  params.erase("curves");
  params.erase("path");
  return ctx.tx.put({{"id", id},
                     {"kind", kSurface},
                     {"layer", *layer},
                     {"style", style},
                     {"surface", surface_to_json(*s)},
                     {"construction", construction},
                     {"sources", ids},
                     {"parameters", params}});
}
Status surface_ruled(CommandContext& c, const SurfaceRuled& p) { return surface_create(c, p, "ruled"); }
Status surface_loft(CommandContext& c, const SurfaceLoft& p) { return surface_create(c, p, "loft"); }
Status surface_sweep(CommandContext& c, const SurfaceSweep& p) { return surface_create(c, p, "sweep"); }
Status surface_t_type(CommandContext& c, const SurfaceTType& p) { return surface_create(c, p, "t_type"); }
Status surface_coons(CommandContext& c, const SurfaceCoons& p) { return surface_create(c, p, "coons"); }
Status surface_extrude(CommandContext& c, const SurfaceExtrude& p) { return surface_create(c, p, "extrude"); }

// --- document state -----------------------------------------------------------

Status mirror_toggle(CommandContext& ctx, const MirrorToggle& p) {
  json settings = ctx.doc.settings_json();
  settings["mirror"] = p.on.value_or(!ctx.doc.settings().mirror);
  return ctx.tx.set_settings(settings);
}

Status workspace_set(CommandContext& ctx, const WorkspaceSet& p) {
  auto m = placement_matrix(p);
  if (!m) return m.error();
  json settings = ctx.doc.settings_json();
  json w = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) w.push_back((*m)[c][r]);
  settings["workspace"] = w;
  return ctx.tx.set_settings(settings);
}

Status guide_create(CommandContext& ctx, const GuideCreate& p) {
  if (p.points.empty()) return make_error("a guide needs at least one point");
  json pts = json::array();
  for (const geom::Vec3& v : p.points) pts.push_back({v.x, v.y, v.z});
  auto layer = target_layer(ctx, p.layer);
  if (!layer) return layer.error();
  const ObjectId id = ctx.doc.allocate_id();
  ctx.created.push_back(id);
  return ctx.tx.put({{"id", id}, {"kind", kGuide}, {"layer", *layer}, {"shape", p.shape}, {"points", pts}});
}

}  // namespace

namespace {
// Whether objects of the kind have geometry that maps (object_kind.h): what mirror drawing mirrors.
bool movable(const std::string& kind) {
  const ObjectKind* k = ObjectKinds::find(kind);
  return k && k->transform;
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
  const auto run = [&](Status (*command)(CommandContext&), const json& params, std::vector<ObjectId>* made) {  // typed entries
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
    if (Status s = run(&run_typed<MirrorUpdate, object_mirror_update>, {{"object", id}}, nullptr); !s)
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
    if (const auto o = doc.get(id); o && movable(o->value("kind", std::string())))  // not a layer
      if (Status s = run(&run_typed<ObjectMirror, object_mirror>, {{"object", id}, {"plane", plane}}, &created); !s)
        return make_error("the mirror image of object " + std::to_string(id) + ": " + s.error().message);
  return {};
}

}  // namespace spatial::document

using namespace spatial::document;
SPATIAL_REGISTER_TYPED_COMMAND("layer.create", "Create a layer", LayerCreate, layer_create)
SPATIAL_REGISTER_TYPED_COMMAND("layer.set_visible", "Show or hide a layer", LayerVisible, layer_set_visible)
SPATIAL_REGISTER_TYPED_COMMAND("layer.set_locked", "Lock or unlock a layer", LayerLocked, layer_set_locked)
SPATIAL_REGISTER_TYPED_COMMAND("layer.rename", "Rename a layer", LayerRename, layer_rename)
SPATIAL_REGISTER_TYPED_COMMAND("layer.set_active", "Choose the layer new objects go on", LayerActive, layer_set_active)
SPATIAL_REGISTER_TYPED_COMMAND("stroke.draw", "A rough-sketch line: the pen's samples, fitted by a B-spline", StrokeDraw, stroke_draw)
SPATIAL_REGISTER_TYPED_COMMAND("stroke.erase_part", "Rub out samples from..to of a stroke, keeping the rest as strokes", StrokeErase, stroke_erase_part)
SPATIAL_REGISTER_TYPED_COMMAND("ribbon.draw", "A surface-sketch ribbon: samples with orientations and a width at each", RibbonDraw, ribbon_draw)
SPATIAL_REGISTER_TYPED_COMMAND("ribbon.erase_part", "Rub out samples from..to of a ribbon, keeping the rest as ribbons", RibbonErase, ribbon_erase_part)
SPATIAL_REGISTER_TYPED_COMMAND("curve.create", "A NURBS curve through clicked points", CurveCreate, curve_create)
SPATIAL_REGISTER_TYPED_COMMAND("curve.move_point", "Move a curve's passage point (the curve is re-interpolated)", CurveMovePoint, curve_move_point)
SPATIAL_REGISTER_TYPED_COMMAND("surface.move_point", "Move a surface's control point (it no longer follows its curves)", SurfaceMovePoint, surface_move_point)
SPATIAL_REGISTER_TYPED_COMMAND("object.move", "Move or transform objects by an offset or an affine matrix", ObjectsPlaced, object_transform)
SPATIAL_REGISTER_TYPED_COMMAND("object.copy", "Copy objects, placed by an offset or an affine matrix", ObjectsCopied, object_copy)
SPATIAL_REGISTER_TYPED_COMMAND("object.mirror", "The mirror image of an object, linked to it", ObjectMirror, object_mirror)
SPATIAL_REGISTER_TYPED_COMMAND("object.mirror_update", "Rewrite an object's linked twin as its mirror image", MirrorUpdate, object_mirror_update)
SPATIAL_REGISTER_TYPED_COMMAND("object.unlink_mirror", "Unlink mirror twins", Objects, object_unlink_mirror)
SPATIAL_REGISTER_TYPED_COMMAND("object.delete", "Delete objects (a layer with everything on it)", Objects, object_delete)
SPATIAL_REGISTER_TYPED_COMMAND("object.set_style", "Set objects' colour and width", SetStyle, object_set_style)
SPATIAL_REGISTER_TYPED_COMMAND("object.set_layer", "Move objects to a layer", SetLayer, object_set_layer)
SPATIAL_REGISTER_TYPED_COMMAND("surface.create_ruled", "A ruled surface between two curves", SurfaceRuled, surface_ruled)
SPATIAL_REGISTER_TYPED_COMMAND("surface.create_loft", "A surface lofted through two or more sections", SurfaceLoft, surface_loft)
SPATIAL_REGISTER_TYPED_COMMAND("surface.create_sweep", "A profile swept along a path (a curve, or points that become one)", SurfaceSweep, surface_sweep)
SPATIAL_REGISTER_TYPED_COMMAND("surface.create_t_type", "A T-type surface: a profile moved along a rail it crosses", SurfaceTType, surface_t_type)
SPATIAL_REGISTER_TYPED_COMMAND("surface.create_coons", "A Coons patch from four boundary curves", SurfaceCoons, surface_coons)
SPATIAL_REGISTER_TYPED_COMMAND("surface.create_extrude", "A curve extruded along an offset", SurfaceExtrude, surface_extrude)
SPATIAL_REGISTER_TYPED_COMMAND("mirror.toggle", "Mirror drawing on or off", MirrorToggle, mirror_toggle)
SPATIAL_REGISTER_TYPED_COMMAND("workspace.set", "The workspace transform (document -> screen frame)", WorkspaceSet, workspace_set)
SPATIAL_REGISTER_TYPED_COMMAND("guide.create", "A guide line or a known structure", GuideCreate, guide_create)
