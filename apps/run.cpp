// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem run DECK`: the naval architect's run from deck to result files, as a chain of stages
// with plain records between them (docs/motions.md, docs/output_formats.md).
#include "run.hpp"

#include <fmt/format.h>

#include <functional>
#include <optional>
#include <iostream>

#include "bodies.hpp"
#include "database.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "refinement.hpp"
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

/// The tables of the run, written and kept for the report.
struct Tables {
  ReportData report;
  void put(const std::string& name, const io::CsvTable& t, const RunConfig& cfg) {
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

/// Stages 3-7 on a solved database: the records the outputs are written from.
struct Responses {
  FrequencyDatabase db;
  MotionSystem system;
  WavePairs pairs;
  Motions motions;
  std::optional<SectionalLoads> loads;
  std::optional<StatisticsTables> stats;
};

Responses respond(const RunConfig& cfg, const PreparedBodies& bodies, const solver::Solver& solver,
                  FrequencyDatabase db) {
  Responses r;
  r.db = std::move(db);
  r.system = motion_system(cfg, bodies, r.db);
  r.pairs = wave_pairs(cfg, r.db, bodies.reference_length);
  r.motions = solve_motions(r.pairs, r.system, r.pairs.frequencies, cfg.headings_deg.size());
  r.loads = sectional_loads(cfg, bodies, solver, r.pairs, r.motions, r.system);
  r.stats = compute_statistics(cfg, statistics_input(bodies, r.pairs, r.motions, r.loads ? &*r.loads : nullptr, cfg));
  return r;
}

/// What the refinement looks at in a round's responses: narrow peaks of the RAOs and loads,
/// natural frequencies between samples, the significant amplitudes and the peaks.
RefinementRound refinement_round(const RunConfig& cfg, const PreparedBodies& bodies, const Responses& r) {
  const StatisticsInput in = statistics_input(bodies, r.pairs, r.motions, r.loads ? &*r.loads : nullptr, cfg);
  RefinementRound round;
  round.candidates = table_peak_frequencies(in.rao, cfg.refinement.tolerance);
  round.measures = peak_measures(in.rao, "RAO");
  if (in.loads) {
    const auto more = table_peak_frequencies(*in.loads, cfg.refinement.tolerance);
    round.candidates.insert(round.candidates.end(), more.begin(), more.end());
    const auto peaks = peak_measures(*in.loads, "load");
    round.measures.insert(round.measures.end(), peaks.begin(), peaks.end());
  }
  const auto crossings = resonance_crossing_frequencies(r.pairs, r.system);
  round.candidates.insert(round.candidates.end(), crossings.begin(), crossings.end());
  if (r.stats) {
    const auto sig = statistics_measures(r.stats->statistics.table());
    round.measures.insert(round.measures.end(), sig.begin(), sig.end());
  }
  return round;
}

/// The output files and the report of the final responses.
int write_outputs(const RunConfig& cfg, const PreparedBodies& bodies, const solver::Solver& solver, Responses& r,
                  const RefinementLog& refinement, Tables& tables, const RunOptions& opt,
                  const std::function<void(const std::string&)>& say) {
  const std::string note = refinement.text();
  tables.put("coefficients", coefficients_table(cfg, bodies, r.db), cfg);
  tables.put("excitation", excitation_table(cfg, bodies, r.db), cfg);
  auto rao = rao_table(cfg, bodies, r.pairs, r.motions);
  rao.add_header(note);
  tables.put("rao", rao, cfg);
  tables.put("rao_nondimensional", rao_nondimensional_table(cfg, bodies, r.pairs, r.motions), cfg);
  if (r.loads) {
    auto loads = loads_table(cfg, bodies, *r.loads);
    loads.add_header(note);
    tables.put("loads", loads, cfg);
  } else {
    std::error_code ec;  // the loads of an earlier run of this folder with cuts would be stale
    std::filesystem::remove(cfg.output_dir / "loads.csv", ec);
  }
  if (r.stats) {
    r.stats->statistics.add_header(note);
    tables.report.tables["statistics"] = r.stats->statistics.table();
    tables.report.tables["spectra"] = r.stats->spectra.table();
  }
  write_statistics(r.stats, cfg.output_dir);
  write_database(cfg, hydro_database(cfg, bodies, r.db, r.pairs, r.system, r.motions), say);
  write_pressure_files(cfg, bodies, solver, r.db, r.motions);
  nlohmann::json summary = summary_json(cfg, bodies, r.db, r.pairs, r.system, r.motions);
  summary["resonance_refinement"] = {{"added_rad_s", refinement.added},
                                     {"rounds", refinement.rounds},
                                     {"largest_change", refinement.change},
                                     {"converged", refinement.converged},
                                     {"summary", note}};
  io::atomic_write(cfg.output_dir / "summary.json", summary.dump(2) + "\n");
  say(summary_text(cfg, bodies, r.system, r.motions));
  make_report(tables.report, opt);
  return r.db.failed() ? failed(r.db) : kExitOk;
}

}  // namespace

int run_config(const RunConfig& cfg, const RunOptions& opt) {
  const std::function<void(const std::string&)> say = [&](const std::string& s) {
    if (!opt.quiet) std::cout << s << std::flush;
  };
  say(fmt::format("seabem run: job '{}' ({})\n", cfg.job, cfg.deck.string()));
  warn(cfg.warnings);

  const PreparedBodies bodies = prepare_bodies(cfg);
  warn(bodies.warnings);
  std::vector<double> omegas = frequencies_rad_s(cfg, bodies.reference_length);
  warn(speed_warnings(cfg, bodies.reference_length));
  Tables tables;
  tables.report.outd = cfg.output_dir;
  tables.report.hydrostatics = hydrostatics_json(cfg, bodies);
  io::atomic_write(cfg.output_dir / "hydrostatics.json", tables.report.hydrostatics.dump(2) + "\n");

  const bool want_loads = !cfg.cuts.empty() || cfg.distribution_cuts > 0;
  const solver::Solver solver = make_solver(cfg, bodies, omegas, want_loads || !cfg.pressure_vtk_omegas.empty());
  if (const LidChoice lid = choose_lid(cfg, bodies, omegas); !lid.reason.empty()) say(lid.reason + "\n");
  const FrequencyDone put_coefficients = [&](const FrequencyDatabase& partial) {
    tables.put("coefficients", coefficients_table(cfg, bodies, partial), cfg);
    tables.put("excitation", excitation_table(cfg, bodies, partial), cfg);
  };
  FrequencyDatabase db = solve_database(cfg, solver, omegas, opt, put_coefficients);
  warn(db.warnings);
  if (db.interrupted) return interrupted(cfg, db, db.problems);
  if (db.reused) say(fmt::format("seabem: {} frequencies reused from an earlier run (--resume)\n", db.reused));
  if (cfg.hydrodynamics_only || !bodies.motion_blocker.empty()) {
    const MotionSystem system = motion_system(cfg, bodies, db);
    say(motion_system_text(system));
    return stop_before_motions(cfg, bodies, db, wave_pairs(cfg, db, bodies.reference_length), system, say);
  }

  // Stages 3-7, repeated on a refined grid while resonances are narrower than the spacing.
  Responses r;
  bool first = true;
  std::optional<FrequencyDatabase> stopped;  // a refinement solve interrupted by Ctrl-C
  const RefinementLog refinement =
      refine_frequencies(omegas, cfg.refinement, [&](const std::vector<double>& grid, RefinementRound& round) {
        FrequencyDatabase next =
            first ? std::move(db) : solve_database(cfg, solver, grid, opt, put_coefficients, &r.db);
        first = false;
        if (next.interrupted) return stopped = std::move(next), false;
        r = respond(cfg, bodies, solver, std::move(next));
        round = refinement_round(cfg, bodies, r);
        return true;
      });
  if (stopped) return interrupted(cfg, *stopped, stopped->problems);
  say(motion_system_text(r.system));
  say(refinement.text() + "\n");
  if (refinement.enabled && !refinement.converged) warn({refinement.text()});
  warn(r.pairs.warnings);
  if (r.loads) warn(r.loads->warnings);
  if (r.stats) warn(r.stats->warnings);
  return write_outputs(cfg, bodies, solver, r, refinement, tables, opt, say);
}

}  // namespace seabem::app
