// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Forward-speed corrections of zero-speed hydrodynamic coefficients (docs/motions.md): the
/// Salvesen, Tuck & Faltinsen (1970) "STF" corrections of added mass, damping and diffraction
/// excitation, applied to zero-speed coefficients: the 3-D panel results of FSCO STF, or the strip theory's
/// integrated sections (seabem::strip); transom terms omitted. The encounter
/// frequency and the Froude number are seabem::encounter_frequency and seabem::froude_number
/// (seabem/core/waves.hpp). Conventions: x forward, y port, z up, ship speed U along +x, DOFs about the CoG,
/// time dependence exp(-i omega t) (docs/conventions.md).
#include <Eigen/Core>
#include <complex>

namespace seabem::solver {

/// STF (1970, Table 1) speed corrections of one body's 6 x 6 block of added mass A (kg, kg m,
/// kg m^2) and damping B (kg/s, ...) at the encounter frequency omega_e > 0 (rad/s), in place.
/// A, B: 6Nb x 6Nb; `offset` = 6 b selects body b's diagonal block. On entry the zero-speed
/// coefficients at omega_e, on return the coefficients at speed U (m/s):
///   A35 -= U/we^2 B33, B35 += U A33, A53 += U/we^2 B33, B53 -= U A33,
///   A55 += U^2/we^2 A33, B55 += U^2/we^2 B33,
///   A26 += U/we^2 B22, B26 -= U A22, A62 -= U/we^2 B22, B62 += U A22,
///   A46 += U/we^2 B24, B46 -= U A24, A64 -= U/we^2 B24, B64 += U A24,
///   A66 += U^2/we^2 A22, B66 += U^2/we^2 B22
/// (DOFs numbered 1..6 = surge..yaw; every right-hand side uses the zero-speed values).
void stf_correct_coefficients(Eigen::MatrixXd& added_mass, Eigen::MatrixXd& damping, double speed, double omega_e,
                              int offset = 0);

/// STF (1970) speed correction of the diffraction part of the excitation (N/m, N m/m) of one body,
/// in place, exp(-i omega t) form: F5 += U/(i we) F3, F6 -= U/(i we) F2 (STF write exp(+i omega t):
/// F5 - U/(i we) F3 and F6 + U/(i we) F2; our complex amplitudes are their conjugates).
/// diffraction: 1 x 6Nb (or n x 6Nb, every row corrected); offset = 6 b.
void stf_correct_diffraction(Eigen::MatrixXcd& diffraction, double speed, double omega_e, int offset = 0);

}  // namespace seabem::solver
