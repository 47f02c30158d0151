// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Slow, independent reference for the deep-water wave term F(X, Y) (tests only).
///
///   F(X, Y) = -2 e^-Y int_0^Y e^t (X^2 + t^2)^-1/2 dt - pi e^-Y [H0(X) + Y0(X)]
/// (Wehausen & Laitone 1960 eq. 13.17; Newman 1985). Evaluated as
///   e^-Y int_0^Y e^t (X^2+t^2)^-1/2 dt = int_0^U exp(X sinh u - Y) du,   U = asinh(Y / X),
///   H0(X) - Y0(X) = (2/pi) int_0^inf exp(-X sinh v) dv                 (A&S 12.1.8, t = sinh v),
/// so F = -2 int_0^U e^(X sinh u - Y) du - 2 e^-Y int_0^inf e^(-X sinh v) dv - 2 pi e^-Y Y0(X),
/// every integral by adaptive Gauss-Kronrod (7/15 points), Y0, Y1, J0, J1 from libstdc++
/// (std::cyl_neumann, std::cyl_bessel_j) — nothing shared with the library's tables or series.
/// Near the axis (X < 1e-2 Y), where the terms above cancel like 1/X in dF/dX, the exact
/// axis expansion of the axisymmetric harmonic F is used instead:
///   F(X, Y) = sum_m (-1)^m (X/2)^(2m) / (m!)^2 d^(2m)/dY^(2m) F(0, Y),  F(0, Y) = -2 e^-Y Ei(Y),
/// with the Y derivatives from dF/dY = -F - 2/rho (W&L 1960; rho = Y on the axis).
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace seabem::test::deep {

struct RefF {
  double F = 0, F_X = 0, F_Y = 0, I = 0, I_X = 0;  ///< F, dF/dX, dF/dY, e^-Y J0, -e^-Y J1
};

/// One Gauss-Kronrod (G7/K15) panel; nodes and weights of QUADPACK qk15 (Piessens et al. 1983).
inline void gk15(const std::function<double(double)>& f, double a, double b, double& k, double& g) {
  static constexpr double xk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                   0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                   0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                   0.207784955007898467600689403773245, 0.0};
  static constexpr double wk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                   0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                   0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                   0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  static constexpr double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                   0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = f(c);
  k = wk[7] * fc;
  g = wg[3] * fc;
  for (int i = 0; i < 7; ++i) {
    const double s = f(c - h * xk[i]) + f(c + h * xk[i]);
    k += wk[i] * s;
    if (i % 2 == 1) g += wg[i / 2] * s;
  }
  k *= h;
  g *= h;
}

/// Recursive bisection: a panel is accepted when |K15 - G7| is below its share of tol (the
/// tolerance is proportional to the panel length) or at the rounding level of its value.
inline double gauss_kronrod_panel(const std::function<double(double)>& f, double a, double b, double tol, int depth) {
  double k, g;
  gk15(f, a, b, k, g);
  const double err = std::fabs(k - g);
  if (err <= tol || err <= 1e-15 * std::fabs(k) || depth > 45) return k;
  const double c = 0.5 * (a + b);
  return gauss_kronrod_panel(f, a, c, 0.5 * tol, depth + 1) + gauss_kronrod_panel(f, c, b, 0.5 * tol, depth + 1);
}

/// Adaptive Gauss-Kronrod of f on [a, b] to about rel_tol of the integral (or abs_tol).
inline double gauss_kronrod(const std::function<double(double)>& f, double a, double b, double rel_tol = 1e-14,
                            double abs_tol = 1e-300) {
  // First split into 8 panels so that a boundary layer is not missed by the first estimate.
  double coarse = 0;
  for (int i = 0; i < 8; ++i) {
    double ki, gi;
    gk15(f, a + (b - a) * i / 8.0, a + (b - a) * (i + 1) / 8.0, ki, gi);
    coarse += std::fabs(ki);
  }
  const double tol = std::max(rel_tol * coarse, abs_tol) / 8.0;
  double sum = 0;
  for (int i = 0; i < 8; ++i) sum += gauss_kronrod_panel(f, a + (b - a) * i / 8.0, a + (b - a) * (i + 1) / 8.0, tol, 0);
  return sum;
}

/// F(0, Y) = -2 e^-Y Ei(Y) and its Y derivatives of order 0..n (dF/dY = -F - 2/Y on the axis).
inline void axis_derivatives(double Y, int n, double* d) {
  d[0] = -2.0 * std::exp(-Y) * std::expint(Y);
  // g = -2/Y, g^(m) = -2 (-1)^m m! / Y^(m+1).
  double gm = -2.0 / Y;  // g^(0)
  for (int m = 1; m <= n; ++m) {
    d[m] = -d[m - 1] + gm;
    gm *= -static_cast<double>(m) / Y;
  }
}

/// The quadrature form (X > 0, Y >= 0).
inline RefF reference_quadrature(double X, double Y) {
  constexpr double pi = std::numbers::pi;
  const double ey = std::exp(-Y);
  double Is = 0, Isx = 0;
  if (Y > 0) {
    const double U = std::asinh(Y / X);
    Is = gauss_kronrod([&](double u) { return std::exp(X * std::sinh(u) - Y); }, 0.0, U);
    Isx = -gauss_kronrod(
              [&](double u) {
                const double ch = std::cosh(u);
                return std::exp(X * std::sinh(u) - Y) / (ch * ch);
              },
              0.0, U) /
          X;
  }
  const double vmax = std::asinh(60.0 / X);
  const double D = gauss_kronrod([&](double v) { return std::exp(-X * std::sinh(v)); }, 0.0, vmax);
  const double Dx = -gauss_kronrod(
      [&](double v) {
        const double sh = std::sinh(v);
        return sh * std::exp(-X * sh);
      },
      0.0, vmax);
  RefF r;
  r.F = -2.0 * Is - 2.0 * ey * D - 2.0 * pi * ey * std::cyl_neumann(0.0, X);
  r.F_X = -2.0 * Isx - 2.0 * ey * Dx + 2.0 * pi * ey * std::cyl_neumann(1.0, X);
  r.F_Y = -r.F - 2.0 / std::hypot(X, Y);
  r.I = ey * std::cyl_bessel_j(0.0, X);
  r.I_X = -ey * std::cyl_bessel_j(1.0, X);
  return r;
}

/// The axis expansion (valid for X < Y; used for X < 1e-2 Y).
inline RefF reference_axis(double X, double Y) {
  constexpr int M = 6;
  double d[2 * M + 1];
  axis_derivatives(Y, 2 * M, d);
  const double h = 0.5 * X;
  double F = 0, F_X = 0, coef = 1;  // coef = (-1)^m (X/2)^(2m) / (m!)^2
  for (int m = 0; m <= M; ++m) {
    F += coef * d[2 * m];
    if (m > 0) F_X += coef * (2.0 * m / X) * d[2 * m];
    coef *= -h * h / ((m + 1.0) * (m + 1.0));
  }
  if (X == 0) F_X = 0;
  RefF r;
  r.F = F;
  r.F_X = F_X;
  r.F_Y = -F - 2.0 / std::hypot(X, Y);
  const double ey = std::exp(-Y);
  r.I = ey * std::cyl_bessel_j(0.0, X);
  r.I_X = -ey * std::cyl_bessel_j(1.0, X);
  return r;
}

/// Reference F(X, Y) for X >= 0, Y >= 0, (X, Y) != (0, 0).
inline RefF reference(double X, double Y) {
  if (X < 1e-2 * Y) return reference_axis(X, Y);
  return reference_quadrature(X, Y);
}

/// Struve H0 by its power series (A&S 12.1.3) in long double, X <= 25; for X > 25 from
/// H0 - Y0 ~ (2/pi) sum_k (-1)^k ((2k-1)!!)^2 / X^(2k+1) (A&S 12.1.31) plus std::cyl_neumann.
inline double struve_h0(double X) {
  if (X <= 25.0) {
    const long double x = X;
    long double term = 2.0L * x / std::numbers::pi_v<long double>, sum = term;
    for (int k = 1; k < 200; ++k) {
      term *= -x * x / ((2.0L * k + 1.0L) * (2.0L * k + 1.0L));
      sum += term;
      if (std::fabs(term) < 1e-24L) break;
    }
    return static_cast<double>(sum);
  }
  double term = 1.0 / X, sum = term;
  for (int k = 1; k < 40; ++k) {
    const double next = -term * (2.0 * k - 1.0) * (2.0 * k - 1.0) / (X * X);
    if (std::fabs(next) > std::fabs(term)) break;
    term = next;
    sum += term;
  }
  return std::cyl_neumann(0.0, X) + 2.0 / std::numbers::pi * sum;
}

}  // namespace seabem::test::deep
