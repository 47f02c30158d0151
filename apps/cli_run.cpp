// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem run DECK [--resume] [--quiet] [--threads N]`, `seabem run --list-cards`.
#include <iostream>
#include <memory>
#include <string>

#include "aqwa_deck.hpp"
#include "commands.hpp"
#include "deck.hpp"
#include "run.hpp"
#include "strip_run.hpp"
#include "sweep.hpp"

namespace seabem::app {
namespace {

/// Every card of the seabem deck, then the AQWA cards the reader understands, from the card tables.
int list_cards() {
  std::cout << "seabem deck cards (docs/deck.md): KEYWORD values, meaning, example\n\n";
  print_cards(std::cout, deck_cards());
  std::cout << "Ansys AQWA .dat cards read (docs/aqwa_decks.md): KEYWORD fields, meaning, example\n\n";
  print_aqwa_cards(std::cout);
  return 0;
}

}  // namespace

void register_run_command(CLI::App& app, Runner& runner) {
  auto* run = app.add_subcommand(
      "run",
      "Run an input deck (docs/deck.md), an AQWA .dat deck or a WAMIT .pot (docs/wamit_input.md): hydrostatics, "
      "radiation/diffraction, RAOs");
  struct O {
    std::string deck;
    bool list_cards = false;
    RunOptions run;
  };
  auto o = std::make_shared<O>();
  run->add_option("deck", o->deck, "Input deck (required unless --list-cards)");
  run->add_flag("--list-cards", o->list_cards,
                "Print every deck card with its values, meaning and an example (and the AQWA cards read), then exit");
  run->add_flag("--resume", o->run.resume, "Reuse the frequencies an interrupted run already solved");
  run->add_flag("--quiet", o->run.quiet, "No progress bar or summary");
  run->add_flag("--no-report", o->run.no_report, "Do not write the HTML report (seabem report OUTD writes it later)");
  run->add_option("--threads", o->run.threads, "OpenMP threads (default: all cores)");
  run->add_option("--memory-limit", o->run.memory_limit_gib,
                  "GiB the run may use at its peak, instead of the available memory the run finds (MemAvailable, "
                  "cgroup, ulimit -v); 0: no memory check (docs/performance.md)")
      ->check(CLI::NonNegativeNumber);
  run->callback([&runner, o] {
    if (o->list_cards) {
      runner = list_cards;
      return;
    }
    if (o->deck.empty()) throw CLI::RequiredError("deck");
    runner = [o] { return run_deck_file(o->deck, o->run); };
  });
}

void register_strip_command(CLI::App& app, Runner& runner) {
  auto* strip = app.add_subcommand(
      "strip",
      "Run a seabem deck by strip theory (docs/strip.md): one body, deep water or finite depth; RAOs, loads and "
      "statistics in OUTD/strip/");
  struct O {
    std::string deck;
    bool lewis = false;
    RunOptions run;
  };
  auto o = std::make_shared<O>();
  strip->add_option("deck", o->deck, "Input deck (docs/deck.md)")->required();
  strip->add_flag("--quiet", o->run.quiet, "No summary");
  strip->add_flag("--lewis", o->lewis, "Each section's Lewis form instead of its close-fit contour (METH STRIP LEWIS)");
  strip->callback([&runner, o] {
    runner = [o] {
      RunConfig cfg = parse_deck(o->deck);
      cfg.strip_lewis = cfg.strip_lewis || o->lewis;
      return run_strip(cfg, o->run);
    };
  });
}

void register_sweep_command(CLI::App& app, Runner& runner) {
  auto* sweep = app.add_subcommand(
      "sweep",
      "Vary the catamaran generator's hull at constant displacement (docs/sweep.md): the deck run on each, strip "
      "theory or the panel method; peaks and significant motions against the parameter in OUTD/sweep/");
  struct O {
    std::string deck, vary = "spacing", method = "strip";
    std::vector<double> values;
    HullSpec base = usv_catamaran_spec(4);
    RunOptions run;
  };
  auto o = std::make_shared<O>();
  sweep->add_option("deck", o->deck, "Input deck (docs/deck.md): everything but the hull")->required();
  sweep
      ->add_option("--vary", o->vary,
                   "spacing | beam-draft (b/T at constant L, b T) | length-beam (L/b at constant "
                   "T, L b)")
      ->capture_default_str();
  sweep->add_option("--values", o->values, "The parameter's values (m for spacing), comma-separated")
      ->required()
      ->delimiter(',');
  sweep->add_option("--method", o->method, "strip | panel")
      ->capture_default_str()
      ->check(CLI::IsMember({"strip", "panel"}));
  sweep->add_option("--length", o->base.length, "Base demihull length, m")->capture_default_str();
  sweep->add_option("--breadth", o->base.breadth, "Base demihull breadth b, m")->capture_default_str();
  sweep->add_option("--draft", o->base.draft, "Base draft T, m")->capture_default_str();
  sweep->add_option("--spacing", o->base.separation, "Base demihull centreline spacing, m")->capture_default_str();
  sweep->add_option("--resolution", o->base.resolution, "Panels along the draft")->capture_default_str();
  sweep->add_flag("--quiet", o->run.quiet, "No progress lines");
  sweep->callback([&runner, o] {
    runner = [o] {
      SweepSpec spec;
      spec.parameter = sweep_parameter(o->vary);
      spec.values = o->values, spec.strip = o->method == "strip", spec.base = o->base;
      return run_sweep(parse_deck(o->deck), spec, o->run);
    };
  });
}

}  // namespace seabem::app
