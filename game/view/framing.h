#pragma once
// Framing: camera presets for pictures of the design (`spatial-sketch render
// --view`, the demo's views). The projection stays head-tracked (the eyes in
// front of the screen rectangle, Kooima's off-axis frustum); a preset turns
// and scales the model instead, about its bounding box's centre, so the view
// direction faces the screen and the model fills most of the picture.
//
// The document frame (CarPackage): the car's length along Y (front at -Y),
// across along X (its near side toward the viewer at identity), up along Z.
//   side           the near side, as drawn (identity rotation)
//   front          the front, seen from ahead of the car
//   top            from above, front to the left
//   three-quarter  the front three-quarter from slightly above
//   saved          the document's own workspace orientation
#include <algorithm>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string_view>

#include "engine/core/result.h"
#include "engine/ecs/registry.h"
#include "engine/render/stereo_projection.h"

namespace spatial::view {

enum class ViewPreset { Saved, Side, Front, Top, ThreeQuarter };
Result<ViewPreset> parse_view_preset(std::string_view text);
const char* to_string(ViewPreset preset);

struct Box {
  glm::dvec3 lo{1e300}, hi{-1e300};
  void add(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  [[nodiscard]] bool empty() const { return lo.x > hi.x; }
};

// The rotation of a preset (screen frame, about the origin).
glm::dmat4 preset_rotation(ViewPreset preset);

struct Framing {
  glm::dmat4 transform{1.0};       // screen frame -> screen frame: the model turned, scaled and centred
  glm::dvec3 head_mm{1000, 0, 0};  // where the eyes' midpoint goes for it
};

// Frames `box` (screen frame, as drawn today) for a screen of width x height mm:
// turned by the preset about the box's centre, centred on the screen, scaled
// so that it fills `fill` of the screen's width or height (whichever binds,
// perspective included) seen from a head `head_distance_mm` in front of the
// screen's centre. An empty box gives the identity and the default head.
Framing frame_box(const Box& box, ViewPreset preset, double width_mm, double height_mm, double head_distance_mm,
                  double fill = 0.8);

// Where a box's corners land in normalised device coordinates seen from an
// eye at `eye_mm` through `screen` (-1..1 is the screen); nullopt if a corner
// is behind the eye.
struct ViewExtent {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  [[nodiscard]] bool inside() const { return x0 >= -1.0 && x1 <= 1.0 && y0 >= -1.0 && y1 <= 1.0; }
  [[nodiscard]] double span() const { return std::max(x1 - x0, y1 - y0); }  // 2: the whole view
};
std::optional<ViewExtent> projected_extent(const Box& box, const glm::dmat4& transform,
                                           const render::ScreenRect& screen, const glm::dvec3& eye_mm);

// The bounding box of what is drawn of the design (screen frame): visible
// opaque lines, meshes and points (guides and known structures, in the
// Transparent layer, and overlays do not count).
Box drawn_box(ecs::Registry& registry);

// Frame all: the workspace that shows everything in `box` (screen frame, as
// drawn with `workspace`) in the middle of a screen of width x height mm,
// seen from `head_distance_mm`, keeping the workspace's rotation.
glm::dmat4 framed_workspace(const Box& box, const glm::dmat4& workspace, double width_mm, double height_mm,
                            double head_distance_mm, double fill = 0.7);

}  // namespace spatial::view
