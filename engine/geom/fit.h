#pragma once
// Curves from data: interpolation of clicked points, least-squares
// approximation of tracker samples to a tolerance, and incremental fitting of
// a stroke while it is drawn. Failures (too few points, coincident points,
// non-finite samples) come back as errors naming the offending index.
#include <optional>
#include <span>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/nurbs_curve.h"

namespace spatial::geom {

enum class Parameterization { Uniform, ChordLength, Centripetal };

// Parameters in [0, 1] for a point sequence (first 0, last 1). Precondition:
// consecutive points distinct (checked by the fitting functions).
std::vector<double> parameterize(std::span<const Vec3> points, Parameterization method);

inline constexpr int kInterpolationMaxDegree = 15;  // the kernel's highest degree

struct InterpolationOptions {
  int degree = 3;  // in [1, kInterpolationMaxDegree]; lowered automatically when there are too few points
  Parameterization parameterization = Parameterization::Centripetal;
  // End tangent directions (any length; scaled to the chord length).
  std::optional<Vec3> start_tangent{}, end_tangent{};
};

// The clamped B-spline of the requested degree through every point at its
// parameter (global interpolation, The NURBS Book 9.2.1-9.2.2), knots by
// averaging, domain [0, 1]. Needs >= 2 points, no two consecutive equal.
// The system is banded and solved sparse: O(n p^2) time and memory.
Result<NurbsCurve> interpolate(std::span<const Vec3> points, const InterpolationOptions& options = {});

struct ApproximationOptions {
  int degree = 3;
  double tolerance = 0.5;  // max distance from a sample to the curve, mm
  Parameterization parameterization = Parameterization::ChordLength;
  // Weight of the second-difference penalty on control points, relative to the
  // data term. Keeps sparse stretches from oscillating.
  double smoothing = 1e-4;
  int max_control_points = 0;  // 0: up to the number of samples
};

struct Approximation {
  NurbsCurve curve;
  double max_error = 0.0;      // max |C(t_k) - Q_k| over samples (an upper bound of the distance)
  std::vector<double> params;  // per kept sample
  int samples_used = 0;        // after dropping repeated samples
};

// Least squares with both end samples interpolated, the fewest control points
// whose fit is within `tolerance` (searched by doubling then bisection), knots
// placed so every span holds data (The NURBS Book eq. 9.68). If even the
// richest fit misses the tolerance, the best one is returned with its error.
// Each trial is a banded sparse solve, O(samples p^2); about 2 log2(samples) trials.
Result<Approximation> approximate(std::span<const Vec3> samples, const ApproximationOptions& options = {});

struct StrokeFitterOptions {
  int degree = 3;
  double knot_spacing = 12.0;        // mm of stroke per knot span
  double min_sample_spacing = 0.25;  // samples closer to the previous one are dropped, mm
  int window_spans = 4;              // >= 2 spans refitted per sample; older control points are frozen
                                     // (exactly, unless one sample jumps more than window_spans spans)
  double smoothing = 1e-3;
};

// Fits a stroke sample by sample with bounded work per sample: the curve is a
// clamped B-spline with knots every `knot_spacing` mm of chord length. Each new
// sample refits only the control points of the last `window_spans` spans (plus
// the degree) by penalised least squares against the samples they influence,
// the older ones staying frozen, so the cost does not grow with the stroke.
// The first and the latest samples are interpolated, so the drawn line stays
// attached to the pen.
class StrokeFitter {
 public:
  explicit StrokeFitter(StrokeFitterOptions options = {});

  void reset();
  // Adds a sample; returns false (and changes nothing) when it is not finite
  // or within min_sample_spacing of the previous accepted sample.
  bool add_sample(const Vec3& position);

  // The current curve; valid (passes validate()) once two samples were accepted.
  const NurbsCurve& curve() const { return curve_; }
  bool has_curve() const { return samples_.size() >= 2; }
  std::size_t sample_count() const { return samples_.size(); }
  std::span<const Vec3> samples() const { return samples_; }
  int frozen_control_points() const { return frozen_; }
  // Samples and unknowns in the last update (bounded, for tests and profiling).
  int last_update_samples() const { return last_samples_; }
  int last_update_unknowns() const { return last_unknowns_; }
  // Max |C(s_k) - Q_k| over the samples of the last update's window.
  double last_window_error() const { return last_error_; }

 private:
  void refit();

  StrokeFitterOptions options_;
  std::vector<Vec3> samples_;
  std::vector<double> arc_;  // cumulative chord length per sample
  NurbsCurve curve_;
  int frozen_ = 0;
  int last_samples_ = 0, last_unknowns_ = 0;
  double last_error_ = 0.0;
};

}  // namespace spatial::geom
