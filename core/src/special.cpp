// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/core/special.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace seabem {
namespace {

using cld = std::complex<long double>;

/// E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!).
std::complex<double> e1_series(std::complex<double> z) {
  const cld x(z.real(), z.imag() == 0 && z.real() < 0 ? +0.0L : z.imag());
  cld term = 1, sum = 0;
  for (int n = 1; n < 400; ++n) {
    term *= -x / static_cast<long double>(n);
    const cld add = term / static_cast<long double>(n);
    sum += add;
    if (std::abs(add) < 1e-19L * std::abs(sum)) break;
  }
  const cld log_z = std::log(x);  // principal branch; Im z = +0 on the cut
  const cld value = -static_cast<long double>(std::numbers::egamma) - log_z - sum;
  return {static_cast<double>(value.real()), static_cast<double>(value.imag())};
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
  if (std::abs(z) <= 20 || (z.real() < 0 && std::abs(z.imag()) < 10)) return e1_series(z);
  return e1_fraction(z);
}

}  // namespace seabem
