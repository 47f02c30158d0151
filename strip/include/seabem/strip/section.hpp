// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Radiation of a 2-D section by the close-fit source method (Frank 1967; docs/strip.md): the
/// section's contours are cut into straight segments, each carrying a constant source strength,
/// with the 2-D free-surface Green function of deep water or finite depth (green2d.hpp); the body
/// condition is met at the segments' midpoints. Per unit length of the section, SI units; y to port, z up, z = 0 the
/// mean free surface; time dependence exp(-i omega t); modes sway (y), heave (z) and roll (about the x axis through the
/// section's origin y = 0, z = 0, positive starboard down), normals into the fluid.
#include <Eigen/Core>
#include <functional>
#include <limits>
#include <vector>

#include "seabem/strip/green2d.hpp"

namespace seabem::strip {

/// A transverse section: one contour (a monohull) or several (a catamaran's two demihulls), each a
/// polyline in (y, z) from one waterline point to the other through the wetted hull (z <= 0, ends on
/// z = 0), either direction.
struct Section {
  std::vector<std::vector<Vec2>> contours;
};

/// The signed area of a contour closed along the waterline (the shoelace formula; < 0 when it runs
/// clockwise in (y, z)): its sign orients the normals, its size is the section's area below z = 0.
double contour_area(const std::vector<Vec2>& contour);

/// The section of a circle of radius R centred on the waterline (a semicircle), n segments.
Section semicircle(double radius, int segments, double centre_y = 0.0);

/// A Lewis form (Lewis 1929): the conformal map y = M ((1 + a1) sin t - a3 sin 3t),
/// z = -M ((1 - a1) cos t + a3 cos 3t), t in [-pi/2, pi/2], with the breadth B, draft T and area
/// coefficient sigma = A / (B T) of a section (the cheap option for offsets): a1, a3 from
/// H = B / (2T) and sigma as in Journee and Adegeest (2003, "Theoretical manual of strip theory
/// program SEAWAY"), M = (B/2) / (1 + a1 + a3). n segments, centred on y = centre_y. Throws
/// seabem::Error when sigma is outside the range a Lewis form can take for this H (a3 real and the
/// contour without a loop: roughly 0.4 < sigma < 1 for ship sections).
Section lewis_form(double breadth, double draft, double area_coefficient, int segments, double centre_y = 0.0);

struct SectionRadiation {
  double omega = 0;                                        ///< rad/s
  double depth = std::numeric_limits<double>::infinity();  ///< m (inf: deep water)
  double wave_number = 0;                                  ///< k0 of the radiated waves, 1/m
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();    ///< kg/m, kg, kg m (sway, heave, roll)
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();       ///< kg/(m s), kg/s, kg m/s
  /// Far-field wave amplitude per unit motion amplitude (m/m, m/rad), complex, of the waves going
  /// to +y (column 0) and to -y (column 1): eta = Re{A exp(i (k0 |y| - omega t))}.
  Eigen::Matrix<cplx, 3, 2> wave_amplitude = Eigen::Matrix<cplx, 3, 2>::Zero();
  /// Damping from the radiated waves' energy flux, rho g c_g (|A+|^2 + |A-|^2) / omega^2 per mode
  /// (c_g the group velocity; deep water rho g^2 (|A+|^2 + |A-|^2) / (2 omega^3))
  /// (the diagonal of `damping` by another route: a check).
  Eigen::Vector3d damping_from_waves = Eigen::Vector3d::Zero();
  /// The close-fit discretisation: segment midpoints, normals, lengths and the radiation
  /// potentials psi_j there (n x 3; d psi_j / dn = n_j, phi_j = -i omega psi_j per unit motion).
  std::vector<Vec2> points, normals;
  std::vector<double> lengths;
  Eigen::MatrixXcd psi;
};

/// Sway, heave and roll radiation of the section at omega (rad/s) in water of the given depth (m;
/// inf: deep water; finite: the section must end above the bottom). lid: sources on
/// the interior waterline with phi = 0 there remove the irregular frequencies of the source method
/// (docs/strip.md); without it the results are wrong near them (a semicircle's first: KR ~ 1.8 in
/// heave, 3.3 in sway).
SectionRadiation radiate(const Section& section, double omega, double rho = 1025.0, double g = 9.81, bool lid = true,
                         double depth = std::numeric_limits<double>::infinity());

/// The wave forces on a section at x (sway, heave, roll; N/m and N per metre of wave amplitude) in
/// the regular wave eta = exp(i (k (x cos beta + y sin beta) - omega t)) of wavenumber k, frequency
/// wave_omega and heading beta (rad, direction of propagation, pi = head seas), in the radiation's
/// depth h:
///   Froude-Krylov  -i omega rho int phi_I n_j dl,
///                  phi_I = -(i g / omega) Z(z) exp(i k (x cos beta + y sin beta)),
///                  Z = cosh k(z+h) / cosh kh (deep water exp(kz));
///   diffraction    i omega rho int psi_j dphi_I/dn dl (the Haskind form of Salvesen, Tuck and
///                  Faltinsen 1970, with the section's radiation potentials: exact for a 2-D wave,
///                  beta = +-90 deg, and the strip theory's approximation in oblique seas).
struct SectionExcitation {
  Eigen::Vector3cd froude_krylov = Eigen::Vector3cd::Zero();
  Eigen::Vector3cd diffraction = Eigen::Vector3cd::Zero();
};
SectionExcitation excitation(const SectionRadiation& radiation, double wavenumber, double wave_omega, double heading,
                             double x, double rho = 1025.0, double g = 9.81);

/// The Froude-Krylov force alone on the section's own contours (sway, heave, roll; per metre of
/// wave amplitude), -i omega rho int phi_I n_j dl by a 2-point Gauss rule on each segment (its
/// static part, rho g times the waterline breadth for heave in long waves, exact): for integrals
/// along x that must match the 3-D hydrostatics.
Eigen::Vector3cd froude_krylov(const Section& section, double wavenumber, double wave_omega, double heading, double x,
                               double depth = std::numeric_limits<double>::infinity(), double rho = 1025.0,
                               double g = 9.81);

/// The force of a pressure field p(y, z) (Pa) on the section's contours: -int p (n_y, n_z,
/// y n_z - z n_y) dl (sway, heave, roll about y = z = 0; N/m, N), normals into the fluid, by a
/// 3-point Gauss rule on each segment.
Eigen::Vector3d pressure_force(const Section& section, const std::function<double(const Vec2&)>& pressure);

/// The 2-D diffraction problem itself, a beam-sea wave exp(i (dir K y - omega t)) (dir = +1: towards
/// +y) on the section fixed: the total force (Froude-Krylov + diffraction, per metre of amplitude)
/// and the reflected and transmitted waves' complex amplitudes (|R|^2 + |T|^2 = 1).
struct SectionDiffraction {
  Eigen::Vector3cd force = Eigen::Vector3cd::Zero();
  cplx reflection = 0, transmission = 0;
};
SectionDiffraction diffract(const Section& section, double omega, double direction = 1.0, double rho = 1025.0,
                            double g = 9.81, bool lid = true, double depth = std::numeric_limits<double>::infinity());

}  // namespace seabem::strip
