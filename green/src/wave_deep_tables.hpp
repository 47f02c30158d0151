// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to seabem_green_deep: the near-field tables of the deep-water wave term shared by the
// scalar evaluator (wave_deep.cpp) and the AVX2 batch kernel (wave_deep_avx2.cpp).
// docs/green_deep.md describes the method.
#include <array>
#include <vector>

#include "seabem/green/green.hpp"

namespace seabem::green::deep_detail {

constexpr double kXMax = 20.0;  ///< near-field table: 0 <= X < kXMax
constexpr double kYMax = 28.0;  ///< near-field table: 0 <= Y < kYMax
constexpr double kWidth = 0.5;  ///< patch width in X and Y
constexpr double kInvWidth = 1.0 / kWidth;
constexpr int kNx = 40;   ///< kXMax / kWidth
constexpr int kNy = 56;   ///< kYMax / kWidth
constexpr int kDegX = 7;  ///< 2-D patch degree in X
constexpr int kDegY = 7;  ///< 2-D patch degree in Y
constexpr int kNX2 = kDegX + 1;
constexpr int kNY2 = kDegY + 1;
constexpr int kNC2 = kNX2 * kNY2;  ///< coefficients per 2-D patch
constexpr int kDeg1 = 9;           ///< 1-D patch degree
constexpr int kN1 = kDeg1 + 1;
constexpr int kFun1 = 4;       ///< J0, J1, Yhat0, Yhat0'
constexpr int kExpTerms = 12;  ///< Taylor terms of exp(-Y) within a patch row

/// Signed coefficients of the Hankel expansions for order nu (A&S 9.2.9-9.2.10):
/// a_k(nu) = prod_(j=1..k) (4 nu^2 - (2j-1)^2) / (k! 8^k), times (-1)^(k/2) for even k (P) and
/// (-1)^((k-1)/2) for odd k (Q).
inline constexpr int kHankelTerms = 40;
constexpr std::array<double, kHankelTerms> hankel_coefficients(int nu) {
  std::array<double, kHankelTerms> a{};
  double t = 1.0;
  for (int k = 0; k < kHankelTerms; ++k) {
    if (k > 0) {
      const double odd = 2.0 * k - 1.0;
      t *= (4.0 * nu * nu - odd * odd) / (8.0 * k);
    }
    const int sign = (k % 4 == 0 || k % 4 == 1) ? 1 : -1;
    a[k] = sign * t;
  }
  return a;
}
inline constexpr std::array<double, kHankelTerms> kHankel0 = hankel_coefficients(0);
inline constexpr std::array<double, kHankelTerms> kHankel1 = hankel_coefficients(1);

/// The far-field AVX2 kernel handles X in [kXMax, kFarXMax] with Y < kFarYMax (wider X would need a
/// longer pi/2 reduction; beyond kFarYMax the pole term e^-Y is below 4e-18 and the scalar code
/// drops it).
inline constexpr double kFarXMax = 1e5;
inline constexpr double kFarYMax = 40.0;

struct Tables {
  /// Natural logarithm: for the 128 leading mantissa bits' cells, 1/c_i and ln(c_i) (c_i the
  /// cell centre in [1, 2)); see fast_log.
  std::array<double, 128> log_inv_c{}, log_c{};
  /// exp(-Y) on the 2-D patch rows: exp(-Y) = exp_row[iy] sum_k exp_poly[k] s^k, s the local
  /// coordinate (Y = (iy + 1/2 + s/2) kWidth); Taylor series of exp(-s kWidth/2) to degree 11
  /// (truncation < 2e-16 relative for kWidth = 1/2).
  std::array<double, 64> exp_row{};
  std::array<double, kExpTerms> exp_poly{};
  /// 1-D patches: c1[(patch * kN1 + power) * kFun1 + function], local t in [-1, 1].
  std::vector<double> c1;
  /// 2-D patches of E: c2[(iy * kNx + ix) * kNC2 + ypower * kNX2 + xpower].
  std::vector<double> c2;
};

/// The tables, built once on first use (thread-safe static initialisation).
const Tables& deep_tables();

/// J0, J1, Y0, Y1 at x > 0 from the tables (x < kXMax: Chebyshev patches of J0, J1 and the entire
/// part of Y0, ~1e-14) or the Hankel expansions (x >= kXMax, to 1e-14): one pass for all four,
/// several times cheaper than glibc's j0, j1, y0, y1 (used by the finite-depth far field).
void bessel_j0_j1_y0_y1(double x, double& j0, double& j1, double& y0, double& y1);

/// The near-field formula for four points at once (AVX2 + FMA; call only when
/// detail::cpu_has_avx2_fma()). Each X[l] in [0, kXMax), Y[l] in [0, kYMax), X[l] + Y[l] > 1e-100.
/// Writes the wave term at wave number K (as WaveTerm::evaluate) to *out[l].
void near_field_x4_avx2(const Tables& tb, double K, const double* X, const double* Y, WaveValue* const* out);

/// The far-field formula (Legendre series + Hankel expansions, as far_field() in wave_deep.cpp)
/// for four points with X[l] in [kXMax, kFarXMax], Y[l] in [0, kFarYMax).
void far_field_x4_avx2(double K, const double* X, const double* Y, WaveValue* const* out);

}  // namespace seabem::green::deep_detail
