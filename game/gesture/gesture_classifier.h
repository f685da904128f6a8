#pragma once
// Classifies a drag on a selected object (Clean Up mode), after the paper: a
// plain drag moves the object, a loop drawn at the start of the drag copies
// it, a shaking motion deletes it. Decided from the geometry of the pen's
// path, sample by sample, as soon as the evidence is clear, and at the
// latest `decide_by_s` after the press (or at the release).
//
// The path is smoothed (1€ filter) and resampled every `step_mm` along its
// length, which makes the features independent of the sample rate and of
// the speed (a relaxed loop and a hurried one are the same path). Features,
// all rotation-invariant in 3D and O(1) per resampled point:
// - turning: the magnitude of the vector sum of the turning angles times
//   their axes. A loop adds up to 360 degrees; noise, zigzags and S-curves
//   cancel (a random walk grows only like the square root of its length).
// - corners: vertices where the direction over the preceding `chord`
//   resampled steps and the direction over the following ones differ by more
//   than `corner_deg` (the sharpest vertex of each run). They cut the path
//   into strokes.
// - shake reversals: corners between two strokes that point back against
//   each other once the hand's drift is taken out (the drift: the mean
//   velocity over the latest even number of whole strokes, which a shake's
//   back-and-forth cancels), both at least `min_stroke_mm` long (half that
//   for the first and the current, partial, strokes). A drifting shake is a
//   zigzag whose raw corners can be well under 180 degrees; without its drift
//   it is a line traced back and forth.
// - roundness: minor over major spread of the path (principal axes, from
//   running sums) when the turning first reached `loop_deg_late`: a loop is
//   roundish, a shake traced as a flat ellipse is not.
// Rules (docs/GESTURES.md): `shake_reversals` reversals delete; turning of
// `loop_deg` on a round path copies; a straight path of `move_path_mm`
// without corners moves. At the deadline or the release: 2 reversals of wide
// strokes on a flat path delete, `loop_deg_late` of turning on a round path
// copies, anything else moves (the harmless default: a move can be undone
// with no loss, a deletion is only taken on clear evidence); a move that came
// close to a loop or a shake says so (fallback()).
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "engine/input/one_euro_filter.h"

namespace spatial::game {

enum class Gesture { Undecided, Move, Copy, Delete };
const char* gesture_name(Gesture g);

struct GestureOptions {
  double step_mm = 4.0;
  int chord = 2;             // resampled steps on each side of a vertex for the corner test
  double corner_deg = 85.0;  // a corner turns by more
  int wide_chord = 4;        // the same over longer chords: a U-turn
  double wide_corner_deg = 120.0;
  // A drifting shake's zigzag: a corner of drift_corner_deg once the drift
  // (from the strokes, else the mean velocity so far) is taken out of the
  // chords, where the path itself turns by raw_corner_deg.
  double drift_corner_deg = 120.0;
  double raw_corner_deg = 50.0;
  double min_stroke_mm = 10.0;
  double reversal_cos = -0.5;  // consecutive strokes, drift removed, point back against each other
  int shake_reversals = 3;
  // Late rule: two reversals delete when their three strokes are alike (the
  // outer ones between `alike` and 1 / `alike` of the middle one; a plain
  // drag's correction is much shorter than the drag) and the middle one took
  // at most `pair_stroke_s`.
  double alike = 0.4;
  double pair_stroke_s = 0.7;
  double loop_deg = 300.0;
  double loop_deg_late = 270.0;
  double circling_deg = 560.0;  // a flat path turning this much is a shake traced as an ellipse
  double min_loop_roundness = 0.27;
  double min_loop_minor_mm = 3.0;   // standard deviation across a loop
  double loop_closure = 0.45;       // 4 pi area / path^2 of a loop (a circle traced once: 1)
  double clear_loop_closure = 0.6;  // decides a loop even with two reversals (an elongated loop's tips)
  double move_path_mm = 150.0;
  double move_turn_deg = 35.0;
  double decide_by_s = 3.0;
  // Near misses (a move that says so): this much turning, or shake reversals
  // on strokes at least this long.
  double near_loop_deg = 200.0;
  double near_stroke_mm = 5.0;
  // A flat path (roundness under flat_roundness) near_shake_path times longer
  // than its reach went back and forth.
  double flat_roundness = 0.2;
  double near_shake_path = 3.0;
  input::OneEuroParams smoothing{120.0, 15.0, 0.05, 1.0};
};

struct GestureFeatures {
  double elapsed_s = 0.0;
  double path_mm = 0.0;
  double reach_mm = 0.0;  // farthest distance from the start
  double turning_deg = 0.0;
  double max_turning_deg = 0.0;  // the most the turning reached
  int corners = 0;
  int reversals = 0;           // shake reversals (strokes of min_stroke_mm)
  int small_reversals = 0;     // the same on strokes of near_stroke_mm
  double stroke_mm = 0.0;      // median length of the shake's strokes, drift removed
  bool reversal_pair = false;  // two reversals in a row on alike strokes
  int resampled = 0;
  double roundness = -1.0;   // when the turning first reached loop_deg_late (-1: never)
  double minor_mm = 0.0;     // the path's spread across, then
  double closure = 0.0;      // 4 pi area / path^2 then (a circle traced once: 1)
  double closure_now = 0.0;  // the same for the whole path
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
  // After the release, when the decision is Move but the drag came close to
  // a loop or a shake: what to tell the designer ("loop not closed: moved",
  // "shake too small: moved", ...); empty otherwise.
  const std::string& fallback() const { return fallback_; }

 private:
  struct Corner {
    int index;
    double angle_deg;
  };
  void on_resampled();
  void add_corner();
  void analyse_strokes();
  Gesture late_rule() const;
  struct Spread {
    double ratio = 0.0, minor_mm = 0.0;
  };
  Spread spread(const glm::dvec3& drift) const;
  bool round(const Spread& s) const;
  double closure() const;
  void take_roundness();
  void decide(Gesture g);
  void note_near_miss();

  GestureOptions options_;
  input::OneEuroFilter3 filter_;
  bool started_ = false;
  double t0_ = 0.0, now_ = 0.0, last_dt_ = 0.0;
  glm::dvec3 last_filtered_{0.0};
  double last_filtered_t_ = 0.0;
  std::vector<glm::dvec3> points_;  // resampled
  std::vector<double> times_;       // their times
  std::vector<double> turning_at_;  // the turning up to each
  glm::dvec3 turning_{0.0};         // sum of turn angle x unit axis
  // Running sums for the roundness: of 1, t, t^2, p, t p and p p^T (t from the press).
  double sum_n_ = 0.0, sum_t_ = 0.0, sum_tt_ = 0.0;
  glm::dvec3 sum_p_{0.0}, sum_tp_{0.0};
  glm::dmat3 sum_pp_{0.0};
  glm::dvec3 drift_{0.0};  // mm/s, from the strokes
  glm::dvec3 area_{0.0};   // vector area swept from the first point
  std::vector<Corner> corners_;
  int run_best_ = -1;  // the sharpest vertex of the current run over corner_deg
  double run_angle_ = 0.0;
  GestureFeatures features_;
  Gesture decision_ = Gesture::Undecided;
  double decided_after_ = 0.0;
  std::string fallback_;
};

}  // namespace spatial::game
