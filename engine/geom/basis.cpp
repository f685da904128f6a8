#include "engine/geom/basis.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/core/assert.h"
#include "engine/core/format.h"

namespace spatial::geom {

Status validate_knots(std::span<const double> knots, int degree, int count, const std::string& what) {
  if (degree < 1) return make_error(what + ": degree " + std::to_string(degree) + " is below 1");
  if (count < degree + 1)
    return make_error(what + ": " + std::to_string(count) + " control points are too few for degree " +
                      std::to_string(degree) + " (need at least " + std::to_string(degree + 1) + ")");
  const std::size_t expected = static_cast<std::size_t>(count + degree + 1);
  if (knots.size() != expected)
    return make_error(what + ": " + std::to_string(knots.size()) + " knots given, " + std::to_string(expected) +
                      " expected (control points + degree + 1)");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) return make_error(what + "[" + std::to_string(i) + "] is not a finite number");
    if (i > 0 && knots[i] < knots[i - 1])
      return make_error(what + " decrease at index " + std::to_string(i) + " (" + format_number(knots[i - 1]) +
                        " then " + format_number(knots[i]) + ")");
  }
  // Multiplicities: interior <= p (else the curve breaks apart), ends <= p+1.
  std::size_t run_start = 0;
  for (std::size_t i = 1; i <= knots.size(); ++i) {
    if (i < knots.size() && knots[i] == knots[run_start]) continue;
    const int mult = static_cast<int>(i - run_start);
    const bool at_end = run_start == 0 || i == knots.size();
    const int limit = at_end ? degree + 1 : degree;
    if (mult > limit)
      return make_error(what + ": value " + format_number(knots[run_start]) + " at index " + std::to_string(run_start) +
                        " repeats " + std::to_string(mult) + " times (at most " + std::to_string(limit) +
                        (at_end ? " at an end" : " inside") + ")");
    run_start = i;
  }
  const double lo = knots[static_cast<std::size_t>(degree)];
  const double hi = knots[static_cast<std::size_t>(count)];
  if (!(hi > lo)) return make_error(what + ": the domain [U[p], U[n+1]] is empty");
  return {};
}

Domain knot_domain(std::span<const double> knots, int degree) {
  const std::size_t count = knots.size() - static_cast<std::size_t>(degree) - 1;
  return {knots[static_cast<std::size_t>(degree)], knots[count]};
}

double clamp_to_domain(std::span<const double> knots, int degree, double u) {
  const Domain d = knot_domain(knots, degree);
  return std::clamp(u, d.lo, d.hi);
}

int find_span(std::span<const double> knots, int degree, double u) {
  const int n = static_cast<int>(knots.size()) - degree - 2;  // last control point index
  const double hi = knots[static_cast<std::size_t>(n + 1)];
  if (u >= hi) {
    // End of the domain: the last span with U[i] < U[i+1].
    int i = n;
    while (i > degree && knots[static_cast<std::size_t>(i)] == hi) --i;
    return i;
  }
  const auto first = knots.begin() + degree;
  const auto last = knots.begin() + n + 1;  // search U[p..n+1)
  const auto it = std::upper_bound(first, last, u);
  return std::clamp(static_cast<int>(it - knots.begin()) - 1, degree, n);
}

void basis_functions(std::span<const double> knots, int degree, int span, double u, std::span<double> out) {
  SPATIAL_ASSERT(out.size() >= static_cast<std::size_t>(degree + 1), "basis_functions: output too small");
  constexpr int kMaxStack = 16;
  SPATIAL_ASSERT(degree < kMaxStack, "basis_functions: degree above 15");
  std::array<double, kMaxStack> left{}, right{};
  out[0] = 1.0;
  for (int j = 1; j <= degree; ++j) {
    left[j] = u - knots[static_cast<std::size_t>(span + 1 - j)];
    right[j] = knots[static_cast<std::size_t>(span + j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double denom = right[r + 1] + left[j - r];
      const double temp = denom != 0.0 ? out[r] / denom : 0.0;
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

void basis_derivatives(std::span<const double> knots, int degree, int span, double u, int order,
                       std::span<double> out) {
  const int p = degree;
  constexpr int kMax = 16;
  SPATIAL_ASSERT(p < kMax, "basis_derivatives: degree above 15");
  SPATIAL_ASSERT(out.size() >= static_cast<std::size_t>((order + 1) * (p + 1)), "basis_derivatives: output too small");
  std::array<std::array<double, kMax>, kMax> ndu{};
  std::array<double, kMax> left{}, right{};
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[static_cast<std::size_t>(span + 1 - j)];
    right[j] = knots[static_cast<std::size_t>(span + j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double temp = ndu[j][r] != 0.0 ? ndu[r][j - 1] / ndu[j][r] : 0.0;
      ndu[r][j] = saved + right[r + 1] * temp;  // upper triangle: basis functions
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  auto at = [&](int k, int j) -> double& { return out[static_cast<std::size_t>(k * (p + 1) + j)]; };
  for (int j = 0; j <= p; ++j) at(0, j) = ndu[j][p];
  for (int k = 1; k <= order; ++k)
    for (int j = 0; j <= p; ++j) at(k, j) = 0.0;
  const int top = std::min(order, p);
  std::array<std::array<double, kMax>, 2> a{};
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= top; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = ndu[pk + 1][rk] != 0.0 ? a[s1][0] / ndu[pk + 1][rk] : 0.0;
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = ndu[pk + 1][rk + j] != 0.0 ? (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j] : 0.0;
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = ndu[pk + 1][r] != 0.0 ? -a[s1][k - 1] / ndu[pk + 1][r] : 0.0;
        d += a[s2][k] * ndu[r][pk];
      }
      at(k, r) = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= top; ++k) {
    for (int j = 0; j <= p; ++j) at(k, j) *= factor;
    factor *= (p - k);
  }
}

double basis_function(std::span<const double> knots, int degree, int i, double u) {
  const int p = degree;
  const int m = static_cast<int>(knots.size()) - 1;
  auto U = [&](int k) { return knots[static_cast<std::size_t>(k)]; };
  const int n = m - p - 1;
  // Special cases at the domain's end: the last non-empty function is 1.
  if (u >= U(n + 1)) {
    const int last_span = find_span(knots, degree, U(n + 1));
    std::vector<double> values(static_cast<std::size_t>(p + 1));
    basis_functions(knots, degree, last_span, U(n + 1), values);
    const int j = i - (last_span - p);
    return (j >= 0 && j <= p) ? values[static_cast<std::size_t>(j)] : 0.0;
  }
  if (u < U(i) || u >= U(i + p + 1)) return 0.0;
  std::vector<double> N(static_cast<std::size_t>(p + 1));
  for (int j = 0; j <= p; ++j) N[static_cast<std::size_t>(j)] = (u >= U(i + j) && u < U(i + j + 1)) ? 1.0 : 0.0;
  for (int k = 1; k <= p; ++k) {
    double saved = N[0] == 0.0 ? 0.0 : ((u - U(i)) * N[0]) / (U(i + k) - U(i));
    for (int j = 0; j < p - k + 1; ++j) {
      const double left = U(i + j + 1), right = U(i + j + k + 1);
      if (N[static_cast<std::size_t>(j + 1)] == 0.0) {
        N[static_cast<std::size_t>(j)] = saved;
        saved = 0.0;
      } else {
        const double temp = N[static_cast<std::size_t>(j + 1)] / (right - left);
        N[static_cast<std::size_t>(j)] = saved + (right - u) * temp;
        saved = (u - left) * temp;
      }
    }
  }
  return N[0];
}

std::vector<double> clamped_uniform_knots(int degree, int count, double lo, double hi) {
  SPATIAL_ASSERT(count >= degree + 1, "clamped_uniform_knots: too few control points");
  std::vector<double> knots;
  knots.reserve(static_cast<std::size_t>(count + degree + 1));
  for (int i = 0; i <= degree; ++i) knots.push_back(lo);
  const int interior = count - degree - 1;
  for (int i = 1; i <= interior; ++i) knots.push_back(lo + (hi - lo) * i / (interior + 1));
  for (int i = 0; i <= degree; ++i) knots.push_back(hi);
  return knots;
}

std::vector<double> averaging_knots(std::span<const double> t, int degree) {
  const int count = static_cast<int>(t.size());
  std::vector<double> U(static_cast<std::size_t>(count + degree + 1));
  for (int i = 0; i <= degree; ++i) {
    U[static_cast<std::size_t>(i)] = t.front();
    U[static_cast<std::size_t>(count + i)] = t.back();
  }
  for (int j = 1; j < count - degree; ++j) {
    double s = 0.0;
    for (int i = j; i < j + degree; ++i) s += t[static_cast<std::size_t>(i)];
    U[static_cast<std::size_t>(j + degree)] = s / degree;
  }
  return U;
}

std::vector<KnotMultiplicity> knot_multiplicities(std::span<const double> knots) {
  std::vector<KnotMultiplicity> out;
  for (double k : knots) {
    if (!out.empty() && out.back().value == k) {
      ++out.back().multiplicity;
    } else {
      out.push_back({k, 1});
    }
  }
  return out;
}

std::vector<KnotMultiplicity> merge_knots(std::span<const std::span<const double>> knot_vectors, double same) {
  std::vector<KnotMultiplicity> merged;
  for (std::span<const double> knots : knot_vectors)
    for (const KnotMultiplicity& km : knot_multiplicities(knots)) {
      auto it =
          std::find_if(merged.begin(), merged.end(), [&](auto& e) { return std::abs(e.value - km.value) <= same; });
      if (it == merged.end())
        merged.push_back(km);
      else
        it->multiplicity = std::max(it->multiplicity, km.multiplicity);
    }
  std::sort(merged.begin(), merged.end(), [](auto& a, auto& b) { return a.value < b.value; });
  return merged;
}

std::vector<double> knots_to_insert(std::vector<double>& knots, const std::vector<KnotMultiplicity>& merged,
                                    double same) {
  for (double& k : knots)
    for (const KnotMultiplicity& e : merged)
      if (std::abs(e.value - k) <= same) k = e.value;
  std::vector<double> missing;
  for (const KnotMultiplicity& e : merged) {
    const int have = static_cast<int>(std::count(knots.begin(), knots.end(), e.value));
    for (int i = have; i < e.multiplicity; ++i) missing.push_back(e.value);
  }
  return missing;
}

}  // namespace spatial::geom
