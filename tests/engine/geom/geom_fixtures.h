#pragma once
// Shared shapes and random inputs for the geometry kernel's tests.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::geom::testing {

// The 9-point rational quadratic full circle of radius r in the XY plane.
inline NurbsCurve circle(double r, const Vec3& centre = Vec3(0.0)) {
  const double s = std::sqrt(0.5);
  NurbsCurve c;
  c.degree = 2;
  c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  const double xy[9][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
  for (auto& p : xy) c.points.push_back(centre + Vec3(r * p[0], r * p[1], 0.0));
  c.weights = {1, s, 1, s, 1, s, 1, s, 1};
  return c;
}

// A sphere of radius r as the circle's upper-and-lower half revolved about Z
// (degree 2 x 2, 5 x 9 control points).
inline NurbsSurface sphere(double r) {
  const double s = std::sqrt(0.5);
  // Half circle in the XZ plane from the south pole to the north pole.
  const double half[5][2] = {{0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}};
  const double hw[5] = {1, s, 1, s, 1};
  const NurbsCurve ring = circle(1.0);
  NurbsSurface out;
  out.degree_u = 2;
  out.degree_v = 2;
  out.knots_u = {0, 0, 0, 0.5, 0.5, 1, 1, 1};
  out.knots_v = ring.knots;
  out.count_u = 5;
  out.count_v = 9;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 9; ++j) {
      const Vec3 rp = ring.points[static_cast<std::size_t>(j)];
      out.points.push_back(Vec3(r * half[i][0] * rp.x, r * half[i][0] * rp.y, r * half[i][1]));
      out.weights.push_back(hw[i] * ring.weights[static_cast<std::size_t>(j)]);
    }
  return out;
}

// Random clamped knots on [lo, hi] for `count` points of degree p, with some
// repeated interior knots.
inline std::vector<double> random_knots(std::mt19937& rng, int p, int count, double lo, double hi) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> interior;
  const int n_interior = count - p - 1;
  while (static_cast<int>(interior.size()) < n_interior) {
    const double k = lo + (hi - lo) * (0.05 + 0.9 * unit(rng));
    const int times =
        std::min<int>(n_interior - static_cast<int>(interior.size()), unit(rng) < 0.2 ? std::min(p, 2) : 1);
    for (int t = 0; t < times; ++t) interior.push_back(k);
  }
  std::sort(interior.begin(), interior.end());
  std::vector<double> knots(static_cast<std::size_t>(p + 1), lo);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), static_cast<std::size_t>(p + 1), hi);
  return knots;
}

inline NurbsCurve random_curve(std::mt19937& rng, int p, int count, bool rational, double lo = 0.0, double hi = 1.0) {
  std::uniform_real_distribution<double> coord(-100.0, 100.0), w(0.3, 3.0);
  NurbsCurve c;
  c.degree = p;
  c.knots = random_knots(rng, p, count, lo, hi);
  for (int i = 0; i < count; ++i) c.points.emplace_back(coord(rng), coord(rng), coord(rng));
  if (rational)
    for (int i = 0; i < count; ++i) c.weights.push_back(w(rng));
  return c;
}

inline NurbsSurface random_surface(std::mt19937& rng, int p, int q, int cu, int cv, bool rational) {
  std::uniform_real_distribution<double> coord(-100.0, 100.0), w(0.3, 3.0);
  NurbsSurface s;
  s.degree_u = p;
  s.degree_v = q;
  s.count_u = cu;
  s.count_v = cv;
  s.knots_u = random_knots(rng, p, cu, 0.0, 1.0);
  s.knots_v = random_knots(rng, q, cv, -2.0, 3.0);
  for (int k = 0; k < cu * cv; ++k) s.points.emplace_back(coord(rng), coord(rng), coord(rng));
  if (rational)
    for (int k = 0; k < cu * cv; ++k) s.weights.push_back(w(rng));
  return s;
}

inline double max_distance_between(const NurbsCurve& a, const NurbsCurve& b, int samples = 257) {
  const Domain d = a.domain();
  double worst = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double u = d.lo + (d.hi - d.lo) * k / (samples - 1);
    worst = std::max(worst, glm::length(evaluate(a, u) - evaluate(b, u)));
  }
  return worst;
}

}  // namespace spatial::geom::testing
