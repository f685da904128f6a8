#pragma once
// A generator of labelled Clean Up drags for measuring the gesture
// classifier (docs/GESTURES.md). Each simulated user has a style (speed,
// loop size and roundness, shake rate and amplitude, how curved their moves
// are, tremor) drawn from a seed; each gesture varies around it in size,
// speed, 3D orientation, sample rate (60-240 Hz, with timing jitter) and
// tracker noise. Evaluations split by user, so no user is in both halves.
#include <cstdint>
#include <random>
#include <vector>

#include "engine/input/trace.h"
#include "game/gesture/gesture_classifier.h"

namespace spatial::game {

struct UserStyle {
  double speed = 1.0;         // scales every speed
  double loop_radius = 25.0;  // mm
  double loop_aspect = 1.2;   // ellipse axes ratio
  double loop_turns = 1.1;    // 1 = exactly one turn
  double shake_hz = 4.0;
  double shake_mm = 20.0;  // amplitude
  double move_bow = 0.1;   // lateral bow of moves, fraction of the length
  double tremor_mm = 0.3;
};
UserStyle random_user(std::mt19937& rng);

struct LabelledDrag {
  Gesture label = Gesture::Move;
  double rate_hz = 120.0;
  std::vector<double> t;
  std::vector<glm::dvec3> p;  // screen frame, mm
};

LabelledDrag generate_drag(const UserStyle& user, Gesture label, std::mt19937& rng);

// The drag as a trace: a little hover before the press and after the release.
input::Trace drag_trace(const LabelledDrag& drag);

struct ConfusionMatrix {
  int counts[3][3] = {};  // [true][decided] over Move, Copy, Delete
  std::vector<double> decision_times[3];
  int total() const;
  double accuracy() const;
  double moves_taken_for_delete() const;  // fraction
};

// Classifies every drag (feeding samples until the release).
ConfusionMatrix evaluate(const std::vector<LabelledDrag>& drags, const GestureOptions& options = {});

// `users` users with `per_class` drags of each kind each, seed-reproducible.
std::vector<LabelledDrag> generate_dataset(std::uint32_t seed, int users, int per_class);

}  // namespace spatial::game
