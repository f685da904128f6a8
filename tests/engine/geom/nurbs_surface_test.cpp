#include "engine/geom/nurbs_surface.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/geom/curve_edit.h"
#include "engine/geom/curve_query.h"
#include "geom_fixtures.h"

namespace spatial::geom {
namespace {

double max_surface_distance(const NurbsSurface& a, const NurbsSurface& b, int n = 41) {
  const Domain du = a.domain_u(), dv = a.domain_v();
  double worst = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = du.lo + (du.hi - du.lo) * i / (n - 1), v = dv.lo + (dv.hi - dv.lo) * j / (n - 1);
      worst = std::max(worst, glm::length(evaluate(a, u, v) - evaluate(b, u, v)));
    }
  return worst;
}

TEST(NurbsSurface, SphereIsExact) {
  const NurbsSurface s = testing::sphere(120.0);
  ASSERT_TRUE(validate(s));
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 60; ++j) {
      const double u = i / 60.0, v = j / 60.0;
      const SurfaceDerivatives d = derivatives(s, u, v);
      EXPECT_NEAR(glm::length(d.point), 120.0, 120.0 * 1e-12) << u << " " << v;
      // Away from the poles the normal is radial.
      if (i > 0 && i < 60) {
        EXPECT_NEAR(std::abs(glm::dot(d.normal(), glm::normalize(d.point))), 1.0, 1e-9);
      }
    }
}

TEST(NurbsSurface, CylinderByExtrusionIsExact) {
  NurbsSurface s;
  const NurbsCurve ring = testing::circle(40.0);
  s.degree_u = 2;
  s.degree_v = 1;
  s.knots_u = ring.knots;
  s.knots_v = {0, 0, 1, 1};
  s.count_u = 9;
  s.count_v = 2;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 2; ++j) {
      s.points.push_back(ring.points[static_cast<std::size_t>(i)] + Vec3(0, 0, 100.0 * j));
      s.weights.push_back(ring.weights[static_cast<std::size_t>(i)]);
    }
  ASSERT_TRUE(validate(s));
  for (int i = 0; i <= 50; ++i)
    for (int j = 0; j <= 10; ++j) {
      const Vec3 p = evaluate(s, i / 50.0, j / 10.0);
      EXPECT_NEAR(std::hypot(p.x, p.y), 40.0, 40.0 * 1e-12);
      EXPECT_NEAR(p.z, 10.0 * j, 1e-12);
    }
}

TEST(NurbsSurface, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 30; ++trial) {
    const int p = 1 + trial % 4, q = 1 + (trial / 2) % 4;
    const NurbsSurface s = testing::random_surface(rng, p, q, p + 2, q + 3, trial % 2 == 0);
    ASSERT_TRUE(validate(s));
    std::uniform_real_distribution<double> pu(0.0, 1.0), pv(-2.0, 3.0);
    for (int k = 0; k < 8; ++k) {
      const double u = pu(rng), v = pv(rng), h = 1e-6;
      const int su = find_span(s.knots_u, p, u), sv = find_span(s.knots_v, q, v);
      if (u - h < s.knots_u[static_cast<std::size_t>(su)] || u + h > s.knots_u[static_cast<std::size_t>(su + 1)])
        continue;
      if (v - h < s.knots_v[static_cast<std::size_t>(sv)] || v + h > s.knots_v[static_cast<std::size_t>(sv + 1)])
        continue;
      const SurfaceDerivatives d = derivatives(s, u, v);
      const SurfaceDerivatives up = derivatives(s, u + h, v), um = derivatives(s, u - h, v);
      const SurfaceDerivatives vp = derivatives(s, u, v + h), vm = derivatives(s, u, v - h);
      auto close = [](const Vec3& a, const Vec3& b, double rel) {
        return glm::length(a - b) <= rel * (1 + glm::length(a));
      };
      EXPECT_TRUE(close(d.du, (up.point - um.point) / (2 * h), 1e-5));
      EXPECT_TRUE(close(d.dv, (vp.point - vm.point) / (2 * h), 1e-5));
      EXPECT_TRUE(close(d.duu, (up.du - um.du) / (2 * h), 1e-4));
      EXPECT_TRUE(close(d.dvv, (vp.dv - vm.dv) / (2 * h), 1e-4));
      EXPECT_TRUE(close(d.duv, (vp.du - vm.du) / (2 * h), 1e-4));
      EXPECT_LE(glm::length(d.point - evaluate(s, u, v)), 1e-10);
    }
  }
}

TEST(NurbsSurface, GridEvaluationMatchesPointEvaluation) {
  std::mt19937 rng(4);
  for (bool rational : {false, true}) {
    const NurbsSurface s = testing::random_surface(rng, 3, 2, 7, 5, rational);
    std::vector<double> us, vs;
    for (int i = 0; i <= 30; ++i) us.push_back(i / 30.0);
    for (int j = 0; j <= 17; ++j) vs.push_back(-2.0 + 5.0 * j / 17.0);
    std::vector<Vec3> grid(us.size() * vs.size());
    evaluate_grid(s, us, vs, grid);
    for (std::size_t a = 0; a < us.size(); ++a)
      for (std::size_t b = 0; b < vs.size(); ++b)
        EXPECT_LE(glm::length(grid[a * vs.size() + b] - evaluate(s, us[a], vs[b])), 1e-11);
  }
}

TEST(NurbsSurface, EditsKeepTheShape) {
  std::mt19937 rng(8);
  const NurbsSurface s = testing::random_surface(rng, 3, 2, 6, 5, true);
  const NurbsSurface ku = insert_knot(s, Direction::U, 0.41, 2);
  const NurbsSurface kv = insert_knot(s, Direction::V, 0.7, 1);
  const NurbsSurface eu = elevate_degree(s, Direction::U, 1);
  const NurbsSurface ev = elevate_degree(s, Direction::V, 2);
  for (const NurbsSurface* e : {&ku, &kv, &eu, &ev}) {
    ASSERT_TRUE(validate(*e)) << validate(*e).error().message;
    EXPECT_LE(max_surface_distance(s, *e), 1e-10);
  }
  EXPECT_EQ(ev.degree_v, 4);
  const NurbsSurface sw = swap_uv(s);
  EXPECT_LE(glm::length(evaluate(sw, 0.5, 0.3) - evaluate(s, 0.3, 0.5)), 1e-12);
  auto halves = split(s, Direction::V, 1.0);
  ASSERT_TRUE(halves);
  EXPECT_LE(glm::length(evaluate(halves->first, 0.2, 0.5) - evaluate(s, 0.2, 0.5)), 1e-10);
  EXPECT_LE(glm::length(evaluate(halves->second, 0.2, 2.5) - evaluate(s, 0.2, 2.5)), 1e-10);
  const NurbsSurface rv = reverse(s, Direction::U);
  EXPECT_LE(glm::length(evaluate(rv, 0.25, 0.5) - evaluate(s, 0.75, 0.5)), 1e-10);
  // Iso-curves are the surface's rows and columns.
  const NurbsCurve iu = iso_curve_u(s, 0.33), iv = iso_curve_v(s, 1.3);
  EXPECT_LE(glm::length(evaluate(iu, 1.3) - evaluate(s, 0.33, 1.3)), 1e-10);
  EXPECT_LE(glm::length(evaluate(iv, 0.33) - evaluate(s, 0.33, 1.3)), 1e-10);
}

TEST(NurbsSurface, ClosestPointOnSphere) {
  const NurbsSurface s = testing::sphere(100.0);
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 40; ++k) {
    const Vec3 dir = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    const SurfacePoint hit = closest_point(s, dir * 140.0);
    EXPECT_NEAR(hit.distance, 40.0, 1e-6);
    EXPECT_NEAR(glm::length(hit.point - dir * 100.0), 0.0, 1e-4);
  }
}

TEST(NurbsSurface, ValidateNamesTheProblem) {
  NurbsSurface s = testing::sphere(1.0);
  s.weights[s.index(2, 3)] = -1.0;
  EXPECT_NE(validate(s).error().message.find("weight [2][3]"), std::string::npos);
  s = testing::sphere(1.0);
  s.knots_v.pop_back();
  EXPECT_NE(validate(s).error().message.find("knots_v"), std::string::npos);
}

}  // namespace
}  // namespace spatial::geom
