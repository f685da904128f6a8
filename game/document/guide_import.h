#pragma once
// Known structures as guides: a Wavefront OBJ file read into triangles,
// stored in the document as a guide of shape "mesh" (its points taken three
// by three), so the document does not depend on the file later.
//
//   guide.import_obj {file, offset: [x, y, z] (mm), scale, name}
//
// The reader takes what a guide needs, `v` and `f`, and ignores the rest
// (vt, vn, o, g, s, usemtl, mtllib, l, p, comments, unknown statements). It
// is strict where a lenient reader would show a wrong structure: a vertex
// needs 3 finite numbers (`v x y z`, optionally `w` or `r g b`), a face at
// least 3 vertex references (`i`, `i/t`, `i//n`, `i/t/n`; negative ones count
// back from the latest vertex), each an integer naming an existing vertex.
// Errors name the file, the line and the text that is wrong.
//
// Why not tinyobjloader (Debian's 2.0 rc10, which this replaced): it reads
// `v nan 0 0`, `v a b c` and `v 1` as zeros, converts indices with atoi (an
// overflow is undefined behaviour), names no line, stores a face's vertex
// count in an unsigned char (faces of more than 255 vertices come out
// garbled unless it triangulates them itself, in quadratic time). Validating
// its output could not tell `v a b c` from `v 0 0 0`.
//
// Polygons are triangulated in the plane of best fit (Newell's normal):
// convex ones as a fan (O(n)); others by ear clipping whose containment tests
// only look at reflex vertices in a uniform grid (about O(n) for the shapes
// guides have). The ear clipping's work is bounded (ObjLimits::
// ear_clipping_work_per_vertex x n); a face that needs more (a pathological
// polygon) is refused, naming its line. Degenerate and self-intersecting
// faces are triangulated as well as can be (collinear vertices dropped, then
// convex corners clipped regardless): a guide is a reference drawing, not
// model data.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/vec.h"

namespace spatial::document {

// What an OBJ guide may hold. Beyond them the import is refused with a
// message naming the limit (a guide is drawn, snapped to and stored in the
// document as JSON: 500,000 triangles are about 100 MB there).
struct ObjLimits {
  std::uint64_t max_bytes = std::uint64_t{256} << 20;  // the file's size
  std::size_t max_vertices = 4'000'000;
  std::size_t max_face_vertices = 1'000'000;  // one polygon
  std::size_t max_triangles = 500'000;        // the whole guide
  std::size_t ear_clipping_work_per_vertex = 256;
};

// The OBJ file's faces as triangles (three points each), in the file's units.
// Errors name the file and what is wrong (missing, unreadable, a bad line,
// over a limit, no faces).
Result<std::vector<geom::Vec3>> read_obj_triangles(const std::string& path, const ObjLimits& limits = {});
// The same from OBJ text; `name` stands for the file in messages.
Result<std::vector<geom::Vec3>> parse_obj_triangles(std::string_view text, const std::string& name,
                                                    const ObjLimits& limits = {});

// One polygon (its corners in order, not repeating the first) as triangles:
// indices into `polygon`, three per triangle, counter-clockwise about the
// polygon's Newell normal. Refused only when the ear clipping's work passes
// work_per_vertex x n (see above); a polygon of fewer than 3 corners gives none.
Result<std::vector<std::uint32_t>> triangulate_polygon(
    std::span<const geom::Vec3> polygon, std::size_t work_per_vertex = ObjLimits{}.ear_clipping_work_per_vertex);

}  // namespace spatial::document
