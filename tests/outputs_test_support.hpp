// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A synthetic two-body hydrodynamic database for the writer tests: every entry distinct and
// non-symmetric so that a transposed, conjugated or mis-scaled value cannot pass unnoticed.
#include <cmath>
#include <complex>
#include <limits>

#include "seabem/io/hydro_database.hpp"

namespace seabem::test {

inline io::HydroDatabase synthetic_database(bool with_failed_frequency = false) {
  using cd = std::complex<double>;
  io::HydroDatabase db;
  db.title = "synthetic";
  db.rho = 1025.0;
  db.g = 9.81;
  db.depth = 40.0;
  db.ulen = 2.0;  // not 1, so that every power of L in the nondimensionalisation matters
  db.body_names = {"hull_a", "hull_b"};
  db.reference_points = {Eigen::Vector3d(1, 0, -0.5), Eigen::Vector3d(-2, 3, 0.25)};
  db.headings_deg = {180.0, 135.0, 90.0};
  const int n = 12;
  const int nh = 3;
  const double omegas[3] = {1.5, 0.5, 1.0};  // deliberately not sorted
  for (int w = 0; w < 3; ++w) {
    solver::FrequencyResult r;
    r.omega = omegas[w];
    r.wavenumber = omegas[w] * omegas[w] / db.g * 1.01;
    r.ok = !(with_failed_frequency && w == 2);
    r.added_mass.resize(n, n);
    r.damping.resize(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        r.added_mass(i, j) = 1000.0 * (1 + i) + 37.0 * j + 11.0 * w + (i == j ? 5e4 : 0.0);
        r.damping(i, j) = 300.0 * (1 + j) - 17.0 * i + 5.0 * w;
      }
    r.froude_krylov.resize(nh, n);
    r.diffraction.resize(nh, n);
    for (int h = 0; h < nh; ++h)
      for (int i = 0; i < n; ++i) {
        r.froude_krylov(h, i) = cd(1.0e4 * (1 + i) + 100.0 * h, -3.0e3 * (1 + h) + 10.0 * i + w);
        r.diffraction(h, i) = cd(-2.0e3 * (1 + h) + 7.0 * i, 4.0e3 + 13.0 * i - 50.0 * w);
      }
    r.excitation = r.froude_krylov + r.diffraction;
    db.results.push_back(r);
    Eigen::MatrixXcd rao(nh, n);
    for (int h = 0; h < nh; ++h)
      for (int i = 0; i < n; ++i) rao(h, i) = cd(0.1 * (1 + i) + 0.01 * h, -0.05 * (1 + h) + 0.003 * i + 0.02 * w);
    db.raos.push_back(rao);
  }
  solver::FrequencyResult z, inf;
  z.kind = green::Kind::ZeroFrequency;
  inf.kind = green::Kind::InfiniteFrequency;
  z.ok = inf.ok = true;
  z.added_mass.resize(n, n);
  inf.added_mass.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      z.added_mass(i, j) = 2000.0 + 3.0 * i - 7.0 * j;
      inf.added_mass(i, j) = 1500.0 - 2.0 * i + 9.0 * j;
    }
  z.omega = 0.0;
  inf.omega = std::numeric_limits<double>::infinity();
  db.zero_frequency = z;
  db.infinite_frequency = inf;
  db.hydrostatic_stiffness.resize(n, n);
  db.mass_matrix.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      db.hydrostatic_stiffness(i, j) = 1.0e5 * (1 + i) - 1.0e3 * j;
      db.mass_matrix(i, j) = (i == j ? 4.0e4 : 0.0) + 10.0 * i + j;
    }
  return db;
}

}  // namespace seabem::test
