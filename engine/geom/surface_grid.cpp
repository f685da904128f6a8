#include "engine/geom/surface_grid.h"

#include <algorithm>

#include "engine/core/assert.h"

namespace spatial::geom {

namespace {
std::size_t sz(int i) { return static_cast<std::size_t>(i); }

void cache_basis(std::span<const double> knots, int degree, std::span<const double> params, std::vector<int>& spans,
                 std::vector<double>& basis) {
  const std::size_t stride = sz(2 * (degree + 1));
  spans.resize(params.size());
  basis.resize(params.size() * stride);
  for (std::size_t k = 0; k < params.size(); ++k) {
    const double t = clamp_to_domain(knots, degree, params[k]);
    spans[k] = find_span(knots, degree, t);
    basis_derivatives(knots, degree, spans[k], t, 1, std::span<double>(basis.data() + k * stride, stride));
  }
}

// The index range of samples whose span lies in [lo, hi] (spans are sorted).
std::pair<int, int> span_range(const std::vector<int>& spans, int lo, int hi) {
  const auto b = std::lower_bound(spans.begin(), spans.end(), lo);
  const auto e = std::upper_bound(spans.begin(), spans.end(), hi);
  return {static_cast<int>(b - spans.begin()), static_cast<int>(e - spans.begin())};
}
}  // namespace

SurfaceGridEvaluator::SurfaceGridEvaluator(NurbsSurface surface, std::vector<double> us, std::vector<double> vs)
    : surface_(std::move(surface)), us_(std::move(us)), vs_(std::move(vs)) {
  SPATIAL_ASSERT(std::is_sorted(us_.begin(), us_.end()) && std::is_sorted(vs_.begin(), vs_.end()),
                 "SurfaceGridEvaluator: parameters must be sorted");
  pw_ = homogeneous_points(surface_);
  cache_basis(surface_.knots_u, surface_.degree_u, us_, uspan_, ubasis_);
  cache_basis(surface_.knots_v, surface_.degree_v, vs_, vspan_, vbasis_);
  points_.resize(us_.size() * vs_.size());
  normals_.resize(points_.size());
  evaluate_all();
}

GridRect SurfaceGridEvaluator::support(int i, int j) const {
  const auto [r0, r1] = span_range(uspan_, i, i + surface_.degree_u);
  const auto [c0, c1] = span_range(vspan_, j, j + surface_.degree_v);
  return {r0, r1, c0, c1};
}

GridRect SurfaceGridEvaluator::set_control_point(int i, int j, const Vec3& point, double weight) {
  SPATIAL_ASSERT(i >= 0 && i < surface_.count_u && j >= 0 && j < surface_.count_v,
                 "set_control_point: index out of range");
  surface_.point(i, j) = point;
  if (surface_.rational() && weight > 0.0) surface_.weights[surface_.index(i, j)] = weight;
  pw_[surface_.index(i, j)] = to_homogeneous(point, surface_.weight(i, j));
  const GridRect rect = support(i, j);
  evaluate(rect);
  return rect;
}

void SurfaceGridEvaluator::evaluate(const GridRect& rect) {
  if (rect.empty()) return;
  const int p = surface_.degree_u, q = surface_.degree_v;
  // Columns of control points the rectangle's v spans touch.
  const int j_lo = vspan_[sz(rect.col_begin)] - q, j_hi = vspan_[sz(rect.col_end - 1)];
  const int width = j_hi - j_lo + 1;
  row_.resize(sz(width));
  row_du_.resize(sz(width));
  for (int a = rect.row_begin; a < rect.row_end; ++a) {
    // The row's u sums, shared by every sample of the row: R[j] = sum_k N_k(u) Pw[i0+k][j]
    // and its u derivative.
    const double* nu = ubasis_.data() + sz(a) * sz(2 * (p + 1));
    const int i0 = uspan_[sz(a)] - p;
    for (int j = 0; j < width; ++j) row_[sz(j)] = row_du_[sz(j)] = Vec4(0.0);
    for (int k = 0; k <= p; ++k) {
      const Vec4* src = pw_.data() + surface_.index(i0 + k, j_lo);
      const double n0 = nu[k], n1 = nu[p + 1 + k];
      for (int j = 0; j < width; ++j) {
        row_[sz(j)] += n0 * src[j];
        row_du_[sz(j)] += n1 * src[j];
      }
    }
    for (int b = rect.col_begin; b < rect.col_end; ++b) {
      const double* nv = vbasis_.data() + sz(b) * sz(2 * (q + 1));
      const int j0 = vspan_[sz(b)] - q - j_lo;
      Vec4 pt(0.0), du(0.0), dv(0.0);
      for (int l = 0; l <= q; ++l) {
        pt += nv[l] * row_[sz(j0 + l)];
        dv += nv[q + 1 + l] * row_[sz(j0 + l)];
        du += nv[l] * row_du_[sz(j0 + l)];
      }
      store(a, b, pt, du, dv);
    }
  }
}

void SurfaceGridEvaluator::store(int a, int b, const Vec4& s, const Vec4& su, const Vec4& sv) {
  const Vec3 point = Vec3(s) / s.w;
  const Vec3 du = (Vec3(su) - su.w * point) / s.w;
  const Vec3 dv = (Vec3(sv) - sv.w * point) / s.w;
  const std::size_t index = sz(a) * vs_.size() + sz(b);
  points_[index] = point;
  Vec3 n = glm::cross(du, dv);
  const double len = glm::length(n);
  // Degenerate where du x dv vanishes relative to the derivatives themselves
  // (a pole, a collapsed edge); rounding there leaves a cross product of
  // arbitrary direction, so the test is relative, not len > 0.
  if (len > 1e-8 * (glm::dot(du, du) + glm::dot(dv, dv))) {
    normals_[index] = n / len;
    return;
  }
  // The normal of a point nudged toward the middle of the domain, which
  // tends to the limit normal there.
  const Domain ud = surface_.domain_u(), vd = surface_.domain_v();
  const double u = us_[sz(a)], v = vs_[sz(b)];
  const double nu = u + (u < 0.5 * (ud.lo + ud.hi) ? 1.0 : -1.0) * 1e-5 * (ud.hi - ud.lo);
  const double nv = v + (v < 0.5 * (vd.lo + vd.hi) ? 1.0 : -1.0) * 1e-5 * (vd.hi - vd.lo);
  normals_[index] = derivatives(surface_, nu, nv).normal();
}

}  // namespace spatial::geom
