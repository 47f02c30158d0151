// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 6 of `seabem run`: sectional loads at the deck's cuts of the first body (CUTS, docs/loads.md)
/// of every (wave frequency, heading) pair from the panel pressures of the solution its motions use
/// (zero speed, or the forward-speed solve at its encounter frequency with FSCO PANEL; the zero-speed
/// solution at the wave frequency for FSCO STF / NONE, stated in loads.csv) and its RAOs, with the
/// mass distribution of PMAS/MDIS (or the sectional-area default)
/// corrected to the deck's mass properties (mass_correction.hpp). The motions never depend on it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bodies.hpp"
#include "database.hpp"
#include "deck.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "wave_pairs.hpp"
#include "seabem/loads/loads.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::app {

struct SectionalLoads {
  /// Per wave frequency with pairs, one row per heading: the deck's cuts (whole-body check excluded).
  /// Rows of pairs left out (wave_pairs.hpp) are NaN.
  std::vector<loads::FrequencyLoads> frequencies;
  /// Whole-body load (the equation-of-motion residual of the load model) over the largest sectional
  /// force and moment, the largest over frequencies and headings.
  double residual_force = 0, residual_moment = 0;
  std::string mass_distribution;  ///< where the distribution comes from and how it was corrected
  /// The body is held fixed (FIXD): its motions are zero, so the whole-body load is the load its
  /// restraint carries (no equilibrium residual to check).
  bool body_fixed = false;
  std::vector<std::string> warnings;  ///< the distribution's, and a residual above 1 %
};

/// The distribution the deck gives for body 0: PMAS/MDIS items, else the body mass spread in
/// proportion to the sectional area (40 strips) of its panels `panels` of `hull`; description says
/// which.
loads::MassDistribution deck_mass_distribution(const RunConfig& config, const PreparedBody& body, const Mesh& hull,
                                               const std::vector<int>& panels, std::string& description);

/// The distribution the loads use: deck_mass_distribution corrected to the deck's mass, CoG and
/// inertia (mass_correction.hpp), what it is, and the checks' warnings.
struct LoadsMass {
  loads::MassDistribution distribution;
  std::string description;
  std::vector<std::string> warnings;
};
LoadsMass loads_mass(const RunConfig& config, const PreparedBody& body, const Mesh& hull,
                     const std::vector<int>& panels);

/// The deck's cuts of body 0 (its panels `panels` of `hull`), then a plane ahead of the bow with
/// its moment point at the CoG (the whole body: the equation-of-motion residual, is_whole_body).
std::vector<loads::Cut> load_cuts(const RunConfig& config, const Mesh& hull, const std::vector<int>& panels,
                                  const PreparedBody& body);
bool is_whole_body(const loads::Cut& cut);
/// The loads of a pair without a response: NaN in every cut and part (left out of loads.csv).
loads::FrequencyLoads not_a_load(const loads::LoadModel& model);
/// The pairs' loads stacked per wave frequency (one FrequencyLoads each, its rows the frequency's
/// pairs in order): row(i) is pair i's loads, or nothing to leave the pair out.
std::vector<loads::FrequencyLoads> stack_per_frequency(
    const WavePairs& pairs, const std::function<std::optional<loads::FrequencyLoads>(std::size_t)>& row);
/// Moves the whole-body cut out of each frequency's loads into the residual (and its warning).
void split_residual(SectionalLoads& loads);

/// Loads with a given distribution (no correction): the stage below, and tests of the residual.
SectionalLoads evaluate_sectional_loads(const RunConfig& config, const PreparedBody& body, const solver::Solver& solver,
                                        const WavePairs& pairs, const Motions& motions, const MotionSystem& system,
                                        const loads::MassDistribution& mass);

/// The loads of the run; nothing without CUTS.
std::optional<SectionalLoads> sectional_loads(const RunConfig& config, const PreparedBodies& bodies,
                                              const solver::Solver& solver, const WavePairs& pairs,
                                              const Motions& motions, const MotionSystem& system);

}  // namespace seabem::app
