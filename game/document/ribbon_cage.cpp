#include "game/document/ribbon_cage.h"

#include <glm/geometric.hpp>

namespace spatial::document {

std::vector<geom::Vec3> ribbon_cage(const std::vector<PenSample>& samples, const std::vector<double>& widths) {
  const std::size_t n = samples.size();
  std::vector<geom::Vec3> left(n), right(n);
  geom::Vec3 previous(0.0, 0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const geom::Vec3 a = samples[i == 0 ? 0 : i - 1].position, b = samples[i + 1 < n ? i + 1 : n - 1].position;
    geom::Vec3 tangent = b - a;
    const double tl = glm::length(tangent);
    tangent = tl > 0.0 ? tangent / tl : geom::Vec3(0.0);
    geom::Vec3 across = samples[i].orientation * geom::Vec3(0.0, 1.0, 0.0);
    across -= glm::dot(across, tangent) * tangent;
    const double al = glm::length(across);
    across = al > 1e-6 ? across / al : previous;
    if (glm::dot(across, previous) < 0.0 && i > 0) across = -across;  // no twist flips between samples
    previous = across;
    left[i] = samples[i].position - 0.5 * widths[i] * across;
    right[i] = samples[i].position + 0.5 * widths[i] * across;
  }
  left.insert(left.end(), right.begin(), right.end());
  return left;
}

}  // namespace spatial::document
