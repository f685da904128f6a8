#pragma once
// Reading and checking calibration point sets. A fit never runs on data that
// would give a silently bad matrix: too few points, non-finite values,
// repeated readings, or points that are collinear or coplanar are refused
// with a message that says which.
#include <span>
#include <string>
#include <vector>

#include "calib/types.h"
#include "engine/core/result.h"

namespace spatial::calib {

// Columns mx,my,mz,ox,oy,oz.
Result<std::vector<PointPair>> read_point_pairs(const std::string& path);
// Columns region,mx,my,mz,ox,oy,oz with region "eye" or "pen".
Result<std::vector<LabeledPair>> read_labeled_pairs(const std::string& path);

// `what` names the set in messages ("eye points").
Status check_point_pairs(std::span<const PointPair> pairs, std::size_t min_count, const std::string& what);

// Singular values of the centred magnetic positions' spread (largest first), mm.
Vec3 spread(std::span<const PointPair> pairs);

std::string region_name(Region region);

}  // namespace spatial::calib
