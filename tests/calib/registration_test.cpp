#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "calib/depth_correction.h"
#include "calib/eye_model.h"
#include "calib/screen_registration.h"
#include "calib/simulated_datasets.h"

namespace spatial::calib {
namespace {

TEST(Screen, RecoversTheScreenFrameFromANoisyGrid) {
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.3);
  const Quat q = glm::angleAxis(0.4, glm::normalize(Vec3(0.3, 1.0, -0.2)));
  const Vec3 origin(250.0, 1800.0, -120.0);
  std::vector<GridPoint> grid;
  for (int i = -8; i <= 8; ++i)
    for (int j = -6; j <= 6; ++j)
      grid.push_back({i, j, origin + q * Vec3(0, 100.0 * i, 100.0 * j) + Vec3(noise(rng), noise(rng), noise(rng))});
  auto s = fit_screen(grid);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_LT(glm::length(s->origin - origin), 0.2);
  EXPECT_GT(glm::dot(s->y_axis, q * Vec3(0, 1, 0)), std::cos(0.01 * std::numbers::pi / 180));
  EXPECT_GT(glm::dot(s->z_axis, q * Vec3(0, 0, 1)), std::cos(0.01 * std::numbers::pi / 180));
  EXPECT_NEAR(glm::dot(s->y_axis, s->z_axis), 0.0, 1e-12);
  EXPECT_LE(glm::length(glm::cross(s->y_axis, s->z_axis) - s->x_axis), 1e-12);
  EXPECT_NEAR(s->step_y, 100.0, 0.05);
  EXPECT_LT(s->rms, 0.7);
  EXPECT_LT(s->plane_rms, 0.5);
  // A grid point lands at its nominal screen coordinates.
  const Vec3 p = Vec3(s->optical_to_screen * glm::dvec4(origin + q * Vec3(0, 300, -200), 1.0));
  EXPECT_LT(glm::length(p - Vec3(0, 300, -200)), 0.3);
}

TEST(Screen, RefusesGridsOnOneLine) {
  std::vector<GridPoint> row;
  for (int i = 0; i < 6; ++i) row.push_back({i, 0, Vec3(100.0 * i, 0, 0)});
  auto s = fit_screen(row);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("one line"), std::string::npos);
}

TEST(EyeModel, FromLensMarksAndTheIpd) {
  // Head sensor on the glasses' bridge, +X forward; lens marks 30 mm to each
  // side and 20 mm forward; eyes 12 mm behind the marks.
  const Vec3 left_mark(20, -30, -5), right_mark(20, 32, -5);
  std::mt19937 rng(1);
  std::normal_distribution<double> jitter(0.0, 0.3);
  std::vector<EyeMarkSample> left, right;
  for (int k = 0; k < 6; ++k) {
    const Pose head{Vec3(900 + 10 * k, 5 * k, 120), glm::angleAxis(0.1 * k, glm::normalize(Vec3(0.2, 0.1, 1)))};
    left.push_back({head, head.position + head.orientation * left_mark + Vec3(jitter(rng), jitter(rng), jitter(rng))});
    right.push_back(
        {head, head.position + head.orientation * right_mark + Vec3(jitter(rng), jitter(rng), jitter(rng))});
  }
  auto m = fit_eye_model(left, right, {.ipd = 63.4});
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->ipd, 63.5);  // to 0.5 mm
  EXPECT_LT(glm::length(m->midpoint_in_head - Vec3(8, 1, -5)), 0.5);
  const Pose head{Vec3(1000, 0, 100), Quat(1, 0, 0, 0)};
  const auto [l, r] = eye_points(*m, head);
  EXPECT_NEAR(glm::length(r - l), 63.5, 1e-9);
  EXPECT_LT(glm::length(0.5 * (l + r) - Vec3(1008, 1, 95)), 0.5);
  // A moved pen is caught.
  left[3].pen_tip += Vec3(8, 0, 0);
  EXPECT_NE(fit_eye_model(left, right, {.ipd = 63.4}).error().message.find("scatter"), std::string::npos);
  EXPECT_FALSE(fit_eye_model(right, right, {.ipd = 63.4}));  // the same mark twice
  EXPECT_FALSE(fit_eye_model(left, right, {.ipd = 20.0}));
}

// The simulated viewer: true eyes differ from the measured ones, the screen is
// perceived a little off, the pen is placed with 1 mm noise.
class DepthCorrectionTest : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(DepthCorrectionTest, LeavesAMeanDepthDifferenceBelowOneMillimetre) {
  std::mt19937 rng(GetParam());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SimulatedViewer viewer;
  viewer.left_error = Vec3(4 * u(rng), 4 * u(rng), 3 * u(rng));
  viewer.right_error = Vec3(4 * u(rng), 4 * u(rng), 3 * u(rng));
  viewer.screen_depth_error = 10 * u(rng);
  const std::vector<DepthSample> samples = simulate_depth_samples(viewer, 40, rng);
  auto fit = fit_depth_correction(samples);
  ASSERT_TRUE(fit) << fit.error().message;
  // Held-out targets: rendered with the correction, seen by the true viewer.
  double before = 0.0, after = 0.0;
  const int n = 300;
  for (const Vec3& t : depth_targets(n, rng)) {
    const auto [l, r] = measured_eyes(rng);
    const auto [il0, ir0] = screen_images(DepthCorrection{}, l, r, t);
    before +=
        std::abs(fuse(l + viewer.left_error, r + viewer.right_error, il0, ir0, viewer.screen_depth_error).x - t.x);
    const auto [il, ir] = screen_images(fit->correction, l, r, t);
    after += std::abs(fuse(l + viewer.left_error, r + viewer.right_error, il, ir, viewer.screen_depth_error).x - t.x);
  }
  before /= n, after /= n;
  std::printf("  mean depth difference: %.3f mm uncorrected, %.3f mm corrected\n", before, after);
  EXPECT_LE(after, 1.0);
  EXPECT_LT(after, 0.25 * before);
}

INSTANTIATE_TEST_SUITE_P(Viewers, DepthCorrectionTest, ::testing::Values(1u, 2u, 3u, 4u, 5u, 6u));

TEST(DepthCorrection, RefusesSamplesThatCannotDetermineIt) {
  std::mt19937 rng(1);
  auto samples = simulate_depth_samples(SimulatedViewer{}, 40, rng);
  EXPECT_NE(fit_depth_correction(std::span(samples).first(5)).error().message.find("at least 8"), std::string::npos);
  auto flat = samples;
  for (DepthSample& s : flat) s.target.x = 200.0;
  EXPECT_NE(fit_depth_correction(flat).error().message.find("spread"), std::string::npos);
  auto bad = samples;
  bad[3].pen.y = NAN;
  EXPECT_NE(fit_depth_correction(bad).error().message.find("sample 3"), std::string::npos);
}

}  // namespace
}  // namespace spatial::calib
