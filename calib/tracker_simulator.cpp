#include "calib/tracker_simulator.h"

#include <cmath>

#include "calib/correction.h"

namespace spatial::calib {

TrackerSimulator::TrackerSimulator(SimulatorOptions options) : options_(options) {
  std::mt19937 rng(options_.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // Optical frame: rotated by up to ~20 degrees and offset by up to 400 mm.
  const Vec3 axis = glm::normalize(Vec3(unit(rng), unit(rng), unit(rng)) + Vec3(0.0, 0.0, 1e-3));
  const double angle = 0.35 * unit(rng);
  const Quat q = glm::angleAxis(angle, axis);
  to_optical_ = glm::mat4_cast(q);
  to_optical_[3] = glm::dvec4(400.0 * unit(rng), 400.0 * unit(rng), 1000.0 + 200.0 * unit(rng), 1.0);
  to_magnetic_ = glm::inverse(to_optical_);
  // The field's shape: a random linear part (radial and shear) and waves.
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) mix_[c][r] = (r == c ? 0.6 : 0.0) + 0.5 * unit(rng);
  for (Vec3& w : wave_) w = Vec3(unit(rng), unit(rng), unit(rng)) / 120.0;
  phase_ = Vec3(3.0 * unit(rng), 3.0 * unit(rng), 3.0 * unit(rng));
  metal_centre_ =
      options_.pen_centre + Vec3(0.3 * options_.pen_size.x * unit(rng), 0.3 * options_.pen_size.y * unit(rng),
                                 0.3 * options_.pen_size.z * unit(rng));
}

Vec3 TrackerSimulator::distort(const Vec3& x) const {
  // d(x) = D [ (r/500)^4 (M x/r + w(x)) + floor w(x) ]: smooth everywhere
  // ((r^4) x / r = r^3 x), steep far from the source, and with a smooth
  // wave part w that does not vanish near it.
  const double r = glm::length(x);
  const double grow = std::pow(r / 500.0, 4.0);
  Vec3 waves(0.0);
  for (int c = 0; c < 3; ++c) waves[c] = 0.4 * std::sin(glm::dot(wave_[c], x) + phase_[c]);
  const Vec3 radial = r > 0.0 ? mix_ * (x / r) : Vec3(0.0);
  Vec3 out = x + options_.distortion_at_500mm * (grow * (radial + waves) + options_.distortion_floor * waves);
  if (options_.metal) {
    const Vec3 rel = x - metal_centre_;
    const double w = 150.0;
    const double bump = options_.metal_strength * std::exp(-glm::dot(rel, rel) / (2.0 * w * w));
    out += bump * Vec3(std::cos(rel.y / w), std::sin(rel.x / w), 0.5);
  }
  return out;
}

Mat3 TrackerSimulator::distortion_jacobian(const Vec3& x) const {
  const double h = 1e-3;
  Mat3 j;
  for (int c = 0; c < 3; ++c) {
    Vec3 e(0.0);
    e[c] = h;
    j[c] = (distort(x + e) - distort(x - e)) / (2.0 * h);
  }
  return j;
}

double TrackerSimulator::noise_sigma(const Vec3& x) const {
  return options_.noise_base + options_.noise_at_500mm * std::pow(glm::length(x) / 500.0, 4.0);
}

PointPair TrackerSimulator::measure(const Vec3& x, std::mt19937& rng) const {
  std::normal_distribution<double> g(0.0, noise_sigma(x));
  return {distort(x) + Vec3(g(rng), g(rng), g(rng)), Vec3(to_optical_ * glm::dvec4(x, 1.0))};
}

Pose TrackerSimulator::measure_pose(const Pose& optical, std::mt19937& rng) const {
  const Vec3 x = Vec3(to_magnetic_ * glm::dvec4(optical.position, 1.0));
  const Quat to_mag = glm::quat_cast(Mat3(to_magnetic_));
  const Mat3 turn = nearest_rotation(distortion_jacobian(x));
  std::normal_distribution<double> g(0.0, noise_sigma(x));
  Pose out;
  out.position = distort(x) + Vec3(g(rng), g(rng), g(rng));
  out.orientation = glm::normalize(glm::quat_cast(turn) * to_mag * optical.orientation);
  return out;
}

std::vector<PointPair> TrackerSimulator::sample_box(const Vec3& centre, const Vec3& size, int count,
                                                    std::mt19937& rng) const {
  std::uniform_real_distribution<double> unit(-0.5, 0.5);
  std::vector<PointPair> out;
  for (int k = 0; k < count; ++k) out.push_back(measure(centre + size * Vec3(unit(rng), unit(rng), unit(rng)), rng));
  return out;
}

std::vector<PointPair> TrackerSimulator::eye_set(std::mt19937& rng) const {
  return sample_box(options_.eye_centre, options_.eye_size, options_.eye_points, rng);
}
std::vector<PointPair> TrackerSimulator::pen_set(std::mt19937& rng) const {
  return sample_box(options_.pen_centre, options_.pen_size, options_.pen_points, rng);
}

}  // namespace spatial::calib
