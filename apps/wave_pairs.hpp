// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 4 of `seabem run`: the (wave frequency, heading) pairs of the motion solve, each with the
/// hydrodynamics of its own encounter frequency omega_e = omega - k U cos(beta) (signed;
/// seabem::encounter_frequency, docs/conventions.md). One record per pair, filled by one function
/// from the database according to the forward-speed method (docs/motions.md):
///   zero speed: A, B and F of the frequency's own solution;
///   FSCO NONE:  A, B interpolated at |omega_e| over the solved zero-speed frequencies, F at omega;
///   FSCO STF:   the same plus the Salvesen-Tuck-Faltinsen corrections (seabem/solver/stf.hpp);
///   FSCO PANEL: A, B and F of the forward-speed panel solve at the pair's encounter frequency
///               (the database's encounter plan), the equation of motion at the signed omega_e.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "database.hpp"
#include "deck.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::app {

/// How a pair's hydrodynamics are obtained.
enum class PairMethod { ZeroSpeed, Encounter, EncounterStf, Panel };

struct WavePair {
  std::size_t frequency = 0;  ///< index of the wave frequency (the deck's order)
  std::size_t heading = 0;    ///< index into RunConfig::headings_deg
  std::size_t result = 0;     ///< index into FrequencyDatabase::results of the solution it uses
  int row = 0;                ///< its row in that solution's force and panel arrays
  /// No response computed: |omega_e| below 2 % of omega (a wave keeping pace with the ship) or its
  /// encounter problem failed. Such pairs are left out of the tables and count as zero in statistics.
  bool left_out = false;
  double omega = 0;        ///< wave frequency, rad/s
  double wavenumber = 0;   ///< of omega at the run's depth, 1/m
  double heading_deg = 0;  ///< direction of propagation, deg (180 = head seas)
  double omega_e = 0;      ///< signed encounter frequency, rad/s (rao.csv's omega_e)
  /// The frequency of the equation of motion [-w^2 (M + A) - i w (B + B_ext) + C + C_ext] X = F:
  /// the signed omega_e (a forward-speed panel solve, the zero-speed approximations FSCO NONE / STF
  /// and strip theory: for omega_e < 0 the time-reversed problem, A and B of |omega_e|); omega
  /// when |omega_e| < 1e-9 (a wave keeping pace with the ship).
  double equation_omega = 0;
  Eigen::MatrixXd added_mass, damping;  ///< 6Nb x 6Nb at |equation_omega|
  Eigen::RowVectorXcd excitation;       ///< 1 x 6Nb, N/m and N m/m per metre of wave amplitude
  /// The solution holding this pair's panel values (row `row`) for the loads and the pressures: the
  /// zero-speed solution at the wave frequency, or (FSCO PANEL) the forward-speed one at omega_e.
  const solver::FrequencyResult* panels = nullptr;
  bool outside_solved_range = false;  ///< |omega_e| outside the solved frequencies: coefficients clamped
};

struct WavePairs {
  PairMethod method = PairMethod::ZeroSpeed;
  /// Frequency-major, headings in deck order; successful frequencies only (FSCO PANEL: every pair of
  /// the plan, those without a response marked left_out).
  std::vector<WavePair> pairs;
  std::size_t frequencies = 0;        ///< wave frequencies the pairs index
  std::vector<std::string> header;    ///< rao.csv header lines stating the method (empty at zero speed)
  std::vector<std::string> warnings;  ///< e.g. encounter frequencies outside the solved range
  std::string speed_method_name;      ///< for summary.json: "zero speed", "NONE", "STF", "PANEL (as NONE)"
};

/// The forward-speed method of a run: the one switch between the ways a pair is filled.
PairMethod pair_method(const RunConfig& config);

/// Checks of the forward speed before any solve: Fn = U / sqrt(g L) > 0.4 is outside the range of
/// the zero-speed approximations.
std::vector<std::string> speed_warnings(const RunConfig& config, double reference_length);

/// Every (successful frequency, heading) pair of the database, filled by the method of the run.
/// reference_length L (m) only enters the header's Froude number.
WavePairs wave_pairs(const RunConfig& config, const FrequencyDatabase& database, double reference_length);

}  // namespace seabem::app
