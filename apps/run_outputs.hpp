// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The last stage of `seabem run`: the output files of the run's records (docs/output_formats.md).
/// Every table states what it holds, its units and conventions in its '#' header (output_header),
/// and none mentions post-processing options (cuts, sea states, points): adding or removing those
/// cards leaves the hydrodynamic and motion files byte-identical.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bodies.hpp"
#include "database.hpp"
#include "deck.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "sectional_loads.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/io/hydro_database.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {

/// "seabem <version> (git <revision>) <what> — job '<job>' (<title>)", "deck: <deck>" and the
/// provenance line.
std::vector<std::string> output_title(const RunConfig& config, const std::string& what);
/// What made the numbers: the build (version, git revision), the Green function and solver settings
/// of the deck and the fingerprint of its hydrodynamic inputs (deck and meshes: fingerprint(), not
/// changed by post-processing cards), on one line.
std::string provenance(const RunConfig& config);
/// output_title plus units, axes, time dependence, phase reference and the environment.
std::vector<std::string> output_header(const RunConfig& config, const std::string& what, int bodies = 1);
/// One header line per body held fixed (FIXD), saying that its RAO rows are zero by constraint.
std::vector<std::string> fixed_body_lines(const PreparedBodies& bodies);

/// coefficients.csv (A, B per frequency and DOF pair) and excitation.csv (per heading and DOF).
io::CsvTable coefficients_table(const RunConfig& config, const PreparedBodies& bodies, const FrequencyDatabase& db);
io::CsvTable excitation_table(const RunConfig& config, const PreparedBodies& bodies, const FrequencyDatabase& db);
/// rao.csv and rao_nondimensional.csv: one row per pair and DOF.
io::CsvTable rao_table(const RunConfig& config, const PreparedBodies& bodies, const WavePairs& pairs,
                       const Motions& motions);
io::CsvTable rao_nondimensional_table(const RunConfig& config, const PreparedBodies& bodies, const WavePairs& pairs,
                                      const Motions& motions);
/// loads.csv: one row per frequency, heading, cut and component; the header states the whole-body
/// residual, the mass distribution and the loads' warnings ("warning: ..." lines).
/// method_lines, when given, replace the lines on how the loads were made at forward speed.
io::CsvTable loads_table(const RunConfig& config, const PreparedBodies& bodies, const SectionalLoads& loads,
                         const std::vector<std::string>& method_lines = {});

/// hydrostatics.json (written before the solve): per body the hydrostatics, M and C with their sources.
nlohmann::json hydrostatics_json(const RunConfig& config, const PreparedBodies& bodies);
/// summary.json: natural periods, RAO peaks, L, U, Fn, the forward-speed method, the motion system
/// (M, C, B_ext, C_ext and their sources), the solver's system size, the failed frequencies. The run's
/// warnings (every "seabem: warning:" it printed, mesh preparation included) are added by add_warnings.
nlohmann::json summary_json(const RunConfig& config, const PreparedBodies& bodies, const FrequencyDatabase& db,
                            const WavePairs& pairs, const MotionSystem& system, const Motions& motions);

/// summary.json's "run": what was run — deck, job, title, each body's mesh files and wetted panels,
/// the panels solved (the symmetry planes used, the lid and why), depth (m, null = deep water), speed,
/// the forward-speed method, headings (deg), the wave frequencies (rad/s, and the deck's values and
/// unit) and the Green function's settings at the lowest frequency.
nlohmann::json run_json(const RunConfig& config, const PreparedBodies& bodies, const solver::Solver& solver,
                        const std::vector<double>& omegas, const LidChoice& lid);
/// Appends warnings to summary["warnings"] (an array of strings), leaving out those already in it;
/// entries already there (of any stage, strings or objects) are kept.
void add_warnings(nlohmann::json& summary, const std::vector<std::string>& warnings);

/// The record of the database writers (no panel values), with the motion system's M and C and the RAOs;
/// with FSCO PANEL at speed in the per-(omega, heading) layout (HydroDatabase::speed_pairs).
io::HydroDatabase hydro_database(const RunConfig& config, const PreparedBodies& bodies, const FrequencyDatabase& db,
                                 const WavePairs& pairs, const MotionSystem& system, const Motions& motions);
/// PVTK: the panel pressures of the solved frequency nearest to each requested one, every heading.
void write_pressure_files(const RunConfig& config, const PreparedBodies& bodies, const solver::Solver& solver,
                          const FrequencyDatabase& db, const Motions& motions);

/// The motion system as printed by the run (one line per matrix).
std::string motion_system_text(const MotionSystem& system);
/// The summary the run prints at the end (bodies, natural periods, RAO peaks).
std::string summary_text(const RunConfig& config, const PreparedBodies& bodies, const MotionSystem& system,
                         const Motions& motions);

}  // namespace seabem::app
