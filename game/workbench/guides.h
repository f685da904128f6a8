#pragma once
// Guides on the workbench: snapping to them, and the car's package lines.
//
// Snapping (Workbench::snapping): a point within Workbench::snap_mm of a
// guide moves onto the nearest point of it: lines and polylines by their
// segments, boxes and meshes (known structures) by their surfaces (faces
// and triangles), so a line can be drawn on the air-conditioner unit. The drawing and editing tools snap what they place.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <optional>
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
glm::dvec3 closest_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);
// The point of a guide nearest p: on a known structure's surface (a mesh's
// triangles, a box's faces), else on its segments.
glm::dvec3 closest_on_guide(const document::Guide& guide, const glm::dvec3& p);

// Clean Up with snapping on: the nearest end (first or last passage point) of
// any curve within `radius` of p, so a new curve can start or end exactly on
// another's end (a Coons loop, a T-junction) — a click there places a point
// instead of selecting that curve. `curves` iterates const document::Curve.
// The nearest of the points offered within a distance of `from`.
struct NearestWithin {
  glm::dvec3 from;
  double distance;
  std::optional<glm::dvec3> point;
  void offer(const glm::dvec3& q) {
    if (const double d = glm::distance(q, from); d <= distance) {
      distance = d;
      point = q;
    }
  }
};

template <class Curves>
std::optional<glm::dvec3> snap_to_curve_ends(const glm::dvec3& p, double radius, const Curves& curves) {
  NearestWithin nearest{p, radius, std::nullopt};
  curves.each([&](const document::Curve& c) {
    if (c.passage.empty()) return;
    nearest.offer(c.passage.front());
    nearest.offer(c.passage.back());
  });
  return nearest.point;
}

template <class Guides>
glm::dvec3 snap_to_guides(const glm::dvec3& p, double radius, const Guides& guides) {
  NearestWithin nearest{p, radius, std::nullopt};
  guides.each([&](const document::Guide& g) { nearest.offer(closest_on_guide(g, p)); });
  return nearest.point.value_or(p);
}

}  // namespace spatial::workbench
