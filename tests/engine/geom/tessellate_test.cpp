#include "engine/geom/tessellate.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>
#include <random>

#include "engine/geom/curve_query.h"
#include "geom_fixtures.h"

namespace spatial::geom {
namespace {

// A smooth bicubic surface over 16 x 16 control points, 300 x 300 mm with bumps.
NurbsSurface bumpy_patch(int n = 16) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = 300.0 * i / (n - 1), y = 300.0 * j / (n - 1);
      pts.emplace_back(x, y, 25.0 * std::sin(x / 40.0) * std::cos(y / 55.0));
    }
  return make_clamped_surface(3, 3, n, n, pts);
}

TEST(TessellateCurve, MeetsTheChordTolerance) {
  const NurbsCurve c = testing::circle(100.0);
  for (double tol : {1.0, 0.1, 0.01}) {
    const Polyline line = tessellate(c, {.chord = tol});
    ASSERT_GE(line.points.size(), 2u);
    EXPECT_EQ(line.points.front(), evaluate(c, 0.0));
    EXPECT_EQ(line.points.back(), evaluate(c, 1.0));
    for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
      // The sagitta of the arc between neighbouring vertices.
      const double half = 0.5 * glm::length(line.points[k + 1] - line.points[k]);
      EXPECT_LE(100.0 - std::sqrt(100.0 * 100.0 - half * half), tol * 1.0001);
    }
    // Not wildly over-refined: within 4x the ideal count for the circle.
    const double ideal = 2.0 * std::numbers::pi / (2.0 * std::acos(1.0 - tol / 100.0));
    EXPECT_LT(static_cast<double>(line.points.size()), 4.0 * std::max(ideal, 36.0));
  }
}

TEST(TessellateSurface, SphereMeetsTolerancesAndHasOutwardNormals) {
  const NurbsSurface s = testing::sphere(100.0);
  const SurfaceMesh mesh = tessellate(s, {.chord = 0.1});
  ASSERT_EQ(mesh.positions.size(), static_cast<std::size_t>(mesh.rows * mesh.columns));
  ASSERT_EQ(mesh.indices.size(), static_cast<std::size_t>(6 * (mesh.rows - 1) * (mesh.columns - 1)));
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    EXPECT_NEAR(glm::length(mesh.positions[k]), 100.0, 1e-9);
    EXPECT_NEAR(glm::length(mesh.normals[k]), 1.0, 1e-9);
    EXPECT_GT(std::abs(glm::dot(mesh.normals[k], glm::normalize(mesh.positions[k]))), 0.999) << k;
    EXPECT_LE(glm::length(evaluate(s, mesh.uvs[k].x, mesh.uvs[k].y) - mesh.positions[k]), 1e-12 * 100.0);
  }
  // Every triangle's centroid is within the tolerance of the sphere (the
  // centroid is the triangle point farthest from a convex surface's vertices).
  double worst = 0.0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec3 c =
        (mesh.positions[mesh.indices[t]] + mesh.positions[mesh.indices[t + 1]] + mesh.positions[mesh.indices[t + 2]]) /
        3.0;
    worst = std::max(worst, 100.0 - glm::length(c));
  }
  EXPECT_LE(worst, 0.1);
}

TEST(TessellateSurface, IsCrackFreeAndConsistentlyOriented) {
  const SurfaceMesh mesh = tessellate(bumpy_patch(), {.chord = 0.2});
  // Conforming grid: every interior edge is shared by exactly two triangles in opposite directions.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) ++edges[{mesh.indices[t + e], mesh.indices[t + (e + 1) % 3]}];
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1);  // no edge used twice in the same direction
    const bool boundary = !edges.count({edge.second, edge.first});
    if (boundary) {
      const glm::dvec2 a = mesh.uvs[edge.first], b = mesh.uvs[edge.second];
      const bool on_border =
          (a.x == 0 && b.x == 0) || (a.x == 1 && b.x == 1) || (a.y == 0 && b.y == 0) || (a.y == 1 && b.y == 1);
      EXPECT_TRUE(on_border);
    }
  }
  // Triangle normals agree with the surface normals.
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
               c = mesh.positions[mesh.indices[t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), mesh.normals[mesh.indices[t]]), 0.0);
  }
}

TEST(TessellateSurface, AdaptsToCurvature) {
  // A flat patch needs one segment per span; the bumpy one far more.
  std::vector<Vec3> flat;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) flat.emplace_back(20.0 * i, 20.0 * j, 0.0);
  const SurfaceMesh coarse = tessellate(make_clamped_surface(3, 3, 6, 6, flat));
  EXPECT_EQ(coarse.rows, 4);
  EXPECT_EQ(coarse.columns, 4);
  const SurfaceMesh fine = tessellate(bumpy_patch(), {.chord = 0.1});
  EXPECT_GT(fine.rows, 40);
}

TEST(SurfaceTessellator, DraggingAControlPointUpdatesOnlyItsSupport) {
  SurfaceTessellator tess(bumpy_patch(), {.chord = 0.1});
  const SurfaceMesh before = tess.mesh();
  const Vec3 moved = tess.surface().point(7, 8) + Vec3(0, 0, 0.5);
  const SurfaceTessellator::Update up = tess.move_control_point(7, 8, moved);
  ASSERT_FALSE(up.topology_changed);
  EXPECT_GT(up.rect.count(), 0);
  EXPECT_LT(up.rect.count(), tess.mesh().rows * tess.mesh().columns / 8);
  // The result equals a tessellation from scratch on the same grid, and only
  // the reported rectangle changed.
  NurbsSurface edited = bumpy_patch();
  edited.point(7, 8) = moved;
  const SurfaceMesh& m = tess.mesh();
  for (int a = 0; a < m.rows; ++a)
    for (int b = 0; b < m.columns; ++b) {
      const std::size_t k = static_cast<std::size_t>(a * m.columns + b);
      EXPECT_LE(glm::length(m.positions[k] - evaluate(edited, m.uvs[k].x, m.uvs[k].y)), 1e-10);
      const bool inside =
          a >= up.rect.row_begin && a < up.rect.row_end && b >= up.rect.col_begin && b < up.rect.col_end;
      if (!inside) {
        EXPECT_EQ(m.positions[k], before.positions[k]);
      }
    }
  // A big drag re-plans the grid.
  const SurfaceTessellator::Update big = tess.move_control_point(7, 8, moved + Vec3(0, 0, 200));
  EXPECT_TRUE(big.topology_changed);
  EXPECT_GT(tess.mesh().rows * tess.mesh().columns, m.rows * m.columns / 2);
}

}  // namespace
}  // namespace spatial::geom
