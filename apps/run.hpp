// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// `seabem run DECK`: a chain of stages with plain records between them, each a function of its
/// inputs: deck -> RunConfig -> PreparedBodies (bodies.hpp) -> FrequencyDatabase (database.hpp)
/// -> MotionSystem (motion_system.hpp) -> WavePairs (wave_pairs.hpp) -> Motions (motions.hpp)
/// -> SectionalLoads (sectional_loads.hpp) -> statistics (statistics.hpp) -> files
/// (run_outputs.hpp, seabem::io) and the report (report.hpp). Every finished frequency is written
/// (atomically) before the next starts; `--resume` reuses the frequencies already solved for the
/// same deck.
#include <filesystem>

#include "deck.hpp"
#include "exit_codes.hpp"

namespace seabem::app {

struct RunOptions {
  bool resume = false;
  bool quiet = false;      ///< no progress bar
  int threads = 0;         ///< 0 = OpenMP default
  bool no_report = false;  ///< skip the HTML report (statistics.csv is still written)
};

/// Runs a parsed deck; returns the process exit code (exit_codes.hpp: kExitOk, kExitFailedFrequencies
/// when some frequencies failed, kExitInterrupted on Ctrl-C). Throws InputError for bad input.
int run_config(const RunConfig& config, const RunOptions& options);

}  // namespace seabem::app
