#pragma once
// Shape-preserving and rigid edits of NURBS curves and surfaces (The NURBS
// Book, ch. 5): knot insertion and refinement, degree elevation, splitting,
// clamping, reversal, reparameterisation and affine transforms. Each returns a
// new object and leaves its input alone; inputs must have passed validate().
// Rational curves are processed in homogeneous space, so the shape is exactly
// preserved up to rounding.
#include <span>
#include <utility>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::geom {

// A curve on homogeneous control points, the form the algorithms work in.
struct HomogeneousCurve {
  int degree = 0;
  std::vector<double> knots;
  std::vector<Vec4> points;
};
HomogeneousCurve to_homogeneous_curve(const NurbsCurve& curve);
NurbsCurve to_nurbs_curve(HomogeneousCurve curve);

// Inserts u `times` times (Algorithm A5.1); the insertion count is capped so
// the multiplicity never exceeds the degree. u must be inside the domain.
NurbsCurve insert_knot(const NurbsCurve& curve, double u, int times = 1);
// Inserts every value of `sorted_knots` (non-decreasing, inside the domain) (Algorithm A5.4).
NurbsCurve refine_knots(const NurbsCurve& curve, std::span<const double> sorted_knots);
// Raises the degree by `times` (exactly: collocation on the knot vector with
// every multiplicity raised by `times`); unclamped ends are clamped first.
NurbsCurve elevate_degree(const NurbsCurve& curve, int times = 1);
// The two pieces at u, each clamped, with u strictly inside the domain.
Result<std::pair<NurbsCurve, NurbsCurve>> split(const NurbsCurve& curve, double u);
// The same shape with end knots of multiplicity degree + 1.
NurbsCurve clamp_ends(const NurbsCurve& curve);
bool is_clamped(std::span<const double> knots, int degree);
// C(lo + hi - u): the same points, the other direction, same domain.
NurbsCurve reverse(const NurbsCurve& curve);
// The same curve with its domain mapped linearly onto [lo, hi].
NurbsCurve reparameterize(const NurbsCurve& curve, double lo, double hi);
// Applies an affine transform (NURBS are affinely invariant).
NurbsCurve transform(const NurbsCurve& curve, const Mat4& affine);

// Homogeneous-curve versions, used by the surface operations and constructions.
HomogeneousCurve insert_knot(const HomogeneousCurve& curve, double u, int times);
HomogeneousCurve refine_knots(const HomogeneousCurve& curve, std::span<const double> sorted_knots);
HomogeneousCurve elevate_degree(const HomogeneousCurve& curve, int times);
HomogeneousCurve clamp_ends(const HomogeneousCurve& curve);

// Surfaces: the same operations along one parameter direction.
NurbsSurface insert_knot(const NurbsSurface& surface, Direction dir, double t, int times = 1);
NurbsSurface refine_knots(const NurbsSurface& surface, Direction dir, std::span<const double> sorted_knots);
NurbsSurface elevate_degree(const NurbsSurface& surface, Direction dir, int times = 1);
Result<std::pair<NurbsSurface, NurbsSurface>> split(const NurbsSurface& surface, Direction dir, double t);
NurbsSurface reverse(const NurbsSurface& surface, Direction dir);
NurbsSurface swap_uv(const NurbsSurface& surface);
NurbsSurface transform(const NurbsSurface& surface, const Mat4& affine);

// Making several curves share degree and knots (for ruled, lofted and Coons
// surfaces): every curve is clamped, mapped onto [0, 1], elevated to the
// highest degree and refined with the union of all knots (multiplicities
// merged by maximum).
std::vector<HomogeneousCurve> make_compatible(std::span<const NurbsCurve> curves);

}  // namespace spatial::geom
