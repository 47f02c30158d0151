// SPDX-License-Identifier: GPL-3.0-or-later
// AVX2 + FMA kernel of the Rankine quadrature tiers (rankine.hpp): the sums of w / |x - xi| and
// of their gradients over a panel rule for four field points at once. 1/sqrt(r^2) from the
// single-precision reciprocal square root (12 bits) refined by two Newton steps in double
// (relative error ~1e-13, far below the rules' 1e-6). Only these functions carry the target
// attribute; detail::cpu_has_avx2_fma() (cpu_features.hpp) checks the CPU at run time.
#include "rankine_kernels.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>

namespace seabem::green::detail {

__attribute__((target("avx2,fma"))) void rule_sum_x4_avx2(const PanelQuadPoint* q, int n, const double* x,
                                                          const double* y, const double* z, double* value, double* gx,
                                                          double* gy, double* gz) {
  const __m256d X = _mm256_loadu_pd(x), Y = _mm256_loadu_pd(y), Z = _mm256_loadu_pd(z);
  __m256d v = _mm256_setzero_pd(), ax = _mm256_setzero_pd(), ay = _mm256_setzero_pd(), az = _mm256_setzero_pd();
  const __m256d half = _mm256_set1_pd(0.5), three_halves = _mm256_set1_pd(1.5);
  for (int k = 0; k < n; ++k) {
    const PanelQuadPoint& p = q[k];
    const __m256d dx = _mm256_sub_pd(X, _mm256_set1_pd(p.xi.x()));
    const __m256d dy = _mm256_sub_pd(Y, _mm256_set1_pd(p.xi.y()));
    const __m256d dz = _mm256_sub_pd(Z, _mm256_set1_pd(p.xi.z()));
    const __m256d r2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
    __m256d ir = _mm256_cvtps_pd(_mm_rsqrt_ps(_mm256_cvtpd_ps(r2)));
    const __m256d hr2 = _mm256_mul_pd(half, r2);
    for (int it = 0; it < 2; ++it)  // ir <- ir (3/2 - r^2 ir^2 / 2)
      ir = _mm256_mul_pd(ir, _mm256_fnmadd_pd(hr2, _mm256_mul_pd(ir, ir), three_halves));
    const __m256d wi = _mm256_mul_pd(_mm256_set1_pd(p.w), ir);
    const __m256d wi3 = _mm256_mul_pd(wi, _mm256_mul_pd(ir, ir));
    v = _mm256_add_pd(v, wi);
    ax = _mm256_fnmadd_pd(wi3, dx, ax);
    ay = _mm256_fnmadd_pd(wi3, dy, ay);
    az = _mm256_fnmadd_pd(wi3, dz, az);
  }
  _mm256_storeu_pd(value, v);
  _mm256_storeu_pd(gx, ax);
  _mm256_storeu_pd(gy, ay);
  _mm256_storeu_pd(gz, az);
}

}  // namespace seabem::green::detail

#else

namespace seabem::green::detail {
void rule_sum_x4_avx2(const PanelQuadPoint*, int, const double*, const double*, const double*, double*, double*,
                      double*, double*) {}
}  // namespace seabem::green::detail

#endif
