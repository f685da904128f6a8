#pragma once
// Which document object the pen points at: the nearest of the given views'
// shapes within a radius — strokes (their samples), curves (the NURBS or its
// passage points), surfaces (the NURBS or its control points).
#include <glm/vec3.hpp>

#include "engine/ecs/view.h"
#include "game/document/document.h"

namespace spatial::workbench {

struct Pick {
  document::ObjectId object = 0;  // 0: nothing near enough
  double distance_mm = 0.0;
};

// Each view iterates (shape, const DocObject&), e.g.
// registry.view<const document::Curve, const document::DocObject>().
template <class... Views>
Pick pick_object(const glm::dvec3& at, double radius, const Views&... views);

double distance_to(const document::Stroke& s, const glm::dvec3& at);
double distance_to(const document::Curve& c, const glm::dvec3& at);
double distance_to(const document::Surface& s, const glm::dvec3& at);

template <class... Views>
Pick pick_object(const glm::dvec3& at, double radius, const Views&... views) {
  Pick best{0, radius};
  auto consider = [&](const auto& shape, const document::DocObject& o) {
    const double d = distance_to(shape, at);
    if (d <= best.distance_mm) best = {o.id, d};
  };
  (views.each(consider), ...);
  return best;
}

}  // namespace spatial::workbench
