#pragma once
// Surfaces from curves (Clean Up mode's surface functions). Each returns a
// NurbsSurface or an error that says why the curves cannot make it. u runs
// along the input curves, v across them, unless stated otherwise.
//
// Every construction orients its curves before building, so a curve drawn
// "the other way" (or a closed one started elsewhere) gives the same surface
// as a consistent one, never a folded bow-tie. The rules, deterministic, the
// first curve always kept as given (it decides the surface's u direction and
// so which side its normals face):
// - loft and ruled: orient_sections() below (each section like its
//   predecessor; closed sections also get their seams aligned);
// - sweep: the path is turned round when the profile is nearer its end than
//   its start; the profile keeps its direction;
// - Coons: the four boundaries are chained into the loop whose worst corner
//   gap is smallest, over every order and direction;
// - T-type: nothing to orient (a tensor product of the two curves: reversing
//   either only reverses a parameter, it cannot fold the patch).
#include <array>
#include <span>

#include "engine/core/result.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::geom {

// The surface (1-v) a(u) + v b(u), exact for rational curves (degree 1 in v),
// b oriented like a first (orient_sections).
Result<NurbsSurface> ruled_surface(const NurbsCurve& a, const NurbsCurve& b);

struct LoftOptions {
  int degree_v = 3;  // lowered when there are fewer sections
};
// Skinning (The NURBS Book 10.3): the sections are oriented (orient_sections,
// in the given order: the order is the designer's), made compatible (degree
// elevation, knot merging), then each control-point column is interpolated
// across the sections at averaged chord-length parameters. The surface passes
// through every section exactly: S(u, v_k) = section_k(u) with v_k = section_params()[k].
struct Loft {
  NurbsSurface surface;
  std::vector<double> section_params;
};
Result<Loft> loft(std::span<const NurbsCurve> sections, const LoftOptions& options = {});

struct SweepOptions {
  int sections = 0;  // profile copies placed along the path; 0 chooses from the path's spans
};
// The profile (as placed at the path's start) carried along the path by
// rotation-minimising frames (the double-reflection method of Wang et al.
// 2008), then skinned: exact at every placed section, and for a straight path
// exact everywhere. The path's start is its end nearer the profile (the path
// is reversed when the profile is strictly nearer its end), so a path drawn
// from the far end carries the profile from where it is; v = 0 is the profile.
Result<NurbsSurface> sweep(const NurbsCurve& profile, const NurbsCurve& path, const SweepOptions& options = {});

struct TTypeOptions {
  double crossing_tolerance = 2.0;  // mm: how close profile and rail must come
};
// The paper's T-type surface: the profile slid along a rail that crosses it,
// S(u, v) = profile(u) + rail(v) - X, X the crossing point on the rail (so
// S(u, v0) is the profile itself). Exact (a tensor product of the two control
// polygons); at most one of the two curves may be rational.
Result<NurbsSurface> t_type_surface(const NurbsCurve& profile, const NurbsCurve& rail,
                                    const TTypeOptions& options = {});

struct CoonsOptions {
  double corner_tolerance = 0.5;  // mm: how far boundary ends may miss each other
};
// The bilinearly blended Coons patch of four boundary curves forming a loop,
// given in any order and direction (as clicked): boundary 0, in its own
// direction, becomes v = 0; the other three are chained on in the order and
// directions (of the 3! x 2^3) whose largest corner gap is smallest, ties to
// the first found, so a short boundary or ends near several corners cannot
// mislead the chaining. If that gap exceeds corner_tolerance the error names
// it in mm and the boundaries it separates. The result interpolates all four
// boundaries (corners where two ends miss each other are averaged).
// Non-rational boundaries only.
Result<NurbsSurface> coons_surface(std::span<const NurbsCurve> boundaries, const CoonsOptions& options = {});

// The curve swept straight along `offset`: S(u, v) = c(u) + v * offset, exact.
Result<NurbsSurface> extrude(const NurbsCurve& curve, const Vec3& offset);

// --- Orienting the inputs -------------------------------------------------

// Whether the curve ends where it starts: |C(lo) - C(hi)| <= 1e-6 x the
// diagonal of its control points' box (rounding level, not a sketching
// tolerance: a hand-drawn loop with a visible gap stays open).
bool is_closed(const NurbsCurve& curve);

// A closed curve started at parameter u instead: the same points in the same
// order, C'(t) = C(u + t - lo) wrapping round, on the same domain. Exact (split
// at u by knot insertion, the two pieces joined the other way round at the
// old seam, which becomes an interior knot of multiplicity degree; a rational
// piece's weights are scaled to match at the joint, which leaves its shape
// alone). u at either end of the domain returns the curve unchanged; an open
// curve is an error.
Result<NurbsCurve> move_seam(const NurbsCurve& closed, double u);

// The sections of a loft (or the two curves of a ruled surface) oriented one
// after another, each like its already oriented predecessor P; section 0 is
// returned as given, and so is any section that already agrees (a consistent
// input, closed sections' seams already at those nearest points, comes back
// unchanged):
// 1. Seam: a closed section (is_closed) is restarted (move_seam) at its point
//    nearest P's start (P's seam when P is closed).
// 2. Winding, when P and the section are both closed and their vector areas
//    (1/2 of the loop integral of x dx: the loop's normal times its area)
//    are within 60 degrees of one line (|cos| >= 0.5): the section is
//    reversed if they point opposite ways (opposite winding about the
//    sections' common axis).
// 3. Otherwise (open sections, or closed ones in planes too far from
//    parallel): the section S is reversed if matching it backwards brings it
//    closer to P: sum_i |P(t_i) - S(1 - t_i)| < sum_i |P(t_i) - S(t_i)| over
//    33 parameters t_i evenly spread over each domain (with 2 samples this is
//    the start-to-start + end-to-end test; the whole curve also decides
//    U shapes whose ends nearly meet). Ties keep the direction.
// Reversal keeps a closed section's seam, so steps 1 and 2 commute. The loft
// pairs sections by parameter, so a seam moved off a knot of a rational
// circle lofts a little differently from one on it (the circle's speed is
// not uniform: 0.6 mm on the tests' 60-75 mm vase, against tens of mm for a
// twist).
// Preconditions: curves that passed validate().
std::vector<NurbsCurve> orient_sections(std::span<const NurbsCurve> sections);

// Rotation-minimising frames along a curve at the given parameters (exposed
// for tests and the sweep tool's preview). Each frame is {tangent, normal, binormal}.
struct Frame {
  Vec3 origin, tangent, normal, binormal;
};
std::vector<Frame> rotation_minimizing_frames(const NurbsCurve& path, std::span<const double> params,
                                              const Vec3& first_normal);

}  // namespace spatial::geom
