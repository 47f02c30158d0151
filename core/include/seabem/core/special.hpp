// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Special functions: the one home of the exponential integral.
#include <complex>

namespace seabem {

/// The exponential integral E1(z) = int_z^inf exp(-t) / t dt, principal branch (cut along the
/// negative real axis; on the cut the value of Im z -> 0+, E1(-x + i0) = -Ei(x) - i pi). Power series
/// (Abramowitz & Stegun 5.1.11) for |z| <= 2, and for Re z <= 0 with |z| <= 8 or |Im z| < 4,
/// a continued fraction (A&S 5.1.22, by the modified Lentz method) elsewhere; relative error below
/// 1e-12 where |E1| is not tiny. z = 0: infinity.
std::complex<double> exponential_integral_e1(std::complex<double> z);

}  // namespace seabem
