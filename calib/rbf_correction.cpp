#include "calib/rbf_correction.h"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "calib/point_set.h"

namespace spatial::calib {

namespace {
double phi(RbfKernel k, double c, double r) {
  switch (k) {
    case RbfKernel::ThinPlate:
      return r;
    case RbfKernel::Cubic:
      return r * r * r;
    case RbfKernel::Multiquadric:
      return std::sqrt(r * r + c * c);
  }
  return r;
}
// grad phi(|d|) = phi'(r) d / r.
Vec3 grad_phi(RbfKernel k, double c, const Vec3& d) {
  const double r = glm::length(d);
  switch (k) {
    case RbfKernel::ThinPlate:
      return r == 0.0 ? Vec3(0.0) : d / r;
    case RbfKernel::Cubic:
      return 3.0 * r * d;
    case RbfKernel::Multiquadric: {
      const double s = std::sqrt(r * r + c * c);  // 0 at a node when c = 0 (phi is then r)
      return s == 0.0 ? Vec3(0.0) : d / s;
    }
  }
  return Vec3(0.0);
}
}  // namespace

std::string kernel_name(RbfKernel k) {
  switch (k) {
    case RbfKernel::ThinPlate:
      return "thin_plate";
    case RbfKernel::Cubic:
      return "cubic";
    case RbfKernel::Multiquadric:
      return "multiquadric";
  }
  return "?";
}

RbfCorrection::RbfCorrection(RbfKernel kernel, double shape, double lambda, Vec3 centre, double scale,
                             std::vector<Vec3> nodes, std::vector<Vec3> weights, std::array<Vec3, 4> affine)
    : kernel_(kernel),
      shape_(shape),
      lambda_(lambda),
      centre_(centre),
      scale_(scale),
      nodes_(std::move(nodes)),
      weights_(std::move(weights)),
      affine_(affine) {
  SPATIAL_ASSERT(nodes_.size() == weights_.size(), "RbfCorrection: one weight per node");
}

Vec3 RbfCorrection::apply(const Vec3& magnetic) const {
  const Vec3 x = (magnetic - centre_) / scale_;
  Vec3 out = affine_[0] * x.x + affine_[1] * x.y + affine_[2] * x.z + affine_[3];
  for (std::size_t i = 0; i < nodes_.size(); ++i) out += phi(kernel_, shape_, glm::length(x - nodes_[i])) * weights_[i];
  return out;
}

Mat3 RbfCorrection::jacobian(const Vec3& magnetic) const {
  const Vec3 x = (magnetic - centre_) / scale_;
  Mat3 j(affine_[0], affine_[1], affine_[2]);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    j += glm::outerProduct(weights_[i], grad_phi(kernel_, shape_, x - nodes_[i]));
  return j / scale_;
}

nlohmann::json RbfCorrection::to_json() const {
  auto vecs = [](const std::vector<Vec3>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const Vec3& p : v) a.push_back({p.x, p.y, p.z});
    return a;
  };
  nlohmann::json aff = nlohmann::json::array();
  for (const Vec3& p : affine_) aff.push_back({p.x, p.y, p.z});
  return {{"method", "rbf"},
          {"kernel", kernel_name(kernel_)},
          {"shape", shape_},
          {"lambda", lambda_},
          {"centre", {centre_.x, centre_.y, centre_.z}},
          {"scale", scale_},
          {"nodes", vecs(nodes_)},
          {"weights", vecs(weights_)},
          {"affine", aff}};
}

Result<RbfCorrection> fit_rbf(std::span<const PointPair> pairs, RbfKernel kernel, double lambda, double shape) {
  if (Status s = check_point_pairs(pairs, 5, "points for the RBF correction"); !s) return s.error();
  if (!(lambda >= 0.0)) return make_error("RBF correction: lambda must be >= 0");
  Vec3 lo(1e300), hi(-1e300);
  for (const PointPair& p : pairs) lo = glm::min(lo, p.magnetic), hi = glm::max(hi, p.magnetic);
  const Vec3 centre = 0.5 * (lo + hi);
  const double scale = std::max(0.5 * std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}), 1e-9);
  const auto n = static_cast<Eigen::Index>(pairs.size());
  std::vector<Vec3> nodes;
  for (const PointPair& p : pairs) nodes.push_back((p.magnetic - centre) / scale);
  // [Phi + lambda I, P; P^T, 0] [w; c] = [y; 0]
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + 4, n + 4);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n + 4, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3& xi = nodes[static_cast<std::size_t>(i)];
    for (Eigen::Index k = 0; k < n; ++k)
      A(i, k) = phi(kernel, shape, glm::length(xi - nodes[static_cast<std::size_t>(k)]));
    A(i, i) += lambda;
    A(i, n) = A(n, i) = xi.x;
    A(i, n + 1) = A(n + 1, i) = xi.y;
    A(i, n + 2) = A(n + 2, i) = xi.z;
    A(i, n + 3) = A(n + 3, i) = 1.0;
    const Vec3& o = pairs[static_cast<std::size_t>(i)].optical;
    b.row(i) << o.x, o.y, o.z;
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const Eigen::MatrixXd x = lu.solve(b);
  if (!x.allFinite() || ((A * x - b).norm() > 1e-6 * (1.0 + b.norm())))
    return make_error("RBF correction: the system is singular for these points");
  std::vector<Vec3> weights(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) weights[static_cast<std::size_t>(i)] = Vec3(x(i, 0), x(i, 1), x(i, 2));
  std::array<Vec3, 4> affine;
  for (int k = 0; k < 4; ++k) affine[static_cast<std::size_t>(k)] = Vec3(x(n + k, 0), x(n + k, 1), x(n + k, 2));
  return RbfCorrection(kernel, shape, lambda, centre, scale, std::move(nodes), std::move(weights), affine);
}

}  // namespace spatial::calib
