#pragma once
// Rational B-spline (NURBS) curves: plain data plus free functions.
//
//   NurbsCurve c{.degree = 2, .knots = {0,0,0,1,1,1}, .points = {...}, .weights = {1, s, 1}};
//   if (Status s = validate(c); !s) report(s.error().message);
//   Vec3 p = evaluate(c, 0.5);
//   CurveDerivatives d = derivatives(c, 0.5);   // d.point, d.d1, d.d2
//
// Conventions (The NURBS Book): degree p, control points P[0..n], knots
// U[0..n+p+1] non-decreasing, domain [U[p], U[n+1]]. Weights are optional: an
// empty vector means every weight is 1 (a non-rational B-spline). Every
// evaluation function requires a curve that passed validate() and clamps its
// parameter to the domain, so values a rounding error outside the domain are
// harmless. Thread-safe for concurrent reads; no hidden state.
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/basis.h"
#include "engine/geom/vec.h"

namespace spatial::geom {

struct NurbsCurve {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Vec3> points;
  std::vector<double> weights;  // empty: non-rational

  int count() const { return static_cast<int>(points.size()); }
  bool rational() const { return !weights.empty(); }
  double weight(int i) const { return weights.empty() ? 1.0 : weights[static_cast<std::size_t>(i)]; }
  Domain domain() const { return knot_domain(knots, degree); }
};

// Degree >= 1, knots valid for the point count, weights (if any) one per
// point, finite and > 0, points finite. `what` names the curve in the message.
Status validate(const NurbsCurve& curve, const std::string& what = "curve");

struct CurveDerivatives {
  Vec3 point{0.0}, d1{0.0}, d2{0.0};
};

Vec3 evaluate(const NurbsCurve& curve, double u);
CurveDerivatives derivatives(const NurbsCurve& curve, double u);
// Derivatives 0..order (any order; those above the degree are zero for
// non-rational curves) into out[0..order] (Algorithms A3.2 and A4.2).
void derivatives(const NurbsCurve& curve, double u, int order, std::span<Vec3> out);

// Homogeneous control points (w*P, w) and back. from_homogeneous drops the
// weights when all are exactly 1.
std::vector<Vec4> homogeneous_points(const NurbsCurve& curve);
NurbsCurve curve_from_homogeneous(int degree, std::vector<double> knots, std::span<const Vec4> points);

// A polynomial B-spline through the given control points with clamped uniform knots.
NurbsCurve make_clamped_curve(int degree, std::vector<Vec3> points);

}  // namespace spatial::geom
