#include "calib/paper_correction.h"

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "calib/point_set.h"

namespace spatial::calib {

namespace {
nlohmann::json matrix_json(const Mat4& m) {  // row-major rows
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m[0][r], m[1][r], m[2][r], m[3][r]});
  return rows;
}
Mat3 linear(const Mat4& m) { return Mat3(m); }
}  // namespace

Result<Mat4> fit_affine(std::span<const PointPair> pairs, const std::string& what) {
  if (Status s = check_point_pairs(pairs, 4, what); !s) return s.error();
  const auto n = static_cast<Eigen::Index>(pairs.size());
  // Centre the inputs for conditioning: o = L (m - c) + d.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const PointPair& p : pairs) c += Eigen::Vector3d(p.magnetic.x, p.magnetic.y, p.magnetic.z);
  c /= static_cast<double>(n);
  Eigen::MatrixXd X(n, 4), Y(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const PointPair& p = pairs[static_cast<std::size_t>(i)];
    X.row(i) << p.magnetic.x - c.x(), p.magnetic.y - c.y(), p.magnetic.z - c.z(), 1.0;
    Y.row(i) << p.optical.x, p.optical.y, p.optical.z;
  }
  const Eigen::MatrixXd B = X.colPivHouseholderQr().solve(Y);  // 4 x 3
  Mat4 m(1.0);
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) m[col][r] = B(col, r);
    m[3][r] = B(3, r) - (B(0, r) * c.x() + B(1, r) * c.y() + B(2, r) * c.z());
  }
  return m;
}

double mixing_weight(double r, double s, double t) {
  if (r <= s) return 1.0;
  if (r >= s + t) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * (r - s) / t));
}

Vec3 AffineCorrection::apply(const Vec3& x) const { return Vec3(m_ * glm::dvec4(x, 1.0)); }
Mat3 AffineCorrection::jacobian(const Vec3&) const { return linear(m_); }
nlohmann::json AffineCorrection::to_json() const { return {{"method", "affine"}, {"matrix", matrix_json(m_)}}; }

Vec3 PaperCorrection::apply(const Vec3& x) const {
  const double m = mixing_weight(glm::length(x), s_, t_);
  return Vec3((m * a1_ + (1.0 - m) * a2_) * glm::dvec4(x, 1.0));
}

Mat3 PaperCorrection::jacobian(const Vec3& x) const {
  const double r = glm::length(x);
  const double m = mixing_weight(r, s_, t_);
  Mat3 j = m * linear(a1_) + (1.0 - m) * linear(a2_);
  if (r > s_ && r < s_ + t_) {
    // d/dx of m(r): the mixing itself bends the map inside the blend shell.
    const double dm_dr = -0.5 * std::sin(std::numbers::pi * (r - s_) / t_) * std::numbers::pi / t_;
    const Vec3 diff = Vec3((a1_ - a2_) * glm::dvec4(x, 1.0));
    j += glm::outerProduct(diff, dm_dr * x / r);
  }
  return j;
}

nlohmann::json PaperCorrection::to_json() const {
  return {{"method", "paper"}, {"A1", matrix_json(a1_)}, {"A2", matrix_json(a2_)}, {"s", s_}, {"t", t_}};
}

Result<PaperCorrection> fit_paper(std::span<const PointPair> eye, std::span<const PointPair> pen, double s, double t) {
  if (!(s >= 0.0) || !(t > 0.0) || !std::isfinite(s) || !std::isfinite(t))
    return make_error("paper method: s must be >= 0 and t > 0 (got s = " + std::to_string(s) +
                      ", t = " + std::to_string(t) + ")");
  auto a1 = fit_affine(eye, "eye points (A1)");
  if (!a1) return a1.error();
  auto a2 = fit_affine(pen, "pen points (A2)");
  if (!a2) return a2.error();
  return PaperCorrection(*a1, *a2, s, t);
}

}  // namespace spatial::calib
