// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem report OUTD [--deck DECK] [--python PATH]`.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "deck.hpp"
#include "report.hpp"
#include "statistics.hpp"

namespace seabem::app {

void register_report_command(CLI::App& app, Runner& runner) {
  auto* cmd = app.add_subcommand(
      "report",
      "Write OUTD/report.html (plots of RAOs, coefficients, loads, spectra, statistics) from a run's outputs");
  struct O {
    std::string outd, deck;
    ReportOptions report;
    bool quiet = false;
  };
  auto o = std::make_shared<O>();
  cmd->add_option("outd", o->outd, "Output folder of a run (with rao.csv, coefficients.csv, ...)")->required();
  cmd->add_option("--deck", o->deck,
                  "Recompute statistics.csv and spectra.csv first from this deck's SEAS, POIN, DURA, SPRD cards");
  cmd->add_option("--python", o->report.python, "Python interpreter with matplotlib (default /usr/bin/python3)");
  cmd->add_flag("--quiet", o->quiet, "Print nothing but errors");
  cmd->callback([&runner, o] {
    runner = [o] {
      if (!o->deck.empty()) {
        const RunConfig cfg = parse_deck(o->deck);
        const StatisticsSummary s = write_statistics(cfg, o->outd);
        if (!o->quiet) {
          std::cout << "seabem: " << s.rows << " statistics rows in "
                    << (std::filesystem::path(o->outd) / "statistics.csv").string() << "\n";
          for (const auto& w : s.warnings) std::cerr << "seabem: warning: " << w << "\n";
        }
      }
      const ReportResult r = write_report(o->outd, o->report);
      if (!o->quiet) {
        for (const auto& w : r.warnings) std::cerr << "seabem: warning: " << w << "\n";
        std::cout << "seabem: report written to " << r.html.string() << "\n";
      }
      return 0;
    };
  });
}

}  // namespace seabem::app
