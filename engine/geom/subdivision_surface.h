#pragma once
// Catmull-Clark subdivision surfaces over a polygon cage, evaluated exactly
// at their limit with OpenSubdiv's Bfr. The rough Surface Sketch ribbons are
// cages: a strip of quads laid along the pen's path.
//
// OpenSubdiv is kept out of this header (pimpl); only geom/ links it.
#include <memory>
#include <span>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/tessellate.h"
#include "engine/geom/vec.h"

namespace spatial::geom {

struct SubdivisionCage {
  std::vector<Vec3> points;
  std::vector<int> face_sizes;    // vertices per face (>= 3)
  std::vector<int> face_indices;  // concatenated, counter-clockwise
};

// A rows x columns grid of points (row-major) as quads, each quad
// (r, c), (r+1, c), (r+1, c+1), (r, c+1): face parameter u follows the rows,
// v the columns, as for NurbsSurface points[i][j].
SubdivisionCage grid_cage(int rows, int columns, std::vector<Vec3> points);

enum class CageBoundary {
  Sharp,   // boundary edges and corners interpolated (the ribbon ends where drawn)
  Smooth,  // boundary edges smooth, corners not pinned
};

class SubdivisionSurface {
 public:
  // Fails with a reason for bad cages (index out of range, face with fewer
  // than 3 vertices, non-finite point, non-manifold topology).
  static Result<SubdivisionSurface> create(SubdivisionCage cage, CageBoundary boundary = CageBoundary::Sharp);
  SubdivisionSurface(SubdivisionSurface&&) noexcept;
  SubdivisionSurface& operator=(SubdivisionSurface&&) noexcept;
  ~SubdivisionSurface();

  int face_count() const;
  // Faces whose limit surface exists (all but holes).
  bool has_limit(int face) const;

  struct LimitPoint {
    Vec3 point{0.0}, du{0.0}, dv{0.0};
  };
  // The limit surface of `face` at face parameters (u, v) in [0, 1]^2.
  LimitPoint evaluate(int face, double u, double v) const;

  // Moves the cage's points (same count, same topology).
  void set_points(std::span<const Vec3> points);
  std::span<const Vec3> points() const;

  // A uniform grid of (segments+1)^2 vertices per quad face (triangles per
  // face; vertices along shared edges are evaluated from both faces and agree
  // to rounding).
  SurfaceMesh tessellate(int segments_per_face) const;

 private:
  struct Impl;
  explicit SubdivisionSurface(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace spatial::geom
