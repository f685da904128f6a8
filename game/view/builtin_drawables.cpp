// How the built-in object kinds look (object_drawables.h):
//
//   stroke   -> LineDrawable (its B-spline, tessellated; the samples if it has none)
//   ribbon   -> MeshDrawable (the limit surface of its subdivision cage, smooth-shaded)
//   curve    -> LineDrawable + PointsDrawable (its passage points)
//   surface  -> MeshDrawable (shaded, or zebra when ViewStyle::zebra), and its
//               control points when ViewStyle::control_points
//   guide    -> LineDrawable (line / polyline, semi-transparent), or a
//               semi-transparent MeshDrawable (box: two opposite corners; mesh: triangles)
// Layers have none. Added by the registry itself (so they come wherever the
// view is linked); a new kind registers its own from its file.
#include <algorithm>

#include "engine/geom/subdivision_surface.h"
#include "engine/render/geom_drawables.h"
#include "game/view/document_drawables.h"
#include "game/view/object_drawables.h"

namespace spatial::view {

namespace {

bool stroke(DrawableBuilder& b) {
  const auto* stroke = b.registry.try_get<document::Stroke>(b.entity);
  if (!stroke) return false;
  std::vector<geom::Vec3> points;
  if (stroke->curve.count() > stroke->curve.degree)
    points = b.tessellate(stroke->curve, "stroke");
  else
    for (const auto& s : stroke->samples) points.push_back(s.position);
  b.put(b.line(points));
  return true;
}

bool curve(DrawableBuilder& b) {
  const auto* curve = b.registry.try_get<document::Curve>(b.entity);
  if (!curve) return false;
  b.put(b.line(b.tessellate(curve->curve, "curve")));
  render::PointsDrawable passage;
  for (const auto& p : curve->passage) passage.points_mm.push_back(b.to_screen(p));
  passage.color = {0.1f, 0.45f, 0.95f, 1.0f};
  passage.diameter_mm = std::max(3.0f * b.width_mm * b.scale, 4.0f);
  passage.visible = b.visible;
  b.put(std::move(passage));
  return true;
}

bool surface(DrawableBuilder& b) {
  const auto* surface = b.registry.try_get<document::Surface>(b.entity);
  if (!surface) return false;
  const geom::SurfaceMesh& tessellation = b.surface_mesh(surface->surface, "surface");
  render::MeshDrawable mesh = render::surface_drawable(
      tessellation, b.colour, b.style.zebra ? render::Material::Zebra : render::Material::Shaded);
  if (b.colour == glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)) mesh.color = {0.62f, 0.66f, 0.72f, 1.0f};  // unstyled: clay grey
  b.to_screen(mesh);
  mesh.visible = b.visible;
  b.put(std::move(mesh));
  if (b.style.control_points) {  // where the surface is drawn (the workspace applied, as for the mesh)
    render::PointsDrawable points = render::control_points(surface->surface, {0.9f, 0.2f, 0.1f, 1.0f}, 4.0f);
    for (glm::vec3& p : points.points_mm) p = glm::vec3(b.workspace * glm::dvec4(glm::dvec3(p), 1.0));
    points.visible = b.visible;
    b.put(std::move(points));
  }
  return true;
}

bool ribbon(DrawableBuilder& b) {
  const auto* ribbon = b.registry.try_get<document::Ribbon>(b.entity);
  if (!ribbon) return false;
  const int columns = static_cast<int>(ribbon->cage.size() / 2);
  auto sub = columns < 2 ? Result<geom::SubdivisionSurface>(make_error("no cage"))
                         : geom::SubdivisionSurface::create(geom::grid_cage(2, columns, ribbon->cage));
  if (!sub) return false;  // a damaged cage: nothing to draw (the document keeps it)
  // 4 x 4 cells per face, fewer when that is over the budget.
  int segments = 4;
  auto ribbon_vertices = [&](int n) {
    return static_cast<std::size_t>(columns - 1) * std::size_t(n + 1) * std::size_t(n + 1);
  };
  while (segments > 1 && ribbon_vertices(segments) > b.allowance) segments /= 2;
  const geom::SurfaceMesh limit = sub->tessellate(segments);
  b.count(limit.positions.size());
  if (segments < 4)
    b.warn("ribbon " + std::to_string(b.id) + ": drawn with " + std::to_string(segments) +
           " segment(s) per face instead of 4 (" + std::to_string(limit.positions.size()) +
           " vertices; the budget is " + std::to_string(b.allowance) + ")");
  render::MeshDrawable mesh = render::surface_drawable(limit, b.colour);
  b.to_screen(mesh);
  mesh.visible = b.visible;
  b.put(std::move(mesh));
  return true;
}

bool guide(DrawableBuilder& b) {
  const auto* guide = b.registry.try_get<document::Guide>(b.entity);
  if (!guide) return false;
  glm::vec4 guide_colour = b.colour;
  guide_colour.a = std::min(guide_colour.a, 0.45f);
  if (guide->shape == "mesh" && guide->points.size() >= 3) {
    render::MeshDrawable mesh;
    for (const auto& p : guide->points) mesh.positions_mm.push_back(b.to_screen(p));
    for (std::uint32_t i = 0; i + 2 < mesh.positions_mm.size(); i += 3)
      for (std::uint32_t k : {i, i + 1, i + 2}) mesh.indices.push_back(k);
    mesh.color = guide_colour;
    if (mesh.color == glm::vec4(0.1f, 0.1f, 0.1f, 0.45f)) mesh.color = {0.3f, 0.6f, 0.45f, 0.35f};
    mesh.layer = render::DrawLayer::Transparent;
    mesh.visible = b.visible;
    b.put(std::move(mesh));
  } else if (guide->shape == "box" && guide->points.size() >= 2) {
    const geom::Vec3 lo = glm::min(guide->points[0], guide->points[1]), hi = glm::max(guide->points[0], guide->points[1]);
    render::MeshDrawable box;
    for (int k = 0; k < 8; ++k)
      box.positions_mm.push_back(b.to_screen({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z}));
    box.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                   2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
    box.color = guide_colour;
    box.layer = render::DrawLayer::Transparent;
    box.visible = b.visible;
    b.put(std::move(box));
  } else {
    render::LineDrawable line = b.line(guide->points);
    line.color = guide_colour;
    line.flat = true;
    line.layer = render::DrawLayer::Transparent;
    b.put(std::move(line));
  }
  return true;
}

}  // namespace

namespace detail {
void add_builtin_drawables() {
  ObjectDrawables::add(document::kStroke, stroke);
  ObjectDrawables::add(document::kCurve, curve);
  ObjectDrawables::add(document::kSurface, surface);
  ObjectDrawables::add(document::kRibbon, ribbon);
  ObjectDrawables::add(document::kGuide, guide);
}
}  // namespace detail

}  // namespace spatial::view
