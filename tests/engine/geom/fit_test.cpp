#include "engine/geom/fit.h"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <random>

#include "engine/geom/curve_query.h"

namespace spatial::geom {
namespace {

// A smooth 3D stroke shape (mm): a swoosh 400 mm long.
Vec3 swoosh(double t) { return {400.0 * t, 80.0 * std::sin(2.0 * std::numbers::pi * t), 30.0 * t * t}; }

// `count` samples over the stroke with tracker noise (Gaussian, sigma
// `noise` mm) and, optionally, hand tremor: a 9 Hz wobble of `tremor` mm
// amplitude over a stroke lasting `seconds`.
std::vector<Vec3> sample(int count, double noise, std::uint32_t seed, double tremor = 0.0, double seconds = 1.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  std::vector<Vec3> out;
  for (int k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) / (count - 1);
    const double phase = 2.0 * std::numbers::pi * 9.0 * seconds * t;
    const Vec3 wobble = tremor * Vec3(0.3 * std::sin(phase + 1.0), std::sin(phase), 0.7 * std::cos(phase));
    out.push_back(swoosh(t) + wobble + (noise > 0 ? Vec3(g(rng), g(rng), g(rng)) : Vec3(0.0)));
  }
  return out;
}

// The largest distance from the curve to the clean shape, on a dense sampling.
double distance_to_swoosh(const NurbsCurve& c) {
  std::vector<Vec3> truth;
  for (int k = 0; k <= 4000; ++k) truth.push_back(swoosh(k / 4000.0));
  double worst = 0.0;
  for (int k = 0; k <= 500; ++k) {
    const Vec3 p = evaluate(c, c.domain().lo + (c.domain().hi - c.domain().lo) * k / 500.0);
    double best = 1e300;
    for (const Vec3& t : truth) best = std::min(best, glm::length(p - t));
    worst = std::max(worst, best);
  }
  return worst;
}

// The total turning of the tangent per unit length: a shaky curve turns a lot.
double total_turning(const NurbsCurve& c) {
  double turning = 0.0;
  Vec3 prev(0.0);
  for (int k = 0; k <= 2000; ++k) {
    const Vec3 t = glm::normalize(derivatives(c, c.domain().lo + (c.domain().hi - c.domain().lo) * k / 2000.0).d1);
    if (k > 0) turning += std::acos(std::clamp(glm::dot(prev, t), -1.0, 1.0));
    prev = t;
  }
  return turning;
}

TEST(Interpolate, PassesThroughItsPoints) {
  const std::vector<Vec3> pts = {{0, 0, 0}, {50, 30, 0}, {120, 35, 10}, {160, -20, 20}, {250, 0, 0}, {260, 40, 5}};
  for (auto method : {Parameterization::ChordLength, Parameterization::Centripetal, Parameterization::Uniform})
    for (int degree : {1, 2, 3, 5}) {
      auto c = interpolate(pts, {.degree = degree, .parameterization = method});
      ASSERT_TRUE(c) << c.error().message;
      ASSERT_TRUE(validate(*c));
      const std::vector<double> t = parameterize(pts, method);
      for (std::size_t k = 0; k < pts.size(); ++k) EXPECT_LE(glm::length(evaluate(*c, t[k]) - pts[k]), 1e-10);
    }
}

TEST(Interpolate, HonoursEndTangents) {
  const std::vector<Vec3> pts = {{0, 0, 0}, {50, 30, 0}, {120, 35, 10}, {160, -20, 20}};
  auto c = interpolate(pts, {.degree = 3, .start_tangent = Vec3(0, 1, 0), .end_tangent = Vec3(1, 0, 1)});
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->count(), 6);
  EXPECT_NEAR(glm::dot(glm::normalize(derivatives(*c, 0.0).d1), Vec3(0, 1, 0)), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(glm::normalize(derivatives(*c, 1.0).d1), glm::normalize(Vec3(1, 0, 1))), 1.0, 1e-12);
  const std::vector<double> t = parameterize(pts, Parameterization::Centripetal);
  for (std::size_t k = 0; k < pts.size(); ++k) EXPECT_LE(glm::length(evaluate(*c, t[k]) - pts[k]), 1e-10);
}

TEST(Interpolate, TwoClicksGiveALineAndBadInputIsNamed) {
  const std::vector<Vec3> two = {{0, 0, 0}, {10, 0, 0}};
  auto line = interpolate(two);
  ASSERT_TRUE(line);
  EXPECT_EQ(line->degree, 1);
  const std::vector<Vec3> dup = {{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {20, 5, 0}};
  auto bad = interpolate(dup);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("points 1 and 2 coincide"), std::string::npos);
  const std::vector<Vec3> nan = {{0, 0, 0}, {NAN, 0, 0}};
  EXPECT_NE(interpolate(nan).error().message.find("point 1 is not finite"), std::string::npos);
  EXPECT_FALSE(interpolate(std::vector<Vec3>{{1, 2, 3}}));
}

TEST(Approximate, StaysWithinTolerance) {
  for (double tol : {0.05, 0.5, 2.0}) {
    const std::vector<Vec3> pts = sample(84, 0.0, 1);
    auto fit = approximate(pts, {.tolerance = tol});
    ASSERT_TRUE(fit) << fit.error().message;
    EXPECT_LE(fit->max_error, tol);
    for (std::size_t k = 0; k < pts.size(); ++k) EXPECT_LE(closest_point(fit->curve, pts[k]).distance, tol + 1e-9);
    EXPECT_LT(fit->curve.count(), 84);
  }
}

TEST(Approximate, ShakySlowStrokeLosesTheShake) {
  // A slow stroke: 240 Hz for 3 s, 720 samples with 1 mm of 9 Hz hand tremor
  // and 0.1 mm tracker noise; the designer's tolerance is 2 mm.
  const std::vector<Vec3> pts = sample(720, 0.1, 2, 1.0, 3.0);
  auto fit = approximate(pts, {.tolerance = 2.0});
  ASSERT_TRUE(fit);
  EXPECT_LE(fit->max_error, 2.0);
  // Much closer to the intended line than the tremor, and few control points.
  EXPECT_LT(distance_to_swoosh(fit->curve), 1.0);
  EXPECT_LT(fit->curve.count(), 20);
  // It turns about as much as the clean curve does (no zig-zag).
  auto clean = approximate(sample(720, 0.0, 2), {.tolerance = 0.01});
  EXPECT_LT(total_turning(fit->curve), 1.1 * total_turning(clean->curve));
}

TEST(Approximate, FastStrokeWithSparseSamplesIsSmooth) {
  // A fast stroke: 0.2 s at 60 Hz, 12 samples along the 400 mm swoosh.
  const std::vector<Vec3> pts = sample(12, 0.0, 3);
  auto fit = approximate(pts, {.tolerance = 0.5});
  ASSERT_TRUE(fit);
  EXPECT_LE(fit->max_error, 0.5);
  // Between the samples it stays near the intended shape: no overshoot loops.
  EXPECT_LT(distance_to_swoosh(fit->curve), 5.0);
  EXPECT_LT(total_turning(fit->curve), 1.15 * total_turning(*interpolate(sample(200, 0.0, 3))));
}

TEST(Approximate, RejectsBadSamples) {
  std::vector<Vec3> pts = sample(10, 0.0, 1);
  pts[4].z = INFINITY;
  EXPECT_NE(approximate(pts).error().message.find("sample 4 is not finite"), std::string::npos);
  const std::vector<Vec3> same(5, Vec3(1, 2, 3));
  EXPECT_FALSE(approximate(same));
  EXPECT_FALSE(approximate(sample(10, 0.0, 1), {.tolerance = 0.0}));
}

TEST(StrokeFitter, CostPerSampleIsBoundedAndOldControlPointsFreeze) {
  StrokeFitter fitter;
  const std::vector<Vec3> pts = sample(2000, 0.3, 5);
  int max_samples = 0, max_unknowns = 0;
  std::vector<Vec3> frozen_snapshot;
  int frozen_at_snapshot = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    fitter.add_sample(pts[k]);
    if (!fitter.has_curve()) continue;
    ASSERT_TRUE(validate(fitter.curve())) << k;
    if (k > 200) {
      max_samples = std::max(max_samples, fitter.last_update_samples());
      max_unknowns = std::max(max_unknowns, fitter.last_update_unknowns());
    }
    if (k == 1000) {
      frozen_at_snapshot = fitter.frozen_control_points();
      frozen_snapshot.assign(fitter.curve().points.begin(), fitter.curve().points.begin() + frozen_at_snapshot);
    }
  }
  // The window holds at most (window_spans + degree + 1) spans of samples.
  const StrokeFitterOptions o;
  EXPECT_LE(max_unknowns, o.window_spans + o.degree);
  const double window_mm = (o.window_spans + o.degree + 1) * o.knot_spacing;
  EXPECT_LE(max_samples, static_cast<int>(window_mm / (400.0 / 2000.0)) + 2);
  ASSERT_GT(frozen_at_snapshot, 10);
  for (int i = 0; i < frozen_at_snapshot; ++i)
    EXPECT_EQ(fitter.curve().points[static_cast<std::size_t>(i)], frozen_snapshot[static_cast<std::size_t>(i)]);
  // The live curve follows the pen: ends on the samples, body near the shape.
  EXPECT_EQ(evaluate(fitter.curve(), fitter.curve().domain().hi), pts.back());
  EXPECT_LT(distance_to_swoosh(fitter.curve()), 2.0);
}

TEST(StrokeFitter, DropsRepeatedAndInvalidSamples) {
  StrokeFitter fitter;
  EXPECT_TRUE(fitter.add_sample({0, 0, 0}));
  EXPECT_FALSE(fitter.add_sample({0.1, 0, 0}));  // inside min_sample_spacing
  EXPECT_FALSE(fitter.add_sample({NAN, 0, 0}));
  EXPECT_FALSE(fitter.has_curve());
  EXPECT_TRUE(fitter.add_sample({5, 0, 0}));
  ASSERT_TRUE(fitter.has_curve());
  EXPECT_TRUE(validate(fitter.curve()));
  EXPECT_NEAR(glm::length(evaluate(fitter.curve(), fitter.curve().domain().lo + 2.5) - Vec3(2.5, 0, 0)), 0.0, 1e-9);
}

// A helix of n clicked points, 2 mm apart along it (issue 19 item 13: 5,000
// points took over a minute with the dense solve).
std::vector<Vec3> helix(int n) {
  std::vector<Vec3> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 0.02 * k;
    pts.emplace_back(100.0 * std::cos(a), 100.0 * std::sin(a), 0.5 * k);
  }
  return pts;
}

TEST(Interpolate, ThousandsOfPointsAreSolvedBandedAndPassThroughEveryPoint) {
  const std::vector<Vec3> pts = helix(5000);
  for (int degree : {1, 3, 5}) {
    auto c = interpolate(pts, {.degree = degree});
    ASSERT_TRUE(c) << c.error().message;
    ASSERT_TRUE(validate(*c));
    EXPECT_EQ(c->count(), 5000);
    const std::vector<double> t = parameterize(pts, Parameterization::Centripetal);
    double worst = 0.0;
    for (std::size_t k = 0; k < pts.size(); ++k) worst = std::max(worst, glm::length(evaluate(*c, t[k]) - pts[k]));
    EXPECT_LE(worst, 1e-9 * 2500.0) << "degree " << degree;  // relative to the helix's size
  }
  // With end tangents (rows off the band's diagonal): still exact.
  auto c = interpolate(helix(2000), {.start_tangent = Vec3(0, 1, 0), .end_tangent = Vec3(0, 0, 1)});
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->count(), 2002);
  EXPECT_NEAR(glm::dot(glm::normalize(derivatives(*c, 0.0).d1), Vec3(0, 1, 0)), 1.0, 1e-9);
  EXPECT_NEAR(glm::dot(glm::normalize(derivatives(*c, 1.0).d1), Vec3(0, 0, 1)), 1.0, 1e-9);
}

TEST(Interpolate, DegreeAboveTheKernelsIsRefusedByName) {
  auto c = interpolate(helix(40), {.degree = 16});
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("degree must be in [1, 15], got 16"), std::string::npos) << c.error().message;
  EXPECT_TRUE(interpolate(helix(40), {.degree = 15}));
}

TEST(Approximate, TwentyThousandSamplesAtATightToleranceAreBandedToo) {
  const std::vector<Vec3> pts = sample(20000, 0.05, 7, 0.5, 60.0);
  auto fit = approximate(pts, {.tolerance = 1e-3});
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_TRUE(validate(fit->curve));
  EXPECT_GT(fit->curve.count(), 1000);
  EXPECT_LE(fit->max_error, 0.05);  // the best it can: near interpolation of the noise
  auto bad = approximate(pts, {.tolerance = std::numeric_limits<double>::infinity()});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("tolerance must be positive and finite"), std::string::npos);
}

}  // namespace
}  // namespace spatial::geom
