#pragma once
// B-spline basis functions over a knot vector (The NURBS Book, ch. 2).
//
// Conventions: degree p, knot vector U of m+1 = n+p+2 values (n+1 control
// points), non-decreasing. The domain is [U[p], U[n+1]]. Every function here
// takes a parameter already clamped to the domain (use clamp_to_domain).
// No absolute epsilons are compared against knot values: knot-span search is a
// std::upper_bound with explicit handling of both domain ends, so it works for
// knots far from [0, 1] and with repeated knots.
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.h"

namespace spatial::geom {

// Checks a knot vector for `count` control points of degree `degree`: size,
// finite values, non-decreasing, interior multiplicity <= degree, end
// multiplicity <= degree + 1, and a non-empty domain. The reason names the
// offending index. `what` prefixes the message ("curve 2: knots").
Status validate_knots(std::span<const double> knots, int degree, int count, const std::string& what = "knots");

// The domain [U[p], U[n+1]].
struct Domain {
  double lo = 0.0, hi = 1.0;
};
Domain knot_domain(std::span<const double> knots, int degree);
double clamp_to_domain(std::span<const double> knots, int degree, double u);

// The span index i with U[i] <= u < U[i+1] and p <= i <= n, where n + 1 is
// the number of control points; at u == U[n+1] (the domain's end) it is the
// last non-empty span. Precondition: valid knots, u inside the domain.
int find_span(std::span<const double> knots, int degree, double u);

// The p+1 non-zero basis functions N[i-p..i] at u (Algorithm A2.2).
void basis_functions(std::span<const double> knots, int degree, int span, double u, std::span<double> out);

// Basis functions and their derivatives up to `order`: out[k * (p+1) + j] is
// the k-th derivative of N[span-p+j] (Algorithm A2.3). out has (order+1)*(p+1) values.
void basis_derivatives(std::span<const double> knots, int degree, int span, double u, int order, std::span<double> out);

// A single basis function N[i,p](u), for tests and references (Algorithm A2.4).
double basis_function(std::span<const double> knots, int degree, int i, double u);

// Knot vectors.
// Clamped uniform knots for `count` control points on [lo, hi].
std::vector<double> clamped_uniform_knots(int degree, int count, double lo = 0.0, double hi = 1.0);
// Knots by averaging (The NURBS Book eq. 9.8) for params.size() control
// points of the given degree over non-decreasing parameters.
std::vector<double> averaging_knots(std::span<const double> params, int degree);
// Distinct knot values and their multiplicities.
struct KnotMultiplicity {
  double value;
  int multiplicity;
};
std::vector<KnotMultiplicity> knot_multiplicities(std::span<const double> knots);

// Knot merging, for making curves or surfaces compatible: the union of the
// knot vectors' distinct values (values within `same` of each other count as
// one) with the largest multiplicity each has anywhere.
inline constexpr double kSameKnot = 1e-10;  // on a domain normalised to [0, 1]
std::vector<KnotMultiplicity> merge_knots(std::span<const std::span<const double>> knot_vectors,
                                          double same = kSameKnot);
// Snaps `knots` onto the merged values and returns the sorted knots that must
// be inserted to turn it into the merged vector.
std::vector<double> knots_to_insert(std::vector<double>& knots, const std::vector<KnotMultiplicity>& merged,
                                    double same = kSameKnot);

}  // namespace spatial::geom
