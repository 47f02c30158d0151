// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Internal: composite Gauss-Legendre quadrature used by the spectra module, on the 5-point rule of
/// seabem::gauss_legendre (computed once, on first use).
#include <cstddef>

#include "seabem/core/gauss_legendre.hpp"

namespace seabem::spectra::detail {

/// The 5-point Gauss-Legendre rule on [-1, 1] (exact to degree 9).
inline const GaussRule& gauss5() {
  static const GaussRule rule = gauss_legendre(5);
  return rule;
}

/// Calls f(x, weight) at the 5 Gauss points of the panel [a, b] (weights scaled to the panel).
template <class F>
void for_each_gauss5_point(double a, double b, F&& f) {
  const GaussRule& g = gauss5();
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  for (std::size_t q = 0; q < g.x.size(); ++q) f(mid + half * g.x[q], half * g.w[q]);
}

/// int_a^b f(x) dx with `panels` equal panels of 5-point Gauss-Legendre (exact to degree 9 per panel).
template <class F>
double integrate_gauss(F&& f, double a, double b, int panels) {
  if (!(b > a) || panels < 1) return 0.0;
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for_each_gauss5_point(a + p * h, a + (p + 1) * h, [&](double x, double w) { sum += w * f(x); });
  return sum;
}

}  // namespace seabem::spectra::detail
