#include "engine/input/one_euro_filter.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace spatial::input {

double one_euro_alpha(double cutoff, double dt) {
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoff);
  return 1.0 / (1.0 + tau / dt);
}

namespace {
double step(double t, double last, double frequency) {
  const double dt = t - last;
  return dt > 0.0 ? dt : 1.0 / frequency;  // repeated timestamps: assume the nominal rate
}
}  // namespace

namespace {
double magnitude(double v) { return std::abs(v); }
double magnitude(const glm::dvec3& v) { return glm::length(v); }
}  // namespace

template <class T>
T OneEuroFilterOf<T>::filter(const T& x, double t) {
  if (!initialised_) {
    initialised_ = true, x_ = x, raw_ = x, dx_ = T(0.0), t_ = t;
    return x;
  }
  const double dt = step(t, t_, p_.frequency);
  t_ = t;
  // As the authors' reference implementation: the derivative of the raw signal.
  const T dx = (x - raw_) / dt;
  raw_ = x;
  dx_ += one_euro_alpha(p_.d_cutoff, dt) * (dx - dx_);
  const double cutoff = p_.min_cutoff + p_.beta * magnitude(dx_);
  x_ += one_euro_alpha(cutoff, dt) * (x - x_);
  return x_;
}

template class OneEuroFilterOf<double>;
template class OneEuroFilterOf<glm::dvec3>;

glm::dquat OneEuroRotation::filter(const glm::dquat& q_in, double t) {
  glm::dquat q = glm::normalize(q_in);
  if (!initialised_) {
    initialised_ = true, q_ = q, speed_ = 0.0, t_ = t;
    return q;
  }
  if (glm::dot(q, q_) < 0.0) q = -q;  // the same rotation, nearer hemisphere
  const double dt = step(t, t_, p_.frequency);
  t_ = t;
  const double angle = 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(q, q_))));
  speed_ += one_euro_alpha(p_.d_cutoff, dt) * (angle / dt - speed_);
  const double cutoff = p_.min_cutoff + p_.beta * speed_;
  q_ = glm::normalize(glm::slerp(q_, q, one_euro_alpha(cutoff, dt)));
  return q_;
}

}  // namespace spatial::input
