#pragma once
// Measurements and queries on NURBS curves and surfaces: bounding boxes, arc
// length, curvature, closest points (picking and snapping). Inputs must have
// passed validate(); all functions are pure.
#include <vector>

#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::geom {

// The box of the control points: always contains the curve (convex hull
// property), cheap, what culling wants.
Box3 control_box(const NurbsCurve& curve);
Box3 control_box(const NurbsSurface& surface);
// The tight box of the curve itself: coordinate extrema found from the
// derivative's sign changes, each polished by bisection (to ~1e-12 relative).
Box3 tight_box(const NurbsCurve& curve);

// Arc length between two parameters (u0 <= u1, both clamped to the domain):
// 8-point Gauss-Legendre per knot span, subdivided until two levels agree to
// `rel_tol`.
double arc_length(const NurbsCurve& curve, double u0, double u1, double rel_tol = 1e-12);
double arc_length(const NurbsCurve& curve);

// Curvature |C' x C''| / |C'|^3 (1/mm); 0 where the tangent vanishes.
double curvature(const NurbsCurve& curve, double u);

struct CurvePoint {
  double u = 0.0;
  Vec3 point{0.0};
  double distance = 0.0;
};
// The point of the curve nearest to `target`. Every non-empty knot span is
// sampled (4 * (degree + 1) points), and the best local minima are polished
// by Newton's method on (C - P).C' = 0, safeguarded by bisection inside the
// bracket given by the neighbouring samples, so it never leaves the curve or
// jumps to a worse solution. Ends of the domain are candidates too.
CurvePoint closest_point(const NurbsCurve& curve, const Vec3& target);

struct SurfacePoint {
  double u = 0.0, v = 0.0;
  Vec3 point{0.0};
  double distance = 0.0;
};
// The point of the surface nearest to `target`: a sampled grid over all
// knot spans, then a damped Newton iteration clamped to the domain.
SurfacePoint closest_point(const NurbsSurface& surface, const Vec3& target);

// Distinct parameters of the knot spans (the breakpoints) within the domain.
std::vector<double> breakpoints(std::span<const double> knots, int degree);

}  // namespace spatial::geom
