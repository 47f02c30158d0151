// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/vtk.hpp"

#include "seabem/error.hpp"
#include "seabem/mesh/io.hpp"

namespace seabem::io {

PanelPressures panel_pressures(const solver::FrequencyResult& r, int heading, const Eigen::VectorXi& panel_body,
                               const Eigen::MatrixXcd& rao, const std::vector<Eigen::Vector3d>& reference_points,
                               const Mesh& hull, double rho, double g) {
  const Eigen::Index n = hull.panel_count();
  SEABEM_REQUIRE(r.incident_potential.rows() == n && r.diffraction_potential.rows() == n,
                 "panel pressures: the result holds no panel potentials for this mesh (keep_panel_values off?)");
  SEABEM_REQUIRE(heading >= 0 && heading < r.incident_potential.cols() && heading < r.diffraction_potential.cols(),
                 "panel pressures: heading index out of range");
  SEABEM_REQUIRE(panel_body.size() == n, "panel pressures: one body index per panel expected");
  const std::complex<double> iwr(0.0, r.omega * rho);  // p = i omega rho phi (docs/conventions.md)
  PanelPressures p;
  p.incident = iwr * r.incident_potential.col(heading);
  p.diffraction = iwr * r.diffraction_potential.col(heading);
  p.radiation = Eigen::VectorXcd::Zero(n);
  if (rao.size() > 0) {
    SEABEM_REQUIRE(
        heading < rao.rows() && r.radiation_potential.rows() == n && r.radiation_potential.cols() == rao.cols(),
        "panel pressures: RAO / radiation potential sizes disagree");
    // Body velocity U_j = -i omega X_j for exp(-i omega t).
    const Eigen::VectorXcd velocity = std::complex<double>(0.0, -r.omega) * rao.row(heading).transpose();
    p.radiation = iwr * (r.radiation_potential * velocity);
    p.hydrostatic.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const int b = panel_body(i);
      const Eigen::Vector3d ref = static_cast<std::size_t>(b) < reference_points.size()
                                      ? reference_points[static_cast<std::size_t>(b)]
                                      : Eigen::Vector3d::Zero();
      const Eigen::Vector3d x = hull.centroid(static_cast<int>(i)) - ref;
      const auto X = [&](int k) { return rao(heading, 6 * b + k); };
      // Vertical displacement of the panel: X3 + (theta x r)_z = X3 + X4 y - X5 x.
      p.hydrostatic(i) = -rho * g * (X(2) + X(3) * x(1) - X(4) * x(0));
    }
  }
  p.total = p.incident + p.diffraction + p.radiation;
  return p;
}

void write_pressure_vtk(const std::filesystem::path& path, const Mesh& hull, const Eigen::VectorXi& panel_body,
                        const solver::FrequencyResult& result, int heading_index, const Eigen::MatrixXcd& rao,
                        const std::vector<Eigen::Vector3d>& reference_points, double rho, double g) {
  const PanelPressures p = panel_pressures(result, heading_index, panel_body, rao, reference_points, hull, rho, g);
  std::vector<PanelField> fields = {{"pressure_incident", p.incident},
                                    {"pressure_diffraction", p.diffraction},
                                    {"pressure_radiation", p.radiation},
                                    {"pressure_total", p.total}};
  if (p.hydrostatic.size() > 0) fields.push_back({"pressure_hydrostatic", p.hydrostatic});
  write_vtk(path, hull, fields);
}

}  // namespace seabem::io
