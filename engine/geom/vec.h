#pragma once
// The geometry kernel's vector types: double precision GLM, millimetres.
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace spatial::geom {

using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;  // homogeneous control point (w*x, w*y, w*z, w)
using Mat4 = glm::dmat4;

inline Vec4 to_homogeneous(const Vec3& p, double w) { return {p * w, w}; }
inline Vec3 from_homogeneous(const Vec4& h) { return Vec3(h) / h.w; }

// Axis-aligned box; empty() until a point is added.
struct Box3 {
  Vec3 lo{1e300}, hi{-1e300};
  bool empty() const { return lo.x > hi.x; }
  void add(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void add(const Box3& b) {
    if (!b.empty()) add(b.lo), add(b.hi);
  }
  Vec3 size() const { return empty() ? Vec3(0.0) : hi - lo; }
  double diagonal() const { return glm::length(size()); }
  bool contains(const Vec3& p, double slack = 0.0) const {
    return p.x >= lo.x - slack && p.y >= lo.y - slack && p.z >= lo.z - slack && p.x <= hi.x + slack &&
           p.y <= hi.y + slack && p.z <= hi.z + slack;
  }
};

}  // namespace spatial::geom
