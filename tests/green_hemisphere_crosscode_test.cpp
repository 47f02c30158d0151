// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end check of the Green function's S and D (signs, jump convention, wave term,
// quadrature) through a minimal in-test source-distribution solve on the floating hemisphere
// hemisphere_n512 (surge, heave) and the catamaran usvcat_n960 (6 DOF, warped quads, waterline
// panels) against Capytaine 3.0 on the same meshes (shared/reference/capytaine/, no lid,
// deep water). This is not the solver
// module: a dense Eigen LU of (I/2 - D/(4 pi)) sigma = n_dof, phi = -S sigma/(4 pi),
// F = -i omega rho int phi n dS = (i omega A - B) U (docs/conventions.md).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <array>
#include <map>
#include <numbers>

#include "seabem/core/dofs.hpp"
#include "seabem/green/green.hpp"
#include "seabem/mesh/io.hpp"
#include "test_support.hpp"

using namespace seabem;
using namespace seabem::green;

// Tolerance: 0.5 % of the largest value of each coefficient over kR = 0.1, 0.5, 1, 2 (measured
// 2026-12-12: <= 0.22 % of the maximum, <= 0.65 % of each value — well inside the 2 % target).
TEST(GreenHemisphereCrosscode, AddedMassAndDampingMatchCapytaineOnSameMesh) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n512.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/hemisphere_surge_heave.csv");
  const Mesh m = read_mesh(test::shared_dir() / "meshes/hemisphere_n512.gdf");
  ASSERT_EQ(m.panel_count(), 512);
  const test::Table ref = test::read_csv(test::shared_dir() / "reference/capytaine/hemisphere_surge_heave.csv");
  const double rho = 1025, g = 9.81, R = 1.0, pi = std::numbers::pi;
  const double vol = 2.0 / 3.0 * pi * R * R * R;
  const int n = m.panel_count();
  struct Row {
    double kR, A_ref, B_ref, A, B;
    int dof;
  };
  std::vector<Row> rows;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    if (ref.text(r, "mesh") != "hemisphere_n512" || ref.text(r, "lid") != "False") continue;
    const double kR = ref.number(r, "kR");
    if (!(std::abs(kR - 0.1) < 1e-9 || std::abs(kR - 0.5) < 1e-9 || std::abs(kR - 1.0) < 1e-9 ||
          std::abs(kR - 2.0) < 1e-9))
      continue;
    rows.push_back({kR, ref.number(r, "A_nd"), ref.number(r, "B_nd"), 0, 0, ref.text(r, "dof") == "Surge" ? 0 : 2});
  }
  ASSERT_EQ(rows.size(), 8u);
  for (Row& row : rows) {
    GreenSettings s;
    s.kind = Kind::Wave;
    s.g = g;
    s.omega = std::sqrt(row.kR * g / R);
    const auto G = make_green_function(s);
    MatrixXcdR S, D;
    assemble_dense(*G, {&m.centroids, &m.normals}, m, S, D);
    // Fluid-side limit of dphi/dn for phi = -(1/4pi) int sigma G: sigma/2 - (1/4pi) D sigma.
    MatrixXcdR A = -D / (4 * pi);
    A.diagonal().array() += 0.5;
    Eigen::VectorXcd rhs(n);
    for (int i = 0; i < n; ++i) rhs(i) = m.normals(i, row.dof);
    const Eigen::VectorXcd sigma = A.partialPivLu().solve(rhs);
    const Eigen::VectorXcd phi = -S * sigma / (4 * pi);
    cplx I = 0;
    for (int i = 0; i < n; ++i) I += phi(i) * m.normals(i, row.dof) * m.areas(i);
    row.A = -rho * I.real() / (rho * vol);
    row.B = -s.omega * rho * I.imag() / (rho * s.omega * vol);
  }
  for (int dof : {0, 2}) {
    double amax = 0, bmax = 0;
    for (const Row& r : rows)
      if (r.dof == dof) amax = std::max(amax, std::abs(r.A_ref)), bmax = std::max(bmax, std::abs(r.B_ref));
    for (const Row& r : rows) {
      if (r.dof != dof) continue;
      std::printf("%s kR=%.1f: A %.5f (Capytaine %.5f), B %.5f (Capytaine %.5f)\n", dof == 0 ? "surge" : "heave", r.kR,
                  r.A, r.A_ref, r.B, r.B_ref);
      EXPECT_NEAR(r.A, r.A_ref, 0.005 * amax) << dof << " " << r.kR;
      EXPECT_NEAR(r.B, r.B_ref, 0.005 * bmax) << dof << " " << r.kR;
    }
  }
}

// Catamaran usvcat_n960, deep water, omega = 0.5 and 1.5 rad/s, diagonal added mass and damping of
// the 6 rigid DOF about the CoG (0, 0, 0.45) against Capytaine 3.0 (usvcat_n960_radiation.csv).
// Tolerance: 1 % of each coefficient's maximum over the reference frequencies (the README's
// measure; measured 2026-12-12: <= 0.11 %).
TEST(GreenHemisphereCrosscode, CatamaranDiagonalRadiationMatchesCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_radiation.csv");
  const Mesh m = read_mesh(test::shared_dir() / "meshes/usvcat_n960.gdf");
  ASSERT_EQ(m.panel_count(), 960);
  const test::Table ref = test::read_csv(test::shared_dir() / "reference/capytaine/usvcat_n960_radiation.csv");
  const double rho = 1025, g = 9.81, pi = std::numbers::pi;
  const std::vector<std::string> names = dof_names({m.name});  // one body: "Surge" .. "Yaw", as Capytaine
  std::array<double, 6> amax{}, bmax{};
  std::map<std::pair<int, int>, std::pair<double, double>> expect;  // (omega * 10, dof) -> (A, B)
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    if (ref.text(r, "water_depth") != "inf" || ref.text(r, "dof_i") != ref.text(r, "dof_j")) continue;
    const int d = static_cast<int>(std::find(names.begin(), names.end(), ref.text(r, "dof_i")) - names.begin());
    ASSERT_LT(d, 6);
    const double A = ref.number(r, "added_mass"), B = ref.number(r, "damping");
    amax[static_cast<std::size_t>(d)] = std::max(amax[static_cast<std::size_t>(d)], std::abs(A));
    bmax[static_cast<std::size_t>(d)] = std::max(bmax[static_cast<std::size_t>(d)], std::abs(B));
    expect[{static_cast<int>(std::lround(10 * ref.number(r, "omega"))), d}] = {A, B};
  }
  const int n = m.panel_count();
  Eigen::MatrixXcd N(n, 6);
  for (int i = 0; i < n; ++i) {
    const Vec3 nn = m.normal(i), rn = (m.centroid(i) - Vec3(0, 0, 0.45)).cross(m.normal(i));
    for (int k = 0; k < 3; ++k) N(i, k) = nn[k], N(i, 3 + k) = rn[k];
  }
  for (int w10 : {5, 15}) {
    GreenSettings s;
    s.g = g;
    s.omega = w10 / 10.0;
    MatrixXcdR S, D;
    assemble_dense(*make_green_function(s), {&m.centroids, &m.normals}, m, S, D);
    MatrixXcdR A = -D / (4 * pi);
    A.diagonal().array() += 0.5;
    const MatrixXcdR phi = -S * A.partialPivLu().solve(N) / (4 * pi);
    for (int d = 0; d < 6; ++d) {
      cplx I = 0;
      for (int i = 0; i < n; ++i) I += phi(i, d) * N(i, d) * m.areas(i);
      const auto it = expect.find({w10, d});
      ASSERT_NE(it, expect.end());
      const double Am = -rho * I.real(), Bm = -s.omega * rho * I.imag();
      const auto ud = static_cast<std::size_t>(d);
      std::printf("usvcat_n960 omega %.1f %-5s: A %.6g (Capytaine %.6g), B %.6g (Capytaine %.6g)\n", s.omega,
                  names[ud].c_str(), Am, it->second.first, Bm, it->second.second);
      EXPECT_NEAR(Am, it->second.first, 0.01 * amax[ud]) << names[ud] << " omega " << s.omega;
      EXPECT_NEAR(Bm, it->second.second, 0.01 * bmax[ud]) << names[ud] << " omega " << s.omega;
    }
  }
}
