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
#include <functional>
#include <memory>

#include "deck.hpp"
#include "exit_codes.hpp"
#include "progress.hpp"
#include "report.hpp"
#include "seabem/green/green.hpp"

namespace seabem::app {

/// A Green function factory for the solver (solver::SolverSettings::green_factory).
using GreenFactory = std::function<std::unique_ptr<green::GreenFunction>(const green::GreenSettings&)>;

/// The records a run's files are written from, kept in memory for a caller that wants them (the
/// Python module): the NetCDF database as its bytes (the JOB.nc file's), every CSV table as written,
/// hydrostatics.json and summary.json.
struct RunRecords {
  std::string netcdf;
  ReportData report;
};

struct RunOptions {
  bool resume = false;
  bool quiet = false;      ///< no progress bar
  int threads = 0;         ///< OpenMP threads of the run (set by run_config); 0 = OpenMP default
  bool no_report = false;  ///< skip the HTML report (statistics.csv is still written)
  /// --memory-limit: < 0 (default) check the memory estimate against the available memory; > 0 a
  /// budget in GiB for the run's peak instead; 0 no check (memory.hpp).
  double memory_limit_gib = -1;
  /// The caller holds OUTD's lock already (io::FolderLock: the AQWA reader writes its meshes there first).
  bool lock_held = false;
  /// Tests only: the solver's Green function factory (empty: green::make_green_function).
  GreenFactory green_factory;
  /// Told of each frequency's progress (the bar's updates), from the thread running the run.
  ProgressListener progress;
  /// When set, filled with the records of the files as they are written.
  RunRecords* records = nullptr;
};

/// Runs a parsed deck; returns the process exit code (exit_codes.hpp: kExitOk, kExitFailedFrequencies
/// when some frequencies failed, kExitInterrupted on Ctrl-C). Throws InputError for bad input.
/// Under MPI the ranks other than 0 only build the run's solver and serve rank 0's problems
/// (cluster.hpp): no output, no lock.
int run_config(const RunConfig& config, const RunOptions& options);

/// `seabem run DECK`: a seabem deck, an Ansys AQWA .dat deck (its meshes written into OUTD under the
/// run's lock) or a WAMIT .pot, read and run by run_config.
int run_deck_file(const std::filesystem::path& deck, const RunOptions& options);

}  // namespace seabem::app
