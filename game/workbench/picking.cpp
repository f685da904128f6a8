#include "game/workbench/picking.h"

#include <glm/geometric.hpp>
#include <limits>

#include "engine/geom/curve_query.h"

namespace spatial::workbench {

double distance_to(const document::Stroke& s, const glm::dvec3& at) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& sample : s.samples) best = std::min(best, glm::distance(sample.position, at));
  return best;
}

double distance_to(const document::Ribbon& r, const glm::dvec3& at) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : r.cage) best = std::min(best, glm::distance(p, at));  // its edges
  for (const auto& sample : r.samples) best = std::min(best, glm::distance(sample.position, at));  // its middle
  return best;
}

double distance_to(const document::Curve& c, const glm::dvec3& at) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : c.passage) best = std::min(best, glm::distance(p, at));
  if (c.curve.count() > c.curve.degree) best = std::min(best, glm::distance(geom::closest_point(c.curve, at).point, at));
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

}  // namespace spatial::workbench
