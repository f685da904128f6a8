#pragma once
// Which document object the pen points at, two ways (Workbench::Picking):
// - Proximity (the wall, as the paper has it): the nearest of the given views'
//   shapes within a radius of the pen tip — strokes (their samples), curves
//   (the NURBS or its passage points), surfaces (the NURBS or its control
//   points): pick_object.
// - ViewRay (the desktop, where the wheel sets the pen's depth): what lies
//   under the cursor, i.e. near the ray from the cyclopean eye through the pen
//   tip at any depth: pick_along_ray. "Near" is an angle at the eye
//   (PickRay::tolerance, the tangent of it): `pixels` screen pixels seen from
//   the eye (view_ray_tolerance), so the same few pixels at every depth; as mm
//   that is tolerance x the object's distance along the ray. Of the objects
//   within it the nearest along the ray wins (what is seen in front).
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <utility>

#include "engine/ecs/view.h"
#include "engine/input/tracker_frame.h"
#include "game/document/document.h"

namespace spatial::workbench {

struct Pick {
  document::ObjectId object = 0;  // 0: nothing near enough
  double distance_mm = 0.0;       // from the pen tip; pick_along_ray: from the ray, at the object's depth
  double depth_mm = 0.0;          // pick_along_ray: the distance along the ray from the eye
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

// --- along the view ray (the desktop) ------------------------------------------

// A ray from the eye through the pen tip, in one frame (the caller maps eye and
// tip through the workspace for the document: a similarity, so angles and the
// tolerance stay).
struct PickRay {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{-1.0, 0.0, 0.0};  // unit
  double tolerance = 0.0;                // tan of the largest angle at the eye between the ray and a hit
};

// The tolerance for `pixels` pixels of `screen_mm_per_pixel` on the screen (the plane X = 0 of the screen
// frame) seen from the cyclopean eye of `eyes`: pixels x mm per pixel / the eye's distance to the screen.
// Exact at the foot of the eye on the screen, a little more pixels toward the window's edges (1 / cos^2 of
// the angle off the screen's normal: 1.33 at 30 degrees).
double view_ray_tolerance(const input::EyePoints& eyes, double pixels, double screen_mm_per_pixel);
// The cyclopean eye: midway between the eyes.
glm::dvec3 cyclopean_eye(const input::EyePoints& eyes);
// The ray from `eye` through `tip` (they must differ).
PickRay ray_through(const glm::dvec3& eye, const glm::dvec3& tip, double tolerance);
// The ray under the cursor for a pen tip at `tip` (screen frame): from the cyclopean eye of
// `eyes`, with view_ray_tolerance(eyes, pixels, screen_mm_per_pixel), mapped by `to_document`
// (Workspace::to_document; the identity leaves it in the screen frame). What command_switch
// picks with at the desktop (Workbench::picking).
PickRay view_ray(const input::EyePoints& eyes, const glm::dvec3& tip, double pixels, double screen_mm_per_pixel,
                 const glm::dmat4& to_document = glm::dmat4(1.0));

// How a shape lies to a ray: the tangent of the smallest angle at the eye
// between the ray and the shape (`angle`), and the distance along the ray of
// that nearest point (`depth`); angle infinite for a shape with nothing in front of the eye.
struct RayHit {
  double angle = 0.0;  // tangent
  double depth = 0.0;  // mm
  [[nodiscard]] bool within(const PickRay& ray) const { return angle <= ray.tolerance; }
};
RayHit ray_hit(const glm::dvec3& point, const PickRay& ray);
// A segment: exact (the segment seen from the eye is a segment; the nearest point of it to the ray's foot).
RayHit ray_hit(const glm::dvec3& a, const glm::dvec3& b, const PickRay& ray);
// Shapes. Of the parts within the tolerance (samples, segments, points,
// triangles) the nearest along the ray; otherwise the part with the smallest
// angle. Curves and surfaces are sampled, at most 512 segments a curve and
// 48 x 48 a surface (a pass through it is a hit at angle 0).
RayHit ray_hit(const document::Stroke& s, const PickRay& ray);
RayHit ray_hit(const document::Ribbon& r, const PickRay& ray);
RayHit ray_hit(const document::Curve& c, const PickRay& ray);
RayHit ray_hit(const document::Surface& s, const PickRay& ray);

// The object under the cursor: of every view's shapes within the ray's
// tolerance the nearest along the ray. Views come in priority order as for
// pick_object: an object of a later view wins over the best so far only if it
// is nearer along the ray by more than `depth_margin` (mm; the callers use a
// quarter of the pick radius), so a click on a surface's edge takes the curve
// and a surface in front of a curve takes the surface.
template <class... Views>
Pick pick_along_ray(const PickRay& ray, double depth_margin, const Views&... views);

// For grabbing a passage or control point at the desktop (select's
// point_grab_mm at the wall): the index of the point the ray passes within
// its tolerance, or within `radius_mm` of at the point's depth, the nearest
// along the ray of those; -1 if none.
int nearest_point_on_ray(std::span<const glm::dvec3> points, const PickRay& ray, double radius_mm = 0.0);

template <class... Views>
Pick pick_along_ray(const PickRay& ray, double depth_margin, const Views&... views) {
  Pick best{};
  auto scan = [&](const auto& view) {
    Pick nearest{};  // this view's
    view.each([&](const auto& shape, const document::DocObject& o) {
      const RayHit h = ray_hit(shape, ray);
      if (!h.within(ray) || (nearest.object != 0 && h.depth >= nearest.depth_mm)) return;
      nearest = {o.id, h.angle * h.depth, h.depth};
    });
    if (nearest.object != 0 && (best.object == 0 || nearest.depth_mm < best.depth_mm - depth_margin)) best = nearest;
  };
  (scan(views), ...);
  return best;
}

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
