// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the AQWA .dat reader (app::read_aqwa_deck, docs/aqwa_decks.md), with the
// cheap AQWA-or-not test the CLI runs first. An AQWA deck either reads into a RunConfig and one
// mesh per body or throws an InputError that names the file.
#include <cstddef>
#include <cstdint>

#include "aqwa_deck.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = seabem::fuzz::write_input(data, size, "input.dat");
  (void)seabem::app::looks_like_aqwa_deck(path);
  seabem::fuzz::expect_result_or_input_error(path, [](const std::filesystem::path& p) {
    const seabem::app::AqwaDeck deck = seabem::app::read_aqwa_deck(p);
    if (deck.meshes.size() != deck.config.bodies.size()) seabem::fuzz::broken("one mesh per body");
    for (const seabem::Mesh& m : deck.meshes)
      if (!m.vertices.allFinite()) seabem::fuzz::broken("a vertex coordinate is not finite");
  });
  return 0;
}
