#include "engine/geom/surface_construct.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/geom/curve_edit.h"
#include "engine/geom/curve_query.h"

namespace spatial::geom {

namespace {

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g mm", v);
  return buf;
}

Status check_curves(std::span<const NurbsCurve> curves, const char* what) {
  for (std::size_t i = 0; i < curves.size(); ++i)
    if (Status s = validate(curves[i], std::string(what) + " " + std::to_string(i)); !s) return s;
  return {};
}

// Interpolates K rows of homogeneous points (rows[k] all of length L) at the
// parameters v with degree q: returns the knots and K rows of control points.
Result<std::pair<std::vector<double>, std::vector<std::vector<Vec4>>>> interpolate_rows(
    const std::vector<std::vector<Vec4>>& rows, std::span<const double> v, int q) {
  const int K = static_cast<int>(rows.size());
  const int L = static_cast<int>(rows.front().size());
  std::vector<double> V = averaging_knots(v, q);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(K, K);
  std::vector<double> basis(sz(q + 1));
  for (int k = 0; k < K; ++k) {
    const int span = find_span(V, q, v[sz(k)]);
    basis_functions(V, q, span, v[sz(k)], basis);
    for (int j = 0; j <= q; ++j) A(k, span - q + j) = basis[sz(j)];
  }
  Eigen::MatrixXd B(K, 4 * L);
  for (int k = 0; k < K; ++k)
    for (int l = 0; l < L; ++l)
      for (int c = 0; c < 4; ++c) B(k, 4 * l + c) = rows[sz(k)][sz(l)][c];
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  if (!lu.isInvertible()) return make_error("the skinning system is singular (sections too close together)");
  const Eigen::MatrixXd X = lu.solve(B);
  std::vector<std::vector<Vec4>> out(sz(K), std::vector<Vec4>(sz(L)));
  for (int k = 0; k < K; ++k)
    for (int l = 0; l < L; ++l)
      out[sz(k)][sz(l)] = Vec4(X(k, 4 * l), X(k, 4 * l + 1), X(k, 4 * l + 2), X(k, 4 * l + 3));
  return std::pair{std::move(V), std::move(out)};
}

// A surface whose rows (index along v) are the given compatible curves'
// control points: points[i][j] = rows[j][i].
NurbsSurface surface_from_rows(const HomogeneousCurve& u_curve, std::vector<double> knots_v, int degree_v,
                               const std::vector<std::vector<Vec4>>& rows) {
  NurbsSurface s;
  s.degree_u = u_curve.degree;
  s.knots_u = u_curve.knots;
  s.count_u = static_cast<int>(rows.front().size());
  s.degree_v = degree_v;
  s.knots_v = std::move(knots_v);
  s.count_v = static_cast<int>(rows.size());
  std::vector<Vec4> pw(sz(s.count_u * s.count_v));
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 0; j < s.count_v; ++j) pw[s.index(i, j)] = rows[sz(j)][sz(i)];
  set_homogeneous_points(s, pw);
  return s;
}

Vec3 start_point(const NurbsCurve& c) { return evaluate(c, c.domain().lo); }
Vec3 end_point(const NurbsCurve& c) { return evaluate(c, c.domain().hi); }

// Brings surfaces to common degrees and knots in both directions (all domains [0, 1]).
void make_surfaces_compatible(std::vector<NurbsSurface>& surfaces) {
  for (Direction dir : {Direction::U, Direction::V}) {
    int degree = 1;
    for (const NurbsSurface& s : surfaces) degree = std::max(degree, dir == Direction::U ? s.degree_u : s.degree_v);
    for (NurbsSurface& s : surfaces)
      s = elevate_degree(s, dir, degree - (dir == Direction::U ? s.degree_u : s.degree_v));
    std::vector<std::span<const double>> all;
    for (const NurbsSurface& s : surfaces) all.emplace_back(dir == Direction::U ? s.knots_u : s.knots_v);
    const std::vector<KnotMultiplicity> merged = merge_knots(all);
    for (NurbsSurface& s : surfaces) {
      const std::vector<double> missing = knots_to_insert(dir == Direction::U ? s.knots_u : s.knots_v, merged);
      s = refine_knots(s, dir, missing);
    }
  }
}

}  // namespace

Result<NurbsSurface> ruled_surface(const NurbsCurve& a, const NurbsCurve& b) {
  const NurbsCurve pair[] = {a, b};
  if (Status s = check_curves(pair, "ruled surface: curve"); !s) return s.error();
  std::vector<HomogeneousCurve> h = make_compatible(pair);
  return surface_from_rows(h[0], {0.0, 0.0, 1.0, 1.0}, 1, {h[0].points, h[1].points});
}

Result<Loft> loft(std::span<const NurbsCurve> sections, const LoftOptions& options) {
  if (sections.size() < 2) return make_error("loft: needs at least 2 sections, got " + std::to_string(sections.size()));
  if (options.degree_v < 1) return make_error("loft: degree_v must be at least 1");
  if (Status s = check_curves(sections, "loft: section"); !s) return s.error();
  std::vector<HomogeneousCurve> h = make_compatible(sections);
  const int K = static_cast<int>(h.size());
  const int L = static_cast<int>(h.front().points.size());
  // v parameters: the average over control-point columns of the chord
  // distances between consecutive sections (The NURBS Book eq. 10.8).
  std::vector<double> v(sz(K), 0.0);
  for (int l = 0; l < L; ++l) {
    std::vector<double> d(sz(K), 0.0);
    double total = 0.0;
    for (int k = 1; k < K; ++k) {
      d[sz(k)] = glm::length(from_homogeneous(h[sz(k)].points[sz(l)]) - from_homogeneous(h[sz(k - 1)].points[sz(l)]));
      total += d[sz(k)];
    }
    if (total == 0.0) continue;
    double acc = 0.0;
    for (int k = 1; k < K; ++k) acc += d[sz(k)], v[sz(k)] += acc / total / L;
  }
  for (int k = 1; k < K; ++k)
    if (!(v[sz(k)] > v[sz(k - 1)]))
      return make_error("loft: sections " + std::to_string(k - 1) + " and " + std::to_string(k) + " coincide");
  v.back() = 1.0;
  std::vector<std::vector<Vec4>> rows;
  for (const HomogeneousCurve& c : h) rows.push_back(c.points);
  const int q = std::min(options.degree_v, K - 1);
  auto solved = interpolate_rows(rows, v, q);
  if (!solved) return make_error("loft: " + solved.error().message);
  return Loft{surface_from_rows(h[0], std::move(solved->first), q, solved->second), v};
}

std::vector<Frame> rotation_minimizing_frames(const NurbsCurve& path, std::span<const double> params,
                                              const Vec3& first_normal) {
  std::vector<Frame> frames;
  frames.reserve(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    const CurveDerivatives d = derivatives(path, params[i]);
    Frame f;
    f.origin = d.point;
    f.tangent = glm::normalize(d.d1);
    if (i == 0) {
      f.normal = glm::normalize(first_normal - glm::dot(first_normal, f.tangent) * f.tangent);
    } else {
      // Double reflection: reflect the previous frame in the bisecting plane of
      // the chord, then in the plane that maps the reflected tangent onto the new one.
      const Frame& prev = frames.back();
      const Vec3 v1 = f.origin - prev.origin;
      const double c1 = glm::dot(v1, v1);
      Vec3 rl = prev.normal, tl = prev.tangent;
      if (c1 > 0.0) {
        rl = prev.normal - (2.0 / c1) * glm::dot(v1, prev.normal) * v1;
        tl = prev.tangent - (2.0 / c1) * glm::dot(v1, prev.tangent) * v1;
      }
      const Vec3 v2 = f.tangent - tl;
      const double c2 = glm::dot(v2, v2);
      f.normal = c2 > 0.0 ? rl - (2.0 / c2) * glm::dot(v2, rl) * v2 : rl;
      f.normal = glm::normalize(f.normal - glm::dot(f.normal, f.tangent) * f.tangent);
    }
    f.binormal = glm::cross(f.tangent, f.normal);
    frames.push_back(f);
  }
  return frames;
}

Result<NurbsSurface> sweep(const NurbsCurve& profile, const NurbsCurve& path, const SweepOptions& options) {
  const NurbsCurve both[] = {profile, path};
  if (Status s = check_curves(both, "sweep: curve (0 profile, 1 path)"); !s) return s.error();
  const std::vector<double> br = breakpoints(path.knots, path.degree);
  const int spans = static_cast<int>(br.size()) - 1;
  const int K = options.sections > 0 ? std::max(options.sections, 2) : std::clamp(4 * spans * path.degree, 8, 256);
  const Domain dom = path.domain();
  std::vector<double> t(sz(K)), v(sz(K));
  for (int k = 0; k < K; ++k) {
    v[sz(k)] = static_cast<double>(k) / (K - 1);
    t[sz(k)] = dom.lo + (dom.hi - dom.lo) * v[sz(k)];
  }
  t.back() = dom.hi;
  for (double u : t)
    if (glm::length(derivatives(path, u).d1) == 0.0)
      return make_error("sweep: the path's tangent vanishes (a cusp or a repeated control point)");
  // Any normal at the start works: frames are carried relative to it.
  const Vec3 t0 = glm::normalize(derivatives(path, t[0]).d1);
  const Vec3 helper = std::abs(t0.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const std::vector<Frame> frames = rotation_minimizing_frames(path, t, glm::cross(t0, helper));
  auto frame_matrix = [](const Frame& f) {
    Mat4 m(1.0);
    m[0] = Vec4(f.tangent, 0.0);
    m[1] = Vec4(f.normal, 0.0);
    m[2] = Vec4(f.binormal, 0.0);
    m[3] = Vec4(f.origin, 1.0);
    return m;
  };
  const Mat4 to_local = glm::inverse(frame_matrix(frames[0]));
  const NurbsCurve clamped = reparameterize(clamp_ends(profile), 0.0, 1.0);
  std::vector<std::vector<Vec4>> rows;
  for (const Frame& f : frames) rows.push_back(homogeneous_points(transform(clamped, frame_matrix(f) * to_local)));
  auto solved = interpolate_rows(rows, v, std::min(3, K - 1));
  if (!solved) return make_error("sweep: " + solved.error().message);
  return surface_from_rows(to_homogeneous_curve(clamped), std::move(solved->first), std::min(3, K - 1), solved->second);
}

Result<NurbsSurface> t_type_surface(const NurbsCurve& profile, const NurbsCurve& rail, const TTypeOptions& options) {
  const NurbsCurve both[] = {profile, rail};
  if (Status s = check_curves(both, "T-type surface: curve (0 profile, 1 rail)"); !s) return s.error();
  // Exact when at most one curve is rational: with a rational profile,
  // S = sum_ij w_i N_i M_j (P_i + R_j - X) / sum_i w_i N_i, i.e. weights w_i
  // on every row (and likewise for a rational rail). Two rational curves
  // would need a product of denominators, which no single NURBS has.
  if (profile.rational() && rail.rational())
    return make_error(
        "T-type surface: the profile and the rail are both rational; at most one may be (convert one first)");
  // The crossing: the best of sampled profile points projected on the rail,
  // then alternating projections.
  const Domain dp = profile.domain();
  double best_u = dp.lo, best = 1e300;
  for (int k = 0; k <= 64; ++k) {
    const double u = dp.lo + (dp.hi - dp.lo) * k / 64.0;
    const CurvePoint c = closest_point(rail, evaluate(profile, u));
    if (c.distance < best) best = c.distance, best_u = u;
  }
  double u = best_u;
  CurvePoint on_rail = closest_point(rail, evaluate(profile, u));
  for (int it = 0; it < 30; ++it) {
    const CurvePoint on_profile = closest_point(profile, on_rail.point);
    const CurvePoint next = closest_point(rail, on_profile.point);
    const bool done = std::abs(on_profile.u - u) <= 1e-14 * std::max(1.0, std::abs(u));
    u = on_profile.u;
    on_rail = next;
    if (done) break;
  }
  const double gap = glm::length(evaluate(profile, u) - on_rail.point);
  if (gap > options.crossing_tolerance)
    return make_error("T-type surface: the profile and the rail do not cross (closest " + mm(gap) +
                      " apart, tolerance " + mm(options.crossing_tolerance) + ")");
  const Vec3 x = on_rail.point;
  NurbsSurface s;
  s.degree_u = profile.degree;
  s.degree_v = rail.degree;
  s.knots_u = profile.knots;
  s.knots_v = rail.knots;
  s.count_u = profile.count();
  s.count_v = rail.count();
  s.points.resize(sz(s.count_u * s.count_v));
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 0; j < s.count_v; ++j) s.point(i, j) = profile.points[sz(i)] + rail.points[sz(j)] - x;
  if (profile.rational() || rail.rational()) {
    s.weights.resize(s.points.size());
    for (int i = 0; i < s.count_u; ++i)
      for (int j = 0; j < s.count_v; ++j) s.weights[s.index(i, j)] = profile.weight(i) * rail.weight(j);
  }
  return s;
}

Result<NurbsSurface> coons_surface(std::span<const NurbsCurve> boundaries, const CoonsOptions& options) {
  if (boundaries.size() != 4)
    return make_error("Coons surface: needs 4 boundary curves, got " + std::to_string(boundaries.size()));
  if (Status s = check_curves(boundaries, "Coons surface: boundary"); !s) return s.error();
  for (std::size_t i = 0; i < 4; ++i)
    if (boundaries[i].rational())
      return make_error("Coons surface: boundary " + std::to_string(i) +
                        " is rational (only non-rational boundaries are supported)");
  // Chain the curves end to end: loop[0] from A to B, loop[1] B to C, loop[2] C to D, loop[3] D to A.
  std::vector<NurbsCurve> loop{boundaries[0]};
  std::vector<int> used{0};
  for (int step = 1; step < 4; ++step) {
    const Vec3 tail = end_point(loop.back());
    int pick = -1;
    bool flip = false;
    double gap = 1e300;
    for (int c = 0; c < 4; ++c) {
      if (std::find(used.begin(), used.end(), c) != used.end()) continue;
      const double ds = glm::length(start_point(boundaries[sz(c)]) - tail);
      const double de = glm::length(end_point(boundaries[sz(c)]) - tail);
      if (std::min(ds, de) < gap) gap = std::min(ds, de), pick = c, flip = de < ds;
    }
    if (gap > options.corner_tolerance)
      return make_error("Coons surface: corners do not meet: the end of boundary " + std::to_string(used.back()) +
                        " is " + mm(gap) + " from the nearest free end (tolerance " + mm(options.corner_tolerance) +
                        ")");
    used.push_back(pick);
    loop.push_back(flip ? reverse(boundaries[sz(pick)]) : boundaries[sz(pick)]);
  }
  const double closing = glm::length(end_point(loop[3]) - start_point(loop[0]));
  if (closing > options.corner_tolerance)
    return make_error("Coons surface: corners do not meet: boundary " + std::to_string(used[3]) + " ends " +
                      mm(closing) + " from the start of boundary " + std::to_string(used[0]) + " (tolerance " +
                      mm(options.corner_tolerance) + ")");
  const NurbsCurve& c0 = loop[0];          // v = 0, u from 0 to 1
  const NurbsCurve c1 = reverse(loop[2]);  // v = 1
  const NurbsCurve d0 = reverse(loop[3]);  // u = 0, v from 0 to 1
  const NurbsCurve& d1 = loop[1];          // u = 1
  auto rc = ruled_surface(c0, c1);
  auto rd = ruled_surface(d0, d1);
  if (!rc || !rd) return make_error("Coons surface: " + (!rc ? rc.error().message : rd.error().message));
  // Corners: averages of the two boundary ends that meet there.
  const Vec3 p00 = 0.5 * (start_point(c0) + start_point(d0)), p10 = 0.5 * (end_point(c0) + start_point(d1));
  const Vec3 p01 = 0.5 * (start_point(c1) + end_point(d0)), p11 = 0.5 * (end_point(c1) + end_point(d1));
  NurbsSurface bilinear = make_clamped_surface(1, 1, 2, 2, {p00, p01, p10, p11});
  std::vector<NurbsSurface> parts{*rc, swap_uv(*rd), bilinear};
  make_surfaces_compatible(parts);
  NurbsSurface out = parts[0];
  for (std::size_t k = 0; k < out.points.size(); ++k)
    out.points[k] = parts[0].points[k] + parts[1].points[k] - parts[2].points[k];
  return out;
}

Result<NurbsSurface> extrude(const NurbsCurve& curve, const Vec3& offset) {
  if (Status s = validate(curve, "extrude: curve"); !s) return s.error();
  if (!(glm::length(offset) > 0.0) || !std::isfinite(glm::length(offset)))
    return make_error("extrude: the offset must be a finite non-zero vector");
  NurbsSurface s;
  s.degree_u = curve.degree;
  s.knots_u = curve.knots;
  s.count_u = curve.count();
  s.degree_v = 1;
  s.knots_v = {0.0, 0.0, 1.0, 1.0};
  s.count_v = 2;
  s.points.resize(sz(2 * s.count_u));
  if (curve.rational()) s.weights.resize(s.points.size());
  for (int i = 0; i < s.count_u; ++i) {
    s.point(i, 0) = curve.points[sz(i)];
    s.point(i, 1) = curve.points[sz(i)] + offset;
    if (curve.rational()) s.weights[s.index(i, 0)] = s.weights[s.index(i, 1)] = curve.weight(i);
  }
  return s;
}

}  // namespace spatial::geom
