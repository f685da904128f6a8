#pragma once
// A global polynomial correction: each optical coordinate is a polynomial of
// total degree d (2..4) in the normalised magnetic coordinates, fitted by
// least squares (a degree-4 polynomial has 35 coefficients per coordinate).
#include <array>
#include <span>
#include <vector>

#include "calib/correction.h"

namespace spatial::calib {

class PolynomialCorrection final : public PositionCorrection {
 public:
  PolynomialCorrection(int degree, Vec3 centre, double scale, std::vector<Vec3> coefficients);
  Vec3 apply(const Vec3& magnetic) const override;
  Mat3 jacobian(const Vec3& magnetic) const override;
  std::string method() const override { return "poly"; }
  nlohmann::json to_json() const override;
  int degree() const { return degree_; }

  // Exponents (a, b, c) with a + b + c <= degree, in the order of the coefficients.
  static std::vector<std::array<int, 3>> exponents(int degree);

 private:
  int degree_;
  Vec3 centre_;
  double scale_;
  std::vector<Vec3> coefficients_;
  std::vector<std::array<int, 3>> exponents_;
};

// Needs at least twice as many points as coefficients.
Result<PolynomialCorrection> fit_polynomial(std::span<const PointPair> pairs, int degree);

}  // namespace spatial::calib
