#include "game/gesture/gesture_classifier.h"

#include <gtest/gtest.h>

#include "game/gesture/gesture_generator.h"

namespace spatial::game {
namespace {

TEST(GestureClassifier, HeldOutUsersMeetTheTargets) {
  // The classifier has no trained part; every user here is new to it. The
  // generator's seed differs from the one used while designing the rules (1).
  const auto data = generate_dataset(20261216u, 120, 6);
  const ConfusionMatrix m = evaluate(data);
  std::printf("  move %d %d %d | copy %d %d %d | delete %d %d %d\n", m.counts[0][0], m.counts[0][1], m.counts[0][2],
              m.counts[1][0], m.counts[1][1], m.counts[1][2], m.counts[2][0], m.counts[2][1], m.counts[2][2]);
  EXPECT_GE(m.accuracy(), 0.99);
  EXPECT_LE(m.moves_taken_for_delete(), 0.01);
  for (const auto& times : m.decision_times)
    for (double t : times) EXPECT_LE(t, 0.7);
}

TEST(GestureClassifier, DecidesEarlyOnClearEvidence) {
  std::mt19937 rng(5);
  const UserStyle user = random_user(rng);
  GestureClassifier c;
  for (Gesture g : {Gesture::Copy, Gesture::Delete}) {
    const LabelledDrag d = generate_drag(user, g, rng);
    c.reset();
    for (std::size_t i = 0; i < d.t.size(); ++i) c.add(d.t[i], d.p[i]);
    EXPECT_EQ(c.finish(), g);
    EXPECT_LT(c.decided_after_s(), 0.65) << gesture_name(g);
  }
}

TEST(GestureClassifier, StraightFastDragIsAMoveAtOnce) {
  GestureClassifier c;
  Gesture g = Gesture::Undecided;
  int k = 0;
  for (; k < 240 && g == Gesture::Undecided; ++k) g = c.add(k / 240.0, {1000.0 * k / 240.0, 0.2 * (k % 3), 0.0});
  EXPECT_EQ(g, Gesture::Move);
  EXPECT_LT(c.decided_after_s(), 0.2);
  // A drag released early with little motion is a move too.
  c.reset();
  for (int i = 0; i < 20; ++i) c.add(i / 120.0, {0.5 * i, 0.0, 0.0});
  EXPECT_EQ(c.finish(), Gesture::Move);
}

TEST(GestureClassifier, RotatedAndScaledGesturesKeepTheirClass) {
  std::mt19937 rng(9);
  const UserStyle user = random_user(rng);
  const LabelledDrag copy = generate_drag(user, Gesture::Copy, rng);
  GestureClassifier c;
  for (double scale : {0.7, 1.0, 1.5}) {
    c.reset();
    const glm::dquat r = glm::angleAxis(1.1, glm::normalize(glm::dvec3(1, -2, 0.5)));
    for (std::size_t i = 0; i < copy.t.size(); ++i) c.add(copy.t[i], r * (scale * copy.p[i]));
    EXPECT_EQ(c.finish(), Gesture::Copy) << scale;
  }
}

}  // namespace
}  // namespace spatial::game
