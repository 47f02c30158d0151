// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem run DECK`: the naval architect's run from deck to result files, as a chain of stages
// with plain records between them (docs/motions.md, docs/output_formats.md).
#include "run.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <thread>

#include "bodies.hpp"
#include "checks.hpp"
#include "cluster.hpp"
#include "database.hpp"
#include "interrupt.hpp"
#include "memory.hpp"
#include "mesh_convergence.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "reference_point.hpp"
#include "refinement.hpp"
#include "roll_linearisation.hpp"
#include "report.hpp"
#include "run_outputs.hpp"
#include "sectional_loads.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/folder_lock.hpp"
#include "seabem/io/netcdf.hpp"
#include "seabem/io/run_status.hpp"
#include "seabem/io/wamit.hpp"
#include "seabem/version.hpp"
#include "statistics.hpp"
#include "strip_run.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {
namespace {

void warn(const std::vector<std::string>& warnings, const std::string& prefix = "") {
  for (const auto& w : warnings) std::cerr << "seabem: warning: " << prefix << w << "\n";
}

/// The warnings of the stages up to the motions: printed as they come and kept for summary.json (and so
/// the report). Those of the loads and the statistics are in the headers of loads.csv and statistics.csv:
/// summary.json does not depend on post-processing cards.
struct RunWarnings {
  std::vector<std::string> all;
  void operator()(const std::vector<std::string>& warnings) {
    warn(warnings);
    all.insert(all.end(), warnings.begin(), warnings.end());
  }
};

/// JOB is a file stem and OUTD a folder this run can create or write into, before the lock and any
/// output (nothing is created here); otherwise an InputError at the JOB or OUTD card.
void check_output_dir(const RunConfig& cfg) {
  if (!is_file_stem(cfg.job))
    throw deck_error(cfg, "JOB", "'" + cfg.job + "' is not a file stem (no folder separators, '.' or '..')");
  const std::filesystem::path& d = cfg.output_dir;
  const std::string which = cfg.card_lines.count("OUTD") ? "" : " (the default OUTD: give an OUTD card)";
  if (d.empty()) throw deck_error(cfg, "OUTD", "no output folder" + which);
  std::error_code ec;
  if (std::filesystem::exists(d, ec) && !std::filesystem::is_directory(d, ec))
    throw deck_error(cfg, "OUTD", fmt::format("{} exists and is not a folder{}", d.string(), which));
  std::filesystem::path existing = std::filesystem::absolute(d, ec);  // the folder or its nearest ancestor
  while (!std::filesystem::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!std::filesystem::is_directory(existing, ec))
    throw deck_error(
        cfg, "OUTD",
        fmt::format("cannot create the output folder {}: {} is not a folder{}", d.string(), existing.string(), which));
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw deck_error(cfg, "OUTD",
                     fmt::format("cannot write into the output folder {}: no permission in {}{}", d.string(),
                                 existing.string(), which));
}

/// The tables of the run, written and kept for the report.
struct Tables {
  ReportData report;
  nlohmann::json mesh_convergence;  ///< MCNV's record for summary.json (null: no study)
  void put(const std::string& name, const io::CsvTable& t, const RunConfig& cfg) {
    t.require_finite(cfg.output_dir / (name + ".csv"));  // a non-finite result is never written as data
    t.write(cfg.output_dir / (name + ".csv"));
    report.tables[name] = t.table();
  }
};

/// The memory estimate beside what the run used at its peak (run.complete: it varies from run to
/// run, the result files do not).
nlohmann::json memory_json(const MemoryPlan& m) {
  const AvailableMemory a = available_memory();
  return {{"estimated_peak_bytes", m.peak()},
          {"peak_resident_bytes", peak_resident_bytes()},
          {"available_bytes_at_end", a.bytes},
          {"available_source", a.source}};
}

/// The run's state in OUTD (seabem/io/run_status.hpp): once started, the earlier run's outputs are
/// gone and the folder is incomplete until run.complete is written last; a run that ends otherwise
/// leaves a summary.json that says so.
class FolderState {
 public:
  explicit FolderState(const RunConfig& cfg) : cfg_(cfg) {}
  /// Removes the marker and the outputs of an earlier run (named on the log).
  void start(const std::function<void(const std::string&)>& say) {
    const auto removed = io::remove_earlier_outputs(cfg_.output_dir, cfg_.job);
    started_ = true;
    if (removed.empty()) return;
    std::string list;
    for (const auto& n : removed) list += (list.empty() ? "" : ", ") + n;
    say(fmt::format("  removed the outputs of an earlier run from {} ({} files: {}); the --resume cache is kept\n",
                    cfg_.output_dir.string(), removed.size(), list));
  }
  /// summary.json of a run that did not finish: state "interrupted" or "failed", why, and how far it got.
  void incomplete(const std::string& state, const std::string& reason, const FrequencyDatabase* db) const noexcept {
    if (!started_) return;
    try {
      nlohmann::json j;
      j["seabem_version"] = kVersion;
      j["job"] = cfg_.job;
      j["deck"] = cfg_.deck.string();
      j["complete"] = false;
      j["state"] = state;
      j["reason"] = reason;
      if (db) j["frequencies"] = {{"solved", db->results.size()}, {"asked", db->problems}, {"failed", db->failed()}};
      j["files"] = io::seabem_outputs(cfg_.output_dir, cfg_.job);
      io::atomic_write(cfg_.output_dir / "summary.json", j.dump(2) + "\n");
    } catch (const std::exception&) {  // e.g. the disk is full: the missing run.complete still says it
    }
  }
  /// The memory plan of the solve, recorded by complete().
  void set_memory(const MemoryPlan& memory) { memory_ = memory; }
  /// run.complete, last.
  void complete(int exit_code, const FrequencyDatabase& db) const {
    io::write_run_complete(cfg_.output_dir, cfg_.job,
                           {{"seabem_version", kVersion},
                            {"deck", cfg_.deck.string()},
                            {"exit_code", exit_code},
                            {"failed_frequencies", db.failed()},
                            {"memory", memory_json(memory_)}});
  }

 private:
  const RunConfig& cfg_;
  MemoryPlan memory_;
  bool started_ = false;
};

int interrupted(const RunConfig& cfg, const FrequencyDatabase& db, const FolderState& folder) {
  std::cerr << fmt::format(
      "seabem: interrupted after {} of {} frequencies ({}); the finished ones are saved in {}; continue with: seabem "
      "run {} --resume\n",
      db.results.size(), db.problems, InterruptGuard::signal_name(), cfg.output_dir.string(), cfg.deck.string());
  folder.incomplete("interrupted", fmt::format("{} during the run", InterruptGuard::signal_name()), &db);
  return InterruptGuard::exit_code();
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

/// The database without its failed frequencies (zero speed): the files hold solved data only.
io::HydroDatabase solved_only(io::HydroDatabase db) {
  if (!db.speed_pairs.empty()) return db;
  io::HydroDatabase out = db;
  out.results.clear();
  out.raos.clear();
  for (std::size_t k = 0; k < db.results.size(); ++k) {
    if (!db.results[k].ok) continue;
    out.results.push_back(std::move(db.results[k]));
    if (k < db.raos.size()) out.raos.push_back(std::move(db.raos[k]));
  }
  return out;
}

/// WAMIT (zero speed) and NetCDF files of the database's solved frequencies, with the RAOs when there
/// are motions (the NetCDF bytes also into records when given).
void write_database(const RunConfig& cfg, const io::HydroDatabase& all, RunRecords* records,
                    const std::function<void(const std::string&)>& say) {
  const io::HydroDatabase hdb = solved_only(all);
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
  const std::filesystem::path nc = cfg.output_dir / (cfg.job + ".nc");
  if (!records) return io::write_netcdf(hdb, nc);
  records->netcdf = io::netcdf_bytes(hdb, nc.string());
  io::atomic_write(nc, records->netcdf);
}

/// The database files' record in the reporting frames (REFP).
io::HydroDatabase database_record(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& db,
                                  const WavePairs& pairs, const MotionSystem& system, const Motions& motions,
                                  const ReportFrames& frames) {
  io::HydroDatabase hdb = hydro_database(cfg, bodies, db, pairs, system, motions);
  report_about(hdb, frames, bodies);
  return hdb;
}

/// HYDR ONLY, or a mass the motions refuse: the database files without motions, then the exit code
/// (the folder complete) or the error (the folder incomplete).
int stop_before_motions(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& db,
                        const WavePairs& pairs, const MotionSystem& system, const ReportFrames& frames,
                        const Tables& tables, const FolderState& folder, const RunOptions& opt,
                        const std::function<void(const std::string&)>& say) {
  write_database(cfg, database_record(cfg, bodies, db, pairs, system, Motions{}, frames), opt.records, say);
  if (opt.records) opt.records->report = tables.report;
  if (!bodies.motion_blocker.empty())
    throw InputError(cfg.deck.string(),
                     bodies.motion_blocker +
                         "; the hydrodynamic coefficients and excitation are written, the motions "
                         "are not: give HYDR ONLY to stop here, or MCHK OFF if the mass is intended");
  say(fmt::format("  HYDR ONLY: coefficients and excitation in {} (no motions, loads or statistics)\n",
                  cfg.output_dir.string()));
  const int code = db.failed() ? failed(db) : kExitOk;
  folder.complete(code, db);
  return code;
}

/// The memory the solve needs, on the log, checked against what there is (memory.hpp) before any
/// output.
MemoryPlan plan_memory(const RunConfig& cfg, const solver::Solver& solver, const std::vector<double>& omegas,
                       const RunOptions& opt, const std::function<void(const std::string&)>& say) {
  std::optional<solver::EncounterPlan> plan;
  const auto problems = database_problems(cfg, omegas, plan);
  std::size_t waves = 0;
  for (const auto& p : problems) waves = std::max(waves, p.waves.size());
  const int threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::thread::hardware_concurrency());
  MemoryPlan m;
  m.problems = static_cast<int>(problems.size());
  m.solver = solver.memory_estimate(m.problems, static_cast<int>(waves), std::max(1, threads), panel_speed(cfg));
  m.before = resident_bytes();
  say("  memory: " + memory_text(m) + "\n");
  check_memory(m, opt.memory_limit_gib, cfg.deck.string());
  return m;
}

/// Every frequency failed: nothing to write beyond the coefficient tables' header rows.
int nothing_solved(const FrequencyDatabase& db, const FolderState& folder) {
  std::cerr << "seabem: no frequency was solved: no database, motion or summary files written\n";
  folder.incomplete("failed", "every frequency failed", &db);
  return failed(db);
}

}  // namespace

namespace {

/// The stages from the deck's bodies to the files, OUTD locked.
/// Stages 3-6 on a solved database: the records the outputs are written from.
struct Responses {
  FrequencyDatabase db;
  MotionSystem system;
  WavePairs pairs;
  Motions motions;
  std::optional<SectionalLoads> loads;
};

Responses respond(const RunConfig& cfg, const PreparedBodies& bodies, const solver::Solver& solver,
                  FrequencyDatabase db) {
  Responses r;
  r.db = std::move(db);
  r.system = motion_system(cfg, bodies, r.db);
  r.pairs = wave_pairs(cfg, r.db, bodies.reference_length);
  r.motions = solve_motions(r.pairs, r.system, r.pairs.frequencies, cfg.headings_deg.size());
  require_finite_motions(bodies, r.pairs, r.motions);
  r.loads = sectional_loads(cfg, bodies, solver, r.pairs, r.motions, r.system);
  return r;
}

/// What the refinement looks at in a round's responses: unresolved peaks and coarse intervals of
/// the RAOs and loads, natural frequencies between samples, the significant amplitudes and peaks.
RefinementRound refinement_round(const RunConfig& cfg, const PreparedBodies& bodies, const Responses& r) {
  const StatisticsInput in = statistics_input(bodies, r.pairs, r.motions, r.loads ? &*r.loads : nullptr, cfg);
  const double tol = cfg.refinement.tolerance;
  RefinementRound round;
  auto add = [](auto& to, const auto& more) { to.insert(to.end(), more.begin(), more.end()); };
  round.candidates = table_peak_frequencies(in.rao, tol);
  round.measures = peak_measures(in.rao, "RAO");
  if (in.loads) add(round.candidates, table_peak_frequencies(*in.loads, tol));
  if (in.loads) add(round.measures, peak_measures(*in.loads, "load"));
  add(round.candidates, resonance_crossing_frequencies(r.pairs, r.system));
  if (const auto stats = compute_statistics(cfg, in))
    add(round.measures, statistics_measures(stats->statistics.table()));
  return round;
}

/// The output files, the summary and the report of the final responses.
int write_outputs(const RunConfig& cfg, const PreparedBodies& bodies, const solver::Solver& solver, const Responses& r,
                  const ReportFrames& frames, const RefinementLog& refinement, const std::vector<double>& omegas,
                  const LidChoice& lid, RunWarnings& run_warnings, Tables& tables, const RunOptions& opt,
                  const FolderState& folder, const std::function<void(const std::string&)>& say) {
  const std::string note = refinement.text();
  if (!refinement.added.empty()) {  // the tables of the first solve lack the added frequencies
    const FrequencyDatabase reported = reported_database(r.db, frames);
    tables.put("coefficients", coefficients_table(cfg, bodies, reported), cfg);
    tables.put("excitation", excitation_table(cfg, bodies, reported), cfg);
  }
  const Motions reported_rao = reported_motions(r.motions, r.pairs, frames);
  io::CsvTable rao = rao_table(cfg, bodies, r.pairs, reported_rao);
  rao.add_header(note);
  tables.put("rao", rao, cfg);
  tables.put("rao_nondimensional", rao_nondimensional_table(cfg, bodies, r.pairs, reported_rao), cfg);
  run_warnings(r.pairs.warnings);
  if (r.loads) {
    run_warnings(r.loads->warnings);
    io::CsvTable loads = loads_table(cfg, bodies, *r.loads);
    loads.add_header(note);
    tables.put("loads", loads, cfg);
  }
  tables.report.summary = summary_json(cfg, bodies, r.db, r.pairs, r.system, reported_rao);
  const ResponsesWith responses = [&](const MotionSystem& s, bool with_loads) {
    StatisticsInput in;
    if (&s == &r.system) {  // the run's own responses
      in = statistics_input(bodies, r.pairs, r.motions, with_loads && r.loads ? &*r.loads : nullptr, cfg);
    } else {  // solved again with another B_ext (FIDP QROLL)
      const Motions motions = solve_motions(r.pairs, s, r.pairs.frequencies, cfg.headings_deg.size());
      std::optional<SectionalLoads> loads;
      if (with_loads && r.loads) loads = sectional_loads(cfg, bodies, solver, r.pairs, motions, s);
      in = statistics_input(bodies, r.pairs, motions, loads ? &*loads : nullptr, cfg);
    }
    add_natural_periods(in, tables.report.summary);  // statistics.csv repeats them
    return in;
  };
  LinearisedStatistics linearised = linearised_statistics(cfg, r.system, responses);
  auto& stats = linearised.tables;
  for (const auto& lin : linearised.linearisations)
    if (!lin.converged) run_warnings({lin.text()});
  if (stats) {
    stats->statistics.add_header(note);
    run_warnings(stats->warnings);
    tables.report.tables["statistics"] = stats->statistics.table();
    tables.report.tables["spectra"] = stats->spectra.table();
  }
  write_statistics(stats, cfg.output_dir);
  write_database(cfg, database_record(cfg, bodies, r.db, r.pairs, r.system, r.motions, frames), opt.records, say);
  write_pressure_files(cfg, bodies, solver, r.db, r.motions);
  if (InterruptGuard::stop_requested()) return interrupted(cfg, r.db, folder);
  nlohmann::json& summary = tables.report.summary;
  summary["run"] = run_json(cfg, bodies, solver, omegas, lid);
  summary["resonance_refinement"] = {{"enabled", refinement.enabled},     {"added_rad_s", refinement.added},
                                     {"rounds", refinement.rounds},       {"largest_change", refinement.change},
                                     {"converged", refinement.converged}, {"summary", note}};
  if (!linearised.linearisations.empty()) {
    nlohmann::json& list = summary["roll_damping_linearised"] = nlohmann::json::array();
    for (const auto& lin : linearised.linearisations)
      list.push_back({{"sea_state", lin.sea_state + 1},
                      {"heading_deg", lin.heading_deg},
                      {"crest", lin.crest},
                      {"b44_eq_n_m_s_per_rad", lin.damping},
                      {"sigma_roll_rate_rad_s", lin.sigma_rate},
                      {"evaluations", lin.iterations},
                      {"converged", lin.converged}});
  }
  if (!tables.mesh_convergence.is_null()) summary["mesh_convergence"] = tables.mesh_convergence;
  add_warnings(summary, run_warnings.all);
  summary["job"] = cfg.job;
  summary["complete"] = true;  // every result file is written (the report may still fail: it is optional)
  summary["state"] = "complete";
  io::atomic_write(cfg.output_dir / "summary.json", summary.dump(2) + "\n");
  say(summary_text(cfg, bodies, r.system, reported_rao));
  if (opt.records) opt.records->report = tables.report;
  make_report(tables.report, opt);
  const int code = r.db.failed() ? failed(r.db) : kExitOk;
  folder.complete(code, r.db);
  return code;
}

/// MCNV: the coarser levels solved (the run's own mesh is the finest, solved in `seconds`), then
/// mesh_convergence.csv and the warnings; false when interrupted during a level.
bool study_mesh_convergence(const RunConfig& cfg, const RunOptions& opt, const PreparedBodies& bodies,
                            const MotionSystem& system, const WavePairs& pairs, const Motions& motions, double seconds,
                            const std::vector<double>& omegas, const ReportFrames& frames, Tables& tables,
                            RunWarnings& run_warnings, const std::function<void(const std::string&)>& say) {
  const MeshConvergenceSpec& spec = cfg.mesh_convergence;
  if (!spec.active()) return true;
  std::vector<MeshLevel> levels;
  for (int k = spec.levels - 1; k >= 1; --k) {
    say(fmt::format("  mesh convergence (MCNV): level {} of {}, RMSH x {:.4g}\n", spec.levels - k, spec.levels,
                    std::pow(spec.ratio, k)));
    levels.push_back(solve_level(level_config(cfg, k), omegas, opt));
    if (levels.back().interrupted) return false;
  }
  levels.push_back(level_record(bodies, pairs, motions, seconds));
  const MeshConvergence mc = mesh_convergence(cfg, bodies, levels, omegas, frames, system.mass);
  tables.put("mesh_convergence", mc.table, cfg);
  tables.mesh_convergence = mc.summary;
  std::string cost;
  for (const auto& l : levels)
    cost += fmt::format("{}{} panels {:.1f} s", cost.empty() ? "" : ", ", l.panels, l.seconds);
  say("  mesh convergence: " + cost + "\n");
  run_warnings(mc.warnings);
  return true;
}

/// The run's solver (the same on every MPI rank): panel values kept when loads or pressure files
/// need them.
solver::Solver run_solver(const RunConfig& cfg, const PreparedBodies& bodies, const std::vector<double>& omegas,
                          const RunOptions& opt) {
  const bool want_loads = !cfg.cuts.empty() || cfg.distribution_cuts > 0;
  return make_solver(cfg, bodies, omegas, want_loads || !cfg.pressure_vtk_omegas.empty(), opt.green_factory);
}

/// The stages from the deck's bodies to the files, OUTD locked.
int run_stages(const RunConfig& cfg, const RunOptions& opt, FolderState& folder,
               const std::function<void(const std::string&)>& say) {
  const auto start = std::chrono::steady_clock::now();
  RunWarnings run_warnings;
  run_warnings(cfg.warnings);
  if (!cfg.pseudo_nonlinear_amplitudes.empty())
    run_warnings(
        {"PNLA is strip theory's (METH STRIP, or seabem strip on the same deck): the panel run leaves it out"});
  const PreparedBodies bodies = prepare_bodies(cfg);
  run_warnings(bodies.warnings);
  const ReportFrames frames = report_frames(cfg, bodies);
  std::vector<double> omegas = frequencies_rad_s(cfg, bodies.reference_length);
  run_warnings(speed_warnings(cfg, bodies.reference_length));
  check_frequency_range(cfg, bodies, omegas);
  run_warnings(resolution_warnings(cfg, bodies, omegas));
  check_post_processing(cfg, omegas);
  check_mesh_convergence(cfg);
  const solver::Solver solver = run_solver(cfg, bodies, omegas, opt);
  const LidChoice lid = choose_lid(cfg, bodies, omegas);
  if (!lid.reason.empty()) say(lid.reason + "\n");
  folder.set_memory(plan_memory(cfg, solver, omegas, opt, say));

  folder.start(say);  // the first output: nothing above writes into OUTD
  Tables tables;
  tables.report.outd = cfg.output_dir;
  tables.report.hydrostatics = hydrostatics_json(cfg, bodies);
  io::atomic_write(cfg.output_dir / "hydrostatics.json", tables.report.hydrostatics.dump(2) + "\n");
  auto solve = [&](const std::vector<double>& grid, FrequencyDatabase* earlier) {
    FrequencyDatabase solved = solve_database(cfg, solver, grid, opt, {}, earlier, true);
    reject_non_finite(bodies, solved);
    return solved;
  };
  FrequencyDatabase db = solve(omegas, nullptr);
  // The meshes and the solve: MCNV's cost of the finest level.
  const double solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  {  // written once for the stage (also when interrupted: the finished frequencies), never per frequency
    const FrequencyDatabase reported = reported_database(db, frames);
    tables.put("coefficients", coefficients_table(cfg, bodies, reported), cfg);
    tables.put("excitation", excitation_table(cfg, bodies, reported), cfg);
  }
  run_warnings(db.warnings);
  if (db.interrupted) return interrupted(cfg, db, folder);
  if (db.reused) say(fmt::format("seabem: {} frequencies reused from an earlier run (--resume)\n", db.reused));
  if (!db.any_ok()) return nothing_solved(db, folder);
  if (cfg.hydrodynamics_only || !bodies.motion_blocker.empty()) {
    const MotionSystem system = motion_system(cfg, bodies, db);
    say(motion_system_text(system));
    const WavePairs pairs = wave_pairs(cfg, db, bodies.reference_length);
    if (!study_mesh_convergence(cfg, opt, bodies, system, pairs, Motions{}, solve_seconds, omegas, frames, tables,
                                run_warnings, say))
      return interrupted(cfg, db, folder);
    return stop_before_motions(cfg, bodies, db, pairs, system, frames, tables, folder, opt, say);
  }

  // Stages 3-6, repeated on a refined grid while resonances are narrower than the spacing (REFN).
  Responses r;
  bool first = true;
  std::optional<FrequencyDatabase> stopped;  // interrupted during a refinement round
  const RefinementLog refinement =
      refine_frequencies(omegas, cfg.refinement, [&](const std::vector<double>& grid, RefinementRound& round) {
        FrequencyDatabase next = first ? std::move(db) : solve(grid, &r.db);
        first = false;
        if (next.interrupted) return stopped = std::move(next), false;
        r = respond(cfg, bodies, solver, std::move(next));
        if (InterruptGuard::stop_requested()) return false;
        if (cfg.refinement.active()) round = refinement_round(cfg, bodies, r);
        return true;
      });
  if (stopped) return interrupted(cfg, *stopped, folder);
  if (InterruptGuard::stop_requested()) return interrupted(cfg, r.db, folder);
  say(motion_system_text(r.system));
  if (refinement.enabled) say(refinement.text() + "\n");
  if (refinement.enabled && !refinement.converged) run_warnings({refinement.text()});
  if (!study_mesh_convergence(cfg, opt, bodies, r.system, r.pairs, r.motions, solve_seconds, omegas, frames, tables,
                              run_warnings, say))
    return interrupted(cfg, r.db, folder);
  return write_outputs(cfg, bodies, solver, r, frames, refinement, omegas, lid, run_warnings, tables, opt, folder, say);
}

}  // namespace

int serve_config(const RunConfig& cfg, const RunOptions& opt) {
  // Ctrl-C reaches every rank through mpirun: rank 0 alone acts on it (stop after the problems in
  // progress, cluster.hpp); this rank finishes its problem and is then released.
  std::signal(SIGINT, SIG_IGN);
  const PreparedBodies bodies = prepare_bodies(cfg);
  const std::vector<double> omegas = frequencies_rad_s(cfg, bodies.reference_length);
  serve_problems(run_solver(cfg, bodies, omegas, opt));
  return kExitOk;
}

int run_config(const RunConfig& cfg, const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  if (cfg.method == RunConfig::Method::Strip) return cluster_rank() > 0 ? kExitOk : run_strip(cfg, opt);
  if (cluster_rank() > 0) return serve_config(cfg, opt);
  const std::function<void(const std::string&)> say = [&](const std::string& s) {
    if (!opt.quiet) std::cout << s << std::flush;
  };
  say(fmt::format("seabem run: job '{}' ({})\n", cfg.job, cfg.deck.string()));
  check_output_dir(cfg);  // before the lock: it creates OUTD
  InterruptGuard guard;
  std::optional<io::FolderLock> lock;
  if (!opt.lock_held) {
    lock.emplace(cfg.output_dir, "seabem run " + cfg.deck.string());
    warn(lock->warnings());
    guard.set_lock_file(lock->path());
  }
  FolderState folder(cfg);
  try {
    return run_stages(cfg, opt, folder, say);
  } catch (const std::exception& e) {
    folder.incomplete("failed", e.what(), nullptr);
    throw;
  }
}

}  // namespace seabem::app
