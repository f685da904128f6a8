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
// Every tessellation is bounded: it has at most `max_vertices` vertices.
// When the tolerances would need more (a surface with waves of metres at
// 0.1 mm, a curve of 20,000 knot spans), the result is coarsened to fit and
// its `report` says so, with the chord it achieved: no document can make an
// export or a frame stall. `share_vertex_budget` splits a whole document's
// budget among its objects.
//
//   SurfaceTessellator tess(surface, {.chord = 0.1});
//   upload(tess.mesh());
//   auto changed = tess.move_control_point(3, 4, p);   // while dragging
//   if (changed.topology_changed) upload(tess.mesh()); else upload_rows(changed.rect);
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"
#include "engine/geom/surface_grid.h"

namespace spatial::geom {

// The default budget of one object: a 362 x 362 grid. The demo car's largest
// surface needs about 3,000 vertices at 0.1 mm (docs/PERFORMANCE.md).
inline constexpr std::size_t kObjectVertexBudget = std::size_t{1} << 17;    // 131,072
inline constexpr std::size_t kDocumentVertexBudget = std::size_t{1} << 19;  // 524,288

struct TessellationTolerance {
  double chord = 0.1;                 // max distance between the mesh and the surface (and its edges), mm
  double angle = 0.1745329251994330;  // max normal (or tangent) turn per segment, radians (10 degrees)
  int max_segments_per_span = 512;
  // The most vertices the result may have (a polyline's points, a mesh's
  // grid); at least 2 for a curve, 4 for a surface are always used.
  std::size_t max_vertices = kObjectVertexBudget;
};

// Whether a tessellation had to be coarsened to stay within max_vertices.
// The tolerances are then not met: the chord achieved is the largest distance
// measured between the result and the geometry (at every segment's middle; at
// every mesh edge's middle and cell centre), and the angle tolerance is dropped.
struct TessellationReport {
  bool coarsened = false;
  double requested_chord = 0.0;     // mm
  double achieved_chord = 0.0;      // mm; the requested one when not coarsened
  std::size_t vertices = 0;         // what the result has
  std::size_t wanted_vertices = 0;  // at least what the tolerances needed (an estimate; = vertices when not coarsened)
};
// "curve 7: coarsened to 131072 vertices (the tolerance needed at least
// 9000000): chord about 2.3 mm instead of 0.1 mm"; empty when not coarsened.
std::string coarsening_message(const std::string& what, const TessellationReport& report);

struct Polyline {
  std::vector<Vec3> points;
  std::vector<double> params;
  TessellationReport report;
};
Polyline tessellate(const NurbsCurve& curve, const TessellationTolerance& tolerance = {});

struct SurfaceMesh {
  int rows = 0, columns = 0;  // grid size: rows along u, columns along v
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<glm::dvec2> uvs;         // surface parameters of each vertex
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from the normal side
  TessellationReport report;
};

// The grid lines: per knot span, enough uniform segments for the tolerances.
// Coarsened to the budget: per span the tolerances' segments times `scale`
// (at least one); or, when even one per span is over the budget, grid lines
// spread over the spans by what they need, skipping knots (u_segments and
// v_segments are then empty).
struct TessellationPlan {
  std::vector<double> us, vs;
  std::vector<int> u_segments, v_segments;  // per knot span
  double scale = 1.0;
  TessellationReport report;
};
TessellationPlan plan_tessellation(const NurbsSurface& surface, const TessellationTolerance& tolerance);

SurfaceMesh tessellate(const NurbsSurface& surface, const TessellationTolerance& tolerance = {});

// A budget for many objects together (a document's export or view).
struct TessellationBudget {
  std::size_t object_vertices = kObjectVertexBudget;
  std::size_t document_vertices = kDocumentVertexBudget;
};

// Splits `total` vertices among objects that want `wanted[k]` each: all of
// it when the sum fits, else the small ones keep theirs and the large ones are
// capped at one common size (never below `floor`), so the sum is within
// `total` unless floor * count exceeds it.
std::vector<std::size_t> share_vertex_budget(std::span<const std::size_t> wanted, std::size_t total,
                                             std::size_t floor = 64);

// Curves and surfaces tessellated together (an export): each within
// budget.object_vertices, all of them within budget.document_vertices (those
// over their share_vertex_budget are tessellated again, coarser; their
// reports say so). tolerance.max_vertices is ignored.
using Shape = std::variant<NurbsCurve, NurbsSurface>;
using Tessellated = std::variant<Polyline, SurfaceMesh>;
std::vector<Tessellated> tessellate_all(std::span<const Shape> shapes, const TessellationTolerance& tolerance,
                                        const TessellationBudget& budget = {});
const TessellationReport& report_of(const Tessellated& t);

// A tessellation that follows edits of one control point at a time, re-doing
// only the part of the mesh the point influences.
class SurfaceTessellator {
 public:
  SurfaceTessellator(NurbsSurface surface, TessellationTolerance tolerance = {});

  const SurfaceMesh& mesh() const { return mesh_; }
  const NurbsSurface& surface() const { return grid_.surface(); }
  const TessellationTolerance& tolerance() const { return tolerance_; }

  struct Update {
    bool topology_changed = false;  // the grid was re-planned: re-upload everything
    GridRect rect;                  // otherwise: the vertices that changed
  };
  // Moves control point (i, j). The grid is kept while the affected spans
  // still have the segments the tolerance needs (over-refinement is left
  // alone while dragging); otherwise the grid is re-planned and rebuilt. A
  // grid coarsened to the budget is kept while its spans have the coarsened
  // share of what they need (always, when its grid lines skip knots); the
  // mesh's report is then the one from its planning.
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
