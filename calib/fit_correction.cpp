#include "calib/fit_correction.h"

#include <cmath>
#include <functional>
#include <limits>

#include "calib/calibration_limits.h"
#include "calib/mixed_correction.h"
#include "calib/paper_correction.h"
#include "calib/point_set.h"
#include "calib/polynomial_correction.h"
#include "calib/rbf_correction.h"
#include "engine/core/format.h"

namespace spatial::calib {

namespace {

using Fitter =
    std::function<Result<std::unique_ptr<PositionCorrection>>(std::span<const PointPair>, std::span<const PointPair>)>;

std::vector<PointPair> concat(std::span<const PointPair> a, std::span<const PointPair> b) {
  std::vector<PointPair> out(a.begin(), a.end());
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

// k-fold CV: point i of each set is in fold i % k. The score is the mean of
// the two regions' mean held-out errors, so the sparser eye region counts as
// much as the pen region (a correction must be good in both).
struct CvScore {
  double eye = 0.0, pen = 0.0;
  double score() const { return 0.5 * (eye + pen); }
};

Result<CvScore> cross_validate(std::span<const PointPair> eye, std::span<const PointPair> pen, int folds,
                               const Fitter& fit) {
  double sum_e = 0.0, sum_p = 0.0;
  std::size_t n_e = 0, n_p = 0;
  const auto k = static_cast<std::size_t>(folds);
  for (int f = 0; f < folds; ++f) {
    std::vector<PointPair> eye_train, pen_train, eye_test, pen_test;
    for (std::size_t i = 0; i < eye.size(); ++i)
      (static_cast<int>(i % k) == f ? eye_test : eye_train).push_back(eye[i]);
    for (std::size_t i = 0; i < pen.size(); ++i)
      (static_cast<int>(i % k) == f ? pen_test : pen_train).push_back(pen[i]);
    if (eye_test.empty() && pen_test.empty()) continue;
    auto c = fit(eye_train, pen_train);
    if (!c) return c.error();
    for (const PointPair& p : eye_test) sum_e += glm::length((*c)->apply(p.magnetic) - p.optical);
    for (const PointPair& p : pen_test) sum_p += glm::length((*c)->apply(p.magnetic) - p.optical);
    n_e += eye_test.size();
    n_p += pen_test.size();
  }
  const double inf = std::numeric_limits<double>::infinity();
  return CvScore{n_e ? sum_e / static_cast<double>(n_e) : inf, n_p ? sum_p / static_cast<double>(n_p) : inf};
}

struct Candidate {
  std::string label;
  Fitter fit;
};

// One region's own choice (kernel and smoothing, or degree) by k-fold CV
// within that region's points, then fitted on all of them.
using RegionFitter = std::function<Result<std::unique_ptr<PositionCorrection>>(std::span<const PointPair>)>;

Result<std::unique_ptr<PositionCorrection>> fit_region(std::span<const PointPair> pts,
                                                       const std::vector<RegionFitter>& options, int folds) {
  double best = std::numeric_limits<double>::infinity();
  const RegionFitter* chosen = nullptr;
  for (const RegionFitter& f : options) {
    double total = 0.0;
    std::size_t count = 0;
    bool ok = true;
    for (int k = 0; k < folds && ok; ++k) {
      std::vector<PointPair> train, test;
      for (std::size_t i = 0; i < pts.size(); ++i)
        (static_cast<int>(i % static_cast<std::size_t>(folds)) == k ? test : train).push_back(pts[i]);
      auto c = f(train);
      if (!c) {
        ok = false;
        break;
      }
      for (const PointPair& p : test) total += glm::length((*c)->apply(p.magnetic) - p.optical);
      count += test.size();
    }
    if (ok && count && total / static_cast<double>(count) < best)
      best = total / static_cast<double>(count), chosen = &f;
  }
  if (!chosen) return make_error("no candidate could be fitted on " + std::to_string(pts.size()) + " points");
  return (*chosen)(pts);
}

struct RbfShape {
  RbfKernel kernel;
  double c = 0.0;
  std::string label() const {
    return kernel_name(kernel) + (kernel == RbfKernel::Multiquadric ? " c " + format_number(c) : "");
  }
};
std::vector<RbfShape> rbf_shapes() {
  return {{RbfKernel::ThinPlate}, {RbfKernel::Cubic}, {RbfKernel::Multiquadric, 0.3}, {RbfKernel::Multiquadric, 1.0}};
}

std::vector<RegionFitter> rbf_region_options() {
  std::vector<RegionFitter> out;
  for (const RbfShape& shape : rbf_shapes())
    for (double lambda : {0.0, 1e-3, 1e-2, 1e-1, 1.0})
      out.push_back([shape, lambda](std::span<const PointPair> pts) -> Result<std::unique_ptr<PositionCorrection>> {
        auto c = fit_rbf(pts, shape.kernel, lambda, shape.c);
        if (!c) return c.error();
        return std::unique_ptr<PositionCorrection>(new RbfCorrection(*c));
      });
  return out;
}

std::vector<RegionFitter> poly_region_options() {
  std::vector<RegionFitter> out;
  for (int d = 1; d <= 4; ++d)
    out.push_back([d](std::span<const PointPair> pts) -> Result<std::unique_ptr<PositionCorrection>> {
      auto c = fit_polynomial(pts, d);
      if (!c) return c.error();
      return std::unique_ptr<PositionCorrection>(new PolynomialCorrection(*c));
    });
  return out;
}

Fitter mixed_fitter(std::vector<RegionFitter> options, const FitOptions& o) {
  return [options = std::move(options), o](auto eye, auto pen) -> Result<std::unique_ptr<PositionCorrection>> {
    const int inner = std::min(o.folds, 5);
    auto e = fit_region(eye, options, inner);
    if (!e) return make_error("eye region: " + e.error().message);
    auto p = fit_region(pen, options, inner);
    if (!p) return make_error("pen region: " + p.error().message);
    // Blend in the gap between the two data sets, so neither flexible fit is
    // used far outside its points (an affine matrix extrapolates gently, an
    // RBF or a polynomial does not). Without a gap, the paper's shell.
    double eye_max = 0.0, pen_min = std::numeric_limits<double>::infinity();
    for (const PointPair& q : eye) eye_max = std::max(eye_max, glm::length(q.magnetic));
    for (const PointPair& q : pen) pen_min = std::min(pen_min, glm::length(q.magnetic));
    const bool gap = pen_min > eye_max + 1.0;
    const double s = gap ? eye_max : o.s, t = gap ? pen_min - eye_max : o.t;
    return std::unique_ptr<PositionCorrection>(new MixedCorrection(std::move(*e), std::move(*p), s, t));
  };
}

std::vector<Candidate> candidates_for(Method m, const FitOptions& o) {
  std::vector<Candidate> out;
  if (m == Method::Paper || m == Method::Best)
    out.push_back({"paper", [o](auto eye, auto pen) -> Result<std::unique_ptr<PositionCorrection>> {
                     auto c = fit_paper(eye, pen, o.s, o.t);
                     if (!c) return c.error();
                     return std::unique_ptr<PositionCorrection>(new PaperCorrection(*c));
                   }});
  if (m == Method::Polynomial || m == Method::Best)
    for (int d = 2; d <= 4; ++d)
      out.push_back(
          {"poly degree " + std::to_string(d), [d](auto eye, auto pen) -> Result<std::unique_ptr<PositionCorrection>> {
             auto c = fit_polynomial(concat(eye, pen), d);
             if (!c) return c.error();
             return std::unique_ptr<PositionCorrection>(new PolynomialCorrection(*c));
           }});
  if (m == Method::Rbf || m == Method::Best)
    for (const RbfShape& shape : rbf_shapes())
      for (double lambda : {0.0, 1e-4, 1e-3, 1e-2, 1e-1, 1.0})
        out.push_back({"rbf " + shape.label() + " lambda " + format_number(lambda),
                       [shape, lambda](auto eye, auto pen) -> Result<std::unique_ptr<PositionCorrection>> {
                         auto c = fit_rbf(concat(eye, pen), shape.kernel, lambda, shape.c);
                         if (!c) return c.error();
                         return std::unique_ptr<PositionCorrection>(new RbfCorrection(*c));
                       }});
  // Per-region fits mixed like the paper's matrices (regional smoothing chosen by inner CV).
  if (m == Method::Polynomial || m == Method::Best)
    out.push_back({"mixed poly (per-region degree)", mixed_fitter(poly_region_options(), o)});
  if (m == Method::Rbf || m == Method::Best)
    out.push_back({"mixed rbf (per-region kernel and lambda)", mixed_fitter(rbf_region_options(), o)});
  return out;
}

}  // namespace

Result<Method> parse_method(const std::string& name) {
  if (name == "paper") return Method::Paper;
  if (name == "poly") return Method::Polynomial;
  if (name == "rbf") return Method::Rbf;
  if (name == "best") return Method::Best;
  return make_error("unknown method '" + name + "' (paper, poly, rbf or best)");
}

std::string method_name(Method m) {
  switch (m) {
    case Method::Paper:
      return "paper";
    case Method::Polynomial:
      return "poly";
    case Method::Rbf:
      return "rbf";
    case Method::Best:
      return "best";
  }
  return "?";
}

Result<FitReport> fit_correction(std::span<const PointPair> eye, std::span<const PointPair> pen, Method method,
                                 const FitOptions& options) {
  for (const auto& [set, name] : {std::pair{eye, "eye"}, std::pair{pen, "pen"}})
    if (set.size() > limits::kMaxFitPoints)
      return make_error(std::string("a fit takes at most ") + std::to_string(limits::kMaxFitPoints) + " " + name +
                        " points, got " + std::to_string(set.size()) + " (subsample the measurements)");
  if (Status s = check_point_pairs(eye, 4, "eye points"); !s) return s.error();
  if (Status s = check_point_pairs(pen, 4, "pen points"); !s) return s.error();
  if (options.folds < 2) return make_error("cross-validation needs at least 2 folds");
  FitReport report;
  double best = std::numeric_limits<double>::infinity();
  const Candidate* chosen = nullptr;
  std::string last_error;
  const std::vector<Candidate> candidates = candidates_for(method, options);
  for (const Candidate& c : candidates) {
    // A single paper candidate needs no cross-validation to be chosen, but its
    // score is still reported for comparison.
    auto score = cross_validate(eye, pen, options.folds, c.fit);
    if (!score) {
      last_error = c.label + ": " + score.error().message;
      continue;
    }
    // A candidate whose held-out predictions are not finite numbers (a fit
    // that blew up) is refused like one that could not be fitted.
    if (!std::isfinite(score->score())) {
      last_error = c.label + ": its cross-validated error is not finite";
      continue;
    }
    report.candidates.push_back({c.label, score->score(), score->eye, score->pen});
    if (score->score() < best) best = score->score(), chosen = &c;
  }
  if (!chosen) return make_error("no correction could be fitted: " + last_error);
  auto fitted = chosen->fit(eye, pen);
  if (!fitted) return fitted.error();
  report.correction = std::move(*fitted);
  report.chosen = chosen->label;
  return report;
}

ErrorStats error_stats(const PositionCorrection& c, std::span<const PointPair> pairs) {
  ErrorStats s;
  s.n = pairs.size();
  double sq = 0.0;
  for (const PointPair& p : pairs) {
    const double e = glm::length(c.apply(p.magnetic) - p.optical);
    s.mean += e;
    sq += e * e;
    s.max = std::max(s.max, e);
  }
  if (s.n) {
    s.mean /= static_cast<double>(s.n);
    s.rms = std::sqrt(sq / static_cast<double>(s.n));
  }
  return s;
}

}  // namespace spatial::calib

namespace spatial::calib {

Result<std::vector<TableRow>> error_table(std::span<const PointPair> eye, std::span<const PointPair> pen,
                                          std::span<const LabeledPair> test, const FitOptions& options) {
  std::vector<PointPair> te, tp, ta;
  for (const LabeledPair& p : test) {
    (p.region == Region::Eye ? te : tp).push_back(p.pair);
    ta.push_back(p.pair);
  }
  if (te.empty() || tp.empty()) return make_error("the test set needs points of both regions (eye and pen)");
  std::vector<TableRow> rows;
  auto add = [&](const std::string& label, const PositionCorrection& c) {
    rows.push_back({label, error_stats(c, te).mean, error_stats(c, tp).mean, error_stats(c, ta).mean});
  };
  auto paper = fit_paper(eye, pen, options.s, options.t);
  if (!paper) return paper.error();
  add("A1 only", AffineCorrection(paper->a1()));
  add("A2 only", AffineCorrection(paper->a2()));
  add("mixed A (paper)", *paper);
  for (Method m : {Method::Polynomial, Method::Rbf, Method::Best}) {
    auto fit = fit_correction(eye, pen, m, options);
    if (!fit) return fit.error();
    add((m == Method::Best ? "best: " : "") + fit->chosen, *fit->correction);
  }
  return rows;
}

}  // namespace spatial::calib
