#include "calib/simulated_rig.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.h"

namespace spatial::calib {

namespace {

Mat4 rig_transform(const RigOptions& o) {
  const double deg = 3.14159265358979323846 / 180.0;
  const Quat yaw = glm::angleAxis(o.source_yaw_deg * deg, Vec3(0.0, 0.0, 1.0));
  const Quat tilt = glm::angleAxis(o.source_tilt_deg * deg, yaw * Vec3(1.0, 0.0, 0.0));
  Mat4 m = glm::mat4_cast(tilt * yaw);
  m[3] = glm::dvec4(o.source_mm, 1.0);
  return m;
}

// A screen-frame box as the magnetic-frame box that holds it.
void box_in_magnetic(const Mat4& screen_to_magnetic, const Vec3& centre, const Vec3& size, Vec3& m_centre,
                     Vec3& m_size) {
  m_centre = Vec3(screen_to_magnetic * glm::dvec4(centre, 1.0));
  const Mat3 r(screen_to_magnetic);
  for (int row = 0; row < 3; ++row) {
    m_size[row] = 0.0;
    for (int c = 0; c < 3; ++c) m_size[row] += std::abs(r[c][row]) * size[c];
  }
}

// The head sensor facing the screen: its +X toward the screen (screen -X), turned 180 degrees about Z.
const Quat kFacingScreen(0.0, 0.0, 0.0, 1.0);

Status write(const std::string& path, const std::string& text) {
  return core::write_file_atomically(path, text, {.backups = 0});
}

}  // namespace

SimulatorOptions SimulatedRig::tracker_options(const RigOptions& o, const Mat4& magnetic_to_screen) {
  SimulatorOptions t;
  t.seed = o.seed;
  t.distortion_at_500mm = o.distortion_at_500mm;
  t.noise_at_500mm = o.noise_at_500mm;
  const Mat4 to_magnetic = glm::inverse(magnetic_to_screen);
  box_in_magnetic(to_magnetic, o.head_box_centre_mm, o.head_box_size_mm, t.eye_centre, t.eye_size);
  box_in_magnetic(to_magnetic, o.pen_box_centre_mm, o.pen_box_size_mm, t.pen_centre, t.pen_size);
  t.eye_points = o.head_points;
  t.pen_points = o.pen_points;
  return t;
}

SimulatedRig::SimulatedRig(RigOptions options)
    : options_(options),
      magnetic_to_screen_(rig_transform(options_)),
      tracker_(tracker_options(options_, magnetic_to_screen_)),
      optical_to_screen_(magnetic_to_screen_ * glm::inverse(tracker_.to_optical())) {}

Pose SimulatedRig::raw_reading(const Pose& screen, std::mt19937& rng) const {
  const Mat4 screen_to_optical = glm::inverse(optical_to_screen_);
  const Pose optical{Vec3(screen_to_optical * glm::dvec4(screen.position, 1.0)),
                     glm::normalize(glm::quat_cast(Mat3(screen_to_optical)) * screen.orientation)};
  return tracker_.measure_pose(optical, rng);
}

Pose SimulatedRig::head_pose(const Vec3& midpoint, const Quat& turn) const {
  const Quat q = glm::normalize(turn * kFacingScreen);
  return {midpoint - q * options_.eyes_in_head_mm, q};
}

Status SimulatedRig::write_calibration_measurements(const std::string& folder) const {
  std::mt19937 rng(options_.seed * 7919u + 17u);
  if (Status s = write(folder + "/eye.csv", point_pairs_csv(tracker_.eye_set(rng))); !s) return s;
  if (Status s = write(folder + "/pen.csv", point_pairs_csv(tracker_.pen_set(rng))); !s) return s;
  if (Status s = write(folder + "/grid.csv", screen_grid_csv(glm::inverse(optical_to_screen_), 0.3, rng)); !s) return s;

  // The lens marks: the designer sits still, head a little turned each time,
  // and touches each mark with the pen tip several times.
  std::normal_distribution<double> sway(0.0, 4.0), turn_deg(0.0, 3.0), touch(0.0, 0.4);
  const double deg = 3.14159265358979323846 / 180.0;
  for (const int side : {-1, +1}) {
    std::string csv = "hx,hy,hz,hqw,hqx,hqy,hqz,px,py,pz\n";
    for (int k = 0; k < options_.mark_readings; ++k) {
      const Vec3 mid = options_.head_box_centre_mm + Vec3(sway(rng), sway(rng), sway(rng));
      const Quat turn = glm::angleAxis(turn_deg(rng) * deg, Vec3(0.0, 0.0, 1.0)) *
                        glm::angleAxis(turn_deg(rng) * deg, Vec3(0.0, 1.0, 0.0));
      const Pose head = head_pose(mid, turn);
      // Left eye at -Y (screen) when facing the screen; the mark in front of it, toward the screen.
      const Vec3 eye = mid + turn * Vec3(0.0, side * 0.5 * options_.ipd_mm, 0.0);
      const Vec3 mark = eye + turn * Vec3(-options_.eye_relief_mm, 0.0, 0.0);
      const Pose head_raw = raw_reading(head, rng);
      const Pose pen_raw = raw_reading({mark + Vec3(touch(rng), touch(rng), touch(rng)), Quat(1, 0, 0, 0)}, rng);
      char line[320];
      std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%.7f,%.7f,%.7f,%.7f,%.4f,%.4f,%.4f\n", head_raw.position.x,
                    head_raw.position.y, head_raw.position.z, head_raw.orientation.w, head_raw.orientation.x,
                    head_raw.orientation.y, head_raw.orientation.z, pen_raw.position.x, pen_raw.position.y,
                    pen_raw.position.z);
      csv += line;
    }
    if (Status s = write(folder + (side < 0 ? "/left_marks.csv" : "/right_marks.csv"), csv); !s) return s;
  }

  std::mt19937 depth_rng(options_.seed * 31u + 5u);
  if (Status s = write(folder + "/depth.csv",
                       depth_samples_csv(simulate_depth_samples(options_.viewer, options_.depth_samples, depth_rng)));
      !s)
    return s;

  nlohmann::json truth = {{"seed", options_.seed},
                          {"source_mm", {options_.source_mm.x, options_.source_mm.y, options_.source_mm.z}},
                          {"distortion_at_500mm", options_.distortion_at_500mm},
                          {"noise_at_500mm", options_.noise_at_500mm},
                          {"eyes_in_head_mm",
                           {options_.eyes_in_head_mm.x, options_.eyes_in_head_mm.y, options_.eyes_in_head_mm.z}},
                          {"ipd_mm", options_.ipd_mm}};
  nlohmann::json b = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) b.push_back(optical_to_screen_[c][r]);
  truth["optical_to_screen_column_major"] = b;
  return write(folder + "/truth.json", truth.dump(2) + "\n");
}

}  // namespace spatial::calib
