#include "engine/geom/surface_construct.h"

#include <gtest/gtest.h>

#include <numbers>

#include "engine/geom/curve_edit.h"
#include "engine/geom/fit.h"
#include "geom_fixtures.h"

namespace spatial::geom {
namespace {

using testing::circle;

NurbsCurve line(const Vec3& a, const Vec3& b, int degree = 1) {
  std::vector<Vec3> pts;
  for (int i = 0; i <= degree; ++i) pts.push_back(a + (b - a) * (static_cast<double>(i) / degree));
  return make_clamped_curve(degree, pts);
}

template <class F>
void for_grid(const NurbsSurface& s, int n, F&& f) {
  const Domain du = s.domain_u(), dv = s.domain_v();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = du.lo + (du.hi - du.lo) * i / n, v = dv.lo + (dv.hi - dv.lo) * j / n;
      f(u, v, evaluate(s, u, v));
    }
}

TEST(Ruled, BetweenACircleAndALargerCircleIsACone) {
  const NurbsCurve a = circle(50.0), b = circle(100.0, Vec3(0, 0, 80));
  auto s = ruled_surface(a, b);
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_TRUE(validate(*s));
  for_grid(*s, 40, [](double, double v, const Vec3& p) {
    EXPECT_NEAR(p.z, 80.0 * v, 1e-10);
    EXPECT_NEAR(std::hypot(p.x, p.y), 50.0 + 50.0 * v, 1e-10);
  });
}

TEST(Ruled, CurvesOfDifferentDegreesAndKnots) {
  const NurbsCurve a = line({0, 0, 0}, {100, 0, 0}, 1);
  const NurbsCurve b = insert_knot(line({0, 50, 10}, {100, 50, 10}, 3), 0.3);
  auto s = ruled_surface(a, b);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->degree_u, 3);
  for_grid(*s, 20, [](double u, double v, const Vec3& p) {
    EXPECT_NEAR(p.x, 100.0 * u, 1e-10);
    EXPECT_NEAR(p.y, 50.0 * v, 1e-10);
  });
}

TEST(Loft, ThroughCirclesIsASurfaceOfRevolution) {
  // Circles of radius r(z) = 60 + 20 sin(z / 40) at five heights: the skin
  // passes through each exactly and stays a surface of revolution.
  std::vector<NurbsCurve> sections;
  for (int k = 0; k < 5; ++k) {
    const double z = 30.0 * k;
    sections.push_back(circle(60.0 + 20.0 * std::sin(z / 40.0), Vec3(0, 0, z)));
  }
  sections[2] = elevate_degree(sections[2], 1);  // an incompatible section on purpose
  auto lofted = loft(sections, {.degree_v = 3});
  ASSERT_TRUE(lofted) << lofted.error().message;
  ASSERT_TRUE(validate(lofted->surface));
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i <= 40; ++i) {
      const Vec3 p = evaluate(lofted->surface, i / 40.0, lofted->section_params[static_cast<std::size_t>(k)]);
      EXPECT_NEAR(p.z, 30.0 * k, 1e-9);
      EXPECT_NEAR(std::hypot(p.x, p.y), 60.0 + 20.0 * std::sin(30.0 * k / 40.0), 1e-9);
    }
  // Between sections: still round (same radius all around at each height).
  for (double v : {0.1, 0.37, 0.8}) {
    const double r0 = std::hypot(evaluate(lofted->surface, 0.0, v).x, evaluate(lofted->surface, 0.0, v).y);
    for (int i = 0; i <= 40; ++i) {
      const Vec3 p = evaluate(lofted->surface, i / 40.0, v);
      EXPECT_NEAR(std::hypot(p.x, p.y), r0, 1e-9);
    }
  }
}

TEST(Loft, ReportsCoincidentSectionsAndTooFewCurves) {
  const NurbsCurve a = circle(10.0);
  const NurbsCurve curves[] = {a, a};
  auto bad = loft(curves);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("sections 0 and 1 coincide"), std::string::npos);
  EXPECT_FALSE(loft(std::span<const NurbsCurve>(curves, 1)));
}

TEST(Sweep, CircleAlongAStraightPathIsACylinder) {
  const NurbsCurve profile = circle(20.0);                  // in the XY plane at the origin
  const NurbsCurve path = line({0, 0, 0}, {0, 0, 150}, 3);  // along +Z
  auto s = sweep(profile, path);
  ASSERT_TRUE(s) << s.error().message;
  for_grid(*s, 30, [](double, double v, const Vec3& p) {
    EXPECT_NEAR(std::hypot(p.x, p.y), 20.0, 1e-9);
    EXPECT_NEAR(p.z, 150.0 * v, 1e-9);
  });
}

TEST(Sweep, AlongAPathInAPlaneKeepsEveryProfilePointAtItsDistanceFromThatPlane) {
  // The demo's hood: a section from the car's centre plane (x = -30) out to
  // the side silhouette (in the plane x = 150), swept along the silhouette.
  // Frames carried along a planar path keep their binormal, the plane's
  // normal, so the hood's edge stays on the centre plane and meets its mirror
  // twin there. (The demo's white crack along that seam came from its input:
  // the section clicked 1.06 mm off the centre plane and a silhouette 0.7 mm
  // out of its plane, which the frames follow.)
  std::vector<Vec3> silhouette;
  const double yz[7][2] = {{-440, -150}, {-300, -100}, {-160, -82}, {-20, 24}, {200, 20}, {340, -55}, {430, -70}};
  for (const auto& p : yz) silhouette.emplace_back(150.0, p[0], p[1]);
  const std::vector<Vec3> section{{-30, -440, -128}, {40, -440, -132}, {100, -440, -140}, {150, -440, -150}};
  auto path = interpolate(silhouette, {.degree = 3});
  auto profile = interpolate(section, {.degree = 3});
  ASSERT_TRUE(path && profile);
  auto s = sweep(*profile, *path);
  ASSERT_TRUE(s) << s.error().message;
  for (int i = 0; i <= 10; ++i) {
    const double x = evaluate(*profile, i / 10.0).x;
    for (int k = 0; k <= 200; ++k) EXPECT_NEAR(evaluate(*s, i / 10.0, k / 200.0).x, x, 1e-9) << i << " " << k;
  }
}

TEST(Sweep, CircleAlongAQuarterArcIsATorusPiece) {
  // Path: a quarter circle of radius 200 in the XZ plane, starting at the
  // origin heading +Z. Profile: a circle of radius 20 around the start, in the
  // plane normal to the path (XY).
  NurbsCurve path;
  path.degree = 2;
  path.knots = {0, 0, 0, 1, 1, 1};
  path.points = {{0, 0, 0}, {0, 0, 200}, {200, 0, 200}};
  path.weights = {1, std::sqrt(0.5), 1};
  const NurbsCurve profile = circle(20.0);
  auto s = sweep(profile, path, {.sections = 33});
  ASSERT_TRUE(s) << s.error().message;
  // Every point lies on the torus: distance 20 from the path's circle
  // (centre (200, 0, 0), radius 200, in the XZ plane).
  double worst = 0.0;
  for_grid(*s, 40, [&](double, double, const Vec3& p) {
    const Vec3 rel = p - Vec3(200, 0, 0);
    const double ring = std::hypot(rel.x, rel.z) - 200.0;
    worst = std::max(worst, std::abs(std::hypot(ring, rel.y) - 20.0));
  });
  EXPECT_LT(worst, 1e-3);  // sections every 2.8 degrees, cubic skinning between them
}

TEST(RotationMinimizingFrames, DoNotTwistAlongAHelix) {
  // On a helix the RMF's rotation about the tangent is minimal: consecutive
  // normals differ only by the tangent's turning.
  std::vector<Vec3> pts;
  for (int k = 0; k <= 40; ++k) pts.emplace_back(50 * std::cos(k * 0.3), 50 * std::sin(k * 0.3), 4.0 * k);
  auto helix = interpolate(pts);
  ASSERT_TRUE(helix);
  std::vector<double> t;
  for (int k = 0; k <= 400; ++k) t.push_back(k / 400.0);
  const auto frames = rotation_minimizing_frames(*helix, t, Vec3(0, 0, 1));
  for (std::size_t k = 1; k < frames.size(); ++k) {
    EXPECT_NEAR(glm::dot(frames[k].normal, frames[k].tangent), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(frames[k].normal), 1.0, 1e-12);
    // The normal's change has no component along the binormal beyond second
    // order; a Frenet frame here would twist by the torsion, about 7.7e-3 per step.
    const Vec3 dn = frames[k].normal - frames[k - 1].normal;
    EXPECT_LT(std::abs(glm::dot(dn, frames[k].binormal)), 1e-3);
  }
}

TEST(TType, ProfileSlidAlongACrossingRail) {
  // Profile: an arch in the YZ plane; rail: a gentle curve along X crossing its top.
  auto profile = interpolate(std::vector<Vec3>{{0, -100, 0}, {0, -60, 50}, {0, 0, 70}, {0, 60, 50}, {0, 100, 0}});
  auto rail = interpolate(std::vector<Vec3>{{-150, 0, 75}, {0, 0, 70}, {150, 0, 60}, {300, 0, 40}});
  ASSERT_TRUE(profile && rail);
  auto s = t_type_surface(*profile, *rail);
  ASSERT_TRUE(s) << s.error().message;
  // S(u, v) = profile(u) + rail(v) - X with X = (0, 0, 70).
  for_grid(*s, 25, [&](double u, double v, const Vec3& p) {
    EXPECT_LE(glm::length(p - (evaluate(*profile, u) + evaluate(*rail, v) - Vec3(0, 0, 70))), 1e-8);
  });
}

TEST(TType, RefusesCurvesThatDoNotCross) {
  const NurbsCurve a = line({0, -100, 0}, {0, 100, 0});
  const NurbsCurve b = line({-100, 0, 30}, {100, 0, 30});
  auto s = t_type_surface(a, b);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("do not cross (closest 30 mm apart"), std::string::npos) << s.error().message;
  EXPECT_TRUE(t_type_surface(a, b, {.crossing_tolerance = 31.0}));
  EXPECT_FALSE(t_type_surface(circle(10.0), circle(10.0)));  // both rational
}

TEST(TType, RationalProfileIsExact) {
  // A circular profile in the YZ plane slid along a straight rail through its rim: a cylinder.
  NurbsCurve profile = circle(40.0);
  profile = transform(profile, glm::dmat4(glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(1, 0, 0, 0),
                                          glm::dvec4(0, 0, 0, 1)));
  const NurbsCurve rail = line({0, 40, 0}, {200, 40, 0}, 2);
  auto s = t_type_surface(profile, rail);
  ASSERT_TRUE(s) << s.error().message;
  for_grid(*s, 30, [](double, double v, const Vec3& p) {
    EXPECT_NEAR(std::hypot(p.y, p.z), 40.0, 1e-10);
    EXPECT_NEAR(p.x, 200.0 * v, 1e-10);
  });
}

TEST(Coons, FourLinesGiveTheBilinearPatch) {
  const Vec3 p00(0, 0, 0), p10(100, 0, 20), p01(0, 80, -10), p11(100, 80, 50);
  // Given out of order and with mixed directions.
  const NurbsCurve curves[] = {line(p00, p10), line(p01, p11, 2), line(p11, p10, 3), line(p00, p01)};
  auto s = coons_surface(curves);
  ASSERT_TRUE(s) << s.error().message;
  for_grid(*s, 20, [&](double u, double v, const Vec3& p) {
    const Vec3 expect = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + (1 - u) * v * p01 + u * v * p11;
    EXPECT_LE(glm::length(p - expect), 1e-9);
  });
}

TEST(Coons, InterpolatesCurvedBoundaries) {
  auto bottom = interpolate(std::vector<Vec3>{{0, 0, 0}, {50, 0, 20}, {100, 0, 0}});
  auto top = interpolate(std::vector<Vec3>{{0, 100, 0}, {40, 100, -15}, {100, 100, 10}});
  auto left = interpolate(std::vector<Vec3>{{0, 0, 0}, {0, 50, 30}, {0, 100, 0}});
  auto right = interpolate(std::vector<Vec3>{{100, 0, 0}, {100, 40, 5}, {100, 70, 25}, {100, 100, 10}});
  const NurbsCurve curves[] = {*bottom, *right, *top, *left};
  auto s = coons_surface(curves);
  ASSERT_TRUE(s) << s.error().message;
  for (int k = 0; k <= 50; ++k) {
    const double t = k / 50.0;
    EXPECT_LE(glm::length(evaluate(*s, t, 0.0) - evaluate(*bottom, t)), 1e-9);
    EXPECT_LE(glm::length(evaluate(*s, t, 1.0) - evaluate(*top, t)), 1e-9);
    EXPECT_LE(glm::length(evaluate(*s, 0.0, t) - evaluate(*left, t)), 1e-9);
    EXPECT_LE(glm::length(evaluate(*s, 1.0, t) - evaluate(*right, t)), 1e-9);
  }
}

TEST(Coons, RefusesCornersThatDoNotMeet) {
  const NurbsCurve curves[] = {line({0, 0, 0}, {100, 0, 0}), line({100, 0, 0}, {100, 100, 0}),
                               line({100, 100, 0}, {0, 100, 0}), line({0, 103, 0}, {0, 0, 0})};
  auto s = coons_surface(curves);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("corners do not meet"), std::string::npos);
  EXPECT_NE(s.error().message.find("3 mm"), std::string::npos) << s.error().message;
  EXPECT_FALSE(coons_surface(std::span<const NurbsCurve>(curves, 3)));
}

TEST(Extrude, CircleGivesAnExactCylinder) {
  auto s = extrude(circle(30.0), Vec3(0, 0, 60));
  ASSERT_TRUE(s);
  for_grid(*s, 30, [](double, double v, const Vec3& p) {
    EXPECT_NEAR(std::hypot(p.x, p.y), 30.0, 1e-12 * 30);
    EXPECT_NEAR(p.z, 60.0 * v, 1e-12 * 60);
  });
  EXPECT_FALSE(extrude(circle(30.0), Vec3(0.0)));
}

}  // namespace
}  // namespace spatial::geom
