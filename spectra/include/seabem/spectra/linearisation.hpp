// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stochastic (equivalent) linearisation of a quadratic damping force in a Gaussian sea
/// (docs/spectra.md): the force b1 v + b2 |v| v is replaced by B_eq v with
///   B_eq = b1 + sqrt(8/pi) b2 sigma_v,
/// sigma_v the standard deviation of the velocity v of the response solved with B_eq (the
/// linearisation that minimises the mean square error for Gaussian v; Roberts and Spanos, Random
/// Vibration and Statistical Linearization, Wiley 1990, ch. 5; the ITTC's roll-damping procedure
/// 7.5-02-07-04.5 uses it for roll). sigma_v depends on B_eq, so B_eq is a fixed point.
#include <functional>

namespace seabem::spectra {

struct EquivalentDamping {
  double damping = 0;         ///< B_eq
  double sigma_velocity = 0;  ///< sigma_v of the response with B_eq
  int iterations = 0;
  bool converged = false;
};

/// The fixed point B_eq = b1 + sqrt(8/pi) b2 sigma(B_eq) for sigma(B) >= 0 non-increasing in B
/// (more damping, less velocity): g(B) = b1 + sqrt(8/pi) b2 sigma(B) - B is non-increasing, >= 0 at
/// b1 and <= 0 at b1 + sqrt(8/pi) b2 sigma(b1), and its root in that bracket is found by regula
/// falsi with the Illinois modification (usually 5-8 evaluations of sigma) to rel_tol of B_eq, or
/// abs_tol (a damping below which the quadratic part does not matter: e.g. 1e-6 of critical).
EquivalentDamping equivalent_linear_damping(double b1, double b2, const std::function<double(double)>& sigma,
                                            double rel_tol = 1e-4, double abs_tol = 0.0, int max_iterations = 60);

}  // namespace seabem::spectra
