#pragma once
// Which document object the pen points at: the nearest stroke (its samples),
// curve (the NURBS or its passage points) or surface (the NURBS or its
// control points) within a radius.
#include <glm/vec3.hpp>

#include "engine/ecs/view.h"
#include "game/document/document.h"

namespace spatial::workbench {

struct Pick {
  document::ObjectId object = 0;  // 0: nothing near enough
  double distance_mm = 0.0;
};

template <class Strokes, class Curves, class Surfaces>
Pick pick_object(const glm::dvec3& at, double radius, const Strokes& strokes, const Curves& curves,
                 const Surfaces& surfaces);

double distance_to(const document::Stroke& s, const glm::dvec3& at);
double distance_to(const document::Curve& c, const glm::dvec3& at);
double distance_to(const document::Surface& s, const glm::dvec3& at);

template <class Strokes, class Curves, class Surfaces>
Pick pick_object(const glm::dvec3& at, double radius, const Strokes& strokes, const Curves& curves,
                 const Surfaces& surfaces) {
  Pick best{0, radius};
  auto consider = [&](const auto& shape, const document::DocObject& o) {
    const double d = distance_to(shape, at);
    if (d <= best.distance_mm) best = {o.id, d};
  };
  strokes.each(consider);
  curves.each(consider);
  surfaces.each(consider);
  return best;
}

}  // namespace spatial::workbench
