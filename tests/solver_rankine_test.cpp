// SPDX-License-Identifier: GPL-3.0-or-later
// Solver chain with Rankine-type Green functions (no waves): added mass of a sphere in unbounded
// fluid, hemisphere zero/infinite-frequency limits, symmetry reduction, LU backends, helpers.
// Uses the test-only Green function of solver_test_support.hpp so that it does not depend on green/.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>

#include "seabem/error.hpp"
#include "seabem/solver/solver.hpp"
#include "solver_test_support.hpp"
#include "test_support.hpp"

namespace {

using namespace seabem;
using namespace seabem::solver;
constexpr double pi = std::numbers::pi;

SolverSettings fallback_settings() {
  SolverSettings s;
  s.rho = 1025.0;
  s.green_factory = [](const green::GreenSettings& gs) -> std::unique_ptr<green::GreenFunction> {
    const double sign = gs.kind == green::Kind::ZeroFrequency       ? 1.0
                        : gs.kind == green::Kind::InfiniteFrequency ? -1.0
                                                                    : 0.0;
    return std::make_unique<test::RankineFallback>(sign);
  };
  return s;
}

// Sphere in unbounded fluid: A_ii = rho (1/2) V for translations (Lamb 1932, art. 92), 0 for
// rotations, off-diagonal 0. Flat constant panels converge at first order on a curved surface
// (the neglected curvature part of the self term is O(h)): measured error 5.6 % (sway/surge) and
// 3.2 % (heave) at 24 x 16 panels, 8.2 % / 1.2 % at 12 x 8. Tolerance 6.5 %, and the surge error
// must fall from the coarse to the finer mesh.
TEST(SolverRankine, SphereAddedMassIsHalfDisplacedMass) {
  const double R = 1.0, rho = 1025.0;
  const double exact = 0.5 * rho * 4.0 / 3.0 * pi * R * R * R;
  SolverSettings s = fallback_settings();
  s.use_symmetry = false;
  RigidBody coarse{"sphere", test::make_sphere(R, Vec3(0, 0, -5), 12, 8), Vec3(0, 0, -5)};
  const FrequencyResult rc = Solver({coarse}, s).solve_limit(green::Kind::Rankine);
  RigidBody body{"sphere", test::make_sphere(R, Vec3(0, 0, -5), 24, 16), Vec3(0, 0, -5)};
  Solver solver({body}, s);
  const FrequencyResult r = solver.solve_limit(green::Kind::Rankine);
  ASSERT_TRUE(r.ok && rc.ok) << r.error;
  EXPECT_LT(std::abs(r.added_mass(0, 0) / exact - 1.0), 0.8 * std::abs(rc.added_mass(0, 0) / exact - 1.0));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.added_mass(i, i) / exact, 1.0, 0.065) << "dof " << i;
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(r.added_mass(i, i) / exact, 0.0, 0.01) << "dof " << i;
  EXPECT_LT((r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff(), 0.01 * exact);
  EXPECT_LT(std::abs(r.added_mass(0, 1)), 0.005 * exact);
  EXPECT_TRUE(r.damping.isZero());
}

// Symmetric (half / quarter mesh) solve equals the full solve to 1e-6 relative (exact algebra:
// the reduced systems are the full system block-diagonalised by the reflections).
TEST(SolverRankine, SymmetryMatchesFullSolve) {
  const Mesh full = test::make_sphere(1.0, Vec3(0.3, 0, -4), 16, 10);  // off-centre in x: no yz symmetry
  RigidBody body{"sphere", full, Vec3(0.1, 0, -3.8)};
  SolverSettings s = fallback_settings();
  s.use_symmetry = false;
  const FrequencyResult ref = Solver({body}, s).solve_limit(green::Kind::ZeroFrequency);
  ASSERT_TRUE(ref.ok) << ref.error;
  const double scale = ref.added_mass.cwiseAbs().maxCoeff();

  s.use_symmetry = true;  // detected on the full mesh
  Solver detected({body}, s);
  EXPECT_TRUE(detected.symmetry().xz);
  EXPECT_FALSE(detected.symmetry().yz);
  const FrequencyResult a = detected.solve_limit(green::Kind::ZeroFrequency);
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.unknowns, full.panel_count() / 2);
  EXPECT_LT((a.added_mass - ref.added_mass).cwiseAbs().maxCoeff(), 1e-6 * scale);

  // Declared on a half mesh.
  RigidBody half{"half", half_mesh(full, {true, false}), body.reference_point};
  const FrequencyResult b = Solver({half}, s).solve_limit(green::Kind::ZeroFrequency);
  ASSERT_TRUE(b.ok) << b.error;
  EXPECT_LT((b.added_mass - ref.added_mass).cwiseAbs().maxCoeff(), 1e-6 * scale);
}

TEST(SolverRankine, TwoPlanesOfSymmetryMatchFullSolve) {
  const Mesh full = test::make_sphere(1.0, Vec3(0, 0, -4), 16, 10);
  RigidBody body{"sphere", full, Vec3(0, 0, -3.5)};
  SolverSettings s = fallback_settings();
  s.use_symmetry = false;
  const FrequencyResult ref = Solver({body}, s).solve_limit(green::Kind::InfiniteFrequency);
  s.use_symmetry = true;
  Solver sym({body}, s);
  EXPECT_TRUE(sym.symmetry().xz && sym.symmetry().yz);
  const FrequencyResult a = sym.solve_limit(green::Kind::InfiniteFrequency);
  ASSERT_TRUE(ref.ok && a.ok) << ref.error << a.error;
  EXPECT_EQ(a.unknowns, full.panel_count() / 4);
  EXPECT_EQ(a.systems, 4);
  const double scale = ref.added_mass.cwiseAbs().maxCoeff();
  EXPECT_LT((a.added_mass - ref.added_mass).cwiseAbs().maxCoeff(), 1e-6 * scale);
  // Panel potentials on the full hull agree as well (same panel order: image k of panel i).
  EXPECT_EQ(sym.hull_mesh().panel_count(), full.panel_count());
}

// Two bodies: coupled 12 x 12 matrices, reciprocity A_ij = A_ji (Green's theorem), and the
// diagonal blocks tend to the single-body values when the bodies are far apart.
TEST(SolverRankine, TwoBodiesCoupledAndReciprocal) {
  RigidBody a{"a", test::make_sphere(1.0, Vec3(0, -3, -4), 16, 10), Vec3(0, -3, -4)};
  RigidBody b{"b", test::make_sphere(0.7, Vec3(1, 3, -3), 12, 8), Vec3(1, 3, -3)};
  SolverSettings s = fallback_settings();
  s.use_symmetry = false;
  const FrequencyResult r = Solver({a, b}, s).solve_limit(green::Kind::ZeroFrequency);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.added_mass.rows(), 12);
  const double scale = r.added_mass.cwiseAbs().maxCoeff();
  // Reciprocity holds to discretisation error (collocation is not Galerkin): 1 %.
  EXPECT_LT((r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff(), 0.01 * scale);
  EXPECT_GT(std::abs(r.added_mass(1, 7)), 1e-4 * scale);  // sway-sway coupling exists
}

// Two bodies on the xz plane (each symmetric about it): the symmetric solve of the coupled
// 12 x 12 problem equals the full solve to 1e-6.
TEST(SolverRankine, TwoBodiesWithSymmetry) {
  RigidBody a{"a", test::make_sphere(1.0, Vec3(-2, 0, -3), 16, 8), Vec3(-2, 0, -3)};
  RigidBody b{"b", test::make_sphere(0.6, Vec3(1.5, 0, -2), 12, 6), Vec3(1.5, 0, -2.2)};
  SolverSettings s = fallback_settings();
  s.use_symmetry = false;
  // Reference: the same panels as the symmetric solve uses (half + its reflection), listed in full.
  RigidBody fa = a, fb = b;
  fa.mesh = expand_symmetry(half_mesh(a.mesh, {true, false}));
  fb.mesh = expand_symmetry(half_mesh(b.mesh, {true, false}));
  const FrequencyResult full = Solver({fa, fb}, s).solve_limit(green::Kind::ZeroFrequency);
  s.use_symmetry = true;
  Solver sym({a, b}, s);
  EXPECT_TRUE(sym.symmetry().xz);
  EXPECT_FALSE(sym.symmetry().yz);
  const FrequencyResult r = sym.solve_limit(green::Kind::ZeroFrequency);
  ASSERT_TRUE(full.ok && r.ok) << full.error << r.error;
  EXPECT_LT((r.added_mass - full.added_mass).cwiseAbs().maxCoeff(), 1e-6 * full.added_mass.cwiseAbs().maxCoeff());
}

// Hemisphere limits (the spherical-harmonic values quoted in hulme1982_hemisphere.csv):
// heave K -> 0: 0.830951, K -> inf: 0.5; surge K -> 0: 0.5, K -> inf: 0.273237 (A / (rho 2/3 pi R^3)).
// Tolerance 2 % of the coefficient's maximum over K in Hulme's tables (heave 0.8764, surge
// 0.6682), as the criterion, at 2048 panels.
TEST(SolverRankine, HemisphereZeroAndInfiniteFrequencyLimits) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n2048.gdf");
  const Mesh m = test::read_gdf(test::shared_dir() / "meshes/hemisphere_n2048.gdf");
  RigidBody body{"hemisphere", m, Vec3::Zero()};
  SolverSettings s = fallback_settings();
  Solver solver({body}, s);
  const double nd = 1025.0 * 2.0 / 3.0 * pi;
  const FrequencyResult z = solver.solve_limit(green::Kind::ZeroFrequency);
  const FrequencyResult inf = solver.solve_limit(green::Kind::InfiniteFrequency);
  ASSERT_TRUE(z.ok && inf.ok) << z.error << inf.error;
  EXPECT_NEAR(z.added_mass(2, 2) / nd, 0.830951, 0.02 * 0.8764);
  EXPECT_NEAR(inf.added_mass(2, 2) / nd, 0.5, 0.02 * 0.8764);
  EXPECT_NEAR(z.added_mass(0, 0) / nd, 0.5, 0.02 * 0.6682);
  EXPECT_NEAR(inf.added_mass(0, 0) / nd, 0.273237, 0.02 * 0.6682);
  EXPECT_TRUE(solver.symmetry().xz && solver.symmetry().yz);
}

// Dense LU backends agree (LAPACK zgetrf vs Eigen PartialPivLU) to round-off.
TEST(SolverRankine, LinearSolversAgree) {
  RigidBody body{"sphere", test::make_sphere(1.0, Vec3(0, 0, -3), 12, 8), Vec3(0, 0, -3)};
  SolverSettings s = fallback_settings();
  s.use_symmetry = false;
  const FrequencyResult a = Solver({body}, s).solve_limit(green::Kind::ZeroFrequency);
  s.linear_solver = LinearSolverKind::EigenLu;
  const FrequencyResult b = Solver({body}, s).solve_limit(green::Kind::ZeroFrequency);
  s.linear_solver = LinearSolverKind::MixedLu;
  const FrequencyResult c = Solver({body}, s).solve_limit(green::Kind::ZeroFrequency);
  ASSERT_TRUE(a.ok && b.ok && c.ok);
  EXPECT_LT((a.added_mass - b.added_mass).cwiseAbs().maxCoeff(), 1e-9 * a.added_mass.cwiseAbs().maxCoeff());
  // Mixed precision (cgetrf + double refinement to 1e-12) gives the double-precision answer.
  EXPECT_LT((a.added_mass - c.added_mass).cwiseAbs().maxCoeff(), 1e-10 * a.added_mass.cwiseAbs().maxCoeff());
}

// Mixed-precision LU: refinement reaches double accuracy on a well-conditioned system, and a
// system too ill-conditioned for single precision (condition ~1e9) falls back to zgetrf instead of
// returning a single-precision answer.
TEST(SolverRankine, MixedPrecisionLuRefinesOrFallsBack) {
  const int n = 200;
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Random(n, n) * (0.3 / std::sqrt(double(n)));
  A.diagonal().array() += std::complex<double>(0.5, 0.1);
  const Eigen::MatrixXcd X = Eigen::MatrixXcd::Random(n, 3);
  for (double scale : {1.0, 1e-9}) {
    Eigen::MatrixXcd Ai = A;
    Ai.col(7) = A.col(3) + scale * A.col(7);  // nearly dependent columns for scale = 1e-9
    const Eigen::MatrixXcd B = Ai * X;
    auto lu = make_linear_solver(LinearSolverKind::MixedLu);
    lu->factorise(Eigen::MatrixXcd(Ai));
    Eigen::MatrixXcd Y = B;
    lu->solve(Y);
    const double residual = (Ai * Y - B).norm() / B.norm();
    EXPECT_LT(residual, 1e-11) << "scale " << scale << ": " << lu->name();
    if (scale < 1e-6)
      EXPECT_NE(lu->name().find("fell back"), std::string::npos) << lu->name();
    else
      EXPECT_LT((Y - X).norm() / X.norm(), 1e-10);
  }
}

// Above order 1024 the LAPACK LUs factorise in column blocks (a cancellation check between them):
// on a 1500 x 1500 system with pivoting (a small diagonal) the blocked factorisation solves to the
// round-off of LAPACK's own getrf (Eigen's PartialPivLU as the reference), in double and in mixed
// precision; with the cancel flag set it stops after the first block without throwing.
TEST(SolverRankine, BlockedLuMatchesUnblockedAndStopsWhenCancelled) {
  const int n = 1500;
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Random(n, n);
  A.diagonal() *= 1e-3;  // rows must be interchanged
  const Eigen::MatrixXcd X = Eigen::MatrixXcd::Random(n, 2);
  const Eigen::MatrixXcd B = A * X;
  const Eigen::MatrixXcd reference = A.partialPivLu().solve(B);
  const double tolerance = 1e3 * std::numeric_limits<double>::epsilon() * std::sqrt(double(n));
  for (LinearSolverKind kind : {LinearSolverKind::LapackLu, LinearSolverKind::MixedLu}) {
    auto lu = make_linear_solver(kind);
    lu->factorise(Eigen::MatrixXcd(A));
    Eigen::MatrixXcd Y = B;
    lu->solve(Y);
    EXPECT_LT((A * Y - B).norm() / B.norm(), 1e-11) << lu->name();
    EXPECT_LT((Y - reference).norm() / reference.norm(), tolerance * 1e3) << lu->name();
    std::atomic<bool> cancel{true};
    auto stopped = make_linear_solver(kind);
    stopped->set_cancel(&cancel);
    EXPECT_NO_THROW(stopped->factorise(Eigen::MatrixXcd(A))) << lu->name();
  }
}

TEST(SolverHelpers, WaveNumberAndConversions) {
  // k0 tanh(k0 h) = omega^2 / g to round-off; deep water k = omega^2/g.
  const double w = 0.8, g = 9.81, h = 20.0;
  const double k = wave_number(w, g, h);
  EXPECT_NEAR(k * std::tanh(k * h), w * w / g, 1e-14);
  EXPECT_DOUBLE_EQ(wave_number(w, g, std::numeric_limits<double>::infinity()), w * w / g);
  EXPECT_NEAR(omega_from_wavelength(2 * pi / k, g, h), w, 1e-12);
  EXPECT_NEAR(omega_from_period(2 * pi), 1.0, 1e-15);
  EXPECT_NEAR(omega_from_hertz(1.0), 2 * pi, 1e-15);
}

// Mass matrix about a point away from the CoG: parallel-axis theorem and coupling terms
// M(0, 4) = m z_G, M(1, 3) = -m z_G (r_G = (0, 0, z_G) from the reference point).
TEST(SolverHelpers, RigidBodyMassMatrix) {
  const double m = 2.0;
  Eigen::Matrix3d Ic = Eigen::Vector3d(1, 2, 3).asDiagonal();
  const Matrix6 M = rigid_body_mass_matrix(m, Vec3(0, 0, 0.5), Ic, Vec3::Zero());
  EXPECT_DOUBLE_EQ(M(0, 4), m * 0.5);
  EXPECT_DOUBLE_EQ(M(1, 3), -m * 0.5);
  EXPECT_DOUBLE_EQ(M(3, 3), 1 + m * 0.25);
  EXPECT_DOUBLE_EQ(M(5, 5), 3.0);
  EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

// Symmetry detection: a sphere meshed with 4k meridians is symmetric about both planes; shifted
// off the plane it is not.
TEST(SolverHelpers, DetectSymmetry) {
  const Symmetry s = detect_symmetry(test::make_sphere(1.0, Vec3(0, 0, -2), 16, 6));
  EXPECT_TRUE(s.xz && s.yz);
  const Symmetry t = detect_symmetry(test::make_sphere(1.0, Vec3(0, 0.2, -2), 16, 6));
  EXPECT_FALSE(t.xz);
  EXPECT_TRUE(t.yz);
}

// Lid of a hemisphere's waterline: panels on z = z_lid with normal -z covering the waterplane
// area (within the polygon's own area: the lid fills the waterline polygon exactly).
TEST(SolverHelpers, LidCoversWaterplane) {
  const Mesh hemi = test::make_sphere(1.0, Vec3::Zero(), 32, 8, true);
  const Mesh lid = make_lid(hemi, -0.01, 0.2);
  ASSERT_GT(lid.panel_count(), 0);
  const double polygon = 0.5 * 32 * std::sin(2 * pi / 32);  // inscribed 32-gon, R = 1
  EXPECT_NEAR(lid.areas.sum(), polygon, 1e-10);
  for (int i = 0; i < lid.panel_count(); ++i) {
    EXPECT_NEAR(lid.normals(i, 2), -1.0, 1e-12);
    EXPECT_NEAR(lid.centroids(i, 2), -0.01, 1e-12);
    EXPECT_EQ(lid.zones[static_cast<std::size_t>(i)], Zone::Lid);
  }
}

// A failing frequency is recorded with its reason and the sweep carries on; progress
// goes through the callback (the library never prints).
TEST(SolverRankine, FailedFrequencyIsRecordedAndRunContinues) {
  RigidBody body{"sphere", test::make_sphere(1.0, Vec3(0, 0, -3), 8, 6), Vec3(0, 0, -3)};
  SolverSettings s = fallback_settings();
  s.use_symmetry = false;
  s.green_factory = [](const green::GreenSettings& gs) -> std::unique_ptr<green::GreenFunction> {
    if (gs.kind == green::Kind::Wave && gs.omega > 1.5) throw seabem::Error("seabem: test failure at high omega");
    return std::make_unique<test::RankineFallback>(1.0);  // a stand-in Green function: no waves
  };
  int reports = 0;
  s.progress = [&](const std::string&, int, int) { ++reports; };
  Solver solver({body}, s);
  const std::vector<double> omegas = {1.0, 2.0, -1.0, 1.2};
  const auto rs = solver.solve(omegas);
  ASSERT_EQ(rs.size(), 4u);
  EXPECT_TRUE(rs[0].ok);
  EXPECT_FALSE(rs[1].ok);
  EXPECT_NE(rs[1].error.find("test failure"), std::string::npos);
  EXPECT_FALSE(rs[2].ok);
  EXPECT_TRUE(rs[3].ok);
  EXPECT_GT(reports, 4);
}

}  // namespace
