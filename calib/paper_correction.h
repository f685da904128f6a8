#pragma once
// The paper's method (section 4.2): two general 4x4 affine matrices fitted by
// linear least squares, A1 from points around the eyes and A2 from the pen's
// working space, mixed by the distance r of the reading from the field source:
//   A = m A1 + (1 - m) A2,  m = 1/2 {1 + cos(pi (r - s) / t)} for s <= r <= s + t,
//   m = 1 below s, m = 0 above s + t  (s = 250 mm, t = 100 mm by default).
#include <span>

#include "calib/correction.h"

namespace spatial::calib {

// A general affine 4x4 (last row 0 0 0 1) mapping magnetic to optical by
// least squares; needs >= 4 non-coplanar, distinct, finite points.
Result<Mat4> fit_affine(std::span<const PointPair> pairs, const std::string& what = "points");

double mixing_weight(double r, double s, double t);

class AffineCorrection final : public PositionCorrection {
 public:
  explicit AffineCorrection(const Mat4& m) : m_(m) {}
  Vec3 apply(const Vec3& magnetic) const override;
  Mat3 jacobian(const Vec3& magnetic) const override;
  std::string method() const override { return "affine"; }
  nlohmann::json to_json() const override;
  const Mat4& matrix() const { return m_; }

 private:
  Mat4 m_;
};

class PaperCorrection final : public PositionCorrection {
 public:
  PaperCorrection(const Mat4& a1, const Mat4& a2, double s = 250.0, double t = 100.0)
      : a1_(a1), a2_(a2), s_(s), t_(t) {}
  Vec3 apply(const Vec3& magnetic) const override;
  Mat3 jacobian(const Vec3& magnetic) const override;
  std::string method() const override { return "paper"; }
  nlohmann::json to_json() const override;
  const Mat4& a1() const { return a1_; }
  const Mat4& a2() const { return a2_; }
  double s() const { return s_; }
  double t() const { return t_; }

 private:
  Mat4 a1_, a2_;
  double s_, t_;
};

Result<PaperCorrection> fit_paper(std::span<const PointPair> eye, std::span<const PointPair> pen, double s = 250.0,
                                  double t = 100.0);

}  // namespace spatial::calib
