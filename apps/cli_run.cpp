// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem run DECK [--resume] [--quiet] [--threads N]`, `seabem run --list-cards`.
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "aqwa_deck.hpp"
#include "cluster.hpp"
#include "commands.hpp"
#include "deck.hpp"
#include "run.hpp"
#include "wamit_input.hpp"
#include "seabem/io/folder_lock.hpp"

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

/// A WAMIT .pot (docs/wamit_input.md), an Ansys AQWA .dat deck (fixed 80-column cards) or seabem's
/// own deck (docs/deck.md).
RunConfig read_any_deck(const std::string& path) {
  if (is_wamit_pot(path)) {
    RunConfig cfg = read_wamit_run(path);
    finish_config(cfg, true);
    return cfg;
  }
  if (looks_like_aqwa_deck(path)) {
    const AqwaDeck d = read_aqwa_deck(path);
    return aqwa_run_config_with_mesh_files(d, d.config.output_dir / "aqwa_meshes");
  }
  return parse_deck(path);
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
    runner = [o] {
      if (o->run.threads > 0) omp_set_num_threads(o->run.threads);
      if (!looks_like_aqwa_deck(o->deck) || is_wamit_pot(o->deck)) return run_config(read_any_deck(o->deck), o->run);
      // An Ansys AQWA .dat deck writes its meshes into OUTD: the run's lock is taken before.
      const AqwaDeck d = read_aqwa_deck(o->deck);
      if (cluster_rank() > 0) {  // an MPI rank serving rank 0: the same meshes in a folder of its own
        const std::filesystem::path own =
            std::filesystem::temp_directory_path() / fmt::format("seabem-rank{}-{}", cluster_rank(), ::getpid());
        const int code = run_config(aqwa_run_config_with_mesh_files(d, own / "aqwa_meshes"), o->run);
        std::error_code ec;
        std::filesystem::remove_all(own, ec);
        return code;
      }
      const std::filesystem::path outd = d.config.output_dir, meshes = outd / "aqwa_meshes";
      const bool fresh = !std::filesystem::exists(outd);
      io::FolderLock lock(outd, "seabem run " + o->deck);
      for (const auto& w : lock.warnings()) std::cerr << "seabem: warning: " << w << "\n";
      RunOptions options = o->run;
      options.lock_held = true;
      try {
        return run_config(aqwa_run_config_with_mesh_files(d, meshes), options);
      } catch (const InputError&) {
        // Refused before any result: the meshes this run wrote into a new OUTD are removed (the lock then
        // removes the folder it made, once empty).
        std::error_code ec;
        const auto only_meshes = [&] {
          for (const auto& e : std::filesystem::directory_iterator(outd, ec))
            if (e.path().filename() != meshes.filename() && e.path().filename() != io::kLockFileName) return false;
          return !ec;
        };
        if (fresh && only_meshes()) std::filesystem::remove_all(meshes, ec);
        throw;
      }
    };
  });
}

}  // namespace seabem::app
