#pragma once
// A Surface Sketch ribbon's subdivision cage: two rows of points (row-major:
// the left edge, then the right), each sample moved half its width either way
// along the pen's across direction (its local +Y, rotated by the sample's
// orientation) made perpendicular to the path; where that direction is
// parallel to the path the previous one is kept, and it never flips between
// samples. The ribbon.draw command stores it; the ribbon tool's live preview
// draws the same cage, so what is seen while drawing is what is kept.
#include <vector>

#include "game/document/document.h"

namespace spatial::document {

std::vector<geom::Vec3> ribbon_cage(const std::vector<PenSample>& samples, const std::vector<double>& widths);

}  // namespace spatial::document
