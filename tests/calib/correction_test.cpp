#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "calib/csv.h"
#include "calib/fit_correction.h"
#include "calib/mixed_correction.h"
#include "calib/paper_correction.h"
#include "calib/point_set.h"
#include "calib/polynomial_correction.h"
#include "calib/rbf_correction.h"

namespace spatial::calib {
namespace {

std::vector<PointPair> field_pairs(int n, std::uint32_t seed, Vec3 centre, double size,
                                   const std::function<Vec3(const Vec3&)>& f) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<PointPair> out;
  for (int k = 0; k < n; ++k) {
    const Vec3 m = centre + size * Vec3(u(rng), u(rng), u(rng));
    out.push_back({m, f(m)});
  }
  return out;
}

Mat4 some_affine() {
  Mat4 a(1.0);
  a[0] = glm::dvec4(1.02, 0.05, -0.03, 0.0);
  a[1] = glm::dvec4(-0.04, 0.98, 0.02, 0.0);
  a[2] = glm::dvec4(0.01, 0.03, 1.01, 0.0);
  a[3] = glm::dvec4(120.0, -40.0, 900.0, 1.0);
  return a;
}

void expect_jacobian_matches_differences(const PositionCorrection& c, const Vec3& x, double tol) {
  const Mat3 j = c.jacobian(x);
  const double h = 1e-3;
  for (int col = 0; col < 3; ++col) {
    Vec3 e(0.0);
    e[col] = h;
    const Vec3 fd = (c.apply(x + e) - c.apply(x - e)) / (2 * h);
    EXPECT_LE(glm::length(j[col] - fd), tol * (1.0 + glm::length(fd))) << c.method() << " column " << col;
  }
}

TEST(Csv, ReportsFileLineAndColumn) {
  auto t = parse_csv("# comment\nmx,my\n1,2\n\n3,x\n", "data.csv");
  ASSERT_TRUE(t);
  constexpr std::string_view cols[] = {"mx", "my"};
  auto v = numeric_columns(*t, cols);
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().message, "data.csv:5: column 'my' is not a finite number ('x')");
  constexpr std::string_view missing[] = {"mz"};
  EXPECT_NE(numeric_columns(*t, missing).error().message.find("no column 'mz' (header: mx,my)"), std::string::npos);
  EXPECT_NE(parse_csv("a,b\n1,2,3\n", "f.csv").error().message.find("f.csv:2: 3 fields, the header has 2"),
            std::string::npos);
  auto nan = parse_csv("a\nnan\n", "n.csv");
  constexpr std::string_view a[] = {"a"};
  EXPECT_FALSE(numeric_columns(*nan, a));
}

TEST(PointSet, RefusesDegenerateInput) {
  const auto good = field_pairs(10, 1, Vec3(0.0), 100.0, [](const Vec3& m) { return m; });
  EXPECT_TRUE(check_point_pairs(good, 4, "pts"));
  EXPECT_NE(check_point_pairs(std::span(good).first(3), 4, "pts").error().message.find("3 points, at least 4"),
            std::string::npos);
  auto dup = good;
  dup[7].magnetic = dup[2].magnetic;
  EXPECT_NE(check_point_pairs(dup, 4, "pts").error().message.find("points 2 and 7 are the same magnetic reading"),
            std::string::npos);
  auto nan = good;
  nan[4].optical.y = NAN;
  EXPECT_NE(check_point_pairs(nan, 4, "pts").error().message.find("point 4 is not finite"), std::string::npos);
  std::vector<PointPair> planar, line;
  for (int k = 0; k < 10; ++k) {
    planar.push_back({{10.0 * k, 7.0 * (k % 3), 0.0}, {0, 0, 0}});
    line.push_back({{10.0 * k, 5.0 * k, 2.0 * k}, {0, 0, 0}});
  }
  EXPECT_NE(check_point_pairs(planar, 4, "pts").error().message.find("coplanar"), std::string::npos);
  EXPECT_NE(check_point_pairs(line, 4, "pts").error().message.find("collinear"), std::string::npos);
  EXPECT_FALSE(fit_affine(planar));
}

TEST(PaperMethod, AffineFitIsExactOnAffineData) {
  const Mat4 a = some_affine();
  const auto pairs =
      field_pairs(30, 2, Vec3(0, 100, 0), 300.0, [&](const Vec3& m) { return Vec3(a * glm::dvec4(m, 1.0)); });
  auto fit = fit_affine(pairs);
  ASSERT_TRUE(fit);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR((*fit)[c][r], a[c][r], 1e-9);
}

TEST(PaperMethod, CosineMixingWeight) {
  EXPECT_EQ(mixing_weight(0.0, 250, 100), 1.0);
  EXPECT_EQ(mixing_weight(250.0, 250, 100), 1.0);
  EXPECT_NEAR(mixing_weight(300.0, 250, 100), 0.5, 1e-15);
  EXPECT_NEAR(mixing_weight(275.0, 250, 100), 0.5 * (1 + std::cos(std::numbers::pi / 4)), 1e-15);
  EXPECT_EQ(mixing_weight(350.0, 250, 100), 0.0);
  EXPECT_EQ(mixing_weight(1e4, 250, 100), 0.0);
  // The mixed matrix is A1 within s, A2 beyond s + t, their average at s + t/2.
  Mat4 a1(1.0), a2(1.0);
  a1[3] = glm::dvec4(10, 0, 0, 1);
  a2[3] = glm::dvec4(0, 20, 0, 1);
  const PaperCorrection c(a1, a2);
  EXPECT_EQ(c.apply(Vec3(100, 0, 0)), Vec3(110, 0, 0));
  EXPECT_EQ(c.apply(Vec3(0, 400, 0)), Vec3(0, 420, 0));
  EXPECT_LE(glm::length(c.apply(Vec3(0, 0, 300)) - Vec3(5, 10, 300)), 1e-12);
  expect_jacobian_matches_differences(c, Vec3(120, 200, 100), 1e-6);  // inside the blend shell
}

TEST(Polynomial, ReproducesAPolynomialField) {
  auto field = [](const Vec3& m) {
    return m + Vec3(1e-5 * m.x * m.y, 2e-8 * m.z * m.z * m.x, 3e-6 * m.y * m.y) + Vec3(5, -3, 2);
  };
  const auto pairs = field_pairs(120, 3, Vec3(0, 300, 0), 400.0, field);
  auto fit = fit_polynomial(pairs, 3);
  ASSERT_TRUE(fit) << fit.error().message;
  for (const PointPair& p : field_pairs(20, 4, Vec3(0, 300, 0), 350.0, field))
    EXPECT_LE(glm::length(fit->apply(p.magnetic) - p.optical), 1e-8);
  expect_jacobian_matches_differences(*fit, Vec3(30, 250, -40), 1e-6);
  EXPECT_FALSE(fit_polynomial(std::span(pairs).first(30), 4));  // 35 coefficients need 70 points
}

TEST(Rbf, ReproducesAffineFieldsExactlyAndInterpolatesWithoutSmoothing) {
  const Mat4 a = some_affine();
  const auto pairs =
      field_pairs(50, 5, Vec3(0, 500, 0), 400.0, [&](const Vec3& m) { return Vec3(a * glm::dvec4(m, 1.0)); });
  for (RbfKernel k : {RbfKernel::ThinPlate, RbfKernel::Cubic, RbfKernel::Multiquadric}) {
    auto fit = fit_rbf(pairs, k, 0.01);
    ASSERT_TRUE(fit);
    for (const PointPair& p :
         field_pairs(10, 6, Vec3(0, 500, 0), 300.0, [&](const Vec3& m) { return Vec3(a * glm::dvec4(m, 1.0)); }))
      EXPECT_LE(glm::length(fit->apply(p.magnetic) - p.optical), 1e-6) << kernel_name(k);
    expect_jacobian_matches_differences(*fit, Vec3(10, 520, 30), 1e-5);
  }
  // lambda = 0 interpolates noisy data exactly.
  auto noisy = pairs;
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy[i].optical += Vec3(0.1 * std::sin(i), 0.1 * std::cos(i), 0.0);
  auto exact = fit_rbf(noisy, RbfKernel::Cubic, 0.0);
  for (const PointPair& p : noisy) EXPECT_LE(glm::length(exact->apply(p.magnetic) - p.optical), 1e-6);
}

TEST(Corrections, JsonRoundTripGivesTheSameMap) {
  const auto pairs = field_pairs(150, 7, Vec3(0, 300, 0), 500.0, [](const Vec3& m) {
    return m + 2.0 * Vec3(std::sin(m.x / 200), std::cos(m.y / 150), std::sin(m.z / 180));
  });
  std::vector<std::unique_ptr<PositionCorrection>> all;
  all.emplace_back(new AffineCorrection(*fit_affine(pairs)));
  all.emplace_back(new PaperCorrection(*fit_paper(std::span(pairs).first(60), std::span(pairs).subspan(60))));
  all.emplace_back(new PolynomialCorrection(*fit_polynomial(pairs, 4)));
  all.emplace_back(new RbfCorrection(*fit_rbf(pairs, RbfKernel::Multiquadric, 1e-3, 0.3)));
  auto best = fit_correction(std::span(pairs).first(60), std::span(pairs).subspan(60), Method::Best);
  ASSERT_TRUE(best);
  all.push_back(std::move(best->correction));
  for (const auto& c : all) {
    const nlohmann::json j = nlohmann::json::parse(c->to_json().dump());
    auto back = correction_from_json(j);
    ASSERT_TRUE(back) << c->method() << ": " << back.error().message;
    for (const PointPair& p : std::span(pairs).first(20))
      EXPECT_EQ((*back)->apply(p.magnetic), c->apply(p.magnetic)) << c->method();
  }
  EXPECT_FALSE(correction_from_json(nlohmann::json{{"method", "magic"}}));
  EXPECT_FALSE(correction_from_json(nlohmann::json{{"method", "paper"}, {"A1", 3}}));
}

TEST(Orientation, NearestRotationAndPoseCorrection) {
  Mat3 m = glm::mat3_cast(glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 3))));
  const Mat3 rot = m;
  m[0] *= 1.03;
  m[1] += 0.01 * m[2];
  const Mat3 r = nearest_rotation(m);
  EXPECT_NEAR(glm::determinant(r), 1.0, 1e-12);
  const Mat3 rtr = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rtr[c][k], c == k ? 1.0 : 0.0, 1e-12);
  for (int c = 0; c < 3; ++c) EXPECT_LE(glm::length(r[c] - rot[c]), 0.03);
  // An affine correction's orientation part is its rotation.
  Mat4 a(glm::mat4_cast(glm::angleAxis(0.3, Vec3(0, 0, 1))));
  const AffineCorrection c(a);
  const Pose out = c.correct({Vec3(1, 2, 3), Quat(1, 0, 0, 0)});
  EXPECT_NEAR(glm::angle(out.orientation), 0.3, 1e-9);
}

}  // namespace
}  // namespace spatial::calib
