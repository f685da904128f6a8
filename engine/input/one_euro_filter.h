#pragma once
// The 1€ filter (Casiez, Roussel, Vogel, CHI 2012): a low-pass filter whose
// cutoff rises with speed, so a still pen does not jitter and a fast one does
// not lag.
//   cutoff = min_cutoff + beta * |filtered derivative of the raw signal|
//   alpha(c, dt) = 1 / (1 + tau / dt), tau = 1 / (2 pi c)
// (as in the authors' reference C++ implementation, which takes the
// derivative of the raw samples and the rate from the timestamps).
// Parameters: min_cutoff (Hz) sets the jitter at rest, beta (Hz per unit of
// speed, e.g. per mm/s) how fast the cutoff rises, d_cutoff (Hz) the
// derivative's low-pass. `frequency` is only the rate assumed for the first sample; later
// ones use their timestamps.
//
// OneEuroFilter filters a scalar; OneEuroFilter3 a position with one cutoff
// from the speed's magnitude (direction-independent); OneEuroRotation an
// orientation, with the angular speed, by slerp.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace spatial::input {

struct OneEuroParams {
  double frequency = 120.0;
  double min_cutoff = 1.0;
  double beta = 0.1;
  double d_cutoff = 1.0;
};

double one_euro_alpha(double cutoff, double dt);

// A scalar (double) or a position (glm::dvec3) with one cutoff from the
// speed's magnitude. Instantiated for those two types in the .cpp.
template <class T>
class OneEuroFilterOf {
 public:
  explicit OneEuroFilterOf(OneEuroParams p = {}) : p_(p) {}
  T filter(const T& x, double t);
  void reset() { initialised_ = false; }

 private:
  OneEuroParams p_;
  bool initialised_ = false;
  T x_{0.0}, raw_{0.0}, dx_{0.0};
  double t_ = 0.0;
};
using OneEuroFilter = OneEuroFilterOf<double>;
using OneEuroFilter3 = OneEuroFilterOf<glm::dvec3>;

class OneEuroRotation {
 public:
  explicit OneEuroRotation(OneEuroParams p = {}) : p_(p) {}
  glm::dquat filter(const glm::dquat& q, double t);
  void reset() { initialised_ = false; }

 private:
  OneEuroParams p_;
  bool initialised_ = false;
  glm::dquat q_{1.0, 0.0, 0.0, 0.0};
  double speed_ = 0.0, t_ = 0.0;  // filtered angular speed, rad/s
};

}  // namespace spatial::input
