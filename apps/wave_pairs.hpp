// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 4 of `seabem run`: the (wave frequency, heading) pairs of the motion solve, each with the
/// hydrodynamics of its own encounter frequency omega_e = omega - k U cos(beta) (signed;
/// seabem::encounter_frequency, docs/conventions.md). One record per pair, filled by one function
/// from the database according to the forward-speed method (docs/motions.md):
///   zero speed: A, B and F of the frequency's own solution;
///   FSCO NONE:  A, B interpolated at |omega_e| over the solved zero-speed frequencies, F at omega;
///   FSCO STF:   the same plus the Salvesen-Tuck-Faltinsen corrections (forward_speed.hpp);
///   FSCO PANEL: the forward-speed panel solve per pair — not available yet: treated as FSCO NONE
///               (see pair_method(), the one place to change), with a note in rao.csv's header.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "database.hpp"
#include "deck.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::app {

/// How a pair's hydrodynamics are obtained.
enum class PairMethod { ZeroSpeed, Encounter, EncounterStf };

struct WavePair {
  std::size_t frequency = 0;  ///< index into FrequencyDatabase::results (the wave frequency's solution)
  std::size_t heading = 0;    ///< index into RunConfig::headings_deg
  double omega = 0;           ///< wave frequency, rad/s
  double wavenumber = 0;      ///< of omega at the run's depth, 1/m
  double heading_deg = 0;     ///< direction of propagation, deg (180 = head seas)
  double omega_e = 0;         ///< signed encounter frequency, rad/s (rao.csv's omega_e)
  /// The frequency of the equation of motion [-w^2 (M + A) - i w (B + B_ext) + C + C_ext] X = F:
  /// the signed omega_e for a forward-speed panel solve; |omega_e| for the zero-speed
  /// approximations (FSCO NONE / STF, as documented in docs/motions.md); omega when
  /// |omega_e| < 1e-9 (a wave keeping pace with the ship).
  double equation_omega = 0;
  Eigen::MatrixXd added_mass, damping;  ///< 6Nb x 6Nb at |equation_omega|
  Eigen::RowVectorXcd excitation;       ///< 1 x 6Nb, N/m and N m/m per metre of wave amplitude
  /// The solution holding this pair's panel values (potentials of column `heading`) for the loads
  /// and the pressures: today the zero-speed solution at the wave frequency.
  const solver::FrequencyResult* panels = nullptr;
  bool outside_solved_range = false;  ///< |omega_e| outside the solved frequencies: coefficients clamped
};

struct WavePairs {
  PairMethod method = PairMethod::ZeroSpeed;
  std::vector<WavePair> pairs;        ///< frequency-major, headings in deck order; successful frequencies only
  std::vector<std::string> header;    ///< rao.csv header lines stating the method (empty at zero speed)
  std::vector<std::string> warnings;  ///< e.g. encounter frequencies outside the solved range
  std::string speed_method_name;      ///< for summary.json: "zero speed", "NONE", "STF", "PANEL (as NONE)"
};

/// The forward-speed method of a run: the one switch between the ways a pair is filled.
/// FSCO PANEL (the default) maps to Encounter until the forward-speed panel solve is available.
PairMethod pair_method(const RunConfig& config);

/// Checks of the forward speed before any solve: Fn = U / sqrt(g L) > 0.4 is outside the range of
/// the zero-speed approximations.
std::vector<std::string> speed_warnings(const RunConfig& config, double reference_length);

/// Every (successful frequency, heading) pair of the database, filled by the method of the run.
/// reference_length L (m) only enters the header's Froude number.
WavePairs wave_pairs(const RunConfig& config, const FrequencyDatabase& database, double reference_length);

}  // namespace seabem::app
