// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Gauss-Legendre rules: the one home of their nodes and weights.
#include <vector>

namespace seabem {

struct GaussRule {
  std::vector<double> x, w;  ///< nodes (descending) and weights on [-1, 1]
};

/// n-point rule on [-1, 1] (exact for polynomials of degree 2n - 1) by Newton's method on P_n from
/// Tricomi's starting values (Abramowitz & Stegun 25.4.29), |dx| < 1e-16 or 100 iterations.
GaussRule gauss_legendre(int n);

/// The same rule mapped to [a, b] (weights scaled by (b - a) / 2).
GaussRule gauss_legendre(int n, double a, double b);

}  // namespace seabem
