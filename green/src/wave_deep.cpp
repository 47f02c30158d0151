// SPDX-License-Identifier: GPL-3.0-or-later
// Infinite-depth wave term of the free-surface Green function (docs/green_deep.md).
//
//   W = K F(X, Y) + 2 pi i K exp(-Y) J0(X),  X = K R,  Y = -K (z + zeta) >= 0,
//   F(X, Y) = 2 PV int_0^inf exp(-tY) J0(tX) / (t - 1) dt
//           = -2 e^-Y int_0^Y e^t (X^2 + t^2)^-1/2 dt - pi e^-Y [H0(X) + Y0(X)]
// (Wehausen & Laitone 1960 eq. 13.17; the Struve form as in Newman 1985, J. Eng. Math. 19, and
// Shan & Wu 2018, Brodogradnja 69(1)).
//
// Near field, 0 <= X < 20 and 0 <= Y < 28 — an exact splitting derived in docs/green_deep.md:
// expanding e^t in the integral, int_0^Y t^k (X^2+t^2)^-1/2 dt obeys
// I_k = [Y^(k-1) rho - (k-1) X^2 I_(k-2)] / k; the ln X and odd-in-X parts of that recursion
// sum to -ln X J0(X) and -(pi/2) H0(X), so the Struve function cancels and
//   F = -2 e^-Y J0(X) ln(Y + rho) - pi e^-Y Yhat0(X) - 2 rho E(X, Y),   rho = sqrt(X^2 + Y^2),
//   Yhat0 = Y0 - (2/pi) ln(X) J0 (entire; Abramowitz & Stegun 9.1.13),
//   E = e^-Y sum_k beta_k,  beta_0 = 0, beta_1 = 1, beta_k = Y^(k-1)/(k k!) - X^2 beta_(k-2) / k^2,
// with E an entire function of (X^2, Y). The logarithm and the cone rho are evaluated in closed
// form; E and its X derivative (2-D, one polynomial) and J0, J1, Yhat0, Yhat0' (1-D) come from
// piecewise Chebyshev interpolants (stored as local monomials) built once, at first use, from
// those series (double or long double, see table_e).
//
// Far field (X >= 20 or Y >= 28, so rho >= 20): 1/(t-1) = -sum t^n plus the pole residue gives
// (Newman 1985 sec. 3; Wehausen & Laitone 1960)
//   F ~ -2 pi e^-Y Y0(X) - 2 sum_n n! P_n(Y/rho) / rho^(n+1),
// summed to its smallest term (truncation error ~ e^-rho), Y0, Y1, J0, J1 from the Hankel
// asymptotic expansions (A&S 9.2.5-9.2.10). Everywhere dF/dY = -F - 2/rho (exact).
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "seabem/error.hpp"
#include "seabem/green/green.hpp"
#include "cpu_features.hpp"
#include "wave_deep_tables.hpp"

namespace seabem::green {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr long double kPiL = std::numbers::pi_v<long double>;
constexpr long double kEulerL = std::numbers::egamma_v<long double>;

using namespace deep_detail;

// ---------------------------------------------------------------------------------------------
// Series (table construction only).

/// E(X, Y) e^Y = sum beta_k (see the file header), summed in type T until the terms are below
/// tol times the largest one.
template <typename T>
T series_b(T X, T Y, T tol) {
  const T x2 = X * X;
  const T rho = std::sqrt(x2 + Y * Y);
  T bm2 = 0, bm1 = 1;  // beta_(k-2), beta_(k-1)
  T y = 1;             // Y^(k-1) / k!
  T sum = 1, big = 1;
  for (int k = 2; k < 2000; ++k) {
    y *= Y / k;
    const T b = y / k - x2 * bm2 / (static_cast<T>(k) * k);
    sum += b;
    big = std::max(big, std::fabs(b));
    bm2 = bm1;
    bm1 = b;
    if (k > rho + 4 && std::fabs(bm1) + std::fabs(bm2) < tol * big) break;
  }
  return sum;
}

/// E(X, Y) at a table node. The terms of the series reach about e^rho while E is of order
/// e^-Y times the sum: double precision suffices (rounding ~ e^(rho - Y) 1e-16 < 5e-13) where
/// rho - Y < 8, long double elsewhere (~ e^(rho - Y) 5e-20 < 3e-11 on the table).
long double table_e(long double X, long double Y) {
  const long double rho = std::sqrt(X * X + Y * Y);
  if (rho - Y < 8) {
    const double b = series_b<double>(static_cast<double>(X), static_cast<double>(Y), 1e-18);
    return b * std::exp(-static_cast<double>(Y));
  }
  return series_b<long double>(X, Y, 1e-21L) * std::exp(-Y);
}

/// J0, J1, Yhat0 = Y0 - (2/pi) ln(X) J0 and Yhat0' by their power series (A&S 9.1.10, 9.1.13).
std::array<long double, 4> series_bessel(long double X) {
  const long double q = X * X / 4;
  long double j0 = 0, j1 = 0, s = 0, ds = 0;
  long double t0 = 1;      // (-q)^m / (m!)^2
  long double t1 = X / 2;  // (-1)^m (X/2)^(2m+1) / (m! (m+1)!)
  long double h = 0;       // harmonic number H_m
  for (int m = 0; m < 400; ++m) {
    j0 += t0;
    j1 += t1;
    if (m >= 1) {
      h += 1.0L / m;
      s += -h * t0;               // (-1)^(m+1) H_m q^m / (m!)^2
      ds += -h * t0 * 2 * m / X;  // derivative of the same (X > 0 only when m >= 1)
    }
    t0 *= -q / ((m + 1.0L) * (m + 1.0L));
    t1 *= -q / ((m + 1.0L) * (m + 2.0L));
    if (m > X + 4 && std::fabs(t0) + std::fabs(t1) < 1e-26L) break;
  }
  if (X == 0) ds = 0;
  const long double c = 2 / kPiL * (kEulerL - std::log(2.0L));
  return {j0, j1, c * j0 + 2 / kPiL * s, -c * j1 + 2 / kPiL * ds};
}

/// Monomial coefficients of the Chebyshev polynomials: tm[j][a] = coefficient of t^a in T_j.
template <int N>
std::array<std::array<long double, N>, N> chebyshev_monomials() {
  std::array<std::array<long double, N>, N> tm{};
  tm[0][0] = 1;
  if (N > 1) tm[1][1] = 1;
  for (int j = 1; j + 1 < N; ++j)
    for (int a = 0; a < N; ++a) tm[j + 1][a] = (a > 0 ? 2 * tm[j][a - 1] : 0) - tm[j - 1][a];
  return tm;
}

Tables build_tables() {
  Tables tb;
  for (int iy = 0; iy < kNy; ++iy) tb.exp_row[iy] = static_cast<double>(std::exp(-(iy + 0.5L) * kWidth));
  {
    long double c = 1;
    for (int k = 0; k < kExpTerms; ++k) {
      tb.exp_poly[k] = static_cast<double>(c);
      c *= -0.5L * kWidth / (k + 1);
    }
  }
  for (int i = 0; i < 128; ++i) {
    const long double c = 1.0L + (i + 0.5L) / 128.0L;
    tb.log_inv_c[i] = static_cast<double>(1.0L / c);
    tb.log_c[i] = static_cast<double>(std::log(c));
  }
  // 1-D: J0, J1, Yhat0, Yhat0' on [0, kXMax).
  {
    const auto tm = chebyshev_monomials<kN1>();
    std::array<long double, kN1> node{};
    for (int k = 0; k < kN1; ++k) node[k] = std::cos(kPiL * (k + 0.5L) / kN1);
    tb.c1.assign(static_cast<std::size_t>(kNx) * kN1 * kFun1, 0.0);
    for (int p = 0; p < kNx; ++p) {
      std::array<std::array<long double, kFun1>, kN1> f{};
      for (int k = 0; k < kN1; ++k) f[k] = series_bessel((p + 0.5L + 0.5L * node[k]) * kWidth);
      for (int fn = 0; fn < kFun1; ++fn) {
        std::array<long double, kN1> cheb{};
        for (int j = 0; j < kN1; ++j) {
          long double acc = 0;
          for (int k = 0; k < kN1; ++k) acc += f[k][fn] * std::cos(kPiL * j * (k + 0.5L) / kN1);
          cheb[j] = acc * (j == 0 ? 1.0L : 2.0L) / kN1;
        }
        for (int a = 0; a < kN1; ++a) {
          long double m = 0;
          for (int j = 0; j < kN1; ++j) m += cheb[j] * tm[j][a];
          tb.c1[(static_cast<std::size_t>(p) * kN1 + a) * kFun1 + fn] = static_cast<double>(m);
        }
      }
    }
  }
  // 2-D: E = e^-Y sum beta_k on [0, kXMax) x [0, kYMax).
  {
    const auto tmx = chebyshev_monomials<kNX2>();
    const auto tmy = chebyshev_monomials<kNY2>();
    std::array<long double, kNX2> nodex{};
    std::array<long double, kNY2> nodey{};
    std::array<std::array<long double, kNX2>, kNX2> cosx{};  // T_j(nodex_k)
    std::array<std::array<long double, kNY2>, kNY2> cosy{};
    for (int k = 0; k < kNX2; ++k) nodex[k] = std::cos(kPiL * (k + 0.5L) / kNX2);
    for (int k = 0; k < kNY2; ++k) nodey[k] = std::cos(kPiL * (k + 0.5L) / kNY2);
    for (int j = 0; j < kNX2; ++j)
      for (int k = 0; k < kNX2; ++k) cosx[j][k] = std::cos(kPiL * j * (k + 0.5L) / kNX2);
    for (int j = 0; j < kNY2; ++j)
      for (int k = 0; k < kNY2; ++k) cosy[j][k] = std::cos(kPiL * j * (k + 0.5L) / kNY2);
    tb.c2.assign(static_cast<std::size_t>(kNx) * kNy * kNC2, 0.0);
    for (int iy = 0; iy < kNy; ++iy) {
      for (int ix = 0; ix < kNx; ++ix) {
        std::array<std::array<long double, kNY2>, kNX2> f{};  // f[kx][ky]
        for (int kx = 0; kx < kNX2; ++kx) {
          const long double X = (ix + 0.5L + 0.5L * nodex[kx]) * kWidth;
          for (int ky = 0; ky < kNY2; ++ky) {
            const long double Y = (iy + 0.5L + 0.5L * nodey[ky]) * kWidth;
            f[kx][ky] = table_e(X, Y);
          }
        }
        // Chebyshev coefficients cheb[i][j] (i: X degree, j: Y degree), then local monomials.
        std::array<std::array<long double, kNY2>, kNX2> half{}, cheb{}, mid{};
        for (int kx = 0; kx < kNX2; ++kx)
          for (int j = 0; j < kNY2; ++j) {
            long double acc = 0;
            for (int ky = 0; ky < kNY2; ++ky) acc += f[kx][ky] * cosy[j][ky];
            half[kx][j] = acc * (j == 0 ? 1.0L : 2.0L) / kNY2;
          }
        for (int i = 0; i < kNX2; ++i)
          for (int j = 0; j < kNY2; ++j) {
            long double acc = 0;
            for (int kx = 0; kx < kNX2; ++kx) acc += half[kx][j] * cosx[i][kx];
            cheb[i][j] = acc * (i == 0 ? 1.0L : 2.0L) / kNX2;
          }
        for (int i = 0; i < kNX2; ++i)  // mid[i][b] = sum_j cheb[i][j] tmy[j][b]
          for (int b = 0; b < kNY2; ++b) {
            long double acc = 0;
            for (int j = b; j < kNY2; ++j) acc += cheb[i][j] * tmy[j][b];
            mid[i][b] = acc;
          }
        double* out = &tb.c2[static_cast<std::size_t>(iy * kNx + ix) * kNC2];
        for (int a = 0; a < kNX2; ++a)
          for (int b = 0; b < kNY2; ++b) {
            long double acc = 0;
            for (int i = a; i < kNX2; ++i) acc += mid[i][b] * tmx[i][a];
            out[b * kNX2 + a] = static_cast<double>(acc);
          }
      }
    }
  }
  return tb;
}

// ---------------------------------------------------------------------------------------------
// Fast kernel.

/// F, its X and Y derivatives, and the imaginary part e^-Y J0(X) with its X derivative.
struct FValue {
  double F, F_X, F_Y, I, I_X;
};

/// J0, J1, Yhat0, Yhat0' at 0 <= X < kXMax from the 1-D patches.
inline void bessel_table(const Tables& tb, double X, double out[kFun1]) {
  const int ix = static_cast<int>(X * kInvWidth);
  const double t = 2.0 * kInvWidth * X - (2 * ix + 1);
  const double* c = &tb.c1[static_cast<std::size_t>(ix) * kN1 * kFun1];
  double a0 = c[kDeg1 * kFun1 + 0], a1 = c[kDeg1 * kFun1 + 1], a2 = c[kDeg1 * kFun1 + 2], a3 = c[kDeg1 * kFun1 + 3];
  for (int p = kDeg1 - 1; p >= 0; --p) {
    const double* cp = c + p * kFun1;
    a0 = a0 * t + cp[0];
    a1 = a1 * t + cp[1];
    a2 = a2 * t + cp[2];
    a3 = a3 * t + cp[3];
  }
  out[0] = a0;
  out[1] = a1;
  out[2] = a2;
  out[3] = a3;
}

/// J0, J1, Y0, Y1 for X >= kXMax from the Hankel expansions (A&S 9.2.5-9.2.10), to 1e-14.
inline void bessel_hankel(double X, double& j0, double& j1, double& y0, double& y1) {
  const double u = 1.0 / X;
  double p0 = 1.0, q0 = 0.0, p1 = 1.0, q1 = 0.0, uk = 1.0;
  for (int k = 1; k < kHankelTerms; k += 2) {
    uk *= u;
    const double tq0 = kHankel0[k] * uk, tq1 = kHankel1[k] * uk;
    uk *= u;
    const double tp0 = kHankel0[k + 1] * uk, tp1 = kHankel1[k + 1] * uk;
    q0 += tq0;
    q1 += tq1;
    p0 += tp0;
    p1 += tp1;
    if (std::fabs(tp1) + std::fabs(tp0) < 1e-15) break;
  }
  const double amp = std::sqrt(2.0 / (kPi * X));
  const double s = std::sin(X), c = std::cos(X);
  // chi0 = X - pi/4, chi1 = X - 3 pi/4.
  const double r = std::numbers::sqrt2 / 2;
  const double c0 = r * (c + s), s0 = r * (s - c);
  // chi1 = chi0 - pi/2: cos chi1 = sin chi0, sin chi1 = -cos chi0.
  const double cc1 = s0, ss1 = -c0;
  j0 = amp * (p0 * c0 - q0 * s0);
  y0 = amp * (p0 * s0 + q0 * c0);
  j1 = amp * (p1 * cc1 - q1 * ss1);
  y1 = amp * (p1 * ss1 + q1 * cc1);
}

/// ln x for normal, finite x > 0 (the caller guarantees it): x = 2^e m, m in [1, 2) in cell i of
/// width 1/128 around c_i, ln x = e ln 2 + ln c_i + ln(1 + r), r = m / c_i - 1, |r| < 1/257,
/// ln(1 + r) by its Taylor series to r^6 (truncation < 2e-17; the table method of Tang 1990,
/// ACM TOMS 16, as in most libm's). Inlined, it overlaps with the table evaluation.
inline double fast_log(const Tables& tb, double x) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  const int e = static_cast<int>(bits >> 52) - 1023;
  const int i = static_cast<int>((bits >> 45) & 127);
  const double m = std::bit_cast<double>((bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
  const double r = m * tb.log_inv_c[i] - 1.0;  // exact to rounding: m and 1/c_i are close
  const double r2 = r * r;
  const double p = r - r2 * (0.5 - r * (1.0 / 3.0)) + r2 * r2 * (-0.25 + r * (0.2 - r * (1.0 / 6.0)));
  constexpr double ln2 = std::numbers::ln2;
  return e * ln2 + (tb.log_c[i] + p);
}

/// Powers p[0..n-1] of t with a short dependency chain (t, t^2, t^4 first).
template <int N>
inline void powers(double t, double* p) {
  p[0] = 1.0;
  if (N > 1) p[1] = t;
  for (int k = 2; k < N; ++k) p[k] = p[k / 2] * p[k - k / 2];
}

/// Inlined into the scalar batch loop (out of line it costs ~20 %: FValue through memory).
[[gnu::always_inline]] inline FValue near_field(const Tables& tb, double X, double Y) {
  const int ix = static_cast<int>(X * kInvWidth);
  const int iy = static_cast<int>(Y * kInvWidth);
  const double t = 2.0 * kInvWidth * X - (2 * ix + 1);
  const double s = 2.0 * kInvWidth * Y - (2 * iy + 1);
  // Sums of coefficients times powers rather than Horner: independent products vectorise and the
  // dependency chains stay short (the evaluator is latency bound otherwise).
  constexpr int kNp = kN1 > kNX2 ? kN1 : kNX2;
  constexpr int kNs = kNY2 > 12 ? kNY2 : 12;
  double tp[kNp], sp[kNs];
  powers<kNp>(t, tp);
  powers<kNs>(s, sp);

  // 1-D: J0, J1, Yhat0, Yhat0'.
  const double* c1 = &tb.c1[static_cast<std::size_t>(ix) * kN1 * kFun1];
  double b0[kFun1] = {0, 0, 0, 0}, b1[kFun1] = {0, 0, 0, 0};
  for (int p = 0; p + 1 < kN1; p += 2)
    for (int f = 0; f < kFun1; ++f) {
      b0[f] += c1[p * kFun1 + f] * tp[p];
      b1[f] += c1[(p + 1) * kFun1 + f] * tp[p + 1];
    }
  if (kN1 % 2)
    for (int f = 0; f < kFun1; ++f) b0[f] += c1[(kN1 - 1) * kFun1 + f] * tp[kN1 - 1];
  const double j0 = b0[0] + b1[0], j1 = b0[1] + b1[1], yh = b0[2] + b1[2], yhp = b0[3] + b1[3];

  // 2-D: q_a = sum_b c_ba s^b, E = sum_a q_a t^a, dE/dt = sum_a a q_a t^(a-1).
  const double* c = &tb.c2[static_cast<std::size_t>(iy * kNx + ix) * kNC2];
  double q0[kNX2], q1[kNX2];
  for (int a = 0; a < kNX2; ++a) {
    q0[a] = 0.0;
    q1[a] = 0.0;
  }
  for (int b = 0; b + 1 < kNY2; b += 2)
    for (int a = 0; a < kNX2; ++a) {
      q0[a] += c[b * kNX2 + a] * sp[b];
      q1[a] += c[(b + 1) * kNX2 + a] * sp[b + 1];
    }
  if (kNY2 % 2)
    for (int a = 0; a < kNX2; ++a) q0[a] += c[(kNY2 - 1) * kNX2 + a] * sp[kNY2 - 1];
  double e0 = 0.0, e1 = 0.0, d0 = 0.0, d1 = 0.0;
  for (int a = 0; a + 1 < kNX2; a += 2) {
    const double qa = q0[a] + q1[a], qb = q0[a + 1] + q1[a + 1];
    e0 += qa * tp[a];
    e1 += qb * tp[a + 1];
    if (a > 0) d0 += a * qa * tp[a - 1];
    d1 += (a + 1) * qb * tp[a];
  }
  if (kNX2 % 2) {
    const double qa = q0[kNX2 - 1] + q1[kNX2 - 1];
    e0 += qa * tp[kNX2 - 1];
    d0 += (kNX2 - 1) * qa * tp[kNX2 - 2];
  }
  const double e = e0 + e1;
  const double e_x = (d0 + d1) * (2.0 * kInvWidth);

  const double rho = std::sqrt(X * X + Y * Y);
  const double ypr = Y + rho;
  const double L = ypr > 1e-300 ? fast_log(tb, ypr) : std::log(ypr);
  double ex0 = 0.0, ex1 = 0.0;
  for (int k = 0; k < kExpTerms; k += 2) {
    ex0 += tb.exp_poly[k] * sp[k];
    ex1 += tb.exp_poly[k + 1] * sp[k + 1];
  }
  const double ey = tb.exp_row[iy] * (ex0 + ex1);
  const double inv = 1.0 / (rho * ypr);
  const double inv_rho = ypr * inv;
  FValue v;
  v.F = -2.0 * ey * j0 * L - kPi * ey * yh - 2.0 * rho * e;
  v.F_X = ey * (2.0 * j1 * L - 2.0 * j0 * X * inv - kPi * yhp) - 2.0 * X * inv_rho * e - 2.0 * rho * e_x;
  v.F_Y = -v.F - 2.0 * inv_rho;
  v.I = ey * j0;
  v.I_X = -ey * j1;
  return v;
}

/// Out of line: rarely reached on ship meshes, and kept out of the near-field loop.
[[gnu::noinline]] FValue far_field(const Tables& tb, double X, double Y) {
  const double rho = std::sqrt(X * X + Y * Y);
  const double inv = 1.0 / rho;
  const double sn = X * inv;
  // -2 sum T_n to its smallest term, T_n = n! P_n(c) / rho^(n+1) = (-d/dY)^n (1/rho), and
  // dT_n/dX = -(X/rho) D_n, D_n = n! P'_(n+1)(c) / rho^(n+2) (P'_(n+1) = Gegenbauer C_n^(3/2)).
  // Division-free three-term recurrences (from those of P_n and C_n^(3/2), w = 1/rho^2):
  //   T_(n+1) = w [(2n+1) Y T_n - n^2 T_(n-1)],   D_n = w [(2n+1) Y D_(n-1) - (n^2-1) D_(n-2)].
  const double w = inv * inv;
  double T = inv, Tm1 = 0.0, D = w, Dm1 = 0.0;  // T_0, T_-1, D_0, D_-1
  double f = inv;                               // n! / rho^(n+1), the size of T_n
  double sum = 0.0, dsum = 0.0;
  for (int n = 0;; ++n) {
    sum += T;
    dsum += D;
    if (n + 1.0 >= rho) break;  // smallest term reached (optimal truncation)
    f *= (n + 1.0) * inv;
    if (f < 2e-12) break;  // next term below 4e-12 absolute (F >= 2/rho ~ 1e-5 here)
    const double m = n + 1.0;
    const double Tn1 = w * ((2.0 * n + 1.0) * Y * T - static_cast<double>(n) * n * Tm1);
    const double Dn1 = w * ((2.0 * m + 1.0) * Y * D - (m * m - 1.0) * Dm1);
    Tm1 = T;
    T = Tn1;
    Dm1 = D;
    D = Dn1;
  }
  FValue v;
  v.F = -2.0 * sum;
  v.F_X = 2.0 * sn * dsum;
  v.I = 0.0;
  v.I_X = 0.0;
  if (Y < 40.0) {
    const double ey = std::exp(-Y);
    double j0, j1, y0, y1;
    if (X >= 1.0) {
      deep_detail::bessel_j0_j1_y0_y1(X, j0, j1, y0, y1);
    } else {
      // Here Y >= kYMax: the pole term is below the e^-rho truncation error of the series,
      // and Y0's logarithm at X -> 0 is not part of F (F(0, Y) = -2 e^-Y Ei(Y) is finite).
      double b[kFun1];
      bessel_table(tb, X, b);
      j0 = b[0];
      j1 = b[1];
      y0 = 0.0;
      y1 = 0.0;
    }
    v.F += -2.0 * kPi * ey * y0;
    v.F_X += 2.0 * kPi * ey * y1;
    v.I = ey * j0;
    v.I_X = -ey * j1;
  }
  v.F_Y = -v.F - 2.0 * inv;
  return v;
}

[[gnu::always_inline]] inline FValue evaluate_f(const Tables& tb, double X, double Y) {
  if (X < kXMax && Y < kYMax) return near_field(tb, X, Y);
  return far_field(tb, X, Y);
}

/// W, dW/dR, dW/dz for n points at wave number K (see WaveTerm::evaluate), one at a time.
inline void store(double K, const FValue& v, WaveValue& out) {
  const double K2 = K * K, two_pi = 2.0 * kPi;
  out.g = cplx(K * v.F, two_pi * K * v.I);
  out.g_R = cplx(K2 * v.F_X, two_pi * K2 * v.I_X);
  out.g_z = cplx(-K2 * v.F_Y, two_pi * K2 * v.I);
}

/// X = K R and Y = -K (z + zeta) >= 0 (points a rounding error above z = 0 are taken on it).
inline void scaled(double K, const WavePoint& p, double& X, double& Y) {
  X = K * p.R;
  Y = std::max(-K * (p.z + p.zeta), 0.0);
}

void evaluate_batch_scalar(const Tables& tb, double K, const WavePoint* points, WaveValue* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    double X, Y;
    scaled(K, points[i], X, Y);
    store(K, evaluate_f(tb, X, Y), out[i]);
  }
}

/// The same with the near-field points, and the far-field points with X in [kXMax, kFarXMax] and
/// Y < kFarYMax, gathered in fours for the AVX2 kernels (other points and the origin X = Y = 0 take
/// the scalar path; a last group of two or three is padded, of one computed by the scalar code;
/// order kept).
void evaluate_batch_avx2(const Tables& tb, double K, const WavePoint* points, WaveValue* out, std::size_t n) {
  struct Group {
    double xs[4], ys[4];
    WaveValue* dst[4];
    int m = 0;
  };
  Group near, far;
  WaveValue scratch[3];
  auto pad = [&](Group& g) {
    for (int l = g.m; l < 4; ++l) {
      g.xs[l] = g.xs[0];
      g.ys[l] = g.ys[0];
      g.dst[l] = &scratch[l - 1];
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    double X, Y;
    scaled(K, points[i], X, Y);
    if (X < kXMax && Y < kYMax && (X > 1e-100 || Y > 1e-100)) {
      near.xs[near.m] = X;
      near.ys[near.m] = Y;
      near.dst[near.m] = &out[i];
      if (++near.m == 4) {
        near_field_x4_avx2(tb, K, near.xs, near.ys, near.dst);
        near.m = 0;
      }
    } else if (X >= kXMax && X <= kFarXMax && Y < kFarYMax) {
      far.xs[far.m] = X;
      far.ys[far.m] = Y;
      far.dst[far.m] = &out[i];
      if (++far.m == 4) {
        far_field_x4_avx2(K, far.xs, far.ys, far.dst);
        far.m = 0;
      }
    } else {
      store(K, evaluate_f(tb, X, Y), out[i]);
    }
  }
  // A last group of one point is cheaper in the scalar code (a padded group costs four).
  if (near.m == 1) {
    store(K, near_field(tb, near.xs[0], near.ys[0]), *near.dst[0]);
  } else if (near.m > 1) {
    pad(near);
    near_field_x4_avx2(tb, K, near.xs, near.ys, near.dst);
  }
  if (far.m == 1) {
    store(K, far_field(tb, far.xs[0], far.ys[0]), *far.dst[0]);
  } else if (far.m > 1) {
    pad(far);
    far_field_x4_avx2(K, far.xs, far.ys, far.dst);
  }
}

class DeepWaveTerm final : public WaveTerm {
 public:
  DeepWaveTerm(double K, bool avx2) : K_(K), avx2_(avx2), tables_(&deep_tables()) {}

  std::string settings() const override {
    char buf[360];
    std::snprintf(buf, sizeof buf,
                  "deep water wave term, K = %.12g 1/m: exact log/cone splitting + Chebyshev patches "
                  "(%gx%g, degree %d in KR, %d in K|z+zeta|) for K R < %g, -K(z+zeta) < %g; Legendre "
                  "far-field series + Hankel asymptotics beyond (docs/green_deep.md); %s kernel",
                  K_, kWidth, kWidth, kDegX, kDegY, kXMax, kYMax, avx2_ ? "AVX2+FMA batch" : "scalar");
    return buf;
  }

  std::vector<Image> images() const override { return {Image{-1.0, 0.0, 1.0}}; }

  void evaluate(std::span<const WavePoint> points, std::span<WaveValue> out) const override {
    SEABEM_REQUIRE(out.size() == points.size(), "wave term: output span size differs from input");
    if (avx2_)
      evaluate_batch_avx2(*tables_, K_, points.data(), out.data(), points.size());
    else
      evaluate_batch_scalar(*tables_, K_, points.data(), out.data(), points.size());
  }

 private:
  double K_;
  bool avx2_;
  const Tables* tables_;
};

}  // namespace

/// The tables, built once on first use (thread-safe static initialisation, C++11 [stmt.dcl]/4).
const deep_detail::Tables& deep_detail::deep_tables() {
  static const Tables tb = build_tables();
  return tb;
}

bool deep_kernel_supported(DeepKernel kernel) { return kernel != DeepKernel::Avx2 || detail::cpu_has_avx2_fma(); }

void deep_detail::bessel_j0_j1_y0_y1(double x, double& j0, double& j1, double& y0, double& y1) {
  if (x >= kXMax) {
    bessel_hankel(x, j0, j1, y0, y1);
    return;
  }
  double b[kFun1];
  bessel_table(deep_tables(), x, b);
  j0 = b[0];
  j1 = b[1];
  // Y0 = Yhat0 + (2/pi) ln x J0,  Y1 = -Y0' (Yhat0 entire, A&S 9.1.13).
  const double lx = std::log(x);
  y0 = b[2] + 2.0 / kPi * lx * j0;
  y1 = -(b[3] + 2.0 / kPi * (j0 / x - lx * j1));
}

std::unique_ptr<WaveTerm> make_deep_wave_term(double K, DeepKernel kernel) {
  SEABEM_REQUIRE(std::isfinite(K) && K > 0, "deep-water wave term needs a wave number K > 0");
  SEABEM_REQUIRE(deep_kernel_supported(kernel),
                 "deep-water wave term: the AVX2 + FMA kernel was requested but this CPU lacks AVX2 or FMA");
  const bool avx2 = kernel == DeepKernel::Avx2 || (kernel == DeepKernel::Auto && detail::cpu_has_avx2_fma());
  return std::make_unique<DeepWaveTerm>(K, avx2);
}

}  // namespace seabem::green
