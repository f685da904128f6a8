#include "engine/geom/nurbs_curve.h"

#include <array>
#include <cmath>

#include "engine/core/assert.h"
#include "engine/core/format.h"

namespace spatial::geom {

namespace {
bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
constexpr int kMaxDegree = 15;

double binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}
}  // namespace

Status validate(const NurbsCurve& c, const std::string& what) {
  if (c.degree > kMaxDegree)
    return make_error(what + ": degree " + std::to_string(c.degree) + " is above the supported " +
                      std::to_string(kMaxDegree));
  if (Status s = validate_knots(c.knots, c.degree, c.count(), what + ": knots"); !s) return s;
  for (int i = 0; i < c.count(); ++i)
    if (!finite(c.points[static_cast<std::size_t>(i)]))
      return make_error(what + ": point " + std::to_string(i) + " is not finite");
  if (!c.weights.empty()) {
    if (c.weights.size() != c.points.size())
      return make_error(what + ": " + std::to_string(c.weights.size()) + " weights for " +
                        std::to_string(c.points.size()) + " points");
    for (std::size_t i = 0; i < c.weights.size(); ++i)
      if (!std::isfinite(c.weights[i]) || !(c.weights[i] > 0.0))
        return make_error(what + ": weight " + std::to_string(i) + " is " + format_number(c.weights[i]) +
                          " (weights must be finite and > 0)");
  }
  return {};
}

void derivatives(const NurbsCurve& c, double u, int order, std::span<Vec3> out) {
  SPATIAL_ASSERT(order >= 0 && out.size() >= static_cast<std::size_t>(order + 1), "derivatives: output too small");
  const int p = c.degree;
  u = clamp_to_domain(c.knots, p, u);
  const int span = find_span(c.knots, p, u);
  const int du = std::min(order, p);
  std::array<double, (kMaxDegree + 1) * (kMaxDegree + 1)> nders{};
  basis_derivatives(c.knots, p, span, u, du,
                    std::span<double>(nders.data(), static_cast<std::size_t>((du + 1) * (p + 1))));
  std::array<Vec4, kMaxDegree + 2> aders{};
  for (int k = 0; k <= du; ++k) {
    Vec4 sum(0.0);
    for (int j = 0; j <= p; ++j) {
      const int i = span - p + j;
      const double w = c.weight(i);
      sum += nders[static_cast<std::size_t>(k * (p + 1) + j)] * Vec4(c.points[static_cast<std::size_t>(i)] * w, w);
    }
    aders[static_cast<std::size_t>(k)] = sum;
  }
  if (!c.rational()) {
    for (int k = 0; k <= order; ++k)
      out[static_cast<std::size_t>(k)] = k <= du ? Vec3(aders[static_cast<std::size_t>(k)]) : Vec3(0.0);
    return;
  }
  // Algorithm A4.2: C(k) = (A(k) - sum_{i=1..k} bin(k,i) w(i) C(k-i)) / w.
  for (int k = 0; k <= order; ++k) {
    Vec3 v = k <= du ? Vec3(aders[static_cast<std::size_t>(k)]) : Vec3(0.0);
    for (int i = 1; i <= k; ++i) {
      const double wi = i <= du ? aders[static_cast<std::size_t>(i)].w : 0.0;
      v -= binomial(k, i) * wi * out[static_cast<std::size_t>(k - i)];
    }
    out[static_cast<std::size_t>(k)] = v / aders[0].w;
  }
}

Vec3 evaluate(const NurbsCurve& c, double u) {
  const int p = c.degree;
  u = clamp_to_domain(c.knots, p, u);
  const int span = find_span(c.knots, p, u);
  std::array<double, kMaxDegree + 1> n{};
  basis_functions(c.knots, p, span, u, n);
  Vec4 sum(0.0);
  for (int j = 0; j <= p; ++j) {
    const int i = span - p + j;
    const double w = c.weight(i);
    sum += n[static_cast<std::size_t>(j)] * Vec4(c.points[static_cast<std::size_t>(i)] * w, w);
  }
  return Vec3(sum) / sum.w;
}

CurveDerivatives derivatives(const NurbsCurve& c, double u) {
  std::array<Vec3, 3> d{};
  derivatives(c, u, 2, d);
  return {d[0], d[1], d[2]};
}

std::vector<Vec4> homogeneous_points(const NurbsCurve& c) {
  std::vector<Vec4> out(c.points.size());
  for (int i = 0; i < c.count(); ++i)
    out[static_cast<std::size_t>(i)] = to_homogeneous(c.points[static_cast<std::size_t>(i)], c.weight(i));
  return out;
}

NurbsCurve curve_from_homogeneous(int degree, std::vector<double> knots, std::span<const Vec4> points) {
  NurbsCurve c;
  c.degree = degree;
  c.knots = std::move(knots);
  c.points.reserve(points.size());
  bool rational = false;
  for (const Vec4& h : points) {
    c.points.push_back(from_homogeneous(h));
    rational |= h.w != 1.0;
  }
  if (rational) {
    c.weights.reserve(points.size());
    for (const Vec4& h : points) c.weights.push_back(h.w);
  }
  return c;
}

NurbsCurve make_clamped_curve(int degree, std::vector<Vec3> points) {
  NurbsCurve c;
  c.degree = degree;
  c.knots = clamped_uniform_knots(degree, static_cast<int>(points.size()));
  c.points = std::move(points);
  return c;
}

}  // namespace spatial::geom
