// SPDX-License-Identifier: GPL-3.0-or-later
// The Ansys AQWA .dat deck reader on a hand-made box barge (tests/data/aqwa/box_barge.dat,
// written by make_box_barge.py: 10 x 4 m, draft 1 m, ZLWL = 1 m) and bad-input cases, plus the
// seabem <-> AQWA phase conversion on hand-computed examples. Expected geometry from the box
// dimensions (exact, 1e-12); phases to 1e-9 deg.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "markdown_table.hpp"
#include "test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>

#include "aqwa_deck.hpp"
#include "bodies.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/io.hpp"

namespace fs = std::filesystem;
using namespace seabem;
using namespace seabem::app;

namespace {

fs::path fixture(const char* name) { return fs::path(SEABEM_SOURCE_DIR) / "tests" / "data" / "aqwa" / name; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path write_deck(const std::string& name, const std::string& text) {
  const fs::path dir = seabem::test::test_temp_dir("seabem_aqwa_deck_test");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

/// The box deck with one line replaced (1-based line number of the first line containing `find`).
std::string box_with(const std::string& find, const std::string& replacement, int* line = nullptr) {
  std::istringstream in(read_text(fixture("box_barge.dat")));
  std::string out, s;
  bool done = false;
  int n = 0;
  while (std::getline(in, s)) {
    ++n;
    if (!done && s.find(find) != std::string::npos) {
      done = true;
      if (line) *line = n;
      if (replacement == "<delete>") continue;
      s = replacement;
    }
    out += s + "\n";
  }
  EXPECT_TRUE(done) << "fixture has no line containing '" << find << "'";
  return out;
}

InputError error_of(const std::string& text) {
  const auto p = write_deck("bad.dat", text);
  try {
    read_aqwa_deck(p);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", "none");
}

/// How the AQWA card table of a Markdown page (rows "| deck | `KEYWORD` | fields | read as |",
/// the deck cell starting with its number) differs from the reader's card table.
std::vector<std::string> aqwa_table_mismatches(const std::string& markdown, const std::vector<AqwaCardHelp>& cards) {
  std::map<std::string, std::vector<std::string>> rows;  // "deck KEYWORD" -> cells
  std::vector<std::string> out;
  for (const auto& row : seabem::test::table_rows(markdown, "| ")) {
    const auto& c = row.cells;
    if (c.empty() || c[0].empty() || !std::isdigit(static_cast<unsigned char>(c[0][0]))) continue;
    if (c.size() != 4) {
      out.push_back("line " + std::to_string(row.line) + ": expected 4 cells but found " + std::to_string(c.size()));
      continue;
    }
    const std::string key = c[0] + " " + c[1];
    if (rows.count(key)) out.push_back("card " + key + " is listed twice");
    rows[key] = c;
  }
  for (const auto& card : cards) {
    const std::string key = std::string(card.deck) + " " + std::string(card.card.keyword);
    const std::string expected = "| " + std::string(card.deck) + " | `" + std::string(card.card.keyword) + "` | " +
                                 std::string(card.card.values) + " | " + std::string(card.card.meaning) + " |";
    const auto it = rows.find(key);
    if (it == rows.end()) {
      out.push_back("no row for card " + key + "; expected " + expected);
      continue;
    }
    if (it->second[2] != card.card.values || it->second[3] != card.card.meaning)
      out.push_back("row of card " + key + " differs from the card table; expected " + expected);
    rows.erase(it);
  }
  for (const auto& [key, r] : rows) out.push_back("card " + key + " is listed but the reader does not know it");
  return out;
}

double area(const Mesh& m, Zone z) {
  double a = 0;
  for (int i : m.panels_in(z)) a += m.areas(i);
  return a;
}

}  // namespace

TEST(AqwaDeck, BoxBargeGeometryEnvironmentAndMass) {
  const AqwaDeck d = read_aqwa_deck(fixture("box_barge.dat"));
  EXPECT_EQ(d.job_type, "LINE");
  EXPECT_EQ(d.config.title, "Box barge 10 x 4 x 1 m");
  EXPECT_EQ(d.restart_first, 1);
  EXPECT_EQ(d.restart_last, 5);
  ASSERT_EQ(d.meshes.size(), 1u);
  ASSERT_EQ(d.config.bodies.size(), 1u);
  const Mesh& m = d.meshes[0];
  EXPECT_EQ(m.panel_count(), 27);
  EXPECT_EQ(m.panels_in(Zone::Diffracting).size(), 25u);
  EXPECT_EQ(m.panels_in(Zone::NonDiffracting).size(), 2u);
  // Wetted area of the box: bottom 10 x 4 + sides 2 x 10 x 1 + ends 2 x 4 x 1 = 68 m^2.
  EXPECT_NEAR(area(m, Zone::Diffracting), 68.0, 1e-12);
  EXPECT_NEAR(area(m, Zone::NonDiffracting), 4.0, 1e-12);
  // ZLWL = 1 applied: the wetted panels span z in [-1, 0]; normals point out of the box.
  const Eigen::Vector3d centre(0, 0, -0.5);
  for (int i : m.panels_in(Zone::Diffracting)) {
    EXPECT_GE(m.centroids(i, 2), -1.0 - 1e-12);
    EXPECT_LE(m.centroids(i, 2), 0.0 + 1e-12);
    EXPECT_GT(m.normal(i).dot(m.centroid(i) - centre), 0.0) << "panel " << i << " normal points into the box";
  }
  // Displaced volume of the box 10 x 4 x 1 = 40 m^3, centre of buoyancy (0, 0, -0.5) (exact for
  // flat panels): checks orientation and the ZLWL shift together.
  const Hydrostatics h = compute_hydrostatics(m);
  EXPECT_NEAR(h.volume, 40.0, 1e-9);
  EXPECT_NEAR((h.centre_of_buoyancy - Eigen::Vector3d(0, 0, -0.5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(h.waterplane_area, 40.0, 1e-9);
  EXPECT_EQ(d.zlwl[0], 1.0);
  EXPECT_EQ(d.config.waterline_z, 0.0);
  // Deck 5.
  EXPECT_EQ(d.config.depth, 50.0);
  EXPECT_EQ(d.config.rho, 1025.0);
  EXPECT_EQ(d.config.g, 9.81);
  // PMAS: node 98000 at deck z = 1.2 -> CoG z = 0.2 m; MATE 41000 kg; GEOM inertia.
  const BodySpec& b = d.config.bodies[0];
  EXPECT_EQ(b.mass, 41000.0);
  ASSERT_TRUE(b.cog.has_value());
  EXPECT_NEAR((*b.cog - Eigen::Vector3d(0, 0, 0.2)).norm(), 0, 1e-12);
  ASSERT_TRUE(b.inertia.has_value());
  EXPECT_EQ((*b.inertia)(0, 0), 80360.0);
  EXPECT_EQ((*b.inertia)(1, 1), 340000.0);
  EXPECT_EQ((*b.inertia)(2, 2), 360000.0);
  // Deck 7: FIDP row 4 = roll damping, FISK row 1 = surge stiffness.
  EXPECT_EQ(b.extra_damping(3, 3), 1.0e5);
  EXPECT_EQ(b.extra_damping.sum(), 1.0e5);
  EXPECT_EQ(b.extra_stiffness(0, 0), 2.5e4);
  EXPECT_EQ(b.extra_stiffness.sum(), 2.5e4);
  // Warnings for the ignored deck 8.
  bool warned = false;
  for (const auto& w : d.config.warnings) warned = warned || w.find("DRC1") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(AqwaDeck, FrequenciesInRadPerSecondAndDirections) {
  const AqwaDeck d = read_aqwa_deck(fixture("box_barge.dat"));
  // FREQ 1..4 from 0.2 to 0.8 (first and last given: linear), PERD 5 = 5 s, HRTZ 6 = 0.25 Hz.
  const std::vector<double> expect = {0.2, 0.4, 0.6, 0.8, 2 * std::numbers::pi / 5, 2 * std::numbers::pi * 0.25};
  ASSERT_EQ(d.config.frequency_values.size(), expect.size());
  for (std::size_t i = 0; i < expect.size(); ++i) EXPECT_NEAR(d.config.frequency_values[i], expect[i], 1e-12) << i;
  EXPECT_EQ(d.config.frequency_unit, FrequencyUnit::RadPerSecond);
  EXPECT_EQ(d.config.headings_deg, (std::vector<double>{0.0, 90.0, 180.0}));
  EXPECT_EQ(d.config.speed, 0.0);
}

TEST(AqwaDeck, SymxHalfIsExpandedToTheFullBody) {
  const AqwaDeck half = read_aqwa_deck(fixture("box_barge_half.dat"));
  ASSERT_EQ(half.meshes.size(), 1u);
  EXPECT_EQ(half.meshes[0].panel_count(), 30);
  EXPECT_FALSE(half.meshes[0].symmetry.xz);
  EXPECT_NEAR(area(half.meshes[0], Zone::Diffracting), 68.0, 1e-12);
  EXPECT_EQ(half.config.symmetry, "xz");
  EXPECT_NEAR(compute_hydrostatics(half.meshes[0]).volume, 40.0, 1e-9);
}

TEST(AqwaDeck, MeshFilesForTheRunPipeline) {
  const AqwaDeck d = read_aqwa_deck(fixture("box_barge.dat"));
  const fs::path dir = seabem::test::test_temp_dir("seabem_aqwa_deck_test") / "meshes";
  const RunConfig cfg = aqwa_run_config_with_mesh_files(d, dir);
  ASSERT_EQ(cfg.bodies[0].meshes.size(), 1u);
  EXPECT_FALSE(cfg.bodies[0].meshes[0].split_at_waterline);
  const Mesh back = read_mesh(cfg.bodies[0].meshes[0].file);
  EXPECT_EQ(back.panel_count(), 25);
  EXPECT_NEAR(back.areas.sum(), 68.0, 1e-9);
  EXPECT_TRUE(looks_like_aqwa_deck(fixture("box_barge.dat")));
  EXPECT_FALSE(looks_like_aqwa_deck(cfg.bodies[0].meshes[0].file));
}

TEST(AqwaDeck, ErrorsNameLineColumnAndExpectation) {
  int line = 0;
  {  // undefined node in an element
    const auto e = error_of(
        box_with("( 1001)( 1002)( 1003)( 1004)", "     1QPPL DIFF   15(1)( 1001)( 1002)( 1003)( 9999)", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), 21);
    EXPECT_NE(e.message().find("node 9999 is not defined"), std::string::npos) << e.what();
  }
  {  // malformed coordinate
    const auto e = error_of(box_with("     1 1001", "     1 1001                -5.     -2.0.        0.", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), 31);
    EXPECT_NE(e.message().find("expected y"), std::string::npos) << e.what();
  }
  {  // QPPL with three nodes
    const auto e =
        error_of(box_with("( 1001)( 1002)( 1003)( 1004)", "     1QPPL DIFF   15(1)( 1001)( 1002)( 1003)", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(e.message().find("expected 5 brackets"), std::string::npos) << e.what();
  }
  {  // bad element option
    const auto e = error_of(
        box_with("( 1001)( 1002)( 1003)( 1004)", "     1QPPL DIFX   15(1)( 1001)( 1002)( 1003)( 1004)", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), 12);
    EXPECT_NE(e.message().find("found 'DIFX'"), std::string::npos) << e.what();
  }
  {  // restart from a later stage
    const auto e = error_of(box_with("RESTART", "RESTART  3  5", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(e.message().find("stage 1"), std::string::npos) << e.what();
  }
  {  // no water depth
    const auto e = error_of(box_with("DPTH", "<delete>"));
    EXPECT_NE(e.message().find("DPTH"), std::string::npos) << e.what();
  }
  {  // FREQ with a wrong number of values
    const auto e = error_of(box_with("1FREQ", "     1FREQ    1    3       0.2", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), 21);
    EXPECT_NE(e.message().find("expected 3 value(s)"), std::string::npos) << e.what();
  }
  {  // tab character
    const auto e = error_of(box_with("      DENS", "      DENS\t1025.", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), 11);
    EXPECT_NE(e.message().find("tab"), std::string::npos) << e.what();
  }
  {  // PMAS material not defined
    const auto e = error_of(box_with("98000     41000", " END 1         97000     41000"));
    EXPECT_NE(e.message().find("material 98000"), std::string::npos) << e.what();
  }
  {  // a duplicated frequency index
    const auto e = error_of(box_with("1PERD", "     1PERD    4    4        5.", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(e.message().find("index 4"), std::string::npos) << e.what();
  }
  {  // not an AQWA deck (a native seabem deck)
    const auto e = error_of("# seabem deck\nMESH hull.gdf\nFREQ 0.5\n");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 1);
    EXPECT_NE(e.message().find("JOB card"), std::string::npos) << e.what();
  }
  {  // FIDP row out of range
    const auto e = error_of(box_with("      FIDP         4", "      FIDP         7        0.", &line));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), 11);
    EXPECT_NE(e.message().find("row 1..6"), std::string::npos) << e.what();
  }
  {  // missing file
    try {
      read_aqwa_deck("/nonexistent/deck.dat");
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("cannot open"), std::string::npos);
    }
  }
}

// Hand-computed: Q = 1 + i (arg 45 deg, lag, relative to the origin), k = 0.1 rad/m, head seas
// beta = 180 deg, CoG at x = 10 m: d = x cos(beta) = -10 m, k d = -1 rad = -57.29578 deg, so the
// wave crest reaches the CoG 1 rad before the origin and the AQWA phase is 45 + 57.29578 =
// 102.29578 deg. Beam seas beta = 90, CoG y = 5, k = 0.2: k d = 1 rad; Q = i (90 deg) ->
// 90 - 57.29578 = 32.70422 deg.
TEST(AqwaDeck, PhaseConversionHandComputed) {
  const double deg = 180.0 / std::numbers::pi;
  EXPECT_NEAR(aqwa_phase_deg({1, 1}, 0.1, 180.0, Vec3(10, 0, -2)), 45.0 + deg, 1e-9);
  EXPECT_NEAR(aqwa_phase_deg({0, 1}, 0.2, 90.0, Vec3(0, 5, 0)), 90.0 - deg, 1e-9);
  // Wrapped into (-180, 180]: Q = -1 - 0.001i (arg ~ -179.94 deg) shifted by -57.3 deg.
  const double wrapped = aqwa_phase_deg({-1, -0.001}, 0.2, 90.0, Vec3(0, 5, 0));
  EXPECT_GT(wrapped, -180.0);
  EXPECT_LE(wrapped, 180.0);
  EXPECT_NEAR(wrapped, std::arg(std::complex<double>(-1, -0.001)) * deg - deg + 360.0, 1e-9);
  // Round trip.
  const std::complex<double> q(0.3, -1.7);
  const Vec3 cog(4, -3, 0.5);
  const double ph = aqwa_phase_deg(q, 0.37, 135.0, cog);
  const auto back = seabem_from_aqwa(std::abs(q), ph, 0.37, 135.0, cog);
  EXPECT_NEAR(std::abs(back - q), 0.0, 1e-12);
}

// docs/aqwa_decks.md lists exactly the cards of the reader's table, deck by deck, with the same
// fields and meaning (backticks aside).
TEST(AqwaCards, DocsListExactlyTheCardTable) {
  const std::string doc = seabem::test::read_text(seabem::test::source_dir() / "docs" / "aqwa_decks.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& m : aqwa_table_mismatches(doc, aqwa_cards())) ADD_FAILURE() << "docs/aqwa_decks.md: " << m;
}

TEST(AqwaCards, DocsComparisonFindsMissingExtraAndChangedRows) {
  const std::string doc = seabem::test::read_text(seabem::test::source_dir() / "docs" / "aqwa_decks.md");
  const auto at = doc.find("| 5 GLOB | `DENS` |");
  ASSERT_NE(at, std::string::npos);
  const std::string without = doc.substr(0, at) + doc.substr(doc.find('\n', at) + 1);
  const auto missing = aqwa_table_mismatches(without, aqwa_cards());
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("no row for card 5 GLOB DENS"), std::string::npos) << missing[0];
  const auto extra = aqwa_table_mismatches(doc + "| 2 ELMn | `FPNT` | f | m |\n", aqwa_cards());
  ASSERT_EQ(extra.size(), 1u);
  EXPECT_NE(extra[0].find("2 ELMn FPNT"), std::string::npos) << extra[0];
  std::string changed = doc;
  changed.insert(at + std::string("| 5 GLOB | `DENS` | ").size(), "first ");
  const auto differs = aqwa_table_mismatches(changed, aqwa_cards());
  ASSERT_EQ(differs.size(), 1u);
  EXPECT_NE(differs[0].find("card 5 GLOB DENS differs"), std::string::npos) << differs[0];
}

// Each example stands where the reader looks for its keyword: deck 0 from column 1, later decks
// in columns 7-10; the data cards without a keyword ((node), (material)) have none there.
TEST(AqwaCards, ExamplesHaveTheKeywordInItsColumns) {
  const auto cards = aqwa_cards();
  EXPECT_GE(cards.size(), 28u);
  for (const auto& c : cards) {
    const std::string kw(c.card.keyword), ex(c.card.example);
    EXPECT_FALSE(c.card.values.empty()) << kw;
    EXPECT_FALSE(c.card.meaning.empty()) << kw;
    if (c.deck == "0") {
      EXPECT_EQ(ex.substr(0, kw.size()), kw) << ex;
    } else if (kw.front() != '(') {
      ASSERT_GE(ex.size(), 10u) << kw;
      std::string field = ex.substr(6, 4);
      field.erase(field.find_last_not_of(' ') + 1);
      EXPECT_EQ(field, kw) << "'" << ex << "'";
    }
    EXPECT_LE(ex.size(), 80u) << kw;
  }
}

// Cards in a deck the table does not list: GLOB rejects them naming the cards it reads; an
// element type the reader does not model is skipped with a warning.
TEST(AqwaCards, UnknownCardsFollowTheirDeck) {
  int line = 0;
  const auto e = error_of(box_with("      DENS", "      RHOW     1025.", &line));
  EXPECT_EQ(e.line(), line);
  EXPECT_EQ(e.column(), 7);
  EXPECT_NE(e.message().find("expected DPTH, DENS or ACCG in columns 7-10 but found 'RHOW'"), std::string::npos)
      << e.what();
  const auto p = write_deck("tube.dat", box_with("      SEAG", "      FPNT          (1)(1)(2)"));
  const AqwaDeck d = read_aqwa_deck(p);
  bool warned = false;
  for (const auto& w : d.config.warnings) warned = warned || w.find("element type 'FPNT'") != std::string::npos;
  EXPECT_TRUE(warned);
}

namespace {

/// The box deck with several lines replaced: line number (1-based) -> new text.
std::string box_with_lines(const std::map<int, std::string>& lines) {
  std::istringstream in(read_text(fixture("box_barge.dat")));
  std::string out, s;
  int n = 0;
  while (std::getline(in, s)) {
    const auto it = lines.find(++n);
    out += (it == lines.end() ? s : it->second) + "\n";
  }
  return out;
}

/// The InputError of preparing the bodies of an AQWA deck for the run (its meshes written as .gdf
/// and read back by the run's mesh pipeline), or of reading the deck.
InputError run_error_of(const std::string& text, fs::path* deck = nullptr) {
  const auto p = write_deck("bad_run.dat", text);
  if (deck) *deck = p;
  try {
    const AqwaDeck d = read_aqwa_deck(p);
    prepare_bodies(aqwa_run_config_with_mesh_files(d, p.parent_path() / "bad_run_meshes"));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", "none");
}

}  // namespace

// Malformed AQWA decks (written here from the box fixture): every error names the deck itself, the
// line of the card at fault and its column, never an intermediate .gdf nor line 0; the CLI turns
// them into exit code 2 (tests/cli_errors.sh).
TEST(AqwaDeck, ElementErrorsFoundByTheRunNameTheDeckLine) {
  fs::path deck;
  {  // a hole: the bottom element of line 57 removed; its four neighbours have an unshared edge
    const auto e = run_error_of(box_with_lines({{57, "* element removed"}}), &deck);
    EXPECT_EQ(fs::path(e.file()), deck) << e.what();
    EXPECT_EQ(e.line(), 55) << e.what();
    EXPECT_EQ(e.column(), 21);
    EXPECT_NE(e.message().find("no other element shares (a hole): lines 55, 56, 59 and 65"), std::string::npos)
        << e.what();
    EXPECT_EQ(e.message().find(".gdf"), std::string::npos) << e.what();
    EXPECT_EQ(e.message().find("MESH card"), std::string::npos) << e.what();
  }
  {  // one element's nodes clockwise: it and its neighbours share edges run the same way
    const auto e = run_error_of(box_with_lines({{58, "     1QPPL DIFF   15(1)( 1011)( 1010)( 1007)( 1008)"}}), &deck);
    EXPECT_EQ(fs::path(e.file()), deck) << e.what();
    EXPECT_GT(e.line(), 0);
    const auto at = e.message().find("runs the same way");
    ASSERT_NE(at, std::string::npos) << e.what();
    EXPECT_NE(e.message().find("58", at), std::string::npos) << e.what();
    EXPECT_EQ(e.message().find(".gdf"), std::string::npos) << e.what();
  }
  {  // a diffracting element of zero area (three nodes on the line x = -5 m): found by the reader
    const auto e = error_of(box_with_lines({{54, "     1TPPL DIFF   15(1)( 1001)( 1002)( 1005)"}}));
    EXPECT_EQ(e.line(), 54);
    EXPECT_EQ(e.column(), 21);
    EXPECT_NE(e.message().find("nonzero area"), std::string::npos) << e.what();
  }
}

// Integers too large for the reader (AQWA's own limit is far below): an error naming the field, not
// the C++ library's "stoi".
TEST(AqwaDeck, IntegerOverflowNamesLineColumnAndTheRange) {
  {
    const auto e = error_of(box_with_lines({{54, "     1QPPL DIFF   15(1)( 99999999999)( 1002)( 1003)( 1004)"}}));
    EXPECT_EQ(e.line(), 54);
    EXPECT_EQ(e.column(), 25);
    EXPECT_NE(e.message().find("expected an integer from -2147483648 to 2147483647 inside the brackets"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.message().find("'99999999999'"), std::string::npos) << e.what();
  }
  {
    const auto e = error_of(box_with_lines({{11, "      STRC9999999999"}}));
    EXPECT_EQ(e.line(), 11);
    EXPECT_EQ(e.column(), 11);
    EXPECT_NE(e.message().find("the structure number (an integer from"), std::string::npos) << e.what();
  }
  {
    const auto e = error_of(box_with_lines({{7, "RESTART  1  99999999999"}}));
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.column(), 8);
    EXPECT_NE(e.message().find("99999999999"), std::string::npos) << e.what();
  }
  {
    const auto e = error_of(box_with_lines({{104, "      FIDP9999999999        0."}}));
    EXPECT_EQ(e.line(), 104);
    EXPECT_EQ(e.column(), 11);
    EXPECT_NE(e.message().find("the matrix row (1..6) (an integer from"), std::string::npos) << e.what();
  }
}

// FIXD (ELM deck) holds the structure fixed; SSTF adds a structural stiffness to FISK's; SSTR and
// HYDI are read as cards the reader knows but does not apply: a warning naming the card, its line,
// what it would change and docs/aqwa_decks.md.
TEST(AqwaDeck, FixdSstfAndIgnoredCards) {
  const AqwaDeck d = read_aqwa_deck(write_deck(
      "fixd.dat",
      box_with_lines({{52, "     1FIXD\n     1HYDI         1"},  // one line more from here
                      {105, "      SSTR"},
                      {106, "      SSTF    1    3        0.        0.    25000.        0.        0.        0."}})));
  ASSERT_EQ(d.config.bodies.size(), 1u);
  EXPECT_TRUE(d.config.bodies[0].fixed);
  EXPECT_EQ(d.config.bodies[0].extra_stiffness(2, 2), 25000.0);
  EXPECT_EQ(d.config.bodies[0].extra_stiffness(0, 0), 25000.0);  // FISK's, unchanged
  int sstr = 0, hydi = 0;
  for (const auto& w : d.config.warnings) {
    if (w.find("card 'SSTR' (first at line 106) ignored with a warning") != std::string::npos &&
        w.find("docs/aqwa_decks.md") != std::string::npos)
      ++sstr;
    if (w.find("card 'HYDI' (first at line 53) ignored") != std::string::npos) ++hydi;
  }
  EXPECT_EQ(sstr, 1);
  EXPECT_EQ(hydi, 1);
  EXPECT_FALSE(read_aqwa_deck(fixture("box_barge.dat")).config.bodies[0].fixed);
}

// Products of inertia (docs/aqwa_decks.md, "Mass"): the GEOM PMAS fields Ixx Ixy Ixz Iyy Iyz Izz are
// the entries of the inertia tensor about the CoG, products Ixy = -sum m x y. Known answer: a
// dumbbell of two 500 kg point masses at the CoG +- r, r = (1, 2, 0.5) m, by hand
// I = 2 m (|r|^2 1 - r r^T): Ixx 4250, Iyy 1250, Izz 5000, Ixy -2000, Ixz -500, Iyz -1000 kg m^2,
// written as the deck's MATE and GEOM cards. The run's 6 x 6 mass matrix about the CoG equals the
// one built by hand (1e-9), and physically the dumbbell does not resist rotation about its own
// axis: I r = 0 (to 1e-12 of |I| |r|), which the opposite sign of the products would break (|I' r|
// is then of the order of |I| |r|, checked below so that the test can tell the two apart).
TEST(AqwaDeck, ProductsOfInertiaAreTensorEntries) {
  const double m = 500.0;
  const Eigen::Vector3d r(1.0, 2.0, 0.5);
  const Eigen::Matrix3d I = 2 * m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  ASSERT_NEAR(I(0, 0), 4250.0, 1e-9);
  ASSERT_NEAR(I(0, 1), -2000.0, 1e-9);
  ASSERT_NEAR(I(1, 2), -1000.0, 1e-9);
  const auto f10 = [](double v) { return fmt::format("{:>10}", fmt::format("{:g}", v)); };
  const std::string geom =
      " END 1PMAS     98000" + f10(I(0, 0)) + f10(I(0, 1)) + f10(I(0, 2)) + f10(I(1, 1)) + f10(I(1, 2)) + f10(I(2, 2));
  const auto p = write_deck("dumbbell.dat", box_with_lines({{86, " END 1         98000" + f10(2 * m)}, {89, geom}}));
  const AqwaDeck d = read_aqwa_deck(p);
  const PreparedBodies bodies = prepare_bodies(aqwa_run_config_with_mesh_files(d, p.parent_path() / "dumbbell"));
  const Eigen::Matrix<double, 6, 6> M = bodies.bodies[0].mass_matrix;
  Eigen::Matrix<double, 6, 6> expected = Eigen::Matrix<double, 6, 6>::Zero();
  expected.topLeftCorner<3, 3>() = 2 * m * Eigen::Matrix3d::Identity();  // about the CoG: no coupling
  expected.bottomRightCorner<3, 3>() = I;
  EXPECT_LT((M - expected).norm(), 1e-9 * expected.norm()) << M;
  const Eigen::Matrix3d J = M.bottomRightCorner<3, 3>();
  EXPECT_LT((J * r).norm(), 1e-12 * J.norm() * r.norm()) << (J * r).transpose();
  Eigen::Matrix3d flipped = J;  // the other sign convention of the products
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (i != j) flipped(i, j) = -J(i, j);
  EXPECT_GT((flipped * r).norm(), 0.25 * J.norm() * r.norm()) << "the check cannot tell the two signs apart";
}
