#include "calib/point_set.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "calib/csv.h"
#include "calib/field_reader.h"
#include "engine/core/format.h"

namespace spatial::calib {

namespace {
constexpr std::string_view kPairColumns[] = {"mx", "my", "mz", "ox", "oy", "oz"};

PointPair pair_from(const std::vector<double>& r) { return {{r[0], r[1], r[2]}, {r[3], r[4], r[5]}}; }
}  // namespace

std::string region_name(Region region) { return region == Region::Eye ? "eye" : "pen"; }

Result<std::vector<PointPair>> read_point_pairs(const std::string& path) {
  auto table = read_csv(path);
  if (!table) return table.error();
  auto cols = numeric_columns(*table, kPairColumns);
  if (!cols) return cols.error();
  std::vector<PointPair> out;
  for (const auto& r : *cols) out.push_back(pair_from(r));
  return out;
}

Result<std::vector<LabeledPair>> read_labeled_pairs(const std::string& path) {
  auto table = read_csv(path);
  if (!table) return table.error();
  auto region = table->column("region");
  if (!region) return region.error();
  auto cols = numeric_columns(*table, kPairColumns);
  if (!cols) return cols.error();
  std::vector<LabeledPair> out;
  for (std::size_t k = 0; k < cols->size(); ++k) {
    const std::string& name = table->rows[k][*region];
    if (name != "eye" && name != "pen")
      return make_error(path + ":" + std::to_string(table->lines[k]) + ": region must be 'eye' or 'pen', got '" + name +
                        "'");
    out.push_back({name == "eye" ? Region::Eye : Region::Pen, pair_from((*cols)[k])});
  }
  return out;
}

Vec3 spread(std::span<const PointPair> pairs) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const PointPair& p : pairs) mean += Eigen::Vector3d(p.magnetic.x, p.magnetic.y, p.magnetic.z);
  mean /= static_cast<double>(std::max<std::size_t>(pairs.size(), 1));
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const PointPair& p : pairs) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.magnetic.x, p.magnetic.y, p.magnetic.z) - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(std::max<std::size_t>(pairs.size(), 1));
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues();  // ascending
  return {std::sqrt(std::max(ev(2), 0.0)), std::sqrt(std::max(ev(1), 0.0)), std::sqrt(std::max(ev(0), 0.0))};
}

Status check_point_pairs(std::span<const PointPair> pairs, std::size_t min_count, const std::string& what) {
  if (pairs.size() < min_count)
    return make_error(what + ": " + std::to_string(pairs.size()) + " points, at least " + std::to_string(min_count) +
                      " needed");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PointPair& p = pairs[i];
    for (int c = 0; c < 3; ++c)
      for (const Vec3* v : {&p.magnetic, &p.optical})
        if (!limits::kLengthMm.contains((*v)[c]))
          return make_error(what + ": point " + std::to_string(i) +
                            (std::isfinite((*v)[c]) ? " is out of range (" : " is not finite (") +
                            (v == &p.magnetic ? "magnetic" : "optical") + " coordinate " + format_number((*v)[c]) +
                            "; expected " + describe_range(limits::kLengthMm, "mm") + ")");
  }
  const Vec3 sv = spread(pairs);
  // Repeated readings: the same magnetic position twice (relative to the spread).
  std::vector<std::size_t> order(pairs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return pairs[a].magnetic.x < pairs[b].magnetic.x; });
  const double same = 1e-9 * std::max(sv.x, 1.0);
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t b = a + 1; b < order.size() && pairs[order[b]].magnetic.x - pairs[order[a]].magnetic.x <= same;
         ++b)
      if (glm::length(pairs[order[a]].magnetic - pairs[order[b]].magnetic) <= same)
        return make_error(what + ": points " + std::to_string(std::min(order[a], order[b])) + " and " +
                          std::to_string(std::max(order[a], order[b])) + " are the same magnetic reading");
  if (!(sv.x > 0.0)) return make_error(what + ": all points coincide");
  if (sv.y < 1e-3 * sv.x)
    return make_error(what + ": the points are collinear (spread " + format_number(sv.x) + ", " + format_number(sv.y) +
                      ", " + format_number(sv.z) + " mm): a 3D fit needs points spread in all three directions");
  if (sv.z < 1e-3 * sv.x)
    return make_error(what + ": the points are coplanar (spread " + format_number(sv.x) + ", " + format_number(sv.y) +
                      ", " + format_number(sv.z) + " mm): a 3D fit needs points spread in all three directions");
  return {};
}

}  // namespace spatial::calib
