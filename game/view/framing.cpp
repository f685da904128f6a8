#include "game/view/framing.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "engine/render/drawables.h"

namespace spatial::view {

Result<ViewPreset> parse_view_preset(std::string_view text) {
  if (text == "saved") return ViewPreset::Saved;
  if (text == "side") return ViewPreset::Side;
  if (text == "front") return ViewPreset::Front;
  if (text == "top") return ViewPreset::Top;
  if (text == "three-quarter") return ViewPreset::ThreeQuarter;
  return make_error("--view '" + std::string(text) + "' is not front, side, top, three-quarter or saved");
}

const char* to_string(ViewPreset preset) {
  switch (preset) {
    case ViewPreset::Saved:
      return "saved";
    case ViewPreset::Side:
      return "side";
    case ViewPreset::Front:
      return "front";
    case ViewPreset::Top:
      return "top";
    case ViewPreset::ThreeQuarter:
      return "three-quarter";
  }
  return "?";
}

glm::dmat4 preset_rotation(ViewPreset preset) {
  const glm::dmat4 I(1.0);
  const glm::dvec3 y(0, 1, 0), z(0, 0, 1);
  switch (preset) {
    case ViewPreset::Saved:
    case ViewPreset::Side:
      return I;
    // The car's front (-Y) turned to face the viewer (+X).
    case ViewPreset::Front:
      return glm::rotate(I, glm::radians(90.0), z);
    // Its roof (+Z) turned to face the viewer; the length stays along Y.
    case ViewPreset::Top:
      return glm::rotate(I, glm::radians(90.0), y);
    // The front turned 35 degrees toward the viewer, then seen from 20 degrees above.
    case ViewPreset::ThreeQuarter:
      return glm::rotate(I, glm::radians(20.0), y) * glm::rotate(I, glm::radians(35.0), z);
  }
  return I;
}

Framing frame_box(const Box& box, ViewPreset preset, double width_mm, double height_mm, double head_distance_mm,
                  double fill) {
  Framing f;
  f.head_mm = {head_distance_mm, 0.0, 0.0};
  if (box.empty()) return f;
  const glm::dvec3 centre = 0.5 * (box.lo + box.hi);
  const glm::dmat4 R = preset_rotation(preset);
  // The turned box's extents.
  Box turned;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 c(k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y, k & 4 ? box.hi.z : box.lo.z);
    turned.add(glm::dvec3(R * glm::dvec4(c - centre, 1.0)));
  }
  const glm::dvec3 ext = glm::max(turned.hi - turned.lo, glm::dvec3(1e-3));
  // Scale so the front face's image fits (its nearest depth magnifies by D / (D - x)).
  double s = fill * std::min(width_mm / ext.y, height_mm / ext.z);
  for (int i = 0; i < 4; ++i) {
    const double near_x = s * turned.hi.x;
    const double m = head_distance_mm / std::max(head_distance_mm - near_x, 0.2 * head_distance_mm);
    s = fill * std::min(width_mm / ext.y, height_mm / ext.z) / m;
  }
  // The box's middle on the screen plane (half in front of it, half behind).
  const glm::dvec3 mid = 0.5 * (turned.lo + turned.hi);
  const glm::dmat4 T = glm::translate(glm::dmat4(1.0), -s * mid);
  f.transform = T * glm::scale(glm::dmat4(1.0), glm::dvec3(s)) * R * glm::translate(glm::dmat4(1.0), -centre);
  return f;
}

std::optional<ViewExtent> projected_extent(const Box& box, const glm::dmat4& transform,
                                           const render::ScreenRect& screen, const glm::dvec3& eye_mm) {
  const render::EyeView eye = render::off_axis_view(screen, eye_mm);
  ViewExtent e;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 c(k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y, k & 4 ? box.hi.z : box.lo.z);
    const glm::dvec4 p = eye.view_projection * (transform * glm::dvec4(c, 1.0));
    if (p.w <= 0.0) return std::nullopt;
    e.x0 = std::min(e.x0, p.x / p.w);
    e.x1 = std::max(e.x1, p.x / p.w);
    e.y0 = std::min(e.y0, p.y / p.w);
    e.y1 = std::max(e.y1, p.y / p.w);
  }
  return e;
}

Box drawn_box(ecs::Registry& registry) {
  Box box;
  registry.view<const render::LineDrawable>().each([&](const render::LineDrawable& d) {
    if (d.visible && d.layer == render::DrawLayer::Opaque)
      for (const glm::vec3& p : d.points_mm) box.add(glm::dvec3(p));
  });
  registry.view<const render::MeshDrawable>().each([&](const render::MeshDrawable& d) {
    if (d.visible && d.layer == render::DrawLayer::Opaque)
      for (const glm::vec3& p : d.positions_mm) box.add(glm::dvec3(p));
  });
  registry.view<const render::PointsDrawable>().each([&](const render::PointsDrawable& d) {
    if (d.visible && d.layer == render::DrawLayer::Opaque)
      for (const glm::vec3& p : d.points_mm) box.add(glm::dvec3(p));
  });
  return box;
}

glm::dmat4 framed_workspace(const Box& box, const glm::dmat4& workspace, double width_mm, double height_mm,
                            double head_distance_mm, double fill) {
  if (box.empty()) return workspace;
  return frame_box(box, ViewPreset::Saved, width_mm, height_mm, head_distance_mm, fill).transform * workspace;
}

}  // namespace spatial::view
