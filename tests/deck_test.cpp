// SPDX-License-Identifier: GPL-3.0-or-later
// The input deck: what parses, what each card means in SI, and every error path.
#include <gtest/gtest.h>

#include "test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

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
