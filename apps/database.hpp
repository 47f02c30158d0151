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
  /// One per solved problem (ok == false: it failed): at zero speed and for FSCO STF / NONE one per
  /// wave frequency, in the deck's order, with every heading; for FSCO PANEL at speed one per
  /// encounter frequency of `plan` (results[i] solves plan->problems[i]).
  std::vector<solver::FrequencyResult> results;
  /// FSCO PANEL at speed: the encounter-frequency problems and the pairs that use them.
  std::optional<solver::EncounterPlan> plan;
  std::size_t problems = 0;  ///< problems the run asked for (results.size() unless interrupted)
  /// Added-mass limits omega -> 0 and omega -> inf (absent: not asked for, or failed with a warning).
  std::optional<solver::FrequencyResult> zero_frequency, infinite_frequency;
  /// The radiation damping's positive semi-definiteness (zero speed): the smallest eigenvalue of
  /// D^-1/2 sym(B) D^-1/2 (D = |diag B|, unit diagonal; negative: B lost it) over the frequencies.
  struct DampingCheck {
    bool checked = false;
    double smallest_eigenvalue = 0;  ///< of the scaled matrix (dimensionless)
    double omega = 0;                ///< where (rad/s)
    int frequencies_not_psd = 0;     ///< below -kDampingTolerance
  };
  DampingCheck damping_check;
  int reused = 0;            ///< frequencies read from the --resume cache
  bool interrupted = false;  ///< Ctrl-C: `results` holds the frequencies finished before it
  std::vector<std::string> warnings;

  int failed() const;
  bool any_ok() const;
  double solved_min() const;  ///< smallest / largest successful omega (rad/s)
  double solved_max() const;
};

/// Finite depth: the zero-frequency block is solved at the frequency of k0 h = this (database.cpp).
inline constexpr double kFiniteDepthZeroKh = 0.02;

/// Eigenvalues of the scaled damping above -kDampingTolerance count as semi-definite (round-off of a
/// unit-diagonal matrix; a physical loss is of order one).
inline constexpr double kDampingTolerance = 1e-3;

/// The smallest eigenvalue of D^-1/2 (B + B^T)/2 D^-1/2, D = |diag B| (entries below 1e-12 of the
/// largest raised to it): a dimensionless test of B >= 0 independent of the DOFs' units.
double scaled_smallest_eigenvalue(const Eigen::MatrixXd& damping);

/// Fills database.damping_check over its successful results and warns (smallest eigenvalue and its
/// frequency) when some lost semi-definiteness. Not done at forward speed (FSCO PANEL).
void check_damping(FrequencyDatabase& database);

/// Added mass and damping linearly interpolated in omega between the successful frequencies
/// (clamped at the ends of the solved range).
struct Coefficients {
  Eigen::MatrixXd added_mass, damping;
};
Coefficients interpolate(const FrequencyDatabase& database, double omega);

/// ILID: whether the solver adds an irregular-frequency lid, and why (for the run's log). On: yes;
/// Off: no; Auto: yes when the highest frequency the run solves (the highest |omega_e| with FSCO
/// PANEL at speed) reaches 0.8 of the lowest first irregular frequency of the bodies
/// (solver::first_irregular_frequency: the band below it is already disturbed).
struct LidChoice {
  bool on = false;
  std::string reason;
};
LidChoice choose_lid(const RunConfig& config, const PreparedBodies& bodies, const std::vector<double>& omegas);

/// Whether the run solves the forward-speed panel problems (FSCO PANEL with FWDS > 0).
bool panel_speed(const RunConfig& config);

/// The problems the run solves: one per wave frequency with every heading (zero speed, STF, NONE),
/// or the encounter-frequency plan of FSCO PANEL at speed (ENCF tolerance and bound).
std::vector<solver::EncounterProblem> database_problems(const RunConfig& config, const std::vector<double>& omegas,
                                                        std::optional<solver::EncounterPlan>& plan);

/// The solver settings of a run (SYMM, ILID, headings, environment); keep_panel_values when the
/// loads or the panel pressures need the panel potentials.
solver::SolverSettings solver_settings(const RunConfig& config, const PreparedBodies& bodies,
                                       const std::vector<double>& omegas, bool keep_panel_values);

/// The solver of the prepared bodies (each about its CoG) with solver_settings (and a Green function
/// factory other than green::make_green_function when given: RunOptions::green_factory).
solver::Solver make_solver(const RunConfig& config, const PreparedBodies& bodies, const std::vector<double>& omegas,
                           bool keep_panel_values, const GreenFactory& green_factory = {});

/// A fingerprint of everything that determines the hydrodynamic solution of a frequency (the mesh
/// files' content and their transforms, reference points, environment, headings, lid, symmetry), so
/// that --resume never mixes results of different inputs, while changing post-processing cards
/// (mass, GYRA, FIDP, CUTS, SEAS, ...) reuses the solved frequencies. No path enters it: a folder
/// copied elsewhere with its deck and meshes resumes. io::content_hash of the description.
std::string fingerprint(const RunConfig& config);

/// Called after each finished frequency (e.g. to rewrite the coefficient tables).
using FrequencyDone = std::function<void(const FrequencyDatabase&)>;

/// Solves (or, with options.resume, reads back) every frequency in turn with a progress bar, then
/// the limits; stops after the current frequency on a first interrupt and abandons it on a second
/// (interrupt.hpp: interrupted = true, no limits). A cache entry that fails its checksum is solved
/// again with a warning. With an earlier database of the same run (resonance refinement), its
/// solutions of the same problems are moved over (earlier is left without them) with its limits,
/// and only the new problems are solved. distribute: over the MPI ranks (cluster.hpp), whose
/// solvers are this one's (the run's own solver, not an MCNV level's).
FrequencyDatabase solve_database(const RunConfig& config, const solver::Solver& solver,
                                 const std::vector<double>& omegas, const RunOptions& options,
                                 const FrequencyDone& after_each, FrequencyDatabase* earlier = nullptr,
                                 bool distribute = false);

}  // namespace seabem::app
