// Surfaces from curves drawn "the other way" (issue 15, item 2): loft, ruled,
// sweep, Coons and T-type orient their inputs before building, so a reversed,
// shuffled or seam-shifted input gives the same surface as a consistent one,
// never a folded bow-tie.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numbers>

#include "engine/geom/curve_edit.h"
#include "engine/geom/curve_query.h"
#include "engine/geom/fit.h"
#include "engine/geom/surface_construct.h"
#include "geom_fixtures.h"

namespace spatial::geom {
namespace {

using testing::circle;

Mat4 rotation_z(double degrees, const Vec3& centre = Vec3(0.0)) {
  const double a = degrees * std::numbers::pi / 180.0;
  Mat4 m(1.0);
  m[0] = Vec4(std::cos(a), std::sin(a), 0, 0);
  m[1] = Vec4(-std::sin(a), std::cos(a), 0, 0);
  m[3] = Vec4(centre - Vec3(m * Vec4(centre, 0.0)), 1.0);
  return m;
}

Mat4 translation(const Vec3& d) {
  Mat4 m(1.0);
  m[3] = Vec4(d, 1.0);
  return m;
}

Vec3 unit_normal(const NurbsSurface& s, double u, double v) { return derivatives(s, u, v).normal(); }

// How `got` compares with `ref` as point sets and orientations: every sample
// of each on an n x n grid is measured to the other surface (the largest
// distance is `distance`), and at each sample of `got` its normal is compared
// with `ref`'s at the nearest point (cosines from `min_cos` to `max_cos`). The
// same surface, not folded: distance ~ 0 and the cosines all near +1 (same
// side) or all near -1 (the other side).
struct Comparison {
  double distance = 0.0;
  double min_cos = 1.0, max_cos = -1.0;
};
Comparison compare(const NurbsSurface& ref, const NurbsSurface& got, int n = 16) {
  Comparison c;
  for (const NurbsSurface* s : {&ref, &got}) {
    const NurbsSurface& other = s == &ref ? got : ref;
    const Domain du = s->domain_u(), dv = s->domain_v();
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double u = du.lo + (du.hi - du.lo) * i / n, v = dv.lo + (dv.hi - dv.lo) * j / n;
        const SurfacePoint near = closest_point(other, evaluate(*s, u, v));
        c.distance = std::max(c.distance, near.distance);
        if (s != &got) continue;
        const Vec3 a = unit_normal(got, u, v), b = unit_normal(ref, near.u, near.v);
        if (glm::length(a) == 0.0 || glm::length(b) == 0.0) continue;  // a degenerate edge (a cone's tip)
        const double cos = glm::dot(a, b);
        c.min_cos = std::min(c.min_cos, cos);
        c.max_cos = std::max(c.max_cos, cos);
      }
  }
  return c;
}

// The same surface, facing the same way as `ref`.
void expect_same(const NurbsSurface& ref, const NurbsSurface& got, double tol, const std::string& what) {
  const Comparison c = compare(ref, got);
  EXPECT_LE(c.distance, tol) << what;
  EXPECT_GT(c.min_cos, 0.99) << what << " (normals from " << c.min_cos << " to " << c.max_cos << ")";
}
// The same surface, facing either way but all of it the same way.
void expect_same_unfolded(const NurbsSurface& ref, const NurbsSurface& got, double tol, const std::string& what,
                          int n = 16) {
  const Comparison c = compare(ref, got, n);
  EXPECT_LE(c.distance, tol) << what;
  EXPECT_TRUE(c.min_cos > 0.99 || c.max_cos < -0.99)
      << what << " (normals from " << c.min_cos << " to " << c.max_cos << ")";
}

NurbsCurve through(std::vector<Vec3> pts, int degree = 3) {
  auto c = interpolate(pts, {.degree = degree});
  EXPECT_TRUE(c) << c.error().message;
  return *c;
}

// Three open arches across X, each a little different.
std::vector<NurbsCurve> arches() {
  return {through({{0, -100, 0}, {0, -60, 45}, {0, 0, 60}, {0, 60, 45}, {0, 100, 0}}),
          through({{100, -90, 10}, {100, -50, 60}, {100, 10, 75}, {100, 90, 10}}),
          through({{220, -110, 0}, {220, -40, 50}, {220, 30, 55}, {220, 70, 40}, {220, 110, 0}})};
}

TEST(OrientedLoft, OpenSectionDrawnTheOtherWayGivesTheSameSurface) {
  const std::vector<NurbsCurve> ok = arches();
  auto ref = loft(ok);
  ASSERT_TRUE(ref) << ref.error().message;
  for (int mask = 1; mask < 8; ++mask) {
    std::vector<NurbsCurve> in = ok;
    for (int k = 0; k < 3; ++k)
      if (mask & (1 << k)) in[static_cast<std::size_t>(k)] = reverse(in[static_cast<std::size_t>(k)]);
    auto got = loft(in);
    ASSERT_TRUE(got) << got.error().message;
    const std::string what = "reversed sections mask " + std::to_string(mask);
    // The first section sets the direction: kept, the surface faces the same way.
    if (mask & 1)
      expect_same_unfolded(ref->surface, got->surface, 1e-6, what);
    else
      expect_same(ref->surface, got->surface, 1e-6, what);
    // Still through every section exactly.
    for (std::size_t k = 0; k < 3; ++k)
      for (int i = 0; i <= 20; ++i) {
        const Vec3 p = evaluate(got->surface, i / 20.0, got->section_params[k]);
        EXPECT_LE(closest_point(ok[k], p).distance, 1e-7) << what << " section " << k;
      }
  }
}

TEST(OrientedRuled, SecondCurveDrawnTheOtherWay) {
  const std::vector<NurbsCurve> a = arches();
  auto ref = ruled_surface(a[0], a[1]);
  auto got = ruled_surface(a[0], reverse(a[1]));
  ASSERT_TRUE(ref && got);
  expect_same(*ref, *got, 1e-9, "ruled, b reversed");
  auto flipped = ruled_surface(reverse(a[0]), a[1]);
  ASSERT_TRUE(flipped);
  expect_same_unfolded(*ref, *flipped, 1e-9, "ruled, a reversed");
}

TEST(OrientedRuled, ClosedCurvesWithOppositeWindingAndAnotherSeamMakeTheCone) {
  const NurbsCurve a = circle(50.0), b = circle(100.0, Vec3(0, 0, 80));
  auto ref = ruled_surface(a, b);
  ASSERT_TRUE(ref);
  for (double turn : {90.0, 180.0, 270.0}) {
    const NurbsCurve other = reverse(transform(b, rotation_z(turn)));
    auto got = ruled_surface(a, other);
    ASSERT_TRUE(got) << got.error().message;
    expect_same(*ref, *got, 1e-9, "cone, b turned " + std::to_string(turn) + " degrees and reversed");
  }
}

// Circles of varying radius up Z (a vase), the loft of closed sections.
std::vector<NurbsCurve> rings() {
  std::vector<NurbsCurve> out;
  for (int k = 0; k < 4; ++k) out.push_back(circle(60.0 + 15.0 * std::sin(k * 1.1), Vec3(0, 0, 40.0 * k)));
  return out;
}

TEST(OrientedLoft, ClosedSectionsWithOppositeWindingAndShiftedSeams) {
  const std::vector<NurbsCurve> ok = rings();
  auto ref = loft(ok);
  ASSERT_TRUE(ref) << ref.error().message;
  // Seams a quarter or half turn off (on one of the circle's knots, so the
  // shifted circle is parametrised exactly as before) and windings reversed.
  {
    std::vector<NurbsCurve> in = ok;
    in[1] = transform(in[1], rotation_z(90.0));
    in[2] = reverse(in[2]);
    in[3] = reverse(transform(in[3], rotation_z(180.0)));
    auto got = loft(in);
    ASSERT_TRUE(got) << got.error().message;
    expect_same(ref->surface, got->surface, 1e-7, "quarter and half turns, reversed");
  }
  // Seams anywhere: the same surface up to the circle's rational
  // parametrisation (up to 0.9 degrees from uniform in angle), which the loft
  // follows: points of the sections matched up to 2 degrees apart, and the
  // sections' v parameters (from the control-point columns) a little
  // different: here 0.6 mm from the surface of revolution; a twist or a fold
  // is tens of mm off.
  for (double turn : {37.0, 151.0, 300.0}) {
    std::vector<NurbsCurve> in = ok;
    in[1] = reverse(transform(in[1], rotation_z(turn)));
    in[2] = transform(in[2], rotation_z(-turn));
    in[3] = reverse(in[3]);
    auto got = loft(in);
    ASSERT_TRUE(got) << got.error().message;
    expect_same(ref->surface, got->surface, 1.0, "turned " + std::to_string(turn) + " degrees");
    // Through every section exactly, closed along every section.
    for (std::size_t k = 0; k < ok.size(); ++k)
      for (int i = 0; i <= 40; ++i) {
        const Vec3 p = evaluate(got->surface, i / 40.0, got->section_params[k]);
        EXPECT_LE(closest_point(ok[k], p).distance, 1e-7) << turn << " section " << k;
      }
    for (int j = 0; j <= 20; ++j)
      EXPECT_LE(glm::length(evaluate(got->surface, 0.0, j / 20.0) - evaluate(got->surface, 1.0, j / 20.0)), 1e-9);
  }
}

// A closed, C2 uniform cubic B-spline on the control polygon (wrapped), the
// polygon taken from `start` on, backwards if asked: the same loop started
// at another knot or run the other way is exactly the same curve shifted or
// reversed in its parameter.
NurbsCurve periodic_loop(const std::vector<Vec3>& polygon, int start, bool backwards) {
  const int m = static_cast<int>(polygon.size());
  NurbsCurve c;
  c.degree = 3;
  for (int i = 0; i < m + 3; ++i) {
    const int k = ((backwards ? start - i : start + i) % m + m) % m;
    c.points.push_back(polygon[static_cast<std::size_t>(k)]);
  }
  for (int i = 0; i < m + 7; ++i) c.knots.push_back(i);
  return c;
}

std::vector<Vec3> egg(double rx, double ry, double z) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 12; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 12.0;
    pts.emplace_back(rx * std::cos(a) * (1.0 + 0.2 * std::sin(a)), ry * std::sin(a), z + 5.0 * std::cos(2 * a));
  }
  return pts;
}

TEST(OrientedLoft, ClosedFreeformSectionsWithOppositeWindingAndShiftedSeams) {
  const std::vector<Vec3> e0 = egg(80, 50, 0), e1 = egg(70, 60, 50), e2 = egg(90, 40, 110);
  const std::vector<NurbsCurve> ok{periodic_loop(e0, 0, false), periodic_loop(e1, 0, false),
                                   periodic_loop(e2, 0, false)};
  for (const NurbsCurve& c : ok) ASSERT_TRUE(is_closed(c) && validate(c));
  auto ref = loft(ok);
  ASSERT_TRUE(ref) << ref.error().message;
  const std::vector<NurbsCurve> in{periodic_loop(e0, 0, false), periodic_loop(e1, 4, true),
                                   periodic_loop(e2, 7, false)};
  auto got = loft(in);
  ASSERT_TRUE(got) << got.error().message;
  // Both lofts restart every section at the same point (the one nearest its
  // predecessor's seam) and run it the same way, so the sections agree as
  // functions; only the knots left where the input's seams were differ, and
  // with them the sections' v parameters (averaged over control-point columns)
  // and the surface between the sections.
  expect_same(ref->surface, got->surface, 0.25, "freeform loops");  // 0.08 mm here; a twist is 50 mm
  for (std::size_t k = 0; k < ok.size(); ++k)
    for (int i = 0; i <= 40; ++i) {
      const Vec3 p = evaluate(got->surface, i / 40.0, got->section_params[k]);
      EXPECT_LE(closest_point(ok[k], p).distance, 1e-7) << k;
    }
}

TEST(OrientSections, RulesForOpenClosedAndNearlyClosedSections) {
  // A U nearly closed (ends 2 mm apart): its ends alone hardly tell the
  // direction; the whole curve does.
  const NurbsCurve u0 = through({{-1, 0, 0}, {-40, 30, 0}, {0, 80, 0}, {40, 30, 0}, {1, 0, 0}});
  const NurbsCurve u1 = transform(u0, translation(Vec3(0, 0, 50)));
  EXPECT_FALSE(is_closed(u0));
  const NurbsCurve pair[] = {u0, reverse(u1)};
  const std::vector<NurbsCurve> out = orient_sections(pair);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_LE(glm::length(evaluate(out[1], 0.3) - evaluate(u1, 0.3)), 1e-9);
  // The first section is never touched; a consistent input comes back as it was.
  const NurbsCurve same[] = {u0, u1};
  const std::vector<NurbsCurve> kept = orient_sections(same);
  EXPECT_EQ(kept[0].points, u0.points);
  EXPECT_EQ(kept[1].points, u1.points);
  EXPECT_EQ(kept[1].knots, u1.knots);
  const std::vector<NurbsCurve> vase = rings();
  const std::vector<NurbsCurve> rings_kept = orient_sections(vase);
  for (std::size_t k = 0; k < vase.size(); ++k) EXPECT_EQ(rings_kept[k].points, vase[k].points);
}

TEST(MoveSeam, SameCurveStartingElsewhere) {
  const NurbsCurve c = circle(40.0, Vec3(5, 6, 7));
  ASSERT_TRUE(is_closed(c));
  for (double u : {0.1, 0.25, 0.6180339887, 0.99}) {
    auto m = move_seam(c, u);
    ASSERT_TRUE(m) << m.error().message;
    ASSERT_TRUE(validate(*m));
    EXPECT_EQ(m->domain().lo, c.domain().lo);
    EXPECT_EQ(m->domain().hi, c.domain().hi);
    EXPECT_LE(glm::length(evaluate(*m, m->domain().lo) - evaluate(c, u)), 1e-12 * 40);
    EXPECT_LE(glm::length(evaluate(*m, m->domain().hi) - evaluate(c, u)), 1e-12 * 40);
    for (int i = 0; i <= 100; ++i) {
      // Every point of the new curve is on the old one, in the same order.
      const double t = i / 100.0;
      double old = u + t;
      if (old > 1.0) old -= 1.0;
      EXPECT_LE(glm::length(evaluate(*m, t) - evaluate(c, old)), 1e-10) << u << " " << t;
    }
  }
  EXPECT_FALSE(move_seam(through({{0, 0, 0}, {10, 5, 0}, {20, 0, 0}}), 0.5));  // open
}

TEST(OrientedSweep, PathDrawnFromTheFarEnd) {
  // The profile sits at one end of the path; a path drawn from the other end
  // is turned round, so the profile is carried from where it is.
  const NurbsCurve profile = circle(20.0);
  const NurbsCurve path = through({{0, 0, 0}, {0, 10, 60}, {30, 10, 120}, {80, 0, 160}});
  auto ref = sweep(profile, path);
  auto got = sweep(profile, reverse(path));
  ASSERT_TRUE(ref && got);
  expect_same(*ref, *got, 1e-9, "sweep, path reversed");
  // And the surface starts at the profile.
  for (int i = 0; i <= 20; ++i) EXPECT_LE(closest_point(profile, evaluate(*got, i / 20.0, 0.0)).distance, 1e-9);
  // An open profile drawn the other way: the same surface, facing the other way.
  const NurbsCurve spoke = through({{0, 0, 0}, {20, 0, 5}, {40, 0, 0}});
  auto a = sweep(spoke, path), b = sweep(reverse(spoke), reverse(path));
  ASSERT_TRUE(a && b);
  expect_same_unfolded(*a, *b, 1e-9, "sweep, profile and path reversed");
}

// A curved quadrilateral patch in space.
std::array<NurbsCurve, 4> boundaries() {
  const Vec3 a(0, 0, 0), b(200, 0, 0), c(210, 150, 0), d(-10, 140, 0);
  return {through({a, {70, -25, 10}, {140, -20, 0}, b}), through({b, {225, 50, 40}, {222, 110, 20}, c}),
          through({c, {140, 165, 30}, {60, 160, 40}, d}), through({d, {5, 90, 0}, {8, 40, 0}, a})};
}

TEST(OrientedCoons, BoundariesInAnyOrderAndDirection) {
  const std::array<NurbsCurve, 4> ok = boundaries();
  auto ref = coons_surface(ok);
  ASSERT_TRUE(ref) << ref.error().message;
  std::array<int, 4> order{0, 1, 2, 3};
  int tried = 0;
  do {
    for (int mask = 0; mask < 16; ++mask) {
      std::array<NurbsCurve, 4> in;
      for (std::size_t k = 0; k < 4; ++k) {
        in[k] = ok[static_cast<std::size_t>(order[k])];
        if (mask & (1 << k)) in[k] = reverse(in[k]);
      }
      auto got = coons_surface(in);
      ASSERT_TRUE(got) << got.error().message;
      const std::string what = "order " + std::to_string(order[0]) + std::to_string(order[1]) +
                               std::to_string(order[2]) + std::to_string(order[3]) + " mask " + std::to_string(mask);
      expect_same_unfolded(*ref, *got, 1e-6, what, 6);
      ++tried;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(tried, 24 * 16);
}

TEST(OrientedCoons, AShortBoundaryNearTheCornersStillChainsRight) {
  // A near-triangle: the right boundary is 0.4 mm long and misses both its
  // corners by 0.15 mm, and the top starts 0.1 mm from the bottom's end. The
  // nearest free end from the bottom's end is the top's start, the wrong
  // curve (chaining by nearest ends then finds no loop); the whole loop decides.
  const NurbsCurve bottom = through({{0, 0, 0}, {50, -5, 0}, {100, 0, 0}});
  const NurbsCurve right = through({{100, -0.15, 0}, {100.1, 0.05, 0}, {100, 0.25, 0}});
  const NurbsCurve top = through({{100, 0.1, 0}, {50, 60, 5}, {0, 100, 0}});
  const NurbsCurve left = through({{0, 100, 0}, {-5, 50, 0}, {0, 0, 0}});
  const NurbsCurve curves[] = {bottom, top, left, right};
  auto s = coons_surface(curves);
  ASSERT_TRUE(s) << s.error().message;
  // The loop runs bottom, right, top, left: the right boundary is u = 1, the top v = 1.
  for (int k = 0; k <= 10; ++k) {
    EXPECT_LE(closest_point(right, evaluate(*s, 1.0, k / 10.0)).distance, 0.2) << k;
    EXPECT_LE(closest_point(top, evaluate(*s, k / 10.0, 1.0)).distance, 0.2) << k;
  }
}

TEST(OrientedCoons, AGapIsNamedInMillimetres) {
  std::array<NurbsCurve, 4> c = boundaries();
  c[2] = transform(c[2], translation(Vec3(0, 0, 4)));  // 4 mm off at both of its ends
  const NurbsCurve shuffled[] = {c[3], reverse(c[1]), c[0], reverse(c[2])};
  auto s = coons_surface(shuffled);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("corners do not meet"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("4 mm"), std::string::npos) << s.error().message;
}

TEST(OrientedTType, EitherCurveDrawnEitherWayGivesTheSameSurface) {
  // S(u, v) = profile(u) + rail(v) - X is a tensor product: reversing a curve
  // only reverses a parameter, it cannot fold the patch.
  const NurbsCurve profile = through({{0, -100, 0}, {0, -60, 50}, {0, 0, 70}, {0, 60, 50}, {0, 100, 0}});
  const NurbsCurve rail = through({{-150, 0, 75}, {0, 0, 70}, {150, 0, 60}, {300, 0, 40}});
  auto ref = t_type_surface(profile, rail);
  ASSERT_TRUE(ref);
  for (int mask = 1; mask < 4; ++mask) {
    auto got = t_type_surface(mask & 1 ? reverse(profile) : profile, mask & 2 ? reverse(rail) : rail);
    ASSERT_TRUE(got);
    expect_same_unfolded(*ref, *got, 1e-8, "T-type mask " + std::to_string(mask));
  }
}

}  // namespace
}  // namespace spatial::geom
