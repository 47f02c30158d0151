// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Linear water waves: the one home of the dispersion relation and of the encounter frequency
/// (docs/conventions.md). SI units: omega rad/s, k 1/m, g m/s^2, depth m (inf = deep water),
/// speed m/s along +x, beta = direction of wave PROPAGATION in radians (pi = head seas).
namespace seabem {

/// Positive root k of the dispersion relation k tanh(k h) = K for K = omega^2/g > 0 (deep water,
/// h = inf: k = K). Newton from the right of the root, to machine precision.
double dispersion_wavenumber(double K, double depth);
/// k(omega) of omega^2 = g k tanh(k h); 0 for omega = 0.
double wave_number(double omega, double g, double depth);
/// omega(k) = sqrt(g k tanh(k h)).
double omega_from_wavenumber(double k, double g, double depth);
/// omega of a wave of length lambda (m).
double omega_from_wavelength(double lambda, double g, double depth);
/// omega from a period T (s) and from a frequency f (Hz).
double omega_from_period(double period);
double omega_from_hertz(double hertz);

/// Encounter frequency omega_e = omega - k U cos(beta) (rad/s) seen in axes moving at U along +x,
/// signed: negative when the ship overtakes the waves (k U cos(beta) > omega, following seas).
double encounter_frequency(double omega, double k, double speed, double beta);

/// Froude number U / sqrt(g L).
double froude_number(double speed, double g, double length);

}  // namespace seabem
