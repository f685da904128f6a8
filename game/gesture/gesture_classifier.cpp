#include "game/gesture/gesture_classifier.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace spatial::game {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
double angle_between(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la == 0.0 || lb == 0.0) return 0.0;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
}
}  // namespace

const char* gesture_name(Gesture g) {
  switch (g) {
    case Gesture::Undecided:
      return "undecided";
    case Gesture::Move:
      return "move";
    case Gesture::Copy:
      return "copy";
    case Gesture::Delete:
      return "delete";
  }
  return "?";
}

GestureClassifier::GestureClassifier(GestureOptions options) : options_(options), filter_(options.smoothing) {}

void GestureClassifier::reset() {
  filter_.reset();
  started_ = false;
  last_dt_ = 0.0;
  points_.clear();
  turning_ = glm::dvec3(0.0);
  refractory_ = 0;
  features_ = {};
  decision_ = Gesture::Undecided;
  decided_after_ = 0.0;
}

void GestureClassifier::decide(Gesture g) {
  if (decision_ != Gesture::Undecided) return;
  decision_ = g;
  decided_after_ = now_ - t0_;
}

Gesture GestureClassifier::late_rule() const {
  if (features_.reversals >= 2) return Gesture::Delete;
  // A short shake: it went back and forth (path twice its reach) through at
  // least one clear reversal. Moves travel about as far as their path.
  if (features_.reversals >= 1 && features_.path_mm >= options_.shake_path_ratio * features_.reach_mm &&
      features_.turning_deg < options_.loop_deg_late)
    return Gesture::Delete;
  if (features_.turning_deg >= options_.loop_deg_late && features_.reversals == 0)
    return roundness() >= options_.min_loop_roundness ? Gesture::Copy : Gesture::Delete;
  return Gesture::Move;
}

Gesture GestureClassifier::add(double t, const glm::dvec3& raw) {
  if (!started_) {
    started_ = true;
    t0_ = t;
  }
  const double dt = t - now_;
  now_ = t;
  if (dt > 0.0 && dt < 0.1) last_dt_ = dt;
  features_.elapsed_s = t - t0_;
  if (decision_ != Gesture::Undecided) return decision_;
  const glm::dvec3 p = filter_.filter(raw, t);
  if (points_.empty()) {
    points_.push_back(p);
  } else {
    // Resample along the path: a point every step_mm.
    for (int guard = 0; guard < 1000; ++guard) {
      const glm::dvec3 d = p - points_.back();
      const double len = glm::length(d);
      if (len < options_.step_mm) break;
      points_.push_back(points_.back() + d * (options_.step_mm / len));
      features_.path_mm += options_.step_mm;
      features_.reach_mm = std::max(features_.reach_mm, glm::length(points_.back() - points_.front()));
      on_resampled();
      if (decision_ != Gesture::Undecided) return decision_;
    }
  }
  // Decide by the deadline: now, if the next sample would come after it.
  if (features_.elapsed_s + 1.25 * last_dt_ > options_.decide_by_s) decide(late_rule());
  return decision_;
}

void GestureClassifier::on_resampled() {
  const int n = static_cast<int>(points_.size());
  features_.resampled = n;
  // Turning at the previous vertex.
  if (n >= 3) {
    const glm::dvec3 a = points_[n - 2] - points_[n - 3], b = points_[n - 1] - points_[n - 2];
    const glm::dvec3 axis = glm::cross(a, b);
    const double len = glm::length(axis);
    if (len > 0.0) turning_ += angle_between(a, b) * axis / len;
    features_.turning_deg = glm::length(turning_) * kDeg;
  }
  // Reversal at the vertex `chord` steps back.
  const int k = options_.chord;
  if (n >= 2 * k + 1) {
    const glm::dvec3 before = points_[n - 1 - k] - points_[n - 1 - 2 * k], after = points_[n - 1] - points_[n - 1 - k];
    if (refractory_ > 0) {
      --refractory_;
    } else if (angle_between(before, after) * kDeg > options_.reversal_deg) {
      ++features_.reversals;
      refractory_ = 2 * k;  // one reversal, not one per vertex around it
    }
  }
  if (features_.reversals >= options_.reversals_for_delete) return decide(Gesture::Delete);
  if (features_.reversals == 0 && features_.turning_deg >= options_.loop_deg) {
    // A loop is roundish; a flat ellipse traced back and forth is a shake
    // whose turns are too wide for the reversal test.
    features_.roundness = roundness();
    return decide(features_.roundness >= options_.min_loop_roundness ? Gesture::Copy : Gesture::Delete);
  }
  if (features_.reversals == 0 && features_.path_mm >= options_.move_path_mm &&
      features_.turning_deg < options_.move_turn_deg)
    return decide(Gesture::Move);
}

double GestureClassifier::roundness() const {
  // sqrt of the ratio of the two largest principal variances of the path.
  glm::dvec3 mean(0.0);
  for (const glm::dvec3& p : points_) mean += p;
  mean /= static_cast<double>(points_.size());
  glm::dmat3 cov(0.0);
  for (const glm::dvec3& p : points_) {
    const glm::dvec3 d = p - mean;
    cov += glm::outerProduct(d, d);
  }
  // Power iteration for the largest axis, then the largest variance orthogonal to it.
  glm::dvec3 v(1.0, 0.7, 0.3);
  for (int it = 0; it < 50; ++it) v = glm::normalize(cov * v + glm::dvec3(1e-12));
  const double l1 = glm::dot(v, cov * v);
  const glm::dmat3 deflated = cov - l1 * glm::outerProduct(v, v);
  glm::dvec3 w = glm::normalize(glm::cross(v, glm::dvec3(0.3, 1.0, 0.7)) + glm::dvec3(1e-12));
  for (int it = 0; it < 50; ++it) {
    w = deflated * w;
    w -= glm::dot(w, v) * v;
    const double len = glm::length(w);
    if (len == 0.0) return 0.0;
    w /= len;
  }
  const double l2 = glm::dot(w, deflated * w);
  return l1 > 0.0 ? std::sqrt(std::max(l2, 0.0) / l1) : 0.0;
}

Gesture GestureClassifier::finish() {
  decide(late_rule());
  return decision_;
}

}  // namespace spatial::game
