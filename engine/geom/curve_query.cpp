#include "engine/geom/curve_query.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace spatial::geom {

namespace {

constexpr std::array<double, 8> kGaussX = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                           -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                           0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGaussW = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                           0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                           0.2223810344533745, 0.1012285362903763};

double gauss(const NurbsCurve& c, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  std::array<Vec3, 2> d{};
  for (std::size_t i = 0; i < kGaussX.size(); ++i) {
    derivatives(c, mid + half * kGaussX[i], 1, d);
    sum += kGaussW[i] * glm::length(d[1]);
  }
  return sum * half;
}

double adaptive_length(const NurbsCurve& c, double a, double b, double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss(c, a, m), right = gauss(c, m, b);
  if (depth <= 0 || std::abs(left + right - whole) <= tol * std::max(whole, 1e-300)) return left + right;
  return adaptive_length(c, a, m, left, tol, depth - 1) + adaptive_length(c, m, b, right, tol, depth - 1);
}

}  // namespace

std::vector<double> breakpoints(std::span<const double> knots, int degree) {
  const Domain d = knot_domain(knots, degree);
  std::vector<double> out;
  for (double k : knots)
    if (k >= d.lo && k <= d.hi && (out.empty() || k != out.back())) out.push_back(k);
  return out;
}

Box3 control_box(const NurbsCurve& c) {
  Box3 b;
  for (const Vec3& p : c.points) b.add(p);
  return b;
}

Box3 control_box(const NurbsSurface& s) {
  Box3 b;
  for (const Vec3& p : s.points) b.add(p);
  return b;
}

Box3 tight_box(const NurbsCurve& c) {
  Box3 box;
  const std::vector<double> br = breakpoints(c.knots, c.degree);
  const int per_span = 4 * (c.degree + 1);
  std::array<Vec3, 2> d{}, e{};
  for (std::size_t s = 0; s + 1 < br.size(); ++s) {
    const double a = br[s], b = br[s + 1];
    double prev_u = a;
    derivatives(c, a, 1, d);
    box.add(d[0]);
    Vec3 prev_d = d[1];
    for (int k = 1; k <= per_span; ++k) {
      const double u = a + (b - a) * k / per_span;
      derivatives(c, u, 1, d);
      box.add(d[0]);
      for (int axis = 0; axis < 3; ++axis) {
        if ((prev_d[axis] > 0.0) == (d[1][axis] > 0.0)) continue;
        // A coordinate extremum in (prev_u, u): bisect on the derivative's sign.
        double lo = prev_u, hi = u;
        const bool lo_positive = prev_d[axis] > 0.0;
        for (int it = 0; it < 60 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
          const double mid = 0.5 * (lo + hi);
          derivatives(c, mid, 1, e);
          ((e[1][axis] > 0.0) == lo_positive ? lo : hi) = mid;
        }
        box.add(evaluate(c, 0.5 * (lo + hi)));
      }
      prev_u = u;
      prev_d = d[1];
    }
  }
  return box;
}

double arc_length(const NurbsCurve& c, double u0, double u1, double rel_tol) {
  u0 = clamp_to_domain(c.knots, c.degree, u0);
  u1 = clamp_to_domain(c.knots, c.degree, u1);
  if (u1 < u0) std::swap(u0, u1);
  double total = 0.0;
  const std::vector<double> br = breakpoints(c.knots, c.degree);
  for (std::size_t s = 0; s + 1 < br.size(); ++s) {
    const double a = std::max(br[s], u0), b = std::min(br[s + 1], u1);
    if (b <= a) continue;
    total += adaptive_length(c, a, b, gauss(c, a, b), rel_tol, 20);
  }
  return total;
}

double arc_length(const NurbsCurve& c) {
  const Domain d = c.domain();
  return arc_length(c, d.lo, d.hi);
}

double curvature(const NurbsCurve& c, double u) {
  const CurveDerivatives d = derivatives(c, u);
  const double speed = glm::length(d.d1);
  if (speed == 0.0) return 0.0;
  return glm::length(glm::cross(d.d1, d.d2)) / (speed * speed * speed);
}

CurvePoint closest_point(const NurbsCurve& c, const Vec3& target) {
  // Samples over every span.
  const std::vector<double> br = breakpoints(c.knots, c.degree);
  const int per_span = 4 * (c.degree + 1);
  std::vector<double> us;
  for (std::size_t s = 0; s + 1 < br.size(); ++s)
    for (int k = 0; k < per_span; ++k) us.push_back(br[s] + (br[s + 1] - br[s]) * k / per_span);
  us.push_back(br.back());
  std::vector<double> dist(us.size());
  for (std::size_t i = 0; i < us.size(); ++i) dist[i] = glm::length(evaluate(c, us[i]) - target);

  CurvePoint best;
  best.distance = std::numeric_limits<double>::infinity();
  auto consider = [&](double u) {
    const Vec3 p = evaluate(c, u);
    const double dd = glm::length(p - target);
    if (dd < best.distance) best = {u, p, dd};
  };
  consider(us.front());
  consider(us.back());
  // Polish each sampled local minimum inside its bracket [us[i-1], us[i+1]].
  const double scale = std::max(1.0, std::abs(br.back()) + std::abs(br.front()));
  for (std::size_t i = 0; i < us.size(); ++i) {
    const bool local_min = (i == 0 || dist[i] <= dist[i - 1]) && (i + 1 == us.size() || dist[i] <= dist[i + 1]);
    if (!local_min) continue;
    double lo = us[i == 0 ? 0 : i - 1], hi = us[std::min(i + 1, us.size() - 1)];
    double u = us[i];
    std::array<Vec3, 3> d{};
    // f(u) = (C - P) . C'; f(lo) <= 0 <= f(hi) around a minimum.
    for (int it = 0; it < 50; ++it) {
      derivatives(c, u, 2, d);
      const Vec3 r = d[0] - target;
      const double f = glm::dot(r, d[1]);
      const double df = glm::dot(d[1], d[1]) + glm::dot(r, d[2]);
      if (f < 0.0)
        lo = u;
      else
        hi = u;
      double next = (df > 0.0) ? u - f / df : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: stay in the bracket
      if (std::abs(next - u) <= 1e-15 * scale) {
        u = next;
        break;
      }
      u = next;
      if (hi - lo <= 1e-15 * scale) break;
    }
    consider(u);
  }
  return best;
}

SurfacePoint closest_point(const NurbsSurface& s, const Vec3& target) {
  const std::vector<double> bu = breakpoints(s.knots_u, s.degree_u), bv = breakpoints(s.knots_v, s.degree_v);
  auto samples = [](const std::vector<double>& br, int per) {
    std::vector<double> out;
    for (std::size_t k = 0; k + 1 < br.size(); ++k)
      for (int i = 0; i < per; ++i) out.push_back(br[k] + (br[k + 1] - br[k]) * i / per);
    out.push_back(br.back());
    return out;
  };
  const std::vector<double> us = samples(bu, 2 * (s.degree_u + 1)), vs = samples(bv, 2 * (s.degree_v + 1));
  std::vector<Vec3> grid(us.size() * vs.size());
  evaluate_grid(s, us, vs, grid);
  // A few best grid samples as starting points.
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t k = 0; k < grid.size(); ++k) order.emplace_back(glm::length(grid[k] - target), k);
  const std::size_t starts = std::min<std::size_t>(4, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(starts), order.end());
  const Domain du = s.domain_u(), dv = s.domain_v();
  SurfacePoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < starts; ++k) {
    double u = us[order[k].second / vs.size()], v = vs[order[k].second % vs.size()];
    double current = order[k].first;
    for (int it = 0; it < 30; ++it) {
      const SurfaceDerivatives d = derivatives(s, u, v);
      const Vec3 r = d.point - target;
      // Newton on the gradient of |r|^2 / 2.
      const double f = glm::dot(r, d.du), g = glm::dot(r, d.dv);
      const double a = glm::dot(d.du, d.du) + glm::dot(r, d.duu);
      const double b = glm::dot(d.du, d.dv) + glm::dot(r, d.duv);
      const double e = glm::dot(d.dv, d.dv) + glm::dot(r, d.dvv);
      const double det = a * e - b * b;
      double step_u, step_v;
      if (det > 0.0 && a > 0.0) {
        step_u = -(e * f - b * g) / det;
        step_v = -(a * g - b * f) / det;
      } else {  // not convex here: a gradient step scaled by the metric
        step_u = -f / std::max(glm::dot(d.du, d.du), 1e-300);
        step_v = -g / std::max(glm::dot(d.dv, d.dv), 1e-300);
      }
      // Damping: halve until the distance does not grow.
      double t = 1.0;
      bool moved = false;
      for (int h = 0; h < 20; ++h, t *= 0.5) {
        const double nu = std::clamp(u + t * step_u, du.lo, du.hi), nv = std::clamp(v + t * step_v, dv.lo, dv.hi);
        const double nd = glm::length(evaluate(s, nu, nv) - target);
        if (nd <= current) {
          moved = nu != u || nv != v;
          u = nu, v = nv, current = nd;
          break;
        }
      }
      if (!moved ||
          (std::abs(t * step_u) <= 1e-15 * (du.hi - du.lo) && std::abs(t * step_v) <= 1e-15 * (dv.hi - dv.lo)))
        break;
    }
    if (current < best.distance) best = {u, v, evaluate(s, u, v), current};
  }
  return best;
}

}  // namespace spatial::geom
