#include "engine/geom/nurbs_curve.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "engine/geom/curve_edit.h"
#include "engine/geom/curve_query.h"
#include "geom_fixtures.h"

namespace spatial::geom {
namespace {

using testing::circle;
using testing::max_distance_between;
using testing::random_curve;

TEST(NurbsCurve, RationalQuadraticCircleIsExact) {
  const NurbsCurve c = circle(250.0, Vec3(10, -20, 5));
  ASSERT_TRUE(validate(c));
  for (int k = 0; k <= 1000; ++k) {
    const double u = k / 1000.0;
    const CurveDerivatives d = derivatives(c, u);
    const Vec3 r = d.point - Vec3(10, -20, 5);
    EXPECT_NEAR(glm::length(r), 250.0, 250.0 * 1e-12) << u;
    EXPECT_NEAR(r.z, 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(r, d.d1), 0.0, 1e-9 * glm::length(d.d1) * 250.0);  // tangent is perpendicular to the radius
    EXPECT_NEAR(curvature(c, u), 1.0 / 250.0, 1e-12);
  }
  EXPECT_NEAR(arc_length(c), 2.0 * std::numbers::pi * 250.0, 1e-9);
}

TEST(NurbsCurve, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % 5;
    const NurbsCurve c = random_curve(rng, p, p + 1 + trial % 6, trial % 2 == 0, -3.0, 7.0);
    ASSERT_TRUE(validate(c));
    std::uniform_real_distribution<double> pick(-3.0, 7.0);
    for (int k = 0; k < 10; ++k) {
      const double u = pick(rng), h = 1e-6;
      // Stay inside one span so the difference quotient is smooth there.
      const int span = find_span(c.knots, p, u);
      if (u - h < c.knots[static_cast<std::size_t>(span)] || u + h > c.knots[static_cast<std::size_t>(span + 1)])
        continue;
      const CurveDerivatives d = derivatives(c, u);
      const Vec3 fd1 = (evaluate(c, u + h) - evaluate(c, u - h)) / (2 * h);
      const CurveDerivatives dp = derivatives(c, u + h), dm = derivatives(c, u - h);
      const Vec3 fd2 = (dp.d1 - dm.d1) / (2 * h);
      EXPECT_LE(glm::length(d.d1 - fd1), 1e-5 * (1 + glm::length(d.d1))) << trial;
      EXPECT_LE(glm::length(d.d2 - fd2), 1e-4 * (1 + glm::length(d.d2))) << trial;
      EXPECT_LE(glm::length(d.point - evaluate(c, u)), 1e-10);
    }
  }
}

TEST(NurbsCurve, ConvexHullPropertyOnRandomCurves) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const int p = 1 + trial % 4;
    const NurbsCurve c = random_curve(rng, p, p + 3 + trial % 5, trial % 2 == 1);
    for (int k = 0; k <= 200; ++k) {
      const double u = k / 200.0;
      const int span = find_span(c.knots, p, u);
      Box3 local;  // the p+1 control points of the span hold the point (positive weights)
      for (int j = span - p; j <= span; ++j) local.add(c.points[static_cast<std::size_t>(j)]);
      EXPECT_TRUE(local.contains(evaluate(c, u), 1e-9)) << trial << " " << u;
    }
  }
}

TEST(NurbsCurve, ValidateNamesTheProblem) {
  NurbsCurve c = circle(1.0);
  c.weights[3] = 0.0;
  EXPECT_NE(validate(c, "curve 4").error().message.find("curve 4: weight 3"), std::string::npos);
  c = circle(1.0);
  c.weights.pop_back();
  EXPECT_NE(validate(c).error().message.find("8 weights for 9 points"), std::string::npos);
  c = circle(1.0);
  c.points[2].y = NAN;
  EXPECT_NE(validate(c).error().message.find("point 2 is not finite"), std::string::npos);
}

TEST(CurveEdit, KnotInsertionAndRefinementKeepTheShape) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % 5;
    const NurbsCurve c = random_curve(rng, p, p + 2 + trial % 6, trial % 2 == 0);
    std::uniform_real_distribution<double> pick(0.0, 1.0);
    const double u = trial % 7 == 0 ? c.knots[static_cast<std::size_t>(p + 1)] : pick(rng);
    const NurbsCurve once = insert_knot(c, u, 1 + trial % 3);
    ASSERT_TRUE(validate(once));
    EXPECT_LE(max_distance_between(c, once), 1e-12 * 100);
    std::vector<double> x = {pick(rng), pick(rng), pick(rng), pick(rng)};
    std::sort(x.begin(), x.end());
    const NurbsCurve refined = refine_knots(c, x);
    ASSERT_TRUE(validate(refined)) << validate(refined).error().message;
    EXPECT_EQ(refined.count(), c.count() + 4);
    EXPECT_LE(max_distance_between(c, refined), 1e-12 * 100);
  }
}

TEST(CurveEdit, DegreeElevationKeepsTheShape) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % 4;
    const NurbsCurve c = random_curve(rng, p, p + 1 + trial % 6, trial % 2 == 0, -1.0, 4.0);
    const int t = 1 + trial % 3;
    const NurbsCurve e = elevate_degree(c, t);
    ASSERT_TRUE(validate(e)) << validate(e).error().message;
    EXPECT_EQ(e.degree, p + t);
    // Each distinct interior knot gains t in multiplicity.
    const int distinct_interior = static_cast<int>(knot_multiplicities(c.knots).size()) - 2;
    EXPECT_EQ(e.count(), c.count() + t * (distinct_interior + 1));
    EXPECT_LE(max_distance_between(c, e), 1e-12 * 100) << trial;
  }
  // A circle elevated stays a circle.
  const NurbsCurve e = elevate_degree(circle(10.0), 2);
  for (int k = 0; k <= 100; ++k) EXPECT_NEAR(glm::length(evaluate(e, k / 100.0)), 10.0, 1e-12 * 10);
}

TEST(CurveEdit, SplitReverseReparameterizeTransform) {
  std::mt19937 rng(13);
  const NurbsCurve c = random_curve(rng, 3, 8, true);
  auto parts = split(c, 0.37);
  ASSERT_TRUE(parts);
  ASSERT_TRUE(validate(parts->first));
  ASSERT_TRUE(validate(parts->second));
  for (int k = 0; k <= 50; ++k) {
    const double a = 0.37 * k / 50, b = 0.37 + 0.63 * k / 50;
    EXPECT_LE(glm::length(evaluate(parts->first, a) - evaluate(c, a)), 1e-11);
    EXPECT_LE(glm::length(evaluate(parts->second, b) - evaluate(c, b)), 1e-11);
  }
  EXPECT_FALSE(split(c, 0.0));
  EXPECT_FALSE(split(c, 1.5));

  const NurbsCurve r = reverse(c);
  ASSERT_TRUE(validate(r));
  for (int k = 0; k <= 50; ++k) EXPECT_LE(glm::length(evaluate(r, k / 50.0) - evaluate(c, 1.0 - k / 50.0)), 1e-11);

  const NurbsCurve m = reparameterize(c, 100.0, 300.0);
  for (int k = 0; k <= 50; ++k) EXPECT_LE(glm::length(evaluate(m, 100.0 + 4.0 * k) - evaluate(c, k / 50.0)), 1e-11);

  Mat4 affine(1.0);
  affine[0][1] = 0.3;
  affine[3] = Vec4(5, 6, 7, 1);
  const NurbsCurve t = transform(c, affine);
  for (int k = 0; k <= 50; ++k)
    EXPECT_LE(glm::length(evaluate(t, k / 50.0) - Vec3(affine * Vec4(evaluate(c, k / 50.0), 1.0))), 1e-10);
}

TEST(CurveEdit, ClampEndsOfUnclampedUniformCurve) {
  NurbsCurve c;
  c.degree = 3;
  c.knots = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  c.points = {{0, 0, 0}, {10, 20, 0}, {30, 20, 5}, {40, 0, 0}, {60, -10, 0}, {70, 5, 3}};
  ASSERT_TRUE(validate(c));
  const NurbsCurve k = clamp_ends(c);
  ASSERT_TRUE(validate(k));
  EXPECT_TRUE(is_clamped(k.knots, 3));
  EXPECT_LE(max_distance_between(c, k), 1e-12 * 100);
  const NurbsCurve e = elevate_degree(c, 1);
  EXPECT_LE(max_distance_between(c, e), 1e-12 * 100);
}

TEST(CurveQuery, BoxesLengthAndClosestPoint) {
  const NurbsCurve c = circle(50.0);
  const Box3 tight = tight_box(c);
  EXPECT_NEAR(tight.lo.x, -50.0, 1e-9);
  EXPECT_NEAR(tight.hi.y, 50.0, 1e-9);
  EXPECT_NEAR(tight.lo.y, -50.0, 1e-9);
  const Box3 hull = control_box(c);
  EXPECT_TRUE(hull.contains(tight.lo) && hull.contains(tight.hi));

  for (double angle : {0.0, 0.3, 1.7, 3.1, 4.5, 6.2}) {
    const Vec3 target(80 * std::cos(angle), 80 * std::sin(angle), 12.0);
    const CurvePoint hit = closest_point(c, target);
    EXPECT_NEAR(hit.distance, std::hypot(30.0, 12.0), 1e-9);
    EXPECT_NEAR(glm::length(hit.point - Vec3(50 * std::cos(angle), 50 * std::sin(angle), 0)), 0.0, 1e-8);
  }
  // Projection onto a random curve never beats a dense sampling.
  std::mt19937 rng(17);
  for (int trial = 0; trial < 30; ++trial) {
    const NurbsCurve r = random_curve(rng, 3, 9, trial % 2 == 0);
    std::uniform_real_distribution<double> coord(-120, 120);
    const Vec3 target(coord(rng), coord(rng), coord(rng));
    const CurvePoint hit = closest_point(r, target);
    double dense = 1e300;
    for (int k = 0; k <= 20000; ++k) dense = std::min(dense, glm::length(evaluate(r, k / 20000.0) - target));
    EXPECT_LE(hit.distance, dense + 1e-9) << trial;
    EXPECT_NEAR(glm::length(evaluate(r, hit.u) - target), hit.distance, 1e-9);
  }
}

TEST(CurveQuery, ArcLengthOfAStraightLine) {
  const NurbsCurve line = make_clamped_curve(3, {{0, 0, 0}, {1, 2, 2}, {2, 4, 4}, {3, 6, 6}});
  EXPECT_NEAR(arc_length(line), 9.0, 1e-12);
  EXPECT_NEAR(arc_length(line, 0.0, 0.5), 4.5, 1e-12);
}

}  // namespace
}  // namespace spatial::geom

namespace spatial::geom {
namespace {

TEST(NurbsCurve, ParametersAtAndNearBothEndsWithKnotsFarFromUnitInterval) {
  // Domain [1e5, 1e5 + 10] with a double interior knot: an absolute epsilon
  // against knot values (tinynurbs' bug) would misplace spans here.
  NurbsCurve c;
  c.degree = 3;
  const double o = 1e5;
  c.knots = {o, o, o, o, o + 2.5, o + 5, o + 5, o + 10, o + 10, o + 10, o + 10};
  c.points = {{0, 0, 0}, {10, 30, 0}, {30, 35, 5}, {50, 0, 10}, {70, -20, 0}, {90, 0, 0}, {100, 10, 5}};
  c.weights = {1, 2, 0.5, 1, 1.5, 1, 1};
  ASSERT_TRUE(validate(c));
  EXPECT_EQ(evaluate(c, o), c.points.front());
  EXPECT_LE(glm::length(evaluate(c, o + 10) - c.points.back()), 1e-12);
  // Near the ends the curve moves by the end speed times the (representable) step.
  const double speed0 = glm::length(derivatives(c, o).d1), speed1 = glm::length(derivatives(c, o + 10).d1);
  EXPECT_LE(glm::length(evaluate(c, std::nextafter(o + 10, 0.0)) - c.points.back()), 1e-9);
  for (double eps : {1e-12, 1e-9, 1e-6}) {
    const double step_hi = (o + 10) - (o + 10 - eps), step_lo = (o + eps) - o;
    EXPECT_LE(glm::length(evaluate(c, o + 10 - eps) - evaluate(c, o + 10)), 1.01 * speed1 * step_hi + 1e-12);
    EXPECT_LE(glm::length(evaluate(c, o + eps) - evaluate(c, o)), 1.01 * speed0 * step_lo + 1e-12);
  }
  // Continuity across the double knot (C1 there): both sides agree.
  const Vec3 left = evaluate(c, std::nextafter(o + 5, 0.0)), right = evaluate(c, o + 5);
  EXPECT_LE(glm::length(left - right), 1e-9);
  // A parameter a rounding error outside the domain is clamped, not a crash.
  EXPECT_EQ(evaluate(c, std::nextafter(o, 0.0)), evaluate(c, o));
  EXPECT_EQ(evaluate(c, std::nextafter(o + 10, 1e9)), evaluate(c, o + 10));
  // Derivatives at the ends match one-sided differences.
  const double h = 1e-6;
  const CurveDerivatives d0 = derivatives(c, o), d1 = derivatives(c, o + 10);
  EXPECT_LE(glm::length(d0.d1 - (evaluate(c, o + h) - evaluate(c, o)) / h), 1e-3 * (1 + glm::length(d0.d1)));
  EXPECT_LE(glm::length(d1.d1 - (evaluate(c, o + 10) - evaluate(c, o + 10 - h)) / h), 1e-3 * (1 + glm::length(d1.d1)));
}

}  // namespace
}  // namespace spatial::geom
