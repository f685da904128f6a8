#pragma once
// The floor grid: a depth cue on the car's ground plane, in document
// millimetres (minor lines every 100 mm, major every 500 mm), so it scales and
// turns with the workspace like the model. Drawn by the depth_cues tool in
// the application and by `spatial-sketch render` under the model.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "engine/render/drawables.h"

namespace spatial::view {

inline constexpr glm::vec4 kFloorGridColour{0.35f, 0.38f, 0.44f, 0.45f};

struct FloorGridPlacement {
  double ground_z_mm = -250.0;  // the plane Z = ground_z (document frame)
  glm::dvec3 centre_mm{-30.0, 0.0, -250.0};
  double half_length_mm = 1500.0;  // along Y (the car's length)
  double half_width_mm = 1000.0;   // along X
};

// The grid's lines as thin quads (4 corners each), document frame, `line_mm` wide (major lines twice that).
std::vector<glm::dvec3> floor_grid_quads(const FloorGridPlacement& at, double line_mm);

// The grid as a semi-transparent unlit mesh in the screen frame (`to_screen`:
// document -> screen), lines about `line_screen_mm` wide on the screen.
render::MeshDrawable floor_grid_drawable(const FloorGridPlacement& at, const glm::dmat4& to_screen,
                                         double line_screen_mm = 1.0);

}  // namespace spatial::view
