// SPDX-License-Identifier: GPL-3.0-or-later
// The input deck: what parses, what each card means in SI, and every error path.
#include <gtest/gtest.h>

#include "markdown_table.hpp"
#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "deck.hpp"
#include "seabem/error.hpp"

namespace fs = std::filesystem;
using seabem::InputError;
using namespace seabem::app;

namespace {
fs::path write_deck(const std::string& name, const std::string& text) {
  const fs::path dir = seabem::test::test_temp_dir("seabem_deck_test");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

/// Parses and returns the InputError (fails the test when there is none).
InputError parse_error(const std::string& text) {
  const auto p = write_deck("bad.deck", text);
  try {
    parse_deck(p);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for deck:\n" << text;
  return InputError("", "none");
}

/// The deck "MESH a.gdf", "FREQ 1" and `cards` (one card per line).
RunConfig parse_with(const std::string& cards) {
  return parse_deck(write_deck("cards.deck", "MESH a.gdf\nFREQ 1\n" + cards + "\n"));
}

/// How a Markdown card table (rows "| `KEYWORD` | values | meaning | example |") differs from the
/// card table of the deck: one line per missing, extra, repeated or differing card.
std::vector<std::string> card_table_mismatches(const std::string& markdown, const std::vector<CardHelp>& cards) {
  std::map<std::string, std::vector<std::string>> rows;
  std::vector<std::string> out;
  for (const auto& row : seabem::test::table_rows(markdown, "| `")) {
    const auto& c = row.cells;
    if (c.size() != 4) {
      out.push_back("line " + std::to_string(row.line) + ": expected 4 cells but found " + std::to_string(c.size()));
      continue;
    }
    if (rows.count(c[0])) out.push_back("card " + c[0] + " is listed twice");
    rows[c[0]] = c;
  }
  for (const auto& card : cards) {
    const std::string kw(card.keyword);
    const std::string expected = "| `" + kw + "` | " + std::string(card.values) + " | " + std::string(card.meaning) +
                                 " | `" + std::string(card.example) + "` |";
    const auto it = rows.find(kw);
    if (it == rows.end()) {
      out.push_back("no row for card " + kw + "; expected " + expected);
      continue;
    }
    const auto& r = it->second;
    if (r[1] != card.values || r[2] != card.meaning || r[3] != card.example)
      out.push_back("row of card " + kw + " differs from the card table; expected " + expected);
    rows.erase(it);
  }
  for (const auto& [kw, r] : rows) out.push_back("card " + kw + " is listed but the deck does not know it");
  return out;
}
}  // namespace

TEST(Deck, FullDeckParsesIntoSIUnits) {
  const auto p = write_deck("ok.deck", R"(# a catamaran
JOB usv
TITL USV catamaran, reference study
MESH hull.gdf gdf mm
MOVE 0 0 -0.1
ROTA 1.5 -0.5
MASS 16062
COG 5.6 0 0.45
GYRA 1.68 2.9775 2.9775
DENS 1025
ACCG 9.81
DPTH 20
FREQ RANGE 0.5 1.0 0.25
DIRN 90 120 150 180
FWDS 3 kn
ILID ON
FIDP ROLL 0.05
FISK 3 3 1000
SYMM xz
OUTD results
)");
  const RunConfig c = parse_deck(p);
  EXPECT_EQ(c.job, "usv");
  EXPECT_EQ(c.title, "USV catamaran, reference study");
  ASSERT_EQ(c.bodies.size(), 1u);
  const auto& b = c.bodies[0];
  ASSERT_EQ(b.meshes.size(), 1u);
  EXPECT_EQ(b.meshes[0].file, p.parent_path() / "hull.gdf");  // relative to the deck
  EXPECT_DOUBLE_EQ(b.meshes[0].length_scale, 1e-3);
  EXPECT_DOUBLE_EQ(b.meshes[0].translation.z(), -0.1);
  EXPECT_DOUBLE_EQ(b.meshes[0].heel_deg, 1.5);
  EXPECT_DOUBLE_EQ(b.mass, 16062);
  EXPECT_DOUBLE_EQ(b.cog->x(), 5.6);
  EXPECT_DOUBLE_EQ(b.radii_of_gyration->y(), 2.9775);
  EXPECT_DOUBLE_EQ(b.roll_damping_fraction, 0.05);
  EXPECT_DOUBLE_EQ(b.extra_stiffness(2, 2), 1000);
  EXPECT_DOUBLE_EQ(c.depth, 20);
  ASSERT_EQ(c.frequency_values.size(), 3u);
  EXPECT_DOUBLE_EQ(c.frequency_values[2], 1.0);
  EXPECT_EQ(c.headings_deg.size(), 4u);
  EXPECT_NEAR(c.speed, 3 * 1852.0 / 3600.0, 1e-12);  // knots -> m/s
  EXPECT_EQ(c.lid, RunConfig::LidMode::On);
  EXPECT_EQ(c.symmetry, "xz");
  EXPECT_EQ(c.output_dir, p.parent_path() / "results");
}

TEST(Deck, FrequencyUnitsConvertToRadPerSecond) {
  RunConfig c;
  c.g = 9.81;
  c.frequency_values = {2.0};
  c.frequency_unit = FrequencyUnit::Period;
  EXPECT_NEAR(frequencies_rad_s(c, 10)[0], std::numbers::pi, 1e-14);
  c.frequency_unit = FrequencyUnit::Hertz;
  EXPECT_NEAR(frequencies_rad_s(c, 10)[0], 4 * std::numbers::pi, 1e-14);
  // lambda/L = 1 with L = 10 m, deep water: omega = sqrt(2 pi g / lambda).
  c.frequency_values = {1.0};
  c.frequency_unit = FrequencyUnit::WavelengthOverLength;
  EXPECT_NEAR(frequencies_rad_s(c, 10)[0], std::sqrt(2 * std::numbers::pi * 9.81 / 10), 1e-14);
  // Finite depth: omega^2 = g k tanh(k h).
  c.depth = 5;
  const double k = 2 * std::numbers::pi / 10;
  EXPECT_NEAR(frequencies_rad_s(c, 10)[0], std::sqrt(9.81 * k * std::tanh(k * 5)), 1e-14);
}

TEST(Deck, UnknownCardSuggestsTheNearestOne) {
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nDPHT 20\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 1);
  EXPECT_NE(std::string(e.what()).find("did you mean DPTH"), std::string::npos) << e.what();
}

TEST(Deck, BadNumberNamesLineColumnAndWhatWasFound) {
  const InputError e = parse_error("MESH a.gdf\nFREQ 0.5 abc 1.0\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 10);
  EXPECT_NE(std::string(e.what()).find("'abc'"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("bad.deck:2:10"), std::string::npos) << e.what();
}

TEST(Deck, PhysicallyImpossibleValuesAreErrors) {
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 0.0 1.0\n").line(), 2);  // zero frequency
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ -1\n").line(), 2);       // negative frequency
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nDPTH -3\n").line(), 3);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nMASS 0\n").line(), 3);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nDENS -1025\n").line(), 3);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nCOG 1 2\n").line(), 3);  // wrong count
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nILID MAYBE\n").line(), 3);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nFWDS 3 furlongs\n").line(), 3);
  EXPECT_EQ(parse_error("MOVE 0 0 1\nMESH a.gdf\nFREQ 1\n").line(), 1);  // MOVE before MESH
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nPERD 5\n").line(), 3);      // two frequency cards
}

TEST(Deck, MissingEssentialsAreErrors) {
  EXPECT_NE(std::string(parse_error("FREQ 1\n").what()).find("no MESH"), std::string::npos);
  EXPECT_NE(std::string(parse_error("MESH a.gdf\n").what()).find("no frequencies"), std::string::npos);
  EXPECT_THROW(parse_deck("/nonexistent/deck.txt"), InputError);
}

// Found by the deck fuzzer (tests/fuzz/corpus/deck/huge_range.deck): the count of a RANGE overflowed an
// int (undefined behaviour) or asked for gigabytes. At most 1e6 values, the limit named at the step.
TEST(Deck, RangeGivingTooManyValuesIsAnErrorAtTheStep) {
  const InputError e = parse_error("MESH a.gdf\nFREQ RANGE 0.1 1e300 1e-300\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.column(), 22);
  EXPECT_NE(std::string(e.what()).find("at most 1000000 values"), std::string::npos) << e.what();
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nPVTK RANGE 1 1000001 1\n").line(), 3);      // 1000001 values
  EXPECT_EQ(parse_with("PVTK RANGE 1 1000000 1").pressure_vtk_omegas.size(), 1000000u);  // the limit itself
}

// A fuzz-like pass: random mutations of a valid deck either parse or throw InputError — never
// crash, never throw anything else.
TEST(Deck, MangledDecksNeverCrash) {
  const std::string good =
      "JOB x\nMESH a.gdf mm\nMOVE 0 0 1\nMASS 1000\nCOG 0 0 0.1\nGYRA 1 2 2\n"
      "FREQ RANGE 0.5 1.5 0.5\nDIRN 180 90\nFWDS 2 kn\nDPTH INF\nFIDP 4 4 10\nOUTD out\n";
  std::mt19937 rng(12345);
  const std::string alphabet = "abcXYZ019 .-+#\n\"e";
  int parsed = 0, rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string s = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % s.size();
      switch (rng() % 3) {
        case 0:
          s.erase(pos, 1 + rng() % 3);
          break;
        case 1:
          s.insert(pos, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          s[pos] = alphabet[rng() % alphabet.size()];
          break;
      }
      if (s.empty()) s = "\n";
    }
    const auto p = write_deck("fuzz.deck", s);
    try {
      parse_deck(p);
      ++parsed;
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find("fuzz.deck"), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected exception type for deck:\n" << s << "\n" << e.what();
    }
  }
  EXPECT_GT(rejected, 0);
  EXPECT_GT(parsed + rejected, 399);
}

TEST(Deck, LoadAndSeaStateCards) {
  const auto p = write_deck("loads.deck",
                            "MESH a.gdf\nFREQ 1\nCUTS X 0.25 0.5\nCUTS Y0\nCUTS DIST 12\nCUTS XM 3.5\nNAXZ 0.3\n"
                            "LFRM EARTH\nPMAS 100 1 0 0.5 10 20 30\nMDIS 0 10 50 0 0.4\nSEAS ITTC 1.2 5.5\n"
                            "SEAS JONS 2 8 2.0\nSEAS SS 3\nSEAS OCHI 1.2 13 3 1.6 7 1.5\nPOIN bridge 9 0 2.5\n"
                            "DURA 1.5\nSPRD 2\n");
  const RunConfig c = parse_deck(p);
  ASSERT_EQ(c.cuts.size(), 4u);
  EXPECT_EQ(c.cuts[0].kind, CutSpec::Kind::Fraction);
  EXPECT_DOUBLE_EQ(c.cuts[1].value, 0.5);
  EXPECT_EQ(c.cuts[2].kind, CutSpec::Kind::Centreplane);
  EXPECT_EQ(c.cuts[3].kind, CutSpec::Kind::Metres);
  EXPECT_EQ(c.distribution_cuts, 12);
  EXPECT_DOUBLE_EQ(c.neutral_axis_z, 0.3);
  EXPECT_TRUE(c.load_frame_inertial);
  ASSERT_EQ(c.lumped_masses.size(), 1u);
  EXPECT_DOUBLE_EQ(c.lumped_masses[0].inertia.z(), 30);
  ASSERT_EQ(c.mass_strips.size(), 1u);
  EXPECT_DOUBLE_EQ(c.mass_strips[0].mass_per_metre, 50);
  ASSERT_EQ(c.sea_states.size(), 4u);
  EXPECT_EQ(c.sea_states[0].kind, "ITTC");
  EXPECT_DOUBLE_EQ(c.sea_states[1].gamma, 2.0);
  EXPECT_EQ(c.sea_states[2].number, 3);
  ASSERT_EQ(c.sea_states[3].ochi.size(), 2u);
  EXPECT_DOUBLE_EQ(c.sea_states[3].ochi[1][2], 1.5);
  EXPECT_DOUBLE_EQ(c.sea_states[3].hs, 2.0);  // sqrt(1.2^2 + 1.6^2)
  ASSERT_EQ(c.points.size(), 1u);
  EXPECT_EQ(c.points[0].name, "bridge");
  EXPECT_DOUBLE_EQ(c.duration_hours, 1.5);
  EXPECT_DOUBLE_EQ(c.spreading_s, 2);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nCUTS X 1.5\n").line(), 3);  // fraction outside (0, 1)
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nSEAS SS 1\n").line(), 3);   // no period for SS 1
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nSEAS JONS 2 8 0.5\n").line(), 3);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nSEAS OCHI 1.2 13 3 1.6 7\n").line(), 3);  // incomplete triplet
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nSEAS OCHI 1.2 13 0\n").line(), 3);        // lambda must be > 0
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nMDIS 5 1 10 0 0\n").line(), 3);           // x1 < x0
}

// docs/deck.md lists exactly the cards of the table that parses them, with the same values,
// meaning and example (backticks aside).
TEST(DeckCards, DocsListExactlyTheCardTable) {
  const std::string doc = seabem::test::read_text(seabem::test::source_dir() / "docs" / "deck.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& m : card_table_mismatches(doc, deck_cards())) ADD_FAILURE() << "docs/deck.md: " << m;
}

// The comparison above can fail: a missing row, an extra row and a changed values column are each
// found.
TEST(DeckCards, DocsComparisonFindsMissingExtraAndChangedRows) {
  const std::string doc = seabem::test::read_text(seabem::test::source_dir() / "docs" / "deck.md");
  const auto without = [&](const std::string& start) {
    const auto a = doc.find(start);
    EXPECT_NE(a, std::string::npos) << start;
    return doc.substr(0, a) + doc.substr(doc.find('\n', a) + 1);
  };
  const auto missing = card_table_mismatches(without("| `ENCF` |"), deck_cards());
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("no row for card ENCF"), std::string::npos) << missing[0];
  const auto extra = card_table_mismatches(doc + "| `XTRA` | v | m | `XTRA 1` |\n", deck_cards());
  ASSERT_EQ(extra.size(), 1u);
  EXPECT_NE(extra[0].find("XTRA"), std::string::npos) << extra[0];
  std::string changed = doc;
  const auto at = changed.find("| `LIMS` | ");
  ASSERT_NE(at, std::string::npos);
  changed.insert(at + 11, "`ALL`, ");
  const auto differs = card_table_mismatches(changed, deck_cards());
  ASSERT_EQ(differs.size(), 1u);
  EXPECT_NE(differs[0].find("card LIMS differs"), std::string::npos) << differs[0];
}

// Every example of the table is a valid card (the frequency cards replace the base deck's FREQ); an
// example with alternatives ("ROTA 0 0.5, ROTA 0 0 90") is parsed one alternative per deck, as cards
// that stand once per mesh or body would otherwise be repeated.
TEST(DeckCards, EveryExampleParses) {
  for (const auto& card : deck_cards()) {
    std::vector<std::string> alternatives;
    std::string example(card.example);
    const std::string separator = ", " + std::string(card.keyword) + " ";
    for (std::size_t at; (at = example.find(separator)) != std::string::npos;) {
      alternatives.push_back(example.substr(0, at));
      example.erase(0, at + 2);
    }
    alternatives.push_back(example);
    const bool frequencies =
        card.keyword == "FREQ" || card.keyword == "PERD" || card.keyword == "HRTZ" || card.keyword == "WLEN";
    for (const std::string& alternative : alternatives) {
      std::string deck = "MESH a.gdf\n" + std::string(frequencies ? "" : "FREQ 1\n") + alternative + "\nMESH b.gdf\n";
      if (card.keyword == "WAMI") {  // the first card, with a WAMIT model beside the deck
        write_deck("model.pot", "model\n -1\n 1 1\n 1\n 6.0\n 1\n 180.0\n 1\n model.gdf\n 0 0 0 0\n 1 1 1 1 1 1\n");
        write_deck("model.frc", "model\n 1 0 1 1 0 0 0 0 0\n 1025\n 0 0 -0.1\n 1 0 0\n 0 1 0\n 0 0 1\n 0\n 0\n");
        write_deck("model.gdf", "model\n 1.0 9.80665\n 0 0\n 0\n");
        deck = alternative + "\n";
      }
      try {
        parse_deck(write_deck("example.deck", deck));
      } catch (const InputError& e) {
        ADD_FAILURE() << card.keyword << " example '" << alternative << "': " << e.what();
      }
    }
  }
}

TEST(DeckCards, EveryCardHasValuesMeaningAndExample) {
  const auto cards = deck_cards();
  EXPECT_GE(cards.size(), 40u);
  for (const auto& c : cards) {
    EXPECT_EQ(c.keyword.size() <= 4 && c.keyword.size() >= 3, true) << c.keyword;
    EXPECT_FALSE(c.meaning.empty()) << c.keyword;
    EXPECT_EQ(c.example.substr(0, c.keyword.size()), c.keyword) << c.keyword;
    if (c.keyword != "END") {
      EXPECT_FALSE(c.values.empty()) << c.keyword;
    }
  }
  std::ostringstream listed;
  listed << "\n";
  print_cards(listed, cards);
  for (const auto& c : cards)
    EXPECT_NE(listed.str().find("\n" + std::string(c.keyword) + " "), std::string::npos) << c.keyword;
}

TEST(DeckCards, WrongWordCountNamesTheCardsValuesAndAnExample) {
  const InputError few = parse_error("MESH a.gdf\nFREQ 1\nCOG 1 2\n");
  EXPECT_EQ(few.line(), 3);
  EXPECT_EQ(few.column(), 1);  // the line ends: the keyword is pointed at
  EXPECT_NE(few.message().find("COG: expected x y z (3 values) but found 2"), std::string::npos) << few.what();
  EXPECT_NE(few.message().find("e.g. COG 5.6 0 0.45"), std::string::npos) << few.what();
  const InputError many = parse_error("MESH a.gdf\nFREQ 1\nDENS 1025 1000\n");
  EXPECT_EQ(many.column(), 11);  // the first word too many
  EXPECT_NE(many.message().find("(1 value) but found 2"), std::string::npos) << many.what();
  EXPECT_NE(parse_error("MESH a.gdf\nFREQ 1\nFIDP 1\n").message().find("2 to 6 values"), std::string::npos);
  EXPECT_NE(parse_error("MESH a.gdf\nFREQ 1\nDIRN\n").message().find("at least 1 value"), std::string::npos);
}

TEST(DeckCards, UnknownCardHintComesFromTheTable) {
  // The new cards are known to the hint too: a transposition and a substitution.
  EXPECT_NE(parse_error("MESH a.gdf\nFREQ 1\nECNF TOL 1e-3\n").message().find("did you mean ENCF"), std::string::npos);
  EXPECT_NE(parse_error("MESH a.gdf\nFREQ 1\nLIMZ BOTH\n").message().find("did you mean LIMS"), std::string::npos);
  const InputError far = parse_error("MESH a.gdf\nFREQ 1\nQQQQQQ 1\n");
  EXPECT_EQ(far.message().find("did you mean"), std::string::npos) << far.what();
  EXPECT_NE(far.message().find("unknown card 'QQQQQQ'"), std::string::npos) << far.what();
}

TEST(DeckCards, SpeedMethodFsco) {
  EXPECT_EQ(parse_with("").speed_method, RunConfig::SpeedMethod::Panel);  // default
  EXPECT_EQ(parse_with("FSCO PANEL").speed_method, RunConfig::SpeedMethod::Panel);
  EXPECT_EQ(parse_with("FSCO stf").speed_method, RunConfig::SpeedMethod::Stf);
  EXPECT_EQ(parse_with("FSCO NONE").speed_method, RunConfig::SpeedMethod::None);
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nFSCO  WAMIT\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 7);
  EXPECT_NE(e.message().find("expected PANEL, STF or NONE but found 'WAMIT'"), std::string::npos) << e.what();
  EXPECT_EQ(parse_with("").speed_pressure, RunConfig::SpeedPressure::Direct);  // default
  EXPECT_EQ(parse_with("FSCO PANEL TUCK").speed_pressure, RunConfig::SpeedPressure::Tuck);
  EXPECT_EQ(parse_with("FSCO panel direct").speed_pressure, RunConfig::SpeedPressure::Direct);
  const InputError t = parse_error("MESH a.gdf\nFREQ 1\nFSCO PANEL STRIP\n");
  EXPECT_EQ(t.column(), 12);
  EXPECT_NE(t.message().find("expected DIRECT or TUCK but found 'STRIP'"), std::string::npos) << t.what();
  const InputError s2 = parse_error("MESH a.gdf\nFREQ 1\nFSCO STF TUCK\n");
  EXPECT_NE(s2.message().find("expected no second word after STF"), std::string::npos) << s2.what();
}

TEST(DeckCards, HydrodynamicsOnlyAndMassCheck) {
  EXPECT_FALSE(parse_with("").hydrodynamics_only);  // defaults
  EXPECT_TRUE(parse_with("").mass_check);
  EXPECT_TRUE(parse_with("HYDR ONLY").hydrodynamics_only);
  EXPECT_FALSE(parse_with("HYDR all").hydrodynamics_only);
  EXPECT_FALSE(parse_with("MCHK OFF").mass_check);
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nMCHK MAYBE\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 6);
  EXPECT_NE(e.message().find("expected ON or OFF but found 'MAYBE'"), std::string::npos) << e.what();
}

TEST(DeckCards, SteadyFlowFsfl) {
  EXPECT_EQ(parse_with("").steady_flow, RunConfig::SteadyFlow::UniformStream);  // default
  EXPECT_EQ(parse_with("FSFL UNIFORM").steady_flow, RunConfig::SteadyFlow::UniformStream);
  EXPECT_EQ(parse_with("FSFL doublebody").steady_flow, RunConfig::SteadyFlow::DoubleBody);
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nFSFL DOUBLE\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 6);
  EXPECT_NE(e.message().find("expected UNIFORM or DOUBLEBODY but found 'DOUBLE'"), std::string::npos) << e.what();
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nFSFL UNIFORM DOUBLEBODY\n").column(), 14);  // one value only
}

TEST(DeckCards, EncounterFrequencyMergingEncf) {
  const RunConfig d = parse_with("");
  EXPECT_EQ(d.encounter_tolerance, 1e-6);  // defaults
  EXPECT_EQ(d.encounter_max, 0);
  const RunConfig tol = parse_with("ENCF TOL 1e-4");
  EXPECT_EQ(tol.encounter_tolerance, 1e-4);
  EXPECT_EQ(tol.encounter_max, 0);
  const RunConfig max = parse_with("ENCF MAX 40");
  EXPECT_EQ(max.encounter_tolerance, 1e-6);
  EXPECT_EQ(max.encounter_max, 40);
  const RunConfig both = parse_with("ENCF TOL 2.5e-3 MAX 12");
  EXPECT_EQ(both.encounter_tolerance, 2.5e-3);
  EXPECT_EQ(both.encounter_max, 12);
  const RunConfig swapped = parse_with("encf max 7 tol 0.01");
  EXPECT_EQ(swapped.encounter_tolerance, 0.01);
  EXPECT_EQ(swapped.encounter_max, 7);
  struct Bad {
    const char* card;
    int column;
    const char* message;
  };
  for (const Bad& b :
       {Bad{"ENCF TOL 0", 10, "greater than 0 and less than 0.5"},
        Bad{"ENCF TOL 0.5", 10, "greater than 0 and less than 0.5"},
        Bad{"ENCF TOL -1e-3", 10, "greater than 0 and less than 0.5"}, Bad{"ENCF TOL abc", 10, "found 'abc'"},
        Bad{"ENCF MAX 0", 10, "positive whole number"}, Bad{"ENCF MAX 2.5", 10, "positive whole number"},
        Bad{"ENCF TOL 1e-4 MAX", 15, "a value after MAX"},
        Bad{"ENCF STEP 1e-4", 6, "expected TOL or MAX but found 'STEP'"},
        Bad{"ENCF TOL 1e-4 TOL 1e-3", 15, "TOL at most once"}, Bad{"ENCF TOL", 1, "(2 to 4 values) but found 1"},
        Bad{"ENCF TOL 1e-4 MAX 4 TOL", 21, "(2 to 4 values) but found 5"}}) {
    const InputError e = parse_error(std::string("MESH a.gdf\nFREQ 1\n") + b.card + "\n");
    EXPECT_EQ(e.line(), 3) << b.card;
    EXPECT_EQ(e.column(), b.column) << b.card << ": " << e.what();
    EXPECT_NE(e.message().find(b.message), std::string::npos) << b.card << ": " << e.what();
  }
}

TEST(DeckCards, ResonanceRefinementRefn) {
  const RunConfig d = parse_with("");
  EXPECT_FALSE(d.refinement.on);                       // default off without SEAS, MAX 24, TOL 0.005
  EXPECT_TRUE(parse_with("SEAS PM 2").refinement.on);  // a deck with statistics refines by default
  EXPECT_FALSE(parse_with("SEAS PM 2\nREFN OFF").refinement.on);
  EXPECT_EQ(d.refinement.max_added, 24);
  EXPECT_EQ(d.refinement.tolerance, 0.005);
  EXPECT_TRUE(parse_with("REFN ON").refinement.on);
  EXPECT_FALSE(parse_with("REFN off").refinement.on);
  const RunConfig both = parse_with("REFN TOL 0.01 MAX 40");
  EXPECT_TRUE(both.refinement.on);  // MAX or TOL switch it on
  EXPECT_EQ(both.refinement.max_added, 40);
  EXPECT_EQ(both.refinement.tolerance, 0.01);
  EXPECT_EQ(parse_with("refn max 0").refinement.max_added, 0);
  struct Bad {
    const char* card;
    int column;
    const char* message;
  };
  for (const Bad& b : {Bad{"REFN TOL 0", 10, "between 0 and 1"}, Bad{"REFN MAX -1", 10, "from 0 to 10000"},
                       Bad{"REFN MAX 2.5", 10, "from 0 to 10000"}, Bad{"REFN ON 3", 9, "nothing after ON"},
                       Bad{"REFN STEP 3", 6, "expected ON, OFF, TOL or MAX but found 'STEP'"},
                       Bad{"REFN MAX 4 MAX 5", 12, "MAX at most once"}, Bad{"REFN TOL", 6, "a value after TOL"}}) {
    const InputError e = parse_error(std::string("MESH a.gdf\nFREQ 1\n") + b.card + "\n");
    EXPECT_EQ(e.line(), 3) << b.card;
    EXPECT_EQ(e.column(), b.column) << b.card << ": " << e.what();
    EXPECT_NE(e.message().find(b.message), std::string::npos) << b.card << ": " << e.what();
  }
}

TEST(DeckCards, MeshConvergenceMcnv) {
  EXPECT_FALSE(parse_with("").mesh_convergence.active());  // default: no study
  const RunConfig d = parse_with("MCNV 3");
  EXPECT_EQ(d.mesh_convergence.levels, 3);
  EXPECT_NEAR(d.mesh_convergence.ratio, std::sqrt(2.0), 1e-15);
  EXPECT_EQ(d.mesh_convergence.tolerance, 0.01);
  const RunConfig all = parse_with("mcnv 4 2 0.005");
  EXPECT_EQ(all.mesh_convergence.levels, 4);
  EXPECT_EQ(all.mesh_convergence.ratio, 2.0);
  EXPECT_EQ(all.mesh_convergence.tolerance, 0.005);
  struct Bad {
    const char* card;
    int column;
    const char* message;
  };
  for (const Bad& b :
       {Bad{"MCNV 1", 6, "from 2 to 6"}, Bad{"MCNV 2.5", 6, "from 2 to 6"}, Bad{"MCNV 3 1.05", 8, "from 1.1 to 2.5"},
        Bad{"MCNV 3 1.4 0", 12, "between 0 and 1"}, Bad{"MCNV 3 1.4 0.01 9", 17, "(1 to 3 values) but found 4"}}) {
    const InputError e = parse_error(std::string("MESH a.gdf\nFREQ 1\n") + b.card + "\n");
    EXPECT_EQ(e.line(), 3) << b.card;
    EXPECT_EQ(e.column(), b.column) << b.card << ": " << e.what();
    EXPECT_NE(e.message().find(b.message), std::string::npos) << b.card << ": " << e.what();
  }
}

TEST(DeckCards, OperatorsSolv) {
  using O = RunConfig::OperatorMode;
  EXPECT_EQ(parse_with("").operator_mode, O::Auto);  // default
  EXPECT_EQ(parse_with("").compression_tolerance, 1e-6);
  EXPECT_EQ(parse_with("SOLV DENSE").operator_mode, O::Dense);
  const RunConfig c = parse_with("solv compressed 1e-8");
  EXPECT_EQ(c.operator_mode, O::Compressed);
  EXPECT_EQ(c.compression_tolerance, 1e-8);
  EXPECT_EQ(parse_with("SOLV AUTO 1e-5").compression_tolerance, 1e-5);
  EXPECT_EQ(parse_with("SOLV DISTRIBUTED").operator_mode, O::Distributed);
  const RunConfig h = parse_with("SOLV HLU 1e-8");
  EXPECT_EQ(h.operator_mode, O::HierarchicalLu);
  EXPECT_EQ(h.compression_tolerance, 1e-8);
  struct Bad {
    const char* card;
    int column;
    const char* message;
  };
  for (const Bad& b :
       {Bad{"SOLV LU", 6, "AUTO, DENSE, COMPRESSED, DISTRIBUTED or HLU"},
        Bad{"SOLV DENSE 1e-6", 12, "nothing after DENSE"}, Bad{"SOLV COMPRESSED 0.1", 17, "from 1e-12 to 1e-2"},
        Bad{"SOLV COMPRESSED x", 17, "tolerance"}}) {
    const InputError e = parse_error(std::string("MESH a.gdf\nFREQ 1\n") + b.card + "\n");
    EXPECT_EQ(e.line(), 3) << b.card;
    EXPECT_EQ(e.column(), b.column) << b.card << ": " << e.what();
    EXPECT_NE(e.message().find(b.message), std::string::npos) << b.card << ": " << e.what();
  }
}

TEST(DeckCards, MethodMeth) {
  EXPECT_EQ(parse_with("").method, RunConfig::Method::Panel);  // default
  EXPECT_EQ(parse_with("METH STRIP").method, RunConfig::Method::Strip);
  EXPECT_EQ(parse_with("meth panel").method, RunConfig::Method::Panel);
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nMETH LEWIS\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.message().find("PANEL or STRIP"), std::string::npos) << e.what();
  EXPECT_FALSE(parse_with("METH STRIP").strip_lewis);
  EXPECT_TRUE(parse_with("METH STRIP LEWIS").strip_lewis);
  EXPECT_EQ(parse_with("METH strip lewis").method, RunConfig::Method::Strip);
  const InputError f = parse_error("MESH a.gdf\nFREQ 1\nMETH PANEL LEWIS\n");
  EXPECT_EQ(f.line(), 3);
  EXPECT_NE(f.message().find("LEWIS after STRIP"), std::string::npos) << f.what();
}

TEST(DeckCards, LidIlid) {
  EXPECT_EQ(parse_with("").lid, RunConfig::LidMode::Auto);  // default
  EXPECT_EQ(parse_with("ILID ON").lid, RunConfig::LidMode::On);
  EXPECT_EQ(parse_with("ILID off").lid, RunConfig::LidMode::Off);
  EXPECT_EQ(parse_with("ILID AUTO").lid, RunConfig::LidMode::Auto);
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nILID MAYBE\n");
  EXPECT_EQ(e.column(), 6);
  EXPECT_NE(e.message().find("expected ON, OFF or AUTO but found 'MAYBE'"), std::string::npos) << e.what();
}

TEST(DeckCards, AddedMassLimitsLims) {
  const RunConfig d = parse_with("");
  EXPECT_TRUE(d.zero_frequency_limit);  // default BOTH
  EXPECT_TRUE(d.infinite_frequency_limit);
  struct Case {
    const char* card;
    bool zero, inf;
  };
  for (const Case& c : {Case{"LIMS BOTH", true, true}, Case{"LIMS ZERO", true, false}, Case{"LIMS inf", false, true},
                        Case{"LIMS NONE", false, false}}) {
    const RunConfig r = parse_with(c.card);
    EXPECT_EQ(r.zero_frequency_limit, c.zero) << c.card;
    EXPECT_EQ(r.infinite_frequency_limit, c.inf) << c.card;
  }
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nLIMS INFINITY\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 6);
  EXPECT_NE(e.message().find("expected BOTH, ZERO, INF or NONE but found 'INFINITY'"), std::string::npos) << e.what();
}

TEST(DeckCards, SymmetrySymm) {
  EXPECT_EQ(parse_with("").symmetry, "auto");  // default
  for (const char* s : {"auto", "none", "xz", "yz", "xz+yz"})
    EXPECT_EQ(parse_with(std::string("SYMM ") + s).symmetry, s);
  for (const char* bad : {"xy", "XZ", "yz+xz", "both"}) {
    const InputError e = parse_error(std::string("MESH a.gdf\nFREQ 1\nSYMM ") + bad + "\n");
    EXPECT_EQ(e.line(), 3) << bad;
    EXPECT_EQ(e.column(), 6) << bad;
    EXPECT_NE(e.message().find("expected auto, none, xz, yz or xz+yz but found '" + std::string(bad) + "'"),
              std::string::npos)
        << e.what();
  }
}

TEST(DeckCards, ReferencePointRefpUlenAndRotaYaw) {
  const RunConfig c = parse_deck(
      write_deck("refp.deck",
                 "MESH a.gdf\nROTA 1 2 30\nREFP 1 2 -0.5 90\nBODY b\nMESH b.gdf\nREFP COG\nULEN 12.5\nFREQ 1\n"
                 "DIRN -180 0 180 360\n"));
  ASSERT_EQ(c.bodies.size(), 2u);
  EXPECT_DOUBLE_EQ(c.bodies[0].meshes[0].yaw_deg, 30);
  ASSERT_TRUE(c.bodies[0].reference_point);
  EXPECT_EQ(*c.bodies[0].reference_point, Eigen::Vector3d(1, 2, -0.5));
  EXPECT_DOUBLE_EQ(c.bodies[0].reference_yaw_deg, 90);
  EXPECT_FALSE(c.bodies[1].reference_point);
  EXPECT_DOUBLE_EQ(c.wamit_ulen, 12.5);
  // Headings equal modulo 360 are one heading, with a warning each.
  EXPECT_EQ(c.headings_deg, (std::vector<double>{-180, 0}));
  EXPECT_EQ(std::count_if(c.warnings.begin(), c.warnings.end(),
                          [](const std::string& w) { return w.find("modulo 360") != std::string::npos; }),
            2);
  const InputError refp = parse_error("MESH a.gdf\nFREQ 1\nREFP 1 2\n");
  EXPECT_EQ(refp.line(), 3);
  EXPECT_NE(refp.message().find("expected x y z [yaw] or COG"), std::string::npos) << refp.what();
  const InputError ulen = parse_error("MESH a.gdf\nFREQ 1\nULEN -2\n");
  EXPECT_EQ(ulen.line(), 3);
  EXPECT_EQ(ulen.column(), 6);
  const InputError wami = parse_error("MESH a.gdf\nWAMI model.pot\nFREQ 1\n");
  EXPECT_EQ(wami.line(), 2);
  EXPECT_NE(wami.message().find("must come before any BODY or MESH card"), std::string::npos) << wami.what();
  const InputError missing = parse_error("WAMI nothing_here.pot\n");
  EXPECT_NE(missing.message().find("nothing_here.frc"), std::string::npos) << missing.what();
}

// FIXD holds the body of its block fixed (docs/motions.md); it takes no value.
TEST(DeckCards, FixedBodyFixd) {
  const RunConfig cfg = parse_with("BODY quay\nMESH b.gdf\nFIXD\nBODY ship\nMESH c.gdf");
  ASSERT_EQ(cfg.bodies.size(), 3u);  // the unnamed first body of "MESH a.gdf", then quay, ship
  EXPECT_FALSE(cfg.bodies[0].fixed);
  EXPECT_TRUE(cfg.bodies[1].fixed);
  EXPECT_FALSE(cfg.bodies[2].fixed);
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nFIXD yes\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 6);
  EXPECT_NE(e.message().find("expected none (0 values) but found 1"), std::string::npos) << e.what();
}

// ---- input hardening (docs/deck.md, "Reading" and "Checks") ----------------------------------

// A WAMI file name longer than the file system allows is an input error at the card, not a crash
// (std::filesystem::exists threw ENAMETOOLONG; found by fuzz_deck).
TEST(DeckHardening, WamiFileNameTooLongIsAnInputError) {
  const InputError e = parse_error("WAMI " + std::string(300, 'x') + std::string(300, 'y') + ".pot\n");
  EXPECT_EQ(e.line(), 1) << e.what();
}

// RMSH: a positive size, an optional feature angle and curvature turn, once per mesh.
TEST(DeckCards, RemeshCard) {
  const RunConfig c = parse_with("RMSH 0.25 20");
  EXPECT_EQ(c.bodies.front().meshes.front().remesh_size, 0.25);
  EXPECT_EQ(c.bodies.front().meshes.front().remesh_feature_deg, 20);
  EXPECT_EQ(c.bodies.front().meshes.front().remesh_max_turn_deg, 0);  // uniform by default
  EXPECT_EQ(parse_with("RMSH 0.5 30 15").bodies.front().meshes.front().remesh_max_turn_deg, 15);
  EXPECT_NE(parse_error("MESH a.gdf\nRMSH 0.2 30 1\n").message().find("from 2 to 60"), std::string::npos);
  EXPECT_NE(parse_error("MESH a.gdf\nRMSH -1\n").message().find("panel size"), std::string::npos);
  EXPECT_NE(parse_error("MESH a.gdf\nRMSH 0.2 200\n").message().find("between 0 and 180"), std::string::npos);
}

TEST(DeckHardening, SecondScalarCardNamesBothLines) {
  const InputError dens = parse_error("DENS 1025\nMESH a.gdf\nFREQ 1\nDENS 1000\n");
  EXPECT_EQ(dens.line(), 4);
  EXPECT_NE(dens.message().find("the first DENS is at line 1"), std::string::npos) << dens.what();
  EXPECT_EQ(parse_error("JOB a\nMESH a.gdf\nFREQ 1\nJOB b\n").line(), 4);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nOUTD a\nOUTD b\n").line(), 4);
  // Per body: MASS twice in one body is an error, once in each of two bodies is not.
  const InputError mass = parse_error("MESH a.gdf\nMASS 1\nMASS 2\nFREQ 1\n");
  EXPECT_EQ(mass.line(), 3);
  EXPECT_NE(mass.message().find("line 2"), std::string::npos) << mass.what();
  EXPECT_NO_THROW(parse_with("MASS 1\nBODY b\nMESH b.gdf\nMASS 2"));
  // GYRA and INER both give the inertia.
  const InputError iner = parse_error("MESH a.gdf\nFREQ 1\nGYRA 1 1 1\nINER 1 0 0 1 0 1\n");
  EXPECT_EQ(iner.line(), 4);
  EXPECT_NE(iner.message().find("GYRA and INER both give the inertia"), std::string::npos) << iner.what();
  // Per mesh: MOVE twice after one MESH is an error, once after each of two meshes is not.
  EXPECT_EQ(parse_error("MESH a.gdf\nMOVE 0 0 1\nMOVE 0 0 2\nFREQ 1\n").line(), 3);
  EXPECT_NO_THROW(parse_with("MOVE 0 0 1\nMESH b.gdf\nMOVE 0 0 2"));
  EXPECT_EQ(parse_error("MESH a.gdf\nFIXD\nFIXD\nFREQ 1\n").line(), 3);
}

TEST(DeckHardening, SameMeshTwiceInABodyIsAnError) {
  const InputError e = parse_error("MESH a.gdf\nMESH a.gdf\nFREQ 1\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.message().find("already a mesh of body"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("(line 1)"), std::string::npos) << e.what();
  EXPECT_NO_THROW(parse_with("MESH a.gdf\nMOVE 0 5 0"));            // the same file elsewhere: a second hull
  EXPECT_NO_THROW(parse_with("BODY two\nMESH a.gdf\nMOVE 5 0 0"));  // in another body
}

TEST(DeckHardening, RepeatedFrequenciesMergedWithAWarning) {
  const RunConfig cfg = parse_deck(write_deck("rep.deck", "MESH a.gdf\nFREQ 1 1 1 2 0.5 2\n"));
  EXPECT_EQ(cfg.frequency_values, (std::vector<double>{1, 2, 0.5}));  // the first of each, in the given order
  ASSERT_EQ(cfg.warnings.size(), 1u);
  EXPECT_NE(cfg.warnings[0].find("FREQ: 3 repeated frequencies merged (6 given, 3 distinct"), std::string::npos)
      << cfg.warnings[0];
  EXPECT_TRUE(parse_with("").warnings.empty());
}

TEST(DeckHardening, FrequencyCountIsBounded) {
  // RANGE 0.1 19.1 0.01: 1901 frequencies, more than the default bound of 1000.
  const InputError e = parse_error("MESH a.gdf\nFREQ RANGE 0.1 19.1 0.01\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.message().find("1901 distinct frequencies, more than the bound of 1000 (NFRQ)"), std::string::npos)
      << e.what();
  const RunConfig cfg = parse_deck(write_deck("many.deck", "MESH a.gdf\nFREQ RANGE 0.1 19.1 0.01\nNFRQ 2000\n"));
  EXPECT_EQ(cfg.frequency_values.size(), 1901u);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nNFRQ 0\n").column(), 6);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nNFRQ 2000000\n").column(), 6);
  // A count beyond any integer is a clean error, not undefined behaviour.
  const InputError huge = parse_error("MESH a.gdf\nFREQ RANGE 0.1 1e300 1e-300\n");
  EXPECT_EQ(huge.line(), 2);
  EXPECT_NE(huge.message().find("at most 1000000 values"), std::string::npos) << huge.what();
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nDIRN RANGE 0 1e300 1e-300\n").line(), 3);
}

TEST(DeckHardening, NumbersAreDecimalAndWithinRange) {
  for (const char* bad : {"0x401", "inf", "nan", "1e400", "1,5"}) {
    const InputError e = parse_error(std::string("MESH a.gdf\nFREQ 1\nDENS ") + bad + "\n");
    EXPECT_EQ(e.line(), 3) << bad;
    EXPECT_EQ(e.column(), 6) << bad;
  }
  EXPECT_NE(parse_error("MESH a.gdf\nFREQ 1\nDENS 0x401\n").message().find("decimal number"), std::string::npos);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nDENS 1e-300\n").column(), 6);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nACCG 1e300\n").column(), 6);
  EXPECT_EQ(parse_error("MESH a.gdf\nFREQ 1\nDIRN 90 1e308\n").column(), 9);
  EXPECT_DOUBLE_EQ(parse_with("DENS 1.025e3").rho, 1025.0);
  EXPECT_DOUBLE_EQ(parse_with("DENS +1000").rho, 1000.0);
}

TEST(DeckHardening, JobIsAFileStemAndOutdNotEmpty) {
  for (const char* bad : {"../x", "/abs/path", "a/b", "..", ".", "a\\b", "c:x"}) {
    const InputError e = parse_error(std::string("JOB ") + bad + "\nMESH a.gdf\nFREQ 1\n");
    EXPECT_EQ(e.line(), 1) << bad;
    EXPECT_EQ(e.column(), 5) << bad;
    EXPECT_NE(e.message().find("file stem"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_with("JOB my.run-1_b").job, "my.run-1_b");
  EXPECT_TRUE(is_file_stem("x"));
  EXPECT_FALSE(is_file_stem(""));
  EXPECT_FALSE(is_file_stem("a\tb"));
  const InputError e = parse_error("MESH a.gdf\nFREQ 1\nOUTD \"\"\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.message().find("empty"), std::string::npos) << e.what();
}

TEST(DeckHardening, MeshFormatWordAgreesWithTheExtension) {
  const InputError e = parse_error("MESH box.gdf stl\nFREQ 1\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 14);
  EXPECT_NE(e.message().find("extension .gdf"), std::string::npos) << e.what();
  EXPECT_EQ(parse_with("MESH b.gdf GDF").bodies[0].meshes[1].format, "gdf");   // agrees (any case)
  EXPECT_EQ(parse_with("MESH b.hull gdf").bodies[0].meshes[1].format, "gdf");  // unknown extension: the word
  EXPECT_EQ(parse_with("MESH b.gdf auto mm").bodies[0].meshes[1].format, "auto");
}

TEST(DeckHardening, ByteOrderMarkAndEveryLineEndAccepted) {
  const std::string cards[] = {"JOB j", "MESH a.gdf", "FREQ 1 2", "DPTH 20"};
  for (const std::string bom : {"", "\xEF\xBB\xBF"})
    for (const std::string end : {"\n", "\r\n", "\r"}) {
      std::string text = bom;
      for (const auto& c : cards) text += c + end;
      const auto p = write_deck("enc.deck", "");
      std::ofstream(p, std::ios::binary) << text;
      const RunConfig cfg = parse_deck(p);
      EXPECT_EQ(cfg.job, "j");
      EXPECT_DOUBLE_EQ(cfg.depth, 20.0);
      EXPECT_EQ(cfg.frequency_values.size(), 2u);
    }
  // The line numbers count CR-only line ends.
  const auto p = write_deck("cr.deck", "");
  std::ofstream(p, std::ios::binary) << "MESH a.gdf\rFREQ 1\rDPHT 20\r";
  try {
    parse_deck(p);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_EQ(text_lines("a\r\n\r\nb\rc\n"), (std::vector<std::string>{"a", "", "b", "c"}));
  EXPECT_EQ(text_lines("\xEF\xBB\xBF"
                       "x"),
            (std::vector<std::string>{"x"}));
}
