#include "game/workbench/guides.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>

namespace spatial::workbench {

glm::dvec3 closest_on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (len2 <= 0.0) return a;
  const double t = std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

// Ericson, Real-Time Collision Detection, 5.1.5: by the Voronoi regions of the triangle.
glm::dvec3 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0.0)) return closest_on_segment(p, a, b);  // degenerate
  return a + ab * (vb / denom) + ac * (vc / denom);
}

glm::dvec3 closest_on_guide(const document::Guide& g, const glm::dvec3& p) {
  const auto& pts = g.points;
  glm::dvec3 best = p;
  double best_d = std::numeric_limits<double>::infinity();
  auto consider = [&](const glm::dvec3& q) {
    const double d = glm::distance(q, p);
    if (d < best_d) {
      best_d = d;
      best = q;
    }
  };
  if (g.shape == "mesh") {
    for (std::size_t i = 0; i + 2 < pts.size(); i += 3) consider(closest_on_triangle(p, pts[i], pts[i + 1], pts[i + 2]));
  } else if (g.shape == "box" && pts.size() >= 2) {
    const glm::dvec3 lo = glm::min(pts[0], pts[1]), hi = glm::max(pts[0], pts[1]);
    const glm::dvec3 inside = glm::clamp(p, lo, hi);
    if (inside != p) {
      consider(inside);  // outside: the clamped point is on the surface
    } else {
      for (int axis = 0; axis < 3; ++axis)  // inside: the nearest face
        for (const double face : {lo[axis], hi[axis]}) {
          glm::dvec3 q = p;
          q[axis] = face;
          consider(q);
        }
    }
  } else {
    for (const auto& [a, b] : guide_segments(g)) consider(closest_on_segment(p, a, b));
  }
  return best;
}

std::vector<std::pair<glm::dvec3, glm::dvec3>> guide_segments(const document::Guide& g) {
  std::vector<std::pair<glm::dvec3, glm::dvec3>> out;
  const auto& pts = g.points;
  if (g.shape == "mesh") {
    for (std::size_t i = 0; i + 2 < pts.size(); i += 3) {
      out.emplace_back(pts[i], pts[i + 1]);
      out.emplace_back(pts[i + 1], pts[i + 2]);
      out.emplace_back(pts[i + 2], pts[i]);
    }
  } else if (g.shape == "box" && pts.size() >= 2) {
    const glm::dvec3 lo = glm::min(pts[0], pts[1]), hi = glm::max(pts[0], pts[1]);
    auto corner = [&](int k) { return glm::dvec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z); };
    for (int k = 0; k < 8; ++k)
      for (int bit : {1, 2, 4})
        if (!(k & bit)) out.emplace_back(corner(k), corner(k | bit));
  } else {
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) out.emplace_back(pts[i], pts[i + 1]);
    if (pts.size() == 1) out.emplace_back(pts[0], pts[0]);
  }
  return out;
}

std::vector<nlohmann::json> car_package_guides(const CarPackage& car) {
  auto pt = [](double x, double y, double z) { return nlohmann::json::array({x, y, z}); };
  const double front = car.centre_y_mm - 0.5 * car.wheelbase_mm, rear = car.centre_y_mm + 0.5 * car.wheelbase_mm;
  const double axle_z = car.ground_z_mm + car.wheel_radius_mm;
  std::vector<nlohmann::json> out;
  out.push_back({{"shape", "line"},
                 {"points", {pt(car.x_mm, front - 1.2 * car.wheelbase_mm * 0.5, car.ground_z_mm),
                             pt(car.x_mm, rear + 1.2 * car.wheelbase_mm * 0.5, car.ground_z_mm)}}});
  out.push_back({{"shape", "line"}, {"points", {pt(car.x_mm, front, axle_z), pt(car.x_mm, rear, axle_z)}}});  // wheelbase
  for (double y : {front, rear}) {
    nlohmann::json circle = nlohmann::json::array();
    for (int i = 0; i <= 48; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * i / 48;
      circle.push_back(pt(car.x_mm, y + car.wheel_radius_mm * std::cos(a), axle_z + car.wheel_radius_mm * std::sin(a)));
    }
    out.push_back({{"shape", "polyline"}, {"points", circle}});
    out.push_back({{"shape", "line"}, {"points", {pt(car.x_mm, y, car.ground_z_mm), pt(car.x_mm, y, axle_z + 1.5 * car.wheel_radius_mm)}}});
  }
  return out;
}

}  // namespace spatial::workbench
