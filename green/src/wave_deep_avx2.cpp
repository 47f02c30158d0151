// SPDX-License-Identifier: GPL-3.0-or-later
// AVX2 + FMA kernel of the deep-water wave term's near field, four points at a time
// (docs/green_deep.md, "Kernels"). Same tables and formula as near_field() in wave_deep.cpp:
//   F   = -2 e^-Y J0 ln(Y + rho) - pi e^-Y Yhat0 - 2 rho E
//   F_X = e^-Y (2 J1 L - 2 J0 X / (rho (Y + rho)) - pi Yhat0') - 2 X E / rho - 2 rho dE/dX
//   F_Y = -F - 2 / rho,  Im part e^-Y J0, its X derivative -e^-Y J1.
// The lane-parallel parts (powers of the local coordinates, sqrt, logarithm, exponential,
// division, the final combination) run across the four points; each point's table patch is read
// contiguously (its 8 x 8 coefficients as 4-wide rows, the four 1-D functions as one vector) and
// the per-point partial sums are brought back across lanes by 4 x 4 transposes. No gathers.
//
// Only the functions below carry the target attribute, so nothing compiled for AVX2 can be merged
// with (and replace) code of other translation units; detail::cpu_has_avx2_fma() (cpu_features.hpp) checks the CPU at
// run time.
#include <cstdint>
#include <cstring>
#include <numbers>

#include "seabem/error.hpp"
#include "wave_deep_tables.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SEABEM_HAVE_AVX2_KERNEL 1
#endif

namespace seabem::green::deep_detail {

#ifdef SEABEM_HAVE_AVX2_KERNEL

namespace {

#define SEABEM_AVX2 __attribute__((target("avx2,fma")))

/// In-place 4 x 4 transpose: r_i[j] <- r_j[i].
SEABEM_AVX2 inline void transpose4(__m256d& r0, __m256d& r1, __m256d& r2, __m256d& r3) {
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1);  // r0[0] r1[0] r0[2] r1[2]
  const __m256d t1 = _mm256_unpackhi_pd(r0, r1);  // r0[1] r1[1] r0[3] r1[3]
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3);
  const __m256d t3 = _mm256_unpackhi_pd(r2, r3);
  r0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  r1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  r2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  r3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

/// [sum v0, sum v1, sum v2, sum v3] (sums over each vector's four entries).
SEABEM_AVX2 inline __m256d hsum4(__m256d v0, __m256d v1, __m256d v2, __m256d v3) {
  const __m256d s01 = _mm256_hadd_pd(v0, v1);  // v0[0]+v0[1], v1[0]+v1[1], v0[2]+v0[3], v1[2]+v1[3]
  const __m256d s23 = _mm256_hadd_pd(v2, v3);
  return _mm256_add_pd(_mm256_permute2f128_pd(s01, s23, 0x20), _mm256_permute2f128_pd(s01, s23, 0x31));
}

SEABEM_AVX2 inline __m256d splat(double x) { return _mm256_set1_pd(x); }

/// ln x, lane-wise, for normal finite x > 0: the method of fast_log() in wave_deep.cpp (Tang's
/// table of 128 cells, Taylor series of ln(1 + r) to r^6).
SEABEM_AVX2 inline __m256d log4(const Tables& tb, __m256d x) {
  const __m256i bits = _mm256_castpd_si256(x);
  // Biased exponent as a double: OR it into the mantissa of 2^52 and subtract 2^52.
  const __m256i e52 = _mm256_or_si256(_mm256_srli_epi64(bits, 52), _mm256_set1_epi64x(0x4330000000000000LL));
  const __m256d e = _mm256_sub_pd(_mm256_castsi256_pd(e52), splat(4503599627370496.0 + 1023.0));
  alignas(32) std::int64_t idx[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(idx),
                     _mm256_and_si256(_mm256_srli_epi64(bits, 45), _mm256_set1_epi64x(127)));
  const __m256d inv_c =
      _mm256_set_pd(tb.log_inv_c[idx[3]], tb.log_inv_c[idx[2]], tb.log_inv_c[idx[1]], tb.log_inv_c[idx[0]]);
  const __m256d log_c = _mm256_set_pd(tb.log_c[idx[3]], tb.log_c[idx[2]], tb.log_c[idx[1]], tb.log_c[idx[0]]);
  const __m256i mbits = _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi64x(0x000FFFFFFFFFFFFFLL)),
                                        _mm256_set1_epi64x(0x3FF0000000000000LL));
  const __m256d r = _mm256_fmsub_pd(_mm256_castsi256_pd(mbits), inv_c, splat(1.0));
  const __m256d r2 = _mm256_mul_pd(r, r);
  // p = r - r^2 (1/2 - r/3) + r^4 (-1/4 + r (1/5 - r/6))
  const __m256d a = _mm256_fnmadd_pd(r, splat(1.0 / 3.0), splat(0.5));
  const __m256d b = _mm256_fmadd_pd(r, _mm256_fnmadd_pd(r, splat(1.0 / 6.0), splat(0.2)), splat(-0.25));
  const __m256d p = _mm256_fmadd_pd(_mm256_mul_pd(r2, r2), b, _mm256_fnmadd_pd(r2, a, r));
  return _mm256_fmadd_pd(e, splat(std::numbers::ln2), _mm256_add_pd(log_c, p));
}

/// Writes W = K F + 2 pi i K I, dW/dR = K^2 F_X - 2 pi i K^2 e^-Y J1, dW/dz = -K^2 F_Y + 2 pi i K^2 I
/// for the four lanes (eyj1 = e^-Y J1).
SEABEM_AVX2 inline void store4(double K, __m256d F, __m256d F_X, __m256d F_Y, __m256d I, __m256d eyj1,
                               WaveValue* const* out) {
  const double K2 = K * K, c2pk = 2.0 * std::numbers::pi * K, c2pk2 = c2pk * K;
  alignas(32) double g_re[4], g_im[4], gr_re[4], gr_im[4], gz_re[4], gz_im[4];
  _mm256_store_pd(g_re, _mm256_mul_pd(splat(K), F));
  _mm256_store_pd(g_im, _mm256_mul_pd(splat(c2pk), I));
  _mm256_store_pd(gr_re, _mm256_mul_pd(splat(K2), F_X));
  _mm256_store_pd(gr_im, _mm256_mul_pd(splat(-c2pk2), eyj1));
  _mm256_store_pd(gz_re, _mm256_mul_pd(splat(-K2), F_Y));
  _mm256_store_pd(gz_im, _mm256_mul_pd(splat(c2pk2), I));
  for (int l = 0; l < 4; ++l) {
    out[l]->g = cplx(g_re[l], g_im[l]);
    out[l]->g_R = cplx(gr_re[l], gr_im[l]);
    out[l]->g_z = cplx(gz_re[l], gz_im[l]);
  }
}

/// One point's table sums (powers read with stride 4 from the lane-interleaved arrays):
/// pe, pd = the four-entry partial sums of E and dE/dt (reduced across entries by hsum4), bes =
/// [J0, J1, Yhat0, Yhat0'].
SEABEM_AVX2 inline void lane_sums(const Tables& tb, int ix, int iy, const double* sp, const double* tp, __m256d tlo,
                                  __m256d thi, __m256d dlo, __m256d dhi, __m256d& pe, __m256d& pd, __m256d& bes) {
  // 2-D patch: q_a = sum_b c_ba s^b as two 4-wide rows (a = 0..3, 4..7).
  const double* c = &tb.c2[static_cast<std::size_t>(iy * kNx + ix) * kNC2];
  __m256d qlo0 = _mm256_setzero_pd(), qhi0 = _mm256_setzero_pd();
  __m256d qlo1 = _mm256_setzero_pd(), qhi1 = _mm256_setzero_pd();
  for (int b = 0; b + 1 < kNY2; b += 2) {
    const __m256d s0 = _mm256_broadcast_sd(sp + 4 * b), s1 = _mm256_broadcast_sd(sp + 4 * (b + 1));
    qlo0 = _mm256_fmadd_pd(_mm256_loadu_pd(c + b * kNX2), s0, qlo0);
    qhi0 = _mm256_fmadd_pd(_mm256_loadu_pd(c + b * kNX2 + 4), s0, qhi0);
    qlo1 = _mm256_fmadd_pd(_mm256_loadu_pd(c + (b + 1) * kNX2), s1, qlo1);
    qhi1 = _mm256_fmadd_pd(_mm256_loadu_pd(c + (b + 1) * kNX2 + 4), s1, qhi1);
  }
  const __m256d qlo = _mm256_add_pd(qlo0, qlo1), qhi = _mm256_add_pd(qhi0, qhi1);
  pe = _mm256_fmadd_pd(qhi, thi, _mm256_mul_pd(qlo, tlo));
  pd = _mm256_fmadd_pd(qhi, dhi, _mm256_mul_pd(qlo, dlo));
  // 1-D patch: [J0, J1, Yhat0, Yhat0'] = sum_p c_p t^p.
  const double* c1 = &tb.c1[static_cast<std::size_t>(ix) * kN1 * kFun1];
  __m256d v0 = _mm256_setzero_pd(), v1 = _mm256_setzero_pd();
  for (int p = 0; p + 1 < kN1; p += 2) {
    v0 = _mm256_fmadd_pd(_mm256_loadu_pd(c1 + p * kFun1), _mm256_broadcast_sd(tp + 4 * p), v0);
    v1 = _mm256_fmadd_pd(_mm256_loadu_pd(c1 + (p + 1) * kFun1), _mm256_broadcast_sd(tp + 4 * (p + 1)), v1);
  }
  if (kN1 % 2)
    v0 = _mm256_fmadd_pd(_mm256_loadu_pd(c1 + (kN1 - 1) * kFun1), _mm256_broadcast_sd(tp + 4 * (kN1 - 1)), v0);
  bes = _mm256_add_pd(v0, v1);
}

}  // namespace

SEABEM_AVX2 void near_field_x4_avx2(const Tables& tb, double K, const double* Xp, const double* Yp,
                                    WaveValue* const* out) {
  const __m256d X = _mm256_loadu_pd(Xp), Y = _mm256_loadu_pd(Yp);
  const __m256d fx = _mm256_floor_pd(_mm256_mul_pd(X, splat(kInvWidth)));
  const __m256d fy = _mm256_floor_pd(_mm256_mul_pd(Y, splat(kInvWidth)));
  alignas(16) int ix[4], iy[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(ix), _mm256_cvttpd_epi32(fx));
  _mm_store_si128(reinterpret_cast<__m128i*>(iy), _mm256_cvttpd_epi32(fy));
  // Local coordinates in [-1, 1]: t = 2 X / width - (2 ix + 1).
  const __m256d t =
      _mm256_sub_pd(_mm256_mul_pd(X, splat(2.0 * kInvWidth)), _mm256_fmadd_pd(fx, splat(2.0), splat(1.0)));
  const __m256d s =
      _mm256_sub_pd(_mm256_mul_pd(Y, splat(2.0 * kInvWidth)), _mm256_fmadd_pd(fy, splat(2.0), splat(1.0)));

  // Powers across lanes, short dependency chains; stored for per-lane broadcasts.
  constexpr int kNt = kN1 > kNX2 ? kN1 : kNX2;
  constexpr int kNs = kNY2 > kExpTerms ? kNY2 : kExpTerms;
  alignas(32) double tp[kNt][4], sp[kNs][4];
  const auto power = [](double(*p)[4], int n, __m256d x) SEABEM_AVX2 {
    _mm256_store_pd(p[0], splat(1.0));
    _mm256_store_pd(p[1], x);
    for (int k = 2; k < n; ++k)
      _mm256_store_pd(p[k], _mm256_mul_pd(_mm256_load_pd(p[k / 2]), _mm256_load_pd(p[k - k / 2])));
  };
  power(tp, kNt, t);
  power(sp, kNs, s);
  __m256d tv[kNX2];
  for (int k = 0; k < kNX2; ++k) tv[k] = _mm256_load_pd(tp[k]);

  // Per-lane rows of t^a (a = 0..7) and of a t^(a-1), for the X sums of the 2-D patches.
  static_assert(kNX2 == 8, "the AVX2 kernel is written for degree 7 in X");
  __m256d ta0 = tv[0], ta1 = tv[1], ta2 = tv[2], ta3 = tv[3];
  __m256d tb0 = tv[4], tb1 = tv[5], tb2 = tv[6], tb3 = tv[7];
  __m256d da0 = _mm256_setzero_pd(), da1 = tv[0], da2 = _mm256_mul_pd(splat(2.0), tv[1]),
          da3 = _mm256_mul_pd(splat(3.0), tv[2]);
  __m256d db0 = _mm256_mul_pd(splat(4.0), tv[3]), db1 = _mm256_mul_pd(splat(5.0), tv[4]),
          db2 = _mm256_mul_pd(splat(6.0), tv[5]), db3 = _mm256_mul_pd(splat(7.0), tv[6]);
  transpose4(ta0, ta1, ta2, ta3);
  transpose4(tb0, tb1, tb2, tb3);
  transpose4(da0, da1, da2, da3);
  transpose4(db0, db1, db2, db3);
  __m256d pe[4], pd[4], bes[4];
  lane_sums(tb, ix[0], iy[0], &sp[0][0], &tp[0][0], ta0, tb0, da0, db0, pe[0], pd[0], bes[0]);
  lane_sums(tb, ix[1], iy[1], &sp[0][1], &tp[0][1], ta1, tb1, da1, db1, pe[1], pd[1], bes[1]);
  lane_sums(tb, ix[2], iy[2], &sp[0][2], &tp[0][2], ta2, tb2, da2, db2, pe[2], pd[2], bes[2]);
  lane_sums(tb, ix[3], iy[3], &sp[0][3], &tp[0][3], ta3, tb3, da3, db3, pe[3], pd[3], bes[3]);
  const __m256d e = hsum4(pe[0], pe[1], pe[2], pe[3]);
  const __m256d e_x = _mm256_mul_pd(hsum4(pd[0], pd[1], pd[2], pd[3]), splat(2.0 * kInvWidth));
  transpose4(bes[0], bes[1], bes[2], bes[3]);
  const __m256d j0 = bes[0], j1 = bes[1], yh = bes[2], yhp = bes[3];

  // exp(-Y) = exp_row[iy] * sum_k exp_poly[k] s^k.
  __m256d ex0 = _mm256_setzero_pd(), ex1 = _mm256_setzero_pd();
  for (int k = 0; k + 1 < kExpTerms; k += 2) {
    ex0 = _mm256_fmadd_pd(splat(tb.exp_poly[k]), _mm256_load_pd(sp[k]), ex0);
    ex1 = _mm256_fmadd_pd(splat(tb.exp_poly[k + 1]), _mm256_load_pd(sp[k + 1]), ex1);
  }
  const __m256d row = _mm256_set_pd(tb.exp_row[iy[3]], tb.exp_row[iy[2]], tb.exp_row[iy[1]], tb.exp_row[iy[0]]);
  const __m256d ey = _mm256_mul_pd(row, _mm256_add_pd(ex0, ex1));

  const __m256d rho = _mm256_sqrt_pd(_mm256_fmadd_pd(X, X, _mm256_mul_pd(Y, Y)));
  const __m256d ypr = _mm256_add_pd(Y, rho);
  const __m256d L = log4(tb, ypr);
  const __m256d inv = _mm256_div_pd(splat(1.0), _mm256_mul_pd(rho, ypr));
  const __m256d inv_rho = _mm256_mul_pd(ypr, inv);
  const __m256d pi = splat(std::numbers::pi), m2 = splat(-2.0);

  // F = -2 ey j0 L - pi ey yh - 2 rho e
  const __m256d F = _mm256_fmadd_pd(
      m2, _mm256_mul_pd(rho, e),
      _mm256_mul_pd(
          ey, _mm256_fmadd_pd(m2, _mm256_mul_pd(j0, L), _mm256_mul_pd(_mm256_sub_pd(_mm256_setzero_pd(), pi), yh))));
  // F_X = ey (2 j1 L - 2 j0 X inv - pi yhp) - 2 X inv_rho e - 2 rho e_x
  const __m256d inner = _mm256_fnmadd_pd(
      pi, yhp, _mm256_mul_pd(splat(2.0), _mm256_fmsub_pd(j1, L, _mm256_mul_pd(j0, _mm256_mul_pd(X, inv)))));
  const __m256d F_X = _mm256_fmadd_pd(m2, _mm256_fmadd_pd(_mm256_mul_pd(X, inv_rho), e, _mm256_mul_pd(rho, e_x)),
                                      _mm256_mul_pd(ey, inner));
  const __m256d F_Y = _mm256_fmadd_pd(m2, inv_rho, _mm256_sub_pd(_mm256_setzero_pd(), F));
  const __m256d I = _mm256_mul_pd(ey, j0);

  store4(K, F, F_X, F_Y, I, _mm256_mul_pd(ey, j1), out);
}

namespace {

/// sum_i c[i] x^(N-1-i) (coefficients from the highest power down) by Horner's rule.
template <int N>
SEABEM_AVX2 inline __m256d horner(__m256d x, const double (&c)[N]) {
  __m256d p = splat(c[0]);
#pragma GCC unroll 16
  for (int i = 1; i < N; ++i) p = _mm256_fmadd_pd(p, x, splat(c[i]));
  return p;
}

/// e^x for x in [-kFarYMax, 0]: x = k ln 2 + r, |r| <= ln2/2, e^r by Taylor to r^13 (< 5e-18
/// relative), 2^k by the exponent bits.
SEABEM_AVX2 inline __m256d exp4(__m256d x) {
  const __m256d k =
      _mm256_round_pd(_mm256_mul_pd(x, splat(1.4426950408889634)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256d r =
      _mm256_fnmadd_pd(k, splat(1.9082149292705877e-10), _mm256_fnmadd_pd(k, splat(0.6931471803691238), x));
  constexpr double inv_fact[14] = {1.0 / 6227020800.0,
                                   1.0 / 479001600.0,
                                   1.0 / 39916800.0,
                                   1.0 / 3628800.0,
                                   1.0 / 362880.0,
                                   1.0 / 40320.0,
                                   1.0 / 5040.0,
                                   1.0 / 720.0,
                                   1.0 / 120.0,
                                   1.0 / 24.0,
                                   1.0 / 6.0,
                                   0.5,
                                   1.0,
                                   1.0};  // 1/13! .. 1/0!
  const __m256d p = horner(r, inv_fact);
  // 2^k: (k + 1023) << 52, k integral in [-60, 1].
  const __m128i ki = _mm256_cvtpd_epi32(k);
  const __m256i e = _mm256_slli_epi64(_mm256_add_epi64(_mm256_cvtepi32_epi64(ki), _mm256_set1_epi64x(1023)), 52);
  return _mm256_mul_pd(p, _mm256_castsi256_pd(e));
}

/// sin x and cos x for x in [0, kFarXMax]: n = round(2x/pi), r = x - n pi/2 by a three-part
/// Cody-Waite split (exact products for n < 2^20; fdlibm's pio2_1, pio2_2, pio2_2t), Taylor
/// series on |r| <= pi/4 (to r^17 / r^18), quadrant by n mod 4.
SEABEM_AVX2 inline void sincos4(__m256d x, __m256d& sn, __m256d& cs) {
  const __m256d n =
      _mm256_round_pd(_mm256_mul_pd(x, splat(0.6366197723675814)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256d r = _mm256_fnmadd_pd(n, splat(1.57079632673412561417e+00), x);
  r = _mm256_fnmadd_pd(n, splat(6.07710050630396597660e-11), r);
  r = _mm256_fnmadd_pd(n, splat(2.02226624879595063154e-21), r);
  const __m256d r2 = _mm256_mul_pd(r, r);
  // Taylor coefficients from the highest power down, in r^2:
  // sin r / r = 1 - r^2/3! + ... + r^16/17!,  cos r = 1 - r^2/2! + ... - r^18/18!.
  constexpr double sin_c[9] = {1.0 / 355687428096000.0,
                               -1.0 / 1307674368000.0,
                               1.0 / 6227020800.0,
                               -1.0 / 39916800.0,
                               1.0 / 362880.0,
                               -1.0 / 5040.0,
                               1.0 / 120.0,
                               -1.0 / 6.0,
                               1.0};
  constexpr double cos_c[10] = {-1.0 / 6402373705728000.0,
                                1.0 / 20922789888000.0,
                                -1.0 / 87178291200.0,
                                1.0 / 479001600.0,
                                -1.0 / 3628800.0,
                                1.0 / 40320.0,
                                -1.0 / 720.0,
                                1.0 / 24.0,
                                -0.5,
                                1.0};
  const __m256d s0 = _mm256_mul_pd(horner(r2, sin_c), r);
  const __m256d c0 = horner(r2, cos_c);
  // q = n mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s).
  const __m256d q = _mm256_sub_pd(n, _mm256_mul_pd(splat(4.0), _mm256_floor_pd(_mm256_mul_pd(n, splat(0.25)))));
  const __m256d odd =
      _mm256_cmp_pd(_mm256_sub_pd(q, _mm256_mul_pd(splat(2.0), _mm256_floor_pd(_mm256_mul_pd(q, splat(0.5))))),
                    splat(0.5), _CMP_GT_OQ);
  const __m256d sin_neg = _mm256_cmp_pd(q, splat(1.5), _CMP_GT_OQ);                // q = 2, 3
  const __m256d cos_neg = _mm256_and_pd(_mm256_cmp_pd(q, splat(0.5), _CMP_GT_OQ),  // q = 1, 2
                                        _mm256_cmp_pd(q, splat(2.5), _CMP_LT_OQ));
  const __m256d sign = splat(-0.0);
  sn = _mm256_xor_pd(_mm256_blendv_pd(s0, c0, odd), _mm256_and_pd(sin_neg, sign));
  cs = _mm256_xor_pd(_mm256_blendv_pd(c0, s0, odd), _mm256_and_pd(cos_neg, sign));
}

}  // namespace

SEABEM_AVX2 void far_field_x4_avx2(double K, const double* Xp, const double* Yp, WaveValue* const* out) {
  const __m256d X = _mm256_loadu_pd(Xp), Y = _mm256_loadu_pd(Yp);
  const __m256d rho = _mm256_sqrt_pd(_mm256_fmadd_pd(X, X, _mm256_mul_pd(Y, Y)));
  const __m256d inv = _mm256_div_pd(splat(1.0), rho);
  const __m256d sn = _mm256_mul_pd(X, inv);
  const __m256d w = _mm256_mul_pd(inv, inv);
  // Legendre series -2 sum T_n to its smallest term, as far_field(): lanes stop independently.
  __m256d T = inv, Tm1 = _mm256_setzero_pd(), D = w, Dm1 = _mm256_setzero_pd(), f = inv;
  __m256d sum = _mm256_setzero_pd(), dsum = _mm256_setzero_pd();
  __m256d active = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  for (int n = 0; n < 1000; ++n) {
    sum = _mm256_add_pd(sum, _mm256_and_pd(active, T));
    dsum = _mm256_add_pd(dsum, _mm256_and_pd(active, D));
    const __m256d n1 = splat(n + 1.0);
    active = _mm256_and_pd(active, _mm256_cmp_pd(n1, rho, _CMP_LT_OQ));  // stop once n + 1 >= rho
    f = _mm256_mul_pd(f, _mm256_mul_pd(n1, inv));
    active = _mm256_and_pd(active, _mm256_cmp_pd(f, splat(2e-12), _CMP_GE_OQ));
    if (_mm256_movemask_pd(active) == 0) break;
    const double m = n + 1.0;
    const __m256d Tn1 = _mm256_mul_pd(w, _mm256_fmsub_pd(_mm256_mul_pd(splat(2.0 * n + 1.0), Y), T,
                                                         _mm256_mul_pd(splat(static_cast<double>(n) * n), Tm1)));
    const __m256d Dn1 = _mm256_mul_pd(
        w, _mm256_fmsub_pd(_mm256_mul_pd(splat(2.0 * m + 1.0), Y), D, _mm256_mul_pd(splat(m * m - 1.0), Dm1)));
    Tm1 = T;
    T = Tn1;
    Dm1 = D;
    D = Dn1;
  }
  // Hankel expansions of J0, J1, Y0, Y1 (as bessel_hankel()), terms until both P terms < 1e-15.
  const __m256d u = _mm256_div_pd(splat(1.0), X);
  __m256d p0 = splat(1.0), q0 = _mm256_setzero_pd(), p1 = splat(1.0), q1 = _mm256_setzero_pd(), uk = splat(1.0);
  __m256d live = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFFLL));
  for (int k = 1; k + 1 < kHankelTerms; k += 2) {
    uk = _mm256_mul_pd(uk, u);
    const __m256d tq0 = _mm256_mul_pd(splat(kHankel0[k]), uk), tq1 = _mm256_mul_pd(splat(kHankel1[k]), uk);
    uk = _mm256_mul_pd(uk, u);
    const __m256d tp0 = _mm256_mul_pd(splat(kHankel0[k + 1]), uk), tp1 = _mm256_mul_pd(splat(kHankel1[k + 1]), uk);
    q0 = _mm256_add_pd(q0, _mm256_and_pd(live, tq0));
    q1 = _mm256_add_pd(q1, _mm256_and_pd(live, tq1));
    p0 = _mm256_add_pd(p0, _mm256_and_pd(live, tp0));
    p1 = _mm256_add_pd(p1, _mm256_and_pd(live, tp1));
    const __m256d size = _mm256_add_pd(_mm256_and_pd(tp1, abs_mask), _mm256_and_pd(tp0, abs_mask));
    live = _mm256_and_pd(live, _mm256_cmp_pd(size, splat(1e-15), _CMP_GE_OQ));
    if (_mm256_movemask_pd(live) == 0) break;
  }
  const __m256d amp = _mm256_sqrt_pd(_mm256_mul_pd(splat(2.0 / std::numbers::pi), u));
  __m256d s, c;
  sincos4(X, s, c);
  const __m256d rt = splat(std::numbers::sqrt2 / 2);
  const __m256d c0 = _mm256_mul_pd(rt, _mm256_add_pd(c, s)), s0 = _mm256_mul_pd(rt, _mm256_sub_pd(s, c));
  const __m256d cc1 = s0, ss1 = _mm256_sub_pd(_mm256_setzero_pd(), c0);
  const __m256d j0 = _mm256_mul_pd(amp, _mm256_fmsub_pd(p0, c0, _mm256_mul_pd(q0, s0)));
  const __m256d y0 = _mm256_mul_pd(amp, _mm256_fmadd_pd(p0, s0, _mm256_mul_pd(q0, c0)));
  const __m256d j1 = _mm256_mul_pd(amp, _mm256_fmsub_pd(p1, cc1, _mm256_mul_pd(q1, ss1)));
  const __m256d y1 = _mm256_mul_pd(amp, _mm256_fmadd_pd(p1, ss1, _mm256_mul_pd(q1, cc1)));
  const __m256d ey = exp4(_mm256_sub_pd(_mm256_setzero_pd(), Y));
  const __m256d two_pi_ey = _mm256_mul_pd(splat(2.0 * std::numbers::pi), ey);
  const __m256d F = _mm256_fnmadd_pd(two_pi_ey, y0, _mm256_mul_pd(splat(-2.0), sum));
  const __m256d F_X = _mm256_fmadd_pd(two_pi_ey, y1, _mm256_mul_pd(_mm256_mul_pd(splat(2.0), sn), dsum));
  const __m256d F_Y = _mm256_fnmadd_pd(splat(2.0), inv, _mm256_sub_pd(_mm256_setzero_pd(), F));
  const __m256d I = _mm256_mul_pd(ey, j0);
  store4(K, F, F_X, F_Y, I, _mm256_mul_pd(ey, j1), out);
}

#else  // no AVX2 kernel on this architecture / compiler

void near_field_x4_avx2(const Tables&, double, const double*, const double*, WaveValue* const*) {
  throw Error("deep-water wave term: the AVX2 kernel is not built for this architecture");
}

void far_field_x4_avx2(double, const double*, const double*, WaveValue* const*) {
  throw Error("deep-water wave term: the AVX2 kernel is not built for this architecture");
}

#endif

}  // namespace seabem::green::deep_detail
