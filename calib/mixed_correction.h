#pragma once
// The paper's mixing generalised: any correction fitted on the eye points and
// any fitted on the pen points, blended by the same cosine weight of the
// distance from the field source (m = 1 within s, 0 beyond s + t). Each
// region keeps its own smoothing, which matters because the tracker's noise
// grows steeply with the distance (the pen region is far noisier).
#include <memory>

#include "calib/correction.h"

namespace spatial::calib {

class MixedCorrection final : public PositionCorrection {
 public:
  MixedCorrection(std::shared_ptr<const PositionCorrection> eye, std::shared_ptr<const PositionCorrection> pen,
                  double s, double t)
      : eye_(std::move(eye)), pen_(std::move(pen)), s_(s), t_(t) {}
  Vec3 apply(const Vec3& magnetic) const override;
  Mat3 jacobian(const Vec3& magnetic) const override;
  std::string method() const override { return "mixed"; }
  nlohmann::json to_json() const override;

 private:
  std::shared_ptr<const PositionCorrection> eye_, pen_;
  double s_, t_;
};

}  // namespace spatial::calib
