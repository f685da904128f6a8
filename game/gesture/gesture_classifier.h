#pragma once
// Classifies a drag on a selected object (Clean Up mode), after the paper: a
// plain drag moves the object, a loop drawn at the start of the drag copies
// it, a shaking motion deletes it. Decided from the turning of the pen's
// path, sample by sample, as soon as the evidence is clear, and at the
// latest `decide_by_s` after the press (0.7 s, the paper's window).
//
// The path is smoothed (1€ filter) and resampled every `step_mm` along its
// length, which makes the features independent of the sample rate and of
// the speed. Features (Rubine/Lipscomb style, in 3D):
// - reversals: vertices where the direction over the preceding `chord`
//   resampled steps and the direction over the following ones differ by more
//   than `reversal_deg` (a shake is a run of these; loops and curved moves
//   turn gradually and never trigger them);
// - turning: the magnitude of the vector sum of the turning angles times
//   their axes. A planar loop adds up to 360 degrees; noise and S-curves
//   cancel (a random walk grows only like the square root of its length);
// - path length, and the time since the press.
// - roundness: the minor over the major spread of the path (a loop is
//   roundish; a flat ellipse traced back and forth is a shake).
// Rules: delete at `reversals_for_delete` reversals; copy when the turning
// reaches `loop_deg` with no reversal and a round path (a flat one deletes); move once the path is `move_path_mm`
// long while turning less than `move_turn_deg` without reversals; at the
// deadline (or the release): 2+ reversals delete, so does one reversal on a
// path 1.8x longer than its reach (a short shake), `loop_deg_late` of turning
// copies, anything else moves (the harmless default: a move can be undone
// with no loss, a deletion is only taken on clear evidence).
#include <glm/vec3.hpp>
#include <vector>

#include "engine/input/one_euro_filter.h"

namespace spatial::game {

enum class Gesture { Undecided, Move, Copy, Delete };
const char* gesture_name(Gesture g);

struct GestureOptions {
  double step_mm = 4.0;
  int chord = 2;  // resampled steps on each side of a vertex for the reversal test
  double reversal_deg = 120.0;
  int reversals_for_delete = 3;
  double loop_deg = 300.0;
  double loop_deg_late = 240.0;
  double min_loop_roundness = 0.4;
  double shake_path_ratio =
      1.8;  // late rule: path / reach of a short shake  // minor / major spread of a loop's path (a circle: 1)
  double move_path_mm = 130.0;
  double move_turn_deg = 40.0;
  double decide_by_s = 0.7;
  input::OneEuroParams smoothing{120.0, 15.0, 0.05, 1.0};
};

struct GestureFeatures {
  double elapsed_s = 0.0;
  double path_mm = 0.0;
  double reach_mm = 0.0;  // farthest distance from the start
  double turning_deg = 0.0;
  int reversals = 0;
  int resampled = 0;
  double roundness = 0.0;  // computed when a loop is considered
};

class GestureClassifier {
 public:
  explicit GestureClassifier(GestureOptions options = {});

  void reset();
  // A pen sample of the drag (screen frame, mm). Returns the decision so far:
  // Undecided until the evidence is clear, then the same decision for the
  // rest of the drag.
  Gesture add(double t, const glm::dvec3& position);
  // The button was released: decides now if not yet decided.
  Gesture finish();

  Gesture decision() const { return decision_; }
  double decided_after_s() const { return decided_after_; }  // since the press
  const GestureFeatures& features() const { return features_; }

 private:
  void on_resampled();
  Gesture late_rule() const;
  double roundness() const;
  void decide(Gesture g);

  GestureOptions options_;
  input::OneEuroFilter3 filter_;
  bool started_ = false;
  double t0_ = 0.0, now_ = 0.0, last_dt_ = 0.0;
  std::vector<glm::dvec3> points_;  // resampled
  glm::dvec3 turning_{0.0};         // sum of turn angle x unit axis
  int refractory_ = 0;
  GestureFeatures features_;
  Gesture decision_ = Gesture::Undecided;
  double decided_after_ = 0.0;
};

}  // namespace spatial::game
