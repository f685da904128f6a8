#pragma once
// The simulator's data sets as files (`spatial-calib simulate`), so anyone
// can reproduce the tables in docs/CALIBRATION.md:
//   eye.csv, pen.csv  fitting points (mx,my,mz,ox,oy,oz)
//   test.csv          held-out points (region,mx,my,mz,ox,oy,oz)
//   grid.csv          the projected 100 mm grid measured optically (i,j,ox,oy,oz)
//   depth.csv         depth-correction samples from a simulated viewer
//   truth.json        the simulator's hidden truth (screen pose, viewer's eye offsets)
#include <string>
#include <vector>

#include "calib/depth_correction.h"
#include "calib/screen_registration.h"
#include "calib/tracker_simulator.h"

namespace spatial::calib {

struct SimulatedViewer {
  Vec3 left_error{2.5, -2.0, 1.0};  // true minus measured eye point, mm (screen frame)
  Vec3 right_error{-1.5, 2.5, -0.5};
  double screen_depth_error = 6.0;  // where the viewer perceives the screen, mm along X
  double pen_noise = 1.0;           // mm, how precisely the user places the pen
};

struct DatasetOptions {
  SimulatorOptions tracker;
  int test_points_per_region = 100;
  SimulatedViewer viewer;
  int depth_samples = 40;
};

// Depth samples: targets in front of the screen seen by the simulated viewer
// whose head moves a little around (0, 0, 0) + eye_height.
std::vector<DepthSample> simulate_depth_samples(const SimulatedViewer& viewer, int count, std::mt19937& rng);
std::vector<Vec3> depth_targets(int count, std::mt19937& rng);
// The viewer's measured eye points for a sample (head jitter included).
std::pair<Vec3, Vec3> measured_eyes(std::mt19937& rng);

Status write_simulated_datasets(const std::string& folder, const DatasetOptions& options);

// The files' contents, for other simulated set-ups (calib/simulated_rig.h).
std::string point_pairs_csv(const std::vector<PointPair>& pairs, const char* region = nullptr);
// The projected grid (-9..9 x -7..7, 100 mm steps) of a screen whose frame is
// `screen_to_optical`, measured optically with `noise_mm` per axis.
std::string screen_grid_csv(const Mat4& screen_to_optical, double noise_mm, std::mt19937& rng);
std::string depth_samples_csv(const std::vector<DepthSample>& samples);

}  // namespace spatial::calib
