// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Special functions: the one home of the exponential integral.
#include <complex>

namespace seabem {

/// The exponential integral E1(z) = int_z^inf exp(-t) / t dt, principal branch (cut along the
/// negative real axis; on the cut the value of Im z -> 0+, E1(-x + i0) = -Ei(x) - i pi). Power series
/// for |z| <= 20 (Abramowitz & Stegun 5.1.11) in long double, a continued fraction (A&S 5.1.22, by the
/// modified Lentz method) beyond; relative error below 1e-13 where |E1| is not tiny. z = 0: infinity.
std::complex<double> exponential_integral_e1(std::complex<double> z);

}  // namespace seabem
