#pragma once
// Shared types of calib/: double-precision GLM, millimetres.
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace spatial::calib {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;
using Quat = glm::dquat;  // (w, x, y, z), unit

struct Pose {
  Vec3 position{0.0};
  Quat orientation{1.0, 0.0, 0.0, 0.0};
};

// A (magnetic reading, optical truth) pair, both in mm; the magnetic frame's
// origin is the field source.
struct PointPair {
  Vec3 magnetic{0.0};
  Vec3 optical{0.0};
};

enum class Region { Eye, Pen };

struct LabeledPair {
  Region region = Region::Pen;
  PointPair pair;
};

}  // namespace spatial::calib
