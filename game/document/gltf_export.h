#pragma once
// glTF 2.0 export (tinygltf, from Debian's libtinygltf-dev) of the
// tessellated document: surfaces as triangle meshes with normals, strokes and
// curves as line strips, one node per object named "<kind> <id>", one
// material per colour. glTF wants metres and +Y up: a document point
// (x toward the viewer, y right, z up, mm) becomes (y, z, x) / 1000.
// The buffer is embedded, so the .gltf file stands alone. The tessellation is
// bounded as for OBJ (obj_export.h): coarsened objects are named in
// `warnings` (stderr when null).
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/tessellate.h"
#include "game/document/document.h"

namespace spatial::document {

Status export_gltf(const Document& doc, const std::string& path, double chord_tolerance_mm = 0.1,
                   const geom::TessellationBudget& budget = {}, std::vector<std::string>* warnings = nullptr);

}  // namespace spatial::document
