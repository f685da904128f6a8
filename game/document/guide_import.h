#pragma once
// Known structures as guides: a Wavefront OBJ file (tinyobjloader) read into
// triangles, stored in the document as a guide of shape "mesh" (its points
// taken three by three), so the document does not depend on the file later.
//
//   guide.import_obj {file, offset: [x, y, z] (mm), scale, name}
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/vec.h"

namespace spatial::document {

// The OBJ's faces as triangles (three points each), in the file's units.
// Errors name the file and what is wrong (missing, unreadable, no faces).
Result<std::vector<geom::Vec3>> read_obj_triangles(const std::string& path);

}  // namespace spatial::document
