// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/core/special.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace seabem {
namespace {

/// E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!): used where its terms do not cancel beyond
/// 1e4 (|z| <= 8, or Re z < 0 near the negative real axis, where E1 itself is large).
std::complex<double> e1_series(std::complex<double> z) {
  const std::complex<double> x(z.real(), z.imag() == 0 && z.real() < 0 ? +0.0 : z.imag());
  // In real arithmetic: the compiler's complex product checks for infinities and NaNs (Annex G),
  // several times slower, and none can arise here.
  double tr = 1, ti = 0, sr = 0, si = 0;
  const double xr = -x.real(), xi = -x.imag();
  for (int n = 1; n < 500; ++n) {
    const double inv = 1.0 / n;
    const double r = (tr * xr - ti * xi) * inv, i = (tr * xi + ti * xr) * inv;
    tr = r, ti = i;
    sr += r * inv, si += i * inv;
    if ((r * r + i * i) * inv * inv < 1e-34 * (sr * sr + si * si)) break;  // |add| < 1e-17 |sum|
  }
  const std::complex<double> sum(sr, si);
  return -std::numbers::egamma - std::log(x) - sum;  // principal branch; Im z = +0 on the cut
}

/// E1(z) = exp(-z) / (z + 1 / (1 + 1 / (z + 2 / (1 + 2 / (z + ...))))), the even form
/// exp(-z) (1 / (z + 1 - 1 / (z + 3 - 4 / (z + 5 - ...)))) (A&S 5.1.22).
std::complex<double> e1_fraction(std::complex<double> z) {
  const double tiny = 1e-300;
  std::complex<double> b = z + 1.0, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 10000; ++n) {
    const double a = -static_cast<double>(n) * n;
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const std::complex<double> delta = c * d;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return h * std::exp(-z);
}

}  // namespace

std::complex<double> exponential_integral_e1(std::complex<double> z) {
  if (z == std::complex<double>(0, 0)) return {std::numeric_limits<double>::infinity(), 0};
  const bool series = z.real() > 0 ? std::abs(z) <= 2 : std::abs(z) <= 8 || std::abs(z.imag()) < 4;
  if (series) return e1_series(z);
  return e1_fraction(z);
}

}  // namespace seabem
