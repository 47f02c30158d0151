// SPDX-License-Identifier: GPL-3.0-or-later
// Motion RAOs of a full run on the shared folder's meshes/usvcat_n960.gdf (deep water, rho 1025, g 9.81,
// CoG (0, 0, 0.45), kxx 1.68, kyy = kzz = 2.9775, mass = 1025 x 15.567 m^3 exactly as the peers
// used, the shared folder's reference/capytaine/usvcat_n960_mass_hydrostatics.json) against Capytaine
// (primary), NEMOH and HAMS (the shared folder's reference/*/..._rao.csv).
//
// "Away from resonance" (where the RAO is set by the damping, which the codes compute differently
// within their own 1-6 % spread): a (dof, heading, omega) is compared when the peer's |RAO(omega)|
// < 0.7 x its maximum over the peer's frequencies 0.2..3.0 rad/s, and omega is not within 10 % of
// our natural frequency of that dof (summary.json). Error = |ours - peer| / (peer's maximum over
// frequency); tolerance 3 % for Capytaine and NEMOH; HAMS 7 % (its coefficients differ from
// Capytaine by up to 6.5 %, the shared folder's README.md).
#include <gtest/gtest.h>

#include <numbers>

#include "run_test_support.hpp"

namespace seabem::test {
namespace {

struct PeerRao {
  std::map<std::tuple<std::string, int, double>, double> abs;  // (dof, heading deg, omega) -> |RAO|
  double max_over_omega(const std::string& dof, int heading) const {
    double m = 0;
    for (const auto& [key, v] : abs)
      if (std::get<0>(key) == dof && std::get<1>(key) == heading) m = std::max(m, v);
    return m;
  }
};

const char* kDof[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

PeerRao read_capytaine(const std::filesystem::path& p) {
  const Table t = read_csv(p);
  PeerRao r;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.text(i, "water_depth") == "inf" && t.text(i, "lid") == "False")
      r.abs[{t.text(i, "dof"), static_cast<int>(std::lround(t.number(i, "ship_heading_deg"))),
             std::round(t.number(i, "omega") * 1e6) / 1e6}] = t.number(i, "abs");
  return r;
}
PeerRao read_peer(const std::filesystem::path& p) {  // omega, heading, dof (1..6), re, im
  const Table t = read_csv(p);
  PeerRao r;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    r.abs[{kDof[std::lround(t.number(i, "dof")) - 1], static_cast<int>(std::lround(t.number(i, "heading"))),
           std::round(t.number(i, "omega") * 1e6) / 1e6}] = std::hypot(t.number(i, "re"), t.number(i, "im"));
  return r;
}

TEST(RunCrosscode, UsvcatRaosAwayFromResonanceWithin3PercentOfPeers) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_rao.csv");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_mass_hydrostatics.json");
  SEABEM_REQUIRE_SHARED_FILE("reference/nemoh/nemoh_usv_n960_inf_rao.csv");
  SEABEM_REQUIRE_SHARED_FILE("reference/hams/hams_usv_n960_inf_rao.csv");
  const auto peer_mass = read_json(shared_dir() / "reference/capytaine/usvcat_n960_mass_hydrostatics.json");
  const auto dir = fresh_dir("usvcat");
  const std::vector<double> omegas = {0.4, 0.8, 1.2, 1.6, 2.0, 2.4};
  auto cfg = make_config(dir, shared_dir() / "meshes/usvcat_n960.gdf", Eigen::Vector3d(0, 0, 0.45),
                         Eigen::Vector3d(1.68, 2.9775, 2.9775), omegas, {180.0, 90.0});
  cfg.bodies[0].mass = peer_mass.at("mass_kg").get<double>();
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);

  const Table ours = read_csv(cfg.output_dir / "rao.csv");
  const auto summary = read_json(cfg.output_dir / "summary.json").at("dofs");
  const std::vector<std::pair<std::string, PeerRao>> peers = {
      {"capytaine", read_capytaine(shared_dir() / "reference/capytaine/usvcat_n960_rao.csv")},
      {"nemoh", read_peer(shared_dir() / "reference/nemoh/nemoh_usv_n960_inf_rao.csv")},
      {"hams", read_peer(shared_dir() / "reference/hams/hams_usv_n960_inf_rao.csv")}};
  const std::vector<std::pair<int, std::vector<std::string>>> cases = {{180, {"Surge", "Heave", "Pitch"}},
                                                                       {90, {"Sway", "Heave", "Roll"}}};
  int compared = 0;
  for (const auto& [peer_name, peer] : peers) {
    const double tol = peer_name == "hams" ? 0.07 : 0.03;
    double worst = 0, worst_local = 0;
    int n = 0;
    for (const auto& [heading, dofs] : cases)
      for (const auto& dof : dofs) {
        const int i = static_cast<int>(std::find(kDof, kDof + 6, dof) - kDof);
        const auto wn_json = summary.at(static_cast<std::size_t>(i)).at("natural_frequency");
        const double wn = wn_json.is_null() ? -1.0 : wn_json.get<double>();
        const double peak = peer.max_over_omega(dof, heading);
        ASSERT_GT(peak, 0) << peer_name << " " << dof << " " << heading;
        for (const auto& [w, r] : rows_of(ours, heading, dof)) {
          const auto it = peer.abs.find({dof, heading, std::round(w * 1e6) / 1e6});
          ASSERT_NE(it, peer.abs.end()) << peer_name << " has no omega " << w;
          if (it->second >= 0.7 * peak || (wn > 0 && std::abs(w - wn) < 0.1 * wn)) continue;
          const double err = std::abs(ours.number(r, "amplitude") - it->second) / peak;
          worst = std::max(worst, err);
          if (it->second > 0.05 * peak)
            worst_local = std::max(worst_local, std::abs(ours.number(r, "amplitude") / it->second - 1));
          ++compared;
          ++n;
          EXPECT_LT(err, tol) << peer_name << " " << dof << " heading " << heading << " omega " << w << ": ours "
                              << ours.number(r, "amplitude") << " peer " << it->second << " (peak " << peak << ")";
        }
      }
    std::cout << peer_name << ": largest |RAO - RAO_peer| / max_omega |RAO_peer| away from resonance = " << worst
              << " over " << n
              << " points; largest local relative error where |RAO_peer| > 5 % of its maximum = " << worst_local
              << "\n";
  }
  EXPECT_GE(compared, 3 * 12);
  if (!HasFailure()) std::filesystem::remove_all(dir);  // keep the outputs of a failed test for inspection
}

}  // namespace
}  // namespace seabem::test
