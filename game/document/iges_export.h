#pragma once
// IGES 5.3 export, by our own writer: curves and strokes as entity 126
// (rational B-spline curve), surfaces as 128 (rational B-spline surface),
// each object's colour as a 314 colour definition, its name as a 406 form 15
// name property, and its layer as the entity's level (layers numbered from 1
// in document order). 80-column fixed format, C-locale numbers in
// round-trip precision (%.17G), millimetres in the Global section.
// Invalid geometry (NaN, non-positive weights, bad knots) is refused with a
// message naming the object, before anything is written.
#include <string>

#include "engine/core/result.h"
#include "game/document/document.h"

namespace spatial::document {

struct IgesOptions {
  std::string author = "Spatial Sketch";
  std::string organization = {};
  std::string file_name = "sketch.igs";
  std::string timestamp = {};  // 15-character YYYYMMDD.HHNNSS; empty: now (UTC)
};

Result<std::string> export_iges(const Document& doc, const IgesOptions& options = {});

}  // namespace spatial::document
