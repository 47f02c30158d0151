// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Reader for the parts of an Ansys AQWA input deck (.dat) that describe an AQWA-LINE
/// (radiation-diffraction) run, converted to seabem's RunConfig plus one panel mesh per structure
/// (docs/aqwa_decks.md). Fixed-format 80-column cards, '*' in column 1 = comment; deck 0 (JOB ...)
/// then decks 1-7 (COOR, ELMn, MATE, GEOM, GLOB, FDRn, WFSn), each opened by a header with its name
/// in columns 11-14. The cards read, their columns and meaning are the reader's card table
/// (aqwa_cards(), `seabem run --list-cards`); decks 8+ and other element types are ignored with a
/// warning.
/// A card with END in columns 2-4 (or 1-5) closes its deck. Bad input throws seabem::InputError
/// with file:line:column and what was expected versus found.
///
/// Geometry is returned in seabem's frame: the deck's coordinates shifted by -ZLWL so that the
/// waterline is z = 0 (RunConfig::waterline_z is then 0). Panel order as AQWA's (anticlockwise
/// seen from the fluid = seabem's), DIFF panels -> Zone::Diffracting, others -> NonDiffracting.
/// SYMX (mirror y -> -y) / SYMY (x -> -x) half meshes are expanded to the full body; the symmetry
/// is kept in RunConfig::symmetry.
#include <complex>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "deck.hpp"
#include "seabem/mesh/mesh.hpp"

namespace seabem::app {

struct AqwaDeck {
  RunConfig config;          ///< bodies (mass, CoG, inertia, FIDP/FISK; no MeshSpec), environment,
                             ///< frequencies (rad/s, FrequencyUnit::RadPerSecond), headings (deg)
  std::vector<Mesh> meshes;  ///< one per body, full body, seabem frame (z shifted by -ZLWL)
  std::vector<double> zlwl;  ///< per body: the ZLWL of its ELM deck (m, deck frame)
  /// Per body, per panel of its mesh (SYMX/SYMY mirror images included): the deck line of the element
  /// card it comes from; and per body the line of its ELMn deck header. Errors found later (in the
  /// run's mesh checks) name these lines of the deck, not the intermediate .gdf.
  std::vector<std::vector<int>> panel_lines;
  std::vector<int> elm_lines;
  std::string job_type;              ///< JOB card program ("LINE", "DRIF", ...)
  std::vector<std::string> options;  ///< OPTIONS words (upper case)
  int restart_first = 1, restart_last = 5;
};

/// One card the AQWA reader understands, from the card table that reads it (docs/aqwa_decks.md
/// lists the same). card.values: the fields and their columns; card.example: a card as written
/// (fixed columns); card.min_words/max_words are not used (fixed-format cards).
struct AqwaCardHelp {
  std::string_view deck;  ///< "0", "1 COOR", "2 ELMn", "3 MATE", "4 GEOM", "5 GLOB", "6 FDRn", "7 WFSn"
  CardHelp card;          ///< keyword, or "(node)" / "(material)" for a deck's data card without one
};

/// Every AQWA card the reader understands, deck by deck.
std::vector<AqwaCardHelp> aqwa_cards();

/// Writes the AQWA cards deck by deck (for `seabem run --list-cards`).
void print_aqwa_cards(std::ostream& out);

/// Reads an AQWA .dat deck. Throws InputError for malformed or unsupported input.
AqwaDeck read_aqwa_deck(const std::filesystem::path& path);

/// True if the file's first non-comment card starts with "JOB " (AQWA deck 0), cheap to call.
bool looks_like_aqwa_deck(const std::filesystem::path& path);

/// Writes each body's diffracting panels as WAMIT .gdf files into mesh_dir and returns a copy of
/// the config whose bodies reference them (ZONE ALL: the panels are used as given), so that the
/// ordinary run pipeline can solve an AQWA deck unchanged.
RunConfig aqwa_run_config_with_mesh_files(const AqwaDeck& deck, const std::filesystem::path& mesh_dir);

// ---- phase conventions ------------------------------------------------------------------------
// seabem: q(t) = Re{Q exp(-i omega t)}, phase arg(Q) relative to the incident wave crest at the
// origin (a lag). AQWA-LINE: phase = lag in degrees relative to the wave crest at the CoG (Ansys
// Aqwa Theory/Reference Manual, "Phase angle": a positive phase means the peak comes after the crest
// has passed the CoG). The wave at the CoG is exp(i k d), d = x_G cos(beta) + y_G sin(beta), so
//   phase_AQWA = arg(Q) - k d   (no conjugation: both are lags).

/// AQWA phase (degrees, lag, wrapped to (-180, 180]) of a seabem complex amplitude.
/// wavenumber k (rad/m), heading beta (deg, direction of propagation), CoG (m).
double aqwa_phase_deg(std::complex<double> seabem_value, double wavenumber, double heading_deg, const Vec3& cog);

/// seabem complex amplitude (phase relative to the origin) from an AQWA amplitude and phase (deg).
std::complex<double> seabem_from_aqwa(double amplitude, double aqwa_phase_deg, double wavenumber, double heading_deg,
                                      const Vec3& cog);

}  // namespace seabem::app
