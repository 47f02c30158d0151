// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem run DECK`: the naval architect's run from deck to result files, as a chain of stages
// with plain records between them (docs/motions.md, docs/output_formats.md).
#include "run.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <functional>
#include <iostream>

#include "bodies.hpp"
#include "checks.hpp"
#include "database.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "report.hpp"
#include "run_outputs.hpp"
#include "sectional_loads.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/netcdf.hpp"
#include "seabem/io/wamit.hpp"
#include "statistics.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {
namespace {

void warn(const std::vector<std::string>& warnings, const std::string& prefix = "") {
  for (const auto& w : warnings) std::cerr << "seabem: warning: " << prefix << w << "\n";
}

/// The run's warnings: printed as they come, and kept for summary.json and the report.
struct Log {
  std::vector<std::string> warnings;
  void warn(const std::vector<std::string>& ws) {
    app::warn(ws);
    warnings.insert(warnings.end(), ws.begin(), ws.end());
  }
};

/// OUTD exists as a writable folder (created here), and JOB is a file stem in it, before any solve;
/// otherwise an InputError at the OUTD (or JOB) card.
void prepare_output_dir(const RunConfig& cfg) {
  if (!is_file_stem(cfg.job))
    throw deck_error(cfg, "JOB", "'" + cfg.job + "' is not a file stem (no folder separators, '.' or '..')");
  const std::filesystem::path& d = cfg.output_dir;
  const std::string which = cfg.card_lines.count("OUTD") ? "" : " (the default OUTD: give an OUTD card)";
  if (d.empty()) throw deck_error(cfg, "OUTD", "no output folder" + which);
  std::error_code ec;
  if (std::filesystem::exists(d, ec) && !std::filesystem::is_directory(d, ec))
    throw deck_error(cfg, "OUTD", fmt::format("{} exists and is not a folder{}", d.string(), which));
  std::filesystem::create_directories(d, ec);
  if (ec || ::access(d.c_str(), W_OK | X_OK) != 0)
    throw deck_error(cfg, "OUTD",
                     fmt::format("cannot write into the output folder {}{}{}", d.string(),
                                 ec ? ": " + ec.message() : std::string(": no permission"), which));
}

/// The tables of the run, written and kept for the report.
struct Tables {
  ReportData report;
  void put(const std::string& name, const io::CsvTable& t, const RunConfig& cfg) {
    t.require_finite(cfg.output_dir / (name + ".csv"));  // a non-finite result is never written as data
    t.write(cfg.output_dir / (name + ".csv"));
    report.tables[name] = t.table();
  }
};

int interrupted(const RunConfig& cfg, const FrequencyDatabase& db, std::size_t total) {
  std::cerr << fmt::format(
      "seabem: interrupted after {} of {} frequencies; the finished ones are saved in {}; continue with: seabem run {} "
      "--resume\n",
      db.results.size(), total, cfg.output_dir.string(), cfg.deck.string());
  return kExitInterrupted;
}

int failed(const FrequencyDatabase& db) {
  std::cerr << fmt::format("seabem: {} frequencies failed:\n", db.failed());
  for (const auto& r : db.results)
    if (!r.ok) std::cerr << fmt::format("  omega {:.4f}: {}\n", r.omega, r.error);
  return kExitFailedFrequencies;
}

void make_report(const ReportData& data, const RunOptions& opt) {
  if (opt.no_report) return;
  try {
    const ReportResult rep = write_report(data);
    warn(rep.warnings);
    if (!opt.quiet) std::cout << "  report: " << rep.html.string() << "\n";
  } catch (const Error& e) {
    std::cerr << "seabem: warning: no report: " << e.what() << "\n";  // e.g. no matplotlib: the results stand
  }
}

/// WAMIT (zero speed) and NetCDF files of the database, with the RAOs when there are motions.
void write_database(const RunConfig& cfg, const io::HydroDatabase& hdb,
                    const std::function<void(const std::string&)>& say) {
  if (!hdb.speed_pairs.empty()) {
    say("  WAMIT files not written: the format has no forward speed (the NetCDF file has the run's data)\n");
  } else if (cfg.speed > 0) {
    io::HydroDatabase zero = hdb;  // the zero-speed database of FSCO STF / NONE, without the RAOs at speed
    zero.raos.clear();
    io::write_wamit(zero, cfg.output_dir / cfg.job);
    say("  WAMIT files: the zero-speed coefficients and excitation only (no .4: the format has no forward speed)\n");
  } else {
    io::write_wamit(hdb, cfg.output_dir / cfg.job);
  }
  io::write_netcdf(hdb, cfg.output_dir / (cfg.job + ".nc"));
}

/// HYDR ONLY, or a mass the motions refuse: the database files without motions (the motion files of an
/// earlier run in this folder are removed, they would be stale), then the exit code or the error.
int stop_before_motions(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& db,
                        const WavePairs& pairs, const MotionSystem& system,
                        const std::function<void(const std::string&)>& say) {
  write_database(cfg, hydro_database(cfg, bodies, db, pairs, system, Motions{}), say);
  for (const char* f : {"rao.csv", "rao_nondimensional.csv", "loads.csv", "statistics.csv", "spectra.csv",
                        "summary.json", "report.html"}) {
    std::error_code ec;
    std::filesystem::remove(cfg.output_dir / f, ec);
  }
  if (!bodies.motion_blocker.empty())
    throw InputError(cfg.deck.string(),
                     bodies.motion_blocker +
                         "; the hydrodynamic coefficients and excitation are written, the motions "
                         "are not: give HYDR ONLY to stop here, or MCHK OFF if the mass is intended");
  say(fmt::format("  HYDR ONLY: coefficients and excitation in {} (no motions, loads or statistics)\n",
                  cfg.output_dir.string()));
  return db.failed() ? failed(db) : kExitOk;
}

}  // namespace

int run_config(const RunConfig& cfg, const RunOptions& opt) {
  const std::function<void(const std::string&)> say = [&](const std::string& s) {
    if (!opt.quiet) std::cout << s << std::flush;
  };
  say(fmt::format("seabem run: job '{}' ({})\n", cfg.job, cfg.deck.string()));
  Log log;
  log.warn(cfg.warnings);

  const PreparedBodies bodies = prepare_bodies(cfg);
  log.warn(bodies.warnings);
  const std::vector<double> omegas = frequencies_rad_s(cfg, bodies.reference_length);
  log.warn(speed_warnings(cfg, bodies.reference_length));
  check_frequency_range(cfg, bodies, omegas);
  log.warn(resolution_warnings(cfg, bodies, omegas));
  check_post_processing(cfg, omegas);
  prepare_output_dir(cfg);
  Tables tables;
  tables.report.outd = cfg.output_dir;
  tables.report.hydrostatics = hydrostatics_json(cfg, bodies);
  io::atomic_write(cfg.output_dir / "hydrostatics.json", tables.report.hydrostatics.dump(2) + "\n");

  const bool want_loads = !cfg.cuts.empty() || cfg.distribution_cuts > 0;
  const solver::Solver solver = make_solver(cfg, bodies, omegas, want_loads || !cfg.pressure_vtk_omegas.empty());
  if (const LidChoice lid = choose_lid(cfg, bodies, omegas); !lid.reason.empty()) say(lid.reason + "\n");
  FrequencyDatabase db = solve_database(cfg, solver, omegas, opt, {});
  reject_non_finite(bodies, db);
  // Written once for the stage (also when interrupted: the finished frequencies), never per frequency.
  tables.put("coefficients", coefficients_table(cfg, bodies, db), cfg);
  tables.put("excitation", excitation_table(cfg, bodies, db), cfg);
  log.warn(db.warnings);
  if (db.interrupted) return interrupted(cfg, db, db.problems);
  if (db.reused) say(fmt::format("seabem: {} frequencies reused from an earlier run (--resume)\n", db.reused));

  const MotionSystem system = motion_system(cfg, bodies, db);
  say(motion_system_text(system));
  const WavePairs pairs = wave_pairs(cfg, db, bodies.reference_length);
  if (cfg.hydrodynamics_only || !bodies.motion_blocker.empty())
    return stop_before_motions(cfg, bodies, db, pairs, system, say);
  const Motions motions = solve_motions(pairs, system, pairs.frequencies, cfg.headings_deg.size());
  require_finite_motions(bodies, pairs, motions);
  tables.put("rao", rao_table(cfg, bodies, pairs, motions), cfg);
  tables.put("rao_nondimensional", rao_nondimensional_table(cfg, bodies, pairs, motions), cfg);
  log.warn(pairs.warnings);

  const std::optional<SectionalLoads> loads = sectional_loads(cfg, bodies, solver, pairs, motions, system);
  if (loads) {
    log.warn(loads->warnings);
    tables.put("loads", loads_table(cfg, bodies, *loads), cfg);
  } else {
    std::error_code ec;  // the loads of an earlier run of this folder with cuts would be stale
    std::filesystem::remove(cfg.output_dir / "loads.csv", ec);
  }
  const auto stats = compute_statistics(cfg, statistics_input(bodies, pairs, motions, loads ? &*loads : nullptr, cfg));
  write_statistics(stats, cfg.output_dir);
  if (stats) {
    log.warn(stats->warnings);
    tables.report.tables["statistics"] = stats->statistics.table();
    tables.report.tables["spectra"] = stats->spectra.table();
  }

  write_database(cfg, hydro_database(cfg, bodies, db, pairs, system, motions), say);
  write_pressure_files(cfg, bodies, solver, db, motions);
  io::atomic_write(cfg.output_dir / "summary.json",
                   summary_json(cfg, bodies, db, pairs, system, motions, log.warnings).dump(2) + "\n");
  tables.report.warnings = log.warnings;
  say(summary_text(cfg, bodies, system, motions));
  make_report(tables.report, opt);
  return db.failed() ? failed(db) : kExitOk;
}

}  // namespace seabem::app
