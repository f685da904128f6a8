#pragma once
// Which document object the pen points at: the nearest of the given views'
// shapes within a radius — strokes (their samples), curves (the NURBS or its
// passage points), surfaces (the NURBS or its control points).
#include <glm/vec3.hpp>
#include <utility>

#include "engine/ecs/view.h"
#include "game/document/document.h"

namespace spatial::workbench {

struct Pick {
  document::ObjectId object = 0;  // 0: nothing near enough
  double distance_mm = 0.0;
};

// Each view iterates (shape, const DocObject&), e.g.
// registry.view<const document::Curve, const document::DocObject>(). Views
// come in priority order: an object of a later view wins over the best so far
// only if it is nearer by more than a quarter of the radius, so a click on a
// surface's edge curve takes the curve (the more specific thing under the pen).
template <class... Views>
Pick pick_object(const glm::dvec3& at, double radius, const Views&... views);

// A view of (shape, DocObject, LayerRef) that offers pick_object only the
// objects on visible layers: what the designer cannot see cannot be picked.
template <class View, class Layers>
struct OnVisibleLayers {
  View view;
  const Layers& layers;  // workbench::LayerState
  template <class F>
  void each(F f) const {
    view.each([&](const auto& shape, const document::DocObject& o, const document::LayerRef& l) {
      if (layers.shows(l.layer)) f(shape, o);
    });
  }
};
template <class View, class Layers>
OnVisibleLayers<View, Layers> on_visible_layers(View view, const Layers& layers) {
  return {std::move(view), layers};
}

double distance_to(const document::Stroke& s, const glm::dvec3& at);
double distance_to(const document::Ribbon& r, const glm::dvec3& at);
double distance_to(const document::Curve& c, const glm::dvec3& at);
double distance_to(const document::Surface& s, const glm::dvec3& at);

template <class... Views>
Pick pick_object(const glm::dvec3& at, double radius, const Views&... views) {
  Pick best{0, radius};
  auto scan = [&](const auto& view) {
    Pick nearest{0, radius};  // this view's
    view.each([&](const auto& shape, const document::DocObject& o) {
      const double d = distance_to(shape, at);
      if (d <= nearest.distance_mm) nearest = {o.id, d};
    });
    if (nearest.object != 0 && (best.object == 0 || nearest.distance_mm < best.distance_mm - 0.25 * radius))
      best = nearest;
  };
  (scan(views), ...);
  return best;
}

}  // namespace spatial::workbench
