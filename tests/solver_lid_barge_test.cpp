// SPDX-License-Identifier: GPL-3.0-or-later
// Irregular frequencies of a box barge, with and without the interior lid.
// A box L x B x T has its first irregular frequency where the interior Dirichlet problem has the
// eigenmode cos(pi x/L) cos(pi y/B) sinh k(z+T) (John 1950; Ohmatsu 1975): k = pi sqrt(1/L^2 + 1/B^2),
// K = omega^2/g = k coth(k T). That mode is symmetric in x and y, so the heave problem shows it.
// Without the lid the heave damping and excitation jump there; with the lid they stay smooth (no
// spikes at the irregular frequencies of a box barge).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "seabem/mesh/geometry.hpp"
#include "seabem/solver/solver.hpp"

using namespace seabem;
using namespace seabem::solver;

namespace {

/// Largest relative departure of the middle of every 3 consecutive values from the geometric mean
/// of its neighbours (a smooth curve sampled finely gives a small number; a spike a large one).
double roughness(const std::vector<double>& v) {
  double worst = 0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i)
    worst = std::max(worst, std::abs(v[i] / std::sqrt(v[i - 1] * v[i + 1]) - 1.0));
  return worst;
}

}  // namespace

TEST(SolverLid, BoxBargeFirstIrregularFrequencyRemovedByLid) {
  const double L = 4, B = 2, T = 1, g = 9.81;
  HullSpec spec;
  spec.kind = HullKind::Box;
  spec.length = L;
  spec.breadth = B;
  spec.draft = T;
  spec.resolution = 4;  // 0.25 m panels: 12 panels per wavelength at omega = 4.3 rad/s
  const Mesh hull = generate_hull(spec);
  const double k = std::numbers::pi * std::sqrt(1 / (L * L) + 1 / (B * B));
  const double omega_irr = std::sqrt(g * k / std::tanh(k * T));  // 4.28 rad/s
  std::vector<double> omegas;
  for (int i = -4; i <= 4; ++i) omegas.push_back(omega_irr * (1 + 0.02 * i));
  auto heave = [&](bool lid, std::vector<double>& b33, std::vector<double>& x3) {
    SolverSettings s;
    s.g = g;
    s.headings = {std::numbers::pi};
    s.lid = lid;
    s.haskind = false;
    s.kochin = false;
    const Solver solver({RigidBody{"barge", hull, Vec3::Zero()}}, s);
    for (double w : omegas) {
      const FrequencyResult r = solver.solve(w);
      ASSERT_TRUE(r.ok) << r.error;
      b33.push_back(r.damping(2, 2));
      x3.push_back(std::abs(r.excitation(0, 2)));
    }
  };
  std::vector<double> b_nolid, x_nolid, b_lid, x_lid;
  heave(false, b_nolid, x_nolid);
  heave(true, b_lid, x_lid);
  const double rough_nolid = std::max(roughness(b_nolid), roughness(x_nolid));
  const double rough_lid = std::max(roughness(b_lid), roughness(x_lid));
  std::printf("box barge, omega_irr = %.3f rad/s: roughness of B33 and |X3| without lid %.3f, with lid %.4f\n",
              omega_irr, rough_nolid, rough_lid);
  EXPECT_GT(rough_nolid, 0.10);  // the spike is there without the lid
  EXPECT_LT(rough_lid, 0.02);    // smooth with it (a 2 % frequency step on a smooth curve)
}
