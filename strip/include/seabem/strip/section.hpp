// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Radiation of a 2-D section by the close-fit source method (Frank 1967; docs/strip.md): the
/// section's contours are cut into straight segments, each carrying a constant source strength,
/// with the deep-water Green function (green2d.hpp); the body condition is met at the segments'
/// midpoints. Per unit length of the section, SI units; y to port, z up, z = 0 the mean free
/// surface; time dependence exp(-i omega t); modes sway (y), heave (z) and roll (about the x axis
/// through the section's origin y = 0, z = 0, positive starboard down), normals into the fluid.
#include <Eigen/Core>
#include <vector>

#include "seabem/strip/green2d.hpp"

namespace seabem::strip {

/// A transverse section: one contour (a monohull) or several (a catamaran's two demihulls), each a
/// polyline in (y, z) from one waterline point to the other through the wetted hull (z <= 0, ends on
/// z = 0), either direction.
struct Section {
  std::vector<std::vector<Vec2>> contours;
};

/// The section of a circle of radius R centred on the waterline (a semicircle), n segments.
Section semicircle(double radius, int segments, double centre_y = 0.0);

struct SectionRadiation {
  double omega = 0;                                      ///< rad/s
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();  ///< kg/m, kg, kg m (sway, heave, roll)
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();     ///< kg/(m s), kg/s, kg m/s
  /// Far-field wave amplitude per unit motion amplitude (m/m, m/rad), complex, of the waves going
  /// to +y (column 0) and to -y (column 1): eta = Re{A exp(i (K |y| - omega t))}.
  Eigen::Matrix<cplx, 3, 2> wave_amplitude = Eigen::Matrix<cplx, 3, 2>::Zero();
  /// Damping from the radiated waves' energy flux, rho g^2 (|A+|^2 + |A-|^2) / (2 omega^3) per mode
  /// (the diagonal of `damping` by another route: a check).
  Eigen::Vector3d damping_from_waves = Eigen::Vector3d::Zero();
};

/// Sway, heave and roll radiation of the section at omega (rad/s) in deep water.
SectionRadiation radiate(const Section& section, double omega, double rho = 1025.0, double g = 9.81);

}  // namespace seabem::strip
