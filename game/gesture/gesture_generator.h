#pragma once
// Generators of labelled Clean Up drags for measuring the gesture classifier
// (docs/GESTURES.md), in three sets:
//
// - Classic: the first generator (sinusoid shakes, quick parametric loops,
//   bowed moves). Each simulated user has a style (speed, loop size and
//   roundness, shake rate and amplitude, how curved their moves are, tremor)
//   drawn from a seed; each gesture varies around it in size, speed, 3D
//   orientation, sample rate (60-240 Hz, with timing jitter) and tracker
//   noise. Kept as it was (other tests replay its drags).
// - Wide: the same construction (parametric shapes, min-jerk moves) widened
//   to gestures as designers really make them: relaxed 1-2 s loops,
//   elongated loops, loops with a hesitation, shakes while the hand drifts
//   50-150 mm, slow wide shakes with two or three reversals, shakes after a
//   hold, curved drags, drags with a hesitation, with small corrections, that
//   double back once, slow drags; users with their own pace, sizes, tremor,
//   device rate (60-240 Hz) and dropouts. The classifier's thresholds are
//   tuned on its tuning users only.
// - Independent: a second generator built differently, never tuned on:
//   centripetal Catmull-Rom splines through random waypoints, timed by the
//   two-thirds power law (speed ~ curvature^-1/3) under a bell envelope, with
//   stops at chosen waypoints; correlated (AR(1)) tracker noise, band-limited
//   tremor, any rate in 60-240 Hz, dropouts.
//
// Users are numbered. A user's style and drags come from (set, user number)
// alone; the tuning users are 1 .. kHeldOutFirstUser - 1 and the held-out
// users kHeldOutFirstUser and up, so no user is ever in both.
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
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
  std::string family = "classic";  // the generator's family ("relaxed loop", "drifting shake", ...)
  double rate_hz = 120.0;
  std::vector<double> t;
  std::vector<glm::dvec3> p;  // screen frame, mm
};

// A drag of the classic generator.
LabelledDrag generate_drag(const UserStyle& user, Gesture label, std::mt19937& rng);

// The drag as a trace: a little hover before the press and after the release.
input::Trace drag_trace(const LabelledDrag& drag);

enum class DragSet { Classic, Wide, Independent };
const char* drag_set_name(DragSet set);
std::optional<DragSet> parse_drag_set(std::string_view name);
// The families of a set, in the order their drags are made (moves, copies, deletes).
struct DragFamily {
  const char* name;
  Gesture label;
};
const std::vector<DragFamily>& drag_families(DragSet set);

enum class UserSplit { Tuning, HeldOut };
inline constexpr std::uint32_t kHeldOutFirstUser = 1000000;
const char* user_split_name(UserSplit split);
std::optional<UserSplit> parse_user_split(std::string_view name);

// The drags of one user: `per_family` drags of every family of the set.
std::vector<LabelledDrag> generate_user(DragSet set, std::uint32_t user, int per_family);
// `users` users of a split (the first `users` numbers of its range, from
// `first` within it), `per_family` drags of each family each.
std::vector<LabelledDrag> generate_users(DragSet set, UserSplit split, int users, int per_family,
                                         std::uint32_t first = 0);

struct ConfusionMatrix {
  int counts[3][3] = {};  // [true][decided] over Move, Copy, Delete
  std::vector<double> decision_times[3];
  struct Family {
    std::string name;
    Gesture label = Gesture::Move;
    int counts[3] = {};  // decided Move, Copy, Delete
    int notes = 0;       // decided Move with a fallback note
  };
  std::vector<Family> families;  // in the order first seen
  int notes[3] = {};             // per true class: decided Move with a fallback note
  int total() const;
  double accuracy() const;
  double moves_taken_for_delete() const;  // fraction
};

// Classifies every drag (feeding samples until the release).
ConfusionMatrix evaluate(const std::vector<LabelledDrag>& drags, const GestureOptions& options = {});

// The classic set: `users` users with `per_class` drags of each kind each,
// seed-reproducible.
std::vector<LabelledDrag> generate_dataset(std::uint32_t seed, int users, int per_class);

}  // namespace spatial::game
