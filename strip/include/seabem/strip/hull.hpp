// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The hull as a row of sections (docs/strip.md): sections cut from a mesh and the hydrostatics
/// integrated from them along x, the strip theory's restoring.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "seabem/mesh/mesh.hpp"
#include "seabem/strip/section.hpp"

namespace seabem::strip {

/// The section of the mesh's diffracting panels at x (seabem::cut_at_x).
Section section_of(const Mesh& mesh, double x);

/// Integrals over one section (m^n): the area below z = 0 and its first moments (int y dA,
/// int z dA), and over the waterline (the contours' ends on z = 0): breadth, int y dy, int y^2 dy.
struct SectionProperties {
  double area = 0, y_moment = 0, z_moment = 0;
  double breadth = 0, waterline_y = 0, waterline_y2 = 0;
};
SectionProperties properties(const Section& section);

/// Volume (m^3), centre of buoyancy (m) and the 6x6 restoring matrix about the origin of a hull
/// from its sections (mass = rho V, CoG given), in the form of seabem::compute_hydrostatics
/// (hydrostatics.hpp): each property integrated along x by a 2-point Gauss rule between the mesh's
/// vertex stations (exact: between stations the integrands are polynomials of degree <= 3 in x).
struct StripHydrostatics {
  double volume = 0;
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
};
StripHydrostatics strip_hydrostatics(const Mesh& mesh, const Eigen::Vector3d& cog, double rho = 1025.0,
                                     double g = 9.81);

/// A contour resampled to n segments of equal length along it (the close-fit method's unknowns; the
/// polyline's own points are kept where they fall).
std::vector<Vec2> resampled(const std::vector<Vec2>& contour, int segments);

struct StripOptions {
  int stations = 30;              ///< sections, at the midpoints of equal intervals over the mesh's length
  int segments_per_contour = 40;  ///< close-fit segments of each section contour
  double rho = 1025.0, g = 9.81;
};

/// Zero-speed strip theory (Salvesen, Tuck and Faltinsen 1970 with U = 0): the 6x6 added mass and
/// damping about the origin from the sections' sway, heave and roll coefficients integrated along x
/// (midpoint rule over the stations): A22 = int a22, A24 = int a24, A26 = int x a22, A33 = int a33,
/// A35 = -int x a33, A44 = int a44, A46 = int x a24, A55 = int x^2 a33, A66 = int x^2 a22 and their
/// transposes; surge is left out (zero) as strip theory does.
struct StripCoefficients {
  double omega = 0;
  Eigen::Matrix<double, 6, 6> added_mass = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> damping = Eigen::Matrix<double, 6, 6>::Zero();
};
StripCoefficients strip_radiation(const Mesh& mesh, double omega, const StripOptions& options = {});

/// The strip theory's response to one regular wave (deep water): wave frequency omega (rad/s),
/// heading beta (rad, direction of propagation, pi = head seas), ship speed U (m/s along +x).
/// The sections are solved at the encounter frequency omega_e = omega - k U cos(beta) (> 0: head
/// and bow seas, beam seas, and following seas slower than the waves); the coefficients get the
/// Salvesen-Tuck-Faltinsen speed terms (seabem/solver/stf.hpp, no transom terms); the excitation is
/// the sections' Froude-Krylov and Haskind-form diffraction forces integrated along x
/// (F2 = int f2, F3 = int f3, F4 = int f4, F5 = -int x f3, F6 = int x f2) with STF's speed term on
/// the diffraction. RAOs solve [-omega_e^2 (M + A) - i omega_e B + C] x = F over the DOFs `dofs`
/// (0-based, e.g. {2, 4}: heave and pitch; surge has no strip coefficients), about the origin,
/// per metre of wave amplitude, phases relative to the wave crest at the origin.
struct StripResponse {
  double omega = 0, omega_e = 0, heading = 0;
  StripCoefficients coefficients;                             ///< at omega_e, with the speed terms
  Eigen::Matrix<cplx, 6, 1> froude_krylov, diffraction, rao;  ///< N/m, N m/m; m/m, rad/m (0 outside dofs)
  /// The sections' damping integrated along x against their radiated waves' energy flux, the
  /// largest |ratio - 1| over sway, heave and roll: about 1 %; more near an irregular frequency.
  double energy_mismatch = 0;
};
/// The coefficients (with the speed terms) and the wave forces of strip_response, without its RAOs.
StripResponse strip_forces(const Mesh& mesh, double omega, double heading, double speed,
                           const StripOptions& options = {});
StripResponse strip_response(const Mesh& mesh, double omega, double heading, double speed,
                             const Eigen::Matrix<double, 6, 6>& mass, const Eigen::Matrix<double, 6, 6>& stiffness,
                             const std::vector<int>& dofs, const StripOptions& options = {});

/// Vertical shear force and bending moment at transverse cuts x_c from the strips (per metre of
/// wave amplitude, complex, at the response's encounter frequency), on the aft part x < x_c as the
/// 3-D loads (docs/loads.md): Fz = int_aft q dx and My = int_aft (x_c - x) q dx about (x_c, 0, 0),
/// My > 0 sagging, with the sectional load
///   q(x) = f3(x) + (omega_e^2 a33(x) + i omega_e b33(x)) w(x) - rho g b(x) w(x) + omega_e^2 m(x) w(x),
/// w(x) = X3 - x X5 the section's heave (the RAOs about the origin), f3 the sections' Froude-Krylov
/// and Haskind-form diffraction force, m(x) the mass per metre (kg/m). The sectional forces carry no
/// speed terms of their own (the speed enters through omega_e and the RAOs). Over the whole ship Fz
/// and My vanish when the RAOs solve the same station sums (the test); with the full C55, whose
/// rho g (V z_B) - m g z_G part has no vertical sectional force, My at the bow keeps that residual.
struct StripVerticalLoads {
  std::vector<double> cuts;         ///< x_c, m
  Eigen::VectorXcd shear, bending;  ///< N/m, N m/m
};
StripVerticalLoads strip_vertical_loads(const Mesh& mesh, const StripResponse& response,
                                        const std::function<double(double)>& mass_per_length,
                                        const std::vector<double>& cuts, const StripOptions& options = {});

/// The x of the stations strip theory integrates on (the midpoints of options.stations equal
/// intervals over the mesh's length) and their interval.
std::vector<double> strip_stations(const Mesh& mesh, const StripOptions& options, double* interval = nullptr);

}  // namespace seabem::strip
