// SPDX-License-Identifier: GPL-3.0-or-later
// Convergence: faceting errors of hydrostatics and of the split Wigley hull fall as h^2.
#include <array>
#include <cstdlib>
#include <set>

#include "mesh_geometry_support.hpp"

namespace seabem {
namespace {

using namespace geometry_test;
using std::numbers::pi;

// Faceting error of an inscribed polyhedron falls as h^2: observed order from resolutions 8 -> 16 -> 32
// must lie in [1.8, 2.2] for V and Aw of the hemisphere and the cylinder (T = 1).
TEST(HydrostaticsConvergence, FacetingErrorFallsAsHSquared) {
  SEABEM_REQUIRE_SHARED_FILE(kAnalytic);
  for (const bool hemi : {true, false}) {
    const AnalyticRow a = hemi ? analytic_row("hemisphere", "R=1") : analytic_row("vertical_cylinder", "R=1.0,T=1.0");
    std::vector<Errors> e;
    for (int res : {8, 16, 32})
      e.push_back(errors_of(generate_hull(hemi ? spec(HullKind::Hemisphere, res) : cylinder_spec(1, 1, res)), a));
    for (std::size_t k = 0; k + 1 < e.size(); ++k) {
      const double order_v = std::log2(e[k].v / e[k + 1].v), order_aw = std::log2(e[k].aw / e[k + 1].aw);
      EXPECT_NEAR(order_v, 2.0, 0.2) << (hemi ? "hemisphere" : "cylinder") << " V, level " << k;
      EXPECT_NEAR(order_aw, 2.0, 0.2) << (hemi ? "hemisphere" : "cylinder") << " Aw, level " << k;
    }
    EXPECT_LT(e.back().v, 2e-3);
  }
}

// Closed Wigley hull split at z = 0: volume -> 4 L B T / 9 and wetted area -> the quadrature value,
// errors falling as h^2 (observed order in [1.6, 2.4]) and below 0.5 % at resolution 16.
TEST(WaterlineSplitConvergence, ClosedWigleyConvergesToAnalyticVolumeAndArea) {
  const double l = 3.0, b = 0.3, t = 0.1875;
  const double v_exact = 4 * l * b * t / 9, s_exact = wigley_wetted_area(l, b, t);
  std::vector<double> ev, es;
  for (int res : {4, 8, 16}) {
    const SplitResult r = split_at_waterline(generate_hull(wigley_spec(res, true)));
    EXPECT_GT(r.panels_split, 0);
    const Hydrostatics h = compute_hydrostatics(r.mesh, {});
    ev.push_back(std::abs(h.volume / v_exact - 1));
    es.push_back(std::abs(h.wetted_area / s_exact - 1));
    EXPECT_NEAR(h.waterplane_area, 2 * l * b / 3, 2e-2 * l * b) << res;
  }
  for (std::size_t k = 0; k + 1 < ev.size(); ++k) {
    EXPECT_NEAR(std::log2(ev[k] / ev[k + 1]), 2.0, 0.4) << "volume, level " << k;
    EXPECT_NEAR(std::log2(es[k] / es[k + 1]), 2.0, 0.4) << "area, level " << k;
  }
  EXPECT_LT(ev.back(), 5e-3);
  EXPECT_LT(es.back(), 5e-3);
}

}  // namespace
}  // namespace seabem
