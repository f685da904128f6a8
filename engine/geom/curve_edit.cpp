#include "engine/geom/curve_edit.h"

#include <algorithm>
#include <cmath>

#include "engine/core/assert.h"
#include "engine/core/format.h"

namespace spatial::geom {

namespace {

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

int multiplicity(std::span<const double> knots, double u) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), u));
}

// Knot insertion into a copy that may sit anywhere in [U[0], U[m]] (used
// internally by split and clamp_ends, where u can be a domain end).
HomogeneousCurve insert_raw(const HomogeneousCurve& c, double u, int r) {
  const int p = c.degree;
  const std::span<const double> U = c.knots;
  const int n = static_cast<int>(c.points.size()) - 1;
  const int m = n + p + 1;
  // k: the last index with U[k] <= u, so the s copies of u already present
  // end at k (this also holds at an unclamped domain end, u == U[n+1]).
  int k = static_cast<int>(std::upper_bound(U.begin(), U.end(), u) - U.begin()) - 1;
  k = std::clamp(k, p, m - 1);
  const int s = multiplicity(U, u);
  r = std::min(r, p - s);
  if (r <= 0) return c;
  HomogeneousCurve q;
  q.degree = p;
  q.knots.resize(sz(m + r + 1));
  q.points.resize(sz(n + r + 1));
  for (int i = 0; i <= k; ++i) q.knots[sz(i)] = U[sz(i)];
  for (int i = 1; i <= r; ++i) q.knots[sz(k + i)] = u;
  for (int i = k + 1; i <= m; ++i) q.knots[sz(i + r)] = U[sz(i)];
  for (int i = 0; i <= k - p; ++i) q.points[sz(i)] = c.points[sz(i)];
  for (int i = k - s; i <= n; ++i) q.points[sz(i + r)] = c.points[sz(i)];
  std::vector<Vec4> rw(sz(p - s + 1));
  for (int i = 0; i <= p - s; ++i) rw[sz(i)] = c.points[sz(k - p + i)];
  int L = k - p;
  for (int j = 1; j <= r; ++j) {
    L = k - p + j;
    for (int i = 0; i <= p - j - s; ++i) {
      const double alpha = (u - U[sz(L + i)]) / (U[sz(i + k + 1)] - U[sz(L + i)]);
      rw[sz(i)] = alpha * rw[sz(i + 1)] + (1.0 - alpha) * rw[sz(i)];
    }
    q.points[sz(L)] = rw[0];
    q.points[sz(k + r - j - s)] = rw[sz(p - j - s)];
  }
  for (int i = L + 1; i < k - s; ++i) q.points[sz(i)] = rw[sz(i - L)];
  return q;
}

// Splits at u (U[0] <= u <= U[m]) after raising its multiplicity to p. Either
// side may be empty (zero control points) when u is at that end.
std::pair<HomogeneousCurve, HomogeneousCurve> split_raw(const HomogeneousCurve& c, double u) {
  const int p = c.degree;
  HomogeneousCurve q = insert_raw(c, u, p);
  const int f = static_cast<int>(std::lower_bound(q.knots.begin(), q.knots.end(), u) - q.knots.begin());
  const int total = static_cast<int>(q.points.size());
  HomogeneousCurve left, right;
  left.degree = right.degree = p;
  const int nl = std::clamp(f, 0, total);
  left.points.assign(q.points.begin(), q.points.begin() + nl);
  left.knots.assign(q.knots.begin(), q.knots.begin() + f);
  left.knots.insert(left.knots.end(), sz(p + 1), u);
  const int first_right = std::max(f - 1, 0);
  right.points.assign(q.points.begin() + first_right, q.points.end());
  right.knots.assign(sz(p + 1), u);
  const int after = f + p;  // first knot past the p copies of u
  for (int i = after; i < static_cast<int>(q.knots.size()); ++i)
    if (q.knots[sz(i)] != u) right.knots.push_back(q.knots[sz(i)]);
  return {std::move(left), std::move(right)};
}

template <class Op>
NurbsSurface along(const NurbsSurface& s, Direction dir, Op&& op) {
  const bool u_dir = dir == Direction::U;
  const int lines = u_dir ? s.count_v : s.count_u;
  const int len = u_dir ? s.count_u : s.count_v;
  const std::vector<Vec4> pw = homogeneous_points(s);
  std::vector<HomogeneousCurve> out;
  out.reserve(sz(lines));
  for (int line = 0; line < lines; ++line) {
    HomogeneousCurve c;
    c.degree = u_dir ? s.degree_u : s.degree_v;
    c.knots = u_dir ? s.knots_u : s.knots_v;
    c.points.resize(sz(len));
    for (int k = 0; k < len; ++k) c.points[sz(k)] = u_dir ? pw[s.index(k, line)] : pw[s.index(line, k)];
    out.push_back(op(c));
  }
  NurbsSurface r = s;
  const int new_len = static_cast<int>(out.front().points.size());
  if (u_dir) {
    r.degree_u = out.front().degree;
    r.knots_u = out.front().knots;
    r.count_u = new_len;
  } else {
    r.degree_v = out.front().degree;
    r.knots_v = out.front().knots;
    r.count_v = new_len;
  }
  std::vector<Vec4> npw(sz(r.count_u * r.count_v));
  for (int line = 0; line < lines; ++line)
    for (int k = 0; k < new_len; ++k)
      (u_dir ? npw[r.index(k, line)] : npw[r.index(line, k)]) = out[sz(line)].points[sz(k)];
  set_homogeneous_points(r, npw);
  return r;
}

}  // namespace

HomogeneousCurve to_homogeneous_curve(const NurbsCurve& c) { return {c.degree, c.knots, homogeneous_points(c)}; }

NurbsCurve to_nurbs_curve(HomogeneousCurve c) { return curve_from_homogeneous(c.degree, std::move(c.knots), c.points); }

bool is_clamped(std::span<const double> knots, int degree) {
  const std::size_t p = sz(degree);
  for (std::size_t i = 1; i <= p; ++i)
    if (knots[i] != knots[0] || knots[knots.size() - 1 - i] != knots.back()) return false;
  return true;
}

HomogeneousCurve insert_knot(const HomogeneousCurve& c, double u, int times) {
  const Domain d = knot_domain(c.knots, c.degree);
  SPATIAL_ASSERT(u >= d.lo && u <= d.hi, "insert_knot: parameter outside the domain");
  return insert_raw(c, u, times);
}

HomogeneousCurve refine_knots(const HomogeneousCurve& c, std::span<const double> X) {
  if (X.empty()) return c;
  SPATIAL_ASSERT(std::is_sorted(X.begin(), X.end()), "refine_knots: knots to insert must be sorted");
  const int p = c.degree;
  const std::span<const double> U = c.knots;
  const int n = static_cast<int>(c.points.size()) - 1;
  const int m = n + p + 1;
  const int r = static_cast<int>(X.size()) - 1;
  const Domain d = knot_domain(U, p);
  SPATIAL_ASSERT(X.front() >= d.lo && X.back() <= d.hi, "refine_knots: knot outside the domain");
  const int a = find_span(U, p, X.front());
  const int b = find_span(U, p, X.back()) + 1;
  HomogeneousCurve q;
  q.degree = p;
  q.points.resize(sz(n + r + 2));
  q.knots.resize(sz(m + r + 2));
  for (int j = 0; j <= a - p; ++j) q.points[sz(j)] = c.points[sz(j)];
  for (int j = b - 1; j <= n; ++j) q.points[sz(j + r + 1)] = c.points[sz(j)];
  for (int j = 0; j <= a; ++j) q.knots[sz(j)] = U[sz(j)];
  for (int j = b + p; j <= m; ++j) q.knots[sz(j + r + 1)] = U[sz(j)];
  int i = b + p - 1, k = b + p + r;
  for (int j = r; j >= 0; --j) {
    while (X[sz(j)] <= U[sz(i)] && i > a) {
      q.points[sz(k - p - 1)] = c.points[sz(i - p - 1)];
      q.knots[sz(k)] = U[sz(i)];
      --k;
      --i;
    }
    q.points[sz(k - p - 1)] = q.points[sz(k - p)];
    for (int l = 1; l <= p; ++l) {
      const int ind = k - p + l;
      double alpha = q.knots[sz(k + l)] - X[sz(j)];
      if (alpha == 0.0) {
        q.points[sz(ind - 1)] = q.points[sz(ind)];
      } else {
        alpha /= q.knots[sz(k + l)] - U[sz(i - p + l)];
        q.points[sz(ind - 1)] = alpha * q.points[sz(ind - 1)] + (1.0 - alpha) * q.points[sz(ind)];
      }
    }
    q.knots[sz(k)] = X[sz(j)];
    --k;
  }
  return q;
}

HomogeneousCurve clamp_ends(const HomogeneousCurve& c) {
  if (is_clamped(c.knots, c.degree)) return c;
  const Domain d = knot_domain(c.knots, c.degree);
  HomogeneousCurve r = split_raw(c, d.lo).second;
  return split_raw(r, d.hi).first;
}

// Degree elevation by collocation. The elevated curve is the same
// (homogeneous, polynomial) spline written on the knot vector with every
// multiplicity raised by t, so interpolating the original at the Greville
// abscissae of that knot vector reproduces it exactly. The collocation matrix
// is totally positive and banded, so banded elimination without pivoting is
// stable (de Boor); unlike the knot removal inside The NURBS Book's
// Algorithm A5.9 nothing is extrapolated, which keeps clustered knots from
// amplifying rounding (A5.9, tried first, lost ~3e-11 relative on degree 8
// with knots 1.5e-3 apart; this stays near 2e-15, like OpenCASCADE).
HomogeneousCurve elevate_degree(const HomogeneousCurve& input, int t) {
  if (t <= 0) return input;
  const HomogeneousCurve c = clamp_ends(input);
  const int ph = c.degree + t;
  HomogeneousCurve q;
  q.degree = ph;
  const std::vector<KnotMultiplicity> km = knot_multiplicities(c.knots);
  for (std::size_t k = 0; k < km.size(); ++k) {
    const bool end = k == 0 || k + 1 == km.size();
    q.knots.insert(q.knots.end(), sz(end ? ph + 1 : km[k].multiplicity + t), km[k].value);
  }
  const int n = static_cast<int>(q.knots.size()) - ph - 1;  // new control point count
  // Greville abscissae and the banded system A x = b, A[r][c] = N_c(xi_r).
  const int band = ph;  // nonzeros of row r lie in columns [span - ph, span]
  std::vector<double> A(sz(n * (2 * band + 1)), 0.0);
  auto at = [&](int r, int col) -> double& { return A[sz(r * (2 * band + 1) + (col - r + band))]; };
  std::vector<Vec4> b(sz(n));
  std::vector<double> basis(sz(ph + 1));
  const Domain d = knot_domain(c.knots, c.degree);
  std::vector<double> src_basis(sz(c.degree + 1));
  for (int r = 0; r < n; ++r) {
    double xi = 0.0;
    for (int k = 1; k <= ph; ++k) xi += q.knots[sz(r + k)];
    xi = std::clamp(xi / ph, d.lo, d.hi);
    const int span = find_span(q.knots, ph, xi);
    basis_functions(q.knots, ph, span, xi, basis);
    for (int k = 0; k <= ph; ++k) {
      const int col = span - ph + k;
      if (std::abs(col - r) <= band) at(r, col) = basis[sz(k)];
    }
    const int s0 = find_span(c.knots, c.degree, xi);
    basis_functions(c.knots, c.degree, s0, xi, src_basis);
    Vec4 v(0.0);
    for (int k = 0; k <= c.degree; ++k) v += src_basis[sz(k)] * c.points[sz(s0 - c.degree + k)];
    b[sz(r)] = v;
  }
  // Banded Gaussian elimination without pivoting.
  for (int k = 0; k < n; ++k) {
    const double pivot = at(k, k);
    SPATIAL_ASSERT(pivot != 0.0, "elevate_degree: singular collocation system");
    for (int r = k + 1; r <= std::min(n - 1, k + band); ++r) {
      const double f = at(r, k) / pivot;
      if (f == 0.0) continue;
      for (int col = k; col <= std::min(n - 1, k + band); ++col) at(r, col) -= f * at(k, col);
      b[sz(r)] -= f * b[sz(k)];
    }
  }
  q.points.assign(sz(n), Vec4(0.0));
  for (int r = n - 1; r >= 0; --r) {
    Vec4 v = b[sz(r)];
    for (int col = r + 1; col <= std::min(n - 1, r + band); ++col) v -= at(r, col) * q.points[sz(col)];
    q.points[sz(r)] = v / at(r, r);
  }
  // The ends are interpolated exactly (clamped): keep them bit-identical.
  q.points.front() = c.points.front();
  q.points.back() = c.points.back();
  return q;
}

NurbsCurve insert_knot(const NurbsCurve& c, double u, int times) {
  return to_nurbs_curve(insert_knot(to_homogeneous_curve(c), u, times));
}
NurbsCurve refine_knots(const NurbsCurve& c, std::span<const double> X) {
  return to_nurbs_curve(refine_knots(to_homogeneous_curve(c), X));
}
NurbsCurve elevate_degree(const NurbsCurve& c, int times) {
  return to_nurbs_curve(elevate_degree(to_homogeneous_curve(c), times));
}
NurbsCurve clamp_ends(const NurbsCurve& c) { return to_nurbs_curve(clamp_ends(to_homogeneous_curve(c))); }

Result<std::pair<NurbsCurve, NurbsCurve>> split(const NurbsCurve& c, double u) {
  const Domain d = c.domain();
  if (!(u > d.lo && u < d.hi))
    return make_error("split: parameter " + format_number(u) + " is not inside the domain (" + format_number(d.lo) +
                      ", " + format_number(d.hi) + ")");
  auto [l, r] = split_raw(clamp_ends(to_homogeneous_curve(c)), u);
  return std::pair{to_nurbs_curve(std::move(l)), to_nurbs_curve(std::move(r))};
}

NurbsCurve reverse(const NurbsCurve& c) {
  NurbsCurve r = c;
  const Domain d = c.domain();
  const std::size_t m = c.knots.size() - 1;
  for (std::size_t i = 0; i <= m; ++i) r.knots[i] = d.lo + d.hi - c.knots[m - i];
  // Keep the domain ends exact (lo + hi - hi may round).
  r.knots[sz(c.degree)] = d.lo;
  r.knots[m - sz(c.degree)] = d.hi;
  for (std::size_t i = 0; i <= m; ++i) {
    if (c.knots[m - i] == d.hi) r.knots[i] = d.lo;
    if (c.knots[m - i] == d.lo) r.knots[i] = d.hi;
  }
  std::reverse(r.points.begin(), r.points.end());
  std::reverse(r.weights.begin(), r.weights.end());
  return r;
}

NurbsCurve reparameterize(const NurbsCurve& c, double lo, double hi) {
  NurbsCurve r = c;
  const Domain d = c.domain();
  const double scale = (hi - lo) / (d.hi - d.lo);
  for (double& k : r.knots) {
    if (k == d.lo)
      k = lo;
    else if (k == d.hi)
      k = hi;
    else
      k = lo + (k - d.lo) * scale;
  }
  return r;
}

NurbsCurve transform(const NurbsCurve& c, const Mat4& m) {
  NurbsCurve r = c;
  for (Vec3& p : r.points) p = Vec3(m * Vec4(p, 1.0));
  return r;
}

NurbsSurface insert_knot(const NurbsSurface& s, Direction dir, double t, int times) {
  return along(s, dir, [&](const HomogeneousCurve& c) { return insert_knot(c, t, times); });
}
NurbsSurface refine_knots(const NurbsSurface& s, Direction dir, std::span<const double> X) {
  return along(s, dir, [&](const HomogeneousCurve& c) { return refine_knots(c, X); });
}
NurbsSurface elevate_degree(const NurbsSurface& s, Direction dir, int times) {
  return along(s, dir, [&](const HomogeneousCurve& c) { return elevate_degree(c, times); });
}

Result<std::pair<NurbsSurface, NurbsSurface>> split(const NurbsSurface& s, Direction dir, double t) {
  const Domain d = dir == Direction::U ? s.domain_u() : s.domain_v();
  if (!(t > d.lo && t < d.hi)) return make_error("split: parameter " + format_number(t) + " is not inside the domain");
  NurbsSurface left = along(s, dir, [&](const HomogeneousCurve& c) { return split_raw(clamp_ends(c), t).first; });
  NurbsSurface right = along(s, dir, [&](const HomogeneousCurve& c) { return split_raw(clamp_ends(c), t).second; });
  return std::pair{std::move(left), std::move(right)};
}

NurbsSurface reverse(const NurbsSurface& s, Direction dir) {
  return along(s, dir, [&](const HomogeneousCurve& c) {
    NurbsCurve r = reverse(to_nurbs_curve(c));
    return to_homogeneous_curve(r);
  });
}

NurbsSurface swap_uv(const NurbsSurface& s) {
  NurbsSurface r;
  r.degree_u = s.degree_v;
  r.degree_v = s.degree_u;
  r.count_u = s.count_v;
  r.count_v = s.count_u;
  r.knots_u = s.knots_v;
  r.knots_v = s.knots_u;
  r.points.resize(s.points.size());
  if (s.rational()) r.weights.resize(s.weights.size());
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 0; j < s.count_v; ++j) {
      r.points[r.index(j, i)] = s.point(i, j);
      if (s.rational()) r.weights[r.index(j, i)] = s.weight(i, j);
    }
  return r;
}

NurbsSurface transform(const NurbsSurface& s, const Mat4& m) {
  NurbsSurface r = s;
  for (Vec3& p : r.points) p = Vec3(m * Vec4(p, 1.0));
  return r;
}

std::vector<HomogeneousCurve> make_compatible(std::span<const NurbsCurve> curves) {
  std::vector<HomogeneousCurve> out;
  int degree = 1;
  for (const NurbsCurve& c : curves) degree = std::max(degree, c.degree);
  for (const NurbsCurve& c : curves) {
    HomogeneousCurve h = to_homogeneous_curve(reparameterize(clamp_ends(c), 0.0, 1.0));
    out.push_back(elevate_degree(h, degree - h.degree));
  }
  // The union of knots, values within a relative 1e-10 taken as one.
  std::vector<std::span<const double>> all;
  for (const HomogeneousCurve& h : out) all.emplace_back(h.knots);
  const std::vector<KnotMultiplicity> merged = merge_knots(all);
  for (HomogeneousCurve& h : out) {
    const std::vector<double> missing = knots_to_insert(h.knots, merged);
    h = refine_knots(h, missing);
  }
  return out;
}

}  // namespace spatial::geom
