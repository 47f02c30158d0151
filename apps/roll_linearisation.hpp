// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 7 with quadratic roll damping (FIDP QROLL b2): the statistics of each sea state, heading
/// and crest (long, short) come from motions and loads solved with the roll damping linearised for
/// that sea (docs/motions.md, "Viscous roll damping"):
///   B44_eq = B44_ext + sqrt(8/pi) b2 sigma_rolldot,
/// B44_ext the linear external roll damping (FIDP, FIDP ROLL), sigma_rolldot the standard deviation
/// of the roll rate (rad/s) in that sea with B44_eq (a fixed point: spectra::equivalent_linear_damping).
/// rao.csv and loads.csv keep the linear transfer functions (they hold for no sea state in
/// particular); statistics.csv states B44_eq of every sea state, heading and crest in its header.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "motion_system.hpp"
#include "statistics.hpp"

namespace seabem::app {

/// One sea state, heading and crest's linearisation.
struct RollLinearisation {
  std::size_t sea_state = 0;  ///< index into RunConfig::sea_states
  double heading_deg = 0;
  std::string crest;               ///< "long" or "short"
  std::vector<double> damping;     ///< per body: B44_eq, N m s/rad (the linear B44_ext without QROLL)
  std::vector<double> sigma_rate;  ///< per body: sigma of the roll rate with B44_eq, rad/s
  int iterations = 0;
  bool converged = true;
  std::string text() const;  ///< one line for statistics.csv's header
};

struct LinearisedStatistics {
  std::optional<StatisticsTables> tables;
  std::vector<RollLinearisation> linearisations;  ///< empty without FIDP QROLL
};

/// True when a body of the deck has FIDP QROLL.
bool has_quadratic_roll_damping(const RunConfig& config);

/// The responses of the run with another motion system (its B_ext changed): the statistics input
/// of the motions solved with it, and of the loads when `with_loads`.
using ResponsesWith = std::function<StatisticsInput(const MotionSystem& system, bool with_loads)>;

/// compute_statistics on `responses(system, true)` without FIDP QROLL; with it, every sea state,
/// heading and crest linearised in turn and its rows taken from the statistics of its own responses.
LinearisedStatistics linearised_statistics(const RunConfig& config, const MotionSystem& system,
                                           const ResponsesWith& responses);

}  // namespace seabem::app
