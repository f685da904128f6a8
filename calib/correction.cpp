#include "calib/correction.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "calib/field_reader.h"
#include "calib/mixed_correction.h"
#include "calib/paper_correction.h"
#include "calib/polynomial_correction.h"
#include "calib/rbf_correction.h"
#include "engine/core/format.h"

namespace spatial::calib {

Mat3 nearest_rotation(const Mat3& m) {
  // A singular, mirroring or non-finite Jacobian (possible far outside a
  // poly/RBF correction's fitted box) has no rotation as its polar factor:
  // leave the orientation uncorrected rather than turn it into NaN.
  double size = 0.0;
  for (int c = 0; c < 3; ++c) size = std::max(size, glm::length(m[c]));
  const double det = glm::determinant(m);
  if (!std::isfinite(size) || !std::isfinite(det) || !(det > 1e-9 * size * size * size)) return Mat3(1.0);
  // Higham: R <- (R + R^-T) / 2 converges quadratically to the polar factor.
  Mat3 r = m;
  for (int it = 0; it < 20; ++it) {
    const Mat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(next[c].x) || !std::isfinite(next[c].y) || !std::isfinite(next[c].z)) return Mat3(1.0);
    double change = 0.0;
    for (int c = 0; c < 3; ++c) change = std::max(change, glm::length(next[c] - r[c]));
    r = next;
    if (change < 1e-15) break;
  }
  return r;
}

Pose PositionCorrection::correct(const Pose& magnetic) const {
  Pose out;
  out.position = apply(magnetic.position);
  out.orientation =
      glm::normalize(glm::quat_cast(nearest_rotation(jacobian(magnetic.position))) * magnetic.orientation);
  return out;
}

namespace {

using limits::kCoefficientMm;
using limits::kLengthMm;

// A poly or RBF correction is a formula that is only meaningful near its
// fitting points: probe it there (the centre and the corners of its box).
void probe(const PositionCorrection& c, const Vec3& centre, double scale, const std::string& path) {
  for (int k = -1; k < 8; ++k) {
    const Vec3 corner = k < 0 ? Vec3(0.0) : Vec3(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0);
    const Vec3 x = centre + scale * corner;
    const Vec3 y = c.apply(x);
    for (int a = 0; a < 3; ++a)
      if (!kLengthMm.contains(y[a]))
        throw FieldError("field '" + path + "' maps the magnetic point (" + format_number(x.x) + ", " +
                         format_number(x.y) + ", " + format_number(x.z) + ") of its fitted box to coordinate " +
                         format_number(y[a]) + "; expected " + describe_range(kLengthMm, "mm"));
  }
  check_linear_gain(c.jacobian(centre), path + " (its Jacobian at the centre)");
}

std::unique_ptr<PositionCorrection> read_correction(const FieldReader& f, const std::string& path, bool allow_mixed) {
  const std::string method = f.string("method");
  if (method == "affine") {
    const Mat4 m = f.matrix4("matrix", kLengthMm);
    check_affine(m, f.field("matrix"));
    return std::make_unique<AffineCorrection>(m);
  }
  if (method == "paper") {
    const Mat4 a1 = f.matrix4("A1", kLengthMm), a2 = f.matrix4("A2", kLengthMm);
    check_affine(a1, f.field("A1"));
    check_affine(a2, f.field("A2"));
    return std::make_unique<PaperCorrection>(a1, a2, f.number("s", limits::kBlendStartMm, "mm"),
                                             f.number("t", limits::kBlendWidthMm, "mm"));
  }
  if (method == "poly") {
    const int degree = f.integer("degree", limits::kPolyDegree);
    const std::size_t terms = PolynomialCorrection::exponents(degree).size();
    std::vector<Vec3> coeffs = f.vec3s("coefficients", kCoefficientMm, "mm", terms, terms);
    const Vec3 centre = f.vec3("centre", kLengthMm, "mm");
    const double scale = f.number("scale", limits::kScaleMm, "mm");
    auto c = std::make_unique<PolynomialCorrection>(degree, centre, scale, std::move(coeffs));
    probe(*c, centre, scale, path);
    return c;
  }
  if (method == "rbf") {
    const std::string kernel = f.string("kernel");
    if (kernel != "thin_plate" && kernel != "cubic" && kernel != "multiquadric")
      f.fail("kernel", "is \"" + kernel + "\"; expected thin_plate, cubic or multiquadric");
    const auto max_nodes = static_cast<std::size_t>(limits::kMaxRbfNodes);
    std::vector<Vec3> nodes = f.vec3s("nodes", limits::kRbfNode, "", 1, max_nodes);
    std::vector<Vec3> weights = f.vec3s("weights", kCoefficientMm, "mm", nodes.size(), nodes.size());
    const std::vector<Vec3> aff = f.vec3s("affine", kCoefficientMm, "mm", 4, 4);
    const Vec3 centre = f.vec3("centre", kLengthMm, "mm");
    const double scale = f.number("scale", limits::kScaleMm, "mm");
    auto c = std::make_unique<RbfCorrection>(
        kernel == "cubic"          ? RbfKernel::Cubic
        : kernel == "multiquadric" ? RbfKernel::Multiquadric
                                   : RbfKernel::ThinPlate,
        f.number_or("shape", 0.5, limits::kRbfShape, ""), f.number("lambda", limits::kRbfLambda, ""), centre, scale,
        std::move(nodes), std::move(weights), std::array<Vec3, 4>{aff[0], aff[1], aff[2], aff[3]});
    probe(*c, centre, scale, path);
    return c;
  }
  if (method == "mixed") {
    // One level only: a mixed part of a mixed correction would evaluate both
    // of its parts in every blend shell, 2^depth evaluations per reading.
    if (!allow_mixed) f.fail("method", "is \"mixed\" inside a mixed correction; expected affine, paper, poly or rbf");
    const double s = f.number("s", limits::kBlendStartMm, "mm"), t = f.number("t", limits::kBlendWidthMm, "mm");
    std::shared_ptr<const PositionCorrection> eye = read_correction(f.object("eye"), f.field("eye"), false);
    std::shared_ptr<const PositionCorrection> pen = read_correction(f.object("pen"), f.field("pen"), false);
    return std::make_unique<MixedCorrection>(std::move(eye), std::move(pen), s, t);
  }
  f.fail("method", "is \"" + method + "\"; expected affine, paper, poly, rbf or mixed");
}

}  // namespace

Result<std::unique_ptr<PositionCorrection>> correction_from_json(const nlohmann::json& j, const std::string& path) {
  try {
    return read_correction(FieldReader(j, path), path, true);
  } catch (const FieldError& e) {
    return make_error(std::string("tracker correction: ") + e.what());
  }
}

}  // namespace spatial::calib
