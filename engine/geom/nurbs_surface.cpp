#include "engine/geom/nurbs_surface.h"

#include <array>
#include <cmath>

#include "engine/core/assert.h"
#include "engine/core/format.h"

namespace spatial::geom {

namespace {
constexpr int kMaxDegree = 15;
bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
}  // namespace

Vec3 SurfaceDerivatives::normal() const {
  const Vec3 n = glm::cross(du, dv);
  const double len = glm::length(n);
  return len > 0.0 ? n / len : Vec3(0.0);
}

Status validate(const NurbsSurface& s, const std::string& what) {
  if (s.degree_u > kMaxDegree || s.degree_v > kMaxDegree)
    return make_error(what + ": degree above the supported " + std::to_string(kMaxDegree));
  if (s.count_u < 1 || s.count_v < 1) return make_error(what + ": empty control grid");
  if (s.points.size() != static_cast<std::size_t>(s.count_u) * static_cast<std::size_t>(s.count_v))
    return make_error(what + ": " + std::to_string(s.points.size()) + " points for a " + std::to_string(s.count_u) +
                      " x " + std::to_string(s.count_v) + " grid");
  if (Status st = validate_knots(s.knots_u, s.degree_u, s.count_u, what + ": knots_u"); !st) return st;
  if (Status st = validate_knots(s.knots_v, s.degree_v, s.count_v, what + ": knots_v"); !st) return st;
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 0; j < s.count_v; ++j)
      if (!finite(s.point(i, j)))
        return make_error(what + ": point [" + std::to_string(i) + "][" + std::to_string(j) + "] is not finite");
  if (!s.weights.empty()) {
    if (s.weights.size() != s.points.size())
      return make_error(what + ": " + std::to_string(s.weights.size()) + " weights for " +
                        std::to_string(s.points.size()) + " points");
    for (int i = 0; i < s.count_u; ++i)
      for (int j = 0; j < s.count_v; ++j) {
        const double w = s.weight(i, j);
        if (!std::isfinite(w) || !(w > 0.0))
          return make_error(what + ": weight [" + std::to_string(i) + "][" + std::to_string(j) + "] is " +
                            format_number(w) + " (weights must be finite and > 0)");
      }
  }
  return {};
}

namespace {
// sum_k sum_l N_k(u) M_l(v) Pw[su-p+k][sv-q+l] for the given basis rows.
Vec4 tensor_sum(const NurbsSurface& s, int su, int sv, const double* nu, const double* nv) {
  const int p = s.degree_u, q = s.degree_v;
  Vec4 sum(0.0);
  for (int k = 0; k <= p; ++k) {
    const int i = su - p + k;
    Vec4 row(0.0);
    for (int l = 0; l <= q; ++l) {
      const int j = sv - q + l;
      const double w = s.weight(i, j);
      row += nv[l] * Vec4(s.point(i, j) * w, w);
    }
    sum += nu[k] * row;
  }
  return sum;
}
}  // namespace

Vec3 evaluate(const NurbsSurface& s, double u, double v) {
  const int p = s.degree_u, q = s.degree_v;
  u = clamp_to_domain(s.knots_u, p, u);
  v = clamp_to_domain(s.knots_v, q, v);
  const int su = find_span(s.knots_u, p, u), sv = find_span(s.knots_v, q, v);
  std::array<double, kMaxDegree + 1> nu{}, nv{};
  basis_functions(s.knots_u, p, su, u, nu);
  basis_functions(s.knots_v, q, sv, v, nv);
  const Vec4 sum = tensor_sum(s, su, sv, nu.data(), nv.data());
  return Vec3(sum) / sum.w;
}

SurfaceDerivatives derivatives(const NurbsSurface& s, double u, double v) {
  const int p = s.degree_u, q = s.degree_v;
  u = clamp_to_domain(s.knots_u, p, u);
  v = clamp_to_domain(s.knots_v, q, v);
  const int su = find_span(s.knots_u, p, u), sv = find_span(s.knots_v, q, v);
  const int ou = std::min(2, p), ov = std::min(2, q);
  std::array<double, 3 * (kMaxDegree + 1)> nu{}, nv{};
  basis_derivatives(s.knots_u, p, su, u, ou,
                    std::span<double>(nu.data(), static_cast<std::size_t>((ou + 1) * (p + 1))));
  basis_derivatives(s.knots_v, q, sv, v, ov,
                    std::span<double>(nv.data(), static_cast<std::size_t>((ov + 1) * (q + 1))));
  // Homogeneous derivatives A[k][l] = d^(k+l) Sw / du^k dv^l, k + l <= 2 (Algorithm A3.6).
  Vec4 a[3][3] = {};
  for (int k = 0; k <= ou; ++k)
    for (int l = 0; l + k <= 2 && l <= ov; ++l)
      a[k][l] = tensor_sum(s, su, sv, nu.data() + k * (p + 1), nv.data() + l * (q + 1));
  // Rational derivatives (Algorithm A4.4) for k + l <= 2.
  const double w = a[0][0].w;
  auto A = [&](int k, int l) { return Vec3(a[k][l]); };
  auto W = [&](int k, int l) { return a[k][l].w; };
  SurfaceDerivatives d;
  d.point = A(0, 0) / w;
  d.du = (A(1, 0) - W(1, 0) * d.point) / w;
  d.dv = (A(0, 1) - W(0, 1) * d.point) / w;
  d.duu = (A(2, 0) - 2.0 * W(1, 0) * d.du - W(2, 0) * d.point) / w;
  d.dvv = (A(0, 2) - 2.0 * W(0, 1) * d.dv - W(0, 2) * d.point) / w;
  d.duv = (A(1, 1) - W(1, 0) * d.dv - W(0, 1) * d.du - W(1, 1) * d.point) / w;
  return d;
}

void evaluate_grid(const NurbsSurface& s, std::span<const double> us, std::span<const double> vs, std::span<Vec3> out) {
  SPATIAL_ASSERT(out.size() >= us.size() * vs.size(), "evaluate_grid: output too small");
  const int p = s.degree_u, q = s.degree_v;
  const std::size_t nvs = vs.size();
  // Column basis, computed once.
  std::vector<int> vspan(nvs);
  std::vector<double> vbasis(nvs * static_cast<std::size_t>(q + 1));
  for (std::size_t b = 0; b < nvs; ++b) {
    const double v = clamp_to_domain(s.knots_v, q, vs[b]);
    vspan[b] = find_span(s.knots_v, q, v);
    basis_functions(
        s.knots_v, q, vspan[b], v,
        std::span<double>(vbasis.data() + b * static_cast<std::size_t>(q + 1), static_cast<std::size_t>(q + 1)));
  }
  const std::vector<Vec4> pw = homogeneous_points(s);
  std::vector<Vec4> row(static_cast<std::size_t>(s.count_v));
  std::array<double, kMaxDegree + 1> nu{};
  for (std::size_t a = 0; a < us.size(); ++a) {
    const double u = clamp_to_domain(s.knots_u, p, us[a]);
    const int su = find_span(s.knots_u, p, u);
    basis_functions(s.knots_u, p, su, u, nu);
    // Row curve's control points: sum over u of N_i(u) Pw[i][j].
    const Vec4* base = pw.data() + static_cast<std::size_t>((su - p) * s.count_v);
    for (int j = 0; j < s.count_v; ++j) row[static_cast<std::size_t>(j)] = nu[0] * base[j];
    for (int k = 1; k <= p; ++k) {
      const Vec4* r = base + static_cast<std::size_t>(k * s.count_v);
      const double n = nu[static_cast<std::size_t>(k)];
      for (int j = 0; j < s.count_v; ++j) row[static_cast<std::size_t>(j)] += n * r[j];
    }
    Vec3* dst = out.data() + a * nvs;
    for (std::size_t b = 0; b < nvs; ++b) {
      const double* nv = vbasis.data() + b * static_cast<std::size_t>(q + 1);
      const Vec4* rp = row.data() + (vspan[b] - q);
      Vec4 sum = nv[0] * rp[0];
      for (int l = 1; l <= q; ++l) sum += nv[l] * rp[l];
      dst[b] = Vec3(sum) / sum.w;
    }
  }
}

std::vector<Vec4> homogeneous_points(const NurbsSurface& s) {
  std::vector<Vec4> out(s.points.size());
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const double w = s.weights.empty() ? 1.0 : s.weights[k];
    out[k] = to_homogeneous(s.points[k], w);
  }
  return out;
}

void set_homogeneous_points(NurbsSurface& s, std::span<const Vec4> points) {
  s.points.resize(points.size());
  bool rational = false;
  for (std::size_t k = 0; k < points.size(); ++k) {
    s.points[k] = from_homogeneous(points[k]);
    rational |= points[k].w != 1.0;
  }
  s.weights.clear();
  if (rational) {
    s.weights.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) s.weights[k] = points[k].w;
  }
}

namespace {
// The curve of the surface at a fixed parameter t of direction `fixed`,
// running along the other direction.
NurbsCurve iso_curve(const NurbsSurface& s, Direction fixed, double t) {
  const bool u = fixed == Direction::U;
  const int p = u ? s.degree_u : s.degree_v;
  const std::vector<double>& knots = u ? s.knots_u : s.knots_v;
  const int length = u ? s.count_v : s.count_u;
  t = clamp_to_domain(knots, p, t);
  const int span = find_span(knots, p, t);
  std::array<double, kMaxDegree + 1> n{};
  basis_functions(knots, p, span, t, n);
  std::vector<Vec4> pw(static_cast<std::size_t>(length), Vec4(0.0));
  for (int k = 0; k <= p; ++k)
    for (int j = 0; j < length; ++j) {
      const int a = u ? span - p + k : j, b = u ? j : span - p + k;
      pw[static_cast<std::size_t>(j)] += n[static_cast<std::size_t>(k)] * to_homogeneous(s.point(a, b), s.weight(a, b));
    }
  return u ? curve_from_homogeneous(s.degree_v, s.knots_v, pw) : curve_from_homogeneous(s.degree_u, s.knots_u, pw);
}
}  // namespace

NurbsCurve iso_curve_u(const NurbsSurface& s, double u) { return iso_curve(s, Direction::U, u); }
NurbsCurve iso_curve_v(const NurbsSurface& s, double v) { return iso_curve(s, Direction::V, v); }

NurbsSurface make_clamped_surface(int degree_u, int degree_v, int count_u, int count_v, std::vector<Vec3> points) {
  NurbsSurface s;
  s.degree_u = degree_u;
  s.degree_v = degree_v;
  s.count_u = count_u;
  s.count_v = count_v;
  s.knots_u = clamped_uniform_knots(degree_u, count_u);
  s.knots_v = clamped_uniform_knots(degree_v, count_v);
  s.points = std::move(points);
  return s;
}

}  // namespace spatial::geom
