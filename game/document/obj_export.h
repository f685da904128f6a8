#pragma once
// Wavefront OBJ export of the tessellated document: each surface as a
// triangle mesh with normals (to the given chordal tolerance), each stroke and
// curve as a polyline, one `o` group per object named "<kind> <id>",
// coordinates in millimetres (OBJ has no units; a comment says so).
//
// The tessellation is bounded (geom::TessellationBudget: per object and for
// the whole document), so no document makes the file huge or the export
// slow: an object that would need more is coarsened, and a warning naming it
// and the chord it achieved goes to `warnings` (to stderr when null).
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/geom/tessellate.h"
#include "game/document/document.h"

namespace spatial::document {

Result<std::string> export_obj(const Document& doc, double chord_tolerance_mm = 0.1,
                               const geom::TessellationBudget& budget = {},
                               std::vector<std::string>* warnings = nullptr);

// Appends the messages to `warnings`, or writes each to stderr as
// "warning: ..." when it is null (shared by the exporters).
void report_tessellation_warnings(const std::vector<std::string>& messages, std::vector<std::string>* warnings);

}  // namespace spatial::document
