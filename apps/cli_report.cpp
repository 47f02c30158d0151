// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem report OUTD [--deck DECK] [--python PATH]`.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "deck.hpp"
#include "report.hpp"
#include "roll_linearisation.hpp"
#include "seabem/error.hpp"
#include "seabem/io/folder_lock.hpp"
#include "seabem/io/run_folder.hpp"
#include "seabem/io/run_status.hpp"
#include "statistics.hpp"

namespace seabem::app {
namespace {

struct ReportCommand {
  std::string outd, deck;
  ReportOptions report;
  bool quiet = false;
  bool incomplete = false;
};

/// An incomplete folder (no run.complete: interrupted, failed, or still running) may mix the files
/// of two runs: refused unless --incomplete, then a warning.
void check_complete(const io::RunFolder& folder, bool allow) {
  if (folder.complete()) return;
  const std::string why = fmt::format(
      "the run that wrote this folder did not finish (no {}: interrupted, failed or still running), its files may "
      "be incomplete or of different runs",
      io::kRunCompleteName);
  if (!allow)
    throw InputError(
        folder.dir.string(),
        why + "; run the deck again (seabem run DECK --resume), or give --incomplete to report what is there");
  std::cerr << "seabem: warning: " << folder.dir.string() << ": " << why << "\n";
}

int run_report(const ReportCommand& o) {
  if (!std::filesystem::is_directory(o.outd)) throw InputError(o.outd, "not a folder");
  const io::FolderLock lock(o.outd, "seabem report " + o.outd);
  const io::RunFolder folder = io::read_run_folder(o.outd);
  check_complete(folder, o.incomplete);
  ReportData data = report_data(folder);
  if (!o.deck.empty()) {
    // The statistics again from the folder's results and the deck's SEAS, POIN, DURA, SPRD cards.
    const RunConfig cfg = parse_deck(o.deck);
    if (has_quadratic_roll_damping(cfg))
      throw InputError(o.deck,
                       "the deck has FIDP QROLL: its statistics need the motions and loads solved again for "
                       "each sea state (the run does it); run the deck instead (seabem run DECK --resume "
                       "reuses the solved frequencies)");
    const auto stats = compute_statistics(cfg, statistics_input(folder));
    write_statistics(stats, o.outd);
    data.tables.erase("statistics");
    data.tables.erase("spectra");
    if (stats) {
      data.tables["statistics"] = stats->statistics.table();
      data.tables["spectra"] = stats->spectra.table();
    }
    if (!o.quiet) {
      std::cout << "seabem: " << (stats ? stats->statistics.size() : 0) << " statistics rows in "
                << (folder.dir / "statistics.csv").string() << "\n";
      if (stats)
        for (const auto& w : stats->warnings) std::cerr << "seabem: warning: " << w << "\n";
    }
  }
  const ReportResult r = write_report(data, o.report);
  if (!o.quiet) {
    for (const auto& w : r.warnings) std::cerr << "seabem: warning: " << w << "\n";
    std::cout << "seabem: report written to " << r.html.string() << "\n";
  }
  return 0;
}

}  // namespace

void register_report_command(CLI::App& app, Runner& runner) {
  auto* cmd = app.add_subcommand(
      "report",
      "Write OUTD/report.html (plots of RAOs, coefficients, loads, spectra, statistics) from a run's outputs");
  auto o = std::make_shared<ReportCommand>();
  cmd->add_option("outd", o->outd, "Output folder of a run (with rao.csv, coefficients.csv, ...)")->required();
  cmd->add_option("--deck", o->deck,
                  "Recompute statistics.csv and spectra.csv first from this deck's SEAS, POIN, DURA, SPRD cards");
  cmd->add_option(
      "--python", o->report.python,
      "Python interpreter with numpy and matplotlib (default: $SEABEM_PYTHON, else " + default_python().string() + ")");
  cmd->add_flag("--quiet", o->quiet, "Print nothing but errors");
  cmd->add_flag("--incomplete", o->incomplete,
                "Report a folder whose run did not finish (no run.complete) instead of refusing it, with a warning");
  cmd->callback([&runner, o] { runner = [o] { return run_report(*o); }; });
}

}  // namespace seabem::app
