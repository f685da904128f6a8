#include "game/workbench/guides.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace spatial::workbench {

glm::dvec3 closest_on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (len2 <= 0.0) return a;
  const double t = std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0);
  return a + t * ab;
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
