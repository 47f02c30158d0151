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

/// Vertical profile of a wave of wavenumber k at height z <= 0: Z = cosh k(z+h) / cosh kh and
/// Zp = sinh k(z+h) / cosh kh (deep water: both exp(kz)), overflow-free; dZ/dz = k Zp.
void wave_profile(double k, double z, double depth, double& Z, double& Zp);

/// Group velocity d omega / dk = (omega / 2k) (1 + 2kh / sinh 2kh) (deep water: omega / 2k), m/s.
double group_velocity(double omega, double k, double depth);

/// Encounter frequency omega_e = omega - k U cos(beta) (rad/s) seen in axes moving at U along +x,
/// signed: negative when the ship overtakes the waves (k U cos(beta) > omega, following seas).
double encounter_frequency(double omega, double k, double speed, double beta);

/// Froude number U / sqrt(g L).
double froude_number(double speed, double g, double length);

}  // namespace seabem
