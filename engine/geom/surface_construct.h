#pragma once
// Surfaces from curves (Clean Up mode's surface functions). Each returns a
// NurbsSurface or an error that says why the curves cannot make it. u runs
// along the input curves, v across them, unless stated otherwise.
#include <array>
#include <span>

#include "engine/core/result.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::geom {

// The surface (1-v) a(u) + v b(u), exact for rational curves (degree 1 in v).
Result<NurbsSurface> ruled_surface(const NurbsCurve& a, const NurbsCurve& b);

struct LoftOptions {
  int degree_v = 3;  // lowered when there are fewer sections
};
// Skinning (The NURBS Book 10.3): the sections are made compatible (degree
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
// exact everywhere.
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
// given in any order and direction: they are chained end to end, so curve 0
// becomes v = 0. The result interpolates all four boundaries. Non-rational
// boundaries only.
Result<NurbsSurface> coons_surface(std::span<const NurbsCurve> boundaries, const CoonsOptions& options = {});

// The curve swept straight along `offset`: S(u, v) = c(u) + v * offset, exact.
Result<NurbsSurface> extrude(const NurbsCurve& curve, const Vec3& offset);

// Rotation-minimising frames along a curve at the given parameters (exposed
// for tests and the sweep tool's preview). Each frame is {tangent, normal, binormal}.
struct Frame {
  Vec3 origin, tangent, normal, binormal;
};
std::vector<Frame> rotation_minimizing_frames(const NurbsCurve& path, std::span<const double> params,
                                              const Vec3& first_normal);

}  // namespace spatial::geom
