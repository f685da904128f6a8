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
// The angle between two chords, 0 unless both are at least `min_len` long
// (the chords across a reversal's tip can be almost nothing; their
// direction is then noise).
double chord_angle(const glm::dvec3& a, const glm::dvec3& b, double min_len) {
  return glm::length(a) >= min_len && glm::length(b) >= min_len ? angle_between(a, b) : 0.0;
}
double cosine(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  return la > 0.0 && lb > 0.0 ? glm::dot(a, b) / (la * lb) : 1.0;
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
  times_.clear();
  turning_at_.clear();
  turning_ = glm::dvec3(0.0);
  sum_n_ = sum_t_ = sum_tt_ = 0.0;
  sum_p_ = sum_tp_ = glm::dvec3(0.0);
  sum_pp_ = glm::dmat3(0.0);
  drift_ = glm::dvec3(0.0);
  area_ = glm::dvec3(0.0);
  corners_.clear();
  run_best_ = -1;
  run_angle_ = 0.0;
  features_ = {};
  decision_ = Gesture::Undecided;
  decided_after_ = 0.0;
  fallback_.clear();
}

void GestureClassifier::decide(Gesture g) {
  if (decision_ != Gesture::Undecided) return;
  decision_ = g;
  decided_after_ = now_ - t0_;
}

bool GestureClassifier::round(const Spread& s) const {
  return s.ratio >= options_.min_loop_roundness && s.minor_mm >= options_.min_loop_minor_mm;
}

double GestureClassifier::closure() const {
  const double path = std::max(features_.path_mm, 1e-9);
  return 4.0 * std::numbers::pi * glm::length(area_) / (path * path);
}

void GestureClassifier::take_roundness() {
  // The loop evidence: the path's shape where it was most loop-like (the
  // largest closure since the turning reached loop_deg_late; a copy's loop
  // is followed by a move that dilutes it).
  const double q = closure();
  if (features_.roundness >= 0.0 && q <= features_.closure) return;
  const Spread s = spread(drift_);
  features_.roundness = s.ratio;
  features_.minor_mm = s.minor_mm;
  features_.closure = q;
}

Gesture GestureClassifier::late_rule() const {
  const GestureFeatures& f = features_;
  const bool flat = f.closure_now < options_.loop_closure;  // the whole path
  if ((f.reversals >= options_.shake_reversals || f.max_turning_deg >= options_.circling_deg) && flat)
    return Gesture::Delete;
  if (f.max_turning_deg >= options_.loop_deg_late && f.closure >= options_.loop_closure &&
      f.roundness >= options_.min_loop_roundness && f.minor_mm >= options_.min_loop_minor_mm)
    return Gesture::Copy;
  // Two reversals of wide strokes: a slow shake (a plain drag reverses at most once).
  if (f.reversal_pair && (flat || f.max_turning_deg < options_.loop_deg_late)) return Gesture::Delete;
  if (f.reversals >= options_.shake_reversals) return Gesture::Delete;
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
    times_.push_back(0.0);
    on_resampled();
  } else {
    // Resample along the path: a point every step_mm.
    for (int guard = 0; guard < 1000; ++guard) {
      const glm::dvec3 d = p - points_.back();
      const double len = glm::length(d);
      if (len < options_.step_mm) break;
      const double f = options_.step_mm / len;
      points_.push_back(points_.back() + d * f);
      times_.push_back(times_.back() + f * std::max(0.0, features_.elapsed_s - times_.back()));
      features_.path_mm += options_.step_mm;
      features_.reach_mm = std::max(features_.reach_mm, glm::length(points_.back() - points_.front()));
      on_resampled();
      if (decision_ != Gesture::Undecided) return decision_;
    }
  }
  // Decide by the deadline: now, if the next sample would come after it.
  if (features_.elapsed_s + 1.25 * last_dt_ > options_.decide_by_s) finish();
  return decision_;
}

void GestureClassifier::on_resampled() {
  const int n = static_cast<int>(points_.size());
  features_.resampled = n;
  {
    const glm::dvec3 q = points_.back() - points_.front();
    const double t = times_.back();
    sum_n_ += 1.0, sum_t_ += t, sum_tt_ += t * t;
    sum_p_ += q, sum_tp_ += t * q;
    sum_pp_ += glm::outerProduct(q, q);
    if (n >= 2) area_ += 0.5 * glm::cross(points_[n - 2] - points_.front(), q);
  }
  // Turning at the vertex two steps back. A sharp turn's axis is taken over
  // the wider stencil when that is better defined (an elongated loop's tip
  // turns by nearly 180 degrees within one step).
  if (n >= 5) {
    const int u = n - 3;
    const glm::dvec3 a = points_[u] - points_[u - 1], b = points_[u + 1] - points_[u];
    glm::dvec3 axis = glm::cross(a, b);
    const glm::dvec3 wide = glm::cross(points_[u] - points_[u - 2], points_[u + 2] - points_[u]);
    const double sine = glm::length(axis) / std::max(1e-12, glm::length(a) * glm::length(b));
    const double wide_sine = glm::length(wide) / std::max(1e-12, glm::length(points_[u] - points_[u - 2]) *
                                                                     glm::length(points_[u + 2] - points_[u]));
    if (glm::dot(a, b) < 0.0 && wide_sine > sine) axis = wide;
    const double len = glm::length(axis);
    if (len > 0.0) turning_ += angle_between(a, b) * axis / len;
  }
  turning_at_.push_back(glm::length(turning_) * kDeg);
  // The corner tests at the vertices `chord` and `wide_chord` steps back; a
  // run of vertices over the threshold is one corner, at its sharpest vertex.
  // The rules below look at the vertex `wide_chord` steps back, whose corner
  // test is complete.
  const int k = options_.chord, kw = std::max(options_.wide_chord, k);
  if (n >= k + kw + 1) {
    const int v = n - 1 - kw;
    const double step = options_.step_mm;
    const double narrow = chord_angle(points_[v] - points_[v - k], points_[v + k] - points_[v], 0.5 * k * step) * kDeg;
    // Near the press the chord before is shorter.
    const int kb = std::min(kw, v);
    const double wide = chord_angle(points_[v] - points_[v - kb], points_[v + kw] - points_[v], 0.5 * kb * step) * kDeg;
    double angle = std::max(narrow, wide * options_.corner_deg / options_.wide_corner_deg);
    if (angle <= options_.corner_deg && std::max(narrow, wide) >= options_.raw_corner_deg) {
      const glm::dvec3 drift =
          corners_.size() >= 3 || times_.back() <= 0.0 ? drift_ : (points_.back() - points_.front()) / times_.back();
      const glm::dvec3 before = points_[v] - points_[v - kb] - drift * (times_[v] - times_[v - kb]);
      const glm::dvec3 after = points_[v + kw] - points_[v] - drift * (times_[v + kw] - times_[v]);
      const double compensated = chord_angle(before, after, 0.25 * kb * step) * kDeg;
      if (compensated > options_.drift_corner_deg) angle = std::max(angle, options_.corner_deg + 1e-6);
    }
    if (angle > options_.corner_deg) {
      if (run_best_ < 0 || angle > run_angle_) run_best_ = v, run_angle_ = angle;
    } else if (run_best_ >= 0) {
      add_corner();
      analyse_strokes();
    }
  }
  const int settled = std::max(0, n - 1 - kw);
  features_.turning_deg = turning_at_[static_cast<std::size_t>(settled)];
  features_.max_turning_deg = std::max(features_.max_turning_deg, features_.turning_deg);
  if (features_.turning_deg >= options_.loop_deg_late) take_roundness();
  const GestureFeatures& f = features_;
  if (run_best_ >= 0) return;  // a corner being passed
  features_.closure_now = closure();
  if (f.turning_deg >= options_.loop_deg && f.reversals < options_.shake_reversals) {
    // A loop encloses an area and is roundish; a flat ellipse traced back and
    // forth is a shake (its tips are reversals). Two reversals may be an
    // elongated loop's tips.
    if (round({f.roundness, f.minor_mm}) &&
        f.closure >= (f.reversals <= 1 ? options_.loop_closure : options_.clear_loop_closure))
      return decide(Gesture::Copy);
  }
  if ((f.reversals >= options_.shake_reversals || f.turning_deg >= options_.circling_deg) &&
      f.closure_now < options_.loop_closure)
    return decide(Gesture::Delete);
  if (f.corners == 0 && f.path_mm >= options_.move_path_mm && f.turning_deg < options_.move_turn_deg)
    return decide(Gesture::Move);
}

void GestureClassifier::add_corner() {
  // Runs closer than the chord are one corner (its sharpest vertex).
  if (!corners_.empty() && run_best_ - corners_.back().index <= options_.chord) {
    if (run_angle_ > corners_.back().angle_deg) corners_.back() = {run_best_, run_angle_};
  } else {
    corners_.push_back({run_best_, run_angle_});
  }
  run_best_ = -1;
  features_.corners = static_cast<int>(corners_.size());
}

void GestureClassifier::analyse_strokes() {
  // Strokes between the nodes: the press, the corners, the current point.
  const int n = static_cast<int>(corners_.size());
  std::vector<int> node{0};
  for (const Corner& c : corners_) node.push_back(c.index);
  node.push_back(static_cast<int>(points_.size()) - 1);
  const int m = n + 1;  // strokes; 0 and m - 1 are partial
  std::vector<glm::dvec3> s(static_cast<std::size_t>(m));
  std::vector<double> tau(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) {
    s[j] = points_[node[j + 1]] - points_[node[j]];
    tau[j] = times_[node[j + 1]] - times_[node[j]];
  }
  // The drift: the mean velocity over the latest even number of whole strokes.
  drift_ = glm::dvec3(0.0);
  const int inner = m - 2;
  if (inner >= 2) {
    const int q = inner - inner % 2;
    glm::dvec3 sum(0.0);
    double time = 0.0;
    for (int j = m - 1 - q; j < m - 1; ++j) sum += s[j], time += tau[j];
    if (time > 0.0) drift_ = sum / time;
  }
  for (int j = 0; j < m; ++j) s[j] -= drift_ * tau[j];
  auto count = [&](double min_mm) {
    int r = 0;
    for (int i = 1; i <= n; ++i) {
      const double need_a = i - 1 == 0 ? 0.5 * min_mm : min_mm, need_b = i == m - 1 ? 0.5 * min_mm : min_mm;
      if (cosine(s[i - 1], s[i]) < options_.reversal_cos && glm::length(s[i - 1]) >= need_a &&
          glm::length(s[i]) >= need_b)
        ++r;
    }
    return r;
  };
  features_.reversals = count(options_.min_stroke_mm);
  // Two reversals in a row between alike strokes, the middle one quick.
  features_.reversal_pair = false;
  for (int i = 1; i + 1 <= n && !features_.reversal_pair; ++i) {
    const double a = glm::length(s[i - 1]), b = glm::length(s[i]), c = glm::length(s[i + 1]);
    // A partial stroke (the first or the current one) counts double.
    const double a2 = i - 1 == 0 ? 2.0 * a : a, c2 = i + 1 == m - 1 ? 2.0 * c : c;
    features_.reversal_pair = cosine(s[i - 1], s[i]) < options_.reversal_cos &&
                              cosine(s[i], s[i + 1]) < options_.reversal_cos && b >= options_.min_stroke_mm &&
                              tau[i] <= options_.pair_stroke_s && std::min(a2, c2) >= options_.alike * b &&
                              std::max(a, c) <= b / options_.alike;
  }
  features_.small_reversals = count(options_.near_stroke_mm);
  std::vector<double> lengths;
  for (int j = inner >= 1 ? 1 : 0; j < (inner >= 1 ? m - 1 : m); ++j) lengths.push_back(glm::length(s[j]));
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  features_.stroke_mm = lengths[lengths.size() / 2];
}

GestureClassifier::Spread GestureClassifier::spread(const glm::dvec3& v) const {
  // The two largest principal spreads of the path without its drift
  // (p - v t), from the running sums.
  if (sum_n_ < 3.0) return {};
  const glm::dvec3 mean = (sum_p_ - v * sum_t_) / sum_n_;
  const glm::dmat3 second =
      sum_pp_ - glm::outerProduct(v, sum_tp_) - glm::outerProduct(sum_tp_, v) + sum_tt_ * glm::outerProduct(v, v);
  const glm::dmat3 cov = second / sum_n_ - glm::outerProduct(mean, mean);
  // Power iteration for the largest axis, then the largest variance orthogonal to it.
  glm::dvec3 a(1.0, 0.7, 0.3);
  for (int it = 0; it < 50; ++it) a = glm::normalize(cov * a + glm::dvec3(1e-12));
  const double l1 = glm::dot(a, cov * a);
  const glm::dmat3 deflated = cov - l1 * glm::outerProduct(a, a);
  glm::dvec3 w = glm::normalize(glm::cross(a, glm::dvec3(0.3, 1.0, 0.7)) + glm::dvec3(1e-12));
  for (int it = 0; it < 50; ++it) {
    w = deflated * w;
    w -= glm::dot(w, a) * a;
    const double len = glm::length(w);
    if (len == 0.0) return {};
    w /= len;
  }
  const double l2 = std::max(glm::dot(w, deflated * w), 0.0);
  return {l1 > 0.0 ? std::sqrt(l2 / l1) : 0.0, std::sqrt(l2)};
}

void GestureClassifier::note_near_miss() {
  const GestureFeatures& f = features_;
  if (f.reversals >= 2)
    fallback_ = "shake too short: moved";
  else if (f.small_reversals >= 2 || (f.path_mm >= options_.near_shake_path * std::max(f.reach_mm, 10.0) &&
                                      spread(drift_).ratio < options_.flat_roundness))
    fallback_ = "shake too small: moved";  // back and forth on strokes too short to count
  else if (f.max_turning_deg >= options_.loop_deg_late)
    fallback_ = "loop too flat: moved";
  else if (f.max_turning_deg >= options_.near_loop_deg && f.reversals == 0)  // (a drag's U-turn is no loop)
    fallback_ = "loop not closed: moved";
}

Gesture GestureClassifier::finish() {
  if (decision_ == Gesture::Undecided) {
    if (run_best_ >= 0) add_corner();  // a corner still being passed
    if (!points_.empty()) analyse_strokes();
    features_.closure_now = closure();
    features_.turning_deg = turning_at_.empty() ? 0.0 : turning_at_.back();
    features_.max_turning_deg = std::max(features_.max_turning_deg, features_.turning_deg);
    if (features_.turning_deg >= options_.loop_deg_late) take_roundness();
    decide(late_rule());
    if (decision_ == Gesture::Move) note_near_miss();
  }
  return decision_;
}

}  // namespace spatial::game
