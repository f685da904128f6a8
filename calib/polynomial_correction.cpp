#include "calib/polynomial_correction.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "calib/point_set.h"

namespace spatial::calib {

namespace {
// Powers x^0..x^d of each normalised coordinate.
void powers(const Vec3& x, int d, double (*out)[5]) {
  for (int c = 0; c < 3; ++c) {
    out[c][0] = 1.0;
    for (int k = 1; k <= d; ++k) out[c][k] = out[c][k - 1] * x[c];
  }
}

std::pair<Vec3, double> normalisation(std::span<const PointPair> pairs) {
  Vec3 lo(1e300), hi(-1e300);
  for (const PointPair& p : pairs) lo = glm::min(lo, p.magnetic), hi = glm::max(hi, p.magnetic);
  const Vec3 centre = 0.5 * (lo + hi);
  const double scale = std::max(0.5 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}), 1e-9);
  return {centre, scale};
}
}  // namespace

std::vector<std::array<int, 3>> PolynomialCorrection::exponents(int degree) {
  std::vector<std::array<int, 3>> out;
  for (int total = 0; total <= degree; ++total)
    for (int a = total; a >= 0; --a)
      for (int b = total - a; b >= 0; --b) out.push_back({a, b, total - a - b});
  return out;
}

PolynomialCorrection::PolynomialCorrection(int degree, Vec3 centre, double scale, std::vector<Vec3> coefficients)
    : degree_(degree),
      centre_(centre),
      scale_(scale),
      coefficients_(std::move(coefficients)),
      exponents_(exponents(degree)) {
  SPATIAL_ASSERT(coefficients_.size() == exponents_.size(),
                 "PolynomialCorrection: coefficient count does not match the degree");
}

Vec3 PolynomialCorrection::apply(const Vec3& magnetic) const {
  double pw[3][5];
  powers((magnetic - centre_) / scale_, degree_, pw);
  Vec3 out(0.0);
  for (std::size_t k = 0; k < exponents_.size(); ++k) {
    const auto& e = exponents_[k];
    out += (pw[0][e[0]] * pw[1][e[1]] * pw[2][e[2]]) * coefficients_[k];
  }
  return out;
}

Mat3 PolynomialCorrection::jacobian(const Vec3& magnetic) const {
  double pw[3][5];
  powers((magnetic - centre_) / scale_, degree_, pw);
  Mat3 j(0.0);
  for (std::size_t k = 0; k < exponents_.size(); ++k) {
    const auto& e = exponents_[k];
    for (int c = 0; c < 3; ++c) {
      if (e[static_cast<std::size_t>(c)] == 0) continue;
      double term = e[static_cast<std::size_t>(c)] / scale_;
      for (int o = 0; o < 3; ++o) {
        const int power = e[static_cast<std::size_t>(o)] - (o == c ? 1 : 0);
        term *= pw[o][power];
      }
      j[c] += term * coefficients_[k];  // column c: d/dx_c
    }
  }
  return j;
}

nlohmann::json PolynomialCorrection::to_json() const {
  nlohmann::json coeffs = nlohmann::json::array();
  for (const Vec3& c : coefficients_) coeffs.push_back({c.x, c.y, c.z});
  return {{"method", "poly"},
          {"degree", degree_},
          {"centre", {centre_.x, centre_.y, centre_.z}},
          {"scale", scale_},
          {"coefficients", coeffs}};
}

Result<PolynomialCorrection> fit_polynomial(std::span<const PointPair> pairs, int degree) {
  if (degree < 1 || degree > 4)
    return make_error("polynomial correction: degree " + std::to_string(degree) + " is outside 1..4");
  const auto exps = PolynomialCorrection::exponents(degree);
  if (Status s =
          check_point_pairs(pairs, 2 * exps.size(), "points for a degree-" + std::to_string(degree) + " polynomial");
      !s)
    return s.error();
  const auto [centre, scale] = normalisation(pairs);
  const auto n = static_cast<Eigen::Index>(pairs.size()), terms = static_cast<Eigen::Index>(exps.size());
  Eigen::MatrixXd X(n, terms), Y(n, 3);
  double pw[3][5];
  for (Eigen::Index i = 0; i < n; ++i) {
    const PointPair& p = pairs[static_cast<std::size_t>(i)];
    powers((p.magnetic - centre) / scale, degree, pw);
    for (Eigen::Index k = 0; k < terms; ++k) {
      const auto& e = exps[static_cast<std::size_t>(k)];
      X(i, k) = pw[0][e[0]] * pw[1][e[1]] * pw[2][e[2]];
    }
    Y.row(i) << p.optical.x, p.optical.y, p.optical.z;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < terms)
    return make_error("polynomial correction: the points do not determine a degree-" + std::to_string(degree) +
                      " polynomial (rank " + std::to_string(qr.rank()) + " of " + std::to_string(terms) + ")");
  const Eigen::MatrixXd B = qr.solve(Y);
  std::vector<Vec3> coeffs(static_cast<std::size_t>(terms));
  for (Eigen::Index k = 0; k < terms; ++k) coeffs[static_cast<std::size_t>(k)] = Vec3(B(k, 0), B(k, 1), B(k, 2));
  return PolynomialCorrection(degree, centre, scale, std::move(coeffs));
}

}  // namespace spatial::calib
