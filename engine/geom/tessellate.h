#pragma once
// Tessellation of curves into polylines and of surfaces into indexed
// triangle meshes, adaptive to a chordal tolerance (mm) and a normal-angle
// tolerance. Surfaces are sampled on a tensor grid whose lines are refined
// per knot span, so the mesh is conforming (crack-free) inside a surface.
// A surface's mesh is within the chord of it across the surface, and its
// boundary polyline within the chord of the boundary curves in every
// direction, so a flat patch (a loft between coplanar arcs) is drawn out to
// its curved edges; in-plane stretching inside a patch costs no triangles
// (tessellate.cpp says what is bounded and how).
//
//   SurfaceTessellator tess(surface, {.chord = 0.1});
//   upload(tess.mesh());
//   auto changed = tess.move_control_point(3, 4, p);   // while dragging
//   if (changed.topology_changed) upload(tess.mesh()); else upload_rows(changed.rect);
#include <cstdint>
#include <vector>

#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"
#include "engine/geom/surface_grid.h"

namespace spatial::geom {

struct TessellationTolerance {
  double chord = 0.1;                 // max distance between the mesh and the surface (and its edges), mm
  double angle = 0.1745329251994330;  // max normal (or tangent) turn per segment, radians (10 degrees)
  int max_segments_per_span = 512;
};

struct Polyline {
  std::vector<Vec3> points;
  std::vector<double> params;
};
Polyline tessellate(const NurbsCurve& curve, const TessellationTolerance& tolerance = {});

struct SurfaceMesh {
  int rows = 0, columns = 0;  // grid size: rows along u, columns along v
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<glm::dvec2> uvs;         // surface parameters of each vertex
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from the normal side
};

// The grid lines: per knot span, enough uniform segments for the tolerances.
struct TessellationPlan {
  std::vector<double> us, vs;
  std::vector<int> u_segments, v_segments;  // per knot span
};
TessellationPlan plan_tessellation(const NurbsSurface& surface, const TessellationTolerance& tolerance);

SurfaceMesh tessellate(const NurbsSurface& surface, const TessellationTolerance& tolerance = {});

// A tessellation that follows edits of one control point at a time, re-doing
// only the part of the mesh the point influences.
class SurfaceTessellator {
 public:
  SurfaceTessellator(NurbsSurface surface, TessellationTolerance tolerance = {});

  const SurfaceMesh& mesh() const { return mesh_; }
  const NurbsSurface& surface() const { return grid_.surface(); }

  struct Update {
    bool topology_changed = false;  // the grid was re-planned: re-upload everything
    GridRect rect;                  // otherwise: the vertices that changed
  };
  // Moves control point (i, j). The grid is kept while the affected spans
  // still have the segments the tolerance needs (over-refinement is left
  // alone while dragging); otherwise the grid is re-planned and rebuilt.
  Update move_control_point(int i, int j, const Vec3& point);

 private:
  void rebuild(NurbsSurface surface);
  void build_mesh();
  void copy_vertices(const GridRect& rect);

  TessellationTolerance tolerance_;
  TessellationPlan plan_;
  SurfaceGridEvaluator grid_;
  SurfaceMesh mesh_;
};

}  // namespace spatial::geom
