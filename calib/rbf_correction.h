#pragma once
// A radial-basis-function correction: optical = sum_i w_i phi(|x - x_i|) +
// affine(x) over the normalised magnetic positions x_i of the fitting points,
// with a smoothing term lambda on the diagonal so noisy points are
// approximated, not interpolated. Kernels: polyharmonic r (the 3D thin-plate
// spline) and r^3, and the multiquadric sqrt(r^2 + c^2) with shape c, all
// with a linear polynomial tail (coordinates normalised to about [-1, 1]).
#include <span>
#include <vector>

#include "calib/correction.h"

namespace spatial::calib {

enum class RbfKernel { ThinPlate /* r */, Cubic /* r^3 */, Multiquadric /* sqrt(r^2 + c^2) */ };
std::string kernel_name(RbfKernel k);

class RbfCorrection final : public PositionCorrection {
 public:
  RbfCorrection(RbfKernel kernel, double shape, double lambda, Vec3 centre, double scale, std::vector<Vec3> nodes,
                std::vector<Vec3> weights, std::array<Vec3, 4> affine);
  Vec3 apply(const Vec3& magnetic) const override;
  Mat3 jacobian(const Vec3& magnetic) const override;
  std::string method() const override { return "rbf"; }
  nlohmann::json to_json() const override;
  RbfKernel kernel() const { return kernel_; }
  double lambda() const { return lambda_; }

 private:
  RbfKernel kernel_;
  double shape_;  // multiquadric c (normalised units)
  double lambda_;
  Vec3 centre_;
  double scale_;
  std::vector<Vec3> nodes_;     // normalised
  std::vector<Vec3> weights_;   // per node
  std::array<Vec3, 4> affine_;  // x, y, z and constant coefficients
};

Result<RbfCorrection> fit_rbf(std::span<const PointPair> pairs, RbfKernel kernel, double lambda, double shape = 0.5);

}  // namespace spatial::calib
