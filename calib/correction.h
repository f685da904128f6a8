#pragma once
// Position corrections from the magnetic tracker's frame (origin at the field
// source) to the optical (real-space) frame, and their orientation
// correction. Implementations: the paper's mixed matrices (paper_correction.h),
// a global polynomial (polynomial_correction.h), radial basis functions
// (rbf_correction.h); fitting and the choice of method: fit_correction.h.
//
// Orientation: the position correction f maps the distorted magnetic space
// onto real space; locally it is its Jacobian J. A sensor frame carried
// through that map turns by the rotation part of J (its polar factor), so a
// measured orientation q is corrected to polar(J(m)) * q. This needs no
// extra calibration data (the paper's point pairs carry no orientation).
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "calib/types.h"
#include "engine/core/result.h"

namespace spatial::calib {

class PositionCorrection {
 public:
  virtual ~PositionCorrection() = default;
  // The optical position for a magnetic reading.
  virtual Vec3 apply(const Vec3& magnetic) const = 0;
  // d apply / d magnetic at a reading (columns are the partial derivatives).
  virtual Mat3 jacobian(const Vec3& magnetic) const = 0;
  // "paper", "affine", "poly" or "rbf".
  virtual std::string method() const = 0;
  // A description that correction_from_json() reads back exactly.
  virtual nlohmann::json to_json() const = 0;

  // Position and orientation of a magnetic pose in the optical frame.
  Pose correct(const Pose& magnetic) const;
};

// The rotation nearest to m (the polar factor), by Higham's iteration; the
// identity where m is singular, mirrors (det <= 0) or is not finite.
Mat3 nearest_rotation(const Mat3& m);

// Reads and checks a correction (every field against calib/calibration_limits.h);
// `path` names the object in messages ("correction" in tracker.json).
Result<std::unique_ptr<PositionCorrection>> correction_from_json(const nlohmann::json& j,
                                                                 const std::string& path = "correction");

}  // namespace spatial::calib
