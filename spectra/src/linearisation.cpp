// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/spectra/linearisation.hpp"

#include <cmath>
#include <numbers>

namespace seabem::spectra {

EquivalentDamping equivalent_linear_damping(double b1, double b2, const std::function<double(double)>& sigma,
                                            double rel_tol, double abs_tol, int max_iterations) {
  const double c = std::sqrt(8.0 / std::numbers::pi) * b2;
  EquivalentDamping out;
  auto g = [&](double b) {
    ++out.iterations;
    out.sigma_velocity = sigma(b);
    return b1 + c * out.sigma_velocity - b;
  };
  double lo = b1, g_lo = g(lo);
  out.damping = b1;
  out.converged = true;
  if (g_lo <= abs_tol + rel_tol * b1) return out;  // no quadratic part, or no motion to damp
  double hi = b1 + g_lo, g_hi = g(hi);
  int side = 0;  // which end stayed last time (Illinois: halve its g when it stays twice)
  double b = hi, gb = g_hi;
  while (std::abs(gb) > std::max(abs_tol, rel_tol * b) && out.iterations < max_iterations) {
    b = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    gb = g(b);
    if (gb > 0) {
      lo = b, g_lo = gb;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = b, g_hi = gb;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
  }
  out.damping = b;  // sigma_velocity is that of the last evaluation, at b
  out.converged = std::abs(gb) <= std::max(abs_tol, rel_tol * b);
  return out;
}

}  // namespace seabem::spectra
