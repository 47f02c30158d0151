// SPDX-License-Identifier: GPL-3.0-or-later
// Panel pressures for VTK: p = i omega rho phi (docs/conventions.md, linearised Bernoulli), the
// radiation part from the RAOs with body velocity -i omega X (exp(-i omega t)), and the
// first-order hydrostatic pressure -rho g (X3 + X4 y - X5 x) (Newman 1977, sec. 6.16).
// Hand-computed values, exact to 1e-9 relative.
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "seabem/error.hpp"
#include "seabem/io/vtk.hpp"

namespace fs = std::filesystem;
using namespace seabem;
using cd = std::complex<double>;

namespace {
Mesh two_panels() {
  Points v(6, 3);
  v << 0, 0, -1, 1, 0, -1, 1, 1, -1, 0, 1, -1, 3, 0, -1, 3, 1, -1;
  Faces f(2, 4);
  f << 0, 3, 2, 1, 1, 2, 5, 4;  // two bottom quads, normal -z
  return make_mesh(v, f);
}

solver::FrequencyResult result_for(const Mesh& m) {
  solver::FrequencyResult r;
  r.ok = true;
  r.omega = 2.0;
  const int n = m.panel_count();
  r.incident_potential = Eigen::MatrixXcd::Zero(n, 1);
  r.diffraction_potential = Eigen::MatrixXcd::Zero(n, 1);
  r.radiation_potential = Eigen::MatrixXcd::Zero(n, 6);
  r.incident_potential(0, 0) = cd(1, 2);
  r.diffraction_potential(1, 0) = cd(0, -0.5);
  r.radiation_potential(0, 2) = 0.5;  // heave potential per unit velocity
  r.radiation_potential(1, 4) = cd(0, 0.25);
  return r;
}
}  // namespace

TEST(OutputsVtk, PressuresHandComputed) {
  const Mesh m = two_panels();
  const auto r = result_for(m);
  Eigen::MatrixXcd rao = Eigen::MatrixXcd::Zero(1, 6);
  rao(0, 2) = 1.0;  // heave 1 m/m
  rao(0, 4) = 0.1;  // pitch 0.1 rad/m
  const double rho = 1000, g = 9.81;
  const Eigen::Vector3d ref(1, 0, 0);
  const auto p = io::panel_pressures(r, 0, Eigen::VectorXi::Zero(2), rao, {ref}, m, rho, g);
  // Panel 0: p_I = i 2 1000 (1 + 2i) = -4000 + 2000i.
  EXPECT_NEAR(std::abs(p.incident(0) - cd(-4000, 2000)), 0, 1e-9);
  // Panel 1: p_D = i 2 1000 (-0.5i) = 1000.
  EXPECT_NEAR(std::abs(p.diffraction(1) - cd(1000, 0)), 0, 1e-9);
  // Panel 0 radiation: i 2 1000 * 0.5 * (-2i * 1) = 2000.
  EXPECT_NEAR(std::abs(p.radiation(0) - cd(2000, 0)), 0, 1e-9);
  // Panel 1 radiation: i 2 1000 * 0.25i * (-2i * 0.1) = i 2000 * 0.25i * (-0.2i) = 100 i.
  EXPECT_NEAR(std::abs(p.radiation(1) - cd(0, 100)), 0, 1e-9);
  EXPECT_NEAR(std::abs(p.total(0) - (p.incident(0) + p.diffraction(0) + p.radiation(0))), 0, 1e-9);
  // Hydrostatic: centroids x = 0.5 and 2 (x - x_ref = -0.5 and 1): -rho g (1 - 0.1 (x - x_r)).
  EXPECT_NEAR(p.hydrostatic(0).real(), -rho * g * (1 + 0.05), 1e-9);
  EXPECT_NEAR(p.hydrostatic(1).real(), -rho * g * (1 - 0.1), 1e-9);
}

TEST(OutputsVtk, WritesFieldsAndRejectsMissingPanelValues) {
  const Mesh m = two_panels();
  auto r = result_for(m);
  const fs::path p = seabem::test::test_temp_dir("seabem_outputs_vtk") / "p.vtk";
  fs::create_directories(p.parent_path());
  io::write_pressure_vtk(p, m, Eigen::VectorXi::Zero(2), r, 0, Eigen::MatrixXcd::Zero(1, 6), {Eigen::Vector3d::Zero()},
                         1025, 9.81);
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  for (const char* name : {"pressure_incident_re", "pressure_diffraction_im", "pressure_radiation_abs",
                           "pressure_total_re", "pressure_hydrostatic_re"})
    EXPECT_NE(s.str().find(name), std::string::npos) << name;
  r.incident_potential.resize(0, 0);
  EXPECT_THROW(io::write_pressure_vtk(p, m, Eigen::VectorXi::Zero(2), r, 0, {}, {}, 1025, 9.81), Error);
  EXPECT_THROW(io::panel_pressures(result_for(m), 3, Eigen::VectorXi::Zero(2), {}, {}, m, 1025, 9.81), Error);
}
