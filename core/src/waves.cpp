// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/core/waves.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seabem/error.hpp"

namespace seabem {

double dispersion_wavenumber(double K, double depth) {
  SEABEM_REQUIRE(K >= 0 && std::isfinite(K), "dispersion relation: K = omega^2/g must be >= 0 and finite");
  SEABEM_REQUIRE(depth > 0, "dispersion relation: the depth must be positive");
  if (K == 0) return 0.0;
  if (std::isinf(depth)) return K;
  const double y = K * depth;
  if (y > 40) return K;  // tanh(x) = 1 to double precision for x > 19.1
  // x tanh x = y for x = k h: f is convex, so Newton from the right of the root converges
  // monotonically; x0 = max(y, sqrt(y)) lies right of it (series x* = sqrt(y) (1 + y/6 + ...)).
  double x = std::max(std::sqrt(y), y);
  if (y < 1) x = std::sqrt(y) * (1 + y / 6);
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(x);
    const double dx = (x * t - y) / (t + x * (1 - t * t));
    x -= dx;
    if (std::abs(dx) <= 1e-16 * x) break;
  }
  return x / depth;
}

double wave_number(double omega, double g, double depth) {
  SEABEM_REQUIRE(g > 0, "dispersion relation: g must be positive");
  return dispersion_wavenumber(omega * omega / g, depth);
}

double omega_from_wavenumber(double k, double g, double depth) {
  SEABEM_REQUIRE(k >= 0 && g > 0, "dispersion relation: k must be >= 0 and g positive");
  return std::sqrt(g * k * (std::isfinite(depth) ? std::tanh(k * depth) : 1.0));
}

double omega_from_wavelength(double lambda, double g, double depth) {
  SEABEM_REQUIRE(lambda > 0, "wave length must be positive");
  return omega_from_wavenumber(2.0 * std::numbers::pi / lambda, g, depth);
}

double omega_from_period(double period) { return 2.0 * std::numbers::pi / period; }
double omega_from_hertz(double hertz) { return 2.0 * std::numbers::pi * hertz; }

void wave_profile(double k, double z, double depth, double& Z, double& Zp) {
  if (std::isfinite(depth)) {
    const double e1 = std::exp(k * z), e2 = std::exp(-k * (z + 2.0 * depth)), d = 1.0 + std::exp(-2.0 * k * depth);
    Z = (e1 + e2) / d;
    Zp = (e1 - e2) / d;
  } else {
    Z = Zp = std::exp(k * z);
  }
}

double group_velocity(double omega, double k, double depth) {
  SEABEM_REQUIRE(k > 0, "group velocity: k must be positive");
  const double x = 2 * k * depth;
  return omega / (2 * k) * (std::isfinite(depth) && x < 700 ? 1 + x / std::sinh(x) : 1.0);
}

double encounter_frequency(double omega, double k, double speed, double beta) {
  return omega - k * speed * std::cos(beta);
}

double froude_number(double speed, double g, double length) { return speed / std::sqrt(g * length); }

}  // namespace seabem
