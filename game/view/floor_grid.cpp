#include "game/view/floor_grid.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace spatial::view {

namespace {
constexpr double kMinorMm = 100.0, kMajorMm = 500.0;
}

std::vector<glm::dvec3> floor_grid_quads(const FloorGridPlacement& at, double line_mm) {
  std::vector<glm::dvec3> quads;
  const double z = at.ground_z_mm, cx = at.centre_mm.x, cy = at.centre_mm.y;
  const double x0 = cx - at.half_width_mm, x1 = cx + at.half_width_mm;
  const double y0 = cy - at.half_length_mm, y1 = cy + at.half_length_mm;
  auto half_width = [&](double offset) {
    const double k = std::round(offset / kMajorMm) * kMajorMm;
    return std::abs(offset - k) < 1e-6 ? line_mm : 0.5 * line_mm;
  };
  for (double y = y0; y <= y1 + 1e-6; y += kMinorMm) {  // lines across the car
    const double h = half_width(y - cy);
    quads.insert(quads.end(), {{x0, y - h, z}, {x1, y - h, z}, {x1, y + h, z}, {x0, y + h, z}});
  }
  for (double x = x0; x <= x1 + 1e-6; x += kMinorMm) {  // lines along the car
    const double h = half_width(x - cx);
    quads.insert(quads.end(), {{x - h, y0, z}, {x + h, y0, z}, {x + h, y1, z}, {x - h, y1, z}});
  }
  return quads;
}

render::MeshDrawable floor_grid_drawable(const FloorGridPlacement& at, const glm::dmat4& to_screen,
                                         double line_screen_mm) {
  const double scale = std::cbrt(std::abs(glm::determinant(glm::dmat3(to_screen))));
  render::MeshDrawable grid;
  for (const glm::dvec3& p : floor_grid_quads(at, line_screen_mm / std::max(scale, 1e-9)))
    grid.positions_mm.emplace_back(to_screen * glm::dvec4(p, 1.0));
  for (std::uint32_t q = 0; q + 3 < grid.positions_mm.size(); q += 4)
    grid.indices.insert(grid.indices.end(), {q, q + 1, q + 2, q, q + 2, q + 3});
  grid.color = kFloorGridColour;
  grid.material = render::Material::Unlit;
  grid.layer = render::DrawLayer::Transparent;
  return grid;
}

}  // namespace spatial::view
