#pragma once
// Screen registration (the paper's matrix B, section 4.3): a grid with a
// 100 mm step is projected on the screen and its points are measured with the
// optical tracker. Grid index (i, j) is the point i steps to the viewer's
// right and j steps up from the screen centre, so (0, 0) is the centre. The
// fit gives the screen frame: origin at the centre, Y horizontal, Z vertical,
// X = Y x Z toward the viewer, re-orthonormalised, as a rigid 4x4 from the
// optical frame to the screen frame.
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <vector>

#include "calib/types.h"
#include "engine/core/result.h"

namespace spatial::calib {

struct GridPoint {
  int i = 0, j = 0;
  Vec3 optical{0.0};
};

// Columns i,j,ox,oy,oz (i and j integers).
Result<std::vector<GridPoint>> read_grid_points(const std::string& path);

struct ScreenRegistration {
  Mat4 optical_to_screen{1.0};                             // rigid
  Vec3 origin{0.0};                                        // the screen centre, optical frame
  Vec3 x_axis{1, 0, 0}, y_axis{0, 1, 0}, z_axis{0, 0, 1};  // optical frame
  double step_y = 0.0, step_z = 0.0;                       // measured grid steps, mm (should be the nominal step)
  double skew_deg = 0.0;                                   // measured angle between the grid directions minus 90
  double rms = 0.0, max = 0.0;                             // residuals against the ideal rigid grid, mm
  double plane_rms = 0.0;                                  // distance of the points from the fitted plane, mm
  std::size_t n = 0;
};

// Needs >= 4 points that are not all on one grid line.
Result<ScreenRegistration> fit_screen(std::span<const GridPoint> points, double step = 100.0);

nlohmann::json to_json(const ScreenRegistration& s);
Result<ScreenRegistration> screen_from_json(const nlohmann::json& j);

}  // namespace spatial::calib
