#pragma once
// The car being designed, as the workbench frames it: the package guides
// (workbench/guides.h) and the mirror plane come from here, so the twins of a
// side drawn along the guides land on the car's other side.
//
// Document frame (identity workspace = the screen frame): the car's length
// along Y (front at -Y), up along Z, across along X. The package guides lie
// in the near side's plane X = x_mm; the car's centre plane is
// X = x_mm - half_width_mm.
#include <glm/vec4.hpp>

#include "game/view/floor_grid.h"

namespace spatial::workbench {

struct CarPackage {
  double wheelbase_mm = 540.0;  // a 1:5 model of a 2.7 m wheelbase
  double wheel_radius_mm = 66.0;
  double ground_z_mm = -250.0;
  double centre_y_mm = 0.0;     // midway between the axles
  double x_mm = 150.0;          // the near side (wheel faces)
  double half_width_mm = 180.0; // a 1.8 m wide car at 1:5

  // The centre plane as (n, d) with n.p = d: the mirror plane of the twins.
  [[nodiscard]] glm::dvec4 centre_plane() const { return {1.0, 0.0, 0.0, x_mm - half_width_mm}; }
  // Where the floor grid goes: the ground plane, centred under the car.
  [[nodiscard]] view::FloorGridPlacement floor_grid() const {
    view::FloorGridPlacement at;
    at.ground_z_mm = ground_z_mm;
    at.centre_mm = {x_mm - half_width_mm, centre_y_mm, ground_z_mm};
    return at;
  }
};

}  // namespace spatial::workbench
