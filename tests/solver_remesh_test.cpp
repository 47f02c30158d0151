// SPDX-License-Identifier: GPL-3.0-or-later
// The solver on meshes made by seabem::remesh (docs/meshing.md) against Hulme (1982): a hemisphere
// given finely (generate_hull, 48 panels a quarter meridian: 9216 quads with vertices on the sphere)
// remeshed to unstructured triangles of h = 0.17 R and 0.085 R (about 500 and 2000 panels): heave and
// surge added mass and damping within 2 % of each coefficient's maximum over K at the fine level,
// and closer at the fine level than at the coarse one (first-order convergence of constant panels
// on meshes without any structure). And a truncated vertical cylinder (a = 1, draft 0.5, depth 10)
// given finely (96 sectors) remeshed to h = 0.1 a, its bottom edge a feature line, against the
// eigenfunction-matching solution of the shared references (Yeung's method, accurate to 2e-3):
// heave and surge A and B within 2 % of each coefficient's maximum over nu.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <map>
#include <numbers>
#include <vector>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/remesh.hpp"
#include "seabem/solver/solver.hpp"
#include "hulme_support.hpp"

namespace {

using namespace seabem;

using Coefficients = test::HemiValues;
using test::solve_hemisphere;

TEST(SolverRemesh, RemeshedHemisphereAgainstHulme) {
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/hulme1982_hemisphere.csv");
  const test::HulmeTable hulme = test::read_hulme_table();
  auto h = hulme.values;
  auto hmax = hulme.max;
  const std::vector<double> Ks = {0.5, 1.0, 2.0};
  HullSpec spec;
  spec.kind = HullKind::Hemisphere;
  spec.radius = 1.0;
  spec.resolution = 48;
  const Mesh fine_input = generate_hull(spec);
  double worst[2] = {0, 0};
  std::vector<std::map<double, Coefficients>> levels;
  std::vector<int> panels;
  for (int level = 0; level < 2; ++level) {
    RemeshOptions o;
    o.target_size = level == 0 ? 0.17 : 0.085;
    const Mesh m = remesh(fine_input, o).mesh;
    const auto v = solve_hemisphere(m, Ks);
    levels.push_back(v);
    panels.push_back(m.panel_count());
    for (double K : Ks) {
      const auto [A3, B3] = h["heave"].at(K);
      const auto [A1, B1] = h["surge"].at(K);
      const Coefficients& c = v.at(K);
      const double e[4] = {std::abs(c.A33 - A3) / hmax["heave"].first, std::abs(c.B33 - B3) / hmax["heave"].second,
                           std::abs(c.A11 - A1) / hmax["surge"].first, std::abs(c.B11 - B1) / hmax["surge"].second};
      for (double x : e) worst[level] = std::max(worst[level], x);
      if (level == 1) {
        for (int k = 0; k < 4; ++k) EXPECT_LT(e[k], 0.02) << "K " << K << " coefficient " << k;
      }
    }
    std::printf("remeshed hemisphere h = %.3f R: %d panels, worst deviation from Hulme %.4f of the maximum\n",
                o.target_size, m.panel_count(), worst[level]);
  }
  EXPECT_LT(worst[1], worst[0]);
  // Richardson at first order with h from the panel counts (h ~ N^-1/2): reported for the mesh study's
  // error estimate (not yet a run option).
  const double r = std::sqrt(static_cast<double>(panels[1]) / panels[0]);
  double worst_ext = 0, worst_estimate_ratio = 1e9;
  for (double K : Ks) {
    const auto [A3, B3] = h["heave"].at(K);
    const auto [A1, B1] = h["surge"].at(K);
    const Coefficients& c1 = levels[0].at(K);
    const Coefficients& c2 = levels[1].at(K);
    const double f1[4] = {c1.A33, c1.B33, c1.A11, c1.B11}, f2[4] = {c2.A33, c2.B33, c2.A11, c2.B11};
    const double ref[4] = {A3, B3, A1, B1};
    const double scale[4] = {hmax["heave"].first, hmax["heave"].second, hmax["surge"].first, hmax["surge"].second};
    for (int k = 0; k < 4; ++k) {
      const double ext = f2[k] + (f2[k] - f1[k]) / (r - 1);
      const double estimate = std::abs(ext - f2[k]) / scale[k], truth = std::abs(f2[k] - ref[k]) / scale[k];
      worst_ext = std::max(worst_ext, std::abs(ext - ref[k]) / scale[k]);
      if (truth > 2e-3) worst_estimate_ratio = std::min(worst_estimate_ratio, estimate / truth);
    }
  }
  std::printf(
      "Richardson (first order, r = %.3f): worst extrapolated deviation %.4f; smallest estimate / true "
      "error %.2f\n",
      r, worst_ext, worst_estimate_ratio);
}

TEST(SolverRemesh, RemeshedCylinderAgainstEigenfunctionMatchingInFiniteDepth) {
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/meem_truncated_cylinder_finite_depth.csv");
  struct Row {
    double A33, B33, A11, B11;
  };
  // The file's later cases are named with unquoted commas ("a/h=0.5,d/h=0.25"), so it is not read
  // as CSV: the rows of the case a = 1, d = 0.5, h = 10 (name without commas), by the header's columns.
  std::ifstream in(test::shared_dir() / "reference/analytic/meem_truncated_cylinder_finite_depth.csv");
  const auto cells = [](const std::string& line) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    return c;
  };
  std::map<std::string, std::size_t> col;
  std::map<double, Row> meem;
  Row scale{0, 0, 0, 0};
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto c = cells(line);
    if (col.empty()) {
      for (std::size_t k = 0; k < c.size(); ++k) col[c[k]] = k;
      continue;
    }
    if (c[0] != "HAMS_CertTest_Cylinder") continue;
    const auto v = [&](const char* name) { return std::stod(c.at(col.at(name))); };
    const Row r{v("A33_nd"), v("B33_nd"), v("A11_nd"), v("B11_nd")};
    meem[v("nu")] = r;
    scale = {std::max(scale.A33, std::abs(r.A33)), std::max(scale.B33, std::abs(r.B33)),
             std::max(scale.A11, std::abs(r.A11)), std::max(scale.B11, std::abs(r.B11))};
  }
  ASSERT_GE(meem.size(), 20u);
  HullSpec spec;
  spec.kind = HullKind::Cylinder;
  spec.radius = 1.0;
  spec.draft = 0.5;
  spec.resolution = 24;  // 96 sectors
  RemeshOptions o;
  o.target_size = 0.1;
  const RemeshResult remeshed = remesh(generate_hull(spec), o);
  EXPECT_GT(remeshed.median_edge, 0.8 * o.target_size);
  EXPECT_LT(remeshed.p90_edge, 1.3 * o.target_size);
  constexpr double rho = 1025.0, g = 9.80665;
  solver::SolverSettings s;
  s.rho = rho;
  s.g = g;
  s.depth = 10.0;
  solver::Solver solver({solver::RigidBody{"cylinder", remeshed.mesh, Vec3::Zero()}}, s);
  double worst = 0;
  for (double nu : {0.2, 0.5, 1.0, 1.5, 2.0, 3.0}) {
    ASSERT_TRUE(meem.count(nu)) << nu;
    const double w = std::sqrt(nu * g);
    const solver::FrequencyResult r = solver.solve(w);
    ASSERT_TRUE(r.ok) << r.error;
    const Row& m = meem.at(nu);
    const double e[4] = {std::abs(r.added_mass(2, 2) / rho - m.A33) / scale.A33,
                         std::abs(r.damping(2, 2) / (rho * w) - m.B33) / scale.B33,
                         std::abs(r.added_mass(0, 0) / rho - m.A11) / scale.A11,
                         std::abs(r.damping(0, 0) / (rho * w) - m.B11) / scale.B11};
    for (int k = 0; k < 4; ++k) {
      EXPECT_LT(e[k], 0.02) << "nu " << nu << " coefficient " << k << " (A33 B33 A11 B11)";
      worst = std::max(worst, e[k]);
    }
  }
  std::printf("remeshed cylinder h = 0.1 a: %d panels, worst deviation from MEEM %.4f of the maximum\n",
              remeshed.mesh.panel_count(), worst);
}

}  // namespace
