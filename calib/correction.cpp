#include "calib/correction.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "calib/mixed_correction.h"
#include "calib/paper_correction.h"
#include "calib/polynomial_correction.h"
#include "calib/rbf_correction.h"

namespace spatial::calib {

Mat3 nearest_rotation(const Mat3& m) {
  // Higham: R <- (R + R^-T) / 2 converges quadratically to the polar factor.
  Mat3 r = m;
  for (int it = 0; it < 20; ++it) {
    const Mat3 next = 0.5 * (r + glm::transpose(glm::inverse(r)));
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

struct JsonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Vec3 vec3(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    throw JsonError(what + " must be [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

std::vector<Vec3> vec3s(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array()) throw JsonError(what + " must be an array");
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(vec3(j[i], what + "[" + std::to_string(i) + "]"));
  return out;
}

Mat4 matrix(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 4) throw JsonError(what + " must be 4 rows of 4 numbers");
  Mat4 m(1.0);
  for (int r = 0; r < 4; ++r) {
    const auto& row = j[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4) throw JsonError(what + " must be 4 rows of 4 numbers");
    for (int c = 0; c < 4; ++c) {
      if (!row[static_cast<std::size_t>(c)].is_number()) throw JsonError(what + " must be 4 rows of 4 numbers");
      m[c][r] = row[static_cast<std::size_t>(c)].get<double>();
    }
  }
  return m;
}

double number(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) throw JsonError(std::string("'") + key + "' must be a number");
  return j[key].get<double>();
}

}  // namespace

Result<std::unique_ptr<PositionCorrection>> correction_from_json(const nlohmann::json& j) {
  try {
    if (!j.is_object() || !j.contains("method") || !j["method"].is_string())
      throw JsonError("the correction has no \"method\"");
    const std::string method = j["method"];
    if (method == "affine")
      return std::unique_ptr<PositionCorrection>(new AffineCorrection(matrix(j.at("matrix"), "matrix")));
    if (method == "paper")
      return std::unique_ptr<PositionCorrection>(
          new PaperCorrection(matrix(j.at("A1"), "A1"), matrix(j.at("A2"), "A2"), number(j, "s"), number(j, "t")));
    if (method == "poly") {
      const int degree = static_cast<int>(number(j, "degree"));
      const std::vector<Vec3> coeffs = vec3s(j.at("coefficients"), "coefficients");
      if (degree < 1 || degree > 4 || coeffs.size() != PolynomialCorrection::exponents(degree).size())
        throw JsonError("poly: degree and coefficient count do not match");
      return std::unique_ptr<PositionCorrection>(
          new PolynomialCorrection(degree, vec3(j.at("centre"), "centre"), number(j, "scale"), coeffs));
    }
    if (method == "rbf") {
      const std::string kernel = j.value("kernel", "");
      if (kernel != "thin_plate" && kernel != "cubic" && kernel != "multiquadric")
        throw JsonError("rbf: kernel must be thin_plate, cubic or multiquadric");
      std::vector<Vec3> nodes = vec3s(j.at("nodes"), "nodes"), weights = vec3s(j.at("weights"), "weights");
      const std::vector<Vec3> aff = vec3s(j.at("affine"), "affine");
      if (nodes.size() != weights.size() || aff.size() != 4)
        throw JsonError("rbf: nodes, weights and affine do not match");
      return std::unique_ptr<PositionCorrection>(new RbfCorrection(
          kernel == "cubic"          ? RbfKernel::Cubic
          : kernel == "multiquadric" ? RbfKernel::Multiquadric
                                     : RbfKernel::ThinPlate,
          j.value("shape", 0.5), number(j, "lambda"), vec3(j.at("centre"), "centre"), number(j, "scale"),
          std::move(nodes), std::move(weights), {aff[0], aff[1], aff[2], aff[3]}));
    }
    if (method == "mixed") {
      auto eye = correction_from_json(j.at("eye"));
      if (!eye) throw JsonError("mixed: eye: " + eye.error().message);
      auto pen = correction_from_json(j.at("pen"));
      if (!pen) throw JsonError("mixed: pen: " + pen.error().message);
      return std::unique_ptr<PositionCorrection>(
          new MixedCorrection(std::move(*eye), std::move(*pen), number(j, "s"), number(j, "t")));
    }
    throw JsonError("unknown method '" + method + "' (affine, paper, poly, rbf or mixed)");
  } catch (const JsonError& e) {
    return make_error(std::string("calibration: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    return make_error(std::string("calibration: ") + e.what());
  }
}

}  // namespace spatial::calib
