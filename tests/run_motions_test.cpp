// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end runs (run_config) of a free-floating box barge L 10 x B 2 x T 1 m, coarse panels,
// deep water, head seas: the long-wave limits of the RAOs and the natural frequencies.
#include <gtest/gtest.h>

#include <numbers>

#include "run_test_support.hpp"

namespace seabem::test {
namespace {

constexpr double kL = 10.0, kB = 2.0, kT = 1.0, kG = 9.81;

/// One run shared by the tests below: omega = 0.05, 0.1, 0.2 sqrt(g/L) (long waves) and
/// 1.0..3.5 rad/s (around the heave, roll and pitch resonances; the box's first irregular
/// frequency is near 4.1 rad/s).
class BoxRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fresh_dir("box");
    HullSpec s;
    s.kind = HullKind::Box;
    s.length = kL;
    s.breadth = kB;
    s.draft = kT;
    s.resolution = 3;
    const auto mesh = write_hull(s, dir_, "box");
    const double w0 = std::sqrt(kG / kL);
    std::vector<double> omegas = {0.05 * w0, 0.1 * w0, 0.2 * w0};
    for (double w = 1.0; w <= 3.5 + 1e-9; w += 0.25) omegas.push_back(w);
    // KG = 0.5 m (z_G = -0.5 m): GM_T = B^2/(12 T) = 0.333 m > 0.
    auto cfg =
        make_config(dir_, mesh, Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d(0.7, 2.5, 2.5), omegas, {180.0, 90.0});
    code_ = app::run_config(cfg, quiet_options());
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::filesystem::path out() { return dir_ / "out"; }
  static inline std::filesystem::path dir_;
  static inline int code_ = -1;
};

// Long-wave limit of a free-floating body (e.g. Newman 1977, "Marine Hydrodynamics", 6.17): the
// body follows the wave, heave/A -> 1 and pitch/(kA) -> 1 (head seas) as omega -> 0. Tolerance
// 2 % at omega = 0.05 sqrt(g/L), and the error must shrink as omega decreases.
TEST_F(BoxRun, LongWaveLimitHeaveAndPitchWithin2Percent) {
  ASSERT_EQ(code_, 0);
  const Table t = read_csv(out() / "rao_nondimensional.csv");
  for (const std::string dof : {"Heave", "Pitch"}) {
    const auto rows = rows_of(t, 180.0, dof);
    ASSERT_GE(rows.size(), 3u);
    std::vector<double> err;
    for (const auto& [w, r] : rows) {
      if (w > 0.5) break;
      err.push_back(std::abs(t.number(r, "nd_amplitude") - 1.0));
      EXPECT_EQ(t.text(r, "form"), dof == "Heave" ? "heave/A" : "pitch/(kA)");
    }
    ASSERT_EQ(err.size(), 3u);
    RecordProperty(dof + "_error_lowest", std::to_string(err[0]));
    std::cout << dof << ": |RAO_nd - 1| at 0.05, 0.1, 0.2 sqrt(g/L): " << err[0] << " " << err[1] << " " << err[2]
              << "\n";
    EXPECT_LT(err[0], 0.02) << dof;
    EXPECT_LE(err[0], err[1] + 1e-6) << dof << ": not converging";
    EXPECT_LE(err[1], err[2] + 1e-6) << dof << ": not converging";
  }
  // lambda/L column: lambda = 2 pi g / omega^2 in deep water.
  const auto rows = rows_of(t, 180.0, "Heave");
  const auto& [w, r] = *rows.begin();
  EXPECT_NEAR(t.number(r, "lambda_over_L"), 2 * std::numbers::pi * kG / (w * w) / kL,
              1e-6 * t.number(r, "lambda_over_L"));
}

// Natural frequencies of summary.json against an independent evaluation from the output tables:
// the root of C_ii - omega^2 (M_ii + A_ii(omega)), A_ii linear in omega between the solved
// frequencies of coefficients.csv, C and M from hydrostatics.json (tolerance 1e-3 relative).
TEST_F(BoxRun, NaturalFrequenciesMatchCoefficientsWithin1e3) {
  ASSERT_EQ(code_, 0);
  const auto hydro = read_json(out() / "hydrostatics.json").at("bodies").at(0);
  const auto summary = read_json(out() / "summary.json").at("dofs");
  const Table coef = read_csv(out() / "coefficients.csv");
  const std::map<std::string, int> index = {{"Heave", 2}, {"Roll", 3}, {"Pitch", 4}};
  for (const auto& [name, i] : index) {
    std::vector<std::pair<double, double>> a;  // omega, A_ii
    for (std::size_t r = 0; r < coef.rows.size(); ++r)
      if (coef.text(r, "dof_i") == name && coef.text(r, "dof_j") == name)
        a.emplace_back(coef.number(r, "omega"), coef.number(r, "added_mass"));
    std::sort(a.begin(), a.end());
    const double C = hydro.at("hydrostatic_stiffness")[i][i].get<double>(),
                 M = hydro.at("inertia_matrix")[i][i].get<double>();
    const auto A = [&](double w) {
      for (std::size_t k = 0; k + 1 < a.size(); ++k)
        if (w <= a[k + 1].first)
          return a[k].second + (a[k + 1].second - a[k].second) * (w - a[k].first) / (a[k + 1].first - a[k].first);
      return a.back().second;
    };
    const auto f = [&](double w) { return C - w * w * (M + A(w)); };
    double lo = 0, hi = 0;
    for (std::size_t k = 0; k + 1 < a.size(); ++k)
      if (f(a[k].first) > 0 && f(a[k + 1].first) <= 0) {
        lo = a[k].first;
        hi = a[k + 1].first;
        break;
      }
    ASSERT_GT(hi, 0) << name << ": no resonance inside the solved range";
    for (int it = 0; it < 200; ++it) (f(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
    const double expected = 0.5 * (lo + hi);
    const double got = summary.at(static_cast<std::size_t>(i)).at("natural_frequency").get<double>();
    std::cout << name << ": natural frequency " << got << " rad/s (independent " << expected << "), period "
              << summary.at(static_cast<std::size_t>(i)).at("natural_period").get<double>() << " s\n";
    EXPECT_NEAR(got, expected, 1e-3 * expected) << name;
    EXPECT_NEAR(summary.at(static_cast<std::size_t>(i)).at("natural_period").get<double>(),
                2 * std::numbers::pi / expected, 1e-3 * 2 * std::numbers::pi / expected);
  }
}

}  // namespace
}  // namespace seabem::test
