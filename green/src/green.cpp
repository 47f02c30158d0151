// SPDX-License-Identifier: GPL-3.0-or-later
// make_green_function: the composite (composite.cpp) with the wave term for the settings' depth.
#include <cmath>

#include "seabem/error.hpp"
#include "seabem/green/green.hpp"

namespace seabem::green {

std::unique_ptr<GreenFunction> make_green_function(const GreenSettings& s) {
  if (s.kind != Kind::Wave) return make_composite_green_function(s, nullptr);
  SEABEM_REQUIRE(s.omega > 0 && std::isfinite(s.omega), "wave Green function needs 0 < omega < inf");
  SEABEM_REQUIRE(s.g > 0, "gravity must be positive");
  SEABEM_REQUIRE(s.depth > 0, "depth must be positive (inf = deep water)");
  const double K = s.omega * s.omega / s.g;  // deep-water wave number (docs/conventions.md)
  // Beyond K h = 100 the finite-depth function differs from the deep one by less than 2/(K h)^3
  // = 2e-6 relative (measured, docs/green_finite_depth.md) while its per-frequency tables cost
  // more than 0.1 s to build: use the deep-water term there.
  constexpr double kDeepSwitch = 100.0;
  const bool deep = std::isinf(s.depth) || K * s.depth > kDeepSwitch;
  std::shared_ptr<const WaveTerm> wave = deep ? make_deep_wave_term(K, s.simd ? DeepKernel::Auto : DeepKernel::Scalar)
                                              : make_finite_depth_wave_term(K, s.depth);
  return make_composite_green_function(s, std::move(wave));
}

}  // namespace seabem::green
