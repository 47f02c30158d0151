// SPDX-License-Identifier: GPL-3.0-or-later
// The writers on real solver results: the AQWA box barge (tests/data/aqwa/box_barge.dat) read,
// solved at two frequencies, RAOs from the equation of motion, then
//  - the VTK panel pressures integrated over the hull, F_i = -int p n_i dS, give back the
//    solver's excitation (incident + diffraction pressure) and the radiation force
//    (omega^2 A + i omega B) X (radiation pressure) of docs/conventions.md, relative 1e-9 of the
//    largest force (same centroid quadrature as the solver: an exact consistency check of the
//    pressure signs and the -i omega X body velocity);
//  - WAMIT, NetCDF and VTK files are written for that database.
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <filesystem>
#include <limits>
#include <numbers>

#include "aqwa_deck.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/io/netcdf.hpp"
#include "seabem/io/vtk.hpp"
#include "seabem/io/wamit.hpp"

namespace fs = std::filesystem;
using namespace seabem;
using cd = std::complex<double>;

TEST(OutputsIntegration, AqwaBoxPressuresIntegrateToSolverForces) {
  const auto deck = app::read_aqwa_deck(fs::path(SEABEM_SOURCE_DIR) / "tests" / "data" / "aqwa" / "box_barge.dat");
  const auto& cfg = deck.config;
  const auto& spec = cfg.bodies[0];
  const Mesh wetted = subset(deck.meshes[0], deck.meshes[0].panels_in(Zone::Diffracting));
  solver::SolverSettings ss;
  ss.rho = cfg.rho;
  ss.g = cfg.g;
  ss.depth = cfg.depth;
  for (double h : cfg.headings_deg) ss.headings.push_back(h * std::numbers::pi / 180.0);
  ss.kochin = false;
  const solver::Solver solver({solver::RigidBody{"structure1", wetted, *spec.cog}}, ss);

  HydroInput hi;
  hi.rho = cfg.rho;
  hi.g = cfg.g;
  hi.mass = spec.mass;
  hi.cog = *spec.cog;
  hi.reference_point = *spec.cog;
  const Hydrostatics hs = compute_hydrostatics(wetted, hi);
  const Eigen::MatrixXd M = solver::rigid_body_mass_matrix(spec.mass, *spec.cog, *spec.inertia, *spec.cog);
  const Eigen::MatrixXd C = hs.stiffness;

  io::HydroDatabase db;
  db.title = "aqwa box";
  db.rho = cfg.rho;
  db.g = cfg.g;
  db.depth = cfg.depth;
  db.headings_deg = cfg.headings_deg;
  db.body_names = {"structure1"};
  db.reference_points = {*spec.cog};
  db.hydrostatic_stiffness = C;
  db.mass_matrix = M;
  for (double w : {0.6, 1.2}) {
    const auto r = solver.solve(w);
    ASSERT_TRUE(r.ok) << r.error;
    db.results.push_back(r);
    db.raos.push_back(solver::motion_rao(r, M, C));
  }

  const Mesh& hull = solver.hull_mesh();
  const Eigen::MatrixXd& gn = solver.generalised_normals();  // N x 6
  for (std::size_t k = 0; k < db.results.size(); ++k) {
    const auto& r = db.results[k];
    for (int h = 0; h < static_cast<int>(db.headings_deg.size()); ++h) {
      const auto p = io::panel_pressures(r, h, solver.hull_body(), db.raos[k], db.reference_points, hull, db.rho, db.g);
      Eigen::VectorXcd f_exc = Eigen::VectorXcd::Zero(6), f_rad = Eigen::VectorXcd::Zero(6);
      for (int q = 0; q < hull.panel_count(); ++q)
        for (int i = 0; i < 6; ++i) {
          f_exc(i) -= (p.incident(q) + p.diffraction(q)) * gn(q, i) * hull.areas(q);
          f_rad(i) -= p.radiation(q) * gn(q, i) * hull.areas(q);
        }
      const Eigen::VectorXcd expect_exc = r.excitation.row(h).transpose();
      const Eigen::VectorXcd X = db.raos[k].row(h).transpose();
      const Eigen::VectorXcd expect_rad =
          (r.omega * r.omega * r.added_mass.cast<cd>() + cd(0, r.omega) * r.damping.cast<cd>()) * X;
      const double scale = expect_exc.cwiseAbs().maxCoeff();
      EXPECT_LT((f_exc - expect_exc).cwiseAbs().maxCoeff(), 1e-9 * scale) << "omega " << r.omega << " heading " << h;
      EXPECT_LT((f_rad - expect_rad).cwiseAbs().maxCoeff(), 1e-9 * scale) << "omega " << r.omega << " heading " << h;
      // Hydrostatic pressure: on a wall-sided box only the bottom (n_z = -1, area = waterplane)
      // carries it, so its heave force is -(C33 X3 + C34 X4 + C35 X5) exactly
      // (docs/conventions.md hydrostatics, waterplane integrals about the reference point).
      cd f_hs = 0;
      for (int q = 0; q < hull.panel_count(); ++q) f_hs -= p.hydrostatic(q) * gn(q, 2) * hull.areas(q);
      const cd expect_hs = -(C.row(2).cast<cd>() * X)(0);
      EXPECT_LT(std::abs(f_hs - expect_hs), 1e-9 * std::abs(C(2, 2))) << "omega " << r.omega << " heading " << h;
    }
  }

  const fs::path dir = seabem::test::test_temp_dir("seabem_outputs_integration");
  fs::remove_all(dir);
  EXPECT_EQ(io::write_wamit(db, dir / "box").size(), 6u);
  io::write_netcdf(db, dir / "box.nc");
  io::write_pressure_vtk(dir / "box_pressure.vtk", hull, solver.hull_body(), db.results[0], 2, db.raos[0],
                         db.reference_points, db.rho, db.g);
  for (const char* f : {"box.1", "box.3", "box.4", "box.hst", "box.nc", "box_pressure.vtk"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
}

// The check of a results table before it is written: a non-finite cell is an error naming the file,
// the column and the row's omega, heading and DOF; a finite table passes.
TEST(CsvTableFinite, NonFiniteCellNamesFileColumnAndRow) {
  seabem::io::CsvTable t({"test"}, {"omega", "heading_deg", "dof", "amplitude"});
  t.row({"1", "180", "Heave", seabem::io::CsvTable::num(0.5)});
  EXPECT_NO_THROW(t.require_finite("rao.csv"));
  t.row({"2", "90", "Roll", seabem::io::CsvTable::num(std::numeric_limits<double>::quiet_NaN())});
  try {
    t.require_finite("out/rao.csv");
    ADD_FAILURE() << "no error for a nan cell";
  } catch (const seabem::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(
        what.find("rao.csv: the result 'amplitude' is not finite (nan) at omega = 2, heading_deg = 90, dof = Roll"),
        std::string::npos)
        << what;
  }
}
