#pragma once
// Rational tensor-product B-spline (NURBS) surfaces: plain data plus free functions.
//
// Control points are stored row-major with i along u and j along v:
// points[i * count_v + j] is P[i][j]. Weights are optional (empty: all 1).
// Domain [U[p], U[nu+1]] x [V[q], V[nv+1]]; parameters are clamped to it.
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/basis.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/vec.h"

namespace spatial::geom {

// A surface parameter direction.
enum class Direction { U, V };

struct NurbsSurface {
  int degree_u = 3, degree_v = 3;
  int count_u = 0, count_v = 0;
  std::vector<double> knots_u, knots_v;
  std::vector<Vec3> points;     // count_u * count_v, i * count_v + j
  std::vector<double> weights;  // empty: non-rational

  bool rational() const { return !weights.empty(); }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(i * count_v + j); }
  const Vec3& point(int i, int j) const { return points[index(i, j)]; }
  Vec3& point(int i, int j) { return points[index(i, j)]; }
  double weight(int i, int j) const { return weights.empty() ? 1.0 : weights[index(i, j)]; }
  Domain domain_u() const { return knot_domain(knots_u, degree_u); }
  Domain domain_v() const { return knot_domain(knots_v, degree_v); }
};

Status validate(const NurbsSurface& surface, const std::string& what = "surface");

struct SurfaceDerivatives {
  Vec3 point{0.0}, du{0.0}, dv{0.0}, duu{0.0}, duv{0.0}, dvv{0.0};
  // Unit normal du x dv; zero where the surface is degenerate.
  Vec3 normal() const;
};

Vec3 evaluate(const NurbsSurface& surface, double u, double v);
SurfaceDerivatives derivatives(const NurbsSurface& surface, double u, double v);

// Evaluates the grid us x vs into out[a * vs.size() + b] = S(us[a], vs[b]).
// Basis values are computed once per row and column and the u-direction sums
// are shared along each row, so a point costs (q+1) homogeneous multiply-adds
// plus (p+1)*count_v/|vs| amortised.
void evaluate_grid(const NurbsSurface& surface, std::span<const double> us, std::span<const double> vs,
                   std::span<Vec3> out);

// Homogeneous control points, row-major like points.
std::vector<Vec4> homogeneous_points(const NurbsSurface& surface);
void set_homogeneous_points(NurbsSurface& surface, std::span<const Vec4> points);

// Iso-curves: the curve at fixed u (running along v) and at fixed v (along u).
NurbsCurve iso_curve_u(const NurbsSurface& surface, double u);
NurbsCurve iso_curve_v(const NurbsSurface& surface, double v);

// A polynomial surface over a control grid with clamped uniform knots.
NurbsSurface make_clamped_surface(int degree_u, int degree_v, int count_u, int count_v, std::vector<Vec3> points);

}  // namespace spatial::geom
