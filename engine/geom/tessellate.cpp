#include "engine/geom/tessellate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

#include "engine/core/format.h"
#include "engine/geom/curve_query.h"

namespace spatial::geom {

namespace {

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

constexpr int kMaxSpanDegree = 16;  // above the kernel's highest degree (15)

// Knot-span indices s with U[s] < U[s+1] inside the domain.
std::vector<int> nonempty_spans(std::span<const double> knots, int degree) {
  const int n = static_cast<int>(knots.size()) - degree - 2;
  std::vector<int> out;
  for (int s = degree; s <= n; ++s)
    if (knots[sz(s)] < knots[sz(s + 1)]) out.push_back(s);
  return out;
}

int segments_for(double length, double second_derivative, double rate, const TessellationTolerance& tol) {
  double n = 1.0;
  if (second_derivative > 0.0) n = std::max(n, length * std::sqrt(second_derivative / (8.0 * tol.chord)));
  if (rate > 0.0) n = std::max(n, length * rate / tol.angle);
  return std::clamp(static_cast<int>(std::ceil(n - 1e-9)), 1, tol.max_segments_per_span);
}

// What the plan bounds, and so what the mesh guarantees.
//
// A grid cell of du x dv parameters is drawn as two triangles; their linear
// interpolant L of S misses S(u, v) by at most
//   1/8 (du^2 M_uu + 2 du dv M_uv + dv^2 M_vv)        (Filip, Magedson & Markot 1986)
// with M the bounds of |S_uu|, |S_uv|, |S_vv| over the cell, and the part of
// that error along a fixed direction n by the same sum of |n.S_uu|, |n.S_uv|,
// |n.S_vv| (L - S is linear in S). 2 du dv M_uv <= M_uv (du^2 + dv^2) splits
// it into a u and a v share, so that each direction is planned on its own:
// half the chord for each.
//
// Inside the surface only the part along the surface normal is counted: it is
// what lifts the mesh off the surface. The part within the tangent plane (a
// non-uniformly parameterised patch: a Clean Up curve's clamped ends, a
// rational arc) slides a mesh point along the surface, onto another of its
// points; counting it would split a flat rectangle whose control points are
// evenly spaced into a dozen cells per span for nothing. At the boundary that
// slide does show -- a loft between two coplanar arcs would be drawn as the
// flat quad between its corners, the arcs outside it -- so each of the four
// boundary iso-curves is planned on its own, with the full distance between
// its arcs and their chords (the part of C'' across the chord, see
// across_chord_bound), against the whole chord tolerance.
//
// Guaranteed (for non-rational surfaces from the control points, for rational
// ones from samples, and in both cases checked by the verification pass of
// plan_tessellation): every boundary edge of the mesh is within the chord of
// its boundary arc and every point of that arc within the chord of its edge;
// the mesh is within the chord of the surface along the normal. For a planar
// surface (whose parameterisation does not fold) that is a bound in every
// direction. For a curved one the in-plane slide costs a second-order
// curvature * slide^2 / 2, not in the plan's bounds (the net's local normal
// is not a fixed direction either): the verification pass measures the 3D
// distance of the surface from the mesh at every cell centre and edge
// midpoint and doubles the spans that miss.
struct SpanBounds {
  double normal = 0.0;    // max over the span's strip of |n.S_tt| + |n.S_uv|
  double boundary = 0.0;  // max over the strip's two boundary iso-curves of |C''| across their chords
  double rate = 0.0;      // tangent turn rate (sampled, rational surfaces)
};

// A bound of the part of C'' perpendicular to the chord of any piece of a
// curve whose first derivatives lie in the convex cone of `d1` and second
// derivatives in the convex hull of `d2` (a knot span's derivative control
// points; or samples, which makes it an estimate). A chord's direction d is
// an average of C' over its piece, so it lies in that cone; with T the cone's
// axis and theta its half-angle, |C''_perp d| <= |C''_perp T| + |C''.T| sin theta.
// Projected along d, the piece is a curve whose ends coincide, so every chord
// point has a curve point (the one with the same coordinate along d) within
// dt^2/8 of that bound, and the other way round while the piece runs forward
// along d (theta < 45 degrees: C' and d then make less than 90). For a wider
// cone the full |C''|, the parametric bound, which holds both ways.
double across_chord_bound(std::span<const Vec3> d1, std::span<const Vec3> d2) {
  double full = 0.0;
  for (const Vec3& d : d2) full = std::max(full, glm::length(d));
  if (full == 0.0) return 0.0;
  Vec3 axis(0.0);
  for (const Vec3& d : d1)
    if (const double len = glm::length(d); len > 0.0) axis += d / len;  // zero ones do not widen the cone
  const double axis_len = glm::length(axis);
  if (!(axis_len > 0.0)) return full;
  axis /= axis_len;
  double cos_theta = 1.0;
  for (const Vec3& d : d1)
    if (const double len = glm::length(d); len > 0.0) cos_theta = std::min(cos_theta, glm::dot(d, axis) / len);
  if (cos_theta <= std::sqrt(0.5)) return full;
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  double across = 0.0, along = 0.0;
  for (const Vec3& d : d2) {
    const double a = glm::dot(d, axis);
    along = std::max(along, std::abs(a));
    across = std::max(across, glm::length(d - a * axis));
  }
  return std::min(full, across + along * sin_theta);
}

// across_chord_bound over knot span `span` of a non-rational curve, from its
// first- and second-derivative control points (The NURBS Book eq. 3.8).
double polynomial_chord_bound(const NurbsCurve& c, int span) {
  const int p = c.degree;
  if (p < 2) return 0.0;
  const std::vector<double>& U = c.knots;
  Vec3 d1[kMaxSpanDegree], d2[kMaxSpanDegree];
  for (int k = span - p; k <= span - 1; ++k) {
    const double du = U[sz(k + p + 1)] - U[sz(k + 1)];
    d1[k - (span - p)] = du > 0.0 ? double(p) * (c.points[sz(k + 1)] - c.points[sz(k)]) / du : Vec3(0.0);
  }
  int n2 = 0;
  for (int k = span - p; k <= span - 2; ++k) {
    const double du = U[sz(k + p + 1)] - U[sz(k + 2)];
    if (du > 0.0) d2[n2++] = double(p - 1) * (d1[k + 1 - (span - p)] - d1[k - (span - p)]) / du;
  }
  return across_chord_bound(std::span(d1, sz(p)), std::span(d2, sz(n2)));
}

// The bounds over knot span `span` (direction dir) of a non-rational surface,
// from its derivative control points: by the convex hull property those of
// S_tt (The NURBS Book eq. 3.8 applied twice) and S_uv (eq. 3.17) bound them.
// The normal parts are taken along the control net's local normal (exact for
// a flat net; where the net collapses, a pole, the full length).
SpanBounds control_point_bounds(const NurbsSurface& s, Direction dir, int span) {
  const bool u_dir = dir == Direction::U;
  const int p = u_dir ? s.degree_u : s.degree_v;
  const int q = u_dir ? s.degree_v : s.degree_u;
  const std::vector<double>& U = u_dir ? s.knots_u : s.knots_v;
  const std::vector<double>& V = u_dir ? s.knots_v : s.knots_u;
  const int lines = u_dir ? s.count_v : s.count_u;
  const int along = u_dir ? s.count_u : s.count_v;
  auto P = [&](int k, int line) { return u_dir ? s.point(k, line) : s.point(line, k); };
  auto net_normal = [&](int k, int line) {
    const int k1 = std::min(k + 1, along - 1), k0 = k1 - 1;
    const int l1 = std::min(line + 1, lines - 1), l0 = std::max(l1 - 1, 0);
    const Vec3 n = glm::cross(P(k1, line) - P(k0, line), P(k, l1) - P(k, l0));
    const double len = glm::length(n);
    return len > 0.0 ? n / len : Vec3(0.0);
  };
  auto normal_part = [&](const Vec3& d, const Vec3& n) {
    return lines > 1 && n != Vec3(0.0) ? std::abs(glm::dot(d, n)) : glm::length(d);
  };
  // First derivatives along dir and the net's normals, p per line:
  // d1[line * p + k - (span - p)]; second derivatives p - 1 per line.
  const int first = span - p;
  std::vector<Vec3> d1(sz(lines * p)), normals(sz(lines * p)), d2(sz(lines * (p - 1)), Vec3(0.0));
  for (int line = 0; line < lines; ++line)
    for (int k = first; k <= span - 1; ++k) {
      const double du = U[sz(k + p + 1)] - U[sz(k + 1)];
      d1[sz(line * p + k - first)] = du > 0.0 ? double(p) * (P(k + 1, line) - P(k, line)) / du : Vec3(0.0);
      normals[sz(line * p + k - first)] = net_normal(k, line);
    }
  SpanBounds out;
  double m_tt = 0.0, m_uv = 0.0;
  for (int line = 0; line < lines; ++line)
    for (int k = first; k <= span - 2; ++k) {
      const double du = U[sz(k + p + 1)] - U[sz(k + 2)];
      if (du <= 0.0) continue;
      const Vec3 d = double(p - 1) * (d1[sz(line * p + k + 1 - first)] - d1[sz(line * p + k - first)]) / du;
      d2[sz(line * (p - 1) + k - first)] = d;
      m_tt = std::max(m_tt, normal_part(d, normals[sz(line * p + k + 1 - first)]));
    }
  for (int line = 0; line + 1 < lines; ++line) {
    const double dv = V[sz(line + q + 1)] - V[sz(line + 1)];
    if (dv <= 0.0) continue;
    for (int k = first; k <= span - 1; ++k) {
      const Vec3 d11 = double(q) * (d1[sz((line + 1) * p + k - first)] - d1[sz(line * p + k - first)]) / dv;
      m_uv = std::max(m_uv, normal_part(d11, normals[sz(line * p + k - first)]));
    }
  }
  out.normal = m_tt + m_uv;
  // The boundary iso-curves: where the knots across are clamped, the first
  // and last lines of the net are their control polygons.
  const std::size_t nk = V.size();
  const bool clamped[2] = {V[0] == V[sz(q)], V[nk - 1] == V[nk - 1 - sz(q)]};
  const std::array<int, 2> edge_lines{0, lines - 1};
  for (int e = 0; e < 2; ++e) {
    if (clamped[e]) {
      const int line = edge_lines[sz(e)];
      out.boundary = std::max(out.boundary, across_chord_bound(std::span(d1).subspan(sz(line * p), sz(p)),
                                                               std::span(d2).subspan(sz(line * (p - 1)), sz(p - 1))));
    } else {
      const Domain d = u_dir ? s.domain_v() : s.domain_u();
      const double t = e == 0 ? d.lo : d.hi;
      out.boundary =
          std::max(out.boundary, polynomial_chord_bound(u_dir ? iso_curve_v(s, t) : iso_curve_u(s, t), span));
    }
  }
  return out;
}

// The same bounds sampled over [a, b] (rational surfaces), and the tangent
// turn rate |S_t x S_tt| / |S_t|^2.
SpanBounds sampled_bounds(const NurbsSurface& s, Direction dir, double a, double b) {
  const bool u_dir = dir == Direction::U;
  const int p = u_dir ? s.degree_u : s.degree_v;
  const std::vector<double> other = breakpoints(u_dir ? s.knots_v : s.knots_u, u_dir ? s.degree_v : s.degree_u);
  const int q = u_dir ? s.degree_v : s.degree_u;
  std::vector<double> cross_params;
  for (std::size_t k = 0; k + 1 < other.size(); ++k)
    for (int i = 0; i <= q; ++i) cross_params.push_back(other[k] + (other[k + 1] - other[k]) * i / (q + 1));
  cross_params.push_back(other.back());
  SpanBounds out;
  double max_speed2 = 0.0;
  std::vector<std::pair<Vec3, Vec3>> samples;  // S_t and the normal part of S_tt
  std::vector<Vec3> edge_d1[2], edge_d2[2];    // S_t and S_tt on the two boundary iso-curves
  // Twice the samples along the boundary: they carry the whole chord tolerance.
  const int n_along = 2 * (p + 1);
  for (int i = 0; i <= n_along; ++i) {
    const double t = a + (b - a) * i / n_along;
    for (std::size_t c = 0; c < cross_params.size(); ++c) {
      const bool edge = c == 0 || c + 1 == cross_params.size();
      if (i % 2 != 0 && !edge) continue;
      const SurfaceDerivatives d = u_dir ? derivatives(s, t, cross_params[c]) : derivatives(s, cross_params[c], t);
      const Vec3 n = d.normal();
      const Vec3 st = u_dir ? d.du : d.dv, stt = u_dir ? d.duu : d.dvv;
      if (edge) {
        edge_d1[c == 0 ? 0 : 1].push_back(st);
        edge_d2[c == 0 ? 0 : 1].push_back(stt);
      }
      if (i % 2 != 0) continue;
      // Only the normal parts of S_tt and S_uv bend the surface away from its triangles.
      samples.emplace_back(st, n != Vec3(0.0) ? glm::dot(stt, n) * n : stt);
      out.normal = std::max(out.normal, glm::length(samples.back().second) +
                                            (n != Vec3(0.0) ? std::abs(glm::dot(d.duv, n)) : glm::length(d.duv)));
      max_speed2 = std::max(max_speed2, glm::dot(st, st));
    }
  }
  for (const auto& [st, stt] : samples) {
    // The turn rate is meaningless where the iso-line collapses (a pole).
    const double speed2 = glm::dot(st, st);
    if (speed2 > 1e-4 * max_speed2) out.rate = std::max(out.rate, glm::length(glm::cross(st, stt)) / speed2);
  }
  for (int e = 0; e < 2; ++e) out.boundary = std::max(out.boundary, across_chord_bound(edge_d1[e], edge_d2[e]));
  return out;
}

int span_segments(const NurbsSurface& s, Direction dir, int span, const TessellationTolerance& tol) {
  const std::vector<double>& U = dir == Direction::U ? s.knots_u : s.knots_v;
  const double a = U[sz(span)], b = U[sz(span + 1)];
  const SpanBounds bounds = s.rational() ? sampled_bounds(s, dir, a, b) : control_point_bounds(s, dir, span);
  // Half the chord tolerance per direction inside: the two directions add up
  // in a cell. A boundary edge is a chord of one curve: the whole tolerance.
  TessellationTolerance half = tol;
  half.chord = 0.5 * tol.chord;
  return std::max(segments_for(b - a, bounds.normal, bounds.rate, half),
                  segments_for(b - a, bounds.boundary, 0.0, tol));
}

std::vector<double> params_from(std::span<const double> knots, const std::vector<int>& spans,
                                const std::vector<int>& segments) {
  std::vector<double> out;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const double a = knots[sz(spans[k])], b = knots[sz(spans[k] + 1)];
    for (int i = 0; i < segments[k]; ++i) out.push_back(a + (b - a) * i / segments[k]);
  }
  out.push_back(knots[sz(spans.back() + 1)]);
  return out;
}

// Which planned span a grid line belongs to.
std::vector<int> line_to_span(const std::vector<int>& segments) {
  std::vector<int> out;
  for (std::size_t k = 0; k < segments.size(); ++k)
    for (int i = 0; i < segments[k]; ++i) out.push_back(static_cast<int>(k));
  return out;
}

// The parameters with the midpoint of each interval inserted.
std::vector<double> with_midpoints(const std::vector<double>& t) {
  std::vector<double> out;
  out.reserve(2 * t.size() - 1);
  for (std::size_t k = 0; k < t.size(); ++k) {
    out.push_back(t[k]);
    if (k + 1 < t.size()) out.push_back(0.5 * (t[k] + t[k + 1]));
  }
  return out;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Distance from p to the triangle abc (the closest point by Voronoi regions,
// Ericson, Real-Time Collision Detection 5.1.5).
double distance_to_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return glm::length(ap);
  const Vec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return glm::length(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
    return d1 - d3 > 0.0 ? glm::length(p - (a + (d1 / (d1 - d3)) * ab)) : glm::length(ap);
  const Vec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return glm::length(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
    return d2 - d6 > 0.0 ? glm::length(p - (a + (d2 / (d2 - d6)) * ac)) : glm::length(ap);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) + (d5 - d6);
    return w > 0.0 ? glm::length(p - (b + ((d4 - d3) / w) * (c - b))) : glm::length(bp);
  }
  const double denom = va + vb + vc;
  if (!(denom > 0.0))
    return std::min({distance_to_segment(p, a, b), distance_to_segment(p, b, c), distance_to_segment(p, a, c)});
  return glm::length(p - (a + ab * (vb / denom) + ac * (vc / denom)));
}

void build_indices(SurfaceMesh& mesh) {
  mesh.indices.clear();
  mesh.indices.reserve(sz(6 * (mesh.rows - 1) * (mesh.columns - 1)));
  const auto C = static_cast<std::uint32_t>(mesh.columns);
  for (std::uint32_t a = 0; a + 1 < static_cast<std::uint32_t>(mesh.rows); ++a)
    for (std::uint32_t b = 0; b + 1 < C; ++b) {
      const std::uint32_t v00 = a * C + b, v10 = v00 + C, v01 = v00 + 1, v11 = v10 + 1;
      mesh.indices.insert(mesh.indices.end(), {v00, v10, v11, v00, v11, v01});
    }
}

// --- the budget ----------------------------------------------------------------
//
// Over the budget, a tessellation keeps the shape of what the tolerances asked
// for and scales it down: every span's segments times one factor f (at least
// one each, so the knots stay grid lines), the largest f that fits, found by
// bisection; for a surface one f for both directions, which is raising the
// chord tolerance alike everywhere. When even one segment per span is over
// the budget (tens of thousands of spans), the grid lines are spread over the
// spans by what each needs (the inverse of the cumulative need), skipping
// knots. Either way the work is bounded by the budget, not by the geometry:
// the plan's first estimate (from the span bounds) is checked before any
// grid is evaluated, and the verification rounds stop at the budget.

double total_segments(const std::vector<int>& n) {
  double t = 0.0;
  for (int k : n) t += k;
  return t;
}

std::vector<int> scaled_segments(const std::vector<int>& n, double f) {
  std::vector<int> out(n.size());
  for (std::size_t k = 0; k < n.size(); ++k) out[k] = std::max(1, static_cast<int>(std::ceil(f * n[k] - 1e-9)));
  return out;
}

// The largest f in [0, 1] for which fits(f) holds, given fits(0) and !fits(1).
template <class Fits>
double largest_fitting_scale(Fits fits) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

// `segments` intervals over the spans [ends[k], ends[k + 1]], span k taking a
// share of them proportional to need[k] (>= 1).
std::vector<double> spread_params(std::span<const double> ends, const std::vector<int>& need, int segments) {
  const double total = total_segments(need);
  std::vector<double> out{ends.front()};
  std::size_t k = 0;
  double before = 0.0;  // the need of spans 0..k-1
  for (int i = 1; i < segments; ++i) {
    const double m = total * i / segments;
    while (k + 1 < need.size() && before + need[k] < m) before += need[k++];
    const double f = std::clamp((m - before) / need[k], 0.0, 1.0);
    const double t = ends[k] + (ends[k + 1] - ends[k]) * f;
    if (t > out.back() && t < ends.back()) out.push_back(t);
  }
  out.push_back(ends.back());
  return out;
}

std::vector<double> span_ends(std::span<const double> knots, const std::vector<int>& spans) {
  std::vector<double> out;
  for (int s : spans) out.push_back(knots[sz(s)]);
  out.push_back(knots[sz(spans.back() + 1)]);
  return out;
}

std::size_t saturated(double v) { return v >= 1e18 ? static_cast<std::size_t>(1e18) : static_cast<std::size_t>(v); }

double grid_vertices(double segments_u, double segments_v) { return (segments_u + 1.0) * (segments_v + 1.0); }

// The largest distance of the surface from the mesh on the grid (us, vs),
// measured at every cell centre (from the cell's two triangles) and every
// edge's middle (from the edge).
double measured_chord(const NurbsSurface& s, const std::vector<double>& us, const std::vector<double>& vs) {
  const std::vector<double> fine_us = with_midpoints(us), fine_vs = with_midpoints(vs);
  std::vector<Vec3> fine(fine_us.size() * fine_vs.size());
  evaluate_grid(s, fine_us, fine_vs, fine);
  const int R = static_cast<int>(us.size()), C = static_cast<int>(vs.size()), FC = 2 * C - 1;
  auto at = [&](int fa, int fb) -> const Vec3& { return fine[sz(fa * FC + fb)]; };
  auto vertex = [&](int a, int b) -> const Vec3& { return at(2 * a, 2 * b); };
  double worst = 0.0;
  for (int a = 0; a < R; ++a)
    for (int b = 0; b < C; ++b) {
      if (a + 1 < R) worst = std::max(worst, distance_to_segment(at(2 * a + 1, 2 * b), vertex(a, b), vertex(a + 1, b)));
      if (b + 1 < C) worst = std::max(worst, distance_to_segment(at(2 * a, 2 * b + 1), vertex(a, b), vertex(a, b + 1)));
      if (a + 1 < R && b + 1 < C) {
        const Vec3 &p00 = vertex(a, b), &p10 = vertex(a + 1, b), &p01 = vertex(a, b + 1), &p11 = vertex(a + 1, b + 1);
        const Vec3& c = at(2 * a + 1, 2 * b + 1);
        worst =
            std::max(worst, std::min(distance_to_triangle(c, p00, p10, p11), distance_to_triangle(c, p00, p11, p01)));
      }
    }
  return worst;
}

// Scales the plan's segments (what the tolerances asked for, over the
// budget) down to the budget, and measures what it achieves.
void coarsen(const NurbsSurface& s, const std::vector<int>& su, const std::vector<int>& sv, double budget,
             TessellationPlan& plan) {
  const std::vector<int> nu = plan.u_segments, nv = plan.v_segments;
  plan.report.coarsened = true;
  plan.report.wanted_vertices = saturated(grid_vertices(total_segments(nu), total_segments(nv)));
  if (grid_vertices(double(su.size()), double(sv.size())) <= budget) {
    plan.scale = largest_fitting_scale([&](double f) {
      return grid_vertices(total_segments(scaled_segments(nu, f)), total_segments(scaled_segments(nv, f))) <= budget;
    });
    plan.u_segments = scaled_segments(nu, plan.scale);
    plan.v_segments = scaled_segments(nv, plan.scale);
    plan.us = params_from(s.knots_u, su, plan.u_segments);
    plan.vs = params_from(s.knots_v, sv, plan.v_segments);
  } else {
    const double wu = total_segments(nu), wv = total_segments(nv);
    auto count = [](double f, double w) { return std::max(1.0, std::floor(f * w)); };
    plan.scale = largest_fitting_scale([&](double f) { return grid_vertices(count(f, wu), count(f, wv)) <= budget; });
    plan.us = spread_params(span_ends(s.knots_u, su), nu, static_cast<int>(count(plan.scale, wu)));
    plan.vs = spread_params(span_ends(s.knots_v, sv), nv, static_cast<int>(count(plan.scale, wv)));
    plan.u_segments.clear();
    plan.v_segments.clear();
  }
  plan.report.achieved_chord = measured_chord(s, plan.us, plan.vs);
}

}  // namespace

std::string coarsening_message(const std::string& what, const TessellationReport& r) {
  if (!r.coarsened) return {};
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", r.achieved_chord);
  return what + ": tessellation coarsened to " + std::to_string(r.vertices) +
         " vertices (the tolerance needs at least " + std::to_string(r.wanted_vertices) + "): chord about " + buf +
         " mm instead of " + format_number(r.requested_chord) + " mm";
}

std::vector<std::size_t> share_vertex_budget(std::span<const std::size_t> wanted, std::size_t total,
                                             std::size_t floor) {
  std::vector<std::size_t> out(wanted.begin(), wanted.end());
  auto used = [&](std::size_t cap) {
    double sum = 0.0;
    for (std::size_t w : wanted) sum += static_cast<double>(std::min(w, cap));
    return sum;
  };
  std::size_t hi = 0;
  for (std::size_t w : wanted) hi = std::max(hi, w);
  if (used(hi) <= static_cast<double>(total)) return out;
  std::size_t lo = 0;  // used(lo) <= total < used(hi)
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (used(mid) <= static_cast<double>(total) ? lo : hi) = mid;
  }
  const std::size_t cap = std::max(lo, floor);
  for (std::size_t& w : out) w = std::min(w, cap);
  return out;
}

Polyline tessellate(const NurbsCurve& c, const TessellationTolerance& tol) {
  const std::vector<double> br = breakpoints(c.knots, c.degree);
  const std::size_t spans = br.size() - 1;
  const double budget = static_cast<double>(std::max<std::size_t>(tol.max_vertices, 2));
  std::vector<int> n(spans);
  for (std::size_t s = 0; s < spans; ++s) {
    const double a = br[s], b = br[s + 1];
    double m2 = 0.0, rate = 0.0;
    for (int i = 0; i <= c.degree + 1; ++i) {
      const CurveDerivatives d = derivatives(c, a + (b - a) * i / (c.degree + 1));
      m2 = std::max(m2, glm::length(d.d2));
      const double speed2 = glm::dot(d.d1, d.d1);
      if (speed2 > 0.0) rate = std::max(rate, glm::length(glm::cross(d.d1, d.d2)) / speed2);
    }
    n[s] = segments_for(b - a, m2, rate, tol);
  }
  // Verify the chord at each segment's middle; double where it misses, while
  // the whole polyline stays within the budget.
  bool over = total_segments(n) + 1.0 > budget;
  std::vector<char> verified(spans, 0);
  for (int round = 0; round < 6 && !over; ++round) {
    std::vector<int> proposed = n;
    bool changed = false;
    for (std::size_t s = 0; s < spans; ++s) {
      if (verified[s] || n[s] >= tol.max_segments_per_span) continue;
      const double a = br[s], b = br[s + 1];
      bool ok = true;
      for (int i = 0; i < n[s] && ok; ++i) {
        const double t0 = a + (b - a) * i / n[s], t1 = a + (b - a) * (i + 1) / n[s];
        const Vec3 mid = evaluate(c, 0.5 * (t0 + t1));
        ok = glm::length(mid - 0.5 * (evaluate(c, t0) + evaluate(c, t1))) <= tol.chord;
      }
      if (ok) {
        verified[s] = 1;
      } else {
        proposed[s] = std::min(2 * n[s], tol.max_segments_per_span);
        changed = true;
      }
    }
    if (!changed) break;
    over = total_segments(proposed) + 1.0 > budget;
    n = std::move(proposed);
  }
  Polyline out;
  out.report.requested_chord = out.report.achieved_chord = tol.chord;
  if (!over) {
    for (std::size_t s = 0; s < spans; ++s)
      for (int i = 0; i < n[s]; ++i) out.params.push_back(br[s] + (br[s + 1] - br[s]) * i / n[s]);
    out.params.push_back(br.back());
  } else if (static_cast<double>(spans) + 1.0 <= budget) {
    const double f =
        largest_fitting_scale([&](double f) { return total_segments(scaled_segments(n, f)) + 1.0 <= budget; });
    const std::vector<int> m = scaled_segments(n, f);
    for (std::size_t s = 0; s < spans; ++s)
      for (int i = 0; i < m[s]; ++i) out.params.push_back(br[s] + (br[s + 1] - br[s]) * i / m[s]);
    out.params.push_back(br.back());
  } else {
    out.params = spread_params(br, n, static_cast<int>(budget) - 1);
  }
  out.points.reserve(out.params.size());
  for (double t : out.params) out.points.push_back(evaluate(c, t));
  out.report.vertices = out.report.wanted_vertices = out.points.size();
  if (over) {
    out.report.coarsened = true;
    out.report.wanted_vertices = saturated(total_segments(n) + 1.0);
    double worst = 0.0;
    for (std::size_t k = 0; k + 1 < out.points.size(); ++k)
      worst = std::max(worst, distance_to_segment(evaluate(c, 0.5 * (out.params[k] + out.params[k + 1])), out.points[k],
                                                  out.points[k + 1]));
    out.report.achieved_chord = worst;
  }
  return out;
}

const TessellationReport& report_of(const Tessellated& t) {
  return std::visit([](const auto& x) -> const TessellationReport& { return x.report; }, t);
}

std::vector<Tessellated> tessellate_all(std::span<const Shape> shapes, const TessellationTolerance& tolerance,
                                        const TessellationBudget& budget) {
  auto one = [&](const Shape& shape, std::size_t max_vertices) -> Tessellated {
    TessellationTolerance tol = tolerance;
    tol.max_vertices = max_vertices;
    if (const auto* c = std::get_if<NurbsCurve>(&shape)) return tessellate(*c, tol);
    return tessellate(std::get<NurbsSurface>(shape), tol);
  };
  std::vector<Tessellated> out;
  std::vector<std::size_t> wanted;
  out.reserve(shapes.size());
  for (const Shape& shape : shapes) {
    out.push_back(one(shape, budget.object_vertices));
    wanted.push_back(report_of(out.back()).vertices);
  }
  const std::vector<std::size_t> share = share_vertex_budget(wanted, budget.document_vertices);
  for (std::size_t k = 0; k < shapes.size(); ++k)
    if (share[k] < wanted[k]) {
      const std::size_t needed = report_of(out[k]).wanted_vertices;
      out[k] = one(shapes[k], share[k]);
      std::visit([&](auto& x) { x.report.wanted_vertices = std::max(x.report.wanted_vertices, needed); }, out[k]);
    }
  return out;
}

TessellationPlan plan_tessellation(const NurbsSurface& s, const TessellationTolerance& tol) {
  TessellationPlan plan;
  const std::vector<int> su = nonempty_spans(s.knots_u, s.degree_u), sv = nonempty_spans(s.knots_v, s.degree_v);
  for (int span : su) plan.u_segments.push_back(span_segments(s, Direction::U, span, tol));
  for (int span : sv) plan.v_segments.push_back(span_segments(s, Direction::V, span, tol));
  const double budget = static_cast<double>(std::max<std::size_t>(tol.max_vertices, 4));
  auto over_budget = [&](const std::vector<int>& nu, const std::vector<int>& nv) {
    return grid_vertices(total_segments(nu), total_segments(nv)) > budget;
  };
  bool over = over_budget(plan.u_segments, plan.v_segments);
  // Verify on the evaluated grid and double the spans that miss: the 3D
  // distance of the surface at every cell centre and edge midpoint from the
  // mesh (from its boundary polyline for a boundary edge's midpoint), and the
  // normal turn between neighbouring vertices.
  for (int round = 0; round < 4 && !over; ++round) {
    plan.us = params_from(s.knots_u, su, plan.u_segments);
    plan.vs = params_from(s.knots_v, sv, plan.v_segments);
    // The grid with its cells' mid-lines: even indices are the mesh's
    // vertices, odd ones the edge midpoints and cell centres.
    const std::vector<double> fine_us = with_midpoints(plan.us), fine_vs = with_midpoints(plan.vs);
    std::vector<Vec3> fine(fine_us.size() * fine_vs.size());
    evaluate_grid(s, fine_us, fine_vs, fine);
    const SurfaceGridEvaluator grid(s, plan.us, plan.vs);  // for the normals
    const std::vector<int> row_span = line_to_span(plan.u_segments), col_span = line_to_span(plan.v_segments);
    const int R = static_cast<int>(plan.us.size()), C = static_cast<int>(plan.vs.size()), FC = 2 * C - 1;
    auto at = [&](int fa, int fb) -> const Vec3& { return fine[sz(fa * FC + fb)]; };
    auto vertex = [&](int a, int b) -> const Vec3& { return at(2 * a, 2 * b); };
    auto normal = [&](int a, int b) -> const Vec3& { return grid.normals()[sz(a * C + b)]; };
    // Whether p is farther than the chord from the triangles of the cells
    // [a0, a1] x [b0, b1], and then from those of the ring of cells around
    // them too (a point of a non-uniformly parameterised patch may lie in a
    // neighbouring cell).
    auto off_mesh = [&](const Vec3& p, int a0, int a1, int b0, int b1) {
      for (int ring = 0; ring <= 1; ++ring) {
        double best = std::numeric_limits<double>::infinity();
        for (int a = std::max(a0 - ring, 0); a <= std::min(a1 + ring, R - 2); ++a)
          for (int b = std::max(b0 - ring, 0); b <= std::min(b1 + ring, C - 2); ++b) {
            const Vec3 &p00 = vertex(a, b), &p10 = vertex(a + 1, b), &p01 = vertex(a, b + 1),
                       &p11 = vertex(a + 1, b + 1);
            best = std::min({best, distance_to_triangle(p, p00, p10, p11), distance_to_triangle(p, p00, p11, p01)});
          }
        if (best <= tol.chord) return false;
      }
      return true;
    };
    const double cos_limit = std::cos(tol.angle);
    // Edge midpoints: those along u (row a to a + 1 at column b) measure the
    // u spacing, those along v the v spacing. The midpoint of the chord is a
    // point of the mesh, so a sample that near it needs no more search.
    std::vector<char> u_edge_bad(sz((R - 1) * C), 0), v_edge_bad(sz(R * (C - 1)), 0);
    for (int a = 0; a + 1 < R; ++a)
      for (int b = 0; b < C; ++b) {
        const Vec3& m = at(2 * a + 1, 2 * b);
        const Vec3 &e0 = vertex(a, b), &e1 = vertex(a + 1, b);
        bool bad = glm::length(m - 0.5 * (e0 + e1)) > tol.chord;
        if (bad) bad = b == 0 || b == C - 1 ? distance_to_segment(m, e0, e1) > tol.chord : off_mesh(m, a, a, b - 1, b);
        u_edge_bad[sz(a * C + b)] = bad || glm::dot(normal(a, b), normal(a + 1, b)) < cos_limit;
      }
    for (int a = 0; a < R; ++a)
      for (int b = 0; b + 1 < C; ++b) {
        const Vec3& m = at(2 * a, 2 * b + 1);
        const Vec3 &e0 = vertex(a, b), &e1 = vertex(a, b + 1);
        bool bad = glm::length(m - 0.5 * (e0 + e1)) > tol.chord;
        if (bad) bad = a == 0 || a == R - 1 ? distance_to_segment(m, e0, e1) > tol.chord : off_mesh(m, a - 1, a, b, b);
        v_edge_bad[sz(a * (C - 1) + b)] = bad || glm::dot(normal(a, b), normal(a, b + 1)) < cos_limit;
      }
    std::vector<char> bad_u(plan.u_segments.size(), 0), bad_v(plan.v_segments.size(), 0);
    for (int a = 0; a + 1 < R; ++a)
      for (int b = 0; b < C; ++b)
        if (u_edge_bad[sz(a * C + b)]) bad_u[sz(row_span[sz(a)])] = 1;
    for (int a = 0; a < R; ++a)
      for (int b = 0; b + 1 < C; ++b)
        if (v_edge_bad[sz(a * (C - 1) + b)]) bad_v[sz(col_span[sz(b)])] = 1;
    // Cell centres (the diagonal's midpoint is on the mesh): a miss doubles the
    // direction whose edges of the cell miss too, both where none does (a twist).
    for (int a = 0; a + 1 < R; ++a)
      for (int b = 0; b + 1 < C; ++b) {
        const Vec3& c = at(2 * a + 1, 2 * b + 1);
        if (glm::length(c - 0.5 * (vertex(a, b) + vertex(a + 1, b + 1))) <= tol.chord || !off_mesh(c, a, a, b, b))
          continue;
        const bool u_edges = u_edge_bad[sz(a * C + b)] || u_edge_bad[sz(a * C + b + 1)];
        const bool v_edges = v_edge_bad[sz(a * (C - 1) + b)] || v_edge_bad[sz((a + 1) * (C - 1) + b)];
        if (u_edges || !v_edges) bad_u[sz(row_span[sz(a)])] = 1;
        if (v_edges || !u_edges) bad_v[sz(col_span[sz(b)])] = 1;
      }
    bool changed = false;
    std::vector<int> nu = plan.u_segments, nv = plan.v_segments;
    for (std::size_t k = 0; k < bad_u.size(); ++k)
      if (bad_u[k] && nu[k] < tol.max_segments_per_span)
        nu[k] = std::min(2 * nu[k], tol.max_segments_per_span), changed = true;
    for (std::size_t k = 0; k < bad_v.size(); ++k)
      if (bad_v[k] && nv[k] < tol.max_segments_per_span)
        nv[k] = std::min(2 * nv[k], tol.max_segments_per_span), changed = true;
    if (!changed) break;
    over = over_budget(nu, nv);
    plan.u_segments = std::move(nu);
    plan.v_segments = std::move(nv);
  }
  plan.report.requested_chord = plan.report.achieved_chord = tol.chord;
  if (over) {
    coarsen(s, su, sv, budget, plan);
  } else {
    plan.us = params_from(s.knots_u, su, plan.u_segments);
    plan.vs = params_from(s.knots_v, sv, plan.v_segments);
  }
  plan.report.vertices = plan.us.size() * plan.vs.size();
  if (!over) plan.report.wanted_vertices = plan.report.vertices;
  return plan;
}

SurfaceMesh tessellate(const NurbsSurface& s, const TessellationTolerance& tol) {
  SurfaceTessellator t(s, tol);
  return t.mesh();
}

SurfaceTessellator::SurfaceTessellator(NurbsSurface surface, TessellationTolerance tolerance)
    : tolerance_(tolerance),
      plan_(plan_tessellation(surface, tolerance)),
      grid_(std::move(surface), plan_.us, plan_.vs) {
  build_mesh();
}

void SurfaceTessellator::rebuild(NurbsSurface surface) {
  plan_ = plan_tessellation(surface, tolerance_);
  grid_ = SurfaceGridEvaluator(std::move(surface), plan_.us, plan_.vs);
  build_mesh();
}

void SurfaceTessellator::build_mesh() {
  mesh_.rows = grid_.rows();
  mesh_.columns = grid_.columns();
  mesh_.positions.resize(sz(mesh_.rows * mesh_.columns));
  mesh_.normals.resize(mesh_.positions.size());
  mesh_.uvs.resize(mesh_.positions.size());
  for (int a = 0; a < mesh_.rows; ++a)
    for (int b = 0; b < mesh_.columns; ++b) mesh_.uvs[sz(a * mesh_.columns + b)] = {plan_.us[sz(a)], plan_.vs[sz(b)]};
  copy_vertices({0, mesh_.rows, 0, mesh_.columns});
  build_indices(mesh_);
  mesh_.report = plan_.report;
}

void SurfaceTessellator::copy_vertices(const GridRect& rect) {
  for (int a = rect.row_begin; a < rect.row_end; ++a)
    for (int b = rect.col_begin; b < rect.col_end; ++b) {
      const std::size_t k = sz(a * mesh_.columns + b);
      mesh_.positions[k] = grid_.points()[k];
      mesh_.normals[k] = grid_.normals()[k];
    }
}

SurfaceTessellator::Update SurfaceTessellator::move_control_point(int i, int j, const Vec3& point) {
  NurbsSurface moved = grid_.surface();
  moved.point(i, j) = point;
  // The spans the point influences: knot spans i..i+p along u, j..j+q along v.
  const std::vector<int> su = nonempty_spans(moved.knots_u, moved.degree_u),
                         sv = nonempty_spans(moved.knots_v, moved.degree_v);
  // A coarsened plan compares with the coarsened share of the need; one whose
  // grid lines skip knots is at the budget whatever the need: kept.
  const bool per_span = plan_.u_segments.size() == su.size() && plan_.v_segments.size() == sv.size();
  auto share = [&](int need) {
    return plan_.report.coarsened ? std::max(1, static_cast<int>(std::ceil(plan_.scale * need - 1e-9))) : need;
  };
  bool keep = true;
  for (std::size_t k = 0; k < su.size() && keep && per_span; ++k)
    if (su[k] >= i && su[k] <= i + moved.degree_u) {
      const int need = span_segments(moved, Direction::U, su[k], tolerance_);
      keep = plan_.u_segments[k] >= share(need);
    }
  for (std::size_t k = 0; k < sv.size() && keep && per_span; ++k)
    if (sv[k] >= j && sv[k] <= j + moved.degree_v) {
      const int need = span_segments(moved, Direction::V, sv[k], tolerance_);
      keep = plan_.v_segments[k] >= share(need);
    }
  if (!keep) {
    rebuild(std::move(moved));
    return {true, {0, mesh_.rows, 0, mesh_.columns}};
  }
  const GridRect rect = grid_.set_control_point(i, j, point);
  copy_vertices(rect);
  return {false, rect};
}

}  // namespace spatial::geom
