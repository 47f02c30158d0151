// SPDX-License-Identifier: GPL-3.0-or-later
// seabem against the other peers on the same mesh (../shared/reference/nemoh, hams): the USV
// catamaran usvcat_n960, deep water, moments about the CoG (0, 0, 0.45), rho 1025, g 9.81.
// The peers disagree with Capytaine (our primary reference, tested to 2 % in solver_wave_test) by
// 0.4-2.3 % (NEMOH) and 1.9-6.5 % (HAMS) on the diagonal added mass and damping, relative to each
// coefficient's maximum (shared/README.md). Tolerances: NEMOH 3 %, HAMS 7 % of the coefficient's
// maximum over frequency, i.e. "within the peers' own spread of the primary reference".
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "seabem/mesh/io.hpp"
#include "seabem/solver/solver.hpp"
#include "test_support.hpp"

using namespace seabem;
using namespace seabem::solver;

namespace {

struct PeerCoefficients {
  std::map<double, Eigen::Matrix<double, 6, 6>> A, B;                             // by omega
  std::map<std::pair<double, int>, Eigen::Matrix<std::complex<double>, 6, 1>> X;  // (omega, heading deg)
};

PeerCoefficients read_peer(const std::string& dir, const std::string& code) {
  PeerCoefficients p;
  const auto rad = test::read_csv(test::shared_dir() / "reference" / dir / (code + "_usv_n960_inf_radiation.csv"));
  for (std::size_t r = 0; r < rad.rows.size(); ++r) {
    const double w = std::round(rad.number(r, "omega") * 1e6) / 1e6;
    const int i = static_cast<int>(rad.number(r, "i")) - 1, j = static_cast<int>(rad.number(r, "j")) - 1;
    p.A[w](i, j) = rad.number(r, "A");
    p.B[w](i, j) = rad.number(r, "B");
  }
  const auto exc = test::read_csv(test::shared_dir() / "reference" / dir / (code + "_usv_n960_inf_excitation.csv"));
  for (std::size_t r = 0; r < exc.rows.size(); ++r) {
    const double w = std::round(exc.number(r, "omega") * 1e6) / 1e6;
    const int h = static_cast<int>(std::lround(exc.number(r, "heading")));
    const int d = static_cast<int>(exc.number(r, "dof")) - 1;
    p.X[{w, h}](d) = {exc.number(r, "re"), exc.number(r, "im")};
  }
  return p;
}

void compare(const std::string& dir, const std::string& code, double tolerance) {
  const PeerCoefficients peer = read_peer(dir, code);
  const Mesh mesh = read_mesh(test::shared_dir() / "meshes" / "usvcat_n960.gdf");
  SolverSettings s;
  s.rho = 1025;
  s.g = 9.81;
  const std::vector<int> headings_deg = {180, 90};
  for (int h : headings_deg) s.headings.push_back(h * std::numbers::pi / 180);
  const Solver solver({RigidBody{"usv", mesh, Vec3(0, 0, 0.45)}}, s);
  // Scales: each coefficient's maximum over the peer's frequencies.
  Eigen::Matrix<double, 6, 1> amax = Eigen::Matrix<double, 6, 1>::Zero(), bmax = amax;
  for (const auto& [w, a] : peer.A) amax = amax.cwiseMax(a.diagonal().cwiseAbs());
  for (const auto& [w, b] : peer.B) bmax = bmax.cwiseMax(b.diagonal().cwiseAbs());
  std::map<int, Eigen::Matrix<double, 6, 1>> xmax;
  for (const auto& [key, x] : peer.X) {
    auto& m = xmax.try_emplace(key.second, Eigen::Matrix<double, 6, 1>::Zero()).first->second;
    m = m.cwiseMax(x.cwiseAbs());
  }
  double worst_a = 0, worst_b = 0, worst_x = 0;
  for (double w : {0.4, 0.8, 1.2, 1.6, 2.0, 2.4}) {
    const FrequencyResult r = solver.solve(w);
    ASSERT_TRUE(r.ok) << r.error;
    const auto& pa = peer.A.at(w);
    const auto& pb = peer.B.at(w);
    for (int i = 0; i < 6; ++i) {
      if (i == 5) continue;  // yaw: see below
      const double ea = std::abs(r.added_mass(i, i) - pa(i, i)) / amax(i);
      const double eb = std::abs(r.damping(i, i) - pb(i, i)) / bmax(i);
      worst_a = std::max(worst_a, ea);
      worst_b = std::max(worst_b, eb);
      EXPECT_LT(ea, tolerance) << code << " A" << i + 1 << i + 1 << " at omega " << w << ": " << r.added_mass(i, i)
                               << " vs " << pa(i, i);
      EXPECT_LT(eb, tolerance) << code << " B" << i + 1 << i + 1 << " at omega " << w << ": " << r.damping(i, i)
                               << " vs " << pb(i, i);
    }
    for (std::size_t h = 0; h < headings_deg.size(); ++h) {
      const auto& px = peer.X.at({w, headings_deg[h]});
      for (int d : {0, 1, 2, 3, 4}) {
        const double scale = xmax.at(headings_deg[h])(d);
        if (scale <= 0.05 * xmax.at(headings_deg[h]).head<3>().maxCoeff() && d < 3) continue;  // forbidden by symmetry
        if (d >= 3 && scale <= 0.05 * xmax.at(headings_deg[h]).tail<3>().maxCoeff()) continue;
        const double ex = std::abs(std::abs(r.excitation(static_cast<Eigen::Index>(h), d)) - std::abs(px(d))) / scale;
        worst_x = std::max(worst_x, ex);
        EXPECT_LT(ex, tolerance) << code << " |X" << d + 1 << "| heading " << headings_deg[h] << " omega " << w;
      }
    }
  }
  std::printf("%s vs seabem, usvcat_n960 deep: worst diagonal A %.2f %%, B %.2f %%, |X| %.2f %% (of each maximum)\n",
              code.c_str(), 100 * worst_a, 100 * worst_b, 100 * worst_x);
}

}  // namespace

// NEMOH v2 (0.4-2.3 % from Capytaine): within 3 %. Yaw is left out: its added mass and damping are
// tiny for the catamaran and the peers' values scatter most there.
TEST(SolverPeers, NemohCatamaranDeepWithin3Percent) {
  SEABEM_REQUIRE_SHARED_FILE("reference/nemoh/nemoh_usv_n960_inf_radiation.csv");
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  compare("nemoh", "nemoh", 0.03);
}

// HAMS (its own Green function, 1.9-6.5 % from Capytaine): within 7 %.
TEST(SolverPeers, HamsCatamaranDeepWithin7Percent) {
  SEABEM_REQUIRE_SHARED_FILE("reference/hams/hams_usv_n960_inf_radiation.csv");
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  compare("hams", "hams", 0.07);
}
