#include "engine/geom/tessellate.h"

#include <algorithm>
#include <cmath>

#include "engine/geom/curve_query.h"

namespace spatial::geom {

namespace {

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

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

// Estimate of the normal part of S_uu (dir U) over knot span s for a
// non-rational surface: the second-derivative control points of the span
// (The NURBS Book eq. 3.8 applied twice; by the convex hull property they
// bound S_uu) projected on the control net's local normal. Only the normal
// part bends the surface away from its triangles; stretching within the
// surface (a non-uniform parameterisation of a flat patch) costs nothing.
double second_derivative_bound(const NurbsSurface& s, Direction dir, int span) {
  const bool u_dir = dir == Direction::U;
  const int p = u_dir ? s.degree_u : s.degree_v;
  if (p < 2) return 0.0;
  const std::vector<double>& U = u_dir ? s.knots_u : s.knots_v;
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
  double worst = 0.0;
  for (int line = 0; line < lines; ++line) {
    Vec3 d1[17];
    for (int k = span - p; k <= span - 1; ++k) {
      const double du = U[sz(k + p + 1)] - U[sz(k + 1)];
      d1[k - (span - p)] = du > 0.0 ? double(p) * (P(k + 1, line) - P(k, line)) / du : Vec3(0.0);
    }
    for (int k = span - p; k <= span - 2; ++k) {
      const double du = U[sz(k + p + 1)] - U[sz(k + 2)];
      if (du <= 0.0) continue;
      const Vec3 d2 = double(p - 1) * (d1[k + 1 - (span - p)] - d1[k - (span - p)]) / du;
      const Vec3 n = net_normal(k + 1, line);
      worst = std::max(worst, lines > 1 && n != Vec3(0.0) ? std::abs(glm::dot(d2, n)) : glm::length(d2));
    }
  }
  return worst;
}

// Sampled |S_tt| and tangent turn rate |S_t x S_tt| / |S_t|^2 over a span (rational surfaces).
std::pair<double, double> sampled_rates(const NurbsSurface& s, Direction dir, double a, double b) {
  const bool u_dir = dir == Direction::U;
  const int p = u_dir ? s.degree_u : s.degree_v;
  const std::vector<double> other = breakpoints(u_dir ? s.knots_v : s.knots_u, u_dir ? s.degree_v : s.degree_u);
  const int q = u_dir ? s.degree_v : s.degree_u;
  std::vector<double> cross_params;
  for (std::size_t k = 0; k + 1 < other.size(); ++k)
    for (int i = 0; i <= q; ++i) cross_params.push_back(other[k] + (other[k + 1] - other[k]) * i / (q + 1));
  cross_params.push_back(other.back());
  double m2 = 0.0, rate = 0.0, max_speed2 = 0.0;
  std::vector<std::pair<Vec3, Vec3>> samples;
  for (int i = 0; i <= p + 1; ++i) {
    const double t = a + (b - a) * i / (p + 1);
    for (double c : cross_params) {
      const SurfaceDerivatives d = u_dir ? derivatives(s, t, c) : derivatives(s, c, t);
      const Vec3 n = d.normal();
      const Vec3 stt = u_dir ? d.duu : d.dvv;
      // Only the normal part of S_tt bends the surface away from its triangles.
      samples.emplace_back(u_dir ? d.du : d.dv, n != Vec3(0.0) ? glm::dot(stt, n) * n : stt);
      max_speed2 = std::max(max_speed2, glm::dot(samples.back().first, samples.back().first));
    }
  }
  for (const auto& [st, stt] : samples) {
    m2 = std::max(m2, glm::length(stt));
    // The turn rate is meaningless where the iso-line collapses (a pole).
    const double speed2 = glm::dot(st, st);
    if (speed2 > 1e-4 * max_speed2) rate = std::max(rate, glm::length(glm::cross(st, stt)) / speed2);
  }
  return {m2, rate};
}

int span_segments(const NurbsSurface& s, Direction dir, int span, const TessellationTolerance& tol) {
  const std::vector<double>& U = dir == Direction::U ? s.knots_u : s.knots_v;
  const double a = U[sz(span)], b = U[sz(span + 1)];
  // Half the chord tolerance per direction: the two directions add up in a cell.
  TessellationTolerance half = tol;
  half.chord = 0.5 * tol.chord;
  if (!s.rational()) return segments_for(b - a, second_derivative_bound(s, dir, span), 0.0, half);
  const auto [m2, rate] = sampled_rates(s, dir, a, b);
  return segments_for(b - a, m2, rate, half);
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

}  // namespace

Polyline tessellate(const NurbsCurve& c, const TessellationTolerance& tol) {
  const std::vector<double> br = breakpoints(c.knots, c.degree);
  Polyline out;
  for (std::size_t s = 0; s + 1 < br.size(); ++s) {
    const double a = br[s], b = br[s + 1];
    double m2 = 0.0, rate = 0.0;
    for (int i = 0; i <= c.degree + 1; ++i) {
      const CurveDerivatives d = derivatives(c, a + (b - a) * i / (c.degree + 1));
      m2 = std::max(m2, glm::length(d.d2));
      const double speed2 = glm::dot(d.d1, d.d1);
      if (speed2 > 0.0) rate = std::max(rate, glm::length(glm::cross(d.d1, d.d2)) / speed2);
    }
    int n = segments_for(b - a, m2, rate, tol);
    // Verify the chord at each segment's middle; double where it misses.
    for (int round = 0; round < 6 && n < tol.max_segments_per_span; ++round) {
      bool ok = true;
      for (int i = 0; i < n && ok; ++i) {
        const double t0 = a + (b - a) * i / n, t1 = a + (b - a) * (i + 1) / n;
        const Vec3 mid = evaluate(c, 0.5 * (t0 + t1));
        ok = glm::length(mid - 0.5 * (evaluate(c, t0) + evaluate(c, t1))) <= tol.chord;
      }
      if (ok) break;
      n = std::min(2 * n, tol.max_segments_per_span);
    }
    for (int i = 0; i < n; ++i) {
      const double t = a + (b - a) * i / n;
      out.params.push_back(t);
      out.points.push_back(evaluate(c, t));
    }
  }
  out.params.push_back(br.back());
  out.points.push_back(evaluate(c, br.back()));
  return out;
}

TessellationPlan plan_tessellation(const NurbsSurface& s, const TessellationTolerance& tol) {
  TessellationPlan plan;
  const std::vector<int> su = nonempty_spans(s.knots_u, s.degree_u), sv = nonempty_spans(s.knots_v, s.degree_v);
  for (int span : su) plan.u_segments.push_back(span_segments(s, Direction::U, span, tol));
  for (int span : sv) plan.v_segments.push_back(span_segments(s, Direction::V, span, tol));
  // Verify on the evaluated grid (cell centres against the diagonal, normal
  // turn between neighbours) and double the spans that miss.
  for (int round = 0; round < 4; ++round) {
    plan.us = params_from(s.knots_u, su, plan.u_segments);
    plan.vs = params_from(s.knots_v, sv, plan.v_segments);
    const SurfaceGridEvaluator grid(s, plan.us, plan.vs);
    const std::vector<int> row_span = line_to_span(plan.u_segments), col_span = line_to_span(plan.v_segments);
    std::vector<char> bad_u(plan.u_segments.size(), 0), bad_v(plan.v_segments.size(), 0);
    const int R = grid.rows(), C = grid.columns();
    const double cos_limit = std::cos(tol.angle);
    for (int a = 0; a + 1 < R; ++a)
      for (int b = 0; b + 1 < C; ++b) {
        const std::size_t i00 = sz(a * C + b), i11 = sz((a + 1) * C + b + 1);
        const Vec3 centre =
            evaluate(s, 0.5 * (plan.us[sz(a)] + plan.us[sz(a + 1)]), 0.5 * (plan.vs[sz(b)] + plan.vs[sz(b + 1)]));
        // Distance of the surface from the cell's triangles, measured along the
        // cell normal (in-plane offsets of a non-uniform parameterisation do not count).
        const Vec3 p00 = grid.points()[i00], p11 = grid.points()[i11];
        const Vec3 p10 = grid.points()[sz((a + 1) * C + b)], p01 = grid.points()[sz(a * C + b + 1)];
        const Vec3 cell_normal = glm::cross(p11 - p00, p01 - p10);
        const double cn = glm::length(cell_normal);
        const Vec3 off = centre - 0.5 * (p00 + p11);
        const bool chord_bad = (cn > 0.0 ? std::abs(glm::dot(off, cell_normal / cn)) : glm::length(off)) > tol.chord;
        const bool u_turn = glm::dot(grid.normals()[i00], grid.normals()[sz((a + 1) * C + b)]) < cos_limit;
        const bool v_turn = glm::dot(grid.normals()[i00], grid.normals()[sz(a * C + b + 1)]) < cos_limit;
        if (chord_bad || u_turn) bad_u[sz(row_span[sz(a)])] = 1;
        if (chord_bad || v_turn) bad_v[sz(col_span[sz(b)])] = 1;
      }
    bool changed = false;
    for (std::size_t k = 0; k < bad_u.size(); ++k)
      if (bad_u[k] && plan.u_segments[k] < tol.max_segments_per_span)
        plan.u_segments[k] = std::min(2 * plan.u_segments[k], tol.max_segments_per_span), changed = true;
    for (std::size_t k = 0; k < bad_v.size(); ++k)
      if (bad_v[k] && plan.v_segments[k] < tol.max_segments_per_span)
        plan.v_segments[k] = std::min(2 * plan.v_segments[k], tol.max_segments_per_span), changed = true;
    if (!changed) break;
  }
  plan.us = params_from(s.knots_u, su, plan.u_segments);
  plan.vs = params_from(s.knots_v, sv, plan.v_segments);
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
  bool keep = true;
  for (std::size_t k = 0; k < su.size() && keep; ++k)
    if (su[k] >= i && su[k] <= i + moved.degree_u) {
      const int need = span_segments(moved, Direction::U, su[k], tolerance_);
      keep = plan_.u_segments[k] >= need;
    }
  for (std::size_t k = 0; k < sv.size() && keep; ++k)
    if (sv[k] >= j && sv[k] <= j + moved.degree_v) {
      const int need = span_segments(moved, Direction::V, sv[k], tolerance_);
      keep = plan_.v_segments[k] >= need;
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
