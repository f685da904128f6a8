#include "game/gesture/gesture_classifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

#include "engine/ecs/registry.h"
#include "game/gesture/drag_gesture_system.h"
#include "game/gesture/gesture_generator.h"

namespace spatial::game {
namespace {

constexpr double kPi = std::numbers::pi;

void print(const char* what, const ConfusionMatrix& m) {
  std::printf("  %s: %.2f%%, moves deleted %.2f%% | move %d %d %d | copy %d %d %d | delete %d %d %d\n", what,
              100.0 * m.accuracy(), 100.0 * m.moves_taken_for_delete(), m.counts[0][0], m.counts[0][1], m.counts[0][2],
              m.counts[1][0], m.counts[1][1], m.counts[1][2], m.counts[2][0], m.counts[2][1], m.counts[2][2]);
  for (const auto& f : m.families) {
    const int n = f.counts[0] + f.counts[1] + f.counts[2];
    const int right = f.counts[f.label == Gesture::Move ? 0 : f.label == Gesture::Copy ? 1 : 2];
    if (right < n) std::printf("    %s: %d of %d wrong\n", f.name.c_str(), n - right, n);
  }
}

// The targets (issue 15, item 9) on users the thresholds were never
// tuned on.
TEST(GestureClassifier, HeldOutUsersOfTheWideGeneratorMeetTheTargets) {
  const auto data = generate_users(DragSet::Wide, UserSplit::HeldOut, 150, 2, 5000);
  const ConfusionMatrix m = evaluate(data);
  print("wide, held-out", m);
  EXPECT_GE(m.accuracy(), 0.99);
  EXPECT_LE(m.moves_taken_for_delete(), 0.01);
  GestureOptions o;
  for (const auto& times : m.decision_times)
    for (double t : times) EXPECT_LE(t, o.decide_by_s + 0.05);
}

TEST(GestureClassifier, ClassicGeneratorStillMeetsTheTargets) {
  const auto data = generate_dataset(20261216u, 120, 6);
  const ConfusionMatrix m = evaluate(data);
  print("classic, seed 20261216", m);
  EXPECT_GE(m.accuracy(), 0.99);
  EXPECT_LE(m.moves_taken_for_delete(), 0.01);
}

TEST(GestureClassifier, IndependentGeneratorIsReportedNotTunedOn) {
  // A second generator built differently (splines through waypoints, the
  // two-thirds power law); never tuned on. It scores lower (docs/GESTURES.md):
  // this guards against regressions only, below the measured figure.
  const auto data = generate_users(DragSet::Independent, UserSplit::HeldOut, 150, 2, 5000);
  const ConfusionMatrix m = evaluate(data);
  print("independent, held-out", m);
  EXPECT_GE(m.accuracy(), 0.96);
  EXPECT_LE(m.moves_taken_for_delete(), 0.01);
}

TEST(GestureGenerator, TuningAndHeldOutUsersNeverOverlap) {
  // The tuning range ends where the held-out one begins.
  EXPECT_EQ(generate_users(DragSet::Wide, UserSplit::Tuning, 5, 1, kHeldOutFirstUser - 2).size(),
            drag_families(DragSet::Wide).size());
  // A user's drags come from the user's number alone.
  const auto a = generate_user(DragSet::Wide, 7, 1), b = generate_user(DragSet::Wide, 7, 1);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[3].p, b[3].p);
  const auto tuning = generate_users(DragSet::Wide, UserSplit::Tuning, 1, 1);
  const auto held_out = generate_users(DragSet::Wide, UserSplit::HeldOut, 1, 1);
  EXPECT_NE(tuning[0].p, held_out[0].p);
  // Every family, labelled.
  for (DragSet set : {DragSet::Classic, DragSet::Wide, DragSet::Independent}) {
    const auto drags = generate_user(set, 3, 1);
    ASSERT_EQ(drags.size(), drag_families(set).size()) << drag_set_name(set);
    for (std::size_t i = 0; i < drags.size(); ++i) {
      EXPECT_EQ(drags[i].family, drag_families(set)[i].name);
      EXPECT_EQ(drags[i].label, drag_families(set)[i].label);
      EXPECT_GE(drags[i].t.size(), 10u);
    }
  }
}

// Hand-made drags: a path p(s) over `duration` seconds, sampled at 120 Hz
// with a little noise, in a tilted plane.
struct Drag {
  std::vector<double> t;
  std::vector<glm::dvec3> p;
};
template <class F>
Drag make(double duration, F path, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  const glm::dquat tilt = glm::angleAxis(0.6, glm::normalize(glm::dvec3(1, 2, 0.5)));
  Drag d;
  for (double t = 0.0; t <= duration; t += 1.0 / 120.0) {
    d.t.push_back(t);
    d.p.push_back(glm::dvec3(200, 0, 100) + tilt * path(t) + glm::dvec3(noise(rng), noise(rng), noise(rng)));
  }
  return d;
}
double min_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}
// Two thirds of a 30 mm loop in 0.7 s, then 120 mm on along its tangent.
glm::dvec3 open_loop(double t) {
  const double end = 4.0 * kPi / 3.0, a = end * std::min(t / 0.7, 1.0);
  const glm::dvec3 tangent(-std::sin(end), std::cos(end), 0.0);
  return glm::dvec3(30.0 * (std::cos(a) - 1.0), 30.0 * std::sin(a), 0.0) +
         tangent * (120.0 * min_jerk((t - 0.7) / 0.5));
}

Gesture classify(GestureClassifier& c, const Drag& d) {
  c.reset();
  for (std::size_t i = 0; i < d.t.size(); ++i) c.add(d.t[i], d.p[i]);
  return c.finish();
}

TEST(GestureClassifier, ARelaxedLoopOfOneAndAHalfSecondsCopies) {
  // One turn of a 30 mm circle in 1.5 s (about 125 mm/s), then a move.
  const Drag d = make(2.1, [](double t) {
    if (t <= 1.5) {
      const double a = 2.0 * kPi * 1.05 * (t / 1.5);
      return glm::dvec3(30.0 * (std::cos(a) - 1.0), 30.0 * std::sin(a), 0.0);
    }
    const glm::dvec3 end(30.0 * (std::cos(2.0 * kPi * 1.05) - 1.0), 30.0 * std::sin(2.0 * kPi * 1.05), 0.0);
    return end + glm::dvec3(150.0, 40.0, 0.0) * min_jerk((t - 1.5) / 0.6);
  });
  GestureClassifier c;
  EXPECT_EQ(classify(c, d), Gesture::Copy);
  EXPECT_TRUE(c.fallback().empty());
  // The same loop at a hurried pace (0.35 s) copies too: the features do not depend on the speed.
  const Drag quick = make(0.6, [](double t) {
    const double a = 2.0 * kPi * 1.05 * std::min(t / 0.35, 1.0);
    return glm::dvec3(30.0 * (std::cos(a) - 1.0), 30.0 * std::sin(a), 0.0) +
           glm::dvec3(100.0, 0.0, 0.0) * min_jerk((t - 0.35) / 0.25);
  });
  EXPECT_EQ(classify(c, quick), Gesture::Copy);
}

TEST(GestureClassifier, AShakeWhileTheHandDrifts120mmDeletes) {
  GestureClassifier c;
  // 4 Hz, 20 mm amplitude, 6 reversals in 0.8 s while the hand travels 120 mm:
  // across the shake, along it at 45 degrees, and out of its plane.
  for (const glm::dvec3 drift : {glm::dvec3(0, 120, 0), glm::dvec3(85, 85, 0), glm::dvec3(0, 60, 104)}) {
    const Drag d = make(
        0.8, [&](double t) { return glm::dvec3(20.0 * std::sin(2.0 * kPi * 4.0 * t), 0.0, 0.0) + drift * (t / 0.8); });
    EXPECT_EQ(classify(c, d), Gesture::Delete) << drift.x << " " << drift.y << " " << drift.z;
  }
  // A slow wide shake: 1.5 Hz, 45 mm, two reversals.
  const Drag slow = make(1.0, [](double t) { return glm::dvec3(45.0 * std::sin(2.0 * kPi * 1.5 * t), 0.0, 0.0); });
  EXPECT_EQ(classify(c, slow), Gesture::Delete);
}

TEST(GestureClassifier, ADragThatReversesOnceMoves) {
  GestureClassifier c;
  // 150 mm out, a stop, 100 mm back: a plain drag, not a shake.
  for (double back : {60.0, 100.0, 150.0}) {
    const Drag d = make(1.0, [&](double t) {
      return glm::dvec3(150.0 * min_jerk(t / 0.45) - back * min_jerk((t - 0.55) / 0.45), 0.0, 0.0);
    });
    EXPECT_EQ(classify(c, d), Gesture::Move) << back;
  }
  // A quick one, 60 mm out and back in 0.5 s.
  const Drag quick = make(0.5, [](double t) {
    return glm::dvec3(60.0 * min_jerk(t / 0.25) - 60.0 * min_jerk((t - 0.25) / 0.25), 0.0, 0.0);
  });
  EXPECT_EQ(classify(c, quick), Gesture::Move);
  // A drag with a hesitation and a small correction at the end.
  const Drag hesitant = make(1.6, [](double t) {
    return glm::dvec3(120.0 * min_jerk(t / 0.4) + 80.0 * min_jerk((t - 0.8) / 0.4) - 6.0 * min_jerk((t - 1.3) / 0.2),
                      0.0, 0.0);
  });
  EXPECT_EQ(classify(c, hesitant), Gesture::Move);
}

TEST(GestureClassifier, StraightFastDragIsAMoveAtOnce) {
  GestureClassifier c;
  Gesture g = Gesture::Undecided;
  int k = 0;
  for (; k < 240 && g == Gesture::Undecided; ++k) g = c.add(k / 240.0, {1000.0 * k / 240.0, 0.2 * (k % 3), 0.0});
  EXPECT_EQ(g, Gesture::Move);
  EXPECT_LT(c.decided_after_s(), 0.25);
  // A drag released early with little motion is a move too.
  c.reset();
  for (int i = 0; i < 20; ++i) c.add(i / 120.0, {0.5 * i, 0.0, 0.0});
  EXPECT_EQ(c.finish(), Gesture::Move);
  EXPECT_TRUE(c.fallback().empty());
}

TEST(GestureClassifier, RotatedAndScaledGesturesKeepTheirClass) {
  // The features are rotation-invariant: every drag of a user keeps its
  // decision in any orientation.
  const glm::dquat r = glm::angleAxis(1.1, glm::normalize(glm::dvec3(1, -2, 0.5)));
  for (DragSet set : {DragSet::Classic, DragSet::Wide, DragSet::Independent}) {
    for (const LabelledDrag& d : generate_user(set, 9, 1)) {
      GestureClassifier c, rotated;
      for (std::size_t i = 0; i < d.t.size(); ++i) c.add(d.t[i], d.p[i]), rotated.add(d.t[i], r * d.p[i]);
      EXPECT_EQ(c.finish(), rotated.finish()) << d.family;
    }
  }
  // A loop and a shake keep their class from 0.7x to 1.5x.
  const Drag loop = make(1.0, [](double t) {
    const double a = 2.0 * kPi * 1.05 * std::min(t / 0.6, 1.0);
    return glm::dvec3(25.0 * (std::cos(a) - 1.0), 25.0 * std::sin(a), 0.0) +
           glm::dvec3(100.0, 0.0, 0.0) * min_jerk((t - 0.6) / 0.4);
  });
  const Drag shake = make(0.8, [](double t) { return glm::dvec3(25.0 * std::sin(2.0 * kPi * 4.0 * t), 0.0, 0.0); });
  GestureClassifier c;
  for (double scale : {0.7, 1.0, 1.5}) {
    Drag l = loop, s = shake;
    for (auto& p : l.p) p *= scale;
    for (auto& p : s.p) p *= scale;
    EXPECT_EQ(classify(c, l), Gesture::Copy) << scale;
    EXPECT_EQ(classify(c, s), Gesture::Delete) << scale;
  }
}

TEST(GestureClassifier, AMoveThatCameCloseToALoopOrAShakeSaysSo) {
  GestureClassifier c;
  // Two thirds of a loop, then on along its tangent: a move, "loop not closed".
  const Drag open = make(1.2, open_loop);
  EXPECT_EQ(classify(c, open), Gesture::Move);
  EXPECT_EQ(c.fallback(), "loop not closed: moved");
  // A shake of 6 mm: too small to delete.
  const Drag tiny = make(0.9, [](double t) { return glm::dvec3(6.0 * std::sin(2.0 * kPi * 3.0 * t), 0.0, 0.0); });
  EXPECT_EQ(classify(c, tiny), Gesture::Move);
  EXPECT_EQ(c.fallback(), "shake too small: moved");
  // A plain drag has no note; the note is only ever on a move.
  const Drag plain = make(0.6, [](double t) { return glm::dvec3(180.0 * min_jerk(t / 0.6), 10.0 * t, 0.0); });
  EXPECT_EQ(classify(c, plain), Gesture::Move);
  EXPECT_TRUE(c.fallback().empty());
  for (const LabelledDrag& d : generate_user(DragSet::Wide, 11, 1)) {
    c.reset();
    for (std::size_t i = 0; i < d.t.size(); ++i) c.add(d.t[i], d.p[i]);
    if (c.finish() != Gesture::Move) {
      EXPECT_TRUE(c.fallback().empty()) << d.family;
    }
  }
}

TEST(DragGestureSystem, PublishesTheFallbackNoteAfterTheRelease) {
  ecs::Registry registry;
  frame::Resources resources;
  frame::FrameGraphBuilder builder;
  install_drag_gesture(builder, resources);
  auto graph = builder.compile();
  ASSERT_TRUE(graph);
  std::uint64_t frame = 0;
  auto feed = [&](const Drag& d) {
    auto& pen = resources.get<input::PenState>();
    const double t0 = pen.sample_time_s + 0.5;
    for (std::size_t i = 0; i < d.t.size(); ++i) {
      pen.tracked = true, pen.buttons = input::kPenPrimary, pen.sample_time_s = t0 + d.t[i];
      pen.raw_position_mm = pen.position_mm = d.p[i];
      graph->run_frame(registry, resources, {frame++, 0.0, 0.0});
    }
    pen.buttons = 0, pen.sample_time_s += 0.01;
    graph->run_frame(registry, resources, {frame++, 0.0, 0.0});
  };
  feed(make(1.2, open_loop));
  const auto& drag = resources.get<DragGesture>();
  EXPECT_EQ(drag.decision, Gesture::Move);
  EXPECT_EQ(drag.fallback, "loop not closed: moved");
  // The next press clears it; a clear loop has none.
  const Drag loop = make(1.4, [](double t) {
    const double a = 2.0 * kPi * 1.05 * std::min(t / 1.0, 1.0);
    return glm::dvec3(30.0 * (std::cos(a) - 1.0), 30.0 * std::sin(a), 0.0) +
           glm::dvec3(100.0, 0.0, 0.0) * min_jerk((t - 1.0) / 0.4);
  });
  feed(loop);
  EXPECT_EQ(drag.decision, Gesture::Copy);
  EXPECT_TRUE(drag.fallback.empty());
  EXPECT_EQ(drag.history.size(), 2u);
}

}  // namespace
}  // namespace spatial::game
