// SPDX-License-Identifier: GPL-3.0-or-later
// Radiation-diffraction solver with the wave Green function (green::make_green_function):
// verification against Hulme (1982), cross-code against Capytaine 3.0 on the same meshes, and
// internal identities (reciprocity, Haskind, far-field energy flux, symmetry, irregular-frequency
// lid). References and tolerances are stated at each test.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include "seabem/mesh/io.hpp"
#include "seabem/solver/solver.hpp"
#include "hulme_support.hpp"
#include "solver_test_support.hpp"
#include "test_support.hpp"

namespace {

using namespace seabem;
using namespace seabem::solver;
constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0, g = 9.81;

const std::vector<std::string> dof_names = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
int dof_index(const std::string& s) {
  for (int i = 0; i < 6; ++i)
    if (dof_names[static_cast<std::size_t>(i)] == s) return i;
  throw std::runtime_error("unknown dof " + s);
}

Mesh shared_mesh(const std::string& name) { return read_mesh(test::shared_dir() / "meshes" / name); }

// ---- Hulme (1982) and Capytaine on the hemisphere -------------------------------------------

using test::HemiValues;

[[maybe_unused]] std::map<double, HemiValues> solve_hemisphere(const std::string& mesh, const std::vector<double>& Ks,
                                                               bool lid = false) {
  return test::solve_hemisphere(shared_mesh(mesh), Ks, lid);
}

#ifndef SEABEM_SOLVER_CROSSCODE_SWEEP
// Hemisphere vs Hulme (1982) tables: heave and surge A and B within 2 % of that coefficient's
// maximum over K at 2048 panels, and the error smaller at 2048 than at 512 panels.
// Also vs Capytaine 3.0 on the same meshes (hemisphere_surge_heave.csv, no lid): required < 2 %,
// aimed < 0.5 % of the maximum; measured <= 0.3 % (n2048).
TEST(SolverWave, HemisphereHulmeAndCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n2048.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/hulme1982_hemisphere.csv");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/hemisphere_surge_heave.csv");
  const test::HulmeTable hulme = test::read_hulme_table();
  auto h = hulme.values;  // mode -> K -> (A, B)
  auto hmax = hulme.max;
  const std::vector<double> Ks = {0.2, 0.5, 1.0, 2.0};
  for (double K : Ks) ASSERT_TRUE(h["heave"].count(K) && h["surge"].count(K)) << K;
  const auto coarse = solve_hemisphere("hemisphere_n512.gdf", Ks);
  const auto fine = solve_hemisphere("hemisphere_n2048.gdf", Ks);

  double err_coarse = 0, err_fine = 0;
  for (double K : Ks) {
    const auto [A3, B3] = h["heave"][K];
    const auto [A1, B1] = h["surge"][K];
    auto errs = [&](const HemiValues& v) {
      return std::array<double, 4>{
          std::abs(v.A33 - A3) / hmax["heave"].first, std::abs(v.B33 - B3) / hmax["heave"].second,
          std::abs(v.A11 - A1) / hmax["surge"].first, std::abs(v.B11 - B1) / hmax["surge"].second};
    };
    const auto ef = errs(fine.at(K)), ec = errs(coarse.at(K));
    for (int c = 0; c < 4; ++c) {
      EXPECT_LT(ef[static_cast<std::size_t>(c)], 0.02) << "K = " << K << " coefficient " << c;
      err_fine = std::max(err_fine, ef[static_cast<std::size_t>(c)]);
      err_coarse = std::max(err_coarse, ec[static_cast<std::size_t>(c)]);
    }
  }
  EXPECT_LT(err_fine, err_coarse);

  RecordProperty("worst_vs_hulme_n512", std::to_string(err_coarse));
  RecordProperty("worst_vs_hulme_n2048", std::to_string(err_fine));
  std::map<std::string, double> worst_cap;
  // Capytaine on the same meshes.
  const auto cap = test::read_csv(test::shared_dir() / "reference/capytaine/hemisphere_surge_heave.csv");
  for (const auto& [mesh, ours] :
       {std::pair{std::string("hemisphere_n512"), coarse}, std::pair{std::string("hemisphere_n2048"), fine}}) {
    std::map<std::string, std::pair<double, double>> cmax;
    std::map<std::tuple<std::string, double>, std::pair<double, double>> cv;
    for (std::size_t i = 0; i < cap.rows.size(); ++i) {
      if (cap.text(i, "mesh") != mesh || cap.text(i, "lid") != "False") continue;
      const std::string dof = cap.text(i, "dof");
      const double A = cap.number(i, "A_nd"), B = cap.number(i, "B_nd");
      cv[{dof, cap.number(i, "kR")}] = {A, B};
      cmax[dof].first = std::max(cmax[dof].first, std::abs(A));
      cmax[dof].second = std::max(cmax[dof].second, std::abs(B));
    }
    for (double K : Ks) {
      ASSERT_TRUE(cv.count({"Heave", K})) << mesh << " K " << K;
      const auto [cA3, cB3] = cv[{"Heave", K}];
      const auto [cA1, cB1] = cv[{"Surge", K}];
      const HemiValues& v = ours.at(K);
      const double tol = mesh == "hemisphere_n2048" ? 0.005 : 0.02;  // aim met on the fine mesh
      const double e[4] = {std::abs(v.A33 - cA3) / cmax["Heave"].first, std::abs(v.B33 - cB3) / cmax["Heave"].second,
                           std::abs(v.A11 - cA1) / cmax["Surge"].first, std::abs(v.B11 - cB1) / cmax["Surge"].second};
      for (int c = 0; c < 4; ++c) {
        EXPECT_LT(e[c], tol) << mesh << " K " << K << " coefficient " << c;
        worst_cap[mesh] = std::max(worst_cap[mesh], e[c]);
      }
    }
  }
  RecordProperty("worst_vs_capytaine_n512", std::to_string(worst_cap["hemisphere_n512"]));
  RecordProperty("worst_vs_capytaine_n2048", std::to_string(worst_cap["hemisphere_n2048"]));
}

// Zero- and infinite-frequency limits with green's own Kind::ZeroFrequency / InfiniteFrequency
// (hemisphere n2048): the spherical-harmonic values of hulme1982_hemisphere.csv (heave 0.830951 /
// 0.5, surge 0.5 / 0.273237) within 2 % of the coefficient's maximum over K (0.8764 / 0.6682).
TEST(SolverWave, HemisphereLimitsWithGreenFunction) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n2048.gdf");
  Solver solver({RigidBody{"hemisphere", shared_mesh("hemisphere_n2048.gdf"), Vec3::Zero()}}, SolverSettings{});
  const double nd = rho * 2.0 / 3.0 * pi;
  const FrequencyResult z = solver.solve_limit(green::Kind::ZeroFrequency);
  const FrequencyResult inf = solver.solve_limit(green::Kind::InfiniteFrequency);
  ASSERT_TRUE(z.ok && inf.ok) << z.error << inf.error;
  EXPECT_NEAR(z.added_mass(2, 2) / nd, 0.830951, 0.02 * 0.8764);
  EXPECT_NEAR(inf.added_mass(2, 2) / nd, 0.5, 0.02 * 0.8764);
  EXPECT_NEAR(z.added_mass(0, 0) / nd, 0.5, 0.02 * 0.6682);
  EXPECT_NEAR(inf.added_mass(0, 0) / nd, 0.273237, 0.02 * 0.6682);
  EXPECT_TRUE(z.damping.isZero() && inf.damping.isZero());
}

// Damping from the pressure integral vs the far-field energy flux (Kochin function), deep water,
// hemisphere n2048, K = 0.5 and 1: within 2 % (measured 1.1-1.5 %; the two estimates differ by the
// O(h) discretisation error of constant panels). Haskind excitation vs direct within 2 % of the
// largest excitation of that DOF (measured < 0.1 %).
TEST(SolverWave, FarFieldDampingAndHaskind) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n2048.gdf");
  SolverSettings s;
  s.headings = {0.0, pi / 4};
  Solver solver({RigidBody{"hemisphere", shared_mesh("hemisphere_n2048.gdf"), Vec3::Zero()}}, s);
  for (double K : {0.5, 1.0}) {
    const FrequencyResult r = solver.solve(std::sqrt(K * g));
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.kochin_damping.rows(), 6);
    for (int i : {0, 1, 2})
      EXPECT_NEAR(r.kochin_damping(i, i) / r.damping(i, i), 1.0, 0.02) << "K " << K << " dof " << i;
    for (int i = 0; i < 6; ++i) {
      const double scale = r.excitation.col(i).cwiseAbs().maxCoeff();
      if (scale < 1e-6 * r.excitation.cwiseAbs().maxCoeff()) continue;
      EXPECT_LT((r.haskind.col(i) - r.excitation.col(i)).cwiseAbs().maxCoeff(), 0.02 * scale)
          << "K " << K << " dof " << i;
    }
  }
}

// Far-field damping in finite depth (propagating mode of John's (1950) series): truncated
// cylinder n1200 in h = 3 m, omega = 1.2 and 2.0: surge, heave, pitch within 2 % of the pressure
// damping (measured 0.6-1.6 %, the same ratios as in deep water on this mesh: the formula is
// consistent with the deep-water one; the residual is the panel discretisation).
TEST(SolverWave, FarFieldDampingFiniteDepth) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/cylinder_n1200.gdf");
  SolverSettings s;
  s.depth = 3.0;
  Solver solver({RigidBody{"cylinder", shared_mesh("cylinder_n1200.gdf"), Vec3::Zero()}}, s);
  for (double w : {1.2, 2.0}) {
    const FrequencyResult r = solver.solve(w);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.kochin_damping.rows(), 6);
    for (int i : {0, 2, 4})
      EXPECT_NEAR(r.kochin_damping(i, i) / r.damping(i, i), 1.0, 0.02) << "omega " << w << " dof " << i;
  }
}

#endif  // quick set

// ---- Catamaran and cylinder vs Capytaine 3.0 --------------------------------------------------

struct CapytaineTables {
  // (omega, i, j) -> (A, B); (omega, heading_deg, dof) -> excitation
  std::map<std::tuple<double, int, int>, std::pair<double, double>> rad;
  std::map<std::tuple<double, int, int>, std::complex<double>> exc;
  std::map<std::pair<int, int>, std::pair<double, double>> rad_max;  // max over omega of |A|, |B|
  std::map<std::pair<int, int>, double> exc_max;                     // (heading, dof) -> max |X|
  std::set<double> omegas;
};

CapytaineTables read_capytaine(const std::string& stem, const std::string& depth) {
  CapytaineTables t;
  const auto rad = test::read_csv(test::shared_dir() / "reference/capytaine" / (stem + "_radiation.csv"));
  for (std::size_t r = 0; r < rad.rows.size(); ++r) {
    if (rad.text(r, "water_depth") != depth) continue;
    const double w = std::round(rad.number(r, "omega") * 1e6) / 1e6;
    const int i = dof_index(rad.text(r, "dof_i")), j = dof_index(rad.text(r, "dof_j"));
    const double A = rad.number(r, "added_mass"), B = rad.number(r, "damping");
    t.rad[{w, i, j}] = {A, B};
    auto& m = t.rad_max[{i, j}];
    m.first = std::max(m.first, std::abs(A));
    m.second = std::max(m.second, std::abs(B));
    t.omegas.insert(w);
  }
  const auto exc = test::read_csv(test::shared_dir() / "reference/capytaine" / (stem + "_excitation.csv"));
  for (std::size_t r = 0; r < exc.rows.size(); ++r) {
    if (exc.text(r, "water_depth") != depth) continue;
    const double w = std::round(exc.number(r, "omega") * 1e6) / 1e6;
    const int hd = static_cast<int>(std::lround(exc.number(r, "wave_direction_deg")));
    const int i = dof_index(exc.text(r, "dof"));
    const std::complex<double> X(exc.number(r, "exc_re"), exc.number(r, "exc_im"));
    t.exc[{w, hd, i}] = X;
    t.exc_max[{hd, i}] = std::max(t.exc_max[{hd, i}], std::abs(X));
  }
  return t;
}

/// Compares radiation coefficients (the listed pairs) and excitation (every DOF of every heading
/// present) with Capytaine: |ours - ref| < tol * max_omega |ref|; phase within phase_tol_deg
/// where |ref| > 5 % of its maximum. Returns the largest relative errors (A, B, |X|, phase deg).
std::array<double, 4> compare_with_capytaine(const Solver& solver, const CapytaineTables& t,
                                             const std::vector<double>& omegas, const std::vector<int>& headings_deg,
                                             const std::vector<std::pair<int, int>>& pairs, double tol,
                                             double phase_tol_deg) {
  std::array<double, 4> worst{};
  for (double w : omegas) {
    const FrequencyResult r = solver.solve(w);
    EXPECT_TRUE(r.ok) << r.error;
    if (!r.ok) continue;
    for (auto [i, j] : pairs) {
      EXPECT_TRUE(t.rad.count({w, i, j})) << "omega " << w;
      if (!t.rad.count({w, i, j})) continue;
      const auto [A, B] = t.rad.at({w, i, j});
      const auto [Am, Bm] = t.rad_max.at({i, j});
      const double eA = std::abs(r.added_mass(i, j) - A) / Am, eB = std::abs(r.damping(i, j) - B) / Bm;
      EXPECT_LT(eA, tol) << "A" << i + 1 << j + 1 << " omega " << w << ": " << r.added_mass(i, j) << " vs " << A;
      EXPECT_LT(eB, tol) << "B" << i + 1 << j + 1 << " omega " << w << ": " << r.damping(i, j) << " vs " << B;
      worst[0] = std::max(worst[0], eA);
      worst[1] = std::max(worst[1], eB);
    }
    for (std::size_t h = 0; h < headings_deg.size(); ++h)
      for (int i = 0; i < 6; ++i) {
        const auto key = std::tuple{w, headings_deg[h], i};
        if (!t.exc.count(key)) continue;
        const std::complex<double> X = t.exc.at(key);
        const double Xm = t.exc_max.at({headings_deg[h], i});
        // Entries forbidden by symmetry (e.g. pitch and yaw in beam seas for a fore-aft symmetric
        // hull) are noise in Capytaine's tables (README: warped-quad vertex order): skip those
        // below 3 % of the largest force (moment) of that heading.
        double group = 0;
        for (int q = (i < 3 ? 0 : 3); q < (i < 3 ? 3 : 6); ++q)
          group = std::max(group, t.exc_max.at({headings_deg[h], q}));
        if (Xm < 0.03 * group) continue;
        const std::complex<double> ours = r.excitation(static_cast<Eigen::Index>(h), i);
        const double e = std::abs(std::abs(ours) - std::abs(X)) / Xm;
        EXPECT_LT(e, tol) << "|X" << i + 1 << "| heading " << headings_deg[h] << " omega " << w;
        worst[2] = std::max(worst[2], e);
        if (std::abs(X) > 0.05 * Xm) {
          const double dph = std::abs(std::arg(ours / X)) * 180.0 / pi;
          EXPECT_LT(dph, phase_tol_deg) << "phase X" << i + 1 << " heading " << headings_deg[h] << " omega " << w;
          worst[3] = std::max(worst[3], dph);
        }
      }
  }
  return worst;
}

#ifdef SEABEM_SOLVER_CROSSCODE_SWEEP
// Full sweeps against Capytaine 3.0 (label crosscode, about a minute): every frequency of the
// reference tables, deep water and finite depth, same criteria as above (2 % of the maximum over
// frequency, 2 deg). At 20 m Capytaine's own finite-depth Green function is 1-1.5 % off in heave
// where kh > 8 (README of the shared folder), hence the tolerance 2.5 % there.
std::vector<double> all_omegas(const CapytaineTables& t) { return {t.omegas.begin(), t.omegas.end()}; }

TEST(SolverCrosscode, CatamaranAllFrequencies) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_radiation.csv");
  const std::vector<int> hd = {180, 150, 120, 90};
  const std::vector<std::pair<int, int>> pairs = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4},
                                                  {5, 5}, {0, 4}, {4, 0}, {1, 3}, {3, 1}};
  for (const std::string depth : {"inf", "20"}) {
    const CapytaineTables t = read_capytaine("usvcat_n960", depth);
    SolverSettings s;
    s.depth = depth == "inf" ? std::numeric_limits<double>::infinity() : 20.0;
    for (int h : hd) s.headings.push_back(h * pi / 180.0);
    Solver solver({RigidBody{"usvcat", shared_mesh("usvcat_n960.gdf"), Vec3(0, 0, 0.45)}}, s);
    const auto worst = compare_with_capytaine(solver, t, all_omegas(t), hd, pairs, depth == "inf" ? 0.02 : 0.025, 2.0);
    RecordProperty("worst_A_" + depth, std::to_string(worst[0]));
    RecordProperty("worst_B_" + depth, std::to_string(worst[1]));
    RecordProperty("worst_X_" + depth, std::to_string(worst[2]));
    RecordProperty("worst_phase_deg_" + depth, std::to_string(worst[3]));
  }
}

TEST(SolverCrosscode, CylinderAllFrequencies) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/cylinder_n1200.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/cylinder_n1200_radiation.csv");
  const std::vector<std::pair<int, int>> pairs = {{0, 0}, {2, 2}, {4, 4}, {0, 4}, {4, 0}};
  for (const std::string depth : {"inf", "3"}) {
    const CapytaineTables t = read_capytaine("cylinder_n1200", depth);
    SolverSettings s;
    s.depth = depth == "inf" ? std::numeric_limits<double>::infinity() : 3.0;
    s.headings = {0.0};
    Solver solver({RigidBody{"cylinder", shared_mesh("cylinder_n1200.gdf"), Vec3::Zero()}}, s);
    const auto worst = compare_with_capytaine(solver, t, all_omegas(t), {0}, pairs, 0.02, 2.0);
    RecordProperty("worst_A_" + depth, std::to_string(worst[0]));
    RecordProperty("worst_B_" + depth, std::to_string(worst[1]));
    RecordProperty("worst_X_" + depth, std::to_string(worst[2]));
    RecordProperty("worst_phase_deg_" + depth, std::to_string(worst[3]));
  }
}
// Hemisphere n2048 with the lid vs Capytaine 3.0 with its lid (hemisphere_surge_heave.csv,
// lid = True): heave and surge A, B within 1 % of the coefficient's maximum (measured <= 0.4 %
// with the default lid_inset of half a panel).
TEST(SolverCrosscode, HemisphereWithLid) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n2048.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/hemisphere_surge_heave.csv");
  const auto cap = test::read_csv(test::shared_dir() / "reference/capytaine/hemisphere_surge_heave.csv");
  std::map<std::tuple<std::string, double>, std::pair<double, double>> cv;
  std::map<std::string, std::pair<double, double>> cmax;
  for (std::size_t i = 0; i < cap.rows.size(); ++i) {
    if (cap.text(i, "mesh") != "hemisphere_n2048" || cap.text(i, "lid") != "True") continue;
    const std::string dof = cap.text(i, "dof");
    const double A = cap.number(i, "A_nd"), B = cap.number(i, "B_nd");
    cv[{dof, cap.number(i, "kR")}] = {A, B};
    cmax[dof].first = std::max(cmax[dof].first, std::abs(A));
    cmax[dof].second = std::max(cmax[dof].second, std::abs(B));
  }
  SolverSettings s;
  s.lid = true;
  Solver solver({RigidBody{"hemisphere", shared_mesh("hemisphere_n2048.gdf"), Vec3::Zero()}}, s);
  const double nd = rho * 2.0 / 3.0 * pi;
  for (double K : {0.5, 1.0, 2.0, 2.5}) {
    const double w = std::sqrt(K * g);
    const FrequencyResult r = solver.solve(w);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(cv.count({"Heave", K}));
    EXPECT_LT(std::abs(r.added_mass(2, 2) / nd - cv[{"Heave", K}].first) / cmax["Heave"].first, 0.01) << K;
    EXPECT_LT(std::abs(r.damping(2, 2) / (nd * w) - cv[{"Heave", K}].second) / cmax["Heave"].second, 0.01) << K;
    EXPECT_LT(std::abs(r.added_mass(0, 0) / nd - cv[{"Surge", K}].first) / cmax["Surge"].first, 0.01) << K;
    EXPECT_LT(std::abs(r.damping(0, 0) / (nd * w) - cv[{"Surge", K}].second) / cmax["Surge"].second, 0.01) << K;
  }
}
#else
// Catamaran usvcat_n960, deep water vs Capytaine 3.0 (usvcat_n960_{radiation,excitation}.csv,
// water_depth = inf, moments about the CoG (0, 0, 0.45)): A and B within 2 % of the coefficient's
// maximum over frequency, excitation modulus within 2 % of its maximum and phase within 2 deg, for
// the diagonal and the couplings allowed by the two planes of symmetry.
TEST(SolverWave, CatamaranDeepWaterVsCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_radiation.csv");
  const CapytaineTables t = read_capytaine("usvcat_n960", "inf");
  SolverSettings s;
  const std::vector<int> hd = {180, 150, 120, 90};
  for (int h : hd) s.headings.push_back(h * pi / 180.0);
  Solver solver({RigidBody{"usvcat", shared_mesh("usvcat_n960.gdf"), Vec3(0, 0, 0.45)}}, s);
  EXPECT_TRUE(solver.symmetry().xz && solver.symmetry().yz);
  const std::vector<std::pair<int, int>> pairs = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4},
                                                  {5, 5}, {0, 4}, {4, 0}, {1, 3}, {3, 1}};
  const auto worst = compare_with_capytaine(solver, t, {0.5, 1.0, 1.5, 2.0, 3.0}, hd, pairs, 0.02, 2.0);
  RecordProperty("worst_A", std::to_string(worst[0]));
  RecordProperty("worst_B", std::to_string(worst[1]));
  RecordProperty("worst_X", std::to_string(worst[2]));
  RecordProperty("worst_phase_deg", std::to_string(worst[3]));
}

// Finite depth (green/src/wave_finite_depth.cpp): catamaran at 20 m and the cylinder at 3 m vs
// Capytaine 3.0 at two frequencies each; 2.5 % (Capytaine's own finite-depth heave error is
// 1-1.5 % where kh > 8, shared README), 2 deg.
TEST(SolverWave, FiniteDepthVsCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_radiation.csv");
  {
    const CapytaineTables t = read_capytaine("usvcat_n960", "20");
    SolverSettings s;
    s.depth = 20.0;
    s.headings = {pi, pi / 2};
    Solver solver({RigidBody{"usvcat", shared_mesh("usvcat_n960.gdf"), Vec3(0, 0, 0.45)}}, s);
    compare_with_capytaine(solver, t, {0.4, 1.2}, {180, 90}, {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}}, 0.025,
                           2.0);
  }
  {
    const CapytaineTables t = read_capytaine("cylinder_n1200", "3");
    SolverSettings s;
    s.depth = 3.0;
    s.headings = {0.0};
    Solver solver({RigidBody{"cylinder", shared_mesh("cylinder_n1200.gdf"), Vec3::Zero()}}, s);
    compare_with_capytaine(solver, t, {0.6, 2.1}, {0}, {{0, 0}, {2, 2}, {4, 4}}, 0.025, 2.0);
  }
}

// Truncated cylinder cylinder_n1200, deep water vs Capytaine 3.0 (cylinder_n1200_*.csv): same
// criteria (2 % of the maximum, 2 deg), heading 0.
TEST(SolverWave, CylinderDeepWaterVsCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/cylinder_n1200.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/cylinder_n1200_radiation.csv");
  const CapytaineTables t = read_capytaine("cylinder_n1200", "inf");
  SolverSettings s;
  s.headings = {0.0};
  Solver solver({RigidBody{"cylinder", shared_mesh("cylinder_n1200.gdf"), Vec3::Zero()}}, s);
  const std::vector<std::pair<int, int>> pairs = {{0, 0}, {2, 2}, {4, 4}, {0, 4}, {4, 0}};
  compare_with_capytaine(solver, t, {0.6, 1.5, 3.0}, {0}, pairs, 0.02, 2.0);
}

// Reciprocity (Green's theorem: A_ij = A_ji, B_ij = B_ji) on the catamaran: collocation satisfies
// it only to discretisation error; within 3.5 % of the coupling's scale sqrt(|A_ii A_jj|)
// (measured 2.5 % for B15 vs B51 at omega = 1.5; Capytaine's table shows the same 2.5 % on this
// mesh: 7241 vs 7064). Damping matrix positive semi-definite (energy), A_33 > 0.
// Symmetric (quarter mesh, 4 sub-problems) vs full solve: identical to 1e-6 of each matrix's max.
TEST(SolverWave, ReciprocityEnergyAndSymmetry) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SolverSettings s;
  s.headings = {pi, 2 * pi / 3};
  const Mesh m = shared_mesh("usvcat_n960.gdf");
  const Solver sym({RigidBody{"usvcat", m, Vec3(0.3, 0, 0.45)}}, s);  // x_ref off the yz plane
  const double w = 1.5;
  const FrequencyResult a = sym.solve(w);
  ASSERT_TRUE(a.ok) << a.error;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < i; ++j) {
      const double sA = std::sqrt(std::abs(a.added_mass(i, i) * a.added_mass(j, j)));
      const double sB = std::sqrt(std::abs(a.damping(i, i) * a.damping(j, j)));
      EXPECT_LT(std::abs(a.added_mass(i, j) - a.added_mass(j, i)), 0.035 * sA) << i << "," << j;
      EXPECT_LT(std::abs(a.damping(i, j) - a.damping(j, i)), 0.035 * sB + 1e-9) << i << "," << j;
    }
  const Eigen::MatrixXd Bs = 0.5 * (a.damping + a.damping.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Bs);
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-3 * eig.eigenvalues().maxCoeff());
  EXPECT_GT(a.added_mass(2, 2), 0);

  // The full mesh of the same panels: the quarter and its mirror images, listed in full (the
  // file's own mirrored warped quads start at other vertices, so their centroids differ by up to
  // 6 % of a panel radius; detection compares vertex sets and the solver uses the reflections).
  s.use_symmetry = false;
  const Mesh expanded = expand_symmetry(half_mesh(m, {true, true}));
  const FrequencyResult f = Solver({RigidBody{"usvcat", expanded, Vec3(0.3, 0, 0.45)}}, s).solve(w);
  ASSERT_TRUE(f.ok) << f.error;
  EXPECT_EQ(f.unknowns, 4 * a.unknowns);
  EXPECT_LT((a.added_mass - f.added_mass).cwiseAbs().maxCoeff(), 1e-6 * f.added_mass.cwiseAbs().maxCoeff());
  EXPECT_LT((a.damping - f.damping).cwiseAbs().maxCoeff(), 1e-6 * f.damping.cwiseAbs().maxCoeff());
  EXPECT_LT((a.excitation - f.excitation).cwiseAbs().maxCoeff(), 1e-6 * f.excitation.cwiseAbs().maxCoeff());
}

// Two floating hemispheres (n512, centres at x = -2 and +2.5): coupled 12 x 12 problem. Each body
// is symmetric about xz only as a body (the pair's yz symmetry maps one body onto the other, which
// the solver does not use), so one plane is used; it must equal the full solve (1e-6). Reciprocity
// across bodies within 3.5 % of sqrt(|A_ii A_jj|) (collocation), damping positive semi-definite.
TEST(SolverWave, TwoFloatingBodies) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n512.gdf");
  const Mesh h = shared_mesh("hemisphere_n512.gdf");
  const Mesh a = transformed(h, Eigen::Matrix3d::Identity(), Vec3(-2, 0, 0));
  const Mesh b = transformed(h, Eigen::Matrix3d::Identity(), Vec3(2.5, 0, 0));
  SolverSettings s;
  s.headings = {pi / 3};
  Solver sym({RigidBody{"a", a, Vec3(-2, 0, 0)}, RigidBody{"b", b, Vec3(2.5, 0, 0)}}, s);
  EXPECT_TRUE(sym.symmetry().xz);
  EXPECT_FALSE(sym.symmetry().yz);
  const FrequencyResult r = sym.solve(2.0);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.added_mass.rows(), 12);
  ASSERT_EQ(r.excitation.cols(), 12);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < i; ++j) {
      EXPECT_LT(std::abs(r.added_mass(i, j) - r.added_mass(j, i)),
                0.035 * std::sqrt(std::abs(r.added_mass(i, i) * r.added_mass(j, j))) + 1e-6)
          << i << "," << j;
      EXPECT_LT(std::abs(r.damping(i, j) - r.damping(j, i)),
                0.035 * std::sqrt(std::abs(r.damping(i, i) * r.damping(j, j))) + 1e-6)
          << i << "," << j;
    }
  EXPECT_GT(std::abs(r.added_mass(2, 8)), 1e-3 * r.added_mass(2, 2));  // heave-heave interaction
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (r.damping + r.damping.transpose()));
  EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-3 * eig.eigenvalues().maxCoeff());
  s.use_symmetry = false;
  const FrequencyResult f =
      Solver({RigidBody{"a", a, Vec3(-2, 0, 0)}, RigidBody{"b", b, Vec3(2.5, 0, 0)}}, s).solve(2.0);
  ASSERT_TRUE(f.ok) << f.error;
  EXPECT_LT((r.added_mass - f.added_mass).cwiseAbs().maxCoeff(), 1e-6 * f.added_mass.cwiseAbs().maxCoeff());
  EXPECT_LT((r.damping - f.damping).cwiseAbs().maxCoeff(), 1e-6 * f.damping.cwiseAbs().maxCoeff());
  EXPECT_LT((r.excitation - f.excitation).cwiseAbs().maxCoeff(), 1e-6 * f.excitation.cwiseAbs().maxCoeff());
}

// Irregular frequency of the truncated cylinder (R = 1, T = 1): the interior Dirichlet sloshing
// mode J0(j01 r) sinh(j01 (z + T)) gives K = j01 coth(j01 T) = 2.4445, omega = 4.897 rad/s.
// Without the lid |X3| at omega = 4.9 collapses (measured 61 % below the geometric mean of its
// neighbours at 4.8 and 5.0); with the lid it lies within 3 % of that mean (measured 0.1 %).
TEST(SolverWave, LidRemovesIrregularFrequency) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/cylinder_n1200.gdf");
  const Mesh m = shared_mesh("cylinder_n1200.gdf");
  auto deviation = [&](bool lid) {
    SolverSettings s;
    s.headings = {0.0};
    s.lid = lid;
    Solver solver({RigidBody{"cylinder", m, Vec3::Zero()}}, s);
    double X[3];
    int c = 0;
    for (double w : {4.8, 4.9, 5.0}) {
      const FrequencyResult r = solver.solve(w);
      EXPECT_TRUE(r.ok) << r.error;
      X[c++] = std::abs(r.excitation(0, 2));
    }
    return std::abs(X[1] / std::sqrt(X[0] * X[2]) - 1.0);
  };
  EXPECT_GT(deviation(false), 0.3);
  EXPECT_LT(deviation(true), 0.03);
}

// Motion RAOs of the catamaran (deep water, heading 180 and 90 deg) vs Capytaine's
// usvcat_n960_rao.csv, with Capytaine's own mass and hydrostatic matrices
// (usvcat_n960_hydrostatics.csv) as inputs: heave, roll, pitch modulus within 3 % of the maximum
// over frequency away from resonance peaks and ... measured.
TEST(SolverWave, CatamaranRaoVsCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_rao.csv");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_hydrostatics.csv");
  const auto hs = test::read_csv(test::shared_dir() / "reference/capytaine/usvcat_n960_hydrostatics.csv");
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(6, 6), M = Eigen::MatrixXd::Zero(6, 6);
  for (std::size_t r = 0; r < hs.rows.size(); ++r) {
    const int i = dof_index(hs.text(r, "dof_i")), j = dof_index(hs.text(r, "dof_j"));
    C(i, j) = hs.number(r, "hydrostatic_stiffness");
    M(i, j) = hs.number(r, "inertia");
  }
  const auto rao = test::read_csv(test::shared_dir() / "reference/capytaine/usvcat_n960_rao.csv");
  std::map<std::tuple<double, int, int>, std::complex<double>> ref;
  std::map<std::pair<int, int>, double> refmax;
  for (std::size_t r = 0; r < rao.rows.size(); ++r) {
    if (rao.text(r, "water_depth") != "inf") continue;
    const double w = std::round(rao.number(r, "omega") * 1e6) / 1e6;
    const int hd = static_cast<int>(std::lround(rao.number(r, "wave_direction_rad") * 180.0 / pi));
    const int i = dof_index(rao.text(r, "dof"));
    const std::complex<double> X(rao.number(r, "re"), rao.number(r, "im"));
    ref[{w, hd, i}] = X;
    refmax[{hd, i}] = std::max(refmax[{hd, i}], std::abs(X));
  }
  SolverSettings s;
  s.headings = {pi, pi / 2};
  Solver solver({RigidBody{"usvcat", shared_mesh("usvcat_n960.gdf"), Vec3(0, 0, 0.45)}}, s);
  for (double w : {0.8, 1.6, 2.4}) {
    const FrequencyResult r = solver.solve(w);
    ASSERT_TRUE(r.ok) << r.error;
    const Eigen::MatrixXcd X = motion_rao(r, M, C);
    const int hds[2] = {180, 90};
    for (int h = 0; h < 2; ++h)
      for (int i : {2, 3, 4}) {
        const auto key = std::tuple{w, hds[h], i};
        const double scale = refmax[std::pair{hds[h], i}];
        double group = 0;
        for (int q = (i < 3 ? 0 : 3); q < (i < 3 ? 3 : 6); ++q) group = std::max(group, refmax[std::pair{hds[h], q}]);
        if (!ref.count(key) || scale < 0.03 * group) continue;  // forbidden by symmetry (noise)
        EXPECT_LT(std::abs(std::abs(X(h, i)) - std::abs(ref[key])), 0.03 * scale)
            << "dof " << i << " heading " << hds[h] << " omega " << w;
      }
  }
}

#endif  // SEABEM_SOLVER_CROSSCODE_SWEEP

}  // namespace

// The frequency-independent part of the influence matrices (1/r + images) is computed at the
// second frequency and reused at the next ones (SolverSettings::static_cache_gib). Reusing it must
// not change anything: a hemisphere (R = 1, 16 x 6 panels, xz + yz symmetry detected) with an
// interior lid, in deep water and at 3 m depth, solved at 0.8, 1.6, 2.4, 3.1 rad/s with the cache and
// without it (0 GiB), gives bit-identical A, B and X (the sums are formed the same way); the
// flag says the part was reused from the third frequency on, never without the cache, and
// never when the budget is too small.
TEST(SolverWave, StaticPartReusedAcrossFrequencies) {
  Mesh sphere = seabem::test::make_sphere(1.0, Vec3::Zero(), 16, 6, true);
  for (double depth : {std::numeric_limits<double>::infinity(), 3.0}) {
    SolverSettings s;
    s.headings = {pi, 2.0};
    // (four frequencies: the first computes everything at once, the second keeps the part)
    s.depth = depth;
    s.lid = true;
    SolverSettings off = s, tiny = s;
    off.static_cache_gib = 0;
    tiny.static_cache_gib = 1e-9;
    const Solver with({RigidBody{"h", sphere, Vec3::Zero()}}, s), without({RigidBody{"h", sphere, Vec3::Zero()}}, off),
        small({RigidBody{"h", sphere, Vec3::Zero()}}, tiny);
    EXPECT_TRUE(with.symmetry().xz && with.symmetry().yz);
    int i = 0;
    for (double w : {0.8, 1.6, 2.4, 3.1}) {
      const FrequencyResult a = with.solve(w), b = without.solve(w), c = small.solve(w);
      ASSERT_TRUE(a.ok && b.ok && c.ok) << a.error << b.error << c.error;
      EXPECT_EQ(a.static_part_reused, i > 1) << "omega " << w << " depth " << depth;
      EXPECT_FALSE(b.static_part_reused);
      EXPECT_FALSE(c.static_part_reused);
      // Same arithmetic either way (static and wave sums added at the end): bit-identical.
      EXPECT_EQ(a.added_mass, b.added_mass) << "omega " << w << " depth " << depth;
      EXPECT_EQ(a.damping, b.damping) << "omega " << w << " depth " << depth;
      EXPECT_EQ(a.excitation, b.excitation) << "omega " << w << " depth " << depth;
      EXPECT_EQ(c.added_mass, b.added_mass);
      ++i;
    }
  }
}

// Infinite-frequency added mass in finite depth (image series, docs/green_rankine.md). At
// omega -> inf the free surface is a node (phi = 0): by odd reflection in z = 0 the heaving
// hemisphere of radius R over a bed at depth h is half of a sphere moving perpendicular to two
// rigid walls at distance h from its centre, whose added mass is, to leading order in R/h, that
// of the free sphere times 1 + 2 (3/8)(R/h)^3 (one wall: C = 1/2 + (3/16)(R/d)^3, Milne-Thomson
// 1968 sec. 16.33; the images of images at 2h change it by less than +-(3/8)(R/2h)^3 x 2).
// Hemisphere n2048: h = 6 R gives A33 / A33(deep) - 1 in [0.25 %, 0.45 %] (leading order
// 0.35 %); h = 400 R gives the deep value to 1e-5.
TEST(SolverWave, FiniteDepthInfiniteFrequencyHeave) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n2048.gdf");
  const Mesh m = shared_mesh("hemisphere_n2048.gdf");
  auto a33 = [&](double depth) {
    SolverSettings s;
    s.depth = depth;
    const FrequencyResult r = Solver({RigidBody{"h", m, Vec3::Zero()}}, s).solve_limit(green::Kind::InfiniteFrequency);
    EXPECT_TRUE(r.ok) << r.error;
    return r.ok ? r.added_mass(2, 2) : 0.0;
  };
  const double deep = a33(std::numeric_limits<double>::infinity()), h6 = a33(6.0), h400 = a33(400.0);
  std::printf("[ info ] A33(inf freq): deep %.6g, h = 6 R %.6g (%+.3f %%), h = 400 R %.6g\n", deep, h6,
              100 * (h6 / deep - 1), h400);
  EXPECT_GT(h6 / deep - 1, 0.0025);
  EXPECT_LT(h6 / deep - 1, 0.0045);
  EXPECT_NEAR(h400 / deep, 1.0, 1e-5);
}
