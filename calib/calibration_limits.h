#pragma once
// The plausible ranges of every number in a calibration file (tracker.json,
// screen.json, eyes.json, depth.json) and in the measurements spatial-calib
// fits them from. Loaders (correction_from_json, screen_from_json,
// eye_model_from_json, depth_from_json, read_calibration) refuse a value
// outside its range with a message naming the field and the value, and
// spatial-calib runs the same loader on what it is about to write, so a
// calibration holding NaN, inf (null in JSON) or an absurd value is never
// written and never applied. The ranges are wide on purpose: they stop
// garbage (1e308, 0, -1, a zero matrix), not unusual rigs.
//
// All lengths are millimetres; "normalised" coordinates are the poly/RBF
// inputs (magnetic - centre) / scale, about [-1, 1] for the fitting points.
#include <cstddef>

namespace spatial::calib::limits {

struct Range {
  double lo, hi;
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};

// Measurements (CSV columns) and every position, centre, translation or
// origin in a file: |v| <= 100 m. A tracker's working volume is a few metres.
inline constexpr double kMaxLengthMm = 1e5;
inline constexpr Range kLengthMm{-kMaxLengthMm, kMaxLengthMm};
// Screen grid indices (i, j): a 100 mm grid on a wall has tens of points a side.
inline constexpr Range kGridIndex{-1000.0, 1000.0};

// --- tracker correction A (tracker.json "correction") ---
// Affine matrices (affine "matrix", paper "A1"/"A2"): last row 0 0 0 1 (to
// 1e-9); the linear 3x3 part's singular values within kLinearGain (mm per mm:
// invertible, and a magnetic tracker is off by percent, not by a factor 100).
inline constexpr Range kLinearGain{1e-2, 1e2};
inline constexpr double kAffineLastRowTolerance = 1e-9;
// Cosine blend of paper/mixed: s (radius of the eye region) and t (width of
// the blend), as `spatial-calib fit --s/--t` accept them.
inline constexpr Range kBlendStartMm{0.0, 1e5};
inline constexpr Range kBlendWidthMm{1e-3, 1e5};
// poly / rbf normalisation: "scale" is the half-width of the fitted box.
inline constexpr Range kScaleMm{1e-3, 1e5};
// poly: integer degree 1..4; coefficients (mm of output per normalised unit^k).
inline constexpr Range kPolyDegree{1.0, 4.0};
inline constexpr double kMaxCoefficientMm = 1e9;
inline constexpr Range kCoefficientMm{-kMaxCoefficientMm, kMaxCoefficientMm};
// rbf: nodes are normalised fitting points (|x| <= 1 when fitted); weights and
// the affine tail's coefficients use kCoefficientMm.
inline constexpr Range kRbfNode{-10.0, 10.0};
// Point pairs one fit takes per set (eye, pen): the RBF candidates solve a dense
// system of one row per point, O(n^3) time and O(n^2) memory (5,000 points:
// seconds and 200 MB; 20,000 ran past a minute at 5 GB). A calibration
// session measures a few hundred.
inline constexpr std::size_t kMaxFitPoints = 5000;
inline constexpr double kMaxRbfNodes = 20000;  // apply() is O(nodes) per reading, 120 Hz per sensor
inline constexpr Range kRbfShape{0.0, 1e3};    // multiquadric c, normalised units
inline constexpr Range kRbfLambda{0.0, 1e6};   // smoothing on the kernel matrix's diagonal
// Every poly/rbf correction (and each part of a mixed one) is also probed at
// its centre and the corners of its fitted box: the outputs must be finite
// and within kLengthMm, and the Jacobian at the centre must have its singular
// values within kLinearGain (the correction is locally invertible).

// --- screen registration B (screen.json) ---
// optical_to_screen is rigid: last row 0 0 0 1, the 3x3 part a rotation
// (|R^T R - I| <= 1e-3 entrywise, det > 0), translation within kLengthMm.
inline constexpr double kRotationTolerance = 1e-3;
// The informational fields, when present: axes unit (length 0.99..1.01),
// measured steps 0 < step <= 1e5 mm, skew within +-90 degrees, residuals
// 0..1e5 mm.
inline constexpr Range kUnitLength{0.99, 1.01};
inline constexpr Range kStepMm{1e-3, 1e5};
inline constexpr Range kSkewDeg{-90.0, 90.0};
inline constexpr Range kResidualMm{0.0, 1e5};

// --- eye model (eyes.json) ---
// ipd_mm: adults are 50..75 mm, children from about 40; 90 leaves room.
inline constexpr Range kIpdMm{40.0, 90.0};
// midpoint_in_head_mm: the eyes' midpoint from the head sensor on the glasses.
inline constexpr Range kEyeMidpointMm{-300.0, 300.0};
// axis_in_head: a unit vector (length 0.9..1.1, normalised when loaded).
inline constexpr Range kAxisLength{0.9, 1.1};

// --- depth correction C (depth.json) ---
// Eye offsets are the viewer's error in the measured eye points (a few mm);
// the projection plane moves by at most 300 mm (the eyes sit 500+ mm away).
inline constexpr Range kEyeOffsetMm{-100.0, 100.0};
inline constexpr Range kScreenOffsetMm{-300.0, 300.0};

// --- fit report (tracker.json "fit", informational) ---
inline constexpr Range kCvErrorMm{0.0, 1e9};

}  // namespace spatial::calib::limits
