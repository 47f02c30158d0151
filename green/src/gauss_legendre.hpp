// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to green/: Gauss-Legendre nodes and weights (shared by the composite's panel
// quadrature and the finite-depth tables).
#include <cmath>
#include <numbers>
#include <vector>

namespace seabem::green::detail {

struct GaussRule {
  std::vector<double> x, w;  ///< nodes (descending) and weights on [-1, 1]
};

/// n-point rule on [-1, 1] by Newton's method on P_n from Tricomi's starting values
/// (Abramowitz & Stegun 25.4.29), |dx| < 1e-16 or 100 iterations.
inline GaussRule gauss_legendre(int n) {
  GaussRule g;
  g.x.resize(static_cast<std::size_t>(n));
  g.w.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p1 = x, p0 = 1;
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    g.x[static_cast<std::size_t>(i)] = x;
    g.w[static_cast<std::size_t>(i)] = 2 / ((1 - x * x) * dp * dp);
  }
  return g;
}

}  // namespace seabem::green::detail
