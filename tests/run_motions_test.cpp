// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end runs (run_config) of a free-floating box barge L 10 x B 2 x T 1 m, coarse panels,
// deep water, head seas: the long-wave limits of the RAOs and the natural frequencies; and two
// boxes side by side, one held fixed (FIXD).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <numbers>

#include "run_test_support.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/io/files.hpp"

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
/// A_ii(omega) of coefficients.csv, sorted by omega.
std::vector<std::pair<double, double>> added_mass_curve(const Table& coef, const std::string& dof) {
  std::vector<std::pair<double, double>> a;  // omega, A_ii
  for (std::size_t r = 0; r < coef.rows.size(); ++r)
    if (coef.text(r, "dof_i") == dof && coef.text(r, "dof_j") == dof)
      a.emplace_back(coef.number(r, "omega"), coef.number(r, "added_mass"));
  std::sort(a.begin(), a.end());
  return a;
}

/// The first root of C - omega^2 (M + A(omega)) over the solved frequencies, A linearly
/// interpolated between them, bisected to round-off; 0 without a sign change.
double independent_root(double C, double M, const std::vector<std::pair<double, double>>& a) {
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
  if (hi == 0) return 0;
  for (int it = 0; it < 200; ++it) (f(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

TEST_F(BoxRun, NaturalFrequenciesMatchCoefficientsWithin1e3) {
  ASSERT_EQ(code_, 0);
  const auto hydro = read_json(out() / "hydrostatics.json").at("bodies").at(0);
  const auto summary = read_json(out() / "summary.json").at("dofs");
  const Table coef = read_csv(out() / "coefficients.csv");
  const std::map<std::string, int> index = {{"Heave", 2}, {"Roll", 3}, {"Pitch", 4}};
  for (const auto& [name, i] : index) {
    const double C = hydro.at("hydrostatic_stiffness")[i][i].get<double>(),
                 M = hydro.at("inertia_matrix")[i][i].get<double>();
    const double expected = independent_root(C, M, added_mass_curve(coef, name));
    ASSERT_GT(expected, 0) << name << ": no resonance inside the solved range";
    const double got = summary.at(static_cast<std::size_t>(i)).at("natural_frequency").get<double>();
    std::cout << name << ": natural frequency " << got << " rad/s (independent " << expected << "), period "
              << summary.at(static_cast<std::size_t>(i)).at("natural_period").get<double>() << " s\n";
    EXPECT_NEAR(got, expected, 1e-3 * expected) << name;
    EXPECT_NEAR(summary.at(static_cast<std::size_t>(i)).at("natural_period").get<double>(),
                2 * std::numbers::pi / expected, 1e-3 * 2 * std::numbers::pi / expected);
  }
}

// The heave natural period of the box barge from its analytic hydrostatics: C33 = rho g L B (the
// waterplane), M = rho L B T (free floating), A33 of coefficients.csv interpolated linearly:
// T_n = 2 pi / omega_n with C33 = omega_n^2 (M + A33(omega_n)). summary.json's T_n within 1e-3 (the
// report shows it; the undamped zero-speed condition is stated beside it).
TEST_F(BoxRun, HeaveNaturalPeriodFromAnalyticC33AndAddedMassWithin1e3) {
  ASSERT_EQ(code_, 0);
  const auto summary = read_json(out() / "summary.json");
  const double rho = summary.at("run").at("rho").get<double>(), g = summary.at("run").at("g").get<double>();
  const double C33 = rho * g * kL * kB, M = rho * kL * kB * kT;
  const double wn = independent_root(C33, M, added_mass_curve(read_csv(out() / "coefficients.csv"), "Heave"));
  ASSERT_GT(wn, 0) << "no heave resonance inside the solved range";
  const double Tn = 2 * std::numbers::pi / wn;
  const double got = summary.at("dofs").at(2).at("natural_period").get<double>();
  std::cout << "heave natural period " << got << " s, analytic C33 and M with A33(omega): " << Tn << " s\n";
  EXPECT_NEAR(got, Tn, 1e-3 * Tn);
  EXPECT_NE(summary.at("natural_period_condition").get<std::string>().find("zero speed"), std::string::npos);
}

/// Rows of a table keyed by (omega, heading) for the given DOF column value.
std::map<std::pair<double, double>, std::size_t> by_wave(const Table& t, const std::string& column,
                                                         const std::string& value) {
  std::map<std::pair<double, double>, std::size_t> m;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.text(r, column) == value) m[{t.number(r, "omega"), t.number(r, "heading_deg")}] = r;
  return m;
}

// Two boxes 10 x 2 x 1 m side by side (centres y = +-2.5 m, a 3 m gap), the port one held fixed
// (FIXD, with a placeholder mass of 1 kg that the mass check must not refuse). Its RAOs are zero;
// the free box's RAOs equal the solution of the reduced equation of motion built here by hand
// from the COUPLED 12 x 12 A, B of coefficients.csv and F of excitation.csv (free rows and
// columns only), M from the box's mass rho V, CoG and radii of gyration, C from hydrostatics.json
// (tolerance 1e-6 relative: the tables' 10 significant digits); and they differ from the run of the
// free box alone (beam-sea heave and sway by more than 1 %: the fixed box shelters it).
TEST(RunMotions, FixedBodyRaosAreZeroAndTheFreeBodySolvesTheReducedEquation) {
  const auto dir = fresh_dir("fixd");
  HullSpec s;
  s.kind = HullKind::Box;
  s.length = kL;
  s.breadth = kB;
  s.draft = kT;
  s.resolution = 2;
  const auto mesh = write_hull(s, dir, "box");
  const Eigen::Vector3d k(0.7, 2.5, 2.5);
  auto alone = make_config(dir, mesh, Eigen::Vector3d(0, -2.5, -0.5), k, {0.8, 1.2, 1.6}, {180.0, 90.0});
  alone.bodies[0].name = "ship";
  alone.bodies[0].meshes[0].translation = Eigen::Vector3d(0, -2.5, 0);
  app::SeaStateSpec sea;
  sea.kind = "BRET";
  sea.hs = 1.0;
  sea.period = 6.0;
  alone.sea_states = {sea};
  auto pair = alone;
  app::BodySpec quay = alone.bodies[0];
  quay.name = "quay";
  quay.meshes[0].translation = Eigen::Vector3d(0, 2.5, 0);
  quay.cog = Eigen::Vector3d(0, 2.5, -0.5);
  quay.mass = 1.0;  // a placeholder: a fixed body need not float
  quay.fixed = true;
  pair.bodies.insert(pair.bodies.begin(), quay);
  alone.output_dir = dir / "alone";
  pair.output_dir = dir / "pair";
  ASSERT_EQ(app::run_config(alone, quiet_options()), 0);
  ASSERT_EQ(app::run_config(pair, quiet_options()), 0);

  const Table rao = read_csv(pair.output_dir / "rao.csv");
  EXPECT_NE(io::read_file(pair.output_dir / "rao.csv").find("body 'quay' is held fixed (FIXD)"), std::string::npos);
  for (std::size_t r = 0; r < rao.rows.size(); ++r)
    if (rao.text(r, "dof").rfind("quay__", 0) == 0) {
      EXPECT_EQ(rao.number(r, "amplitude"), 0.0) << r;
    }
  const auto dofs = read_json(pair.output_dir / "summary.json").at("dofs");
  for (std::size_t i = 0; i < 6; ++i) EXPECT_TRUE(dofs.at(i).at("natural_frequency").is_null()) << i;

  // The reduced equation, by hand. DOF names <body>__<motion>; the ship's are 6..11.
  const double rho = 1025.0, m = rho * kL * kB * kT;
  const Eigen::VectorXd md =
      (Eigen::VectorXd(6) << m, m, m, m * k(0) * k(0), m * k(1) * k(1), m * k(2) * k(2)).finished();
  const auto hydro = read_json(pair.output_dir / "hydrostatics.json").at("bodies").at(1);
  Eigen::MatrixXd C(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) C(i, j) = hydro.at("hydrostatic_stiffness")[i][j].get<double>();
  const Table coef = read_csv(pair.output_dir / "coefficients.csv"), exc = read_csv(pair.output_dir / "excitation.csv");
  const auto index = [](const std::string& name) {
    for (int i = 0; i < 6; ++i)
      if (name == "ship__" + std::string(kDofNames[static_cast<std::size_t>(i)])) return i;
    return -1;  // a quay DOF: not in the reduced equation
  };
  std::map<double, Eigen::MatrixXd> A, B;
  for (std::size_t r = 0; r < coef.rows.size(); ++r) {
    const int i = index(coef.text(r, "dof_i")), j = index(coef.text(r, "dof_j"));
    if (i < 0 || j < 0) continue;
    const double w = coef.number(r, "omega");
    A.try_emplace(w, Eigen::MatrixXd::Zero(6, 6)).first->second(i, j) = coef.number(r, "added_mass");
    B.try_emplace(w, Eigen::MatrixXd::Zero(6, 6)).first->second(i, j) = coef.number(r, "damping");
  }
  std::map<std::pair<double, double>, Eigen::VectorXcd> F;
  for (std::size_t r = 0; r < exc.rows.size(); ++r) {
    const int i = index(exc.text(r, "dof"));
    if (i < 0) continue;
    F.try_emplace({exc.number(r, "omega"), exc.number(r, "heading_deg")}, Eigen::VectorXcd::Zero(6))
        .first->second(i) = {exc.number(r, "re"), exc.number(r, "im")};
  }
  ASSERT_EQ(F.size(), 6u);
  double worst = 0;
  const std::complex<double> I(0, 1);
  for (const auto& [wave, f] : F) {
    const double w = wave.first;
    const Eigen::MatrixXcd Z = (-w * w * (Eigen::MatrixXd(md.asDiagonal()) + A.at(w))).cast<std::complex<double>>() -
                               I * w * B.at(w).cast<std::complex<double>>() + C.cast<std::complex<double>>();
    const Eigen::VectorXcd x = Z.partialPivLu().solve(f);
    for (int i = 0; i < 6; ++i) {
      const std::string name = "ship__" + std::string(kDofNames[static_cast<std::size_t>(i)]);
      const std::size_t r = by_wave(rao, "dof", name).at(wave);
      const std::complex<double> got(rao.number(r, "re"), rao.number(r, "im"));
      const double err = std::abs(got - x(i)) / std::max(x.cwiseAbs().maxCoeff(), 1e-300);
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-6) << name << " omega " << w << " heading " << wave.second;
    }
  }
  std::cout << "FIXD: free box against the reduced equation by hand: worst relative difference " << worst << "\n";

  // The fixed box changes the free one's response: beam-sea heave and sway against the box alone.
  const Table single = read_csv(alone.output_dir / "rao.csv");
  double change = 0;
  for (const char* motion : {"Heave", "Sway"})
    for (const auto& [wave, r] : by_wave(single, "dof", motion)) {
      if (wave.second != 90.0) continue;
      const double a = single.number(r, "amplitude");
      const double b = rao.number(by_wave(rao, "dof", std::string("ship__") + motion).at(wave), "amplitude");
      change = std::max(change, std::abs(b - a) / a);
    }
  std::cout << "FIXD: largest beam-sea heave/sway change against the box alone: " << change << "\n";
  EXPECT_GT(change, 0.01);

  // The statistics leave out the fixed body's motions.
  const Table st = read_csv(pair.output_dir / "statistics.csv");
  bool quay_rows = false, ship_rows = false;
  for (std::size_t r = 0; r < st.rows.size(); ++r) {
    quay_rows = quay_rows || st.text(r, "location") == "quay CoG";
    ship_rows = ship_rows || st.text(r, "location") == "ship CoG";
  }
  EXPECT_FALSE(quay_rows);
  EXPECT_TRUE(ship_rows);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seabem::test
