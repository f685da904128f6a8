#include "game/gesture/gesture_generator.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

namespace spatial::game {

namespace {
constexpr double kPi = std::numbers::pi;
double uniform(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
int uniform_int(std::mt19937& rng, int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
bool chance(std::mt19937& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
double min_jerk(double s) { return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s); }

glm::dquat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return glm::normalize(glm::dquat(g(rng), g(rng), g(rng), g(rng)));
}

int index_of(Gesture g) { return g == Gesture::Move ? 0 : g == Gesture::Copy ? 1 : 2; }
}  // namespace

UserStyle random_user(std::mt19937& rng) {
  UserStyle u;
  u.speed = uniform(rng, 0.6, 1.6);
  u.loop_radius = uniform(rng, 12.0, 50.0);
  u.loop_aspect = uniform(rng, 1.0, 1.7);
  u.loop_turns = uniform(rng, 1.0, 1.3);
  u.shake_hz = uniform(rng, 3.0, 6.5);
  u.shake_mm = uniform(rng, 10.0, 40.0);
  u.move_bow = uniform(rng, 0.0, 0.3);
  u.tremor_mm = uniform(rng, 0.0, 0.8);
  return u;
}

LabelledDrag generate_drag(const UserStyle& u, Gesture label, std::mt19937& rng) {
  LabelledDrag d;
  d.label = label;
  d.family = label == Gesture::Move ? "classic drag" : label == Gesture::Copy ? "classic loop" : "classic shake";
  const double rates[] = {60.0, 90.0, 120.0, 180.0, 240.0};
  d.rate_hz = rates[std::uniform_int_distribution<int>(0, 4)(rng)];
  const glm::dquat frame = random_rotation(rng);  // gesture plane and direction in 3D
  const glm::dvec3 start(uniform(rng, 100, 500), uniform(rng, -300, 300), uniform(rng, -200, 250));
  const double speed = u.speed * uniform(rng, 0.8, 1.25);
  // The motion as a function of time, in the gesture's own frame.
  std::vector<std::pair<double, glm::dvec3>> keys;                       // dense path samples (t, local position)
  auto add_move = [&](double t_begin, glm::dvec3 from, double length) {  // from by value: keys grows
    const glm::dvec3 dir =
        glm::normalize(glm::dvec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -0.5, 0.5)));
    const glm::dvec3 side = glm::normalize(glm::cross(dir, glm::dvec3(0, 0, 1)) + glm::dvec3(0, 0, 1e-3));
    const double bow = u.move_bow * uniform(rng, -1.0, 1.0) * length;
    const double duration = std::max(0.25, length / (450.0 * speed)) * uniform(rng, 0.9, 1.3);
    for (int k = 1; k <= 400; ++k) {
      const double s = k / 400.0, m = min_jerk(s);
      keys.emplace_back(t_begin + s * duration, from + dir * (length * m) + side * (bow * 4.0 * m * (1.0 - m)));
    }
    return t_begin + duration;
  };
  keys.emplace_back(0.0, glm::dvec3(0.0));
  double t_end = 0.0;
  if (label == Gesture::Move) {
    t_end = add_move(0.0, glm::dvec3(0.0), uniform(rng, 40.0, 400.0));
  } else if (label == Gesture::Copy) {
    const double r = u.loop_radius * uniform(rng, 0.8, 1.25), aspect = u.loop_aspect * uniform(rng, 0.9, 1.1);
    const double turns = u.loop_turns * uniform(rng, 0.95, 1.1);
    const double circumference = 2.0 * kPi * r * (1.0 + aspect) / 2.0;
    // People draw the copy loop as one quick flourish: 0.25-0.6 s.
    const double duration = std::clamp(turns * circumference / (350.0 * speed), 0.25, 0.6) * uniform(rng, 0.9, 1.1);
    const double sense = uniform(rng, 0, 1) < 0.5 ? 1.0 : -1.0;
    for (int k = 1; k <= 400; ++k) {
      const double s = k / 400.0;
      // Ease in and out of the loop a little; the loop starts where the drag starts.
      const double th = 2.0 * kPi * turns * (s - std::sin(2.0 * kPi * s) * 0.08 / (2.0 * kPi));
      keys.emplace_back(s * duration, glm::dvec3(r * (std::cos(th) - 1.0), sense * aspect * r * std::sin(th), 0.0));
    }
    t_end = add_move(duration, keys.back().second, uniform(rng, 40.0, 300.0));
  } else {
    const double hz = u.shake_hz * uniform(rng, 0.85, 1.15), amp = u.shake_mm * uniform(rng, 0.8, 1.25);
    const int half_cycles = std::uniform_int_distribution<int>(4, 8)(rng);
    const double duration = half_cycles / (2.0 * hz);
    const double ellipse = uniform(rng, 0.0, 0.12), drift = uniform(rng, 0.0, 40.0);
    for (int k = 1; k <= 400; ++k) {
      const double tt = duration * k / 400.0, ph = 2.0 * kPi * hz * tt;
      keys.emplace_back(tt, glm::dvec3(amp * std::sin(ph), ellipse * amp * (1.0 - std::cos(ph)), 0.0) +
                                glm::dvec3(0.0, 0.0, drift * tt / duration));
    }
    t_end = duration;
  }
  // Sample at the device rate with jitter, noise and tremor.
  std::normal_distribution<double> noise(0.0, uniform(rng, 0.1, 1.0));
  const double tremor_hz = uniform(rng, 8.0, 12.0), tremor_phase = uniform(rng, 0.0, 2 * kPi);
  std::size_t key = 0;
  for (double t = 0.0; t <= t_end; t += (1.0 / d.rate_hz) * uniform(rng, 0.9, 1.1)) {
    while (key + 1 < keys.size() && keys[key + 1].first < t) ++key;
    glm::dvec3 local = keys[key].second;
    if (key + 1 < keys.size()) {
      const double a = keys[key].first, b = keys[key + 1].first;
      const double w = b > a ? (t - a) / (b - a) : 0.0;
      local = glm::mix(keys[key].second, keys[key + 1].second, std::clamp(w, 0.0, 1.0));
    }
    const glm::dvec3 tremor = u.tremor_mm * glm::dvec3(std::sin(2 * kPi * tremor_hz * t + tremor_phase),
                                                       std::cos(2 * kPi * tremor_hz * 1.1 * t),
                                                       0.5 * std::sin(2 * kPi * tremor_hz * 0.9 * t));
    d.t.push_back(t);
    d.p.push_back(start + frame * local + tremor + glm::dvec3(noise(rng), noise(rng), noise(rng)));
  }
  return d;
}

// ---------------------------------------------------------------------------
// Shared by the wide and independent generators: a motion as dense keys in
// the gesture's own frame, then sampled like a tracker.

namespace {

struct Motion {
  std::vector<double> t{0.0};
  std::vector<glm::dvec3> p{glm::dvec3(0.0)};
  double end() const { return t.back(); }
  glm::dvec3 last() const { return p.back(); }
  // f(s) for s in (0, 1], absolute positions, over `duration` seconds.
  template <class F>
  void segment(double duration, F f, int n = 200) {
    const double t0 = end();
    for (int k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      t.push_back(t0 + s * duration);
      p.push_back(f(s));
    }
  }
  void hold(double duration) {
    const glm::dvec3 at = last();
    segment(
        duration, [&](double) { return at; }, 20);
  }
  glm::dvec3 at(double time) const {
    const auto it = std::upper_bound(t.begin(), t.end(), time);
    if (it == t.begin()) return p.front();
    if (it == t.end()) return p.back();
    const std::size_t i = static_cast<std::size_t>(it - t.begin());
    const double a = t[i - 1], b = t[i];
    const double w = b > a ? (time - a) / (b - a) : 0.0;
    return glm::mix(p[i - 1], p[i], std::clamp(w, 0.0, 1.0));
  }
};

struct Sensor {
  double rate_hz = 120.0;
  double jitter = 0.1;      // fraction of the sample period
  double noise_mm = 0.3;    // standard deviation
  double noise_corr = 0.0;  // AR(1) correlation of successive noise samples
  double dropout = 0.0;     // per-sample probability of a gap
  double gap_s[2] = {0.015, 0.08};
  // Tremor: sinusoids (amplitude, frequency, direction, phase).
  struct Tremor {
    double mm, hz, phase;
    glm::dvec3 dir;
  };
  std::vector<Tremor> tremor;
};

LabelledDrag sample(const Motion& m, Gesture label, const char* family, const Sensor& s, std::mt19937& rng) {
  LabelledDrag d;
  d.label = label;
  d.family = family;
  d.rate_hz = s.rate_hz;
  const glm::dquat frame = random_rotation(rng);
  const glm::dvec3 start(uniform(rng, 100, 500), uniform(rng, -300, 300), uniform(rng, -200, 250));
  std::normal_distribution<double> g(0.0, 1.0);
  glm::dvec3 n(g(rng), g(rng), g(rng));
  n *= s.noise_mm;
  const double fresh = std::sqrt(1.0 - s.noise_corr * s.noise_corr);
  const double period = 1.0 / s.rate_hz;
  for (double t = 0.0; t <= m.end(); t += period * uniform(rng, 1.0 - s.jitter, 1.0 + s.jitter)) {
    if (!d.t.empty() && chance(rng, s.dropout)) {  // the tracker lost the pen for a moment
      t += uniform(rng, s.gap_s[0], s.gap_s[1]);
      if (t > m.end()) break;
    }
    glm::dvec3 tremor(0.0);
    for (const Sensor::Tremor& tr : s.tremor) tremor += tr.dir * (tr.mm * std::sin(2.0 * kPi * tr.hz * t + tr.phase));
    n = s.noise_corr * n + fresh * s.noise_mm * glm::dvec3(g(rng), g(rng), g(rng));
    d.t.push_back(t);
    d.p.push_back(start + frame * (m.at(t) + tremor) + n);
  }
  return d;
}

glm::dvec3 random_direction(std::mt19937& rng, double z = 1.0) {
  for (;;) {
    const glm::dvec3 v(uniform(rng, -1, 1), uniform(rng, -1, 1), z * uniform(rng, -1, 1));
    const double l = glm::length(v);
    if (l > 0.2 && l <= 1.0) return v / l;
  }
}
glm::dvec3 in_plane(double angle) { return glm::dvec3(std::cos(angle), std::sin(angle), 0.0); }
glm::dvec3 perpendicular(const glm::dvec3& d) {
  const glm::dvec3 c = glm::cross(d, glm::dvec3(0, 0, 1));
  return glm::length(c) > 1e-6 ? glm::normalize(c) : glm::dvec3(1, 0, 0);
}
// `v` turned by `angle` about `axis` (unit).
glm::dvec3 turned(const glm::dvec3& v, const glm::dvec3& axis, double angle) { return glm::angleAxis(angle, axis) * v; }

// ---------------------------------------------------------------------------
// The wide generator.

struct WideStyle {
  double speed;           // scales move speeds
  double loop_radius;     // mm, mean of the two semi-axes (geometric)
  double loop_aspect;     // a usual loop's axes ratio
  double long_aspect;     // an elongated loop's
  double loop_turns;      // 1 = exactly one turn
  double relaxed_loop_s;  // duration of a relaxed loop
  double shake_hz, shake_mm;
  double slow_hz, slow_mm;  // slow wide shakes
  double drift_mm;          // how far the hand travels during a drifting shake
  double opening;           // shakes trace a flat ellipse: minor / major
  double move_bow;
  double hesitation_s;
  Sensor sensor;
};

WideStyle wide_user(std::mt19937& rng) {
  WideStyle u;
  u.speed = uniform(rng, 0.5, 1.6);
  u.loop_radius = uniform(rng, 12.0, 50.0);
  u.loop_aspect = uniform(rng, 1.0, 1.6);
  u.long_aspect = uniform(rng, 1.8, 2.6);
  u.loop_turns = uniform(rng, 1.0, 1.25);
  u.relaxed_loop_s = uniform(rng, 1.0, 2.0);
  u.shake_hz = uniform(rng, 3.0, 6.5);
  u.shake_mm = uniform(rng, 10.0, 40.0);
  u.slow_hz = uniform(rng, 1.2, 2.5);
  u.slow_mm = uniform(rng, 25.0, 70.0);
  u.drift_mm = uniform(rng, 50.0, 150.0);
  u.opening = uniform(rng, 0.0, 0.12);
  u.move_bow = uniform(rng, 0.0, 0.3);
  u.hesitation_s = uniform(rng, 0.1, 0.5);
  const double rates[] = {60.0, 72.0, 90.0, 100.0, 120.0, 144.0, 180.0, 200.0, 240.0};
  u.sensor.rate_hz = rates[uniform_int(rng, 0, 8)];
  u.sensor.noise_mm = uniform(rng, 0.1, 1.0);
  u.sensor.dropout = chance(rng, 0.5) ? uniform(rng, 0.0, 0.02) : 0.0;
  const double tremor_mm = uniform(rng, 0.0, 0.8), tremor_hz = uniform(rng, 8.0, 12.0);
  u.sensor.tremor = {{tremor_mm, tremor_hz, uniform(rng, 0, 2 * kPi), {1, 0, 0}},
                     {tremor_mm, 1.1 * tremor_hz, uniform(rng, 0, 2 * kPi), {0, 1, 0}},
                     {0.5 * tremor_mm, 0.9 * tremor_hz, uniform(rng, 0, 2 * kPi), {0, 0, 1}}};
  return u;
}

double move_duration(const WideStyle& u, double length, std::mt19937& rng) {
  return std::max(0.25, length / (450.0 * u.speed)) * uniform(rng, 0.9, 1.3);
}

// A min-jerk move from the motion's end, bowed sideways by `bow` x length.
void wide_move(Motion& m, const glm::dvec3& dir, double length, double duration, double bow) {
  const glm::dvec3 from = m.last(), side = perpendicular(dir);
  m.segment(duration, [&](double s) {
    const double k = min_jerk(s);
    return from + dir * (length * k) + side * (bow * length * 4.0 * k * (1.0 - k));
  });
}

void wide_plain_move(Motion& m, const WideStyle& u, std::mt19937& rng, double length) {
  const glm::dvec3 dir = random_direction(rng, 0.5);
  wide_move(m, dir, length, move_duration(u, length, rng), u.move_bow * uniform(rng, -1.0, 1.0));
}

// A loop from the motion's end: an ellipse (semi-axes r sqrt(aspect) and
// r / sqrt(aspect)) entered at a random point, `turns` times round, slightly
// spiral and out of plane, with an optional hesitation.
void wide_loop(Motion& m, const WideStyle& u, std::mt19937& rng, double aspect, double duration, double pause_s) {
  const double r = u.loop_radius * uniform(rng, 0.8, 1.25);
  const double a = r * std::sqrt(aspect), b = r / std::sqrt(aspect);
  const double turns = u.loop_turns * uniform(rng, 0.93, 1.1);
  const double psi = uniform(rng, 0, 2 * kPi), phi0 = uniform(rng, 0, 2 * kPi), sense = chance(rng, 0.5) ? 1 : -1;
  const double spiral = uniform(rng, -0.15, 0.15), wobble = uniform(rng, 0.0, 0.2), phz = uniform(rng, 0, 2 * kPi);
  const double ease = uniform(rng, 0.0, 0.15);
  const double c = std::cos(psi), s_ = std::sin(psi);
  auto ellipse = [&](double th, double scale) {
    const double x = scale * a * std::cos(th), y = scale * b * std::sin(th);
    return glm::dvec3(c * x - s_ * y, s_ * x + c * y, 0.0);
  };
  // A short lead-in along the loop's first tangent.
  if (chance(rng, 0.3)) {
    const glm::dvec3 tangent = glm::normalize(ellipse(phi0 + sense * 0.01, 1.0) - ellipse(phi0, 1.0));
    const glm::dvec3 from = m.last();
    const double len = uniform(rng, 3.0, 15.0);
    m.segment(
        uniform(rng, 0.05, 0.15), [&](double s) { return from + tangent * (len * s); }, 30);
  }
  const glm::dvec3 from = m.last();
  const double total = 2.0 * kPi * turns;
  auto point = [&](double th) {
    const double scale = 1.0 + spiral * th / (2.0 * kPi);
    return from + ellipse(phi0 + sense * th, scale) - ellipse(phi0, 1.0) +
           glm::dvec3(0, 0, wobble * r * (std::sin(th + phz) - std::sin(phz)));
  };
  auto theta = [&](double s) { return total * (s - ease * std::sin(2.0 * kPi * s) / (2.0 * kPi)); };
  const double split = pause_s > 0.0 ? uniform(rng, 0.25, 0.75) : 1.0;
  m.segment(
      duration * split, [&](double s) { return point(theta(s * split)); }, 300);
  if (pause_s > 0.0) {
    m.hold(pause_s);
    m.segment(
        duration * (1.0 - split), [&](double s) { return point(theta(split + s * (1.0 - split))); }, 300);
  }
}

// A shake from the motion's end: strokes between alternating extremes along
// an axis (a sinusoid when the amplitudes are equal), the ellipse opened by
// `opening`, `reversals` reversals, while the hand drifts by `drift`.
void wide_shake(Motion& m, std::mt19937& rng, double hz, double amp, int reversals, double opening,
                const glm::dvec3& drift) {
  const double psi = uniform(rng, 0, 2 * kPi);
  const glm::dvec3 axis = in_plane(psi), lateral = in_plane(psi + kPi / 2);
  // Extremes: phase pi/2 + k pi. End at an extreme (the last one is no
  // reversal) or half a stroke after it.
  const bool end_back = chance(rng, 0.5);
  const int extremes = end_back ? reversals : reversals + 1;
  std::vector<double> amps(static_cast<std::size_t>(extremes) + 2);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double& x : amps) x = amp * std::clamp(1.0 + 0.15 * g(rng), 0.6, 1.4);
  // Phase nodes and their times.
  std::vector<double> phase{0.0}, time{0.0};
  const double half = 0.5 / hz;
  phase.push_back(kPi / 2), time.push_back(half / 2 * uniform(rng, 0.85, 1.15));
  for (int k = 1; k < extremes; ++k)
    phase.push_back(phase.back() + kPi), time.push_back(time.back() + half * uniform(rng, 0.85, 1.15));
  if (end_back)
    phase.push_back(phase.back() + kPi / 2), time.push_back(time.back() + half / 2 * uniform(rng, 0.85, 1.15));
  const double duration = time.back();
  const bool linear_drift = chance(rng, 0.5);
  const glm::dvec3 bend = perpendicular(glm::length(drift) > 0 ? glm::normalize(drift) : axis) *
                          (glm::length(drift) * uniform(rng, -0.2, 0.2));
  const glm::dvec3 from = m.last();
  m.segment(
      duration,
      [&](double s) {
        const double tt = s * duration;
        std::size_t i = 1;
        while (i + 1 < time.size() && time[i] < tt) ++i;
        const double w = std::clamp((tt - time[i - 1]) / (time[i] - time[i - 1]), 0.0, 1.0);
        const double ph = phase[i - 1] + w * (phase[i] - phase[i - 1]);
        // The amplitude of the current half cycle, blended between extremes.
        const double node = ph / kPi - 0.5;
        const int k = std::clamp(static_cast<int>(std::floor(node)), 0, extremes);
        const double f = std::clamp(node - k, 0.0, 1.0);
        const double am = amps[static_cast<std::size_t>(k)] * (1.0 - f) + amps[static_cast<std::size_t>(k) + 1] * f;
        const double dp = linear_drift ? s : min_jerk(s);
        return from + axis * (am * std::sin(ph)) + lateral * (opening * am * (1.0 - std::cos(ph))) + drift * dp +
               bend * (4.0 * s * (1.0 - s));
      },
      std::max(200, static_cast<int>(duration * 1000)));
}

LabelledDrag wide_drag(const WideStyle& u, int family, std::mt19937& rng) {
  const auto& fams = drag_families(DragSet::Wide);
  const DragFamily& fam = fams[static_cast<std::size_t>(family)];
  const std::string name = fam.name;
  Motion m;
  if (name == "straight drag") {
    wide_plain_move(m, u, rng, uniform(rng, 40.0, 400.0));
  } else if (name == "curved drag") {
    const double length = uniform(rng, 60.0, 400.0);
    const glm::dvec3 dir = random_direction(rng, 0.5), side = perpendicular(dir);
    const double duration = move_duration(u, length, rng) * uniform(rng, 1.0, 1.3);
    if (chance(rng, 0.6)) {  // a C: an arc turning by alpha
      const double alpha = uniform(rng, 60.0, 170.0) * kPi / 180.0, sign = chance(rng, 0.5) ? 1 : -1;
      const double radius = length / (2.0 * std::sin(alpha / 2));
      m.segment(duration, [&](double s) {
        const double ph = alpha * min_jerk(s) - alpha / 2;
        return dir * (radius * (std::sin(ph) + std::sin(alpha / 2))) +
               side * (sign * radius * (std::cos(alpha / 2) - std::cos(ph)));
      });
    } else {  // an S
      const double amp = uniform(rng, 0.05, 0.2) * length;
      m.segment(duration, [&](double s) {
        const double k = min_jerk(s);
        return dir * (length * k) + side * (amp * std::sin(2.0 * kPi * k));
      });
    }
  } else if (name == "hesitant drag") {
    const glm::dvec3 dir = random_direction(rng, 0.5);
    const double l1 = uniform(rng, 30.0, 200.0), l2 = uniform(rng, 30.0, 200.0);
    wide_move(m, dir, l1, move_duration(u, l1, rng), u.move_bow * uniform(rng, -1.0, 1.0));
    m.hold(u.hesitation_s * uniform(rng, 0.7, 1.3));
    const glm::dvec3 dir2 = glm::normalize(turned(dir, glm::dvec3(0, 0, 1), uniform(rng, -1.05, 1.05)) +
                                           glm::dvec3(0, 0, uniform(rng, -0.2, 0.2)));
    wide_move(m, dir2, l2, move_duration(u, l2, rng), u.move_bow * uniform(rng, -1.0, 1.0));
  } else if (name == "corrected drag") {
    const glm::dvec3 dir = random_direction(rng, 0.5);
    const double length = uniform(rng, 60.0, 400.0);
    wide_move(m, dir, length, move_duration(u, length, rng), u.move_bow * uniform(rng, -1.0, 1.0));
    const int corrections = uniform_int(rng, 1, 2);
    double size = uniform(rng, 3.0, 10.0);
    glm::dvec3 back = -dir;
    for (int k = 0; k < corrections; ++k) {
      if (chance(rng, 0.5)) m.hold(uniform(rng, 0.0, 0.12));
      const glm::dvec3 cd = turned(back, glm::dvec3(0, 0, 1), uniform(rng, -1.05, 1.05));
      wide_move(m, cd, size, uniform(rng, 0.12, 0.25), 0.0);
      back = -back;
      size *= 0.5;
    }
  } else if (name == "doubled-back drag") {
    const glm::dvec3 dir = random_direction(rng, 0.5);
    const double l1 = uniform(rng, 40.0, 250.0), l2 = l1 * uniform(rng, 0.3, 1.0);
    wide_move(m, dir, l1, move_duration(u, l1, rng), u.move_bow * uniform(rng, -0.5, 0.5));
    if (chance(rng, 0.5)) m.hold(uniform(rng, 0.0, 0.25));
    const glm::dvec3 back = turned(-dir, glm::dvec3(0, 0, 1), uniform(rng, -0.7, 0.7));
    wide_move(m, back, l2, move_duration(u, l2, rng), u.move_bow * uniform(rng, -0.5, 0.5));
  } else if (name == "slow drag") {
    const glm::dvec3 dir = random_direction(rng, 0.5), side = perpendicular(dir);
    const double length = uniform(rng, 40.0, 300.0), duration = length / uniform(rng, 80.0, 200.0);
    const double sway = uniform(rng, 1.0, 4.0), sway_hz = uniform(rng, 0.8, 2.5), ph = uniform(rng, 0, 2 * kPi);
    const double bow = u.move_bow * uniform(rng, -1.0, 1.0);
    m.segment(
        duration,
        [&](double s) {
          const double k = min_jerk(s);
          return dir * (length * k) + side * (bow * length * 4.0 * k * (1.0 - k) +
                                              sway * (std::sin(2 * kPi * sway_hz * s * duration + ph) - std::sin(ph)));
        },
        400);
  } else if (fam.label == Gesture::Copy) {
    double aspect = u.loop_aspect * uniform(rng, 0.9, 1.1), duration = 0.0, pause = 0.0;
    const double circumference = 2.0 * kPi * u.loop_radius * (std::sqrt(aspect) + 1.0 / std::sqrt(aspect)) / 2.0;
    const double quick =
        std::clamp(u.loop_turns * circumference / (350.0 * u.speed), 0.25, 0.6) * uniform(rng, 0.9, 1.1);
    const double relaxed = std::clamp(u.relaxed_loop_s * uniform(rng, 0.85, 1.15), 1.0, 2.2);
    if (name == "quick loop") {
      duration = quick;
    } else if (name == "relaxed loop") {
      duration = relaxed;
    } else if (name == "elongated loop") {
      aspect = std::min(2.8, u.long_aspect * uniform(rng, 0.9, 1.1));
      duration = chance(rng, 0.5) ? quick : relaxed;
    } else {  // hesitant loop
      duration = chance(rng, 0.5) ? quick : relaxed;
      pause = std::clamp(u.hesitation_s * uniform(rng, 0.5, 1.0), 0.1, 0.4);
    }
    wide_loop(m, u, rng, aspect, duration, pause);
    if (chance(rng, 0.3)) m.hold(uniform(rng, 0.05, 0.3));
    wide_plain_move(m, u, rng, uniform(rng, 40.0, 300.0));
  } else {
    double hz = u.shake_hz * uniform(rng, 0.85, 1.15), amp = u.shake_mm * uniform(rng, 0.8, 1.25);
    int reversals = uniform_int(rng, 4, 8);
    glm::dvec3 drift = random_direction(rng) * uniform(rng, 0.0, 40.0);
    if (name == "drifting shake") {
      // The hand travels at its own pace (40-200 mm/s) while it shakes: the
      // shake lasts as long as the travel.
      hz = u.shake_hz * uniform(rng, 0.75, 1.1);
      const double drift_mm = std::clamp(u.drift_mm * uniform(rng, 0.8, 1.2), 50.0, 150.0);
      const double travel_s = drift_mm / uniform(rng, 40.0, 200.0);
      drift = random_direction(rng) * drift_mm;
      // Shaking while travelling still reverses: the travel is slower than the
      // shake's own strokes (at most 60% of their peak speed), else it would
      // be a stutter, not a shake.
      const double peak = 2.0 * kPi * hz * amp;
      const double travel = std::max(travel_s, drift_mm / (0.6 * peak));
      reversals = std::clamp(static_cast<int>(std::lround(2.0 * hz * travel)), uniform_int(rng, 3, 8), 16);
    } else if (name == "slow wide shake") {
      hz = u.slow_hz * uniform(rng, 0.85, 1.15);
      amp = u.slow_mm * uniform(rng, 0.8, 1.25);
      reversals = uniform_int(rng, 2, 3);
      drift = random_direction(rng) * uniform(rng, 0.0, 40.0);
    } else if (name == "held shake") {
      m.hold(uniform(rng, 0.15, 0.5));
      reversals = uniform_int(rng, 3, 8);
    }
    wide_shake(m, rng, hz, amp, reversals, u.opening * uniform(rng, 0.5, 1.5), drift);
  }
  Sensor s = u.sensor;
  s.noise_mm *= uniform(rng, 0.7, 1.3);
  return sample(m, fam.label, fam.name, s, rng);
}

// ---------------------------------------------------------------------------
// The independent generator: splines through waypoints timed by the
// two-thirds power law.

// Centripetal Catmull-Rom through `w` (ends extended by reflection), dense.
std::vector<glm::dvec3> catmull_rom(const std::vector<glm::dvec3>& w, int per_segment = 60) {
  std::vector<glm::dvec3> q;
  q.push_back(w.front());
  if (w.size() < 2) return q;
  std::vector<glm::dvec3> e;
  e.push_back(2.0 * w[0] - w[1]);
  e.insert(e.end(), w.begin(), w.end());
  e.push_back(2.0 * w[w.size() - 1] - w[w.size() - 2]);
  auto knot = [](const glm::dvec3& a, const glm::dvec3& b) { return std::max(1e-6, std::sqrt(glm::length(b - a))); };
  for (std::size_t i = 1; i + 2 < e.size(); ++i) {
    const glm::dvec3 &p0 = e[i - 1], &p1 = e[i], &p2 = e[i + 1], &p3 = e[i + 2];
    const double t0 = 0.0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
    for (int k = 1; k <= per_segment; ++k) {
      const double t = t1 + (t2 - t1) * k / per_segment;
      const glm::dvec3 a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1;
      const glm::dvec3 a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2;
      const glm::dvec3 a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3;
      const glm::dvec3 b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
      const glm::dvec3 b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
      q.push_back((t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2);
    }
  }
  return q;
}

// Times along a dense path from rest to rest: speed ~ curvature^-1/3 under a
// bell envelope; returned in seconds for a total `duration`, or scaled so
// that arc length `fit_s_mm` is reached after `fit_t` seconds.
std::vector<double> power_law_times(const std::vector<glm::dvec3>& q, double duration, double fit_s_mm = -1.0,
                                    double fit_t = 0.0) {
  const std::size_t n = q.size();
  std::vector<double> s(n, 0.0), t(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) s[i] = s[i - 1] + glm::length(q[i] - q[i - 1]);
  const double total = std::max(s.back(), 1e-9);
  for (std::size_t i = 1; i < n; ++i) {
    double kappa = 1.0 / 300.0;
    if (i + 1 < n) {
      const glm::dvec3 a = q[i] - q[i - 1], b = q[i + 1] - q[i];
      const double la = glm::length(a), lb = glm::length(b);
      if (la > 1e-9 && lb > 1e-9) {
        const double sin_angle = glm::length(glm::cross(a, b)) / (la * lb);
        const double cos_angle = glm::dot(a, b) / (la * lb);
        const double angle = std::atan2(sin_angle, cos_angle);
        kappa = std::max(kappa, angle / (0.5 * (la + lb)));
      }
    }
    const double u = 0.5 * (s[i] + s[i - 1]) / total;
    const double envelope = std::pow(std::max(1e-4, std::sin(kPi * u)), 0.6);
    const double v = std::pow(kappa, -1.0 / 3.0) * std::max(0.05, envelope);
    t[i] = t[i - 1] + (s[i] - s[i - 1]) / v;
  }
  double scale = duration / std::max(t.back(), 1e-12);
  if (fit_s_mm >= 0.0) {
    const std::size_t j = static_cast<std::size_t>(std::lower_bound(s.begin(), s.end(), fit_s_mm) - s.begin());
    scale = fit_t / std::max(t[std::min(j, n - 1)], 1e-12);
  }
  for (double& x : t) x *= scale;
  return t;
}

// Appends a rest-to-rest piece through waypoints (the first is the motion's end).
void spline_piece(Motion& m, std::vector<glm::dvec3> w, double duration, double fit_s_mm = -1.0, double fit_t = 0.0) {
  w.insert(w.begin(), m.last());
  const std::vector<glm::dvec3> q = catmull_rom(w);
  const std::vector<double> t = power_law_times(q, duration, fit_s_mm, fit_t);
  const double t0 = m.end();
  for (std::size_t i = 1; i < q.size(); ++i) {
    m.t.push_back(t0 + t[i]);
    m.p.push_back(q[i]);
  }
}

double path_length(glm::dvec3 from, const std::vector<glm::dvec3>& w) {
  double l = 0.0;
  for (const glm::dvec3& p : w) l += glm::length(p - from), from = p;
  return l;
}

struct IndependentStyle {
  double speed_mm_s;  // mean speed of a plain drag
  double scatter;     // lateral scatter of a drag's waypoints, fraction of its length
  double loop_radius, loop_aspect, loop_jitter, loop_turns;
  int loop_points;
  double loop_s, relaxed_loop_s;
  double shake_hz, shake_mm, shake_jitter;
  bool shake_stops;  // strokes stop at each end (else one spline through them)
  Sensor sensor;
};

IndependentStyle independent_user(std::mt19937& rng) {
  IndependentStyle u;
  u.speed_mm_s = uniform(rng, 150.0, 700.0);
  u.scatter = uniform(rng, 0.0, 0.1);
  u.loop_radius = uniform(rng, 12.0, 55.0);
  u.loop_aspect = uniform(rng, 1.0, 2.4);
  u.loop_jitter = uniform(rng, 0.0, 0.15);
  u.loop_turns = uniform(rng, 0.95, 1.25);
  u.loop_points = uniform_int(rng, 5, 8);
  u.loop_s = uniform(rng, 0.3, 0.8);
  u.relaxed_loop_s = uniform(rng, 1.0, 2.0);
  u.shake_hz = uniform(rng, 1.5, 5.0);
  u.shake_mm = uniform(rng, 10.0, 60.0);
  u.shake_jitter = uniform(rng, 0.0, 0.2);
  u.shake_stops = chance(rng, 0.5);
  u.sensor.rate_hz = uniform(rng, 60.0, 240.0);
  u.sensor.jitter = 0.05;
  u.sensor.noise_mm = uniform(rng, 0.1, 0.8);
  u.sensor.noise_corr = uniform(rng, 0.3, 0.9);
  u.sensor.dropout = chance(rng, 0.5) ? uniform(rng, 0.0, 0.015) : 0.0;
  u.sensor.gap_s[0] = 0.015, u.sensor.gap_s[1] = 0.06;
  const double tremor = uniform(rng, 0.0, 0.7);
  for (int k = 0; k < 3; ++k)
    u.sensor.tremor.push_back(
        {tremor / std::sqrt(3.0), uniform(rng, 6.0, 12.0), uniform(rng, 0, 2 * kPi), random_direction(rng)});
  return u;
}

LabelledDrag independent_drag(const IndependentStyle& u, int family, std::mt19937& rng) {
  const DragFamily& fam = drag_families(DragSet::Independent)[static_cast<std::size_t>(family)];
  const std::string name = fam.name;
  std::normal_distribution<double> g(0.0, 1.0);
  Motion m;
  const double speed = u.speed_mm_s * uniform(rng, 0.8, 1.25);
  // Waypoints of a drag of `length` along `dir` from `from`, scattered.
  auto drag_points = [&](glm::dvec3 from, glm::dvec3 dir, double length) {
    std::vector<glm::dvec3> w;
    const int inner = uniform_int(rng, 1, 3);
    const glm::dvec3 side = perpendicular(dir), up = glm::cross(dir, side);
    for (int k = 1; k <= inner; ++k) {
      const double f = (k + 0.2 * g(rng)) / (inner + 1);
      w.push_back(from + dir * (length * f) + (side * g(rng) + up * (0.3 * g(rng))) * (u.scatter * length));
    }
    w.push_back(from + dir * length);
    return w;
  };
  if (fam.label == Gesture::Move) {
    const glm::dvec3 dir = random_direction(rng, 0.5);
    const double length = uniform(rng, 30.0, 350.0);
    if (name == "spline drag") {
      const auto w = drag_points(m.last(), dir, length);
      spline_piece(m, w, std::max(0.25, path_length(m.last(), w) / speed));
    } else if (name == "spline drag doubling back") {
      const auto w1 = drag_points(m.last(), dir, length);
      spline_piece(m, w1, std::max(0.25, path_length(m.last(), w1) / speed));
      m.hold(uniform(rng, 0.0, 0.2));
      const glm::dvec3 back = turned(-dir, perpendicular(dir), uniform(rng, -0.6, 0.6));
      const auto w2 = drag_points(m.last(), back, length * uniform(rng, 0.3, 1.0));
      spline_piece(m, w2, std::max(0.25, path_length(m.last(), w2) / speed));
    } else {  // spline drag with a stop
      const double f = uniform(rng, 0.3, 0.7);
      const auto w1 = drag_points(m.last(), dir, length * f);
      spline_piece(m, w1, std::max(0.2, path_length(m.last(), w1) / speed));
      m.hold(uniform(rng, 0.1, 0.5));
      const glm::dvec3 dir2 = turned(dir, perpendicular(dir), uniform(rng, -0.8, 0.8));
      const auto w2 = drag_points(m.last(), dir2, length * (1.0 - f));
      spline_piece(m, w2, std::max(0.2, path_length(m.last(), w2) / speed));
    }
  } else if (fam.label == Gesture::Copy) {
    const double r = u.loop_radius * uniform(rng, 0.8, 1.25), aspect = u.loop_aspect * uniform(rng, 0.9, 1.1);
    const double a = r * std::sqrt(aspect), b = r / std::sqrt(aspect);
    const double turns = u.loop_turns * uniform(rng, 0.95, 1.05);
    const double phi0 = uniform(rng, 0, 2 * kPi), sense = chance(rng, 0.5) ? 1 : -1;
    auto ellipse = [&](double th) { return glm::dvec3(a * std::cos(th), b * std::sin(th), 0.0); };
    std::vector<glm::dvec3> w;
    const int n = static_cast<int>(std::lround(u.loop_points * turns));
    for (int k = 1; k <= n; ++k) {
      const double th = phi0 + sense * 2.0 * kPi * turns * k / n;
      const double jitter = 1.0 + u.loop_jitter * std::clamp(g(rng), -2.0, 2.0);
      w.push_back(ellipse(th) * jitter - ellipse(phi0) + glm::dvec3(0, 0, 0.1 * r * g(rng)));
    }
    const double loop_mm = path_length(glm::dvec3(0.0), w) * 1.05;
    const glm::dvec3 dir = random_direction(rng, 0.5);
    const auto tail = drag_points(w.back(), dir, uniform(rng, 30.0, 300.0));
    w.insert(w.end(), tail.begin(), tail.end());
    const double loop_s = name == "spline loop" ? u.loop_s * uniform(rng, 0.85, 1.15)
                                                : std::clamp(u.relaxed_loop_s * uniform(rng, 0.85, 1.15), 1.0, 2.2);
    spline_piece(m, w, 0.0, loop_mm, loop_s);
  } else {
    const double hz = u.shake_hz * uniform(rng, 0.85, 1.15), amp = u.shake_mm * uniform(rng, 0.8, 1.25);
    const int extremes = uniform_int(rng, 3, 9);
    const double drift_mm = name == "spline drifting shake" ? uniform(rng, 50.0, 150.0) : uniform(rng, 0.0, 40.0);
    const glm::dvec3 drift = random_direction(rng) * drift_mm, axis = random_direction(rng, 0.3);
    const glm::dvec3 side = perpendicular(axis);
    std::vector<glm::dvec3> ends;
    for (int k = 0; k < extremes; ++k) {
      const double sign = k % 2 == 0 ? 1.0 : -1.0;
      const double f = static_cast<double>(k + 1) / extremes;
      ends.push_back(axis * (sign * amp * (1.0 + u.shake_jitter * std::clamp(g(rng), -2.0, 2.0))) +
                     side * (amp * u.shake_jitter * g(rng)) + drift * f);
    }
    if (chance(rng, 0.5)) ends.push_back(0.5 * (ends[ends.size() - 1] + ends[ends.size() - 2]));  // half a stroke back
    const double stroke_s = 0.5 / hz;
    if (u.shake_stops) {
      for (std::size_t k = 0; k < ends.size(); ++k) {
        const double d = k == 0 || k + 1 == ends.size() ? 0.6 * stroke_s : stroke_s;
        spline_piece(m, {ends[k]}, d * uniform(rng, 0.85, 1.15));
        if (chance(rng, 0.3)) m.hold(uniform(rng, 0.0, 0.03));
      }
    } else {
      spline_piece(m, ends, stroke_s * (static_cast<double>(ends.size()) - 0.4) * uniform(rng, 0.9, 1.1));
    }
  }
  Sensor s = u.sensor;
  s.noise_mm *= uniform(rng, 0.7, 1.3);
  return sample(m, fam.label, fam.name, s, rng);
}

std::mt19937 user_rng(DragSet set, std::uint32_t user) {
  std::seed_seq seq{0x5eed6e57u, static_cast<std::uint32_t>(set), user};
  return std::mt19937(seq);
}

}  // namespace

const char* drag_set_name(DragSet set) {
  switch (set) {
    case DragSet::Classic:
      return "classic";
    case DragSet::Wide:
      return "wide";
    case DragSet::Independent:
      return "independent";
  }
  return "?";
}

std::optional<DragSet> parse_drag_set(std::string_view name) {
  for (DragSet s : {DragSet::Classic, DragSet::Wide, DragSet::Independent})
    if (name == drag_set_name(s)) return s;
  return std::nullopt;
}

const std::vector<DragFamily>& drag_families(DragSet set) {
  static const std::vector<DragFamily> classic = {
      {"classic drag", Gesture::Move}, {"classic loop", Gesture::Copy}, {"classic shake", Gesture::Delete}};
  static const std::vector<DragFamily> wide = {
      {"straight drag", Gesture::Move},     {"curved drag", Gesture::Move},       {"hesitant drag", Gesture::Move},
      {"corrected drag", Gesture::Move},    {"doubled-back drag", Gesture::Move}, {"slow drag", Gesture::Move},
      {"quick loop", Gesture::Copy},        {"relaxed loop", Gesture::Copy},      {"elongated loop", Gesture::Copy},
      {"hesitant loop", Gesture::Copy},     {"quick shake", Gesture::Delete},     {"drifting shake", Gesture::Delete},
      {"slow wide shake", Gesture::Delete}, {"held shake", Gesture::Delete}};
  static const std::vector<DragFamily> independent = {{"spline drag", Gesture::Move},
                                                      {"spline drag doubling back", Gesture::Move},
                                                      {"spline drag with a stop", Gesture::Move},
                                                      {"spline loop", Gesture::Copy},
                                                      {"spline relaxed loop", Gesture::Copy},
                                                      {"spline shake", Gesture::Delete},
                                                      {"spline drifting shake", Gesture::Delete}};
  return set == DragSet::Classic ? classic : set == DragSet::Wide ? wide : independent;
}

const char* user_split_name(UserSplit split) { return split == UserSplit::Tuning ? "tuning" : "held-out"; }

std::optional<UserSplit> parse_user_split(std::string_view name) {
  if (name == "tuning") return UserSplit::Tuning;
  if (name == "held-out") return UserSplit::HeldOut;
  return std::nullopt;
}

std::vector<LabelledDrag> generate_user(DragSet set, std::uint32_t user, int per_family) {
  std::mt19937 rng = user_rng(set, user);
  std::vector<LabelledDrag> out;
  const int families = static_cast<int>(drag_families(set).size());
  if (set == DragSet::Classic) {
    const UserStyle style = random_user(rng);
    for (int k = 0; k < per_family; ++k)
      for (const DragFamily& f : drag_families(set)) {
        out.push_back(generate_drag(style, f.label, rng));
        out.back().family = f.name;
      }
  } else if (set == DragSet::Wide) {
    const WideStyle style = wide_user(rng);
    for (int k = 0; k < per_family; ++k)
      for (int f = 0; f < families; ++f) out.push_back(wide_drag(style, f, rng));
  } else {
    const IndependentStyle style = independent_user(rng);
    for (int k = 0; k < per_family; ++k)
      for (int f = 0; f < families; ++f) out.push_back(independent_drag(style, f, rng));
  }
  return out;
}

std::vector<LabelledDrag> generate_users(DragSet set, UserSplit split, int users, int per_family, std::uint32_t first) {
  std::vector<LabelledDrag> out;
  const std::uint32_t begin = (split == UserSplit::Tuning ? 1u : kHeldOutFirstUser) + first;
  for (int u = 0; u < users; ++u) {
    const std::uint32_t id = begin + static_cast<std::uint32_t>(u);
    if (split == UserSplit::Tuning && id >= kHeldOutFirstUser) break;  // never a held-out user
    auto drags = generate_user(set, id, per_family);
    out.insert(out.end(), std::make_move_iterator(drags.begin()), std::make_move_iterator(drags.end()));
  }
  return out;
}

input::Trace drag_trace(const LabelledDrag& d) {
  input::Trace trace;
  trace.screen_frame = true;
  const double dt = 1.0 / d.rate_hz;
  auto sample = [&](double t, const glm::dvec3& p, std::uint32_t buttons) {
    trace.samples.push_back({t, input::TraceSensor::Pen, p, glm::dquat(1, 0, 0, 0), buttons});
  };
  for (int k = 10; k >= 1; --k) sample(-k * dt, d.p.front(), 0);
  for (std::size_t i = 0; i < d.t.size(); ++i) sample(d.t[i], d.p[i], 1);
  for (int k = 1; k <= 10; ++k) sample(d.t.back() + k * dt, d.p.back(), 0);
  const double t0 = trace.samples.front().t;
  for (auto& s : trace.samples) s.t -= t0;
  return trace;
}

int ConfusionMatrix::total() const {
  int n = 0;
  for (auto& row : counts)
    for (int c : row) n += c;
  return n;
}

double ConfusionMatrix::accuracy() const {
  const int n = total();
  return n ? static_cast<double>(counts[0][0] + counts[1][1] + counts[2][2]) / n : 0.0;
}

double ConfusionMatrix::moves_taken_for_delete() const {
  const int moves = counts[0][0] + counts[0][1] + counts[0][2];
  return moves ? static_cast<double>(counts[0][2]) / moves : 0.0;
}

ConfusionMatrix evaluate(const std::vector<LabelledDrag>& drags, const GestureOptions& options) {
  ConfusionMatrix m;
  GestureClassifier c(options);
  for (const LabelledDrag& d : drags) {
    c.reset();
    for (std::size_t i = 0; i < d.t.size(); ++i) c.add(d.t[i], d.p[i]);
    const Gesture g = c.finish();
    const bool noted = g == Gesture::Move && !c.fallback().empty();
    m.counts[index_of(d.label)][index_of(g)] += 1;
    m.decision_times[index_of(d.label)].push_back(c.decided_after_s());
    m.notes[index_of(d.label)] += noted;
    auto it = std::find_if(m.families.begin(), m.families.end(),
                           [&](const ConfusionMatrix::Family& f) { return f.name == d.family; });
    if (it == m.families.end()) {
      m.families.push_back({d.family, d.label});
      it = m.families.end() - 1;
    }
    it->counts[index_of(g)] += 1;
    it->notes += noted;
  }
  return m;
}

std::vector<LabelledDrag> generate_dataset(std::uint32_t seed, int users, int per_class) {
  std::vector<LabelledDrag> out;
  for (int u = 0; u < users; ++u) {
    std::mt19937 rng(seed * 1000003u + static_cast<std::uint32_t>(u));
    const UserStyle style = random_user(rng);
    for (int k = 0; k < per_class; ++k)
      for (Gesture g : {Gesture::Move, Gesture::Copy, Gesture::Delete}) out.push_back(generate_drag(style, g, rng));
  }
  return out;
}

}  // namespace spatial::game
