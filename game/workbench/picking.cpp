#include "game/workbench/picking.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <vector>

#include "engine/geom/curve_query.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::workbench {

double distance_to(const document::Stroke& s, const glm::dvec3& at) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& sample : s.samples) best = std::min(best, glm::distance(sample.position, at));
  return best;
}

double distance_to(const document::Ribbon& r, const glm::dvec3& at) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : r.cage) best = std::min(best, glm::distance(p, at));                        // its edges
  for (const auto& sample : r.samples) best = std::min(best, glm::distance(sample.position, at));  // its middle
  return best;
}

double distance_to(const document::Curve& c, const glm::dvec3& at) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : c.passage) best = std::min(best, glm::distance(p, at));
  if (c.curve.count() > c.curve.degree)
    best = std::min(best, glm::distance(geom::closest_point(c.curve, at).point, at));
  return best;
}

// The surface or one of its control points (which may lie off it, and are grabbed for editing).
double distance_to(const document::Surface& s, const glm::dvec3& at) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : s.surface.points) best = std::min(best, glm::distance(p, at));
  if (s.surface.count_u > s.surface.degree_u && s.surface.count_v > s.surface.degree_v)
    best = std::min(best, glm::distance(geom::closest_point(s.surface, at).point, at));
  return best;
}

// --- along the view ray ---------------------------------------------------------

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNearEye = 1.0;  // mm: what is not this far in front of the eye is not seen

// Of two hits, the one to keep: within the tolerance the nearer along the ray, else the smaller angle.
void keep(RayHit& best, const RayHit& h, const PickRay& ray) {
  const bool in = h.within(ray), best_in = best.within(ray);
  if (in != best_in ? in : (in ? h.depth < best.depth : h.angle < best.angle)) best = h;
}

RayHit nothing() { return {kInf, kInf}; }

template <class Points>
RayHit polyline_hit(const Points& points, const PickRay& ray) {
  RayHit best = nothing();
  if (points.size() == 1) keep(best, ray_hit(points[0], ray), ray);
  for (std::size_t i = 1; i < points.size(); ++i) keep(best, ray_hit(points[i - 1], points[i], ray), ray);
  return best;
}

// Where the ray passes through the triangle (Moller-Trumbore), as a hit at angle 0.
void triangle_hit(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const PickRay& ray, RayHit& best) {
  const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  if (std::abs(det) < 1e-12) return;
  const glm::dvec3 s = ray.origin - a;
  const double u = glm::dot(s, p) / det;
  if (u < 0.0 || u > 1.0) return;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.direction, q) / det;
  if (v < 0.0 || u + v > 1.0) return;
  const double t = glm::dot(e2, q) / det;
  if (t > kNearEye) keep(best, {0.0, t}, ray);
}

std::vector<double> samples(geom::Domain d, int n) {
  std::vector<double> out;
  for (int i = 0; i <= n; ++i) out.push_back(d.lo + (d.hi - d.lo) * double(i) / double(n));
  return out;
}
}  // namespace

glm::dvec3 cyclopean_eye(const input::EyePoints& eyes) { return 0.5 * (eyes.left_mm + eyes.right_mm); }

double view_ray_tolerance(const input::EyePoints& eyes, double pixels, double screen_mm_per_pixel) {
  const double to_screen = std::max(std::abs(cyclopean_eye(eyes).x), 1.0);
  return pixels * screen_mm_per_pixel / to_screen;
}

PickRay ray_through(const glm::dvec3& eye, const glm::dvec3& tip, double tolerance) {
  const glm::dvec3 d = tip - eye;
  const double length = glm::length(d);
  return {eye, length > 0.0 ? d / length : glm::dvec3(-1.0, 0.0, 0.0), tolerance};
}

PickRay view_ray(const input::EyePoints& eyes, const glm::dvec3& tip, double pixels, double screen_mm_per_pixel,
                 const glm::dmat4& to_document) {
  auto map = [&](const glm::dvec3& p) { return glm::dvec3(to_document * glm::dvec4(p, 1.0)); };
  return ray_through(map(cyclopean_eye(eyes)), map(tip), view_ray_tolerance(eyes, pixels, screen_mm_per_pixel));
}

RayHit ray_hit(const glm::dvec3& point, const PickRay& ray) {
  const glm::dvec3 d = point - ray.origin;
  const double depth = glm::dot(d, ray.direction);
  if (depth < kNearEye) return nothing();
  return {glm::length(d - depth * ray.direction) / depth, depth};
}

RayHit ray_hit(const glm::dvec3& a, const glm::dvec3& b, const PickRay& ray) {
  const double da = glm::dot(a - ray.origin, ray.direction), db = glm::dot(b - ray.origin, ray.direction);
  if (da < kNearEye || db < kNearEye) {  // partly behind the eye: its ends that are in front
    RayHit best = ray_hit(a, ray);
    keep(best, ray_hit(b, ray), ray);
    return best;
  }
  // Seen from the eye (central projection onto the plane at unit depth) the segment is a segment
  // A'B'; the ray is that plane's origin and the angle's tangent a distance in it.
  auto seen = [&](const glm::dvec3& p, double depth) {
    const glm::dvec3 rel = p - ray.origin;
    return (rel - depth * ray.direction) / depth;
  };
  const glm::dvec3 pa = seen(a, da), pb = seen(b, db), ab = pb - pa;
  const double len2 = glm::dot(ab, ab);
  const double s = len2 > 0.0 ? std::clamp(-glm::dot(pa, ab) / len2, 0.0, 1.0) : 0.0;
  // Back to the segment: the point of AB seen at A' + s (B' - A').
  const double t = s * da / (s * da + (1.0 - s) * db);
  return {glm::length(pa + s * ab), (1.0 - t) * da + t * db};
}

RayHit ray_hit(const document::Stroke& s, const PickRay& ray) {
  std::vector<glm::dvec3> points;
  points.reserve(s.samples.size());
  for (const auto& sample : s.samples) points.push_back(sample.position);
  return polyline_hit(points, ray);
}

RayHit ray_hit(const document::Ribbon& r, const PickRay& ray) {
  RayHit best = nothing();
  const std::size_t n = r.samples.size();
  if (r.cage.size() == 2 * n && n > 0) {  // its two edges and the band between them
    keep(best, polyline_hit(std::span(r.cage).subspan(0, n), ray), ray);
    keep(best, polyline_hit(std::span(r.cage).subspan(n, n), ray), ray);
    for (std::size_t i = 1; i < n; ++i) {
      triangle_hit(r.cage[i - 1], r.cage[i], r.cage[n + i], ray, best);
      triangle_hit(r.cage[i - 1], r.cage[n + i], r.cage[n + i - 1], ray, best);
    }
  } else {
    for (const auto& p : r.cage) keep(best, ray_hit(p, ray), ray);
  }
  std::vector<glm::dvec3> middle;
  for (const auto& sample : r.samples) middle.push_back(sample.position);
  keep(best, polyline_hit(middle, ray), ray);
  return best;
}

RayHit ray_hit(const document::Curve& c, const PickRay& ray) {
  RayHit best = nothing();
  for (const auto& p : c.passage) keep(best, ray_hit(p, ray), ray);
  if (c.curve.count() > c.curve.degree) {
    const int spans = c.curve.count() - c.curve.degree;
    std::vector<glm::dvec3> points;
    for (double u : samples(c.curve.domain(), std::clamp(16 * spans, 32, 512)))
      points.push_back(geom::evaluate(c.curve, u));
    keep(best, polyline_hit(points, ray), ray);
  }
  return best;
}

RayHit ray_hit(const document::Surface& s, const PickRay& ray) {
  RayHit best = nothing();
  for (const auto& p : s.surface.points) keep(best, ray_hit(p, ray), ray);
  const geom::NurbsSurface& f = s.surface;
  if (f.count_u <= f.degree_u || f.count_v <= f.degree_v) return best;
  const std::vector<double> us = samples(f.domain_u(), std::clamp(8 * (f.count_u - f.degree_u), 16, 48));
  const std::vector<double> vs = samples(f.domain_v(), std::clamp(8 * (f.count_v - f.degree_v), 16, 48));
  std::vector<glm::dvec3> grid(us.size() * vs.size());
  geom::evaluate_grid(f, us, vs, grid);
  const std::size_t nv = vs.size();
  auto at = [&](std::size_t a, std::size_t b) -> const glm::dvec3& { return grid[a * nv + b]; };
  for (std::size_t a = 0; a < us.size(); ++a)
    for (std::size_t b = 0; b < nv; ++b) {
      if (b + 1 < nv) keep(best, ray_hit(at(a, b), at(a, b + 1), ray), ray);  // the grid's lines: near misses
      if (a + 1 < us.size()) keep(best, ray_hit(at(a, b), at(a + 1, b), ray), ray);
      if (a + 1 < us.size() && b + 1 < nv) {  // passes through it
        triangle_hit(at(a, b), at(a + 1, b), at(a + 1, b + 1), ray, best);
        triangle_hit(at(a, b), at(a + 1, b + 1), at(a, b + 1), ray, best);
      }
    }
  return best;
}

int nearest_point_on_ray(std::span<const glm::dvec3> points, const PickRay& ray, double radius_mm) {
  int best = -1;
  double best_depth = kInf;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const RayHit h = ray_hit(points[i], ray);
    if (!(h.depth < kInf) || !(h.within(ray) || h.angle * h.depth <= radius_mm)) continue;
    if (h.depth < best_depth) {
      best = static_cast<int>(i);
      best_depth = h.depth;
    }
  }
  return best;
}

}  // namespace spatial::workbench
