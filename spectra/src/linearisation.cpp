// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/spectra/linearisation.hpp"

#include <cmath>
#include <numbers>

namespace seabem::spectra {

EquivalentDamping equivalent_linear_damping(double b1, double b2, const std::function<double(double)>& sigma,
                                            double rel_tol, int max_iterations) {
  const double c = std::sqrt(8.0 / std::numbers::pi) * b2;
  EquivalentDamping out;
  double b = b1;
  out.sigma_velocity = sigma(b);
  out.iterations = 1;
  if (c == 0) return out.damping = b1, out.converged = true, out;
  // f(B) = b1 + c sigma(B) is non-increasing, so the fixed point is unique; the average of B and
  // f(B) converges (f' is about -1/2 there for a lightly damped resonance, sigma ~ B^-1/2).
  for (; out.iterations < max_iterations; ++out.iterations) {
    const double next = 0.5 * (b + b1 + c * out.sigma_velocity);
    const bool done = std::abs(next - b) <= rel_tol * std::abs(next);
    b = next;
    out.sigma_velocity = sigma(b);
    if (done) {
      out.converged = std::abs(b1 + c * out.sigma_velocity - b) <= 4 * rel_tol * b;
      break;
    }
  }
  out.damping = b;
  return out;
}

}  // namespace seabem::spectra
