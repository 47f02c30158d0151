// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Test helpers for seabem::loads: a FrequencyResult assembled by hand from given panel potentials
// with exactly the solver's force formulas (docs/conventions.md), so that load identities can be
// checked without the BEM solve.
#include <Eigen/Geometry>
#include <cmath>
#include <complex>

#include "seabem/loads/loads.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::test {

using cplx = std::complex<double>;

/// Generalised normals (n, (c - ref) x n), N x 6.
inline Eigen::MatrixXd generalised_normals(const Mesh& m, const Vec3& ref) {
  Eigen::MatrixXd n6(m.panel_count(), 6);
  for (int f = 0; f < m.panel_count(); ++f) {
    const Vec3 n = m.normal(f), rn = (m.centroid(f) - ref).cross(n);
    n6.row(f) << n.transpose(), rn.transpose();
  }
  return n6;
}

/// Deep-water incident potential at the panel centroids (z clipped at 0), N x n_headings, per m.
inline Eigen::MatrixXcd incident_potential(const Mesh& m, double omega, double g, const std::vector<double>& headings) {
  const double k = omega * omega / g;
  Eigen::MatrixXcd phi(m.panel_count(), static_cast<Eigen::Index>(headings.size()));
  for (std::size_t h = 0; h < headings.size(); ++h)
    for (int f = 0; f < m.panel_count(); ++f) {
      const Vec3 c = m.centroid(f);
      phi(f, static_cast<Eigen::Index>(h)) =
          -cplx(0, 1) * g / omega * std::exp(k * std::min(c.z(), 0.0)) *
          std::exp(cplx(0, 1) * k * (c.x() * std::cos(headings[h]) + c.y() * std::sin(headings[h])));
    }
  return phi;
}

/// A FrequencyResult from panel potentials with the solver's formulas: A = -rho Re int phi_j n_i,
/// B = -omega rho Im int phi_j n_i, F = -i omega rho int phi n_i.
inline solver::FrequencyResult result_from_potentials(const Mesh& m, const Vec3& ref, double omega, double rho,
                                                      const Eigen::MatrixXcd& phi_rad, const Eigen::MatrixXcd& phi_inc,
                                                      const Eigen::MatrixXcd& phi_dif) {
  solver::FrequencyResult r;
  r.omega = omega;
  r.ok = true;
  const Eigen::MatrixXcd Nw = (generalised_normals(m, ref).transpose() * m.areas.asDiagonal()).cast<cplx>();
  const Eigen::MatrixXcd Irad = Nw * phi_rad;
  r.added_mass = -rho * Irad.real();
  r.damping = -omega * rho * Irad.imag();
  const cplx pf(0, -omega * rho);
  r.froude_krylov = (pf * (Nw * phi_inc)).transpose();
  r.diffraction = (pf * (Nw * phi_dif)).transpose();
  r.excitation = r.froude_krylov + r.diffraction;
  r.radiation_potential = phi_rad;
  r.incident_potential = phi_inc;
  r.diffraction_potential = phi_dif;
  // Zero speed: p = i omega rho phi; radiation per unit displacement (phi = -i omega phi_v).
  r.radiation_pressure = (rho * omega * omega) * phi_rad;
  r.incident_pressure = cplx(0, omega * rho) * phi_inc;
  r.diffraction_pressure = cplx(0, omega * rho) * phi_dif;
  r.encounter_omega.assign(static_cast<std::size_t>(phi_inc.cols()), omega);
  return r;
}

/// Smooth made-up complex field on the panels (a stand-in for scattered/radiated potentials).
inline Eigen::MatrixXcd smooth_field(const Mesh& m, int columns, double scale, double length) {
  Eigen::MatrixXcd phi(m.panel_count(), columns);
  for (int j = 0; j < columns; ++j)
    for (int f = 0; f < m.panel_count(); ++f) {
      const Vec3 c = m.centroid(f) / length;
      phi(f, j) = scale * cplx(std::cos(1.3 * c.x() + 0.7 * j) + 0.4 * c.y() * c.z() + 0.1 * j,
                               std::sin(2.1 * c.x() * (j + 1)) - 0.3 * c.z() + 0.2 * c.y());
    }
  return phi;
}

}  // namespace seabem::test
