// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem run DECK` and seabem.run_deck(): a deck file of any of the three kinds, run.
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "aqwa_deck.hpp"
#include "cluster.hpp"
#include "run.hpp"
#include "seabem/io/folder_lock.hpp"
#include "wamit_input.hpp"

namespace seabem::app {
namespace {

/// A WAMIT .pot (docs/wamit_input.md), an Ansys AQWA .dat deck (fixed 80-column cards) or seabem's
/// own deck (docs/deck.md).
RunConfig read_any_deck(const std::filesystem::path& path) {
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

/// An Ansys AQWA .dat deck writes its meshes into OUTD: the run's lock is taken before.
int run_aqwa_deck(const std::filesystem::path& deck, const RunOptions& opt) {
  const AqwaDeck d = read_aqwa_deck(deck);
  if (cluster_rank() > 0) {  // an MPI rank serving rank 0: the same meshes in a folder of its own
    const std::filesystem::path own =
        std::filesystem::temp_directory_path() / fmt::format("seabem-rank{}-{}", cluster_rank(), ::getpid());
    const int code = run_config(aqwa_run_config_with_mesh_files(d, own / "aqwa_meshes"), opt);
    std::error_code ec;
    std::filesystem::remove_all(own, ec);
    return code;
  }
  const std::filesystem::path outd = d.config.output_dir, meshes = outd / "aqwa_meshes";
  const bool fresh = !std::filesystem::exists(outd);
  io::FolderLock lock(outd, "seabem run " + deck.string());
  for (const auto& w : lock.warnings()) std::cerr << "seabem: warning: " << w << "\n";
  RunOptions options = opt;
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
}

}  // namespace

int run_deck_file(const std::filesystem::path& deck, const RunOptions& opt) {
  if (!looks_like_aqwa_deck(deck) || is_wamit_pot(deck)) return run_config(read_any_deck(deck), opt);
  return run_aqwa_deck(deck, opt);
}

}  // namespace seabem::app
