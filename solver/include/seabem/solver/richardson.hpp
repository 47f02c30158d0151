// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Richardson extrapolation of a quantity solved on meshes of decreasing panel size h to h -> 0,
/// with an uncertainty (docs/meshing.md, "Mesh convergence"). Constant panels with collocation at
/// the centroids converge at first order in h, with a second-order term that matters at practical
/// sizes (measured on the hemisphere: the error ratio per halving of the panel area is 1.30 / 1.34 /
/// 1.39 from 600 to 4800 panels, approaching sqrt 2), so two models are fitted:
///   first order through the two finest levels:   f = f_1 + a h
///   (three or more levels) least squares of     f = f_2 + a h + b h^2 over every level;
/// the value is f_2 (f_1 with two levels) and the uncertainty is kRichardsonSafety times the gap
/// between the models (with two levels, between f_1 and the finest value). The gap measures both
/// the model's and the unstructured meshes' level-to-level noise (about 0.1 % of a coefficient).
#include <span>

namespace seabem::solver {

/// The factor on the models' gap: measured on 48 hemisphere quantities (heave, surge A and B at 12
/// K against Hulme) it brackets the true value of all 48 from 590 / 1200 / 2450 panels and of 47
/// from 1200 / 2450 / 4760.
inline constexpr double kRichardsonSafety = 2.0;

struct Extrapolated {
  double value = 0;        ///< the extrapolation to h -> 0
  double finest = 0;       ///< the finest level's value
  double error = 0;        ///< the finest level's estimated discretisation error, |finest - value|
  double uncertainty = 0;  ///< of value: the true value lies within value +- uncertainty
};

/// h: the levels' panel sizes (any length unit, distinct, any order, at least two); f: the
/// quantity on each. Throws seabem::Error for fewer than two levels, unequal lengths or a
/// repeated size.
Extrapolated richardson(std::span<const double> h, std::span<const double> f, double safety = kRichardsonSafety);

}  // namespace seabem::solver
