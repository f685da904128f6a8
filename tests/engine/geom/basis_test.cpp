#include "engine/geom/basis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "geom_fixtures.h"

namespace spatial::geom {
namespace {

// The NURBS Book, Example 2.3: U = {0,0,0,1,2,3,4,4,5,5,5}, p = 2, u = 5/2.
const std::vector<double> kEx23 = {0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};

TEST(Basis, NurbsBookExample23) {
  const int span = find_span(kEx23, 2, 2.5);
  EXPECT_EQ(span, 4);
  std::vector<double> n(3);
  basis_functions(kEx23, 2, span, 2.5, n);
  EXPECT_DOUBLE_EQ(n[0], 1.0 / 8.0);  // N_{2,2}
  EXPECT_DOUBLE_EQ(n[1], 6.0 / 8.0);  // N_{3,2}
  EXPECT_DOUBLE_EQ(n[2], 1.0 / 8.0);  // N_{4,2}
  EXPECT_DOUBLE_EQ(basis_function(kEx23, 2, 3, 2.5), 0.75);
}

TEST(Basis, NurbsBookExample24Derivatives) {
  std::vector<double> d(3 * 3);
  basis_derivatives(kEx23, 2, 4, 2.5, 2, d);
  EXPECT_DOUBLE_EQ(d[3 + 0], -0.5);
  EXPECT_NEAR(d[3 + 1], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(d[3 + 2], 0.5);
  EXPECT_DOUBLE_EQ(d[6 + 0], 1.0);
  EXPECT_DOUBLE_EQ(d[6 + 1], -2.0);
  EXPECT_DOUBLE_EQ(d[6 + 2], 1.0);
}

TEST(Basis, FindSpanAtBothEndsAndRepeatedKnots) {
  // Domain [0, 5]; spans with U[i] < U[i+1]: 2..7 (4 repeated: index 6 is 4, 7 is 4).
  EXPECT_EQ(find_span(kEx23, 2, 0.0), 2);
  EXPECT_EQ(find_span(kEx23, 2, 5.0), 7);  // the last non-empty span, not past it
  EXPECT_EQ(find_span(kEx23, 2, std::nextafter(5.0, 0.0)), 7);
  EXPECT_EQ(find_span(kEx23, 2, 4.0), 7);  // at a double knot: the span that starts there
  EXPECT_EQ(find_span(kEx23, 2, std::nextafter(4.0, 0.0)), 5);
  EXPECT_EQ(find_span(kEx23, 2, 1.0), 3);
}

TEST(Basis, KnotsFarFromUnitInterval) {
  // Knots around 1e6 with spacing 1e-3: an absolute epsilon would break here.
  std::vector<double> U = {1e6, 1e6, 1e6, 1e6 + 1e-3, 1e6 + 2e-3, 1e6 + 2e-3, 1e6 + 2e-3};
  EXPECT_TRUE(validate_knots(U, 2, 4));
  EXPECT_EQ(find_span(U, 2, 1e6), 2);
  EXPECT_EQ(find_span(U, 2, 1e6 + 2e-3), 3);
  EXPECT_EQ(find_span(U, 2, 1e6 + 1e-3), 3);
  std::vector<double> n(3);
  for (double u : {1e6, 1e6 + 5e-4, 1e6 + 1e-3, 1e6 + 2e-3}) {
    basis_functions(U, 2, find_span(U, 2, u), u, n);
    EXPECT_NEAR(n[0] + n[1] + n[2], 1.0, 1e-12);
  }
}

TEST(Basis, PartitionOfUnityAndDerivativesSumToZeroOnRandomKnots) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int p = 1 + trial % 5;
    const int count = p + 1 + trial % 7;
    const double lo = trial % 3 == 0 ? -1e3 : 0.0, hi = lo + (trial % 2 == 0 ? 1.0 : 250.0);
    const std::vector<double> U = testing::random_knots(rng, p, count, lo, hi);
    ASSERT_TRUE(validate_knots(U, p, count));
    std::uniform_real_distribution<double> pick(lo, hi);
    for (int k = 0; k < 20; ++k) {
      const double u = k == 0 ? lo : k == 1 ? hi : pick(rng);
      const int span = find_span(U, p, u);
      std::vector<double> d(static_cast<std::size_t>(3 * (p + 1)));
      basis_derivatives(U, p, span, u, 2, d);
      double sum = 0, dsum = 0, d2sum = 0;
      for (int j = 0; j <= p; ++j) {
        EXPECT_GE(d[static_cast<std::size_t>(j)], -1e-15);
        sum += d[static_cast<std::size_t>(j)];
        dsum += d[static_cast<std::size_t>(p + 1 + j)];
        d2sum += d[static_cast<std::size_t>(2 * (p + 1) + j)];
        // A2.4 agrees with A2.2.
        EXPECT_NEAR(basis_function(U, p, span - p + j, u), d[static_cast<std::size_t>(j)], 1e-12);
      }
      EXPECT_NEAR(sum, 1.0, 1e-13);
      const double scale = 1.0 / ((hi - lo) / (count - p));
      EXPECT_NEAR(dsum, 0.0, 1e-9 * scale * 100);
      EXPECT_NEAR(d2sum, 0.0, 1e-7 * scale * scale * 1e4);
    }
  }
}

TEST(Basis, ValidateKnotsNamesTheProblem) {
  const std::vector<double> good = {0, 0, 0, 1, 1, 1};
  EXPECT_TRUE(validate_knots(good, 2, 3));
  auto message = [](std::vector<double> k, int p, int n) { return validate_knots(k, p, n).error().message; };
  EXPECT_NE(message({0, 0, 0, 1, 1}, 2, 3).find("5 knots given, 6 expected"), std::string::npos);
  EXPECT_NE(message({0, 0, 0.5, 0.2, 1, 1}, 2, 3).find("decrease at index 3"), std::string::npos);
  EXPECT_NE(message({0, 0, 0, NAN, 1, 1}, 2, 3).find("[3] is not a finite number"), std::string::npos);
  EXPECT_NE(message({0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1}, 2, 6).find("repeats 3 times"), std::string::npos);
  EXPECT_NE(message({0, 0, 1, 1}, 0, 3).find("degree 0"), std::string::npos);
}

}  // namespace
}  // namespace spatial::geom
