#pragma once
// Fitting a correction by method, with k-fold cross-validation to choose the
// polynomial degree, the RBF kernel and smoothing, and (for `best`) the method.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "calib/correction.h"

namespace spatial::calib {

enum class Method { Paper, Polynomial, Rbf, Best };
Result<Method> parse_method(const std::string& name);
std::string method_name(Method m);

struct FitOptions {
  double s = 250.0, t = 100.0;  // paper method
  int folds = 10;
};

struct CandidateScore {
  std::string label;     // "paper", "poly degree 3", "rbf cubic lambda 0.0001", ...
  double cv_mean = 0.0;  // the score: mean of the two regions' mean held-out errors, mm
  double cv_eye = 0.0, cv_pen = 0.0;
};

struct FitReport {
  std::unique_ptr<PositionCorrection> correction;
  std::string chosen;                      // the candidate's label
  std::vector<CandidateScore> candidates;  // every candidate tried, in order
};

// Fits on the eye and pen sets (the paper method fits A1 on eye and A2 on pen;
// the others fit one map on both). Cross-validation folds are taken within
// each set, so every fold holds points of both regions.
Result<FitReport> fit_correction(std::span<const PointPair> eye, std::span<const PointPair> pen, Method method,
                                 const FitOptions& options = {});

// Mean, rms and max of |correction(m) - o| over a set.
struct ErrorStats {
  std::size_t n = 0;
  double mean = 0.0, rms = 0.0, max = 0.0;
};
ErrorStats error_stats(const PositionCorrection& correction, std::span<const PointPair> pairs);

}  // namespace spatial::calib

namespace spatial::calib {

// The paper's Table 1 layout: mean held-out errors near the eye, near the
// pen and over all test points, for A1 only, A2 only, the mixed A, the best
// polynomial, the best RBF, and the cross-validated best.
struct TableRow {
  std::string label;
  double eye = 0.0, pen = 0.0, all = 0.0;
};
Result<std::vector<TableRow>> error_table(std::span<const PointPair> eye, std::span<const PointPair> pen,
                                          std::span<const LabeledPair> test, const FitOptions& options = {});

}  // namespace spatial::calib
