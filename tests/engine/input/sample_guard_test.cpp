#include "engine/input/sample_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "engine/input/one_euro_filter.h"

namespace spatial::input {
namespace {

const glm::dquat kId(1, 0, 0, 0);

TEST(SampleGuard, RejectsEachKindOfFault) {
  SampleGuard g;
  EXPECT_EQ(g.check(0.00, {0, 0, 0}, kId), SampleVerdict::Accepted);
  EXPECT_EQ(g.check(0.01, {1, 0, 0}, kId), SampleVerdict::Accepted);
  EXPECT_EQ(g.check(0.02, {NAN, 0, 0}, kId), SampleVerdict::NonFinite);
  EXPECT_EQ(g.check(0.02, {2, INFINITY, 0}, kId), SampleVerdict::NonFinite);
  EXPECT_EQ(g.check(0.03, {2, 0, 0}, glm::dquat(1.3, 0, 0, 0)), SampleVerdict::BadQuaternion);
  EXPECT_EQ(g.check(0.04, {500, 0, 0}, kId), SampleVerdict::Jump);    // 50 m/s
  EXPECT_EQ(g.check(0.05, {3, 0, 0}, kId), SampleVerdict::Accepted);  // the jump was a glitch
  EXPECT_TRUE(g.tracked(0.06));
  EXPECT_FALSE(g.tracked(0.2));  // dropout: nothing good for longer than the timeout
  EXPECT_EQ(g.check(0.3, {400, 0, 0}, kId), SampleVerdict::Reacquired);  // after a dropout anything goes
}

// A pointer's cursor jumps across the window between two frames: no Jump,
// but still no NaN and nothing out of range.
TEST(SampleGuard, APointerHasNoSpeedLimit) {
  SampleGuard g;
  EXPECT_EQ(g.check(0.00, {0, 0, 0}, kId, false), SampleVerdict::Accepted);
  EXPECT_EQ(g.check(0.01, {500, 0, 0}, kId, false), SampleVerdict::Accepted);  // 50 m/s
  EXPECT_EQ(g.check(0.01, {0, 900, 0}, kId, false), SampleVerdict::Accepted);  // same stamp
  EXPECT_EQ(g.check(0.02, {NAN, 0, 0}, kId, false), SampleVerdict::NonFinite);
  EXPECT_EQ(g.check(0.02, {1e308, 0, 0}, kId, false), SampleVerdict::OutOfRange);
  EXPECT_EQ(g.check(0.03, {500, 0, 0}, kId), SampleVerdict::Jump);  // a tracker's sample is still judged
}

TEST(SampleGuard, PositionsOutsideThePlausibleVolumeNeverPass) {
  SampleGuard g;
  EXPECT_EQ(g.check(0.00, {0, 0, 0}, kId), SampleVerdict::Accepted);
  // 1e308 mm is finite, but no tracker is 1e305 km away; three of them agree with each other,
  // which used to re-acquire on them.
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(g.check(0.01 * k, {1e308, 0, 0}, kId), SampleVerdict::OutOfRange);
  EXPECT_EQ(g.check(0.06, {0, -1e308, 0}, kId), SampleVerdict::OutOfRange);
  EXPECT_EQ(g.check(0.07, {0, 0, 100000.001}, kId), SampleVerdict::OutOfRange);  // just over 100 m
  EXPECT_STREQ(verdict_name(SampleVerdict::OutOfRange), "position outside the tracking volume");
  // 99 m away (a far tracker origin) is still a pose: after a dropout it is re-acquired.
  EXPECT_EQ(g.check(1.0, {99000, 0, 0}, kId), SampleVerdict::Reacquired);
  SampleGuard small({.max_abs_position_mm = 5000.0});
  EXPECT_EQ(small.check(0.0, {5001, 0, 0}, kId), SampleVerdict::OutOfRange);
}

TEST(SampleGuard, ReacquiresWhenTheReferenceWasTheOutlier) {
  SampleGuard g;
  g.check(0.0, {0, 0, 0}, kId);
  g.check(0.01, {1000, 0, 0}, kId);  // accepted? no: the first jump
  // The sensor really is over there now: three consistent samples re-acquire.
  EXPECT_EQ(g.check(0.02, {1001, 0, 0}, kId), SampleVerdict::Jump);
  EXPECT_EQ(g.check(0.03, {1002, 0, 0}, kId), SampleVerdict::Reacquired);
  EXPECT_EQ(g.check(0.04, {1003, 0, 0}, kId), SampleVerdict::Accepted);
}

// A transcription of the authors' reference implementation (OneEuroFilter.cc,
// Casiez et al.): LowPassFilter with hatxprev, the rate from the timestamps,
// the derivative of the raw value.
struct ReferenceOneEuro {
  double freq, mincutoff, beta, dcutoff;
  bool first = true;
  double lasttime = 0, xprev_raw = 0, hatx = 0, hatdx = 0;
  double alpha(double cutoff) const {
    const double te = 1.0 / freq, tau = 1.0 / (2 * std::numbers::pi * cutoff);
    return 1.0 / (1.0 + tau / te);
  }
  double filter(double value, double timestamp) {
    if (!first) freq = 1.0 / (timestamp - lasttime);
    lasttime = timestamp;
    const double dvalue = first ? 0.0 : (value - xprev_raw) * freq;
    const double a_d = alpha(dcutoff);
    hatdx = first ? dvalue : a_d * dvalue + (1 - a_d) * hatdx;
    const double cutoff = mincutoff + beta * std::fabs(hatdx);
    const double a = alpha(cutoff);
    hatx = first ? value : a * value + (1 - a) * hatx;
    xprev_raw = value;
    first = false;
    return hatx;
  }
};

// The authors' reference setting: a noisy sine sampled at 120 Hz,
// freq 120, mincutoff 1.0, beta 0.1, dcutoff 1.0.
TEST(OneEuroFilter, MatchesTheReferenceImplementationOnTheNoisySine) {
  OneEuroFilter f({120.0, 1.0, 0.1, 1.0});
  ReferenceOneEuro ref{120.0, 1.0, 0.1, 1.0};
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);  // (rand() - 0.5) / 5 in the reference demo
  double jitter_in = 0.0, jitter_out = 0.0, prev_in = 0.0, prev_out = 0.0;
  for (int k = 0; k < 1200; ++k) {
    const double t = k / 120.0, noisy = std::sin(t) + noise(rng);
    const double out = f.filter(noisy, t);
    EXPECT_NEAR(out, ref.filter(noisy, t), 1e-12) << k;
    if (k > 0) jitter_in += std::abs(noisy - prev_in), jitter_out += std::abs(out - prev_out);
    prev_in = noisy, prev_out = out;
  }
  // Sample-to-sample jitter is a small fraction of the input's.
  EXPECT_LT(jitter_out, 0.2 * jitter_in);
  OneEuroFilter g;
  EXPECT_EQ(g.filter(3.0, 0.0), 3.0);
  EXPECT_NEAR(one_euro_alpha(1.0, 1.0 / 120.0), 1.0 / (1.0 + 120.0 / (2.0 * std::numbers::pi)), 1e-15);
}

TEST(OneEuroFilter, PenJitterAtRestAndLagInMotion) {
  // A pen at rest with 0.5 mm noise, then moving at 500 mm/s.
  OneEuroFilter3 f({120.0, 1.0, 0.05, 1.0});  // the pen settings (beta per mm/s)
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.5);
  double jitter = 0.0, lag = 0.0;
  for (int k = 0; k < 600; ++k) {
    const double t = k / 120.0;
    const double x = t < 2.5 ? 0.0 : 500.0 * (t - 2.5);
    const glm::dvec3 out = f.filter({x + noise(rng), noise(rng), noise(rng)}, t);
    if (k > 120 && t < 2.5) jitter = std::max(jitter, glm::length(out));
    if (t > 4.0) lag = std::max(lag, x - out.x);
  }
  EXPECT_LT(jitter, 0.5);  // quieter than one raw sample's noise
  EXPECT_LT(lag, 5.0);     // mm behind at 0.5 m/s
}

TEST(OneEuroRotation, SmoothsAndFollows) {
  OneEuroRotation f;
  glm::dquat out;
  for (int k = 0; k < 240; ++k) out = f.filter(glm::angleAxis(0.5, glm::dvec3(0, 0, 1)), k / 120.0);
  EXPECT_NEAR(glm::angle(out), 0.5, 1e-3);
}

}  // namespace
}  // namespace spatial::input
