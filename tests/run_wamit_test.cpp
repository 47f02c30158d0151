// SPDX-License-Identifier: GPL-3.0-or-later
// WAMIT runs as input (apps/wamit_input.cpp, docs/wamit_input.md) and the reference point of the
// reported results (REFP, apps/reference_point.cpp, docs/conventions.md).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "motion_system.hpp"
#include "reference_point.hpp"
#include "run_test_support.hpp"
#include "seabem/error.hpp"
#include "seabem/solver/solver.hpp"
#include "wamit_input.hpp"

namespace seabem {
namespace {

namespace fs = std::filesystem;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

/// The test's own cross-product matrix and rigid-body mass matrix about a point O, written from
/// the definitions (M = [m I, -m [r]x; m [r]x, I_G + m (|r|^2 I - r r^T)], r = cog - O).
Eigen::Matrix3d cross(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

/// a x b for a real a and complex b, without conjugation (Eigen's complex cross() conjugates).
Eigen::Vector3cd cross(const Eigen::Vector3d& a, const Eigen::Vector3cd& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}

Matrix6 mass_matrix_about(double m, const Eigen::Vector3d& r, const Eigen::Matrix3d& inertia_cog) {
  Matrix6 M = Matrix6::Zero();
  M.block<3, 3>(0, 0) = m * Eigen::Matrix3d::Identity();
  M.block<3, 3>(0, 3) = -m * cross(r);
  M.block<3, 3>(3, 0) = m * cross(r);
  M.block<3, 3>(3, 3) = inertia_cog + m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return M;
}

/// Numbers of a file (every blank-separated token that is a number), row by row.
std::vector<std::vector<double>> number_rows(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    std::vector<double> r;
    std::string w;
    while (s >> w) {
      std::istringstream ws(w);
      double v;
      if (ws >> v && ws.eof()) r.push_back(v);
    }
    if (!r.empty()) rows.push_back(r);
  }
  return rows;
}

/// Column c of two numeric files agree within rel_tol of the column's largest magnitude.
void expect_same_columns(const fs::path& a, const fs::path& b, std::vector<std::size_t> columns, double rel_tol) {
  const auto ra = number_rows(a), rb = number_rows(b);
  ASSERT_EQ(ra.size(), rb.size()) << a << " vs " << b;
  ASSERT_FALSE(ra.empty()) << a;
  for (std::size_t c : columns) {
    double scale = 0;
    for (const auto& r : ra)
      if (c < r.size()) scale = std::max(scale, std::abs(r[c]));
    for (std::size_t i = 0; i < ra.size(); ++i) {
      if (c >= ra[i].size()) continue;
      ASSERT_NEAR(ra[i].at(c), rb[i].at(c), rel_tol * scale) << a.filename() << " row " << i << " column " << c;
    }
  }
}

/// The two-body case: two 4 x 2 x 1 m boxes, body 2 at (8, 3, 0) turned 30 deg; each the same
/// rigid-body mass in its own axes (mass rho V = 8200 kg, CoG (0.1, 0, -0.2) from its origin).
struct TwoBody {
  fs::path dir;
  double m = 8200, ulen = 2.0, k_heave = 5000, yaw = 30;
  Eigen::Vector3d r{0.1, 0.0, -0.2}, origin_b{8.0, 3.0, 0.0};
  Eigen::Matrix3d inertia;  ///< about the CoG, body axes
  TwoBody() {
    inertia << m * 0.49, 0, 50, 0, m * 1.44, 0, 50, 0, m * 1.69;
    dir = test::test_temp_dir("run_wamit");
    HullSpec box;
    box.kind = HullKind::Box;
    box.length = 4, box.breadth = 2, box.draft = 1, box.resolution = 2;
    WriteOptions wo;
    wo.ulen = ulen;
    wo.gravity = 9.80665;
    for (const char* n : {"boxa", "boxb"}) write_mesh(generate_hull(box), dir / (std::string(n) + ".gdf"), wo);
  }
  std::string pot() const {
    return "two boxes -- test generator\n"
           " -1.0                 HBOT (infinite depth)\n"
           " 1 1                  IRAD IDIFF\n"
           " 5                    NPER\n"
           " -1.0 0.0 8.0 6.0\n"
           " 4.0                  PER (s): -1 zero frequency, 0 infinite frequency\n"
           " 3                    NBETA\n"
           " 0.0 90.0 180.0       BETA\n"
           " 2                    NBODY\n"
           " boxa.gdf\n"
           " 0.0 0.0 0.0 0.0      XBODY(1-4)\n"
           " 1 1 1 1 1 1          IMODE(1-6)\n"
           " boxb.gdf\n"
           " 8.0 3.0 0.0 30.0     XBODY(1-4)\n"
           " 1 1 1 1 1 1          IMODE(1-6)\n";
  }
  /// Form 2: EXMASS of both bodies (6 NBODY x 6 NBODY), EXSTIF: heave spring k at body 1's origin.
  std::string frc() const {
    const Matrix6 M = mass_matrix_about(m, r, inertia);
    std::string s = "two boxes -- form 2\n 1 0 1 1 0 0 0 0 0   IOPTN(1-9)\n 1025.0   RHO\n";
    s += fmt::format(" {} {} {} {} {} {}   XCG\n 1   IMASS\n", r.x(), r.y(), r.z(), r.x(), r.y(), r.z());
    for (int b = 0; b < 2; ++b)
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 12; ++j) s += fmt::format(" {:.17g}", j / 6 == b ? M(i, j % 6) : 0.0);
        s += "\n";
      }
    s += " 0   IDAMP\n 1   ISTIF\n";
    for (int i = 0; i < 12; ++i) {
      for (int j = 0; j < 12; ++j) s += fmt::format(" {:g}", i == 2 && j == 2 ? k_heave : 0.0);
      s += "\n";
    }
    return s + " 0   NBETAH\n 0   NFIELD\n";
  }
  /// The same run as a seabem deck: CoG and inertia of body 2 turned by the test itself, the heave
  /// spring moved from the origin to the CoG by hand (heave at O = heave + 0.1 pitch: C35 = 0.1 k).
  std::string deck() const {
    const Eigen::Matrix3d Q =
        Eigen::AngleAxisd(yaw * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d cog_b = origin_b + Q * r;
    const Eigen::Matrix3d Ib = Q * inertia * Q.transpose();
    const auto iner = [](const Eigen::Matrix3d& I) {
      return fmt::format("INER {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", I(0, 0), I(0, 1), I(0, 2), I(1, 1),
                         I(1, 2), I(2, 2));
    };
    std::string s = "JOB deck\nDENS 1025\nACCG 9.80665\nDPTH INF\nPERD 8 6 4\nDIRN 0 90 180\nLIMS BOTH\nILID OFF\n";
    s += fmt::format("ULEN {}\nOUTD deck_out\n", ulen);
    s += fmt::format("BODY boxa\nMESH boxa.gdf\nMASS {}\nCOG {} {} {}\n", m, r.x(), r.y(), r.z()) + iner(inertia);
    s += fmt::format("FISK 3 3 {}\nFISK 3 5 {}\nFISK 5 3 {}\nFISK 5 5 {}\nREFP 0 0 0\n", k_heave, 0.1 * k_heave,
                     0.1 * k_heave, 0.01 * k_heave);
    s += fmt::format("BODY boxb\nMESH boxb.gdf\nROTA 0 0 {}\nMOVE {} {} {}\nMASS {}\nCOG {:.17g} {:.17g} {:.17g}\n",
                     yaw, origin_b.x(), origin_b.y(), origin_b.z(), m, cog_b.x(), cog_b.y(), cog_b.z()) +
         iner(Ib);
    return s + fmt::format("REFP {} {} {} {}\n", origin_b.x(), origin_b.y(), origin_b.z(), yaw);
  }
};

TEST(WamitInput, TwoBodyPotFrcGiveTheEquivalentDecksResults) {
  TwoBody t;
  write_text(t.dir / "two.pot", t.pot());
  write_text(t.dir / "two.frc", t.frc());
  write_text(t.dir / "config.wam", " IALTFRC = 2   (form 2 of the .frc)\n IRR = 0\n ILOG = 1\n");
  write_text(t.dir / "equivalent.deck", t.deck());

  app::RunConfig w = app::read_wamit_run(t.dir / "two.pot");
  app::finish_config(w, true);
  ASSERT_EQ(w.bodies.size(), 2u);
  EXPECT_EQ(w.job, "two");
  EXPECT_EQ(w.bodies[1].name, "boxb");
  EXPECT_DOUBLE_EQ(w.wamit_ulen, 2.0);
  EXPECT_TRUE(w.zero_frequency_limit && w.infinite_frequency_limit);
  EXPECT_EQ(w.lid, app::RunConfig::LidMode::Off);
  ASSERT_EQ(app::run_config(w, test::quiet_options()), app::kExitOk);
  const app::RunConfig d = app::parse_deck(t.dir / "equivalent.deck");
  ASSERT_EQ(app::run_config(d, test::quiet_options()), app::kExitOk);

  // The same solve: the two routes differ only in how the mass properties are built (the EXMASS
  // decomposition versus the test's INER), i.e. by round-off; 1e-9 of each column's largest value.
  const fs::path a = w.output_dir, b = t.dir / "deck_out";
  expect_same_columns(a / "two.1", b / "deck.1", {3, 4}, 1e-9);
  expect_same_columns(a / "two.3", b / "deck.3", {5, 6}, 1e-9);
  expect_same_columns(a / "two.4", b / "deck.4", {5, 6}, 1e-9);
  expect_same_columns(a / "two.hst", b / "deck.hst", {2}, 1e-9);
  expect_same_columns(a / "coefficients.csv", b / "coefficients.csv", {4, 5}, 1e-9);
  expect_same_columns(a / "rao.csv", b / "rao.csv", {6, 7}, 1e-9);
  EXPECT_TRUE(fs::exists(a / "two.out"));

  // The deck card WAMI gives the same run, and later cards change it.
  write_text(t.dir / "wami.deck", "WAMI two.pot\nHYDR ONLY\nOUTD wami_out\n");
  const app::RunConfig k = app::parse_deck(t.dir / "wami.deck");
  ASSERT_EQ(k.bodies.size(), 2u);
  EXPECT_EQ(k.frequency_values, w.frequency_values);
  EXPECT_EQ(k.headings_deg, w.headings_deg);
  EXPECT_EQ(*k.bodies[1].reference_point, *w.bodies[1].reference_point);
  EXPECT_EQ(k.bodies[1].reference_yaw_deg, 30.0);
  EXPECT_NEAR(k.bodies[1].mass, t.m, 1e-9 * t.m);
  EXPECT_EQ(k.bodies[0].extra_stiffness, w.bodies[0].extra_stiffness);
  EXPECT_TRUE(k.hydrodynamics_only);
  EXPECT_EQ(k.output_dir, t.dir / "wami_out");
}

TEST(WamitInput, CouplingDampingBetweenBodiesReachesTheMotionSystem) {
  TwoBody t;
  std::string frc = t.frc();
  // IDAMP = 1 with a heave-heave coupling c between the bodies (a power take-off).
  const double c = 700;
  std::string damp = " 1   IDAMP\n";
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j) damp += fmt::format(" {:g}", (i == 2 && j == 8) || (i == 8 && j == 2) ? c : 0.0);
    damp += "\n";
  }
  frc.replace(frc.find(" 0   IDAMP\n"), std::string(" 0   IDAMP\n").size(), damp);
  write_text(t.dir / "two.pot", t.pot());
  write_text(t.dir / "two.frc", frc);
  write_text(t.dir / "config.wam", " IALTFRC = 2\n");
  const app::RunConfig w = app::read_wamit_run(t.dir / "two.pot");
  ASSERT_EQ(w.coupling_damping.rows(), 12);
  // Heave-heave at the origins is heave-heave at the CoGs plus the pitch/roll lever arms: the
  // heave-heave entry itself is unchanged (heave is unaffected by the yaw of body 2's axes).
  EXPECT_NEAR(w.coupling_damping(2, 8), c, 1e-9 * c);
  EXPECT_NEAR(w.coupling_damping(8, 2), c, 1e-9 * c);
  EXPECT_TRUE(w.bodies[0].extra_damping.isZero(0));
  // ... and is in the motion system's B_ext, added to the bodies' own (here zero) blocks.
  const app::PreparedBodies bodies = app::prepare_bodies(w);
  const app::MotionSystem system = app::motion_system(w, bodies, app::FrequencyDatabase{});
  EXPECT_NEAR(system.external_damping(2, 8), c, 1e-9 * c);
  EXPECT_NEAR(system.external_damping(8, 2), c, 1e-9 * c);
  EXPECT_NE(system.damping_source.find("WAMIT .frc"), std::string::npos) << system.damping_source;
}

// IMODE all 0 holds the body fixed (FIXD); some 0 stops before the motions (HYDR ONLY).
TEST(WamitInput, ImodeZeroFixesTheBodyOrStopsBeforeTheMotions) {
  TwoBody t;
  const std::string second = " 8.0 3.0 0.0 30.0     XBODY(1-4)\n 1 1 1 1 1 1";
  for (const char* modes : {" 0 0 0 0 0 0", " 1 1 1 0 0 1"}) {
    std::string pot = t.pot();
    pot.replace(pot.find(second), second.size(), std::string(" 8.0 3.0 0.0 30.0     XBODY(1-4)\n") + modes);
    write_text(t.dir / "two.pot", pot);
    write_text(t.dir / "two.frc", t.frc());
    write_text(t.dir / "config.wam", " IALTFRC = 2\n");
    const app::RunConfig w = app::read_wamit_run(t.dir / "two.pot");
    const bool all = std::string(modes) == " 0 0 0 0 0 0";
    EXPECT_FALSE(w.bodies[0].fixed) << modes;
    EXPECT_EQ(w.bodies[1].fixed, all) << modes;
    EXPECT_EQ(w.hydrodynamics_only, !all) << modes;
  }
}

TEST(WamitInput, UlenGravFnamesOneBodyFormAndIperin) {
  const fs::path dir = test::test_temp_dir("run_wamit");
  HullSpec box;
  box.kind = HullKind::Box;
  box.resolution = 2;
  WriteOptions wo;
  wo.ulen = 10;
  wo.gravity = 32.174;  // feet
  write_mesh(generate_hull(box), dir / "hull_ft.gdf", wo);
  // The one-body form (HBOT and XBODY on line 2, IMODE on line 4), its .gdf and .frc named by
  // fnames.wam; IPERIN = 3: infinite-depth wavenumbers K L (L = ULEN).
  write_text(dir / "fnames.wam", "run.cfg\nhull_ft.gdf\nrun.pot\nforces.frc\n");
  write_text(dir / "run.cfg", " IPERIN = 3\n IRR = 2\n");
  write_text(dir / "run.pot", "one body\n 100.0 1.0 0.0 0.0 0.0\n 1 1\n 1 1 1 1 1 1\n 2\n 1.0 4.0\n -1\n 0.0 45.0\n");
  write_text(dir / "forces.frc",
             "feet\n 1 0 1 0 0 0 0 0 0\n 1.9905\n 0 0 -0.1\n 0.5 0 0\n 0 0.6 0\n 0 0 0.6\n 0\n 0\n");
  app::RunConfig w = app::read_wamit_run(dir / "run.pot");
  app::finish_config(w, true);
  ASSERT_EQ(w.bodies.size(), 1u);
  EXPECT_EQ(w.job, "forces");
  EXPECT_DOUBLE_EQ(w.bodies[0].meshes[0].length_scale, 0.3048);
  EXPECT_NEAR(w.bodies[0].meshes[0].translation.x(), 0.3048, 1e-15);
  EXPECT_NEAR(w.depth, 30.48, 1e-12);
  EXPECT_NEAR(w.g, 32.174 * 0.3048, 1e-12);
  EXPECT_NEAR(w.wamit_ulen, 3.048, 1e-12);
  EXPECT_NEAR(w.rho, 1.9905 * 515.3788184, 1e-3);  // slug/ft^3 in kg/m^3
  // K L = 1 and 4 with L = 3.048 m: omega = sqrt(K g).
  ASSERT_EQ(w.frequency_values.size(), 2u);
  EXPECT_NEAR(w.frequency_values[0], std::sqrt(1.0 / 3.048 * w.g), 1e-12);
  EXPECT_NEAR(w.frequency_values[1], std::sqrt(4.0 / 3.048 * w.g), 1e-12);
  // NBETA = -1: one heading from the first value.
  ASSERT_EQ(w.headings_deg.size(), 1u);
  EXPECT_EQ(w.headings_deg[0], 0.0);
  EXPECT_TRUE(w.hydrodynamics_only);              // IOPTN(4) = 0
  EXPECT_EQ(w.lid, app::RunConfig::LidMode::On);  // IRR = 2: seabem's own lid
  // XPRDCT diagonal r about the origin, CoG 0.1 ft below it: I_G/m = r^2 - (|c|^2 - c_i^2).
  ASSERT_TRUE(w.bodies[0].gyration_tensor);
  const double cz = 0.1 * 0.3048;
  EXPECT_NEAR((*w.bodies[0].gyration_tensor)(0, 0), std::pow(0.5 * 0.3048, 2) - cz * cz, 1e-14);
  EXPECT_NEAR((*w.bodies[0].gyration_tensor)(2, 2), std::pow(0.6 * 0.3048, 2), 1e-14);
}

TEST(WamitInput, HeadingsModulo360AreSolvedOnce) {
  std::vector<std::string> warnings;
  const auto h = app::distinct_headings({-180, -90, 0, 180, 270, 360.0000000001, 45}, warnings);
  EXPECT_EQ(h, (std::vector<double>{-180, -90, 0, 45}));
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_NE(warnings[0].find("heading 180 deg is heading -180 deg modulo 360"), std::string::npos) << warnings[0];
}

TEST(WamitInput, ErrorsNameTheFileAndLine) {
  const fs::path dir = test::test_temp_dir("run_wamit");
  write_text(dir / "bad.pot", "header\n -1\n 1 1\n 1\n 5.0\n 1\n 0.0\n two   NBODY\n");
  write_text(dir / "bad.frc", "x\n");
  try {
    app::read_wamit_run(dir / "bad.pot");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(fs::path(e.file()).filename(), "bad.pot");
    EXPECT_EQ(e.line(), 8);
    EXPECT_EQ(e.column(), 2);
    EXPECT_NE(e.message().find("NBODY"), std::string::npos) << e.what();
  }
  fs::remove(dir / "bad.frc");
  try {
    app::read_wamit_run(dir / "bad.pot");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("bad.frc"), std::string::npos) << e.what();
  }
}

/// REFP: the results about a point R (and turned axes) against the solver's own solve about R.
TEST(ReferencePoint, ReportedResultsAreTheRigidBodyMapOfTheCogResults) {
  const fs::path dir = test::test_temp_dir("run_wamit");
  HullSpec box;
  box.kind = HullKind::Box;
  box.length = 4, box.breadth = 2, box.draft = 1, box.resolution = 2;
  const fs::path mesh = test::write_hull(box, dir, "box");
  const Eigen::Vector3d cog(0.2, 0.0, -0.3), R(1.5, -0.5, 0.4);
  app::RunConfig cfg = test::make_config(dir, mesh, cog, {0.7, 1.2, 1.3}, {0.8, 1.5}, {150, 90});
  cfg.lid = app::RunConfig::LidMode::Off;
  cfg.output_dir = dir / "cog";
  ASSERT_EQ(app::run_config(cfg, test::quiet_options()), app::kExitOk);
  cfg.bodies[0].reference_point = R;
  cfg.output_dir = dir / "ref";
  ASSERT_EQ(app::run_config(cfg, test::quiet_options()), app::kExitOk);
  cfg.bodies[0].reference_yaw_deg = 90;
  cfg.output_dir = dir / "ref_yaw";
  ASSERT_EQ(app::run_config(cfg, test::quiet_options()), app::kExitOk);

  // Independent: the solver's radiation/diffraction about R itself (moments about R).
  solver::SolverSettings ss;
  ss.headings = {150 * std::numbers::pi / 180, 90 * std::numbers::pi / 180};
  ss.lid = false;
  const solver::Solver direct({{"body", read_mesh(mesh), R}}, ss);
  const solver::FrequencyResult r =
      direct.solve(solver::EncounterProblem{1.5, 0.0, {{1.5, ss.headings[0]}, {1.5, ss.headings[1]}}});
  const test::Table coef = test::read_csv(dir / "ref" / "coefficients.csv");
  const char* names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  double scale = r.added_mass.cwiseAbs().maxCoeff();
  for (std::size_t k = 0; k < coef.rows.size(); ++k) {
    if (std::abs(coef.number(k, "omega") - 1.5) > 1e-12) continue;
    int i = 0, j = 0;
    while (coef.text(k, "dof_i") != names[i]) ++i;
    while (coef.text(k, "dof_j") != names[j]) ++j;
    // 1e-8 of the largest entry: the same panels and influence matrices, mapped versus solved.
    EXPECT_NEAR(coef.number(k, "added_mass"), r.added_mass(i, j), 1e-8 * scale) << names[i] << names[j];
  }
  // RAOs: translation of R = translation of G + theta x (R - G); rotations unchanged.
  const test::Table a = test::read_csv(dir / "cog" / "rao.csv"), b = test::read_csv(dir / "ref" / "rao.csv"),
                    c = test::read_csv(dir / "ref_yaw" / "rao.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t k = 0; k + 5 < a.rows.size(); k += 6) {
    Eigen::Vector3cd xi, th, xr, tr;
    for (int d = 0; d < 3; ++d) {
      xi(d) = {a.number(k + d, "re"), a.number(k + d, "im")};
      th(d) = {a.number(k + 3 + d, "re"), a.number(k + 3 + d, "im")};
      xr(d) = {b.number(k + d, "re"), b.number(k + d, "im")};
      tr(d) = {b.number(k + 3 + d, "re"), b.number(k + 3 + d, "im")};
    }
    const Eigen::Vector3cd expected = xi - cross(R - cog, th);  // theta x (R - G)
    const double s = xi.norm() + th.norm() * (R - cog).norm();
    EXPECT_LT((xr - expected).norm(), 1e-9 * s);
    EXPECT_LT((tr - th).norm(), 1e-9 * th.norm() + 1e-15);
    // Axes turned 90 deg about z: surge' = sway, sway' = -surge, roll' = pitch, pitch' = -roll.
    const std::complex<double> s0{c.number(k, "re"), c.number(k, "im")},
        s1{c.number(k + 1, "re"), c.number(k + 1, "im")}, r0{c.number(k + 3, "re"), c.number(k + 3, "im")},
        r1{c.number(k + 4, "re"), c.number(k + 4, "im")};
    EXPECT_LT(std::abs(s0 - xr(1)) + std::abs(s1 + xr(0)), 1e-9 * s);
    EXPECT_LT(std::abs(r0 - tr(1)) + std::abs(r1 + tr(0)), 1e-9 * (th.norm() + 1e-15));
  }
  // The excitation moment about R: M_R = M_G + (G - R) x F.
  const test::Table ea = test::read_csv(dir / "cog" / "excitation.csv"),
                    eb = test::read_csv(dir / "ref" / "excitation.csv");
  for (std::size_t k = 0; k + 5 < ea.rows.size(); k += 6) {
    Eigen::Vector3cd F, M, MR;
    for (int d = 0; d < 3; ++d) {
      F(d) = {ea.number(k + d, "re"), ea.number(k + d, "im")};
      M(d) = {ea.number(k + 3 + d, "re"), ea.number(k + 3 + d, "im")};
      MR(d) = {eb.number(k + 3 + d, "re"), eb.number(k + 3 + d, "im")};
    }
    const Eigen::Vector3cd expected = M + cross(cog - R, F);
    EXPECT_LT((MR - expected).norm(), 1e-9 * (M.norm() + F.norm() * (cog - R).norm()));
  }
  // Every header says where the DOFs refer to; summary.json lists the point.
  std::ifstream in(dir / "ref" / "rao.csv");
  std::string all((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(all.find("about (1.5, -0.5, 0.4) m (REFP)"), std::string::npos);
  const auto summary = test::read_json(dir / "ref" / "summary.json");
  EXPECT_DOUBLE_EQ(summary["reference_points"][0]["point"][0].get<double>(), 1.5);
}

TEST(DampingCheck, NegativeEigenvalueOfTheScaledDampingWarnsWithItsFrequency) {
  app::FrequencyDatabase db;
  for (double w : {0.5, 1.0, 1.5}) {
    solver::FrequencyResult r;
    r.ok = true;
    r.omega = w;
    r.damping = Eigen::MatrixXd::Identity(6, 6);
    r.damping(0, 0) = 1e6;  // units differ by orders of magnitude: the scaling removes them
    r.damping(0, 4) = r.damping(4, 0) = 0.5 * std::sqrt(1e6);                // |B04| <= sqrt(B00 B44): semi-definite
    if (w == 1.0) r.damping(0, 4) = r.damping(4, 0) = 1.5 * std::sqrt(1e6);  // eigenvalues 1 +- 1.5
    db.results.push_back(r);
  }
  app::check_damping(db);
  EXPECT_TRUE(db.damping_check.checked);
  EXPECT_EQ(db.damping_check.frequencies_not_psd, 1);
  EXPECT_NEAR(db.damping_check.smallest_eigenvalue, -0.5, 1e-12);  // 1 - 1.5 of the unit-diagonal matrix
  EXPECT_DOUBLE_EQ(db.damping_check.omega, 1.0);
  ASSERT_EQ(db.warnings.size(), 1u);
  EXPECT_NE(db.warnings[0].find("omega = 1 rad/s"), std::string::npos) << db.warnings[0];
  EXPECT_NE(db.warnings[0].find("-0.5"), std::string::npos) << db.warnings[0];
  // A semi-definite B (the same with |B04| = 0.5 sqrt(B00 B44)) stays quiet.
  app::FrequencyDatabase ok;
  ok.results = {db.results[0]};
  app::check_damping(ok);
  EXPECT_TRUE(ok.warnings.empty());
  EXPECT_NEAR(ok.damping_check.smallest_eigenvalue, 0.5, 1e-12);
}

/// The radiation damping (coefficients.csv, about the CoG) at omega: 6 x 6.
Eigen::MatrixXd damping_at(const fs::path& csv, double omega) {
  const test::Table t = test::read_csv(csv);
  const char* names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 6);
  for (std::size_t k = 0; k < t.rows.size(); ++k) {
    if (std::abs(t.number(k, "omega") - omega) > 1e-12) continue;
    int i = 0, j = 0;
    while (t.text(k, "dof_i") != names[i]) ++i;
    while (t.text(k, "dof_j") != names[j]) ++j;
    B(i, j) = t.number(k, "damping");
  }
  return B;
}

/// A coarse case: the 4 x 2 x 1 m box with 2 panels per metre, CoG 0.3 m below the waterline, at
/// 1.5 rad/s. Its roll damping about the CoG is a small difference of large terms (B44 = 0.107 N m s
/// against 1.05 on the 8-per-metre mesh), so the sway-roll pair breaks B22 B44 >= B24^2: the
/// warning must fire, and the reported eigenvalue must be at most the pair's own (Cauchy
/// interlacing: the smallest eigenvalue of a matrix is at most that of any principal submatrix,
/// here 1 - |r|, r the scaled symmetric sway-roll entry). Refining the mesh restores B >= 0
/// (measured smallest scaled eigenvalue -0.229, -0.0496, -0.0045 at 2, 4, 8 panels per metre).
TEST(DampingCheck, CoarseBoxLosesSemiDefinitenessAndRefinementRestoresIt) {
  const fs::path dir = test::test_temp_dir("run_wamit");
  double previous = 0;
  for (int resolution : {2, 4}) {
    HullSpec box;
    box.kind = HullKind::Box;
    box.length = 4, box.breadth = 2, box.draft = 1, box.resolution = resolution;
    const fs::path mesh = test::write_hull(box, dir, "box" + std::to_string(resolution));
    app::RunConfig cfg = test::make_config(dir, mesh, {0.2, 0.0, -0.3}, {0.7, 1.2, 1.3}, {1.5}, {180});
    cfg.lid = app::RunConfig::LidMode::Off;
    cfg.zero_frequency_limit = cfg.infinite_frequency_limit = false;
    cfg.output_dir = dir / ("res" + std::to_string(resolution));
    ASSERT_EQ(app::run_config(cfg, test::quiet_options()), app::kExitOk);
    const auto summary = test::read_json(cfg.output_dir / "summary.json");
    const auto& dc = summary["damping_semi_definite"];
    ASSERT_TRUE(dc["checked"].get<bool>());
    const double e = dc["smallest_scaled_eigenvalue"].get<double>();
    EXPECT_DOUBLE_EQ(dc["at_omega"].get<double>(), 1.5);
    const Eigen::MatrixXd B = damping_at(cfg.output_dir / "coefficients.csv", 1.5);
    const double r = 0.5 * (B(1, 3) + B(3, 1)) / std::sqrt(B(1, 1) * B(3, 3));
    EXPECT_LE(e, 1 - std::abs(r) + 1e-9) << resolution;
    if (resolution == 2) {
      EXPECT_LT(e, -0.1);  // of order one: a real loss, not round-off
      EXPECT_EQ(dc["frequencies_not_semi_definite"].get<int>(), 1);
    } else {
      EXPECT_LT(std::abs(e), std::abs(previous) / 3) << "refinement must shrink the loss";
    }
    previous = e;
  }
}

}  // namespace
}  // namespace seabem

namespace seabem {
namespace {

/// The PER = -1 block of `stem.1`: (I, J) -> Abar.
std::map<std::pair<int, int>, double> zero_block(const std::filesystem::path& dot1) {
  std::map<std::pair<int, int>, double> a;
  for (const auto& r : number_rows(dot1))
    if (r.size() == 4 && r[0] == -1.0) a[{static_cast<int>(r[1]), static_cast<int>(r[2])}] = r[3];
  return a;
}

/// Finite depth: the zero-frequency block is the solve at k0 h = 0.02; its surge, sway and yaw
/// added mass (no net flux) must match the deep-water rigid-lid limit when the bed is far (h = 20
/// draughts: the bed's effect on a 4 m box is of order (2 m / h)^3 ~ 1e-3, (k0 h)^2 = 4e-4).
TEST(FiniteDepthZeroFrequency, HorizontalModesMatchTheDeepWaterLimitFarFromTheBed) {
  const fs::path dir = test::test_temp_dir("run_wamit");
  HullSpec box;
  box.kind = HullKind::Box;
  box.length = 4, box.breadth = 2, box.draft = 1, box.resolution = 2;
  const fs::path mesh = test::write_hull(box, dir, "box");
  app::RunConfig cfg = test::make_config(dir, mesh, {0, 0, -0.2}, {0.7, 1.2, 1.3}, {1.0}, {180});
  cfg.lid = app::RunConfig::LidMode::Off;
  cfg.infinite_frequency_limit = false;
  cfg.output_dir = dir / "deep";
  ASSERT_EQ(app::run_config(cfg, test::quiet_options()), app::kExitOk);
  cfg.depth = 20;
  cfg.output_dir = dir / "finite";
  ASSERT_EQ(app::run_config(cfg, test::quiet_options()), app::kExitOk);
  const auto deep = zero_block(dir / "deep" / "test.1"), finite = zero_block(dir / "finite" / "test.1");
  ASSERT_EQ(finite.size(), 36u);
  for (int m : {1, 2, 6}) {
    const double d = deep.at({m, m}), f = finite.at({m, m});
    // 1 % (measured: surge 2.7e-4, sway 2.1e-4, yaw 5.2e-6)
    EXPECT_NEAR(f, d, 0.01 * d) << "mode " << m;
  }
}

}  // namespace
}  // namespace seabem
