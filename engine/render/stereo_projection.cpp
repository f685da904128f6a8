#include "engine/render/stereo_projection.h"

#include <cmath>
#include <limits>

#include "engine/core/assert.h"

namespace spatial::render {

double EyeView::pixels_per_mm_at_unit_depth(double height_px) const {
  // projection[1][1] = 2 n / (t - b): NDC units per unit of (y / depth).
  return 0.5 * height_px * std::abs(projection[1][1]);
}

EyeView off_axis_view(const ScreenRect& screen, const glm::dvec3& eye, const ClipRange& clip) {
  SPATIAL_ASSERT(screen.width_mm > 0.0 && screen.height_mm > 0.0, "off_axis_view: empty screen rectangle");
  SPATIAL_ASSERT(eye.x > screen.plane_offset_mm, "off_axis_view: the eye is not in front of the projection plane");
  SPATIAL_ASSERT(clip.near_mm > 0.0 && clip.far_mm > clip.near_mm, "off_axis_view: bad clip range");
  const double s = screen.plane_offset_mm, hw = 0.5 * screen.width_mm, hh = 0.5 * screen.height_mm;
  // Corners: lower-left, lower-right, upper-left; the screen's basis.
  const glm::dvec3 pa(s, -hw, -hh), pb(s, hw, -hh), pc(s, -hw, hh);
  const glm::dvec3 vr(0, 1, 0), vu(0, 0, 1), vn(1, 0, 0);
  const glm::dvec3 va = pa - eye, vb = pb - eye, vc = pc - eye;
  const double d = -glm::dot(vn, va);  // eye to plane distance
  const double n = clip.near_mm, f = clip.far_mm;
  const double l = glm::dot(vr, va) * n / d, r = glm::dot(vr, vb) * n / d;
  const double b = glm::dot(vu, va) * n / d, t = glm::dot(vu, vc) * n / d;

  EyeView out;
  out.eye_mm = eye;
  // View: rows vr, vu, vn (the eye frame looks down -vn), then translate by -eye.
  glm::dmat4 rot(1.0);
  rot[0] = glm::dvec4(vr.x, vu.x, vn.x, 0);
  rot[1] = glm::dvec4(vr.y, vu.y, vn.y, 0);
  rot[2] = glm::dvec4(vr.z, vu.z, vn.z, 0);
  glm::dmat4 trans(1.0);
  trans[3] = glm::dvec4(-eye, 1.0);
  out.view = rot * trans;
  // Off-centre frustum, right-handed eye frame, Vulkan clip: y down, z in [0, 1].
  glm::dmat4 p(0.0);
  p[0][0] = 2 * n / (r - l);
  p[1][1] = -2 * n / (t - b);
  p[2][0] = (r + l) / (r - l);
  p[2][1] = -(t + b) / (t - b);
  p[2][2] = f / (n - f);
  p[2][3] = -1.0;
  p[3][2] = n * f / (n - f);
  out.projection = p;
  out.view_projection = p * out.view;
  return out;
}

StereoViews stereo_views(const ScreenRect& screen, const glm::dvec3& left, const glm::dvec3& right,
                         const ClipRange& clip) {
  return {off_axis_view(screen, left, clip), off_axis_view(screen, right, clip),
          off_axis_view(screen, 0.5 * (left + right), clip)};
}

glm::dvec3 project_ndc(const EyeView& view, const glm::dvec3& point) {
  const glm::dvec4 c = view.view_projection * glm::dvec4(point, 1.0);
  if (c.w <= 0.0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  return glm::dvec3(c) / c.w;
}

}  // namespace spatial::render
