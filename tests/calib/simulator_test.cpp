// The paper's Table 1 structure and the better methods' targets, on the
// tracker simulator with several seeds, distortion levels and a metal object.
#include <gtest/gtest.h>

#include <numbers>

#include "calib/fit_correction.h"
#include "calib/simulated_datasets.h"
#include "calib/tracker_simulator.h"

namespace spatial::calib {
namespace {

struct Case {
  std::uint32_t seed;
  double distortion;
  bool metal;
};

class Table1 : public ::testing::TestWithParam<Case> {};

TEST_P(Table1, StructureOfThePaperAndBetterMethods) {
  SimulatorOptions o;
  o.seed = GetParam().seed;
  o.distortion_at_500mm = GetParam().distortion;
  o.metal = GetParam().metal;
  const TrackerSimulator sim(o);
  std::mt19937 rng(o.seed + 100);
  const auto eye = sim.eye_set(rng), pen = sim.pen_set(rng);
  ASSERT_EQ(eye.size(), 60u);
  ASSERT_EQ(pen.size(), 90u);
  std::vector<LabeledPair> test;
  for (const PointPair& p : sim.sample_box(o.eye_centre, o.eye_size, 150, rng)) test.push_back({Region::Eye, p});
  for (const PointPair& p : sim.sample_box(o.pen_centre, o.pen_size, 150, rng)) test.push_back({Region::Pen, p});
  auto table = error_table(eye, pen, test);
  ASSERT_TRUE(table) << table.error().message;
  const TableRow &a1 = (*table)[0], &a2 = (*table)[1], &mixed = (*table)[2], &best = table->back();
  for (const TableRow& r : *table) std::printf("  %-45s %7.3f %7.3f %7.3f\n", r.label.c_str(), r.eye, r.pen, r.all);
  // Each single matrix is good in its own region and poor in the other.
  EXPECT_LT(a1.eye * 3, a1.pen);
  EXPECT_LT(a2.pen * 2, a2.eye);
  EXPECT_LT(a1.eye, a2.eye);
  EXPECT_LT(a2.pen, a1.pen);
  // The mixed matrix is close to the better one in each region.
  EXPECT_LT(mixed.eye, 1.2 * a1.eye);
  EXPECT_LT(mixed.pen, 1.2 * a2.pen);
  EXPECT_LT(mixed.all, std::min(a1.all, a2.all));
  // The target: the best method at most half the mixed matrix's error in every region.
  EXPECT_LE(best.eye, 0.5 * mixed.eye) << best.label;
  EXPECT_LE(best.pen, 0.5 * mixed.pen) << best.label;
}

INSTANTIATE_TEST_SUITE_P(Simulated, Table1,
                         ::testing::Values(Case{1, 5.0, false}, Case{2, 5.0, false}, Case{3, 8.0, false},
                                           Case{4, 3.0, true}, Case{5, 5.0, true}));

TEST(Orientation, CorrectionRemovesTheFieldsRotation) {
  SimulatorOptions o;
  o.seed = 9;
  o.noise_base = o.noise_at_500mm = 0.0;
  const TrackerSimulator sim(o);
  std::mt19937 rng(3);
  const auto eye = sim.eye_set(rng), pen = sim.pen_set(rng);
  auto fit = fit_correction(eye, pen, Method::Best);
  ASSERT_TRUE(fit);
  std::uniform_real_distribution<double> u(-0.5, 0.5), a(-1.0, 1.0);
  double before = 0.0, after = 0.0;
  const Quat to_mag = glm::quat_cast(Mat3(glm::inverse(sim.to_optical())));
  for (int k = 0; k < 100; ++k) {
    const Vec3 mag = o.pen_centre + o.pen_size * Vec3(u(rng), u(rng), u(rng));
    Pose truth{Vec3(sim.to_optical() * glm::dvec4(mag, 1.0)), glm::normalize(Quat(1.0, a(rng), a(rng), a(rng)))};
    const Pose measured = sim.measure_pose(truth, rng);
    // Without correction: the rigid frame change only.
    const Quat naive = glm::inverse(to_mag) * measured.orientation;
    before += glm::angle(glm::inverse(truth.orientation) * naive);
    after += glm::angle(glm::inverse(truth.orientation) * fit->correction->correct(measured).orientation);
  }
  before /= 100, after /= 100;
  std::printf("  mean orientation error: %.3f deg uncorrected, %.3f deg corrected\n", before * 180 / std::numbers::pi,
              after * 180 / std::numbers::pi);
  EXPECT_LT(after, 0.25 * before);
}

}  // namespace
}  // namespace spatial::calib
