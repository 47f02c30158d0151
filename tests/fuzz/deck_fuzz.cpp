// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the seabem deck parser (app::parse_deck, docs/deck.md) and the conversion of
// the deck's frequencies to rad/s. A deck either parses into a RunConfig or throws an InputError
// that names the deck file. Mesh files named by the deck are not opened by the parser.
#include <cstddef>
#include <cstdint>

#include "deck.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = seabem::fuzz::write_input(data, size, "input.deck");
  seabem::fuzz::expect_result_or_input_error(path, [](const std::filesystem::path& p) {
    const seabem::app::RunConfig config = seabem::app::parse_deck(p);
    if (config.bodies.empty()) seabem::fuzz::broken("a deck without a body was accepted");
    // A waterline length of 10 m for WLEN decks without LENG (the run takes it from the mesh).
    const double length = config.reference_length > 0 ? config.reference_length : 10.0;
    (void)seabem::app::frequencies_rad_s(config, length);
  });
  return 0;
}
