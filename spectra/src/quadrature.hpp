// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Internal: composite Gauss-Legendre quadrature used by the spectra module.
#include <array>

namespace seabem::spectra::detail {

/// 5-point Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun 1964, Table 25.4).
inline constexpr std::array<double, 5> gauss5_nodes{-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                                    0.9061798459386640};
inline constexpr std::array<double, 5> gauss5_weights{0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                      0.4786286704993665, 0.2369268850561891};

/// int_a^b f(x) dx with `panels` equal panels of 5-point Gauss-Legendre (exact to degree 9 per panel).
template <class F>
double integrate_gauss(F&& f, double a, double b, int panels) {
  if (!(b > a) || panels < 1) return 0.0;
  const double h = (b - a) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    double s = 0.0;
    for (int q = 0; q < 5; ++q) s += gauss5_weights[q] * f(mid + 0.5 * h * gauss5_nodes[q]);
    sum += 0.5 * h * s;
  }
  return sum;
}

}  // namespace seabem::spectra::detail
