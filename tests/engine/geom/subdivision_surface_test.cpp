#include "engine/geom/subdivision_surface.h"

#include <gtest/gtest.h>

#include "engine/geom/nurbs_surface.h"

namespace spatial::geom {
namespace {

std::vector<Vec3> wavy_grid(int rows, int columns) {
  std::vector<Vec3> pts;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      pts.emplace_back(30.0 * r + 3.0 * std::sin(c), 25.0 * c, 10.0 * std::sin(0.7 * r) * std::cos(0.5 * c));
  return pts;
}

// The uniform (unclamped) bicubic B-spline over the same control grid.
NurbsSurface uniform_bspline(int rows, int columns, std::vector<Vec3> pts) {
  NurbsSurface s;
  s.degree_u = s.degree_v = 3;
  s.count_u = rows;
  s.count_v = columns;
  for (int k = 0; k < rows + 4; ++k) s.knots_u.push_back(k);
  for (int k = 0; k < columns + 4; ++k) s.knots_v.push_back(k);
  s.points = std::move(pts);
  return s;
}

TEST(SubdivisionSurface, RegularCageLimitEqualsUniformBicubicBSpline) {
  const int rows = 8, columns = 7;
  auto sub = SubdivisionSurface::create(grid_cage(rows, columns, wavy_grid(rows, columns)));
  ASSERT_TRUE(sub) << sub.error().message;
  const NurbsSurface bspline = uniform_bspline(rows, columns, wavy_grid(rows, columns));
  ASSERT_TRUE(validate(bspline));
  int compared = 0;
  // Faces whose whole 4 x 4 neighbourhood exists are regular: r, c in [1, n-3].
  for (int r = 1; r <= rows - 3; ++r)
    for (int c = 1; c <= columns - 3; ++c) {
      const int face = r * (columns - 1) + c;
      for (double u : {0.0, 0.25, 0.5, 0.9, 1.0})
        for (double v : {0.0, 0.3, 0.5, 1.0}) {
          const auto limit = sub->evaluate(face, u, v);
          const SurfaceDerivatives d = derivatives(bspline, r + 2 + u, c + 2 + v);
          EXPECT_NEAR(glm::length(limit.point - d.point), 0.0, 1e-12 * 200.0) << face << " " << u << " " << v;
          EXPECT_NEAR(glm::length(limit.du - d.du), 0.0, 1e-11 * 200.0);
          EXPECT_NEAR(glm::length(limit.dv - d.dv), 0.0, 1e-11 * 200.0);
          ++compared;
        }
    }
  EXPECT_EQ(compared, (rows - 3) * (columns - 3) * 20);
}

TEST(SubdivisionSurface, MovingCagePointsUpdatesTheLimit) {
  const int rows = 6, columns = 6;
  std::vector<Vec3> pts = wavy_grid(rows, columns);
  auto sub = SubdivisionSurface::create(grid_cage(rows, columns, pts));
  ASSERT_TRUE(sub);
  pts[static_cast<std::size_t>(2 * columns + 3)].z += 10.0;
  sub->set_points(pts);
  const auto limit = sub->evaluate(2 * (columns - 1) + 2, 0.5, 0.5);
  const SurfaceDerivatives d = derivatives(uniform_bspline(rows, columns, pts), 4.5, 4.5);
  EXPECT_NEAR(glm::length(limit.point - d.point), 0.0, 1e-10);
}

TEST(SubdivisionSurface, RibbonCageTessellatesWithSharpEnds) {
  // A surface-sketch ribbon: 2 rows of points along a curve.
  std::vector<Vec3> pts;
  for (int c = 0; c < 10; ++c) {
    pts.emplace_back(20.0 * c, 0.0, 5.0 * std::sin(0.5 * c));
  }
  for (int c = 0; c < 10; ++c) pts.emplace_back(20.0 * c, 15.0, 5.0 * std::sin(0.5 * c));
  auto sub = SubdivisionSurface::create(grid_cage(2, 10, pts));
  ASSERT_TRUE(sub);
  const SurfaceMesh mesh = sub->tessellate(4);
  EXPECT_EQ(mesh.positions.size(), 9u * 25u);
  // Sharp corners: the ribbon starts exactly at its first cage point.
  EXPECT_NEAR(glm::length(sub->evaluate(0, 0.0, 0.0).point - pts[0]), 0.0, 1e-12);
}

TEST(SubdivisionSurface, BadCagesAreNamed) {
  SubdivisionCage cage = grid_cage(2, 2, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  cage.face_indices[2] = 9;
  auto bad = SubdivisionSurface::create(cage);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("index 2 (9)"), std::string::npos);
  cage = grid_cage(2, 2, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, NAN, 0}});
  EXPECT_NE(SubdivisionSurface::create(cage).error().message.find("point 3 is not finite"), std::string::npos);
}

}  // namespace
}  // namespace spatial::geom
