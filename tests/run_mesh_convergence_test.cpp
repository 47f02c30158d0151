// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh convergence study (deck card MCNV, docs/meshing.md): solver::richardson on analytic
// sequences, and a run on a hemisphere given finely (generate_hull, 64 panels a quarter meridian:
// 16384 quads with vertices on the sphere) remeshed at RMSH 0.085 R with MCNV 3 (levels of about
// 590 / 1200 / 2450 triangles) against Hulme (1982): the extrapolated heave and surge added mass and
// damping within 0.5 % of each coefficient's largest value over K, the true value inside
// extrapolated +- uncertainty (Hulme's table is quoted to 4 decimals, 0.0010 for the smallest surge damping: 1e-4
// allowed), the uncertainty below 1 %, and the finest mesh's error over the MCNV tolerance warned about.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <vector>

#include "hulme_support.hpp"
#include "run_test_support.hpp"
#include "seabem/error.hpp"
#include "seabem/solver/richardson.hpp"

namespace seabem::test {
namespace {

using solver::richardson;

TEST(Richardson, ExactForTheFittedModels) {
  const std::vector<double> h = {0.4, 0.2, 0.1, 0.05};
  std::vector<double> linear, quadratic;
  for (double x : h) linear.push_back(3.0 + 2.0 * x), quadratic.push_back(3.0 + 2.0 * x - 5.0 * x * x);
  const auto two = richardson(std::span(h).last(2), std::span(linear).last(2));
  EXPECT_NEAR(two.value, 3.0, 1e-12);
  EXPECT_NEAR(two.error, 0.1, 1e-12);  // finest 3.1
  EXPECT_NEAR(two.uncertainty, solver::kRichardsonSafety * 0.1, 1e-12);
  const auto three = richardson(std::span(h).last(3), std::span(quadratic).last(3));
  EXPECT_NEAR(three.value, 3.0, 1e-12);
  EXPECT_NEAR(three.finest, quadratic.back(), 0);
  // The first-order model of the two finest misses the h^2 term: f(0.05) - 0.05 f'(0.05) = 3 + 5 * 0.05 * 0.1.
  EXPECT_NEAR(three.uncertainty, solver::kRichardsonSafety * 5.0 * 0.05 * 0.1, 1e-12);
  const auto four = richardson(h, quadratic);  // least squares, exact data: the same value
  EXPECT_NEAR(four.value, 3.0, 1e-12);
  // The order of the levels does not matter.
  const std::vector<double> hr(h.rbegin(), h.rend()), qr(quadratic.rbegin(), quadratic.rend());
  EXPECT_NEAR(richardson(hr, qr).value, 3.0, 1e-12);
}

TEST(Richardson, NoiseWidensTheUncertaintyAndItBracketsTheLimit) {
  // f = 1 + 0.3 h + level noise of +-0.002 (an unstructured mesh's): the bracket holds.
  const std::vector<double> h = {0.17, 0.12, 0.085};
  const std::vector<double> f = {1 + 0.3 * 0.17 + 0.002, 1 + 0.3 * 0.12 - 0.002, 1 + 0.3 * 0.085 + 0.002};
  const auto e = richardson(h, f);
  EXPECT_LE(std::abs(e.value - 1.0), e.uncertainty);
  EXPECT_GT(e.uncertainty, 0.004);
}

TEST(Richardson, RefusesTooFewOrRepeatedLevels) {
  const std::vector<double> one = {0.1}, two = {0.1, 0.1}, f2 = {1, 2};
  EXPECT_THROW(richardson(one, one), Error);
  EXPECT_THROW(richardson(two, f2), Error);
  EXPECT_THROW(richardson(std::vector<double>{0.2, 0.1}, one), Error);
}

TEST(RunMeshConvergence, HemisphereExtrapolatedToHulmeWithinItsUncertainty) {
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/hulme1982_hemisphere.csv");
  const HulmeTable hulme = read_hulme_table();
  const auto dir = fresh_dir("mcnv");
  HullSpec spec;
  spec.kind = HullKind::Hemisphere;
  spec.radius = 1.0;
  spec.resolution = 64;
  const auto mesh = write_hull(spec, dir, "hemisphere_fine");
  const std::vector<double> Ks = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.2, 1.6, 2.0, 3.0};
  std::vector<double> omegas;
  for (double K : Ks) omegas.push_back(std::sqrt(K * 9.81));
  app::RunConfig cfg =
      make_config(dir, mesh, Eigen::Vector3d(0, 0, -0.2), Eigen::Vector3d(0.5, 0.5, 0.5), omegas, {180.0});
  cfg.bodies[0].meshes[0].remesh_size = 0.085;
  cfg.mesh_convergence.levels = 3;
  cfg.mesh_convergence.tolerance = 0.01;
  cfg.lid = app::RunConfig::LidMode::Off;  // Hulme's problem (K <= 3 is below the first irregular frequency)
  ASSERT_EQ(app::run_config(cfg, quiet_options()), 0);
  const Table t = read_csv(cfg.output_dir / "mesh_convergence.csv");
  const double nd = 1025.0 * 2.0 / 3.0 * std::numbers::pi;
  int compared = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string q = t.text(r, "quantity"), dof = t.text(r, "dof_i");
    if ((q != "added_mass" && q != "damping") || dof != t.text(r, "dof_j") || (dof != "Surge" && dof != "Heave"))
      continue;
    const double omega = t.number(r, "omega"), K = omega * omega / 9.81;
    const std::string mode = dof == "Surge" ? "surge" : "heave";
    const double norm = q == "added_mass" ? nd : nd * omega;
    const auto& [A, B] = hulme.values.at(mode).at(std::round(K * 100) / 100);
    const double truth = q == "added_mass" ? A : B;
    const double scale = q == "added_mass" ? hulme.max.at(mode).first : hulme.max.at(mode).second;
    const double ext = t.number(r, "extrapolated") / norm, u = t.number(r, "uncertainty") / norm;
    const std::string where = q + " " + dof + " K " + std::to_string(K);
    EXPECT_LT(std::abs(ext - truth) / scale, 0.005) << where;
    EXPECT_LE(std::abs(ext - truth), u + 1e-4) << where;
    EXPECT_LT(u / scale, 0.01) << where;
    // The finest level alone is 1-1.5 % off; the study says by how much (within its uncertainty).
    const double fine = t.number(r, "level_3") / norm, estimated = t.number(r, "estimated_error") / norm;
    EXPECT_LE(std::abs(std::abs(fine - truth) - estimated), u + 1e-4) << where;
    ++compared;
  }
  EXPECT_EQ(compared, 48);
  const auto summary = read_json(cfg.output_dir / "summary.json");
  const auto& mc = summary.at("mesh_convergence");
  ASSERT_EQ(mc.at("levels").size(), 3u);
  const int fine_panels = mc.at("levels")[2].at("panels");
  EXPECT_GT(fine_panels, 2000);
  EXPECT_LT(fine_panels, 3000);
  EXPECT_GT(mc.at("quantities_over_tolerance").get<int>(), 0);
  bool warned = false;
  for (const auto& w : summary.at("warnings"))
    warned = warned || w.get<std::string>().find("mesh convergence (MCNV)") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(RunMeshConvergence, NeedsRmshOnEveryMesh) {
  const auto dir = fresh_dir("mcnv_no_rmsh");
  HullSpec spec;
  spec.kind = HullKind::Hemisphere;
  spec.radius = 1.0;
  spec.resolution = 6;
  app::RunConfig cfg = make_config(dir, write_hull(spec, dir, "hemi"), Eigen::Vector3d(0, 0, -0.2),
                                   Eigen::Vector3d(0.5, 0.5, 0.5), {1.0}, {180.0});
  cfg.mesh_convergence.levels = 2;
  try {
    app::run_config(cfg, quiet_options());
    FAIL() << "a study without RMSH ran";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("RMSH"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(cfg.output_dir / "summary.json")) << "output before the check";
}

}  // namespace
}  // namespace seabem::test
