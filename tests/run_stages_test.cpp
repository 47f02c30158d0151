// SPDX-License-Identifier: GPL-3.0-or-later
// The stages of `seabem run` one by one on made-up records: the (frequency, heading) pairs of each
// forward-speed method, the equation of motion of a pair (signed frequency), the natural
// frequencies, the ILID decision, and the correction of a mass distribution to the deck's mass
// properties.
#include <gtest/gtest.h>

#include <numbers>

#include "database.hpp"
#include "seabem/solver/stf.hpp"
#include "mass_correction.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "run_outputs.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/mesh/geometry.hpp"
#include "wave_pairs.hpp"

namespace seabem::test {
namespace {

using cd = std::complex<double>;

/// A database of three frequencies 1, 2, 3 rad/s (deep water, g = 9.81) of one body with made-up,
/// frequency-dependent coefficients and forces, two headings (180, 90 deg).
app::FrequencyDatabase made_up_database() {
  app::FrequencyDatabase db;
  for (double w : {1.0, 2.0, 3.0}) {
    solver::FrequencyResult r;
    r.omega = w;
    r.wavenumber = w * w / 9.81;
    r.ok = true;
    r.added_mass = Eigen::MatrixXd::Identity(6, 6) * 1000.0 * w;
    r.damping = Eigen::MatrixXd::Identity(6, 6) * 100.0 * w * w;
    r.added_mass(2, 4) = r.added_mass(4, 2) = 50.0 * w;
    r.damping(1, 3) = r.damping(3, 1) = 7.0 * w;
    r.froude_krylov = Eigen::MatrixXcd::Constant(2, 6, cd(1e3 * w, -2e2));
    r.diffraction = Eigen::MatrixXcd::Constant(2, 6, cd(-1e2, 3e2 * w));
    r.excitation = r.froude_krylov + r.diffraction;
    db.results.push_back(r);
  }
  return db;
}

app::RunConfig two_headings(double speed, app::RunConfig::SpeedMethod method) {
  app::RunConfig cfg;
  cfg.headings_deg = {180.0, 90.0};
  cfg.speed = speed;
  cfg.speed_method = method;
  return cfg;
}

// The ship overtaking the waves (FSCO NONE, following seas at 5 m/s: omega 3 rad/s meets
// omega_e = -1.59): the pair's equations are the time-reversed problem, so the motions it gives,
// Re{X exp(-i omega_e t)}, are those of the standard problem at |omega_e| driven by the conjugate
// force, Re{Y exp(-i |omega_e| t)} with X = conj(Y): the damping keeps opposing the velocity. With
// |omega_e| in the equations instead (the earlier approximation) the identity fails.
TEST(RunStages, OvertakingPairsAreTheTimeReversedProblem) {
  const auto db = made_up_database();
  app::RunConfig cfg = two_headings(5.0, app::RunConfig::SpeedMethod::None);
  cfg.headings_deg = {0.0};
  const auto pairs = app::wave_pairs(cfg, db, 10.0);
  const auto& p = pairs.pairs.back();
  ASSERT_EQ(db.results[p.frequency].omega, 3.0);
  ASSERT_LT(p.omega_e, 0.0);
  EXPECT_EQ(p.equation_omega, p.omega_e);
  const double w = std::abs(p.omega_e);
  EXPECT_NEAR(p.added_mass(0, 0), 1000.0 * w, 1e-9);  // A of |omega_e|
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(6, 6) * 5000.0, C = Eigen::MatrixXd::Identity(6, 6) * 2e4;
  const Eigen::RowVectorXcd x = solver::motion_response(p.equation_omega, p.added_mass, p.damping, p.excitation, M, C);
  const Eigen::RowVectorXcd y = solver::motion_response(w, p.added_mass, p.damping, p.excitation.conjugate(), M, C);
  EXPECT_LT((x - y.conjugate()).norm(), 1e-12 * x.norm());
  const Eigen::RowVectorXcd old = solver::motion_response(w, p.added_mass, p.damping, p.excitation, M, C);
  EXPECT_GT((x - old).norm(), 1e-3 * x.norm());
}

TEST(RunStages, PairMethodIsTheOneSwitch) {
  using M = app::RunConfig::SpeedMethod;
  for (const auto m : {M::Panel, M::Stf, M::None})
    EXPECT_EQ(app::pair_method(two_headings(0.0, m)), app::PairMethod::ZeroSpeed);
  EXPECT_EQ(app::pair_method(two_headings(1.0, M::Stf)), app::PairMethod::EncounterStf);
  EXPECT_EQ(app::pair_method(two_headings(1.0, M::None)), app::PairMethod::Encounter);
  EXPECT_EQ(app::pair_method(two_headings(1.0, M::Panel)), app::PairMethod::Panel);
}

// Zero speed: every pair carries its frequency's own A, B and F (bitwise), omega_e = omega.
TEST(RunStages, ZeroSpeedPairsAreTheFrequencysOwnSolution) {
  const auto db = made_up_database();
  const auto pairs = app::wave_pairs(two_headings(0.0, app::RunConfig::SpeedMethod::Panel), db, 10.0);
  ASSERT_EQ(pairs.pairs.size(), 6u);
  EXPECT_TRUE(pairs.header.empty());
  for (const auto& p : pairs.pairs) {
    const auto& r = db.results[p.frequency];
    EXPECT_EQ(p.omega_e, r.omega);
    EXPECT_EQ(p.equation_omega, r.omega);
    EXPECT_TRUE((p.added_mass.array() == r.added_mass.array()).all());
    EXPECT_TRUE((p.damping.array() == r.damping.array()).all());
    EXPECT_TRUE((p.excitation.array() == r.excitation.row(static_cast<Eigen::Index>(p.heading)).array()).all());
    EXPECT_EQ(p.panels, &r);
  }
}

// FSCO NONE at U = 1 m/s: omega_e = omega - k U cos(beta) (signed), A and B linear in omega at
// |omega_e| between the solved frequencies (clamped outside, with a warning), F at omega, the
// equations at the signed omega_e. STF: the same plus stf_correct_coefficients /
// stf_correct_diffraction at the signed omega_e.
TEST(RunStages, EncounterPairsInterpolateAtTheEncounterFrequency) {
  const auto db = made_up_database();
  const auto none = app::wave_pairs(two_headings(1.0, app::RunConfig::SpeedMethod::None), db, 10.0);
  const auto stf = app::wave_pairs(two_headings(1.0, app::RunConfig::SpeedMethod::Stf), db, 10.0);
  ASSERT_EQ(none.pairs.size(), 6u);
  ASSERT_EQ(none.header.size(), 1u);
  int outside = 0;
  for (std::size_t i = 0; i < none.pairs.size(); ++i) {
    const auto& p = none.pairs[i];
    const auto& r = db.results[p.frequency];
    const double we = encounter_frequency(r.omega, r.wavenumber, 1.0, p.heading_deg * std::numbers::pi / 180);
    EXPECT_EQ(p.omega_e, we);
    EXPECT_EQ(p.equation_omega, we);  // signed
    const double w = std::clamp(std::abs(we), 1.0, 3.0);
    EXPECT_NEAR(p.added_mass(0, 0), 1000.0 * w, 1e-9);
    EXPECT_NEAR(p.added_mass(2, 4), 50.0 * w, 1e-9);
    const double lo = std::floor(w), hi = std::min(lo + 1, 3.0), t = hi > lo ? (w - lo) / (hi - lo) : 0.0;
    EXPECT_NEAR(p.damping(0, 0), 100.0 * ((1 - t) * lo * lo + t * hi * hi), 1e-9);
    EXPECT_TRUE((p.excitation.array() == r.excitation.row(static_cast<Eigen::Index>(p.heading)).array()).all());
    outside += p.outside_solved_range ? 1 : 0;
    Eigen::MatrixXd A = p.added_mass, B = p.damping;
    solver::stf_correct_coefficients(A, B, 1.0, we);
    Eigen::MatrixXcd D = r.diffraction.row(static_cast<Eigen::Index>(p.heading));
    solver::stf_correct_diffraction(D, 1.0, we);
    EXPECT_TRUE(stf.pairs[i].added_mass.isApprox(A, 1e-14));
    EXPECT_TRUE(stf.pairs[i].damping.isApprox(B, 1e-14));
    EXPECT_TRUE(stf.pairs[i].excitation.isApprox(r.froude_krylov.row(static_cast<Eigen::Index>(p.heading)) + D, 1e-14));
  }
  EXPECT_EQ(outside, 1);  // head seas at 3 rad/s: omega_e = 3.92 > 3
  ASSERT_EQ(none.warnings.size(), 1u);
  EXPECT_NE(none.warnings[0].find("1 (frequency, heading) pairs"), std::string::npos) << none.warnings[0];
}

// A pair's RAO solves [-w^2 (M + A) - i w (B + B_ext) + C + C_ext] X = F with the pair's signed
// equation frequency w (the forward-speed panel solve's omega_e may be negative): residual 1e-12.
TEST(RunStages, PairRaoSolvesTheEquationWithTheSignedFrequency) {
  const auto db = made_up_database();
  auto pairs = app::wave_pairs(two_headings(0.0, app::RunConfig::SpeedMethod::Panel), db, 10.0);
  app::MotionSystem s;
  s.mass = Eigen::MatrixXd::Identity(6, 6) * 5000.0;
  s.mass(2, 4) = s.mass(4, 2) = 300.0;
  s.stiffness = Eigen::MatrixXd::Zero(6, 6);
  s.stiffness.diagonal() << 10, 10, 4e4, 3e4, 5e4, 10;
  s.external_damping = Eigen::MatrixXd::Identity(6, 6) * 20.0;
  s.external_stiffness = Eigen::MatrixXd::Identity(6, 6) * 5.0;
  for (double sign : {1.0, -1.0}) {
    app::WavePair p = pairs.pairs[3];
    p.equation_omega = sign * 1.7;
    const Eigen::RowVectorXcd X = app::pair_rao(p, s);
    const double w = p.equation_omega;
    const Eigen::MatrixXcd Z = (-w * w * (s.mass + p.added_mass)).cast<cd>() -
                               cd(0, w) * (p.damping + s.external_damping).cast<cd>() +
                               (s.stiffness + s.external_stiffness).cast<cd>();
    const Eigen::VectorXcd residual = Z * X.transpose() - p.excitation.transpose();
    EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * p.excitation.cwiseAbs().maxCoeff()) << "sign " << sign;
  }
  const auto m = app::solve_motions(pairs, s, db.results.size(), 2);
  ASSERT_EQ(m.pair_rao.size(), 6u);
  EXPECT_EQ(m.frequency_rao[1].row(1), m.pair_rao[3]);  // frequency 1, heading 1
}

// Natural frequency of a DOF with A = 1000 w (linear in w): root of C - w^2 (M + 1000 w) = 0.
TEST(RunStages, NaturalFrequencyIsTheRootWithInterpolatedAddedMass) {
  const auto db = made_up_database();
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(6, 6) * 2000.0, C = Eigen::MatrixXd::Zero(6, 6);
  C(2, 2) = 2000.0 * 4 + 1000.0 * 8;  // root at w = 2
  C(3, 3) = -1.0;                     // no restoring: no natural frequency
  const auto wn = app::natural_frequencies(M, C, db);
  EXPECT_NEAR(wn[2], 2.0, 1e-9);
  EXPECT_TRUE(std::isnan(wn[3]));
  EXPECT_TRUE(std::isnan(wn[0]));
}

// ILID: On and Off as given; AUTO turns the lid on when the highest frequency the run solves
// reaches 0.8 of the first irregular frequency (box barge 12 x 4 x 1 m: k = pi sqrt(1/144 + 1/16),
// omega_irr^2 = g k coth k, omega_irr = 3.46 rad/s): omega 1.0 -> off, 3.0 -> on; at 3 m/s in head seas
// (FSCO PANEL) omega 2.0 has omega_e = 3.22 rad/s -> on, although omega itself is below the threshold.
TEST(RunStages, LidChoiceFromTheFirstIrregularFrequency) {
  HullSpec spec;
  spec.kind = HullKind::Box;
  spec.length = 12;
  spec.breadth = 4;
  spec.draft = 1;
  spec.resolution = 3;
  app::PreparedBodies bodies;
  bodies.bodies.resize(1);
  bodies.bodies[0].wetted = generate_hull(spec);
  bodies.bodies[0].spec.name = "barge";
  app::RunConfig cfg;
  cfg.headings_deg = {180};
  cfg.lid = app::RunConfig::LidMode::On;
  EXPECT_TRUE(app::choose_lid(cfg, bodies, {1.0}).on);
  cfg.lid = app::RunConfig::LidMode::Off;
  EXPECT_FALSE(app::choose_lid(cfg, bodies, {3.0}).on);
  cfg.lid = app::RunConfig::LidMode::Auto;
  EXPECT_FALSE(app::choose_lid(cfg, bodies, {1.0}).on);
  const app::LidChoice on = app::choose_lid(cfg, bodies, {1.0, 3.0});
  EXPECT_TRUE(on.on);
  EXPECT_NE(on.reason.find("3.46"), std::string::npos) << on.reason;  // the estimate is stated
  EXPECT_FALSE(app::choose_lid(cfg, bodies, {2.0}).on);
  cfg.speed = 3.0;  // FSCO PANEL is the default
  EXPECT_TRUE(app::choose_lid(cfg, bodies, {2.0}).on);
  cfg.speed_method = app::RunConfig::SpeedMethod::Stf;  // solves at the wave frequencies
  EXPECT_FALSE(app::choose_lid(cfg, bodies, {2.0}).on);
}

// A distribution with the wrong mass, CoG and inertia (strips and lumped items) corrected to the
// target: mass, CoG and the whole inertia tensor, products included, exactly (1e-12 relative); a
// distribution that already matches is left as it is.
TEST(RunStages, MassDistributionCorrectedToTheDecksMassProperties) {
  loads::MassDistribution d;
  d.strips = {{-4, 0, 800, 0.1, -0.3, 0.4, 0.2}, {0, 5, 1000, -0.1, -0.2, 0.5, 0.3}};
  loads::LumpedMass l;
  l.mass = 900;
  l.position = Vec3(2, 0.5, 0.4);
  l.inertia = Eigen::Vector3d(50, 80, 90).asDiagonal();
  d.lumped = {l};
  loads::MassProperties target{9500.0, Vec3(0.3, 0.0, -0.1), Eigen::Matrix3d::Zero()};
  target.inertia.diagonal() << 9500 * 0.8, 9500 * 6.0, 9500 * 6.2;
  // Products of the tensor (-sum m x y ...): a ship's Ixz from machinery low aft and a deckhouse high
  // forward, and small Ixy, Iyz of an asymmetric layout.
  target.inertia(0, 2) = target.inertia(2, 0) = -0.05 * target.inertia(1, 1);
  target.inertia(0, 1) = target.inertia(1, 0) = 0.01 * target.inertia(0, 0);
  target.inertia(1, 2) = target.inertia(2, 1) = -0.02 * target.inertia(0, 0);
  const auto c = app::correct_mass_distribution(d, target);
  const auto p = loads::mass_properties(c.distribution);
  EXPECT_NEAR(p.mass, target.mass, 1e-12 * target.mass);
  EXPECT_LT((p.cog - target.cog).norm(), 1e-12);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p.inertia(i, j), target.inertia(i, j), 1e-12 * target.inertia.norm()) << i << j;
  EXPECT_NE(c.summary.find("masses x"), std::string::npos);
  EXPECT_NE(c.summary.find("products of inertia matched"), std::string::npos) << c.summary;
  for (const auto& st : c.distribution.strips) EXPECT_LT(st.x_begin, st.x_end);
  const auto same = app::correct_mass_distribution(c.distribution, p);
  EXPECT_NEAR(same.mass_scale, 1.0, 1e-14);
  EXPECT_LT((same.axis_scale - Eigen::Vector3d::Ones()).norm(), 1e-12);
  EXPECT_LT(same.shift.norm(), 1e-12);
}

// summary.json's "warnings": the run's warnings appended once each, in order; whatever an earlier
// stage put there (strings, objects, a single entry) is kept.
TEST(RunStages, SummaryWarningsAreAppendedOnceAndEarlierOnesKept) {
  nlohmann::json s;
  app::add_warnings(s, {"a", "b", "a"});
  EXPECT_EQ(s.at("warnings"), nlohmann::json::array({"a", "b"}));
  s["warnings"] = nlohmann::json::array({nlohmann::json{{"message", "mesh: x"}}, "b"});
  app::add_warnings(s, {"b", "c"});
  EXPECT_EQ(s.at("warnings"), nlohmann::json::array({nlohmann::json{{"message", "mesh: x"}}, "b", "c"}));
  s["warnings"] = "one";
  app::add_warnings(s, {"two"});
  EXPECT_EQ(s.at("warnings"), nlohmann::json::array({"one", "two"}));
}

}  // namespace
}  // namespace seabem::test
