#include "engine/geom/tessellate.h"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include "engine/geom/curve_query.h"
#include "engine/geom/fit.h"
#include "engine/geom/surface_construct.h"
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

// --- Surfaces drawn where they are --------------------------------------------
//
// The mesh of every construction, planar and curved, checked against the
// exact surface: its vertices on it, every point of every triangle within the
// chord of it, its boundary polyline within the chord of the boundary curves
// both ways.

// An arc of radius r about `centre` in the plane spanned by the unit vectors
// x and y, from angle a0 to a1 (radians): exact (rational quadratic, one
// piece per quarter turn or less) or a cubic interpolant through 9 of its points.
NurbsCurve arc(double r, const Vec3& centre, double a0, double a1, bool rational, const Vec3& x = {1, 0, 0},
               const Vec3& y = {0, 1, 0}) {
  auto at = [&](double a) { return centre + r * (std::cos(a) * x + std::sin(a) * y); };
  if (!rational) {
    std::vector<Vec3> pts;
    for (int k = 0; k <= 8; ++k) pts.push_back(at(a0 + (a1 - a0) * k / 8.0));
    return *interpolate(pts, {.degree = 3, .parameterization = Parameterization::ChordLength});
  }
  const int pieces = static_cast<int>(std::ceil(std::abs(a1 - a0) / (0.5 * std::numbers::pi) - 1e-9));
  const double step = (a1 - a0) / pieces, w = std::cos(0.5 * step);
  NurbsCurve c;
  c.degree = 2;
  c.knots = {0, 0, 0};
  for (int k = 0; k < pieces; ++k) {
    const double s = a0 + step * k;
    if (k == 0) c.points.push_back(at(s)), c.weights.push_back(1.0);
    c.points.push_back(centre + (r / w) * (std::cos(s + 0.5 * step) * x + std::sin(s + 0.5 * step) * y));
    c.weights.push_back(w);
    c.points.push_back(at(s + step));
    c.weights.push_back(1.0);
    if (k + 1 < pieces) c.knots.insert(c.knots.end(), 2, double(k + 1) / pieces);
  }
  c.knots.insert(c.knots.end(), 3, 1.0);
  return c;
}

NurbsCurve through(std::vector<Vec3> pts) {
  return *interpolate(pts, {.degree = 3, .parameterization = Parameterization::ChordLength});
}

// An upper bound of the distance from p to the surface: the nearest point
// that Gauss-Newton finds from (u, v), clamped to the domain. Any surface
// point bounds the distance from above, so a poor start can only fail a check.
double distance_to_surface(const NurbsSurface& s, const Vec3& p, double u, double v) {
  const Domain du = s.domain_u(), dv = s.domain_v();
  double best = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 40; ++it) {
    const SurfaceDerivatives d = derivatives(s, u, v);
    const Vec3 r = p - d.point;
    best = std::min(best, glm::length(r));
    const double a = glm::dot(d.du, d.du), b = glm::dot(d.du, d.dv), c = glm::dot(d.dv, d.dv), det = a * c - b * b;
    if (!(det > 0.0)) break;
    const double ru = glm::dot(r, d.du), rv = glm::dot(r, d.dv);
    const double nu = std::clamp(u + (c * ru - b * rv) / det, du.lo, du.hi);
    const double nv = std::clamp(v + (a * rv - b * ru) / det, dv.lo, dv.hi);
    if (nu == u && nv == v) break;
    u = nu, v = nv;
  }
  return best;
}

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = glm::dot(ab, ab) > 0.0 ? std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Distance from p to a triangle: to its plane where p projects inside it
// (barycentric coordinates), otherwise to its nearest edge.
double triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (n2 > 0.0) {
    const Vec3 q = p - (glm::dot(p - a, n) / n2) * n;
    const double l0 = glm::dot(glm::cross(c - b, q - b), n) / n2, l1 = glm::dot(glm::cross(a - c, q - c), n) / n2;
    if (l0 >= 0.0 && l1 >= 0.0 && l0 + l1 <= 1.0) return std::abs(glm::dot(p - a, n)) / std::sqrt(n2);
  }
  return std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

double distance_to_mesh(const SurfaceMesh& m, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < m.indices.size(); t += 3)
    best = std::min(best, triangle_distance(p, m.positions[m.indices[t]], m.positions[m.indices[t + 1]],
                                            m.positions[m.indices[t + 2]]));
  return best;
}

// (a) every vertex on the surface; (b) every point of every triangle (a
// barycentric grid of `n` steps) within the chord of it: first the surface
// point at the interpolated parameters (an upper bound of the distance, exact
// when the parameterisation is uniform), where that misses the nearest point.
// Returns the worst distance found.
double worst_mesh_to_surface(const NurbsSurface& s, const SurfaceMesh& m, double chord, int n = 6) {
  double scale = 0.0;
  for (const Vec3& p : s.points) scale = std::max(scale, glm::length(p));
  for (std::size_t k = 0; k < m.positions.size(); ++k)
    EXPECT_LE(glm::length(m.positions[k] - evaluate(s, m.uvs[k].x, m.uvs[k].y)), 1e-12 * scale) << "vertex " << k;
  double worst = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const std::uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    for (int a = 0; a <= n; ++a)
      for (int b = 0; a + b <= n; ++b) {
        const double l1 = double(a) / n, l2 = double(b) / n, l0 = 1.0 - l1 - l2;
        const Vec3 p = l0 * m.positions[i0] + l1 * m.positions[i1] + l2 * m.positions[i2];
        const glm::dvec2 uv = l0 * m.uvs[i0] + l1 * m.uvs[i1] + l2 * m.uvs[i2];
        double d = glm::length(evaluate(s, uv.x, uv.y) - p);
        if (d > chord) d = std::min(d, distance_to_surface(s, p, uv.x, uv.y));
        worst = std::max(worst, d);
      }
  }
  return worst;
}

// (c) One side of the mesh (its boundary polyline: `count` vertices from
// `first`, `stride` apart) against the exact curve, both ways: dense samples
// of the curve from the polyline, dense points of the polyline from the curve.
double worst_boundary_gap(const SurfaceMesh& m, int first, int stride, int count, const NurbsCurve& exact,
                          std::span<const double> params) {
  std::vector<Vec3> line;
  for (int k = 0; k < count; ++k) line.push_back(m.positions[static_cast<std::size_t>(first + k * stride)]);
  double worst = 0.0;
  const Domain d = exact.domain();
  for (int k = 0; k <= 2000; ++k) {
    const Vec3 p = evaluate(exact, d.lo + (d.hi - d.lo) * k / 2000.0);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, segment_distance(p, line[i], line[i + 1]));
    worst = std::max(worst, best);
  }
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    for (int k = 1; k < 16; ++k) {
      const double f = k / 16.0;
      const Vec3 p = (1.0 - f) * line[i] + f * line[i + 1];
      double dist = glm::length(evaluate(exact, (1.0 - f) * params[i] + f * params[i + 1]) - p);
      if (dist > 1e-3) dist = std::min(dist, closest_point(exact, p).distance);
      worst = std::max(worst, dist);
    }
  return worst;
}

// The four sides of the mesh against the surface's boundary iso-curves.
double worst_boundary_gap(const NurbsSurface& s, const SurfaceMesh& m) {
  std::vector<double> us, vs;
  for (int a = 0; a < m.rows; ++a) us.push_back(m.uvs[static_cast<std::size_t>(a * m.columns)].x);
  for (int b = 0; b < m.columns; ++b) vs.push_back(m.uvs[static_cast<std::size_t>(b)].y);
  const int R = m.rows, C = m.columns;
  return std::max({worst_boundary_gap(m, 0, C, R, iso_curve_v(s, s.domain_v().lo), us),
                   worst_boundary_gap(m, C - 1, C, R, iso_curve_v(s, s.domain_v().hi), us),
                   worst_boundary_gap(m, 0, 1, C, iso_curve_u(s, s.domain_u().lo), vs),
                   worst_boundary_gap(m, (R - 1) * C, 1, C, iso_curve_u(s, s.domain_u().hi), vs)});
}

struct Construction {
  std::string name;
  NurbsSurface surface;
  std::vector<NurbsCurve> drawn_on;  // curves the surface passes through (its sections, its boundaries)
};

// Every construction, with curves in one plane (the pen on a desktop) and in space.
std::vector<Construction> constructions() {
  using std::numbers::pi;
  std::vector<Construction> out;
  auto add = [&](std::string name, Result<NurbsSurface> s, std::vector<NurbsCurve> on = {}) {
    if (!s)
      ADD_FAILURE() << name << ": " << s.error().message;
    else
      out.push_back({std::move(name), std::move(*s), std::move(on)});
  };
  for (bool rational : {true, false}) {
    const std::string kind = rational ? " (exact arcs)" : " (cubic arcs)";
    // Two coplanar arcs, the common case at a desktop.
    const NurbsCurve inner = arc(100.0, {0, 0, 0}, 0.2, 2.4, rational),
                     outer = arc(160.0, {0, 0, 0}, 0.2, 2.4, rational);
    const NurbsCurve two[] = {inner, outer};
    auto l = loft(two);
    add("loft of two coplanar arcs" + kind, l ? Result<NurbsSurface>(l->surface) : l.error(), {inner, outer});
    const NurbsCurve middle = arc(125.0, {0, 0, 0}, 0.2, 2.4, rational);
    const NurbsCurve three[] = {inner, middle, outer};
    auto l3 = loft(three, {.degree_v = 2});
    add("loft of three coplanar arcs" + kind, l3 ? Result<NurbsSurface>(l3->surface) : l3.error(),
        {inner, middle, outer});
    const NurbsCurve raised[] = {inner, arc(130.0, {0, 0, 50}, 0.2, 2.4, rational),
                                 arc(90.0, {0, 10, 100}, 0.2, 2.4, rational)};
    auto l_space = loft(raised);
    add("loft of arcs in space" + kind, l_space ? Result<NurbsSurface>(l_space->surface) : l_space.error(),
        {raised[0], raised[1], raised[2]});
    add("ruled between coplanar arcs" + kind, ruled_surface(inner, outer), {inner, outer});
    const NurbsCurve skew = arc(120.0, {20, 0, 70}, 0.6, 2.9, rational, {1, 0, 0}, {0, std::sqrt(0.5), std::sqrt(0.5)});
    add("ruled between arcs in space" + kind, ruled_surface(inner, skew), {inner, skew});
    // A shallow cone: curved, but along its arcs far less across the surface
    // (normal curvature) than within it.
    const NurbsCurve rim = arc(160.0, {0, 0, 8}, 0.2, 2.4, rational);
    add("ruled on a shallow cone" + kind, ruled_surface(inner, rim), {inner, rim});
    // T-type: a profile slid along a rail that crosses it (one of them
    // non-rational; their tangents never parallel, so the patch does not fold).
    const NurbsCurve profile = arc(100.0, {0, 0, 0}, 1.1, 2.0, rational);  // crosses the rails at (0, 100, 0)
    const NurbsCurve rail = through({{10, 40, 0}, {0, 100, 0}, {-15, 160, 0}, {5, 220, 0}});
    add("T-type in a plane" + kind, t_type_surface(profile, rail), {profile});
    const NurbsCurve rail_space = through({{0, 40, -30}, {0, 100, 0}, {20, 150, 30}, {10, 200, 70}});
    add("T-type in space" + kind, t_type_surface(profile, rail_space), {profile});
    // Sweep: a straight profile along a path in its plane (a flat ring
    // piece), and an arc along a path in space.
    const NurbsCurve path = arc(120.0, {0, 0, 0}, 0.0, 2.0, rational);
    const NurbsCurve spoke = through({{120, 0, 0}, {140, 0, 0}, {165, 0, 0}, {190, 0, 0}});
    add("sweep in a plane" + kind, sweep(spoke, path), {path});
    const NurbsCurve hoop = arc(30.0, {120, 0, 0}, 0.0, 2.5, rational, {1, 0, 0}, {0, 0, 1});
    const NurbsCurve path_space = through({{120, 0, 0}, {110, 60, 20}, {60, 110, 50}, {0, 130, 60}, {-60, 100, 40}});
    add("sweep in space" + kind, sweep(hoop, path_space));
  }
  // Coons (non-rational boundaries only): four curves that bulge (the last
  // one inward), in a plane and in space.
  for (double lift : {0.0, 40.0}) {
    const std::string kind = lift == 0.0 ? " in a plane" : " in space";
    const Vec3 a(0, 0, 0), b(200, 0, 0), c(210, 150, 0), d(-10, 140, 0);
    auto z = [&](double f) { return Vec3(0, 0, lift * f); };
    const NurbsCurve curves[] = {through({a, {70, -25, 0}, {140, -20, 0}, b}),
                                 through({b, Vec3(225, 50, 0) + z(1), Vec3(222, 110, 0) + z(0.5), c}),
                                 through({c, Vec3(140, 165, 0) + z(0.7), Vec3(60, 160, 0) + z(1), d}),
                                 through({d, {5, 90, 0}, {8, 40, 0}, a})};
    add("Coons" + kind, coons_surface(curves), {curves[0], curves[1], curves[2], curves[3]});
  }
  return out;
}

TEST(TessellateSurface, EveryConstructionIsDrawnWhereItIs) {
  for (const Construction& c : constructions())
    for (double chord : {0.5, 0.1}) {
      SCOPED_TRACE(c.name + ", chord " + std::to_string(chord));
      const SurfaceMesh mesh = tessellate(c.surface, {.chord = chord});
      EXPECT_LE(worst_mesh_to_surface(c.surface, mesh, chord), chord * (1.0 + 1e-9));
      EXPECT_LE(worst_boundary_gap(c.surface, mesh), chord * (1.0 + 1e-9));
      // The curves it was made from are on the drawn mesh (sampled densely).
      for (std::size_t k = 0; k < c.drawn_on.size(); ++k) {
        const Domain d = c.drawn_on[k].domain();
        double worst = 0.0;
        for (int i = 0; i <= 300; ++i)
          worst = std::max(worst, distance_to_mesh(mesh, evaluate(c.drawn_on[k], d.lo + (d.hi - d.lo) * i / 300.0)));
        EXPECT_LE(worst, chord * (1.0 + 1e-9)) << "curve " << k;
      }
    }
}

TEST(TessellateSurface, LoftBetweenCoplanarArcsHoldsTheArcs) {
  // The desktop case: the pen stays on one plane. The arcs bulge 16 mm beyond
  // the chords between their ends, so a mesh of one cell per span would leave
  // them outside; the drawn mesh must hold them, and stay flat.
  for (bool rational : {true, false}) {
    SCOPED_TRACE(rational ? "exact arcs" : "cubic arcs");
    const NurbsCurve inner = arc(100.0, {0, 0, 0}, 0.0, 0.5 * std::numbers::pi, rational);
    const NurbsCurve outer = arc(200.0, {0, 0, 0}, 0.0, 0.5 * std::numbers::pi, rational);
    const NurbsCurve sections[] = {inner, outer};
    auto l = loft(sections);
    ASSERT_TRUE(l) << l.error().message;
    const double chord = 0.2;
    const SurfaceMesh mesh = tessellate(l->surface, {.chord = chord});
    for (const Vec3& p : mesh.positions) EXPECT_NEAR(p.z, 0.0, 1e-9);
    for (const NurbsCurve& c : sections)
      for (int i = 0; i <= 400; ++i) EXPECT_LE(distance_to_mesh(mesh, evaluate(c, i / 400.0)), chord) << i;
    // A point between the arcs is on the mesh; a point inside the inner arc is not.
    EXPECT_LE(distance_to_mesh(mesh, Vec3(150.0 * std::sqrt(0.5), 150.0 * std::sqrt(0.5), 0.0)), 1e-9);
    EXPECT_GT(distance_to_mesh(mesh, Vec3(97.0 * std::sqrt(0.5), 97.0 * std::sqrt(0.5), 0.0)), 2.0);
    // Not wildly refined: a chord of 0.2 on a 200 mm quarter circle needs about 36 segments.
    EXPECT_LE(mesh.rows, 4 * 36);
    EXPECT_LE(mesh.columns, 8);
  }
}

TEST(TessellateSurface, FlatPatchWithStraightBoundariesStaysCoarse) {
  // In-plane stretching inside a flat patch costs nothing: a rectangle whose
  // interior control points are pulled about (in the plane) keeps one cell
  // per span while its boundary is straight.
  std::vector<Vec3> pts;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const bool inner = i > 0 && i < 5 && j > 0 && j < 5;
      pts.emplace_back(20.0 * i + (inner ? 7.0 * std::sin(i + 2.0 * j) : 0.0),
                       20.0 * j + (inner ? 6.0 * std::cos(3.0 * i - j) : 0.0), 0.0);
    }
  const NurbsSurface s = make_clamped_surface(3, 3, 6, 6, pts);
  const SurfaceMesh mesh = tessellate(s, {.chord = 0.1});
  EXPECT_EQ(mesh.rows, 4);
  EXPECT_EQ(mesh.columns, 4);
  EXPECT_LE(worst_mesh_to_surface(s, mesh, 0.1), 0.1);
  EXPECT_LE(worst_boundary_gap(s, mesh), 0.1);
}

TEST(SurfaceTessellator, DraggingABoundaryPointInThePlaneKeepsTheBoundary) {
  // Pulling a control point of a flat loft's boundary outward, in its plane,
  // bends the boundary: the grid must follow (re-planned), not stay coarse.
  const NurbsCurve sections[] = {through({{0, 0, 0}, {50, 0, 0}, {100, 0, 0}, {150, 0, 0}}),
                                 through({{0, 80, 0}, {50, 80, 0}, {100, 80, 0}, {150, 80, 0}})};
  auto l = loft(sections);
  ASSERT_TRUE(l);
  const double chord = 0.2;
  SurfaceTessellator tess(l->surface, {.chord = chord});
  EXPECT_EQ(tess.mesh().rows, 2);  // straight and flat: one cell
  EXPECT_EQ(tess.mesh().columns, 2);
  const Vec3 moved = tess.surface().point(1, 0) + Vec3(0, -30, 0);
  const SurfaceTessellator::Update up = tess.move_control_point(1, 0, moved);
  EXPECT_TRUE(up.topology_changed);
  NurbsSurface edited = l->surface;
  edited.point(1, 0) = moved;
  EXPECT_LE(worst_mesh_to_surface(edited, tess.mesh(), chord), chord * (1.0 + 1e-9));
  EXPECT_LE(worst_boundary_gap(edited, tess.mesh()), chord * (1.0 + 1e-9));
}

// --- the budget -----------------------------------------------------------------

// The surface of issue 19 item 11: 12 x 12 control points over a metre with
// waves of 10 m (a 13.7 KB document that made the OBJ export take 36 s).
NurbsSurface ten_metre_waves() {
  std::vector<Vec3> pts;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) pts.emplace_back(100.0 * i, 100.0 * j, (i + j) % 2 == 0 ? 10000.0 : -10000.0);
  return make_clamped_surface(3, 3, 12, 12, pts);
}

// A cubic of `spans` knot spans zigzagging 50 mm every millimetre.
NurbsCurve zigzag(int spans) {
  std::vector<Vec3> pts;
  for (int i = 0; i < spans + 3; ++i) pts.emplace_back(double(i), i % 2 == 0 ? 50.0 : -50.0, 0.0);
  return make_clamped_curve(3, std::move(pts));
}

bool increasing(const std::vector<double>& t) {
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    if (!(t[k] < t[k + 1])) return false;
  return true;
}

TEST(TessellationBudget, TenMetreWavesAreCoarsenedToTheBudgetAndSaySo) {
  const NurbsSurface s = ten_metre_waves();
  const SurfaceMesh mesh = tessellate(s, {.chord = 0.1});
  EXPECT_LE(mesh.positions.size(), kObjectVertexBudget);
  EXPECT_GT(mesh.positions.size(), kObjectVertexBudget / 2);  // the budget is used, not wasted
  ASSERT_EQ(mesh.positions.size(), static_cast<std::size_t>(mesh.rows * mesh.columns));
  ASSERT_EQ(mesh.indices.size(), static_cast<std::size_t>(6 * (mesh.rows - 1) * (mesh.columns - 1)));
  const TessellationReport& r = mesh.report;
  EXPECT_TRUE(r.coarsened);
  EXPECT_EQ(r.vertices, mesh.positions.size());
  EXPECT_GT(r.wanted_vertices, kObjectVertexBudget);
  EXPECT_EQ(r.requested_chord, 0.1);
  EXPECT_GT(r.achieved_chord, 0.1);
  EXPECT_LT(r.achieved_chord, 100.0);  // coarser, not useless: the waves are 20 m high
  // The report's chord is what the mesh achieves at its edges' middles.
  auto to_segment = [](const Vec3& p, const Vec3& a, const Vec3& b) {
    const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
    return glm::length(p - (a + t * (b - a)));
  };
  double worst = 0.0;
  for (int a = 0; a + 1 < mesh.rows; a += 7)
    for (int b = 0; b < mesh.columns; b += 11) {
      const auto k0 = static_cast<std::size_t>(a * mesh.columns + b), k1 = k0 + static_cast<std::size_t>(mesh.columns);
      const glm::dvec2 uv = 0.5 * (mesh.uvs[k0] + mesh.uvs[k1]);
      worst = std::max(worst, to_segment(evaluate(s, uv.x, uv.y), mesh.positions[k0], mesh.positions[k1]));
    }
  EXPECT_LE(worst, r.achieved_chord * (1.0 + 1e-9));
  EXPECT_GT(worst, 0.1);
  const std::string message = coarsening_message("surface 7", r);
  EXPECT_NE(message.find("surface 7"), std::string::npos) << message;
  EXPECT_NE(message.find(std::to_string(r.vertices) + " vertices"), std::string::npos) << message;
  EXPECT_NE(message.find("instead of 0.1 mm"), std::string::npos) << message;
}

TEST(TessellationBudget, ANormalSurfaceIsNotCoarsened) {
  const SurfaceMesh mesh = tessellate(bumpy_patch(), {.chord = 0.1});
  EXPECT_FALSE(mesh.report.coarsened);
  EXPECT_EQ(mesh.report.achieved_chord, 0.1);
  EXPECT_EQ(mesh.report.vertices, mesh.positions.size());
  EXPECT_EQ(mesh.report.wanted_vertices, mesh.positions.size());
  EXPECT_EQ(coarsening_message("surface 1", mesh.report), "");
}

TEST(TessellationBudget, ASmallBudgetKeepsTheKnotsAndTheShapeOfTheRefinement) {
  const NurbsSurface s = bumpy_patch();
  const TessellationPlan full = plan_tessellation(s, {.chord = 0.1});
  const TessellationPlan small = plan_tessellation(s, {.chord = 0.1, .max_vertices = 1000});
  EXPECT_LE(small.us.size() * small.vs.size(), 1000u);
  EXPECT_GT(small.us.size() * small.vs.size(), 500u);
  EXPECT_TRUE(small.report.coarsened);
  EXPECT_LT(small.scale, 1.0);
  ASSERT_EQ(small.u_segments.size(), full.u_segments.size());  // one entry per span: knots are grid lines
  for (std::size_t k = 0; k < small.u_segments.size(); ++k) {
    EXPECT_GE(small.u_segments[k], 1);
    EXPECT_LE(small.u_segments[k], full.u_segments[k]);
  }
  EXPECT_TRUE(increasing(small.us) && increasing(small.vs));
  EXPECT_EQ(small.us.front(), full.us.front());
  EXPECT_EQ(small.us.back(), full.us.back());
}

TEST(TessellationBudget, BelowOneSegmentPerSpanTheGridLinesSkipKnots) {
  const NurbsSurface s = bumpy_patch(40);  // 37 x 37 spans: 1444 vertices at one segment per span
  const SurfaceMesh mesh = tessellate(s, {.chord = 0.1, .max_vertices = 400});
  EXPECT_LE(mesh.positions.size(), 400u);
  EXPECT_GE(mesh.positions.size(), 4u);
  EXPECT_TRUE(mesh.report.coarsened);
  EXPECT_GT(mesh.report.achieved_chord, 0.1);
  EXPECT_EQ(mesh.positions.front(), evaluate(s, 0.0, 0.0));
  EXPECT_EQ(mesh.positions.back(), evaluate(s, 1.0, 1.0));
  // Even a budget below the smallest grid gives the 2 x 2 corners.
  EXPECT_EQ(tessellate(s, {.chord = 0.1, .max_vertices = 1}).positions.size(), 4u);
}

TEST(TessellationBudget, DraggingOnACoarsenedSurfaceStaysWithinTheBudget) {
  SurfaceTessellator tess(ten_metre_waves(), {.chord = 0.1, .max_vertices = 20000});
  ASSERT_TRUE(tess.mesh().report.coarsened);
  for (int step = 0; step < 3; ++step) {
    tess.move_control_point(5, 6, tess.surface().point(5, 6) + Vec3(0, 0, 3000.0 * (step + 1)));
    EXPECT_LE(tess.mesh().positions.size(), 20000u);
    EXPECT_EQ(tess.mesh().positions.size(), static_cast<std::size_t>(tess.mesh().rows * tess.mesh().columns));
  }
}

TEST(TessellationBudget, ACurveOf20000SpansIsCoarsenedToTheBudget) {
  const NurbsCurve c = zigzag(20000);
  const Polyline line = tessellate(c, {.chord = 0.1});
  EXPECT_LE(line.points.size(), kObjectVertexBudget);
  EXPECT_GT(line.points.size(), 20000u);  // still every knot
  EXPECT_TRUE(line.report.coarsened);
  EXPECT_GT(line.report.wanted_vertices, kObjectVertexBudget);
  EXPECT_GT(line.report.achieved_chord, 0.1);
  EXPECT_LT(line.report.achieved_chord, 50.0);
  EXPECT_TRUE(increasing(line.params));
  EXPECT_EQ(line.points.front(), evaluate(c, 0.0));
  EXPECT_EQ(line.points.back(), evaluate(c, 1.0));
  // Fewer vertices than spans: spread over them.
  const Polyline few = tessellate(c, {.chord = 0.1, .max_vertices = 1000});
  EXPECT_LE(few.points.size(), 1000u);
  EXPECT_GT(few.points.size(), 900u);
  EXPECT_TRUE(few.report.coarsened);
  EXPECT_TRUE(increasing(few.params));
  EXPECT_EQ(few.points.back(), evaluate(c, 1.0));
}

TEST(TessellationBudget, ANormalCurveIsNotCoarsened) {
  const Polyline line = tessellate(testing::circle(100.0), {.chord = 0.01});
  EXPECT_FALSE(line.report.coarsened);
  EXPECT_EQ(line.report.vertices, line.points.size());
  EXPECT_EQ(line.report.achieved_chord, 0.01);
}

TEST(TessellationBudget, ShareCapsTheLargestAlike) {
  const std::vector<std::size_t> wanted = {10, 1000, 5000};
  EXPECT_EQ(share_vertex_budget(wanted, 10000), wanted);
  const std::vector<std::size_t> share = share_vertex_budget(wanted, 3000);
  EXPECT_EQ(share[0], 10u);
  EXPECT_EQ(share[1], 1000u);
  EXPECT_EQ(share[2], 1990u);
  const std::vector<std::size_t> tight = share_vertex_budget(wanted, 1000);
  EXPECT_EQ(tight[0], 10u);
  EXPECT_EQ(tight[1], tight[2]);
  EXPECT_LE(tight[0] + tight[1] + tight[2], 1000u);
  EXPECT_EQ(share_vertex_budget(wanted, 10, 64), (std::vector<std::size_t>{10, 64, 64}));  // the floor
}

TEST(TessellationBudget, ADocumentsObjectsShareItsBudget) {
  const std::vector<Shape> shapes = {ten_metre_waves(), testing::circle(100.0), ten_metre_waves(), zigzag(20000)};
  const TessellationBudget budget{.object_vertices = 100000, .document_vertices = 150000};
  const std::vector<Tessellated> parts = tessellate_all(shapes, {.chord = 0.1}, budget);
  ASSERT_EQ(parts.size(), 4u);
  std::size_t total = 0;
  for (const Tessellated& t : parts) total += report_of(t).vertices;
  EXPECT_LE(total, budget.document_vertices);
  EXPECT_FALSE(report_of(parts[1]).coarsened);  // the small circle keeps its tolerance
  EXPECT_EQ(std::get<Polyline>(parts[1]).points.size(),
            tessellate(testing::circle(100.0), {.chord = 0.1}).points.size());
  for (std::size_t k : {0u, 2u, 3u}) {
    EXPECT_TRUE(report_of(parts[k]).coarsened) << k;
    EXPECT_GT(report_of(parts[k]).wanted_vertices, budget.object_vertices) << k;
  }
  EXPECT_TRUE(std::holds_alternative<SurfaceMesh>(parts[0]));
  EXPECT_TRUE(std::holds_alternative<Polyline>(parts[3]));
}

}  // namespace
}  // namespace spatial::geom
