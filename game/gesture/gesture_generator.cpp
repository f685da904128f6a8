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
  const double rates[] = {60.0, 90.0, 120.0, 180.0, 240.0};
  d.rate_hz = rates[std::uniform_int_distribution<int>(0, 4)(rng)];
  const glm::dquat frame = random_rotation(rng);  // gesture plane and direction in 3D
  const glm::dvec3 start(uniform(rng, 100, 500), uniform(rng, -300, 300), uniform(rng, -200, 250));
  const double speed = u.speed * uniform(rng, 0.8, 1.25);
  // The motion as a function of time, in the gesture's own frame.
  std::vector<std::pair<double, glm::dvec3>> keys;  // dense path samples (t, local position)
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
    m.counts[index_of(d.label)][index_of(g)] += 1;
    m.decision_times[index_of(d.label)].push_back(c.decided_after_s());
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
