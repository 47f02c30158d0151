// SPDX-License-Identifier: GPL-3.0-or-later
// Forward speed against experiment: Wigley III (Journee 1992, Delft report 909) at Fn 0.3 in head
// seas, heave z_a/zeta_a at lambda/L = 1.25, 1.384, 1.5, 2.0 (Table 8-III, transcribed in
// the shared folder's reference/analytic/wigley_journee1992_spot_values.csv). The STF corrections
// (docs/motions.md) must bring the resonance peak that the encounter-frequency approximation alone
// misses: |STF - measured| < 15 % of the measured value (linear potential theory against a model
// test near heave-pitch resonance), and closer to it than FSCO NONE where the peak is (1.25, 1.384).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include <numbers>

#include "run_test_support.hpp"
#include "seabem/io/folder_lock.hpp"
#include "strip_run.hpp"
#include "seabem/mesh/io.hpp"
#include "wigley3.hpp"

namespace seabem::test {
namespace {

/// The Wigley III hull (support/wigley3.hpp) as a GDF file in dir.
std::filesystem::path write_wigley3(const std::filesystem::path& dir, int nx, int nz) {
  const auto p = dir / "wigley3.gdf";
  write_mesh(wigley3_mesh(nx, nz), p);
  return p;
}

TEST(RunWigleyExperiment, StfHeaveAtFroude03WithinFifteenPercentOfJournee1992) {
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/wigley_journee1992_spot_values.csv");
  const Table ref = read_csv(shared_dir() / "reference/analytic/wigley_journee1992_spot_values.csv");
  std::map<double, double> measured;  // lambda/L -> z_a/zeta_a
  for (std::size_t r = 0; r < ref.rows.size(); ++r)
    if (ref.text(r, "hull") == "III" && ref.text(r, "table") == "8-III" && std::abs(ref.number(r, "Fn") - 0.3) < 1e-9)
      measured[ref.number(r, "x")] = ref.number(r, "value");
  ASSERT_EQ(measured.size(), 4u);

  const auto dir = fresh_dir("wigley3");
  const auto mesh = write_wigley3(dir, 32, 6);
  const double L = 3.0, g = 9.81;
  std::vector<double> omegas;
  for (const auto& [lol, v] : measured) omegas.push_back(std::sqrt(2 * std::numbers::pi * g / (lol * L)));
  for (double w = 2.0; w <= 7.2 + 1e-9; w += 0.2) omegas.push_back(w);  // covers omega_e up to 6.8 rad/s
  std::sort(omegas.begin(), omegas.end());
  // KG 0.170 m above the keel, k_yy = 0.25 L (report); fresh water.
  auto cfg =
      make_config(dir, mesh, Eigen::Vector3d(0, 0, 0.170 - 0.1875), Eigen::Vector3d(0.1, 0.75, 0.75), omegas, {180.0});
  cfg.rho = 1000.0;
  cfg.reference_length = L;
  cfg.speed = 0.3 * std::sqrt(g * L);
  cfg.speed_method = app::RunConfig::SpeedMethod::Stf;
  cfg.output_dir = dir / "stf";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  cfg.speed_method = app::RunConfig::SpeedMethod::None;
  cfg.output_dir = dir / "none";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const Table stf = read_csv(dir / "stf" / "rao_nondimensional.csv"),
              none = read_csv(dir / "none" / "rao_nondimensional.csv");
  const auto at = [](const Table& t, double lol) {
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.text(r, "dof") == "Heave" && std::abs(t.number(r, "lambda_over_L") - lol) < 1e-6 * lol)
        return t.number(r, "nd_amplitude");
    return std::numeric_limits<double>::quiet_NaN();
  };
  for (const auto& [lol, z] : measured) {
    const double s = at(stf, lol), n = at(none, lol);
    std::cout << "lambda/L " << lol << ": measured " << z << ", STF " << s << ", no STF " << n << "\n";
    EXPECT_NEAR(s, z, 0.15 * z) << "lambda/L " << lol;
    if (lol < 1.4) {
      EXPECT_LT(std::abs(s - z), std::abs(n - z)) << "lambda/L " << lol;
    }
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);  // keep the outputs of a failed test for inspection
}

// `seabem strip` through the run's own motion and table stages (the strip coefficients moved to the
// CoG, every DOF free, surge without hydrodynamics): the heave of OUTD/strip/rao.csv at Fn 0.3 lies
// within 15 % of Journee's measurements (Table 8-III), as the library's in tests/strip_wigley_test.cpp.
TEST(RunWigleyExperiment, StripModeAtFroude03) {
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/wigley_journee1992_spot_values.csv");
  const Table ref = read_csv(shared_dir() / "reference/analytic/wigley_journee1992_spot_values.csv");
  std::map<double, double> measured;
  for (std::size_t r = 0; r < ref.rows.size(); ++r)
    if (ref.text(r, "hull") == "III" && ref.text(r, "table") == "8-III" && std::abs(ref.number(r, "Fn") - 0.3) < 1e-9)
      measured[ref.number(r, "x")] = ref.number(r, "value");
  const auto dir = fresh_dir("wigley3_strip");
  const double L = 3.0, g = 9.81, zg = 0.170 - 0.1875;
  std::vector<double> omegas;
  for (const auto& [lol, v] : measured) omegas.push_back(std::sqrt(2 * std::numbers::pi * g / (lol * L)));
  auto cfg = make_config(dir, write_wigley3(dir, 32, 6), Eigen::Vector3d(0, 0, zg), Eigen::Vector3d(0.1, 0.75, 0.75),
                         omegas, {180.0});
  cfg.rho = 1000.0;
  cfg.reference_length = L;
  cfg.speed = 0.3 * std::sqrt(g * L);
  cfg.cuts = {app::CutSpec{app::CutSpec::Kind::Fraction, 0.25}, app::CutSpec{app::CutSpec::Kind::Fraction, 0.5}};
  cfg.pseudo_nonlinear_amplitudes = {1e-5, 0.03};  // PNLA: a vanishing wave and H / lambda ~ 1/70
  ASSERT_EQ(app::run_strip(cfg, quiet_options()), 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "strip" / "run.complete"));  // written last
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "strip" / io::kLockFileName)) << "the lock is released";
  const Table rao = read_csv(dir / "out" / "strip" / "rao.csv");
  for (const auto& [lol, z] : measured) {
    const double w = std::sqrt(2 * std::numbers::pi * g / (lol * L));
    double heave = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t r = 0; r < rao.rows.size(); ++r)
      if (rao.text(r, "dof") == "Heave" && std::abs(rao.number(r, "omega") - w) < 1e-9 * w)
        heave = rao.number(r, "amplitude");
    EXPECT_NEAR(heave, z, 0.15 * z) << "lambda/L " << lol;
  }
  // pseudo_nonlinear.csv (PNLA): its linear RAOs are rao.csv's (the same motion system, moved to the
  // origin and back, surge free), and a 10 micrometre wave's first harmonic is the linear RAO within
  // 5e-5 (the difference is of first order in the amplitude: this wetted mesh is taken wall-sided
  // above the waterline, where its sides turn).
  const Table nl = read_csv(dir / "out" / "strip" / "pseudo_nonlinear.csv");
  EXPECT_EQ(nl.rows.size(), 2 * 2 * measured.size());  // heave and pitch, two amplitudes
  for (std::size_t r = 0; r < nl.rows.size(); ++r) {
    double linear = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t q = 0; q < rao.rows.size(); ++q)
      if (rao.text(q, "dof") == nl.text(r, "dof") && std::abs(rao.number(q, "omega") - nl.number(r, "omega")) < 1e-12)
        linear = rao.number(q, "amplitude");
    EXPECT_NEAR(nl.number(r, "linear_amplitude"), linear, 1e-9 * linear) << nl.text(r, "dof");
    EXPECT_EQ(nl.text(r, "converged"), "1");
    if (nl.number(r, "wave_amplitude") < 1e-4)
      EXPECT_NEAR(nl.number(r, "amplitude"), linear, 5e-5 * linear) << nl.text(r, "dof");
  }
  // loads.csv: vertical shear and bending at the cuts, no longitudinal force; the whole-body check (the loads of the
  // whole ship, the equations of motion's residual) is round-off: the sectional forces with their
  // speed terms integrate to the STF coefficients the motions use.
  std::ifstream in(dir / "out" / "strip" / "loads.csv");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m,
                                std::regex(R"(whole-body check[^:]*: ([0-9.e+-]+) % of the largest sectional )"
                                           R"(force, ([0-9.e+-]+) % of the largest moment)")));
  EXPECT_LT(std::stod(m[1]), 1e-6);
  EXPECT_LT(std::stod(m[2]), 1e-6);
  const Table loads = read_csv(dir / "out" / "strip" / "loads.csv");
  int bending = 0;
  for (std::size_t r = 0; r < loads.rows.size(); ++r) {
    EXPECT_NE(loads.text(r, "component"), "longitudinal force");
    if (loads.text(r, "component") == "vertical bending moment" && loads.number(r, "abs") > 0) ++bending;
  }
  EXPECT_EQ(bending, 2 * static_cast<int>(measured.size()));  // two cuts, one heading
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seabem::test
