#include "engine/geom/surface_construct.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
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

// 1/2 the loop integral of x dx over a closed curve (the loop's normal times
// its area, for a planar loop): a polygon through 8 points per knot span, at
// least 64, taken relative to the start so far-off loops lose no digits.
Vec3 vector_area(const NurbsCurve& c) {
  const std::vector<double> br = breakpoints(c.knots, c.degree);
  const int per_span = std::max(8, 64 / std::max(1, static_cast<int>(br.size()) - 1));
  const Vec3 origin = start_point(c);
  Vec3 area(0.0), prev(0.0);
  for (std::size_t s = 0; s + 1 < br.size(); ++s)
    for (int i = 1; i <= per_span; ++i) {
      const Vec3 p = evaluate(c, br[s] + (br[s + 1] - br[s]) * i / per_span) - origin;
      area += glm::cross(prev, p);
      prev = p;
    }
  return 0.5 * area;  // the closing edge (back to the start) adds nothing: prev x 0
}

// Sum of distances between a and b matched at 33 evenly spread parameters,
// b run backwards if asked.
double match_cost(const NurbsCurve& a, const NurbsCurve& b, bool backwards) {
  constexpr int kSamples = 32;
  const Domain da = a.domain(), db = b.domain();
  double sum = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples, tb = backwards ? 1.0 - t : t;
    sum += glm::length(evaluate(a, da.lo + (da.hi - da.lo) * t) - evaluate(b, db.lo + (db.hi - db.lo) * tb));
  }
  return sum;
}

// The ruled surface of two curves as given (the Coons patch's parts, whose
// directions the chaining fixed).
NurbsSurface ruled_as_given(const NurbsCurve& a, const NurbsCurve& b) {
  const NurbsCurve pair[] = {a, b};
  std::vector<HomogeneousCurve> h = make_compatible(pair);
  return surface_from_rows(h[0], {0.0, 0.0, 1.0, 1.0}, 1, {h[0].points, h[1].points});
}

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

bool is_closed(const NurbsCurve& curve) {
  const double size = control_box(curve).diagonal();
  return size > 0.0 && glm::length(end_point(curve) - start_point(curve)) <= 1e-6 * size;
}

Result<NurbsCurve> move_seam(const NurbsCurve& curve, double u) {
  if (!is_closed(curve))
    return make_error("move_seam: the curve is not closed (its ends are " +
                      mm(glm::length(end_point(curve) - start_point(curve))) + " apart)");
  const Domain d = curve.domain();
  if (u == d.lo || u == d.hi) return curve;
  auto pieces = split(curve, u);  // [lo, u] and [u, hi], clamped
  if (!pieces) return make_error("move_seam: " + pieces.error().message);
  HomogeneousCurve head = to_homogeneous_curve(pieces->second), tail = to_homogeneous_curve(pieces->first);
  const std::size_t p = sz(curve.degree);
  // Same weight on both sides of the joint (scaling a rational curve's
  // homogeneous points leaves it alone), then one point there: the ends agree
  // to rounding (is_closed), their mean is the joint.
  const double scale = head.points.back().w / tail.points.front().w;
  for (Vec4& q : tail.points) q *= scale;
  HomogeneousCurve joined{curve.degree, {}, std::move(head.points)};
  joined.points.back() = 0.5 * (joined.points.back() + tail.points.front());
  joined.points.insert(joined.points.end(), tail.points.begin() + 1, tail.points.end());
  // Knots: the head's without its end, the old seam (hi) `degree` times, the
  // tail's interior and end shifted on by the domain's length.
  joined.knots.assign(head.knots.begin(), head.knots.end() - static_cast<std::ptrdiff_t>(p + 1));
  joined.knots.insert(joined.knots.end(), p, d.hi);
  for (std::size_t i = p + 1; i < tail.knots.size(); ++i) joined.knots.push_back(d.hi + (tail.knots[i] - d.lo));
  return reparameterize(to_nurbs_curve(std::move(joined)), d.lo, d.hi);
}

std::vector<NurbsCurve> orient_sections(std::span<const NurbsCurve> sections) {
  std::vector<NurbsCurve> out;
  if (sections.empty()) return out;
  out.push_back(sections[0]);
  for (std::size_t k = 1; k < sections.size(); ++k) {
    const NurbsCurve& prev = out.back();
    NurbsCurve s = sections[k];
    const bool closed = is_closed(s);
    if (closed) {
      // 1. The seam at the point nearest the predecessor's start; a parameter
      // within rounding of a knot (or an end) is taken as that knot, so no
      // sliver span appears.
      const Domain d = s.domain();
      double u = closest_point(s, start_point(prev)).u;
      const double snap = 1e-9 * (d.hi - d.lo);
      for (double knot : s.knots)
        if (std::abs(knot - u) <= snap) u = knot;
      if (u - d.lo > snap && d.hi - u > snap)
        if (auto moved = move_seam(s, u)) s = std::move(*moved);
    }
    // 2. Winding, for closed sections in roughly parallel planes.
    bool reversed = false, decided = false;
    if (closed && is_closed(prev)) {
      const Vec3 a = vector_area(prev), b = vector_area(s);
      const double la = glm::length(a), lb = glm::length(b);
      if (la > 0.0 && lb > 0.0) {
        const double cos = glm::dot(a, b) / (la * lb);
        if (std::abs(cos) >= 0.5) reversed = cos < 0.0, decided = true;
      }
    }
    // 3. Otherwise the direction that matches the predecessor point by point.
    if (!decided) reversed = match_cost(prev, s, true) < match_cost(prev, s, false);
    out.push_back(reversed ? reverse(s) : std::move(s));
  }
  return out;
}

Result<NurbsSurface> ruled_surface(const NurbsCurve& a, const NurbsCurve& b) {
  const NurbsCurve pair[] = {a, b};
  if (Status s = check_curves(pair, "ruled surface: curve"); !s) return s.error();
  const std::vector<NurbsCurve> oriented = orient_sections(pair);
  return ruled_as_given(oriented[0], oriented[1]);
}

Result<Loft> loft(std::span<const NurbsCurve> sections, const LoftOptions& options) {
  if (sections.size() < 2) return make_error("loft: needs at least 2 sections, got " + std::to_string(sections.size()));
  if (options.degree_v < 1) return make_error("loft: degree_v must be at least 1");
  if (Status s = check_curves(sections, "loft: section"); !s) return s.error();
  const std::vector<NurbsCurve> oriented = orient_sections(sections);
  std::vector<HomogeneousCurve> h = make_compatible(oriented);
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

Result<NurbsSurface> sweep(const NurbsCurve& profile, const NurbsCurve& drawn_path, const SweepOptions& options) {
  const NurbsCurve both[] = {profile, drawn_path};
  if (Status s = check_curves(both, "sweep: curve (0 profile, 1 path)"); !s) return s.error();
  // The path starts at its end nearer the profile (a closed path as drawn).
  const bool turn = !is_closed(drawn_path) && closest_point(profile, end_point(drawn_path)).distance <
                                                  closest_point(profile, start_point(drawn_path)).distance;
  const NurbsCurve path = turn ? reverse(drawn_path) : drawn_path;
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
  // Chain the curves into a loop: loop[0] from A to B, loop[1] B to C,
  // loop[2] C to D, loop[3] D to A. Boundary 0 keeps its direction; of every
  // order and direction of the other three, the one whose worst corner gap is
  // smallest (then the smallest total), the first found on a tie.
  std::array<Vec3, 4> starts, ends;
  for (std::size_t c = 0; c < 4; ++c) starts[c] = start_point(boundaries[c]), ends[c] = end_point(boundaries[c]);
  std::array<int, 4> order{}, best_order{0, 1, 2, 3};
  std::array<bool, 4> flip{}, best_flip{};
  double best_worst = std::numeric_limits<double>::infinity(), best_total = best_worst;
  int worst_corner = 0;  // the corner after loop[worst_corner]
  std::array<int, 3> rest{1, 2, 3};
  do {
    for (int mask = 0; mask < 8; ++mask) {
      order = {0, rest[0], rest[1], rest[2]};
      flip = {false, (mask & 1) != 0, (mask & 2) != 0, (mask & 4) != 0};
      double worst = 0.0, total = 0.0;
      int at = 0;
      for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t a = sz(order[i]), b = sz(order[(i + 1) % 4]);
        const Vec3 tail = flip[i] ? starts[a] : ends[a];
        const Vec3 head = flip[(i + 1) % 4] ? ends[b] : starts[b];
        const double gap = glm::length(head - tail);
        total += gap;
        if (gap > worst) worst = gap, at = static_cast<int>(i);
      }
      if (worst < best_worst || (worst == best_worst && total < best_total))
        best_worst = worst, best_total = total, best_order = order, best_flip = flip, worst_corner = at;
    }
  } while (std::next_permutation(rest.begin(), rest.end()));
  if (!(best_worst <= options.corner_tolerance))
    return make_error(
        "Coons surface: corners do not meet: boundaries " + std::to_string(best_order[sz(worst_corner)]) + " and " +
        std::to_string(best_order[sz((worst_corner + 1) % 4)]) + " miss their common corner by " + mm(best_worst) +
        " (the four chained into the closest loop they make; tolerance " + mm(options.corner_tolerance) + ")");
  std::vector<NurbsCurve> loop;
  for (std::size_t i = 0; i < 4; ++i) {
    const NurbsCurve& c = boundaries[sz(best_order[i])];
    loop.push_back(best_flip[i] ? reverse(c) : c);
  }
  const NurbsCurve& c0 = loop[0];          // v = 0, u from 0 to 1
  const NurbsCurve c1 = reverse(loop[2]);  // v = 1
  const NurbsCurve d0 = reverse(loop[3]);  // u = 0, v from 0 to 1
  const NurbsCurve& d1 = loop[1];          // u = 1
  const NurbsSurface rc = ruled_as_given(c0, c1), rd = ruled_as_given(d0, d1);
  // Corners: averages of the two boundary ends that meet there.
  const Vec3 p00 = 0.5 * (start_point(c0) + start_point(d0)), p10 = 0.5 * (end_point(c0) + start_point(d1));
  const Vec3 p01 = 0.5 * (start_point(c1) + end_point(d0)), p11 = 0.5 * (end_point(c1) + end_point(d1));
  NurbsSurface bilinear = make_clamped_surface(1, 1, 2, 2, {p00, p01, p10, p11});
  std::vector<NurbsSurface> parts{rc, swap_uv(rd), bilinear};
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
