// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// seabem::spectra — encounter frequency and encounter spectra (deep water), and short-term
/// response statistics from an RAO table. Conventions (docs/conventions.md): omega rad/s, heading
/// beta = direction of wave PROPAGATION in rad (pi = head seas, 0 = following seas for a ship
/// moving along +x at speed U >= 0). Theory and sources: docs/spectra.md.
#include <seabem/spectra/spectra.hpp>

#include <Eigen/Core>
#include <functional>

#include <array>
#include <string>
#include <vector>

namespace seabem::spectra {

// ---------------------------------------------------------------------------------------------
// Encounter frequency

/// tau = U cos(beta) / g, s (deep water), with |cos(beta)| < 1e-12 taken as 0 (beam seas given in degrees).
double encounter_tau(double speed, double heading, double g = 9.81);

/// Signed encounter frequency omega_e = omega - omega^2 U cos(beta) / g, rad/s (deep water):
/// seabem::encounter_frequency with k = omega^2/g, beam seas as in encounter_tau (omega_e = omega there). The observed
/// frequency is |omega_e| (negative: the ship overtakes the waves).
double encounter_frequency(double omega, double speed, double heading, double g = 9.81);

/// The wave frequencies that are seen at one |omega_e|: up to three for following seas.
struct EncounterBranches {
  int count = 0;
  std::array<double, 3> omega{};     ///< rad/s, ascending
  std::array<double, 3> jacobian{};  ///< |d omega_e / d omega| = |1 - 2 omega U cos(beta)/g| >= 0
};

/// All omega >= 0 with |omega_e(omega)| = omega_e (omega_e >= 0, rad/s), with the Jacobians,
/// computed without cancellation (Jacobian = sqrt(1 -/+ 4 tau omega_e), tau = U cos(beta)/g).
EncounterBranches encounter_branches(double omega_e, double speed, double heading, double g = 9.81);

/// Encounter spectrum S_e(omega_e) = sum over branches S(omega_i) / |1 - 2 omega_i U cos(beta)/g|,
/// m^2 s/rad, omega_e >= 0. At the fold omega_e = g / (4 U cos beta) (following seas) S_e has an
/// integrable singularity: returns +infinity there (never divides by zero). U = 0 returns S(omega_e).
double encounter_spectral_density(const WaveSpectrum& spectrum, double omega_e, double speed, double heading,
                                  double g = 9.81);

/// Encounter spectrum for plotting: the cell average of S_e on the cells around each node of
/// omega_e_grid (m, strictly increasing, >= 0, rad/s; cell edges at the midpoints, outer cells
/// symmetric about their node and clipped at 0), m^2 s/rad. Computed in the omega domain from a
/// density given on omega (n, increasing, rad/s) / density (n, per rad/s of omega, linear between
/// nodes): each omega sub-interval's energy is spread uniformly over its |omega_e| image, the branches
/// are summed and no Jacobian is ever divided by. Conserves energy: sum(cell width * value) = the
/// energy of the part of the density whose |omega_e| falls inside the cells.
Eigen::VectorXd encounter_spectrum_on_grid(const Eigen::VectorXd& omega, const Eigen::VectorXd& density,
                                           const Eigen::VectorXd& omega_e_grid, double speed, double heading,
                                           double g = 9.81);
/// Same for a wave spectrum, sampled internally on n_fine omega points over [omega_min, omega_max].
Eigen::VectorXd encounter_spectrum_on_grid(const WaveSpectrum& spectrum, const Eigen::VectorXd& omega_e_grid,
                                           double speed, double heading, double g = 9.81, double omega_min = 0.05,
                                           double omega_max = 6.0, int n_fine = 20000);

// ---------------------------------------------------------------------------------------------
// Response statistics

/// What the RAO is the transfer function of; velocities and accelerations of a motion RAO are
/// obtained by the factors |omega_e| and omega_e^2 on |H| (i.e. omega_e^2 and omega_e^4 on |H|^2).
enum class ResponseKind { displacement, velocity, acceleration };

/// Interpolation of |H|^2 between the RAO frequencies.
enum class RaoInterpolation {
  linear,          ///< piecewise linear in |H|^2
  monotone_cubic,  ///< Fritsch & Carlson (1980) monotone piecewise cubic Hermite in |H|^2
};

/// Options of a response calculation.
struct ResponseOptions {
  double speed = 0.0;                  ///< ship speed U along +x, m/s
  double heading = 3.141592653589793;  ///< wave propagation direction beta, rad (pi = head seas)
  double g = 9.81;                     ///< m/s^2
  ResponseKind kind = ResponseKind::displacement;
  RaoInterpolation interpolation = RaoInterpolation::linear;
  int fine_intervals = 2000;            ///< quadrature panels over the RAO range (5-point Gauss each)
  double duration = 3.0 * 3600.0;       ///< exposure time for the most probable maximum, s
  double missed_energy_warning = 0.01;  ///< warn when this fraction of the wave m0 lies outside the RAO range
  /// Warn when m0 with linear and with monotone-cubic |H|^2 differ by more than this fraction: the
  /// RAO frequencies are too coarse for the response peak (a cheap resolution check; 0 disables).
  double interpolation_warning = 0.02;
  /// Dispersion relation k(omega) (1/m) for the encounter frequency omega_e = omega - k U cos(beta);
  /// empty = deep water, k = omega^2 / g. For depth h pass the finite-depth root of
  /// omega^2 = g k tanh(k h) (seabem::wave_number, seabem/core/waves.hpp), so that the statistics use
  /// the same omega_e as the RAOs.
  std::function<double(double)> wavenumber;
};

/// Response spectrum in the WAVE-frequency domain on a fine grid (n points over the RAO range):
/// m_n = int response_density * |omega_e|^n d omega. For plotting against omega_e, pass omega and
/// response_density to encounter_spectrum_on_grid.
struct ResponseSpectrum {
  Eigen::VectorXd omega;             ///< n, rad/s
  Eigen::VectorXd omega_e;           ///< n, signed encounter frequency, rad/s
  Eigen::VectorXd wave_density;      ///< n, S(omega), m^2 s/rad
  Eigen::VectorXd rao_squared;       ///< n, |H|^2 interpolated (x omega_e^2 / omega_e^4: velocity / acceleration)
  Eigen::VectorXd response_density;  ///< n, rao_squared * wave_density, (response unit)^2 s/rad
};

/// Short-term statistics of a zero-mean narrow-band Gaussian response (Rayleigh amplitudes).
/// Moments are in encounter frequency: m_n = int |H(omega)|^2 S(omega) |omega_e(omega)|^n d omega
/// over the RAO range (the wave spectrum outside it is treated as zero, see wave_m0_missed_fraction).
struct ResponseStatistics {
  double m0 = 0.0;                            ///< response variance, unit^2
  double m2 = 0.0;                            ///< unit^2 rad^2/s^2
  double m4 = 0.0;                            ///< unit^2 rad^4/s^4
  double rms = 0.0;                           ///< sqrt(m0)
  double significant_amplitude = 0.0;         ///< 2 sqrt(m0)
  double significant_double_amplitude = 0.0;  ///< 4 sqrt(m0)
  double zero_upcrossing_period = 0.0;        ///< Tz = 2 pi sqrt(m0/m2), s (NaN if m2 = 0)
  double mean_crest_period = 0.0;             ///< Tc = 2 pi sqrt(m2/m4), s (NaN if m4 = 0)
  double bandwidth = 0.0;                     ///< epsilon = sqrt(1 - m2^2/(m0 m4)) (NaN if undefined)
  double duration = 0.0;                      ///< exposure time T, s
  double number_of_cycles = 0.0;              ///< N = T / Tz
  double most_probable_maximum = 0.0;         ///< sqrt(2 m0 ln N) (NaN if N <= 1)
  double wave_m0 = 0.0;                       ///< m0 of the wave spectrum over [0, inf), m^2
  double wave_m0_covered = 0.0;               ///< part inside the RAO frequency range, m^2
  double wave_m0_missed_fraction = 0.0;       ///< 1 - covered / total
  std::vector<std::string> warnings;          ///< grouped, human-readable
};

/// Statistics from given moments (m0, m2, m4) and an exposure time T [s] (helper of the above).
ResponseStatistics statistics_from_moments(double m0, double m2, double m4, double duration);

/// Response spectrum from an RAO modulus |H| (n >= 2, on increasing rao_omega, rad/s).
ResponseSpectrum response_spectrum(const Eigen::VectorXd& rao_omega, const Eigen::VectorXd& rao_modulus,
                                   const WaveSpectrum& spectrum, const ResponseOptions& options = {});

/// Long-crested response statistics from an RAO modulus |H| (n >= 2, on increasing rao_omega, rad/s),
/// for the heading options.heading (the RAO's own heading).
ResponseStatistics response_statistics(const Eigen::VectorXd& rao_omega, const Eigen::VectorXd& rao_modulus,
                                       const WaveSpectrum& spectrum, const ResponseOptions& options = {});
/// Same from a complex RAO (n, its modulus is used); a separate name so that real expressions
/// such as VectorXd::Ones(n) do not make the call ambiguous.
ResponseStatistics response_statistics_complex(const Eigen::VectorXd& rao_omega, const Eigen::VectorXcd& rao,
                                               const WaveSpectrum& spectrum, const ResponseOptions& options = {});

/// Short-crested response statistics: rao_modulus is n_headings x n_omega on rao_headings (rad,
/// increasing, spanning less than 2 pi) x rao_omega; each direction bin's |H|^2 is interpolated
/// linearly in heading between its two neighbouring RAO headings, periodic in 2 pi (a warning when
/// that gap exceeds 90 deg); m_n = sum_k w_k m_n(beta_k), each bin with its own omega_e(beta_k).
/// options.heading is ignored (the bins carry the directions).
ResponseStatistics short_crested_response_statistics(const Eigen::VectorXd& rao_omega,
                                                     const Eigen::VectorXd& rao_headings,
                                                     const Eigen::MatrixXd& rao_modulus, const WaveSpectrum& spectrum,
                                                     const std::vector<DirectionBin>& bins,
                                                     const ResponseOptions& options = {});

}  // namespace seabem::spectra
