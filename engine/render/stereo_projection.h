#pragma once
// Head-tracked off-axis projection (R. Kooima, "Generalized Perspective
// Projection", 2009) in the paper's screen frame.
//
// Screen frame (docs/ARCHITECTURE.md, "Coordinate conventions"): millimetres,
// origin at the centre of the screen, X toward the viewer, Y horizontal (to the
// viewer's right), Z vertical (up). The screen is the rectangle X = 0,
// |Y| <= width/2, |Z| <= height/2. The projection plane can be moved along X
// by the perceptual depth correction (calib::DepthCorrection::screen_offset):
// the image of a point is where the ray from the eye through it crosses the
// plane X = plane_offset_mm, shown at the same (Y, Z) on the physical screen.
//
// Clip space is Vulkan's: x right, y down, depth in [0, 1]. So the screen's
// upper-left corner maps to NDC (-1, -1) and its lower-right to (1, 1), for
// any eye position in front of the plane.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace spatial::render {

struct ScreenRect {
  double width_mm = 1600.0;   // along Y
  double height_mm = 1200.0;  // along Z
  double plane_offset_mm = 0.0;
};

struct ClipRange {
  double near_mm = 20.0;     // distance from the eye, along -X
  double far_mm = 20000.0;
};

struct EyeView {
  glm::dvec3 eye_mm{0.0};
  glm::dmat4 view{1.0};        // screen frame -> eye frame (rotation into the screen's axes, then -eye)
  glm::dmat4 projection{1.0};  // eye frame -> clip (Vulkan)
  glm::dmat4 view_projection{1.0};
  // Pixels per millimetre at one millimetre of depth from the eye, for a
  // target `height_px` tall: a length L at depth D spans L * scale / D pixels.
  double pixels_per_mm_at_unit_depth(double height_px) const;
};

// The off-axis view of one eye. Precondition: the eye is in front of the
// projection plane (eye.x > plane_offset_mm) and the rectangle is non-empty.
EyeView off_axis_view(const ScreenRect& screen, const glm::dvec3& eye_mm, const ClipRange& clip = {});

// Both eyes and the cyclopean (mid) eye, as used by the stereo and mono outputs.
struct StereoViews {
  EyeView left, right, centre;
};
StereoViews stereo_views(const ScreenRect& screen, const glm::dvec3& left_eye_mm, const glm::dvec3& right_eye_mm,
                         const ClipRange& clip = {});

// NDC (x, y) and depth of a point in a view; w <= 0 (behind the eye) gives
// {NaN, NaN, NaN}.
glm::dvec3 project_ndc(const EyeView& view, const glm::dvec3& point_mm);

// The default viewing position when no head is tracked: centred, 700 mm in
// front of the screen, 64 mm between the eyes.
inline constexpr double kDefaultViewingDistanceMm = 700.0;
inline constexpr double kDefaultInterpupillaryMm = 64.0;

}  // namespace spatial::render
