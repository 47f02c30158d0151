// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Panel pressures for ParaView: for one frequency and one heading, the complex first-order
/// pressure on every hull panel (docs/output_formats.md), exp(-i omega t), per metre of wave
/// amplitude, phase relative to the incident wave at the origin:
///   incident    p_I = i omega rho phi_I
///   diffraction p_D = i omega rho phi_D                  (scattered part)
///   radiation   p_R = i omega rho sum_j phi_j (-i omega X_j)   (phi_j per unit velocity, X = RAO)
///   total       p_I + p_D + p_R                          (hydrodynamic pressure)
///   hydrostatic -rho g (X_3 + X_4 (y - y_r) - X_5 (x - x_r))  (first-order restoring pressure
///               of the moving panel, not part of "total"; Newman 1977, sec. 6.16)
/// Each complex field is written as name_re, name_im, name_abs by seabem::write_vtk.
#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "seabem/mesh/mesh.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::io {

struct PanelPressures {
  Eigen::VectorXcd incident, diffraction, radiation, total;  ///< N complex, Pa per m of wave amplitude
  Eigen::VectorXcd hydrostatic;                              ///< N complex (empty without RAOs)
};

/// Pressures on the hull panels of `result` (its panel arrays follow Solver::hull_mesh()).
/// panel_body: Solver::hull_body() (N); rao: n_headings x 6Nb (empty: no radiation / hydrostatic
/// part); reference_points: per body (m). Throws seabem::Error when the result holds no panel
/// values (SolverSettings::keep_panel_values off) or sizes disagree.
PanelPressures panel_pressures(const solver::FrequencyResult& result, int heading_index,
                               const Eigen::VectorXi& panel_body, const Eigen::MatrixXcd& rao,
                               const std::vector<Eigen::Vector3d>& reference_points, const Mesh& hull, double rho,
                               double g);

/// Writes the pressures of one frequency and heading on `hull` (Solver::hull_mesh()) to a .vtk or
/// .vtp file (atomic), fields pressure_incident, pressure_diffraction, pressure_radiation,
/// pressure_total and, with RAOs, pressure_hydrostatic.
void write_pressure_vtk(const std::filesystem::path& path, const Mesh& hull, const Eigen::VectorXi& panel_body,
                        const solver::FrequencyResult& result, int heading_index, const Eigen::MatrixXcd& rao,
                        const std::vector<Eigen::Vector3d>& reference_points, double rho, double g);

}  // namespace seabem::io
