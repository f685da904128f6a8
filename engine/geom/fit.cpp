#include "engine/geom/fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "engine/core/assert.h"

namespace spatial::geom {

namespace {

std::size_t sz(int i) { return static_cast<std::size_t>(i); }
bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The fitting systems are banded: a B-spline row has its p + 1 basis
// functions on consecutive columns (The NURBS Book A9.1), the smoothing
// penalty couples neighbours. They are solved as band matrices, O(n p^2) time
// and O(n p) memory instead of the O(n^3) and O(n^2) of a dense solve: 5,000
// clicked points interpolate in milliseconds, not minutes (docs/PERFORMANCE.md).
class BandedSystem {
 public:
  // n x n, entries only at column - row in [-lower, upper].
  BandedSystem(int n, int lower, int upper)
      : n_(n),
        lower_(lower),
        upper_(upper),
        width_(2 * lower + upper + 1),
        a_(sz(n * width_), 0.0),
        b_(sz(n), Vec3(0.0)) {}
  int size() const { return n_; }
  void add(int i, int j, double v) { at(i, j) += v; }
  Vec3& rhs(int i) { return b_[sz(i)]; }

  // Gaussian elimination with partial pivoting (LAPACK's dgbsv, applied to
  // the right-hand sides as it goes): a row swap within `lower` rows widens
  // the upper band by `lower`, which the storage leaves room for. Empty when
  // a pivot is zero or negligible against the matrix's largest entry.
  std::optional<std::vector<Vec3>> solve() {
    double largest = 0.0;
    for (double v : a_) largest = std::max(largest, std::abs(v));
    const double tiny = 1e-13 * largest;
    for (int k = 0; k < n_; ++k) {
      const int last_row = std::min(n_ - 1, k + lower_), last_col = std::min(n_ - 1, k + upper_ + lower_);
      int pivot = k;
      for (int i = k + 1; i <= last_row; ++i)
        if (std::abs(at(i, k)) > std::abs(at(pivot, k))) pivot = i;
      if (!(std::abs(at(pivot, k)) > tiny)) return std::nullopt;
      if (pivot != k) {
        for (int j = k; j <= last_col; ++j) std::swap(at(k, j), at(pivot, j));
        std::swap(b_[sz(k)], b_[sz(pivot)]);
      }
      const double inv = 1.0 / at(k, k);
      for (int i = k + 1; i <= last_row; ++i) {
        const double f = at(i, k) * inv;
        if (f == 0.0) continue;
        at(i, k) = 0.0;
        for (int j = k + 1; j <= last_col; ++j) at(i, j) -= f * at(k, j);
        b_[sz(i)] -= f * b_[sz(k)];
      }
    }
    std::vector<Vec3> x(sz(n_));
    for (int k = n_ - 1; k >= 0; --k) {
      Vec3 sum = b_[sz(k)];
      for (int j = k + 1; j <= std::min(n_ - 1, k + upper_ + lower_); ++j) sum -= at(k, j) * x[sz(j)];
      x[sz(k)] = sum / at(k, k);
      if (!finite(x[sz(k)])) return std::nullopt;
    }
    return x;
  }

 private:
  double& at(int i, int j) { return a_[sz(i * width_ + (j - i + lower_))]; }
  int n_, lower_, upper_, width_;
  std::vector<double> a_;
  std::vector<Vec3> b_;
};

double extent(std::span<const Vec3> pts) {
  Box3 b;
  for (const Vec3& p : pts) b.add(p);
  return b.diagonal();
}

Status check_points(std::span<const Vec3> points, const char* what) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!finite(points[i])) return make_error(std::string(what) + " " + std::to_string(i) + " is not finite");
  return {};
}

}  // namespace

std::vector<double> parameterize(std::span<const Vec3> points, Parameterization method) {
  const std::size_t n = points.size();
  std::vector<double> t(n, 0.0);
  if (n < 2) return t;
  for (std::size_t i = 1; i < n; ++i) {
    const double d = glm::length(points[i] - points[i - 1]);
    const double step = method == Parameterization::Uniform       ? 1.0
                        : method == Parameterization::Centripetal ? std::sqrt(d)
                                                                  : d;
    t[i] = t[i - 1] + step;
  }
  const double total = t.back();
  for (std::size_t i = 1; i + 1 < n; ++i) t[i] /= total;
  t.back() = 1.0;
  return t;
}

Result<NurbsCurve> interpolate(std::span<const Vec3> points, const InterpolationOptions& options) {
  if (points.size() < 2)
    return make_error("interpolate: needs at least 2 points, got " + std::to_string(points.size()));
  if (options.degree < 1 || options.degree > kInterpolationMaxDegree)
    return make_error("interpolate: degree must be in [1, " + std::to_string(kInterpolationMaxDegree) + "], got " +
                      std::to_string(options.degree));
  if (Status s = check_points(points, "interpolate: point"); !s) return s.error();
  const double scale = extent(points);
  for (std::size_t i = 1; i < points.size(); ++i)
    if (glm::length(points[i] - points[i - 1]) <= 1e-12 * scale)
      return make_error("interpolate: points " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide");
  for (const auto* tangent : {&options.start_tangent, &options.end_tangent})
    if (*tangent && (!finite(**tangent) || glm::length(**tangent) == 0.0))
      return make_error("interpolate: an end tangent is zero or not finite");

  const int n_points = static_cast<int>(points.size());
  const bool has_start = options.start_tangent.has_value(), has_end = options.end_tangent.has_value();
  const int count = n_points + int(has_start) + int(has_end);
  const int p = std::min(options.degree, count - 1);
  const std::vector<double> t = parameterize(points, options.parameterization);
  // Pad the parameters with a copy of each constrained end, so averaging
  // gives one more knot per end tangent (a Schoenberg-Whitney-safe choice).
  std::vector<double> padded;
  if (has_start) padded.push_back(t.front());
  padded.insert(padded.end(), t.begin(), t.end());
  if (has_end) padded.push_back(t.back());
  NurbsCurve c;
  c.degree = p;
  c.knots = averaging_knots(padded, p);

  double chord = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) chord += glm::length(points[i] - points[i - 1]);

  struct Entry {
    int row, col;
    double value;
  };
  std::vector<Entry> entries;
  entries.reserve(sz(count * (p + 1)));
  std::vector<Vec3> rhs_rows;
  rhs_rows.reserve(sz(count));
  std::array<double, 2 * (kInterpolationMaxDegree + 1)> nd{};
  int row = 0;
  auto add_row = [&](double u, int order, const Vec3& rhs) {
    const int span = find_span(c.knots, p, u);
    basis_derivatives(c.knots, p, span, u, order, std::span<double>(nd.data(), sz((order + 1) * (p + 1))));
    for (int j = 0; j <= p; ++j)
      if (const double v = nd[sz(order * (p + 1) + j)]; v != 0.0) entries.push_back({row, span - p + j, v});
    rhs_rows.push_back(rhs);
    ++row;
  };
  add_row(t.front(), 0, points.front());
  if (has_start) add_row(t.front(), 1, glm::normalize(*options.start_tangent) * chord);
  for (int k = 1; k + 1 < n_points; ++k) add_row(t[sz(k)], 0, points[sz(k)]);
  if (has_end) add_row(t.back(), 1, glm::normalize(*options.end_tangent) * chord);
  add_row(t.back(), 0, points.back());

  int lower = 0, upper = 0;
  for (const Entry& e : entries) lower = std::max(lower, e.row - e.col), upper = std::max(upper, e.col - e.row);
  BandedSystem system(count, lower, upper);
  for (const Entry& e : entries) system.add(e.row, e.col, e.value);
  for (int i = 0; i < count; ++i) system.rhs(i) = rhs_rows[sz(i)];
  auto x = system.solve();
  if (!x) return make_error("interpolate: the interpolation system is singular");
  c.points = std::move(*x);
  return c;
}

namespace {

struct LsqFit {
  NurbsCurve curve;
  double max_error = 0.0;
};

// Penalised least squares with fixed end points for `count` control points.
LsqFit fit_fixed_ends(std::span<const Vec3> q, std::span<const double> t, int p, int count, double smoothing) {
  const int M = static_cast<int>(q.size());
  NurbsCurve c;
  c.degree = p;
  if (count >= M) {
    count = M;
    c.knots = averaging_knots(t, p);
  } else {
    c.knots.assign(sz(count + p + 1), 0.0);
    for (int i = 0; i <= p; ++i) c.knots[sz(count + i)] = 1.0;
    const double d = static_cast<double>(M) / (count - p);
    for (int j = 1; j < count - p; ++j) {
      const int i = static_cast<int>(j * d);
      const double alpha = j * d - i;
      c.knots[sz(p + j)] = (1.0 - alpha) * t[sz(i - 1)] + alpha * t[sz(i)];
    }
  }
  const int unknowns = count - 2;
  c.points.assign(sz(count), q.front());
  c.points.back() = q.back();
  if (unknowns > 0) {
    BandedSystem N(unknowns, std::max(p, 2), std::max(p, 2));  // B^T B has p off-diagonals, the penalty 2
    std::array<double, 16> basis{};
    for (int k = 1; k + 1 < M; ++k) {
      const int span = find_span(c.knots, p, t[sz(k)]);
      basis_functions(c.knots, p, span, t[sz(k)], basis);
      Vec3 rhs = q[sz(k)];
      for (int a = 0; a <= p; ++a) {
        const int i = span - p + a;
        if (i == 0) rhs -= basis[sz(a)] * q.front();
        if (i == count - 1) rhs -= basis[sz(a)] * q.back();
      }
      for (int a = 0; a <= p; ++a) {
        const int i = span - p + a - 1;
        if (i < 0 || i >= unknowns) continue;
        N.rhs(i) += basis[sz(a)] * rhs;
        for (int b2 = 0; b2 <= p; ++b2) {
          const int j = span - p + b2 - 1;
          if (j >= 0 && j < unknowns) N.add(i, j, basis[sz(a)] * basis[sz(b2)]);
        }
      }
    }
    // Second differences P[i-1] - 2 P[i] + P[i+1] over the whole polygon.
    const double lambda = std::max(smoothing, 1e-12) * std::max(1.0, static_cast<double>(M) / count);
    for (int c0 = 1; c0 + 1 < count; ++c0) {
      const std::array<int, 3> idx = {c0 - 1, c0, c0 + 1};
      const std::array<double, 3> w = {1.0, -2.0, 1.0};
      Vec3 known(0.0);
      for (int a = 0; a < 3; ++a) {
        if (idx[sz(a)] == 0) known += w[sz(a)] * q.front();
        if (idx[sz(a)] == count - 1) known += w[sz(a)] * q.back();
      }
      for (int a = 0; a < 3; ++a) {
        const int i = idx[sz(a)] - 1;
        if (i < 0 || i >= unknowns) continue;
        N.rhs(i) -= lambda * w[sz(a)] * known;
        for (int b2 = 0; b2 < 3; ++b2) {
          const int j = idx[sz(b2)] - 1;
          if (j >= 0 && j < unknowns) N.add(i, j, lambda * w[sz(a)] * w[sz(b2)]);
        }
      }
    }
    // Positive definite (the penalty sees to it); should a pivot still
    // vanish, the end points stay where they are and the fit reports its error.
    if (auto x = N.solve())
      for (int i = 0; i < unknowns; ++i) c.points[sz(i + 1)] = (*x)[sz(i)];
  }
  LsqFit fit{std::move(c), 0.0};
  for (int k = 0; k < M; ++k)
    fit.max_error = std::max(fit.max_error, glm::length(evaluate(fit.curve, t[sz(k)]) - q[sz(k)]));
  return fit;
}

}  // namespace

Result<Approximation> approximate(std::span<const Vec3> samples, const ApproximationOptions& options) {
  if (options.degree < 1 || options.degree > kInterpolationMaxDegree)
    return make_error("approximate: degree must be in [1, " + std::to_string(kInterpolationMaxDegree) + "], got " +
                      std::to_string(options.degree));
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    return make_error("approximate: tolerance must be positive and finite, got " + std::to_string(options.tolerance));
  if (Status s = check_points(samples, "approximate: sample"); !s) return s.error();
  const double scale = extent(samples);
  std::vector<Vec3> q;
  q.reserve(samples.size());
  for (const Vec3& s : samples)
    if (q.empty() || glm::length(s - q.back()) > 1e-9 * scale) q.push_back(s);
  if (q.size() < 2) return make_error("approximate: needs at least 2 distinct samples");
  const int M = static_cast<int>(q.size());
  const int p = std::min(options.degree, M - 1);
  const std::vector<double> t = parameterize(q, options.parameterization);
  const int max_count = options.max_control_points > 0 ? std::clamp(options.max_control_points, p + 1, M) : M;

  std::optional<LsqFit> best;
  auto try_count = [&](int count) {
    LsqFit f = fit_fixed_ends(q, t, p, count, options.smoothing);
    const bool ok = f.max_error <= options.tolerance;
    if (!best || (ok && (best->max_error > options.tolerance || f.curve.count() < best->curve.count())) ||
        (!ok && best->max_error > options.tolerance && f.max_error < best->max_error))
      best = std::move(f);
    return ok;
  };
  int lo = p + 1;  // candidate counts in (fail, ok]
  if (!try_count(lo)) {
    int fail = lo, ok = -1;
    for (int count = lo; count < max_count;) {
      count = std::min(max_count, count * 2);
      if (try_count(count)) {
        ok = count;
        break;
      }
      fail = count;
    }
    if (ok > 0)
      while (ok - fail > 1) {
        const int mid = (ok + fail) / 2;
        (try_count(mid) ? ok : fail) = mid;
      }
  }
  Approximation out;
  out.curve = std::move(best->curve);
  out.max_error = best->max_error;
  out.params = t;
  out.samples_used = M;
  return out;
}

StrokeFitter::StrokeFitter(StrokeFitterOptions options) : options_(options) {
  SPATIAL_ASSERT(options_.degree >= 1 && options_.degree <= 15, "StrokeFitter: degree out of range");
  // A window of at least 2 spans keeps frozen control points exact (see refit).
  SPATIAL_ASSERT(options_.knot_spacing > 0.0 && options_.window_spans >= 2, "StrokeFitter: bad options");
}

void StrokeFitter::reset() {
  samples_.clear();
  arc_.clear();
  curve_ = {};
  frozen_ = 0;
  last_samples_ = last_unknowns_ = 0;
  last_error_ = 0.0;
}

bool StrokeFitter::add_sample(const Vec3& position) {
  if (!finite(position)) return false;
  if (!samples_.empty()) {
    const double d = glm::length(position - samples_.back());
    if (d <= options_.min_sample_spacing || d == 0.0) return false;
    arc_.push_back(arc_.back() + d);
  } else {
    arc_.push_back(0.0);
  }
  samples_.push_back(position);
  if (samples_.size() >= 2) refit();
  return true;
}

void StrokeFitter::refit() {
  const int p = options_.degree;
  const double h = options_.knot_spacing;
  const double S = arc_.back();
  const int spans = std::max(1, static_cast<int>(std::ceil(S / h - 1e-9)));
  const int count = spans + p;
  // Knots: clamped at 0 and S, interior every h. Interior knots never move,
  // so control points whose support ends before the last span keep their
  // basis functions when S grows: that is what makes freezing exact.
  curve_.degree = p;
  curve_.knots.assign(sz(p + 1), 0.0);
  for (int k = 1; k < spans; ++k) curve_.knots.push_back(k * h);
  curve_.knots.insert(curve_.knots.end(), sz(p + 1), S);
  curve_.points.resize(sz(count), samples_.back());
  curve_.points.front() = samples_.front();
  curve_.points.back() = samples_.back();

  const int first_active = std::max({1, count - 1 - (options_.window_spans + p), frozen_});
  frozen_ = first_active;
  const int last_active = count - 2;
  const int unknowns = last_active - first_active + 1;
  last_unknowns_ = std::max(0, unknowns);
  if (unknowns <= 0) {
    last_samples_ = 0;
    last_error_ = 0.0;
    return;
  }
  // Samples influenced by an active control point: s >= U[first_active].
  const double s0 = curve_.knots[sz(first_active)];
  const auto begin = static_cast<int>(std::lower_bound(arc_.begin(), arc_.end(), s0) - arc_.begin());
  const int total = static_cast<int>(samples_.size());
  last_samples_ = total - begin;

  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(unknowns, unknowns);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(unknowns, 3);
  std::array<double, 16> basis{};
  auto add = [&](int i, int j, double v) {
    if (i >= 0 && i < unknowns && j >= 0 && j < unknowns) N(i, j) += v;
  };
  for (int k = begin; k < total; ++k) {
    const double s = arc_[sz(k)];
    const int span = find_span(curve_.knots, p, s);
    basis_functions(curve_.knots, p, span, s, basis);
    Vec3 rhs = samples_[sz(k)];
    for (int a = 0; a <= p; ++a) {
      const int i = span - p + a;
      if (i < first_active || i > last_active) rhs -= basis[sz(a)] * curve_.points[sz(i)];
    }
    for (int a = 0; a <= p; ++a) {
      const int i = span - p + a - first_active;
      if (i < 0 || i >= unknowns) continue;
      R(i, 0) += basis[sz(a)] * rhs.x, R(i, 1) += basis[sz(a)] * rhs.y, R(i, 2) += basis[sz(a)] * rhs.z;
      for (int b = 0; b <= p; ++b) add(i, span - p + b - first_active, basis[sz(a)] * basis[sz(b)]);
    }
  }
  const double lambda =
      std::max(options_.smoothing, 1e-9) * std::max(1.0, static_cast<double>(last_samples_) / (unknowns + 2));
  for (int c0 = std::max(1, first_active - 1); c0 <= last_active + 1 && c0 + 1 < count; ++c0) {
    const std::array<int, 3> idx = {c0 - 1, c0, c0 + 1};
    const std::array<double, 3> w = {1.0, -2.0, 1.0};
    Vec3 known(0.0);
    for (int a = 0; a < 3; ++a)
      if (idx[sz(a)] < first_active || idx[sz(a)] > last_active) known += w[sz(a)] * curve_.points[sz(idx[sz(a)])];
    for (int a = 0; a < 3; ++a) {
      const int i = idx[sz(a)] - first_active;
      if (i < 0 || i >= unknowns) continue;
      R(i, 0) -= lambda * w[sz(a)] * known.x, R(i, 1) -= lambda * w[sz(a)] * known.y,
          R(i, 2) -= lambda * w[sz(a)] * known.z;
      for (int b = 0; b < 3; ++b) add(i, idx[sz(b)] - first_active, lambda * w[sz(a)] * w[sz(b)]);
    }
  }
  const Eigen::MatrixXd x = N.ldlt().solve(R);
  for (int i = 0; i < unknowns; ++i) curve_.points[sz(first_active + i)] = Vec3(x(i, 0), x(i, 1), x(i, 2));
  last_error_ = 0.0;
  for (int k = begin; k < total; ++k)
    last_error_ = std::max(last_error_, glm::length(evaluate(curve_, arc_[sz(k)]) - samples_[sz(k)]));
}

}  // namespace spatial::geom
