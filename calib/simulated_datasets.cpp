#include "calib/simulated_datasets.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "calib/calibration_file.h"
#include "calib/point_set.h"
#include "engine/core/atomic_file.h"

namespace spatial::calib {

std::string point_pairs_csv(const std::vector<PointPair>& pairs, const char* region) {
  std::string out = region ? "region,mx,my,mz,ox,oy,oz\n" : "mx,my,mz,ox,oy,oz\n";
  char line[256];
  for (const PointPair& p : pairs) {
    std::snprintf(line, sizeof line, "%s%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n",
                  region ? (std::string(region) + ",").c_str() : "", p.magnetic.x, p.magnetic.y, p.magnetic.z,
                  p.optical.x, p.optical.y, p.optical.z);
    out += line;
  }
  return out;
}

std::string screen_grid_csv(const Mat4& screen_to_optical, double noise_mm, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, noise_mm);
  std::string grid = "i,j,ox,oy,oz\n";
  char line[160];
  for (int i = -9; i <= 9; ++i)
    for (int j = -7; j <= 7; ++j) {
      const Vec3 p = Vec3(screen_to_optical * glm::dvec4(0.0, 100.0 * i, 100.0 * j, 1.0)) +
                     Vec3(noise(rng), noise(rng), noise(rng));
      std::snprintf(line, sizeof line, "%d,%d,%.4f,%.4f,%.4f\n", i, j, p.x, p.y, p.z);
      grid += line;
    }
  return grid;
}

std::string depth_samples_csv(const std::vector<DepthSample>& samples) {
  std::string depth = "lx,ly,lz,rx,ry,rz,tx,ty,tz,px,py,pz\n";
  for (const DepthSample& s : samples) {
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", s.left.x, s.left.y,
                  s.left.z, s.right.x, s.right.y, s.right.z, s.target.x, s.target.y, s.target.z, s.pen.x, s.pen.y,
                  s.pen.z);
    depth += buf;
  }
  return depth;
}

std::pair<Vec3, Vec3> measured_eyes(std::mt19937& rng) {
  // The designer stands about 900 mm from the screen, eyes 100 mm above its centre.
  std::normal_distribution<double> jitter(0.0, 15.0);
  const Vec3 mid(900.0 + jitter(rng), jitter(rng), 100.0 + jitter(rng));
  return {mid - Vec3(0.0, 31.5, 0.0), mid + Vec3(0.0, 31.5, 0.0)};
}

std::vector<Vec3> depth_targets(int count, std::mt19937& rng) {
  std::uniform_real_distribution<double> x(50.0, 600.0), y(-250.0, 250.0), z(-200.0, 250.0);
  std::vector<Vec3> out;
  for (int k = 0; k < count; ++k) out.emplace_back(x(rng), y(rng), z(rng));
  return out;
}

std::vector<DepthSample> simulate_depth_samples(const SimulatedViewer& v, int count, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, v.pen_noise);
  std::vector<DepthSample> out;
  for (const Vec3& t : depth_targets(count, rng)) {
    const auto [l, r] = measured_eyes(rng);
    const auto [il, ir] = screen_images(DepthCorrection{}, l, r, t);
    const Vec3 seen = fuse(l + v.left_error, r + v.right_error, il, ir, v.screen_depth_error);
    out.push_back({l, r, t, seen + Vec3(noise(rng), noise(rng), noise(rng))});
  }
  return out;
}

Status write_simulated_datasets(const std::string& folder, const DatasetOptions& o) {
  const TrackerSimulator sim(o.tracker);
  std::mt19937 rng(o.tracker.seed * 7919u + 17u);
  const std::vector<PointPair> eye = sim.eye_set(rng), pen = sim.pen_set(rng);
  std::mt19937 test_rng(o.tracker.seed * 104729u + 3u);
  const std::vector<PointPair> test_eye =
      sim.sample_box(o.tracker.eye_centre, o.tracker.eye_size, o.test_points_per_region, test_rng);
  const std::vector<PointPair> test_pen =
      sim.sample_box(o.tracker.pen_centre, o.tracker.pen_size, o.test_points_per_region, test_rng);
  if (Status s = core::write_file_atomically(folder + "/eye.csv", point_pairs_csv(eye, nullptr), {.backups = 0}); !s)
    return s;
  if (Status s = core::write_file_atomically(folder + "/pen.csv", point_pairs_csv(pen, nullptr), {.backups = 0}); !s)
    return s;
  std::string test = point_pairs_csv(test_eye, "eye");
  test += point_pairs_csv(test_pen, "pen").substr(std::string("region,mx,my,mz,ox,oy,oz\n").size());
  if (Status s = core::write_file_atomically(folder + "/test.csv", test, {.backups = 0}); !s) return s;

  // The screen: 2000 x 1500 mm, somewhere in the optical frame, grid 100 mm.
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Quat q = glm::angleAxis(0.2 * unit(rng), glm::normalize(Vec3(unit(rng), unit(rng), unit(rng))));
  const Vec3 origin(500.0 * unit(rng), 2000.0 + 300.0 * unit(rng), 300.0 * unit(rng));
  Mat4 screen_to_optical = glm::mat4_cast(q);
  screen_to_optical[3] = glm::dvec4(origin, 1.0);
  const std::string grid = screen_grid_csv(screen_to_optical, 0.3, rng);
  if (Status s = core::write_file_atomically(folder + "/grid.csv", grid, {.backups = 0}); !s) return s;

  std::mt19937 depth_rng(o.tracker.seed * 31u + 5u);
  const std::string depth = depth_samples_csv(simulate_depth_samples(o.viewer, o.depth_samples, depth_rng));
  if (Status s = core::write_file_atomically(folder + "/depth.csv", depth, {.backups = 0}); !s) return s;

  const Mat3 r = glm::mat3_cast(q);
  nlohmann::json truth = {
      {"seed", o.tracker.seed},
      {"screen_origin_optical_mm", {origin.x, origin.y, origin.z}},
      {"screen_y_axis_optical", {r[1].x, r[1].y, r[1].z}},
      {"screen_z_axis_optical", {r[2].x, r[2].y, r[2].z}},
      {"viewer_left_eye_error_mm", {o.viewer.left_error.x, o.viewer.left_error.y, o.viewer.left_error.z}},
      {"viewer_right_eye_error_mm", {o.viewer.right_error.x, o.viewer.right_error.y, o.viewer.right_error.z}},
      {"viewer_screen_depth_error_mm", o.viewer.screen_depth_error},
      {"distortion_at_500mm", o.tracker.distortion_at_500mm},
      {"metal", o.tracker.metal}};
  return core::write_file_atomically(folder + "/truth.json", truth.dump(2) + "\n", {.backups = 0});
}

}  // namespace spatial::calib
