// SPDX-License-Identifier: GPL-3.0-or-later
// Forward speed (solver/include/seabem/solver/stf.hpp, docs/motions.md): the Salvesen, Tuck & Faltinsen (1970)
// corrections, their symmetry relations, and the run-level encounter frequency.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "seabem/solver/stf.hpp"
#include "run_test_support.hpp"
#include "seabem/core/waves.hpp"

namespace seabem::test {
namespace {

Eigen::MatrixXd random_matrix(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd m(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) m(i, j) = 1e3 * u(rng);
  return m;
}

// U = 0: the corrections change nothing, exactly (bitwise).
TEST(ForwardSpeedStf, ZeroSpeedIsExactlyUnchanged) {
  std::mt19937 rng(1);
  Eigen::MatrixXd A = random_matrix(rng), B = random_matrix(rng);
  const Eigen::MatrixXd A0 = A, B0 = B;
  solver::stf_correct_coefficients(A, B, 0.0, 0.7);
  EXPECT_TRUE((A.array() == A0.array()).all());
  EXPECT_TRUE((B.array() == B0.array()).all());
  Eigen::MatrixXcd F = Eigen::MatrixXcd::Random(2, 6);
  const Eigen::MatrixXcd F0 = F;
  solver::stf_correct_diffraction(F, 0.0, 0.7);
  EXPECT_TRUE((F.array() == F0.array()).all());
}

// Salvesen, Tuck & Faltinsen (1970), Table 1: the speed terms are antisymmetric in the coupled pairs,
// A35 - A53 = -2 U/we^2 B33, B35 - B53 = 2 U A33, A26 - A62 = 2 U/we^2 B22, B26 - B62 = -2 U A22,
// A46 - A64 = 2 U/we^2 B24, B46 - B64 = -2 U A24, and A55 - A55^0 = U^2/we^2 A33 etc. (1e-12 relative).
TEST(ForwardSpeedStf, SymmetryRelationsOfTable1) {
  std::mt19937 rng(2);
  const Eigen::MatrixXd A0 = random_matrix(rng), B0 = random_matrix(rng);
  // Zero-speed coefficients symmetric as a panel code gives them.
  const Eigen::MatrixXd As = 0.5 * (A0 + A0.transpose()), Bs = 0.5 * (B0 + B0.transpose());
  Eigen::MatrixXd A = As, B = Bs;
  const double U = 2.5, we = 0.8, s = U / (we * we), tol = 1e-12 * 1e3 * (1 + s) * (1 + U);
  solver::stf_correct_coefficients(A, B, U, we);
  EXPECT_NEAR(A(2, 4) - A(4, 2), -2 * s * Bs(2, 2), tol);
  EXPECT_NEAR(B(2, 4) - B(4, 2), 2 * U * As(2, 2), tol);
  EXPECT_NEAR(A(2, 4) + A(4, 2), 2 * As(2, 4), tol);  // the mean is the zero-speed value
  EXPECT_NEAR(A(1, 5) - A(5, 1), 2 * s * Bs(1, 1), tol);
  EXPECT_NEAR(B(1, 5) - B(5, 1), -2 * U * As(1, 1), tol);
  EXPECT_NEAR(A(3, 5) - A(5, 3), 2 * s * Bs(1, 3), tol);
  EXPECT_NEAR(B(3, 5) - B(5, 3), -2 * U * As(1, 3), tol);
  EXPECT_NEAR(A(4, 4) - As(4, 4), s * U * As(2, 2), tol);
  EXPECT_NEAR(B(4, 4) - Bs(4, 4), s * U * Bs(2, 2), tol);
  EXPECT_NEAR(A(5, 5) - As(5, 5), s * U * As(1, 1), tol);
  EXPECT_NEAR(B(5, 5) - Bs(5, 5), s * U * Bs(1, 1), tol);
  // untouched: surge row/column, heave-heave, sway-sway, roll-roll, sway-roll, heave-roll
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(A(0, i), As(0, i));
    EXPECT_EQ(A(i, 0), As(i, 0));
  }
  EXPECT_EQ(A(2, 2), As(2, 2));
  EXPECT_EQ(B(1, 1), Bs(1, 1));
  EXPECT_EQ(A(3, 3), As(3, 3));
  EXPECT_EQ(A(1, 3), As(1, 3));
  // Diffraction, exp(-i omega t): F5 += U/(i we) F3, F6 -= U/(i we) F2.
  Eigen::MatrixXcd F = Eigen::MatrixXcd::Random(1, 6);
  const Eigen::MatrixXcd F0 = F;
  solver::stf_correct_diffraction(F, U, we);
  const std::complex<double> c = U / (std::complex<double>(0, 1) * we);
  EXPECT_LT(std::abs(F(0, 4) - F0(0, 4) - c * F0(0, 2)), 1e-14 * (1 + std::abs(c)));
  EXPECT_LT(std::abs(F(0, 5) - F0(0, 5) + c * F0(0, 1)), 1e-14 * (1 + std::abs(c)));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(F(0, i), F0(0, i));
  // Second body block (offset 6) only
  Eigen::MatrixXd A2 = Eigen::MatrixXd::Zero(12, 12), B2 = A2;
  A2.block(6, 6, 6, 6) = As;
  B2.block(6, 6, 6, 6) = Bs;
  solver::stf_correct_coefficients(A2, B2, U, we, 6);
  EXPECT_NEAR(A2(8, 10) - A2(10, 8), -2 * s * Bs(2, 2), tol);
  EXPECT_TRUE(A2.block(0, 0, 6, 6).isZero(0));
}

TEST(ForwardSpeed, EncounterFrequencyAndFroudeNumber) {
  // omega_e = omega - k U cos(beta): head seas (beta = pi) raise it, following seas lower it
  // (seabem/core/waves.hpp, the one home the run uses).
  EXPECT_DOUBLE_EQ(encounter_frequency(1.0, 0.1, 2.0, std::numbers::pi), 1.2);
  EXPECT_NEAR(encounter_frequency(1.0, 0.1, 2.0, 0.0), 0.8, 1e-15);
  EXPECT_NEAR(encounter_frequency(1.0, 0.1, 2.0, std::numbers::pi / 2), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(froude_number(3.0, 9.0, 1.0), 1.0);
}

/// Wigley hull L 3 x B 0.3 x T 0.1875 m (the deck meshes/wigley), coarse.
std::filesystem::path wigley_mesh(const std::filesystem::path& dir) {
  HullSpec s;
  s.kind = HullKind::Wigley;
  s.length = 3.0;
  s.breadth = 0.3;
  s.draft = 0.1875;
  s.resolution = 3;
  return write_hull(s, dir, "wigley");
}

// Run level: FSCO STF at U = 0 gives exactly the same rao.csv rows as FSCO NONE; at U > 0 the
// omega_e column is omega - k U cos(beta) (k from coefficients.csv) and STF changes the pitch RAO.
TEST(ForwardSpeedRun, StfAtZeroSpeedIsIdenticalAndEncounterColumn) {
  const auto dir = fresh_dir("fwd");
  const auto mesh = wigley_mesh(dir);
  const std::vector<double> omegas = {3.0, 4.0, 5.0, 6.0};
  auto cfg =
      make_config(dir, mesh, Eigen::Vector3d(0, 0, -0.0175), Eigen::Vector3d(0.1, 0.75, 0.75), omegas, {180.0, 135.0});
  cfg.output_dir = dir / "none0";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  cfg.speed_method = app::RunConfig::SpeedMethod::Stf;
  cfg.output_dir = dir / "stf0";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  EXPECT_EQ(data_rows(dir / "none0" / "rao.csv"), data_rows(dir / "stf0" / "rao.csv"));

  cfg.speed = 0.5;  // Fn = 0.092
  cfg.output_dir = dir / "stf";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  cfg.speed_method = app::RunConfig::SpeedMethod::None;
  cfg.output_dir = dir / "none";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const Table coef = read_csv(dir / "stf" / "coefficients.csv");
  std::map<double, double> k;
  for (std::size_t r = 0; r < coef.rows.size(); ++r) k[coef.number(r, "omega")] = coef.number(r, "wavenumber");
  const Table stf = read_csv(dir / "stf" / "rao.csv"), none = read_csv(dir / "none" / "rao.csv");
  ASSERT_EQ(stf.rows.size(), none.rows.size());
  int checked = 0;
  double max_pitch_change = 0;
  for (std::size_t r = 0; r < stf.rows.size(); ++r) {
    const double w = stf.number(r, "omega"), beta = stf.number(r, "heading_deg") * std::numbers::pi / 180;
    const double expected = w - k.at(w) * 0.5 * std::cos(beta);
    EXPECT_NEAR(stf.number(r, "omega_e"), expected, 1e-8 * expected);
    EXPECT_DOUBLE_EQ(stf.number(r, "speed"), 0.5);
    ++checked;
    if (stf.text(r, "dof") == "Pitch")
      max_pitch_change = std::max(max_pitch_change, std::abs(stf.number(r, "amplitude") - none.number(r, "amplitude")) /
                                                        std::max(none.number(r, "amplitude"), 1e-12));
  }
  EXPECT_EQ(checked, 4 * 2 * 6);
  std::cout << "largest relative change of the pitch RAO by STF at U = 0.5 m/s: " << max_pitch_change << "\n";
  EXPECT_GT(max_pitch_change, 1e-3);
  const Table nd = read_csv(dir / "stf" / "rao_nondimensional.csv");
  EXPECT_EQ(nd.rows.size(), stf.rows.size());
  if (!HasFailure()) std::filesystem::remove_all(dir);  // keep the outputs of a failed test for inspection
}

}  // namespace
}  // namespace seabem::test
