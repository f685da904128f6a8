#include "calib/depth_correction.h"

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>

#include "calib/csv.h"
#include "calib/field_reader.h"
#include "engine/core/format.h"

namespace spatial::calib {

Result<std::vector<DepthSample>> read_depth_samples(const std::string& path) {
  auto table = read_csv(path);
  if (!table) return table.error();
  constexpr std::string_view cols[] = {"lx", "ly", "lz", "rx", "ry", "rz", "tx", "ty", "tz", "px", "py", "pz"};
  auto values = numeric_columns(*table, cols);
  if (!values) return values.error();
  std::vector<DepthSample> out;
  for (const auto& r : *values)
    out.push_back({{r[0], r[1], r[2]}, {r[3], r[4], r[5]}, {r[6], r[7], r[8]}, {r[9], r[10], r[11]}});
  return out;
}

namespace {
// Where the ray from eye e through target t crosses the plane X = s, shown at X = 0.
Vec3 image(const Vec3& e, const Vec3& t, double s) {
  const double k = (s - e.x) / (t.x - e.x);
  const Vec3 p = e + k * (t - e);
  return {0.0, p.y, p.z};
}
}  // namespace

std::pair<Vec3, Vec3> screen_images(const DepthCorrection& c, const Vec3& l, const Vec3& r, const Vec3& target) {
  return {image(l + c.left_offset, target, c.screen_offset), image(r + c.right_offset, target, c.screen_offset)};
}

Vec3 fuse(const Vec3& tl, const Vec3& tr, const Vec3& il, const Vec3& ir, double sigma) {
  const Vec3 a = Vec3(sigma, il.y, il.z), b = Vec3(sigma, ir.y, ir.z);
  const Vec3 u = a - tl, v = b - tr, w = tl - tr;
  const double uu = glm::dot(u, u), uv = glm::dot(u, v), vv = glm::dot(v, v), uw = glm::dot(u, w), vw = glm::dot(v, w);
  const double den = uu * vv - uv * uv;
  if (std::abs(den) <= 1e-12 * uu * vv) return 0.5 * (a + b);  // parallel rays: no depth cue
  const double p = (uv * vw - vv * uw) / den, q = (uu * vw - uv * uw) / den;
  return 0.5 * ((tl + p * u) + (tr + q * v));
}

Result<DepthFit> fit_depth_correction(std::span<const DepthSample> samples) {
  if (samples.size() < 8) return make_error("depth: " + std::to_string(samples.size()) + " samples, at least 8 needed");
  double xmin = 1e300, xmax = -1e300;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const DepthSample& s = samples[k];
    for (const Vec3* v : {&s.left, &s.right, &s.target, &s.pen})
      for (int c = 0; c < 3; ++c)
        if (!limits::kLengthMm.contains((*v)[c]))
          return make_error("depth: sample " + std::to_string(k) + " has coordinate " + format_number((*v)[c]) +
                            "; expected a finite number in " + describe_range(limits::kLengthMm, "mm"));
    if (glm::length(s.left - s.right) < 20.0)
      return make_error("depth: sample " + std::to_string(k) + ": the eye points are less than 20 mm apart");
    if (s.left.x <= s.target.x || s.right.x <= s.target.x)
      return make_error("depth: sample " + std::to_string(k) +
                        ": the target is not between the screen side and the eyes");
    xmin = std::min(xmin, s.target.x), xmax = std::max(xmax, s.target.x);
  }
  if (xmax - xmin < 50.0) return make_error("depth: the targets must spread at least 50 mm in depth (X)");

  // Viewer parameters theta = (dl, dr, sigma); residuals: predicted percept - pen.
  const DepthCorrection none;
  auto residuals = [&](const Eigen::Matrix<double, 7, 1>& th) {
    Eigen::VectorXd r(static_cast<Eigen::Index>(3 * samples.size()));
    const Vec3 dl(th(0), th(1), th(2)), dr(th(3), th(4), th(5));
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const DepthSample& s = samples[k];
      const auto [il, ir] = screen_images(none, s.left, s.right, s.target);
      const Vec3 seen = fuse(s.left + dl, s.right + dr, il, ir, th(6));
      for (int c = 0; c < 3; ++c) r(static_cast<Eigen::Index>(3 * k) + c) = seen[c] - s.pen[c];
    }
    return r;
  };
  Eigen::Matrix<double, 7, 1> th = Eigen::Matrix<double, 7, 1>::Zero();
  Eigen::VectorXd r = residuals(th);
  double cost = r.squaredNorm();
  double mu = 1e-3;
  constexpr double kPrior = 1e-6;  // keeps weakly seen directions near zero
  for (int it = 0; it < 100; ++it) {
    Eigen::MatrixXd J(r.size(), 7);
    for (int p = 0; p < 7; ++p) {
      Eigen::Matrix<double, 7, 1> t2 = th;
      t2(p) += 1e-4;
      J.col(p) = (residuals(t2) - r) / 1e-4;
    }
    const Eigen::Matrix<double, 7, 7> H = J.transpose() * J;
    const Eigen::Matrix<double, 7, 1> g = J.transpose() * r + kPrior * th;
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::Matrix<double, 7, 7> A = H;
      for (int p = 0; p < 7; ++p) A(p, p) += mu * (H(p, p) + 1e-9) + kPrior;
      const Eigen::Matrix<double, 7, 1> step = A.ldlt().solve(-g);
      const Eigen::VectorXd r2 = residuals(th + step);
      const double c2 = r2.squaredNorm();
      if (c2 < cost) {
        th += step, r = r2;
        const bool converged = cost - c2 < 1e-12 * cost || step.norm() < 1e-9;
        cost = c2, mu = std::max(mu * 0.3, 1e-9), improved = true;
        if (converged) it = 100;
      } else {
        mu *= 10.0;
      }
    }
    if (!improved) break;
  }
  DepthFit fit;
  fit.n = samples.size();
  fit.correction = {Vec3(th(0), th(1), th(2)), Vec3(th(3), th(4), th(5)), th(6)};
  fit.model_rms = std::sqrt(cost / static_cast<double>(samples.size()));
  for (const DepthSample& s : samples) {
    fit.mean_depth_before += std::abs(s.pen.x - s.target.x);
    const auto [il, ir] = screen_images(fit.correction, s.left, s.right, s.target);
    const Vec3 seen = fuse(s.left + fit.correction.left_offset, s.right + fit.correction.right_offset, il, ir, th(6));
    fit.mean_depth_after += std::abs(seen.x - s.target.x);
  }
  fit.mean_depth_before /= static_cast<double>(fit.n);
  fit.mean_depth_after /= static_cast<double>(fit.n);
  return fit;
}

nlohmann::json to_json(const DepthCorrection& c) {
  return {{"left_eye_offset_mm", {c.left_offset.x, c.left_offset.y, c.left_offset.z}},
          {"right_eye_offset_mm", {c.right_offset.x, c.right_offset.y, c.right_offset.z}},
          {"screen_offset_mm", c.screen_offset}};
}

Result<DepthCorrection> depth_from_json(const nlohmann::json& j) {
  try {
    const FieldReader f(j, "");
    DepthCorrection c;
    c.left_offset = f.vec3("left_eye_offset_mm", limits::kEyeOffsetMm, "mm");
    c.right_offset = f.vec3("right_eye_offset_mm", limits::kEyeOffsetMm, "mm");
    c.screen_offset = f.number("screen_offset_mm", limits::kScreenOffsetMm, "mm");
    return c;
  } catch (const FieldError& e) {
    return make_error(std::string("depth correction: ") + e.what());
  }
}

}  // namespace spatial::calib
