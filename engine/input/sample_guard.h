#pragma once
// SampleGuard: decides, per sensor, which samples are believable. It rejects
// non-finite values, positions outside a plausible tracking volume,
// quaternions far from unit length and jumps faster than a hand can move, and
// reports the sensor lost when no good sample arrived for
// `dropout_timeout_s`. After a dropout, or when several consecutive samples
// agree with each other but not with the last accepted one (the old one was
// the outlier), it re-acquires.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace spatial::input {

struct SampleGuardOptions {
  double max_speed_mm_s = 8000.0;  // hands peak around 5 m/s
  // |x|, |y|, |z| above this: not a pose. 100 m is several times the largest
  // tracked room (optical DTrack halls are ~10-20 m across, magnetic trackers
  // reach a few metres) even with a far-away tracker origin, and keeps every
  // difference and length in the guard finite (1e308 mm would overflow them,
  // and three of those agree with each other well enough to be re-acquired).
  double max_abs_position_mm = 1.0e5;
  double dropout_timeout_s = 0.1;      // no good sample for this long: lost
  double quaternion_tolerance = 0.05;  // | |q| - 1 | above this: bad
  int reacquire_after = 3;             // consistent samples that override the last accepted one
};

enum class SampleVerdict { Accepted, NonFinite, OutOfRange, BadQuaternion, Jump, Reacquired };
const char* verdict_name(SampleVerdict v);

class SampleGuard {
 public:
  explicit SampleGuard(SampleGuardOptions options = {}) : options_(options) {}

  // Judges a sample; accepted ones (Accepted, Reacquired) become the reference.
  // `speed_limited` false (a pointer's readings: RawTrackerFrame::pointer):
  // no Jump, every finite in-range sample is taken.
  SampleVerdict check(double t, const glm::dvec3& position, const glm::dquat& orientation,
                      bool speed_limited = true);
  // Tracked: a good sample within the timeout before `now`.
  bool tracked(double now) const { return has_last_ && now - last_t_ <= options_.dropout_timeout_s; }
  void reset() { has_last_ = false, candidates_ = 0; }

 private:
  SampleGuardOptions options_;
  bool has_last_ = false;
  double last_t_ = 0.0;
  glm::dvec3 last_{0.0};
  int candidates_ = 0;  // consecutive rejected-as-jump samples consistent with each other
  double cand_t_ = 0.0;
  glm::dvec3 cand_{0.0};
};

}  // namespace spatial::input
