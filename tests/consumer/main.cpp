// SPDX-License-Identifier: GPL-3.0-or-later
// A program built against an installed seabem: a hemisphere's heave radiation at one frequency, its
// hydrostatics, and the database record written as NetCDF (the file name is the first argument).
#include <cmath>
#include <iostream>
#include <numbers>

#include "seabem/io/hydro_database.hpp"
#include "seabem/io/netcdf.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/solver/solver.hpp"
#include "seabem/version.hpp"

int main(int argc, char** argv) {
  seabem::HullSpec spec;
  spec.kind = seabem::HullKind::Hemisphere;
  spec.radius = 1.0;
  spec.resolution = 8;
  const seabem::Mesh hull = seabem::generate_hull(spec);
  const double v0 = 2.0 / 3.0 * std::numbers::pi;
  const double volume = seabem::compute_hydrostatics(hull).volume;
  seabem::solver::SolverSettings settings;
  settings.headings = {std::numbers::pi};
  const seabem::solver::Solver solver({seabem::solver::RigidBody{"hemisphere", hull, {0, 0, 0}}}, settings);
  seabem::io::HydroDatabase db;
  db.title = "consumer";
  db.body_names = {"hemisphere"};
  db.headings_deg = {180};
  db.results.push_back(solver.solve(1.0));
  if (argc > 1) seabem::io::write_netcdf(db, argv[1]);
  // Hulme (1982): A33 / (rho V) of a hemisphere lies between 0.5 and 0.9 at every frequency.
  const double a33 = db.results[0].added_mass(2, 2) / (1025.0 * v0);
  std::cout << seabem::build_id() << ": volume / (2/3 pi) " << volume / v0 << ", A33 / (rho V) " << a33 << "\n";
  const bool ok = std::abs(volume / v0 - 1) < 0.02 && a33 > 0.5 && a33 < 0.9;
  return ok ? 0 : 1;
}
