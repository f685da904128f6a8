#pragma once
// Wavefront OBJ export of the tessellated document: each surface as a
// triangle mesh with normals (to the given chordal tolerance), each stroke and
// curve as a polyline, one `o` group per object named "<kind> <id>",
// coordinates in millimetres (OBJ has no units; a comment says so).
#include <string>

#include "engine/core/result.h"
#include "game/document/document.h"

namespace spatial::document {

Result<std::string> export_obj(const Document& doc, double chord_tolerance_mm = 0.1);

}  // namespace spatial::document
