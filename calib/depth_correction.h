#pragma once
// Perceptual depth correction (the paper's matrix C, section 4.4): the eye
// points and the screen position used in the stereo calculation are modified
// so that what the user sees lands where it is meant to be.
//
// Model (screen frame, mm; the physical screen is X = 0). A renderer with eye
// points l', r' and projection plane X = s draws target T at the points
// where the rays l'->T and r'->T cross X = s, and shows those points' (Y, Z)
// at the same place on the physical screen. A viewer whose true eyes are
// l + dl, r + dr and who perceives the screen at X = sigma fuses the two
// image points (taken at X = sigma) by triangulation: the midpoint of the
// shortest segment between the two sight rays.
//
// Fitting from samples (measured eyes l, r; target T; pen P where the user saw
// T, all rendered with the measured eye points and s = 0) estimates the
// viewer's dl, dr and sigma by Levenberg-Marquardt; rendering with eye points
// l + dl, r + dr and s = sigma then reproduces the viewer's geometry exactly,
// so the perceived point is the target.
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "calib/types.h"
#include "engine/core/result.h"

namespace spatial::calib {

struct DepthSample {
  Vec3 left{0.0}, right{0.0};  // measured eye points
  Vec3 target{0.0};            // where the target was meant to be
  Vec3 pen{0.0};               // where the user put the pen
};

// Columns lx,ly,lz,rx,ry,rz,tx,ty,tz,px,py,pz.
Result<std::vector<DepthSample>> read_depth_samples(const std::string& path);

struct DepthCorrection {
  Vec3 left_offset{0.0}, right_offset{0.0};
  double screen_offset = 0.0;  // along X, mm
};

// The two image points on the physical screen (X = 0) for a renderer using
// eyes l + correction.left_offset, r + correction.right_offset and plane X = s.
std::pair<Vec3, Vec3> screen_images(const DepthCorrection& correction, const Vec3& l, const Vec3& r,
                                    const Vec3& target);
// What a viewer with true eyes (tl, tr) who sees the screen at X = sigma
// perceives from two image points of the physical screen.
Vec3 fuse(const Vec3& tl, const Vec3& tr, const Vec3& image_l, const Vec3& image_r, double sigma = 0.0);

struct DepthFit {
  DepthCorrection correction;
  double mean_depth_before = 0.0;  // mean |P.x - T.x| of the samples (as measured)
  double mean_depth_after = 0.0;   // mean depth difference the fitted viewer model predicts after correction
  double model_rms = 0.0;          // how well the viewer model explains the samples, mm
  std::size_t n = 0;
};

// Needs >= 8 samples with targets spread in depth.
Result<DepthFit> fit_depth_correction(std::span<const DepthSample> samples);

nlohmann::json to_json(const DepthCorrection& c);
Result<DepthCorrection> depth_from_json(const nlohmann::json& j);

}  // namespace spatial::calib
