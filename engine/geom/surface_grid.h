#pragma once
// SurfaceGridEvaluator: points and normals of a NURBS surface on a fixed
// parameter grid us x vs, with the basis functions (and first derivatives) of
// every row and column cached. Moving one control point re-evaluates only the
// samples in its support: the rows whose knot span is within [i, i + p] and
// the columns within [j, j + q], a rectangle of the grid.
//
// Not thread-safe for concurrent updates; reads of points()/normals() from
// several threads are fine between updates.
#include <span>
#include <vector>

#include "engine/geom/nurbs_surface.h"

namespace spatial::geom {

// A rectangle of grid samples [row_begin, row_end) x [col_begin, col_end);
// rows follow u, columns follow v.
struct GridRect {
  int row_begin = 0, row_end = 0, col_begin = 0, col_end = 0;
  bool empty() const { return row_begin >= row_end || col_begin >= col_end; }
  int count() const { return empty() ? 0 : (row_end - row_begin) * (col_end - col_begin); }
};

class SurfaceGridEvaluator {
 public:
  // Precondition: surface passed validate(); us and vs non-decreasing.
  SurfaceGridEvaluator(NurbsSurface surface, std::vector<double> us, std::vector<double> vs);

  const NurbsSurface& surface() const { return surface_; }
  std::span<const double> us() const { return us_; }
  std::span<const double> vs() const { return vs_; }
  int rows() const { return static_cast<int>(us_.size()); }
  int columns() const { return static_cast<int>(vs_.size()); }

  // Sample (a, b) is at index a * columns() + b.
  std::span<const Vec3> points() const { return points_; }
  std::span<const Vec3> normals() const { return normals_; }

  // Sets control point (i, j) (and its weight, if the surface is rational
  // and weight > 0) and re-evaluates the samples it influences; returns them.
  GridRect set_control_point(int i, int j, const Vec3& point, double weight = 0.0);
  // The samples influenced by control point (i, j).
  GridRect support(int i, int j) const;
  // Re-evaluates a rectangle (or everything) from the cached basis.
  void evaluate(const GridRect& rect);
  void evaluate_all() { evaluate({0, rows(), 0, columns()}); }

 private:
  void store(int a, int b, const Vec4& s, const Vec4& su, const Vec4& sv);

  NurbsSurface surface_;
  std::vector<Vec4> pw_;
  std::vector<double> us_, vs_;
  std::vector<int> uspan_, vspan_;
  std::vector<double> ubasis_, vbasis_;  // per sample: (p+1) values then (p+1) first derivatives
  std::vector<Vec3> points_, normals_;
  std::vector<Vec4> row_, row_du_;  // scratch: one row's u sums
};

}  // namespace spatial::geom
