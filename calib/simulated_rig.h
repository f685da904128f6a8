#pragma once
// A simulated stereo-wall rig: a magnetic tracker (calib/tracker_simulator.h)
// whose source stands beside the designer in front of the screen, a head
// sensor on the glasses and a pen. It turns what a designer did, written in
// the screen frame (a scripted session), into what the tracker would have
// reported — raw magnetic-frame readings with the field's distortion and the
// tracker's noise — and writes the measurements the calibration procedure
// takes (the paper's section 4), so that `spatial-calib fit / screen / eyes /
// depth` make the calibration that undoes it:
//
//   eye.csv, pen.csv      magnetic/optical point pairs in boxes around the
//                         head and the pen's working space (for A)
//   grid.csv              the projected 100 mm grid measured optically (B)
//   left_marks.csv,       raw head + pen readings with the pen tip on the
//   right_marks.csv       glasses' lens marks (the eye model)
//   depth.csv             the simulated viewer's depth samples (C)
//   truth.json            the rig's hidden truth
//
// Frames: screen (the application's: origin at the screen centre, Y right, Z
// up, X toward the viewer, mm); optical (the reference tracker's); magnetic
// (the field source's). The rig fixes magnetic -> screen; B follows from the
// simulator's optical frame.
#include <random>
#include <string>

#include "calib/simulated_datasets.h"
#include "calib/tracker_simulator.h"
#include "calib/types.h"
#include "engine/core/result.h"

namespace spatial::calib {

struct RigOptions {
  std::uint32_t seed = 11;
  double distortion_at_500mm = 5.0;  // mm, as the paper's uncorrected errors
  double noise_at_500mm = 0.2;       // mm (sigma per axis), growing with r^4
  // The field source, screen frame, and how its axes are turned from the
  // screen's (a turn about Z, then a tilt about the turned X).
  Vec3 source_mm{560.0, 60.0, -360.0};
  double source_yaw_deg = 98.0, source_tilt_deg = 7.0;
  // Where calibration points are taken (screen frame centres and sizes).
  Vec3 head_box_centre_mm{800.0, 120.0, 90.0}, head_box_size_mm{320.0, 420.0, 380.0};  // and the shoulder
  Vec3 pen_box_centre_mm{150.0, 100.0, 30.0}, pen_box_size_mm{340.0, 740.0, 420.0};  // and the menu
  int head_points = 80, pen_points = 160;
  // The glasses: the eyes' midpoint in the head sensor's frame (whose +X
  // faces the screen when the designer does), and the lens marks' distance
  // in front of the eyes.
  Vec3 eyes_in_head_mm{20.0, 0.0, -40.0};
  double ipd_mm = 63.0, eye_relief_mm = 12.0;
  int mark_readings = 12;
  SimulatedViewer viewer;
  int depth_samples = 40;
};

class SimulatedRig {
 public:
  explicit SimulatedRig(RigOptions options = {});

  const RigOptions& options() const { return options_; }
  const TrackerSimulator& tracker() const { return tracker_; }
  const Mat4& magnetic_to_screen() const { return magnetic_to_screen_; }
  const Mat4& optical_to_screen() const { return optical_to_screen_; }  // the true B

  // The raw reading of a sensor whose true pose is `screen` (noise from rng).
  Pose raw_reading(const Pose& screen, std::mt19937& rng) const;

  // Writes the measurement files listed above into `folder` (which must exist).
  Status write_calibration_measurements(const std::string& folder) const;

  // The head sensor's pose for eyes at `midpoint` (screen frame) when the
  // designer faces the screen, turned by `turn` (screen frame).
  Pose head_pose(const Vec3& midpoint, const Quat& turn = Quat(1.0, 0.0, 0.0, 0.0)) const;

 private:
  static SimulatorOptions tracker_options(const RigOptions& o, const Mat4& magnetic_to_screen);
  RigOptions options_;
  Mat4 magnetic_to_screen_{1.0};
  TrackerSimulator tracker_;
  Mat4 optical_to_screen_{1.0};
};

}  // namespace spatial::calib
