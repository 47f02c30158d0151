// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 2 of `seabem run`: the hydrodynamic database — the radiation/diffraction solution at every
/// wave frequency of the deck, in memory, with the --resume cache behind it (seabem/io/
/// frequency_cache.hpp), and the added-mass limits the deck asks for (LIMS).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bodies.hpp"
#include "deck.hpp"
#include "run.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::app {

struct FrequencyDatabase {
  /// One per wave frequency, in the deck's order (ok == false: the frequency failed).
  std::vector<solver::FrequencyResult> results;
  /// Added-mass limits omega -> 0 and omega -> inf (absent: not asked for, or failed with a warning).
  std::optional<solver::FrequencyResult> zero_frequency, infinite_frequency;
  int reused = 0;            ///< frequencies read from the --resume cache
  bool interrupted = false;  ///< Ctrl-C: `results` holds the frequencies finished before it
  std::vector<std::string> warnings;

  int failed() const;
  bool any_ok() const;
  double solved_min() const;  ///< smallest / largest successful omega (rad/s)
  double solved_max() const;
};

/// Added mass and damping linearly interpolated in omega between the successful frequencies
/// (clamped at the ends of the solved range).
struct Coefficients {
  Eigen::MatrixXd added_mass, damping;
};
Coefficients interpolate(const FrequencyDatabase& database, double omega);

/// ILID: whether the solver adds an irregular-frequency lid. On: yes; Off: no; Auto: no for now
/// (the estimate of the first irregular frequency from the waterplane goes here).
bool lid_wanted(const RunConfig& config, const PreparedBodies& bodies, const std::vector<double>& omegas);

/// The solver settings of a run (SYMM, ILID, headings, environment); keep_panel_values when the
/// loads or the panel pressures need the panel potentials.
solver::SolverSettings solver_settings(const RunConfig& config, const PreparedBodies& bodies,
                                       const std::vector<double>& omegas, bool keep_panel_values);

/// The solver of the prepared bodies (each about its CoG) with solver_settings.
solver::Solver make_solver(const RunConfig& config, const PreparedBodies& bodies, const std::vector<double>& omegas,
                           bool keep_panel_values);

/// A fingerprint of everything that determines the hydrodynamic solution of a frequency (mesh files
/// and their transforms, reference points, environment, headings, lid, symmetry), so that --resume
/// never mixes results of different inputs, while changing post-processing cards (mass, GYRA, FIDP,
/// CUTS, SEAS, ...) reuses the solved frequencies.
std::string fingerprint(const RunConfig& config);

/// Called after each finished frequency (e.g. to rewrite the coefficient tables).
using FrequencyDone = std::function<void(const FrequencyDatabase&)>;

/// Solves (or, with options.resume, reads back) every frequency in turn with a progress bar, then
/// the limits; stops after the current frequency on Ctrl-C (interrupted = true, no limits).
FrequencyDatabase solve_database(const RunConfig& config, const solver::Solver& solver,
                                 const std::vector<double>& omegas, const RunOptions& options,
                                 const FrequencyDone& after_each);

}  // namespace seabem::app
