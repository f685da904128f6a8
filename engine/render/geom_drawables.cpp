#include "engine/render/geom_drawables.h"

namespace spatial::render {

MeshDrawable surface_drawable(const geom::SurfaceMesh& mesh, const glm::vec4& color, Material material) {
  MeshDrawable d;
  d.positions_mm.reserve(mesh.positions.size());
  for (const auto& p : mesh.positions) d.positions_mm.emplace_back(p);
  d.normals.reserve(mesh.normals.size());
  for (const auto& n : mesh.normals) d.normals.emplace_back(n);
  d.indices = mesh.indices;
  d.color = color;
  d.material = material;
  return d;
}

LineDrawable curve_drawable(const geom::NurbsCurve& curve, const glm::vec4& color, float width_mm,
                            const geom::TessellationTolerance& tolerance) {
  LineDrawable d;
  for (const auto& p : geom::tessellate(curve, tolerance).points) d.points_mm.emplace_back(p);
  d.color = color;
  d.width_mm = width_mm;
  return d;
}

std::vector<LineDrawable> control_net_lines(const geom::NurbsSurface& s, const glm::vec4& color, float width_mm) {
  std::vector<LineDrawable> out;
  for (int i = 0; i < s.count_u; ++i) {
    LineDrawable row;
    for (int j = 0; j < s.count_v; ++j) row.points_mm.emplace_back(s.point(i, j));
    out.push_back(std::move(row));
  }
  for (int j = 0; j < s.count_v; ++j) {
    LineDrawable column;
    for (int i = 0; i < s.count_u; ++i) column.points_mm.emplace_back(s.point(i, j));
    out.push_back(std::move(column));
  }
  for (LineDrawable& l : out) {
    l.color = color;
    l.width_mm = width_mm;
    l.flat = true;
  }
  return out;
}

PointsDrawable control_points(const geom::NurbsSurface& s, const glm::vec4& color, float diameter_mm) {
  PointsDrawable d;
  for (const auto& p : s.points) d.points_mm.emplace_back(p);
  d.color = color;
  d.diameter_mm = diameter_mm;
  return d;
}

PointsDrawable control_points(const geom::NurbsCurve& c, const glm::vec4& color, float diameter_mm) {
  PointsDrawable d;
  for (const auto& p : c.points) d.points_mm.emplace_back(p);
  d.color = color;
  d.diameter_mm = diameter_mm;
  return d;
}

}  // namespace spatial::render
