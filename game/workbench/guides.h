#pragma once
// Guides on the workbench: snapping to them, and the car's package lines.
//
// Snapping (Workbench::snapping): a point within Workbench::snap_mm of a
// guide moves onto the nearest point of it: lines and polylines by their
// segments, boxes by their 12 edges, meshes (known structures) by their
// triangles' edges. The drawing and editing tools snap what they place.
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/ecs/view.h"
#include "game/document/document.h"
#include "game/workbench/car_package.h"

namespace spatial::workbench {

// The segments a guide snaps to.
std::vector<std::pair<glm::dvec3, glm::dvec3>> guide_segments(const document::Guide& guide);

// The nearest point on any guide within `radius` of p, or p itself.
template <class Guides>
glm::dvec3 snap_to_guides(const glm::dvec3& p, double radius, const Guides& guides);

// The car's package guides (guide.create parameters): the ground line, the
// two wheels (circles), the wheel centres and the wheelbase line, in the
// screen frame: the car's length along Y, up along Z, at depth X = x_mm.
std::vector<nlohmann::json> car_package_guides(const CarPackage& car);

glm::dvec3 closest_on_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b);

template <class Guides>
glm::dvec3 snap_to_guides(const glm::dvec3& p, double radius, const Guides& guides) {
  glm::dvec3 best = p;
  double best_d = radius;
  guides.each([&](const document::Guide& g) {
    for (const auto& [a, b] : guide_segments(g)) {
      const glm::dvec3 q = closest_on_segment(p, a, b);
      const glm::dvec3 d = q - p;
      const double dist = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      if (dist <= best_d) {
        best_d = dist;
        best = q;
      }
    }
  });
  return best;
}

}  // namespace spatial::workbench
