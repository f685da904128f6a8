#pragma once
// A magnetic-tracker simulator for tests and docs. The magnetic frame has its
// origin at the field source; the optical (real-space) frame differs from it
// by a rigid transform. A reading of a sensor at true magnetic-frame position
// x is x + d(x) + noise, where the distortion d is a smooth field growing
// with the fourth power of |x| over a small floor (its shape drawn from the seed), optionally
// plus the local bump of a nearby metal object, and the noise grows likewise.
// The sensed orientation turns with the field's local rotation (the polar
// factor of I + grad d). Sampling follows the paper: 60 points in a
// 350 x 250 x 300 mm box around the eyes, 90 in a 500 x 500 x 300 mm box
// for the pen.
#include <cstdint>
#include <random>
#include <vector>

#include "calib/types.h"

namespace spatial::calib {

struct SimulatorOptions {
  std::uint32_t seed = 1;
  double distortion_at_500mm = 5.0;  // mm of displacement at 500 mm from the source (grows with r^4)
  double distortion_floor = 1.2;     // a part that does not fade near the source, as a fraction of the above
  double noise_base = 0.05;          // mm (per axis, standard deviation) near the source
  double noise_at_500mm = 0.2;       // mm added at 500 mm, growing with r^4
  bool metal = false;                // a metal object near the pen's working space
  double metal_strength = 8.0;       // mm at the object's centre
  // Boxes in the magnetic frame (centre, full size), mm.
  Vec3 eye_centre{0.0, 40.0, 0.0}, eye_size{350.0, 250.0, 300.0};
  Vec3 pen_centre{0.0, 600.0, -150.0}, pen_size{500.0, 500.0, 300.0};
  int eye_points = 60, pen_points = 90;
};

class TrackerSimulator {
 public:
  explicit TrackerSimulator(SimulatorOptions options = {});

  const SimulatorOptions& options() const { return options_; }
  // Optical = to_optical() * magnetic-frame position (the undistorted truth).
  const Mat4& to_optical() const { return to_optical_; }

  // The distortion-free reading would be x; this is the distorted one (no noise).
  Vec3 distort(const Vec3& true_magnetic) const;
  Mat3 distortion_jacobian(const Vec3& true_magnetic) const;  // d distort / dx
  double noise_sigma(const Vec3& true_magnetic) const;

  // A noisy reading of a sensor at `true_magnetic`, with its optical truth.
  PointPair measure(const Vec3& true_magnetic, std::mt19937& rng) const;
  // A noisy magnetic pose of a sensor whose true pose is given in the optical frame.
  Pose measure_pose(const Pose& optical, std::mt19937& rng) const;

  // Uniform samples in a box (magnetic frame) measured by the simulated tracker.
  std::vector<PointPair> sample_box(const Vec3& centre, const Vec3& size, int count, std::mt19937& rng) const;
  std::vector<PointPair> eye_set(std::mt19937& rng) const;
  std::vector<PointPair> pen_set(std::mt19937& rng) const;

 private:
  SimulatorOptions options_;
  Mat4 to_optical_{1.0}, to_magnetic_{1.0};
  Mat3 mix_{1.0};              // the field's linear shape
  Vec3 wave_[3], phase_{0.0};  // its smooth variation
  Vec3 metal_centre_{0.0};
};

}  // namespace spatial::calib
