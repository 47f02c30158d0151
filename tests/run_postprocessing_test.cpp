// SPDX-License-Identifier: GPL-3.0-or-later
// Run level (apps/run.cpp): post-processing cards never change the hydrodynamic and motion files;
// the loads balance over the whole body to the quadrature of the load model; SYMM xz solves two
// symmetry classes with the coefficients of SYMM none; LIMS; multi-body DOF names; FSCO PANEL.
// Free-floating box barge L 10 x B 2 x T 1 m (396 panels), CoG (0, 0, -0.5), kxx 0.7, kyy = kzz
// 2.5 m, in equilibrium (mass = rho V, CoG over the centre of buoyancy).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <Eigen/LU>

#include <map>
#include <numbers>
#include <regex>
#include <sstream>

#include "bodies.hpp"
#include "database.hpp"
#include "mass_correction.hpp"
#include "motion_system.hpp"
#include "run_test_support.hpp"
#include "sectional_loads.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/json_matrix.hpp"
#include "seabem/core/dofs.hpp"

namespace seabem::test {
namespace {

std::filesystem::path box_mesh(const std::filesystem::path& dir, int resolution = 3) {
  HullSpec s;
  s.kind = HullKind::Box;
  s.length = 10.0;
  s.breadth = 2.0;
  s.draft = 1.0;
  s.resolution = resolution;
  return write_hull(s, dir, "box" + std::to_string(resolution));
}

app::RunConfig box_config(const std::filesystem::path& dir, const std::string& out, std::vector<double> headings) {
  auto cfg = make_config(dir, box_mesh(dir), Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d(0.7, 2.5, 2.5),
                         {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}, std::move(headings));
  cfg.output_dir = dir / out;
  return cfg;
}

/// Every post-processing card of the deck: cuts, a mass distribution, sea states, points.
void add_post_processing(app::RunConfig& cfg) {
  cfg.cuts = {{app::CutSpec::Kind::Fraction, 0.25, 0},
              {app::CutSpec::Kind::Fraction, 0.5, 0},
              {app::CutSpec::Kind::Metres, 2.0, 0},
              {app::CutSpec::Kind::Centreplane, 0.0, 0}};
  cfg.distribution_cuts = 4;
  app::SeaStateSpec s;
  s.kind = "BRET";
  s.hs = 1.0;
  s.period = 5.0;
  cfg.sea_states = {s};
  cfg.points = {{"bow", Eigen::Vector3d(5, 0, 1)}};
  cfg.duration_hours = 1;
  cfg.spreading_s = 1;
}

/// "x % of the largest sectional force, y % of the largest moment" of loads.csv's header, as fractions.
std::pair<double, double> residual_of(const std::filesystem::path& loads_csv) {
  const std::string text = io::read_file(loads_csv);
  std::smatch m;
  const std::regex re("whole-body check[^:]*: ([0-9.eE+-]+) % of the largest sectional force, ([0-9.eE+-]+) % of");
  if (!std::regex_search(text, m, re)) return {-1, -1};
  return {std::stod(m[1]) / 100, std::stod(m[2]) / 100};
}

// Adding CUTS (with the default or a PMAS/MDIS mass distribution), SEAS, POIN, DURA, SPRD leaves
// the hydrodynamic and motion files byte-identical, headers included (the motions use the deck's M
// and C whatever the load model's mass distribution; an oblique sea, where the earlier replacement
// of M and C by the load model's changed rao.csv by 13-16 %).
TEST(RunPostProcessing, CardsLeaveMotionFilesByteIdentical) {
  const auto dir = fresh_dir("postproc");
  auto plain = box_config(dir, "plain", {180.0, 135.0, 90.0});
  ASSERT_EQ(app::run_config(plain, quiet_options()), 0);
  auto post = box_config(dir, "post", {180.0, 135.0, 90.0});
  add_post_processing(post);
  ASSERT_EQ(app::run_config(post, quiet_options()), 0);
  auto pmas = box_config(dir, "pmas", {180.0, 135.0, 90.0});
  add_post_processing(pmas);
  pmas.lumped_masses = {{5000, Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(100, 200, 200)}};
  pmas.mass_strips = {{-5, 5, 1500, 0, -0.5, 0.3, 0.3}};
  ASSERT_EQ(app::run_config(pmas, quiet_options()), 0);
  ASSERT_TRUE(std::filesystem::exists(post.output_dir / "loads.csv"));
  ASSERT_TRUE(std::filesystem::exists(post.output_dir / "statistics.csv"));
  for (const char* f : {"rao.csv", "coefficients.csv", "excitation.csv", "rao_nondimensional.csv", "test.1", "test.3",
                        "test.4", "test.hst", "hydrostatics.json"}) {
    const std::string a = io::read_file(plain.output_dir / f);
    EXPECT_EQ(a, io::read_file(post.output_dir / f)) << f << ": CUTS, SEAS, POIN changed it";
    EXPECT_EQ(a, io::read_file(pmas.output_dir / f)) << f << ": PMAS/MDIS changed it";
  }
  // summary.json: identical but for its "warnings", which list the post-processing's own warnings too.
  const auto summary = [](const app::RunConfig& c) {
    nlohmann::json j = nlohmann::json::parse(io::read_file(c.output_dir / "summary.json"));
    j.erase("warnings");
    return j.dump(2);
  };
  EXPECT_EQ(summary(plain), summary(post)) << "summary.json: CUTS, SEAS, POIN changed it";
  EXPECT_EQ(summary(plain), summary(pmas)) << "summary.json: PMAS/MDIS changed it";
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// The whole-body load (the load model's equation-of-motion residual) of the barge in equilibrium
// balances to rounding: the distribution has the deck's mass, CoG and inertia, and the load model
// integrates the hydrostatic pressure exactly, so its restoring terms are the motions' C from
// compute_hydrostatics (docs/loads.md): measured 1.8e-14 of the largest force and 1.8e-14 of the
// largest moment for 396 panels (the moments were 3.5 % with the centroid rule for the hydrostatic
// pressure). Tolerances 1e-10 and 1e-9; a distribution 1 % too heavy (9 % in force), or with a
// pitch inertia 10 % too large (55 % in moment), exceeds them by far (checked here, so that the test
// catches a wrong mass).
TEST(RunPostProcessing, WholeBodyResidualOfTheBargeInEquilibrium) {
  const auto dir = fresh_dir("residual");
  auto cfg = box_config(dir, "out", {180.0, 135.0, 90.0});
  cfg.cuts = {{app::CutSpec::Kind::Fraction, 0.25, 0}, {app::CutSpec::Kind::Fraction, 0.5, 0}};
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const auto [force, moment] = residual_of(cfg.output_dir / "loads.csv");
  std::cout << "whole-body residual: " << force << " of the largest sectional force, " << moment
            << " of the largest moment\n";
  EXPECT_GE(force, 0);
  EXPECT_LT(force, 1e-10);
  EXPECT_LT(moment, 1e-9);

  // The same stages by hand, with a wrong distribution (not corrected).
  const app::PreparedBodies bodies = app::prepare_bodies(cfg);
  const std::vector<double> omegas = app::frequencies_rad_s(cfg, bodies.reference_length);
  const solver::Solver solver = app::make_solver(cfg, bodies, omegas, true);
  const app::FrequencyDatabase db = app::solve_database(cfg, solver, omegas, quiet_options(/*resume=*/true), {});
  const app::MotionSystem system = app::motion_system(cfg, bodies, db);
  const app::WavePairs pairs = app::wave_pairs(cfg, db, bodies.reference_length);
  const app::Motions motions = app::solve_motions(pairs, system, pairs.frequencies, cfg.headings_deg.size());
  const app::PreparedBody& b = bodies.bodies.front();
  const auto right = app::loads_mass(cfg, b, solver.hull_mesh(), {});  // one body: all the panels
  const auto again = app::evaluate_sectional_loads(cfg, b, solver, pairs, motions, system, right.distribution);
  EXPECT_LT(again.residual_force, 1e-10);
  EXPECT_NEAR(again.residual_moment, moment, 2e-3 * moment + 1e-15);  // the header has 3 digits
  EXPECT_LT(again.residual_moment, 1e-9);
  auto heavy = right.distribution;
  for (auto& s : heavy.strips) s.mass_per_metre *= 1.01;
  const auto wrong_mass = app::evaluate_sectional_loads(cfg, b, solver, pairs, motions, system, heavy);
  Eigen::Matrix3d larger = b.inertia;  // Iyy 10 % larger: a longer spread along x (Izz too)
  larger(1, 1) += 0.1 * b.inertia(1, 1);
  larger(2, 2) += 0.1 * b.inertia(1, 1);
  const auto longer = app::correct_mass_distribution(right.distribution, {b.mass, b.cog, larger});
  const auto wrong_inertia = app::evaluate_sectional_loads(cfg, b, solver, pairs, motions, system, longer.distribution);
  std::cout << "1 % too heavy: " << wrong_mass.residual_force << ", " << wrong_mass.residual_moment
            << "; pitch inertia 10 % too large: " << wrong_inertia.residual_force << ", "
            << wrong_inertia.residual_moment << "\n";
  EXPECT_GT(wrong_mass.residual_force, 1e-3);
  EXPECT_GT(wrong_inertia.residual_moment, 0.06);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// External damping and stiffness (FIDP, FIDP ROLL, FISK) act on the whole body: the load model
// spreads their force over the parts like the inertia (docs/loads.md), so the whole-body residual
// stays at rounding (it was the external force itself: up to 100 % of the largest sectional load),
// and the aft half carries the heave force its mass needs in the acceleration field M^-1 F_ext
// (half the heave force plus the pitch moment's share). Tolerances as in
// the test above; the external share must be a real part of the load (> 1 %), so the test can fail.
TEST(RunPostProcessing, ExternalDampingAndStiffnessSpreadLikeTheInertia) {
  const auto dir = fresh_dir("external");
  auto cfg = box_config(dir, "out", {180.0, 135.0, 90.0});
  cfg.cuts = {{app::CutSpec::Kind::Fraction, 0.5, 0}};
  app::BodySpec& body = cfg.bodies.front();
  body.roll_damping_fraction = 0.1;
  body.extra_damping(2, 2) = 2e5;
  body.extra_damping(4, 2) = body.extra_damping(2, 4) = 1e5;
  body.extra_stiffness(2, 2) = 5e4;
  body.extra_stiffness(0, 0) = 2e4;  // a soft surge mooring
  const app::PreparedBodies bodies = app::prepare_bodies(cfg);
  const std::vector<double> omegas = app::frequencies_rad_s(cfg, bodies.reference_length);
  const solver::Solver solver = app::make_solver(cfg, bodies, omegas, true);
  const app::FrequencyDatabase db = app::solve_database(cfg, solver, omegas, quiet_options(), {});
  const app::MotionSystem system = app::motion_system(cfg, bodies, db);
  const app::WavePairs pairs = app::wave_pairs(cfg, db, bodies.reference_length);
  const app::Motions motions = app::solve_motions(pairs, system, pairs.frequencies, cfg.headings_deg.size());
  const auto loads = app::sectional_loads(cfg, bodies, solver, pairs, motions, system);
  ASSERT_TRUE(loads.has_value());
  std::cout << "whole-body residual with FIDP/FISK: " << loads->residual_force << ", " << loads->residual_moment
            << "\n";
  EXPECT_LT(loads->residual_force, 1e-10);
  EXPECT_LT(loads->residual_moment, 1e-9);
  double external = 0, total = 0, worst_share = 0;
  for (std::size_t f = 0; f < loads->frequencies.size(); ++f) {
    const auto& cl = loads->frequencies[f].cuts.front();
    external = std::max(external, cl.external.cwiseAbs().maxCoeff());
    total = std::max(total, cl.load.cwiseAbs().maxCoeff());
    // Heave force of the external terms on the whole body at this frequency, head seas (row 0).
    const auto& p = pairs.pairs[f * cfg.headings_deg.size()];
    const Eigen::RowVectorXcd fe =
        app::external_force(system, p.omega, motions.pair_rao[f * cfg.headings_deg.size()], 0);
    // The part's share: its mass times the rigid-body acceleration field a = M^-1 F_ext at its CoG,
    // m_P (a + alpha x (r_P - r_G)); z: alpha_x d_y - alpha_y d_x.
    const Eigen::VectorXcd a = system.mass.lu().solve(fe.transpose().eval());
    const Eigen::Vector3d d = cl.part_mass.cog - bodies.bodies.front().cog;
    const std::complex<double> expected = cl.part_mass.mass * (a(2) + a(3) * d.y() - a(4) * d.x());
    worst_share = std::max(worst_share, std::abs(cl.external(0, 2) - expected) / std::abs(fe(2)));
  }
  std::cout << "largest external share " << external << " of the largest load " << total
            << "; heave share against m_P (a + alpha x r): " << worst_share << "\n";
  EXPECT_GT(external, 0.01 * total);
  EXPECT_LT(worst_share, 1e-9);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

/// statistics.csv rows as maps column -> cell.
std::vector<std::map<std::string, std::string>> statistics_rows(const std::filesystem::path& csv) {
  std::vector<std::map<std::string, std::string>> out;
  std::istringstream in(io::read_file(csv));
  std::vector<std::string> columns;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (columns.empty()) {
      columns = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < columns.size() && i < cells.size(); ++i) row[columns[i]] = cells[i];
    out.push_back(std::move(row));
  }
  return out;
}

// FIDP QROLL: for every sea state, heading and crest the statistics use B44_eq = B44_ext +
// sqrt(8/pi) b2 sigma_rolldot with sigma_rolldot that of the row's own roll rate in statistics.csv
// (the fixed point, to 1e-3); roll drops in beam seas, heave is unchanged there (decoupled from roll
// on the symmetric barge, 1e-9) and rao.csv stays the linear one (byte-identical). The physics of
// the linearisation is checked against a time-domain simulation in spectra_test.
TEST(RunPostProcessing, QuadraticRollDampingLinearisedPerSeaState) {
  const auto dir = fresh_dir("qroll");
  auto linear = box_config(dir, "linear", {0.0, 45.0, 90.0, 135.0, 180.0});
  add_post_processing(linear);
  linear.bodies.front().roll_damping_fraction = 0.02;
  auto quadratic = linear;
  quadratic.output_dir = dir / "quadratic";
  const double b2 = 5e4;
  quadratic.bodies.front().quadratic_roll_damping = b2;
  ASSERT_EQ(app::run_config(linear, quiet_options()), 0);
  ASSERT_EQ(app::run_config(quadratic, quiet_options()), 0);
  EXPECT_EQ(io::read_file(linear.output_dir / "rao.csv"), io::read_file(quadratic.output_dir / "rao.csv"));
  const auto summary = nlohmann::json::parse(io::read_file(quadratic.output_dir / "summary.json"));
  ASSERT_TRUE(summary.contains("roll_damping_linearised"));
  const auto lin_rows = statistics_rows(linear.output_dir / "statistics.csv");
  const auto q_rows = statistics_rows(quadratic.output_dir / "statistics.csv");
  ASSERT_EQ(lin_rows.size(), q_rows.size());
  // B44_ext of the linear run: FIDP ROLL 0.02 of critical, from summary.json's damping source.
  const auto find = [](const auto& rows, const std::string& heading, const std::string& crest,
                       const std::string& quantity, const std::string& dof) {
    for (const auto& r : rows)
      if (r.at("heading_deg") == heading && r.at("crest") == crest && r.at("quantity") == quantity &&
          r.at("component") == dof)
        return r;
    ADD_FAILURE() << "no row " << heading << " " << crest << " " << quantity << " " << dof;
    return std::map<std::string, std::string>{};
  };
  int checked = 0;
  double b_ext = -1;
  for (const auto& lin : summary.at("roll_damping_linearised")) {
    const std::string heading = io::CsvTable::num(lin.at("heading_deg").get<double>());
    const std::string crest = lin.at("crest").get<std::string>();
    const double b_eq = lin.at("b44_eq_n_m_s_per_rad").at(0).get<double>();
    const auto rate = find(q_rows, heading, crest, "velocity", "Roll");
    const double sigma = std::sqrt(std::stod(rate.at("m0"))) * std::numbers::pi / 180;
    EXPECT_NEAR(lin.at("sigma_roll_rate_rad_s").at(0).get<double>(), sigma, 1e-6 * sigma);
    const double b1 = b_eq - std::sqrt(8 / std::numbers::pi) * b2 * lin.at("sigma_roll_rate_rad_s").at(0).get<double>();
    if (b_ext < 0) b_ext = b1;  // the first case's: every case has the same linear part, the fixed point to 1e-3
    EXPECT_NEAR(b1, b_ext, 1e-3 * b_eq);
    EXPECT_TRUE(lin.at("converged").get<bool>());
    const double lin_roll = std::stod(find(lin_rows, heading, crest, "motion", "Roll").at("significant_amplitude"));
    const double q_roll = std::stod(find(q_rows, heading, crest, "motion", "Roll").at("significant_amplitude"));
    std::cout << heading << " " << crest << ": B44_eq " << b_eq << " (B44_ext " << b1 << "), sigma roll rate " << sigma
              << " rad/s, roll significant " << lin_roll << " -> " << q_roll << " deg\n";
    EXPECT_LE(q_roll, lin_roll + 1e-12);
    if (lin_roll > 0.1) {
      EXPECT_LT(q_roll, lin_roll);
    }
    if (heading == "90" && crest == "long") {
      EXPECT_LT(q_roll, 0.95 * lin_roll);  // a real change where roll is large
      const double lin_heave = std::stod(find(lin_rows, heading, crest, "motion", "Heave").at("significant_amplitude"));
      const double q_heave = std::stod(find(q_rows, heading, crest, "motion", "Heave").at("significant_amplitude"));
      EXPECT_NEAR(q_heave, lin_heave, 1e-9 * lin_heave);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 10);  // 5 headings x long and short crests
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// SYMM xz: the solver uses the plane y = 0 only (2 symmetry classes; SYMM none: 1) and gives the
// coefficients of the full solve, 1e-6 of the largest entry of each frequency, and its excitation
// to 1e-5 (measured 3e-6: the mixed-precision LU of systems of other sizes).
TEST(RunPostProcessing, SymmXzSolvesTwoClassesWithTheCoefficientsOfSymmNone) {
  const auto dir = fresh_dir("symm");
  auto none = box_config(dir, "none", {180.0, 135.0});
  none.symmetry = "none";
  ASSERT_EQ(app::run_config(none, quiet_options()), 0);
  auto xz = box_config(dir, "xz", {180.0, 135.0});
  xz.symmetry = "xz";
  ASSERT_EQ(app::run_config(xz, quiet_options()), 0);
  EXPECT_EQ(read_json(none.output_dir / "summary.json").at("solver").at("symmetry_classes").get<int>(), 1);
  EXPECT_EQ(read_json(xz.output_dir / "summary.json").at("solver").at("symmetry_classes").get<int>(), 2);
  for (const auto& [file, columns, tol] : std::vector<std::tuple<std::string, std::vector<std::string>, double>>{
           {"coefficients.csv", {"added_mass", "damping"}, 1e-6}, {"excitation.csv", {"re", "im"}, 1e-5}}) {
    const Table a = read_csv(none.output_dir / file), b = read_csv(xz.output_dir / file);
    ASSERT_EQ(a.rows.size(), b.rows.size()) << file;
    ASSERT_GT(a.rows.size(), 0u);
    for (const auto& c : columns) {
      std::map<double, double> scale;  // largest |entry| per frequency
      for (std::size_t r = 0; r < a.rows.size(); ++r)
        scale[a.number(r, "omega")] = std::max(scale[a.number(r, "omega")], std::abs(a.number(r, c)));
      for (std::size_t r = 0; r < a.rows.size(); ++r)
        EXPECT_NEAR(b.number(r, c), a.number(r, c), tol * scale[a.number(r, "omega")])
            << file << " row " << r << " " << c;
    }
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

/// The periods of the .1 file's lines (first column).
std::set<double> wamit_periods(const std::filesystem::path& p) {
  std::istringstream in(io::read_file(p));
  std::set<double> out;
  for (std::string line; std::getline(in, line);) out.insert(std::stod(line));
  return out;
}

// LIMS: the added-mass limits omega -> 0 (WAMIT PER = -1) and omega -> inf (PER = 0) are solved and
// written by default and neither solved nor written when switched off.
TEST(RunPostProcessing, LimitsAreSkippedAndOmittedWhenSwitchedOff) {
  const auto dir = fresh_dir("lims");
  auto on = box_config(dir, "on", {180.0});
  ASSERT_EQ(app::run_config(on, quiet_options()), 0);
  auto off = box_config(dir, "off", {180.0});
  off.zero_frequency_limit = off.infinite_frequency_limit = false;
  ASSERT_EQ(app::run_config(off, quiet_options()), 0);
  const auto with = wamit_periods(on.output_dir / "test.1"), without = wamit_periods(off.output_dir / "test.1");
  EXPECT_TRUE(with.count(-1.0) && with.count(0.0));
  EXPECT_FALSE(without.count(-1.0) || without.count(0.0));
  EXPECT_EQ(with.size(), without.size() + 2);
  const auto limits = read_json(off.output_dir / "summary.json").at("added_mass_limits");
  EXPECT_FALSE(limits.at("zero_frequency").get<bool>());
  EXPECT_FALSE(limits.at("infinite_frequency").get<bool>());
  auto inf_only = box_config(dir, "inf", {180.0});
  inf_only.zero_frequency_limit = false;
  ASSERT_EQ(app::run_config(inf_only, quiet_options()), 0);
  const auto one = wamit_periods(inf_only.output_dir / "test.1");
  EXPECT_TRUE(one.count(0.0) && !one.count(-1.0));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// Two bodies: every DOF column says <body>__<motion> (docs/conventions.md), in DOF order, in
// rao.csv, coefficients.csv and summary.json; statistics.csv says "<body> CoG" and the motion.
TEST(RunPostProcessing, MultiBodyDofNamesUseTheDoubleUnderscore) {
  const auto dir = fresh_dir("twobody");
  auto cfg = make_config(dir, box_mesh(dir, 2), Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d(0.7, 2.5, 2.5), {1.0, 2.0},
                         {180.0});
  cfg.bodies[0].name = "port";
  cfg.bodies.push_back(cfg.bodies[0]);
  cfg.bodies[1].name = "stbd";
  cfg.bodies[0].meshes[0].translation = Eigen::Vector3d(0, 3, 0);
  cfg.bodies[0].cog = Eigen::Vector3d(0, 3, -0.5);
  cfg.bodies[1].meshes[0].translation = Eigen::Vector3d(0, -3, 0);
  cfg.bodies[1].cog = Eigen::Vector3d(0, -3, -0.5);
  app::SeaStateSpec s;
  s.kind = "BRET";
  s.hs = 1.0;
  s.period = 5.0;
  cfg.sea_states = {s};
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const char* motions[] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  std::vector<std::string> expected;
  for (const char* body : {"port", "stbd"})
    for (const char* m : motions) expected.push_back(std::string(body) + "__" + m);
  const Table rao = read_csv(cfg.output_dir / "rao.csv");
  ASSERT_EQ(rao.rows.size(), 2u * 12u);
  for (std::size_t r = 0; r < 12; ++r) EXPECT_EQ(rao.text(r, "dof"), expected[r]);
  const Table coef = read_csv(cfg.output_dir / "coefficients.csv");
  EXPECT_EQ(coef.text(13, "dof_i"), "port__Sway");
  EXPECT_EQ(coef.text(13, "dof_j"), "port__Sway");
  EXPECT_EQ(coef.text(143, "dof_j"), "stbd__Yaw");
  const auto dofs = read_json(cfg.output_dir / "summary.json").at("dofs");
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(dofs.at(i).at("dof").get<std::string>(), expected[i]);
  const Table st = read_csv(cfg.output_dir / "statistics.csv");
  bool found = false;
  for (std::size_t r = 0; r < st.rows.size(); ++r)
    found = found || (st.text(r, "location") == "stbd CoG" && st.text(r, "component") == "Heave");
  EXPECT_TRUE(found);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

/// Index of a one-body DOF name ("Surge" .. "Yaw").
int dof_index(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kDofNames[static_cast<std::size_t>(i)]) return i;
  throw std::runtime_error("unknown DOF " + name);
}

// FSCO PANEL (the default) at 5 m/s in head and following seas (omega_e < 0 at omega = 2.5 rad/s):
// rao.csv keeps the signed omega - k U cos(beta), differs from FSCO NONE, and each of its RAOs solves
// the equation of motion at that signed omega_e with the A, B of coefficients.csv, the F of
// excitation.csv (both per (omega, heading) with forward_speed and encounter_omega) and the M, C of
// summary.json (1e-6): the tables describe one motion.
TEST(RunPostProcessing, PanelMethodTablesDescribeOneMotion) {
  const auto dir = fresh_dir("panel");
  auto cfg = make_config(dir, box_mesh(dir, 2), Eigen::Vector3d(0, 0, -0.5), Eigen::Vector3d(0.7, 2.5, 2.5),
                         {1.0, 1.5, 2.0, 2.5}, {180.0, 0.0});
  cfg.speed = 5.0;
  cfg.output_dir = dir / "panel";
  ASSERT_EQ(cfg.speed_method, app::RunConfig::SpeedMethod::Panel);
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  cfg.speed_method = app::RunConfig::SpeedMethod::None;
  cfg.output_dir = dir / "none";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  EXPECT_NE(data_rows(dir / "panel" / "rao.csv"), data_rows(dir / "none" / "rao.csv"));
  EXPECT_NE(io::read_file(dir / "panel" / "rao.csv").find("FSCO PANEL DIRECT"), std::string::npos);
  const nlohmann::json summary = read_json(dir / "panel" / "summary.json");
  EXPECT_EQ(summary.at("forward_speed_method").get<std::string>(), "PANEL DIRECT");
  EXPECT_TRUE(std::filesystem::exists(dir / "panel" / (cfg.job + ".nc")));  // Capytaine's forward-speed layout
  EXPECT_FALSE(std::filesystem::exists(dir / "panel" / (cfg.job + ".1")));  // WAMIT has no forward speed
  EXPECT_TRUE(std::filesystem::exists(dir / "none" / (cfg.job + ".1")));    // zero-speed database
  EXPECT_FALSE(std::filesystem::exists(dir / "none" / (cfg.job + ".4")));   // but not the RAOs at speed
  const Eigen::MatrixXd M = io::matrix_from_json(summary.at("motion_system").at("M").at("matrix"));
  const Eigen::MatrixXd C = io::matrix_from_json(summary.at("motion_system").at("C").at("matrix"));
  const Table rao = read_csv(dir / "panel" / "rao.csv"), coef = read_csv(dir / "panel" / "coefficients.csv");
  const Table exc = read_csv(dir / "panel" / "excitation.csv");
  const auto key = [](const Table& t, std::size_t r) {
    return std::make_pair(t.number(r, "omega"), t.number(r, "heading_deg"));
  };
  std::map<std::pair<double, double>, Eigen::MatrixXd> A, B;
  std::map<std::pair<double, double>, Eigen::VectorXcd> F;
  std::map<std::pair<double, double>, double> we;
  for (std::size_t r = 0; r < coef.rows.size(); ++r) {
    auto& a = A.try_emplace(key(coef, r), Eigen::MatrixXd::Zero(6, 6)).first->second;
    auto& b = B.try_emplace(key(coef, r), Eigen::MatrixXd::Zero(6, 6)).first->second;
    const int i = dof_index(coef.text(r, "dof_i")), j = dof_index(coef.text(r, "dof_j"));
    a(i, j) = coef.number(r, "added_mass");
    b(i, j) = coef.number(r, "damping");
    EXPECT_EQ(coef.number(r, "forward_speed"), 5.0);
  }
  for (std::size_t r = 0; r < exc.rows.size(); ++r) {
    auto& f = F.try_emplace(key(exc, r), Eigen::VectorXcd::Zero(6)).first->second;
    f(dof_index(exc.text(r, "dof"))) = {exc.number(r, "re"), exc.number(r, "im")};
    we[key(exc, r)] = exc.number(r, "encounter_omega");
  }
  bool negative = false;
  std::map<std::pair<double, double>, Eigen::VectorXcd> X;
  for (std::size_t r = 0; r < rao.rows.size(); ++r) {
    const double w = rao.number(r, "omega"), beta = rao.number(r, "heading_deg") * std::numbers::pi / 180;
    const double expected = encounter_frequency(w, w * w / 9.81, 5.0, beta);
    EXPECT_NEAR(rao.number(r, "omega_e"), expected, 1e-8 * std::abs(expected));
    EXPECT_NEAR(we.at(key(rao, r)), expected, 1e-8 * std::abs(expected));
    negative = negative || expected < 0;
    X.try_emplace(key(rao, r), Eigen::VectorXcd::Zero(6)).first->second(dof_index(rao.text(r, "dof"))) = {
        rao.number(r, "re"), rao.number(r, "im")};
  }
  EXPECT_TRUE(negative);
  ASSERT_EQ(X.size(), 7u);  // omega 2.0 in following seas: omega_e = -0.04, 2 % of omega, left out
  EXPECT_EQ(X.count({2.0, 0.0}), 0u);
  for (const auto& [k, x] : X) {
    const double w = we.at(k);
    const Eigen::MatrixXcd Z = (-w * w * (M + A.at(k))).cast<std::complex<double>>() -
                               std::complex<double>(0, w) * B.at(k).cast<std::complex<double>>() +
                               C.cast<std::complex<double>>();
    const Eigen::VectorXcd x_ref = Z.partialPivLu().solve(F.at(k));
    EXPECT_LT((x - x_ref).norm(), 1e-6 * x_ref.norm()) << "omega " << k.first << " heading " << k.second;
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// FSFL DOUBLEBODY at 2 m/s on the barge in equilibrium: the run states the steady flow, its motions
// differ from the uniform stream's, and its loads still balance over the whole body (round-off: the
// loads integrate the same pressures rho (i omega_e phi - U W . grad phi) as the motions).
TEST(RunPostProcessing, DoubleBodyFlowRunsAndItsLoadsBalance) {
  const auto dir = fresh_dir("doublebody");
  auto cfg = box_config(dir, "uniform", {180.0, 135.0});
  cfg.cuts = {{app::CutSpec::Kind::Fraction, 0.5, 0}};
  cfg.speed = 2.0;
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  cfg.steady_flow = app::RunConfig::SteadyFlow::DoubleBody;
  cfg.output_dir = dir / "doublebody";
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  EXPECT_NE(io::read_file(dir / "doublebody" / "rao.csv").find("double-body"), std::string::npos);
  EXPECT_NE(data_rows(dir / "doublebody" / "rao.csv"), data_rows(dir / "uniform" / "rao.csv"));
  const auto [force, moment] = residual_of(dir / "doublebody" / "loads.csv");
  EXPECT_LT(force, 1e-9);
  EXPECT_LT(moment, 1e-9);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

// MASS 40 % above the displacement: the hydrodynamic coefficients are written and the motions refused
// with the reason and the way out (exit code 2 from the CLI: InputError); HYDR ONLY stops there
// without an error; MCHK OFF solves the motions with the given mass.
TEST(RunPostProcessing, MassFarFromDisplacementStillGivesTheCoefficients) {
  const auto dir = fresh_dir("placeholder_mass");
  auto cfg = box_config(dir, "refused", {180.0});
  cfg.bodies.front().mass = 1.4 * 1025.0 * 10 * 2 * 1;  // box 10 x 2 x 1 m
  try {
    app::run_config(cfg, quiet_options());
    ADD_FAILURE() << "expected the motions to be refused";
  } catch (const seabem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("far from the displacement"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("HYDR ONLY"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::exists(cfg.output_dir / "coefficients.csv"));
  EXPECT_TRUE(std::filesystem::exists(cfg.output_dir / (cfg.job + ".1")));
  EXPECT_FALSE(std::filesystem::exists(cfg.output_dir / "rao.csv"));
  cfg.hydrodynamics_only = true;
  cfg.output_dir = dir / "hydro";
  EXPECT_EQ(app::run_config(cfg, quiet_options()), 0);
  EXPECT_TRUE(std::filesystem::exists(cfg.output_dir / "excitation.csv"));
  EXPECT_FALSE(std::filesystem::exists(cfg.output_dir / "rao.csv"));
  EXPECT_EQ(io::read_file(cfg.output_dir / "coefficients.csv"), io::read_file(dir / "refused" / "coefficients.csv"));
  cfg.hydrodynamics_only = false;
  cfg.mass_check = false;
  cfg.output_dir = dir / "intended";
  EXPECT_EQ(app::run_config(cfg, quiet_options()), 0);
  EXPECT_TRUE(std::filesystem::exists(cfg.output_dir / "rao.csv"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seabem::test
