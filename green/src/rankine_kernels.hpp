// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to green/: the four-point kernel of the Rankine quadrature tiers (rankine_avx2.cpp)
// and the tier selection shared with rankine.cpp.
#include "seabem/green/rankine.hpp"

namespace seabem::green::detail {

/// For the four field points (call only when detail::cpu_has_avx2_fma(), cpu_features.hpp) (x[l], y[l], z[l]): value[l]
/// = sum_k w_k / |x_l - xi_k| and the gradient (gx, gy, gz)[l] with respect to x_l, over the n points of rule q.
void rule_sum_x4_avx2(const PanelQuadPoint* q, int n, const double* x, const double* y, const double* z, double* value,
                      double* gx, double* gy, double* gz);

}  // namespace seabem::green::detail
