// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/core/gauss_legendre.hpp"

#include <cmath>
#include <numbers>

#include "seabem/error.hpp"

namespace seabem {

GaussRule gauss_legendre(int n) {
  SEABEM_REQUIRE(n >= 1, "gauss_legendre: n must be >= 1");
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

GaussRule gauss_legendre(int n, double a, double b) {
  GaussRule g = gauss_legendre(n);
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    g.x[i] = mid + half * g.x[i];
    g.w[i] *= half;
  }
  return g;
}

}  // namespace seabem
