// SPDX-License-Identifier: GPL-3.0-or-later
#include "aqwa_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>

#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/io.hpp"

namespace seabem::app {
namespace {

std::string upper(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

constexpr const char* kIntegerText = "an integer from -2147483648 to 2147483647";

/// A whole decimal integer (optional sign) that fits an int; nullopt for anything else.
std::optional<int> parse_int(const std::string& s) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;  // from_chars takes '-' only
  int v = 0;
  const auto [end, ec] = std::from_chars(first, last, v);
  if (first == last || ec != std::errc() || end != last) return std::nullopt;
  return v;
}

/// One physical line of the deck, padded to at least 80 columns.
struct Card {
  std::string text;  ///< padded
  int line = 0;
  /// Columns c1..c2 (1-based, inclusive), trimmed.
  std::string field(int c1, int c2) const {
    return trim(text.substr(static_cast<std::size_t>(c1 - 1), static_cast<std::size_t>(c2 - c1 + 1)));
  }
  std::string keyword() const { return upper(field(7, 10)); }
};

/// Located errors and the readers of fixed-column fields.
class Fields {
 public:
  explicit Fields(std::filesystem::path path) : path_(std::move(path)) {}
  const std::filesystem::path& path() const { return path_; }

  [[noreturn]] void fail(const Card& c, int column, const std::string& msg) const {
    throw InputError(path_.string(), c.line, column, msg);
  }
  [[noreturn]] void fail(int line, int column, const std::string& msg) const {
    throw InputError(path_.string(), line, column, msg);
  }
  [[noreturn]] void fail(const std::string& msg) const { throw InputError(path_.string(), msg); }

  double number(const Card& c, int c1, int c2, const std::string& what) const {
    std::string s = c.field(c1, c2);
    if (s.empty())
      fail(c, c1,
           "expected " + what + " in columns " + std::to_string(c1) + "-" + std::to_string(c2) +
               " but found a blank field");
    std::string t = s;
    for (auto& ch : t)
      if (ch == 'D' || ch == 'd') ch = 'E';  // Fortran double-precision exponent
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
      fail(c, c1,
           "expected " + what + " (a number) in columns " + std::to_string(c1) + "-" + std::to_string(c2) +
               " but found '" + s + "'");
    return v;
  }
  std::optional<double> optional_number(const Card& c, int c1, int c2, const std::string& what) const {
    if (c.field(c1, c2).empty()) return std::nullopt;
    return number(c, c1, c2, what);
  }
  /// The six real fields of 10 columns from column 21 (blank = 0).
  std::array<double, 6> six_reals(const Card& c, const std::array<std::string, 6>& names) const {
    std::array<double, 6> v{};
    for (int k = 0; k < 6; ++k)
      v[static_cast<std::size_t>(k)] =
          optional_number(c, 21 + 10 * k, 30 + 10 * k, names[static_cast<std::size_t>(k)]).value_or(0.0);
    return v;
  }
  int integer(const Card& c, int c1, int c2, const std::string& what) const {
    const std::string s = c.field(c1, c2);
    const std::optional<int> v = parse_int(s);
    if (!v)
      fail(c, c1,
           "expected " + what + " (" + kIntegerText + ") in columns " + std::to_string(c1) + "-" + std::to_string(c2) +
               " but found '" + s + "'");
    return *v;
  }
  /// The parenthesised integers "(a)(b)(c)..." starting at column c1; stops at the first
  /// character that does not open a bracket (trailing comments, e.g. Workbench's element ids).
  std::vector<int> brackets(const Card& c, int c1, const std::string& what) const {
    std::vector<int> out;
    std::size_t i = static_cast<std::size_t>(c1 - 1);
    const std::string& s = c.text;
    while (true) {
      while (i < s.size() && s[i] == ' ') ++i;
      if (i >= s.size() || s[i] != '(') break;
      const std::size_t close = s.find(')', i);
      if (close == std::string::npos) fail(c, static_cast<int>(i) + 1, "expected ')' closing the bracket of " + what);
      const std::string inner = trim(s.substr(i + 1, close - i - 1));
      const std::optional<int> v = parse_int(inner);
      if (!v)
        fail(
            c, static_cast<int>(i) + 2,
            std::string("expected ") + kIntegerText + " inside the brackets of " + what + " but found '" + inner + "'");
      out.push_back(*v);
      i = close + 1;
    }
    return out;
  }
  /// The real value "( v )" starting at column c1 (free format inside one bracket).
  double bracket_real(const Card& c, int c1, const std::string& what) const {
    const std::string& s = c.text;
    const std::size_t open = s.find('(', static_cast<std::size_t>(c1 - 1));
    const std::size_t close = open == std::string::npos ? open : s.find(')', open);
    if (open == std::string::npos || close == std::string::npos)
      fail(c, c1, "expected " + what + " as '(value)' from column " + std::to_string(c1));
    Card inner = c;
    inner.text = s.substr(open + 1, close - open - 1) + std::string(80, ' ');
    const int len = static_cast<int>(close - open - 1);
    if (len <= 0) fail(c, static_cast<int>(open) + 1, "expected " + what + " inside the brackets");
    std::optional<double> v;
    try {
      v = number(inner, 1, len, what);
    } catch (const InputError&) {
    }
    if (!v)
      fail(c, static_cast<int>(open) + 2,
           "expected " + what + " (a number) inside the brackets but found '" +
               trim(inner.text.substr(0, static_cast<std::size_t>(len))) + "'");
    return *v;
  }

 private:
  std::filesystem::path path_;
};

/// "ELM3" -> 3, else 0 (same for FDRn, WFSn, DRCn...).
int numbered(const std::string& kw, std::string_view prefix) {
  if (kw.size() != 4 || kw.compare(0, 3, prefix) != 0 || !std::isdigit(static_cast<unsigned char>(kw[3]))) return 0;
  return kw[3] - '0';
}

struct RawElement {
  std::vector<int> nodes;
  bool diff = false;
  int line = 0;
  int column = 21;
};

struct Structure {
  std::vector<RawElement> elements;
  double zlwl = 0;
  bool symx = false, symy = false;
  bool lid = false;
  int header_line = 0;                     ///< the ELMn header
  int fixed_line = 0;                      ///< the FIXD card (0: none, the structure is free)
  std::optional<std::array<int, 3>> pmas;  ///< cog node, material, geometry
  int pmas_line = 0;
  bool seen = false;
  // deck 6 / 7
  std::map<int, double> omega;  ///< index -> rad/s
  std::map<int, int> omega_line;
  std::map<int, double> direction;  ///< index -> deg
  std::optional<double> speed;
  Eigen::Matrix<double, 6, 6> fidp = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> sstf = Eigen::Matrix<double, 6, 6>::Zero();  ///< SSTF, added to FISK's
  Eigen::Matrix<double, 6, 6> fisk = Eigen::Matrix<double, 6, 6>::Zero();
  int fidp_rows = 0, fisk_rows = 0;
};

/// The decks the reader knows. None: between decks; Other: a deck that is skipped.
enum class DeckKind { None, Job, Coor, Elm, Mate, Geom, Glob, Fdr, Wfs, Other };

/// The deck being read and what it has given so far.
struct Reader : Fields {
  using Fields::Fields;
  std::vector<Card> cards;
  AqwaDeck out;
  bool have_job = false;
  std::map<std::pair<int, int>, Vec3> nodes;  ///< (STRC or 0, node) -> coordinates (deck frame)
  std::map<int, int> node_line;
  std::map<int, double> materials;
  std::map<int, Eigen::Matrix3d> geometries;
  std::map<int, Structure> structures;
  std::optional<double> depth, dens, accg;
  bool nod5 = false;
  int strc = 0;
  DeckKind deck = DeckKind::None;                      ///< the deck open now
  int deck_index = 0;                                  ///< n of ELMn / FDRn / WFSn
  std::set<std::pair<DeckKind, std::string>> ignored;  ///< cards read_ignored has warned about

  void warn(const std::string& w) {
    auto& warnings = out.config.warnings;
    if (std::find(warnings.begin(), warnings.end(), w) == warnings.end()) warnings.push_back(w);
  }
  Structure& structure() { return structures[deck_index]; }
  /// A node of structure `id` (or of no structure), nullptr if deck 1 does not define it.
  const Vec3* node(int id, int number) const {
    auto n = nodes.find({id, number});
    if (n == nodes.end()) n = nodes.find({0, number});
    return n == nodes.end() ? nullptr : &n->second;
  }
};

// ---- deck 0 ----------------------------------------------------------------------------------

void read_job(const Card& c, Reader& r) {
  r.have_job = true;
  r.out.job_type = upper(c.field(11, 14));
  if (r.out.job_type.empty()) r.out.job_type = upper(trim(c.text.substr(8, 6)));
  if (r.out.job_type != "LINE")
    r.warn("JOB type '" + r.out.job_type + "': only the AQWA-LINE (radiation-diffraction) parts of the deck are read");
}

void read_title(const Card& c, Reader& r) {
  r.out.config.title = c.field(21, 80);
  if (r.out.config.title.empty()) r.out.config.title = trim(c.text.substr(5, 75));
}

void read_options(const Card& c, Reader& r) {
  const std::string rest = c.text.substr(7);
  std::size_t i = 0;
  while (i < rest.size()) {
    while (i < rest.size() && rest[i] == ' ') ++i;
    std::size_t j = i;
    while (j < rest.size() && rest[j] != ' ') ++j;
    if (j > i) r.out.options.push_back(upper(rest.substr(i, j - i)));
    i = j;
  }
}

void read_restart(const Card& c, Reader& r) {
  const std::string rest = trim(c.text.substr(7));
  std::istringstream words(rest);
  std::string wa, wb;
  words >> wa >> wb;
  const std::optional<int> pa = parse_int(wa), pb = parse_int(wb);
  if (!pa || !pb)
    r.fail(c, 8,
           std::string("expected 'RESTART first-stage last-stage' (two integers, each ") + kIntegerText +
               ") but found '" + rest + "'");
  const int a = *pa, b = *pb;
  r.out.restart_first = a;
  r.out.restart_last = b;
  if (a != 1)
    r.fail(c, 8,
           "expected a restart from stage 1 (a complete deck) but found stage " + std::to_string(a) +
               ": a later stage needs AQWA's own restart (.RES) file, which seabem cannot read");
  if (b < 2)
    r.fail(
        c, 8,
        "expected the last stage >= 2 (stage 2 is the radiation-diffraction analysis) but found " + std::to_string(b));
}

void read_nothing(const Card&, Reader&) {}

// ---- deck 1 COOR -----------------------------------------------------------------------------

void read_nod5(const Card&, Reader& r) { r.nod5 = true; }
void read_strc(const Card& c, Reader& r) { r.strc = r.integer(c, 11, 20, "the structure number"); }

void read_node(const Card& c, Reader& r) {
  const int node = r.integer(c, 7, r.nod5 ? 11 : 10, "the node number (columns 7-10, 7-11 after NOD5)");
  const Vec3 x(r.number(c, 21, 30, "x"), r.number(c, 31, 40, "y"), r.number(c, 41, 50, "z"));
  if (r.nodes.count({r.strc, node}))
    r.fail(c, 7,
           "expected a new node number but node " + std::to_string(node) + " was already defined at line " +
               std::to_string(r.node_line[node]));
  r.nodes[{r.strc, node}] = x;
  r.node_line[node] = c.line;
}

// ---- deck 2 ELMn -----------------------------------------------------------------------------

/// QPPL (4 nodes) and TPPL (3 nodes) panels.
void read_panel(const Card& c, Reader& r) {
  const std::string kw = c.keyword();
  const std::string opt = upper(c.field(11, 15));
  if (!opt.empty() && opt != "DIFF")
    r.fail(c, 12, "expected DIFF or a blank option in columns 12-15 but found '" + opt + "'");
  const auto b = r.brackets(c, 21, kw + " element topology");
  const std::size_t want = kw == "QPPL" ? 5 : 4;
  if (b.size() != want)
    r.fail(c, 21,
           fmt::format("expected {} brackets for {} (count)(node)x{} but found {}", want, kw, want - 1, b.size()));
  if (b[0] != 1)
    r.fail(c, 21,
           "expected an element count (1) in the first bracket but found " + std::to_string(b[0]) +
               ": element generation is not supported");
  r.structure().elements.push_back({std::vector<int>(b.begin() + 1, b.end()), opt == "DIFF", c.line, 21});
}

void read_zlwl(const Card& c, Reader& r) { r.structure().zlwl = r.bracket_real(c, 11, "the waterline z (m)"); }
void read_symx(const Card&, Reader& r) { r.structure().symx = true; }
void read_symy(const Card&, Reader& r) { r.structure().symy = true; }

void read_ilid(const Card& c, Reader& r) {
  const std::string opt = upper(c.field(11, 15));
  if (!opt.empty() && opt != "AUTO") r.warn("ILID option '" + opt + "' read as ILID AUTO (seabem generates the lid)");
  r.structure().lid = true;
}

void read_fixd(const Card& c, Reader& r) {
  Structure& s = r.structure();
  if (s.fixed_line == 0) s.fixed_line = c.line;
}

/// A card the reader knows but does not apply: a warning naming the card, its line, what it would
/// change (the card table's meaning) and the page that lists every such card.
void read_ignored(const Card& c, Reader& r);

void read_element_pmas(const Card& c, Reader& r) {
  Structure& s = r.structure();
  const auto b = r.brackets(c, 21, "PMAS (count)(node)(material)(geometry)");
  if (b.size() != 4)
    r.fail(c, 21,
           fmt::format("expected 4 brackets for PMAS (count)(CoG node)(material)(geometry) but found {}", b.size()));
  if (s.pmas)
    r.fail(c, 7,
           "expected one PMAS element per structure but found a second one (first at line " +
               std::to_string(s.pmas_line) + ")");
  s.pmas = std::array<int, 3>{b[1], b[2], b[3]};
  s.pmas_line = c.line;
}

// ---- decks 3, 4, 5 ---------------------------------------------------------------------------

void read_material(const Card& c, Reader& r) {
  const int m = r.integer(c, 16, 20, "the material number");
  r.materials[m] = r.number(c, 21, 30, "the mass (kg)");
  if (!(r.materials[m] > 0)) r.fail(c, 21, "expected a positive mass");
}

void read_geometry_pmas(const Card& c, Reader& r) {
  const int g = r.integer(c, 16, 20, "the geometry number");
  const auto v = r.six_reals(c, {"Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"});
  Eigen::Matrix3d I;
  I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  r.geometries[g] = I;
}

void read_global(const Card& c, Reader& r) {
  const std::string kw = c.keyword();
  if (kw == "DPTH") r.depth = r.number(c, 11, 20, "the water depth (m)");
  if (kw == "DENS") r.dens = r.number(c, 11, 20, "the water density (kg/m^3)");
  if (kw == "ACCG") r.accg = r.number(c, 11, 20, "the acceleration of gravity (m/s^2)");
}

// ---- deck 6 FDRn -----------------------------------------------------------------------------

/// Values for the indices first..last of a deck 6 card, with the column each was read from.
struct IndexedValues {
  int first = 0;
  std::vector<double> values;
  std::vector<int> columns;
};

IndexedValues read_indexed_values(const Card& c, Reader& r) {
  IndexedValues iv;
  iv.first = r.integer(c, 11, 15, "the first index");
  const int last = c.field(16, 20).empty() ? iv.first : r.integer(c, 16, 20, "the last index");
  if (iv.first < 1 || last < iv.first)
    r.fail(c, 11, fmt::format("expected 1 <= first <= last index but found {} and {}", iv.first, last));
  for (int k = 0; k < 6; ++k)
    if (auto x = r.optional_number(c, 21 + 10 * k, 30 + 10 * k, "a value")) {
      iv.values.push_back(*x);
      iv.columns.push_back(21 + 10 * k);
    }
  const int count = last - iv.first + 1;
  const std::vector<double> v = iv.values;
  if (v.size() == 2 && count > 2) {  // first and last value of a longer range: linear
    iv.values.clear();
    for (int k = 0; k < count; ++k) iv.values.push_back(v[0] + (v[1] - v[0]) * k / (count - 1));
  } else if (static_cast<int>(v.size()) != count) {
    r.fail(
        c, 21,
        fmt::format("expected {} value(s) for indices {}..{} (or the first and last value of the range) but found {}",
                    count, iv.first, last, v.size()));
  }
  return iv;
}

/// FREQ (rad/s), PERD (s), HRTZ (Hz) for indices i..j.
void read_frequencies(const Card& c, Reader& r) {
  const std::string kw = c.keyword();
  Structure& s = r.structure();
  const IndexedValues iv = read_indexed_values(c, r);
  for (std::size_t k = 0; k < iv.values.size(); ++k) {
    const double x = iv.values[k];
    const int idx = iv.first + static_cast<int>(k);
    if (!(x > 0))
      r.fail(c, k < iv.columns.size() ? iv.columns[k] : 21,
             "expected a positive " + std::string(kw == "PERD" ? "period" : "frequency") +
                 fmt::format(" but found {}", x));
    if (s.omega.count(idx))
      r.fail(c, 11,
             fmt::format("expected a new frequency index but index {} was given at line {}", idx, s.omega_line[idx]));
    s.omega[idx] = kw == "FREQ" ? x : kw == "HRTZ" ? omega_from_hertz(x) : omega_from_period(x);
    s.omega_line[idx] = c.line;
  }
}

void read_directions(const Card& c, Reader& r) {
  const IndexedValues iv = read_indexed_values(c, r);
  for (std::size_t k = 0; k < iv.values.size(); ++k)
    r.structure().direction[iv.first + static_cast<int>(k)] = iv.values[k];
}

void read_speed(const Card& c, Reader& r) {
  const IndexedValues iv = read_indexed_values(c, r);
  if (iv.first != 1 || iv.values.size() != 1)
    r.fail(c, 11, "expected a single forward speed (index 1): several speeds are not supported");
  r.structure().speed = iv.values[0];
}

// ---- deck 7 WFSn -----------------------------------------------------------------------------

/// FIDP / FISK: one card per matrix row, the row in columns 11-20 (as Workbench writes it) or,
/// when blank, the next row in order.
void read_matrix_row(const Card& c, Reader& r) {
  const std::string kw = c.keyword();
  Structure& s = r.structure();
  int& rows = kw == "FIDP" ? s.fidp_rows : s.fisk_rows;
  auto& M = kw == "FIDP" ? s.fidp : s.fisk;
  int row = rows;
  if (!c.field(11, 20).empty()) {
    row = r.integer(c, 11, 20, "the matrix row (1..6)") - 1;
    if (row < 0 || row > 5) r.fail(c, 11, fmt::format("expected a matrix row 1..6 but found {}", row + 1));
  }
  if (row >= 6) r.fail(c, 7, "expected at most six " + kw + " cards (one per matrix row) but found a seventh");
  const std::string v = kw + " value";
  const auto values = r.six_reals(c, {v, v, v, v, v, v});
  for (int k = 0; k < 6; ++k) M(row, k) = values[static_cast<std::size_t>(k)];
  rows = row + 1;
}

/// SSTF: one card per row of an additional (structural) stiffness matrix, the structure number in
/// columns 11-15, the row in 16-20, six values from column 21; added to FISK's C_ext.
void read_structural_stiffness(const Card& c, Reader& r) {
  const int row = r.integer(c, 16, 20, "the matrix row (1..6)") - 1;
  if (row < 0 || row > 5) r.fail(c, 16, fmt::format("expected a matrix row 1..6 but found {}", row + 1));
  const auto values =
      r.six_reals(c, {"SSTF value", "SSTF value", "SSTF value", "SSTF value", "SSTF value", "SSTF value"});
  Structure& s = r.structure();
  for (int k = 0; k < 6; ++k) s.sstf(row, k) = values[static_cast<std::size_t>(k)];
}

// ---- the card table: deck, keyword, reader, help (docs/aqwa_decks.md lists the same) ---------

using CardReader = void (*)(const Card&, Reader&);

struct AqwaCardRow {
  DeckKind deck;
  CardHelp help;  ///< keyword "(...)": the deck's data card, whatever columns 7-10 hold
  CardReader read;
};

using D = DeckKind;

/// The card table: one row per card, deck by deck, in the order docs/aqwa_decks.md lists them.
constexpr AqwaCardRow kCardTable[] = {
    {D::Job,
     {"JOB", 0, 0, "job name in columns 5-8 (not read: the job is named after the file), program in columns 11-14",
      "starts the deck; a program other than LINE: warning, only the AQWA-LINE (radiation-diffraction) parts are "
      "read",
      "JOB AQWA  LINE"},
     read_job},
    {D::Job,
     {"TITLE", 0, 0, "text from column 21", "the title", "TITLE               Box barge 10 x 4 x 1 m"},
     read_title},
    {D::Job,
     {"OPTIONS", 0, 0, "words after the keyword", "kept (upper case) in AqwaDeck::options", "OPTIONS GOON REST END"},
     read_options},
    {D::Job,
     {"RESTART", 0, 0, "first and last stage, two integers after the keyword",
      "must start at stage 1 (a later start needs AQWA's own .RES restart file: error) and end at stage 2 or later",
      "RESTART  1  5"},
     read_restart},
    {D::Job,
     {"NUM_CORES", 0, 0, "anything", "a run-time setting of AQWA itself: ignored", "NUM_CORES         1"},
     read_nothing},
    {D::Job,
     {"NUMCORES", 0, 0, "anything", "a run-time setting of AQWA itself: ignored", "NUMCORES          1"},
     read_nothing},
    {D::Job, {"LIMIT", 0, 0, "anything", "a run-time setting of AQWA itself: ignored", "LIMIT"}, read_nothing},
    {D::Coor,
     {"NOD5", 0, 0, "keyword in columns 7-10", "node numbers of the following node cards are in columns 7-11",
      "      NOD5"},
     read_nod5},
    {D::Coor,
     {"STRC", 0, 0, "structure number in columns 11-20", "the following nodes belong to structure n",
      "      STRC        1"},
     read_strc},
    {D::Coor,
     {"(node)", 0, 0, "node number in columns 7-10 (7-11 after NOD5), x y z in 21-30, 31-40, 41-50",
      "a node (m, the deck's frame); a node number given twice is an error",
      "     1 1001                -5.       -2.        0."},
     read_node},
    {D::Elm,
     {"QPPL", 0, 0, "DIFF or blank in columns 12-15, (1)(n1)(n2)(n3)(n4) from column 21",
      "a quadrilateral panel, nodes anticlockwise seen from the fluid; DIFF: diffracting (the wetted hull), blank: "
      "non-diffracting; a repeated node makes a triangle; the first bracket (element count) must be 1",
      "     1QPPL DIFF   15(1)( 1001)( 1002)( 1003)( 1004)"},
     read_panel},
    {D::Elm,
     {"TPPL", 0, 0, "DIFF or blank in columns 12-15, (1)(n1)(n2)(n3) from column 21", "a triangular panel, like QPPL",
      "     1TPPL DIFF   15(1)( 1002)( 1032)( 1019)"},
     read_panel},
    {D::Elm,
     {"ZLWL", 0, 0, "(z) from column 11",
      "waterline height in the deck's z (m): the structure's coordinates are shifted by -z",
      "      ZLWL          (        1.)"},
     read_zlwl},
    {D::Elm,
     {"SYMX", 0, 0, "keyword in columns 7-10", "a half mesh mirrored about y = 0: expanded to the full body (SYMM xz)",
      "      SYMX"},
     read_symx},
    {D::Elm,
     {"SYMY", 0, 0, "keyword in columns 7-10", "a half mesh mirrored about x = 0: expanded to the full body (SYMM yz)",
      "      SYMY"},
     read_symy},
    {D::Elm,
     {"ILID", 0, 0, "AUTO or blank in columns 11-15",
      "irregular-frequency lid on (seabem generates it); another option is read as AUTO with a warning",
      "      ILID AUTO"},
     read_ilid},
    {D::Elm,
     {"PMAS", 0, 0, "(1)(CoG node)(material)(geometry) from column 21",
      "the structure's point mass (one per structure): CoG node (deck 1), mass (deck 3), inertia (deck 4)",
      "     1PMAS        19(1)(98000)(98000)(98000)"},
     read_element_pmas},
    {D::Elm,
     {"FIXD", 0, 0, "structure number in columns 1-5, keyword in columns 7-10",
      "the structure is held fixed: no motion DOFs, its RAOs are zero; it still diffracts and radiates in the "
      "coupled solve, so the free structures feel it (the native deck's FIXD, docs/motions.md)",
      "     2FIXD"},
     read_fixd},
    {D::Elm,
     {"HYDI", 0, 0, "anything",
      "ignored with a warning: a hydrostatics option that Workbench writes (seen as HYDI 1 on parts held fixed or "
      "wholly submerged); its effect is not stated in any public description found, so seabem does what it always "
      "does: the hydrostatic stiffness of the DIFF panels, and none for a FIXD structure (whose stiffness has no "
      "motion to act on)",
      "     2HYDI         1"},
     read_ignored},
    {D::Elm,
     {"TUBE", 0, 0, "anything",
      "ignored with a warning: a Morison tube element; its drag, inertia and added mass (and its buoyancy) would add "
      "to the structure's loads, stiffness and RAOs; seabem models panels only",
      "     1TUBE        21(1)(  101)(  102)(    1)"},
     read_ignored},
    {D::Elm,
     {"DISC", 0, 0, "anything",
      "ignored with a warning: a Morison disc element (heave plate); its drag and added mass would add to the "
      "structure's damping, added mass and RAOs; seabem models panels only",
      "     1DISC        21(1)(  101)(  102)(    1)"},
     read_ignored},
    {D::Elm,
     {"STUB", 0, 0, "anything",
      "ignored with a warning: a Morison stub (short tube) element; as TUBE, its loads would change the RAOs",
      "     1STUB        21(1)(  101)(  102)(    1)"},
     read_ignored},
    {D::Elm,
     {"SEAG", 0, 0, "anything", "the plotting extent of the sea: ignored",
      "      SEAG          ( 81, 51,      -50.,       50.,      -50.,       50.)"},
     read_nothing},
    {D::Mate,
     {"(material)", 0, 0, "material number in columns 16-20, mass in 21-30",
      "the mass (kg, positive) of the PMAS elements of this material", " END 1         98000     41000"},
     read_material},
    {D::Geom,
     {"PMAS", 0, 0, "geometry number in columns 16-20, Ixx Ixy Ixz Iyy Iyz Izz in 21-30, ..., 71-80",
      "the inertia tensor (kg m^2) about the CoG of the PMAS elements of this geometry (blank fields: 0)",
      " END 1PMAS     98000   80360.0        0.        0.  340000.0        0.  360000.0"},
     read_geometry_pmas},
    {D::Glob,
     {"DPTH", 0, 0, "value in columns 11-20", "water depth (m), required", "      DPTH       50."},
     read_global},
    {D::Glob,
     {"DENS", 0, 0, "value in columns 11-20", "water density (kg/m^3); none: 1025 with a warning",
      "      DENS     1025."},
     read_global},
    {D::Glob,
     {"ACCG", 0, 0, "value in columns 11-20",
      "acceleration of gravity (m/s^2); none: 9.80665 with a warning; far from 9.81: a warning (SI units assumed)",
      " END  ACCG      9.81"},
     read_global},
    {D::Fdr,
     {"FREQ", 0, 0, "first and last index in columns 11-15, 16-20; values in 21-30, 31-40, ...",
      "wave frequencies (rad/s) of indices first..last; two values for a longer range are interpolated linearly "
      "(a convenience of seabem's reader, not checked against AQWA's own behaviour)",
      "     1FREQ    1    4       0.2       0.8"},
     read_frequencies},
    {D::Fdr,
     {"PERD", 0, 0, "first and last index in columns 11-15, 16-20; values in 21-30, 31-40, ...",
      "wave periods (s), converted to rad/s; indices as FREQ", "     1PERD    5    5        5."},
     read_frequencies},
    {D::Fdr,
     {"HRTZ", 0, 0, "first and last index in columns 11-15, 16-20; values in 21-30, 31-40, ...",
      "wave frequencies (Hz), converted to rad/s; indices as FREQ", "     1HRTZ    6    6      0.25"},
     read_frequencies},
    {D::Fdr,
     {"DIRN", 0, 0, "first and last index in columns 11-15, 16-20; values in 21-30, 31-40, ...",
      "wave directions (deg, direction of propagation from +x towards +y)",
      "     1DIRN    1    3        0.       90.      180."},
     read_directions},
    {D::Fdr,
     {"FWDS", 0, 0, "index 1 in columns 11-15, value in 21-30", "forward speed (m/s); a single speed only",
      "     1FWDS    1             2."},
     read_speed},
    {D::Wfs,
     {"FIDP", 0, 0, "matrix row in columns 11-20 (blank: the next row), six values in 21-30, ..., 71-80",
      "additional damping (SI), one card per matrix row, six at most (blank fields: 0)",
      "      FIDP         4        0.        0.        0.   100000.        0.        0."},
     read_matrix_row},
    {D::Wfs,
     {"FISK", 0, 0, "matrix row in columns 11-20 (blank: the next row), six values in 21-30, ..., 71-80",
      "additional stiffness (SI), one card per matrix row, six at most (blank fields: 0)",
      "     1FISK              25000.        0.        0.        0.        0.        0."},
     read_matrix_row},
    {D::Wfs,
     {"SSTF", 0, 0, "structure number in columns 11-15, matrix row in 16-20, six values in 21-30, ..., 71-80",
      "additional (structural) stiffness (SI), one card per matrix row (blank fields: 0), added to FISK's C_ext",
      "      SSTF    1    3        0.        0.    25000.        0.        0.        0."},
     read_structural_stiffness},
    {D::Wfs,
     {"SSTR", 0, 0, "anything",
      "ignored with a warning: a structure option that Workbench writes (seen blank, on a part held fixed); its "
      "effect is not stated in any public description found. A stiffness it carried would add to C_ext (as FISK) "
      "and change that structure's RAOs (none for a FIXD structure); a blank card carries no value",
      "      SSTR"},
     read_ignored},
};

bool is_data_card(const AqwaCardRow& row) { return row.help.keyword.front() == '('; }

/// The row reading keyword `kw` in deck `deck`: the exact keyword, else the deck's data card.
const AqwaCardRow* find_card(DeckKind deck, const std::string& kw) {
  const auto& rows = kCardTable;
  for (const auto& row : rows)
    if (row.deck == deck && !is_data_card(row) && row.help.keyword == kw) return &row;
  for (const auto& row : rows)
    if (row.deck == deck && is_data_card(row)) return &row;
  return nullptr;
}

/// The keywords of one deck's cards, "A, B, C" or, with a conjunction, "A, B or C".
std::string keywords_of(DeckKind deck, const std::string& conjunction = "") {
  std::vector<std::string_view> k;
  for (const auto& row : kCardTable)
    if (row.deck == deck && !is_data_card(row) && row.read != read_ignored) k.push_back(row.help.keyword);
  std::string s;
  for (std::size_t i = 0; i < k.size(); ++i)
    s += (i == 0 ? "" : !conjunction.empty() && i + 1 == k.size() ? " " + conjunction + " " : ", ") + std::string(k[i]);
  return s;
}

// ---- cards the table does not know, deck by deck ---------------------------------------------

using UnknownCard = void (*)(const Card&, Reader&, const std::string& kw);

constexpr const char* kSeeDocs = "; docs/aqwa_decks.md lists every AQWA card seabem reads or ignores";

void unknown_job_card(const Card& c, Reader& r, const std::string& kw) {
  if (!r.have_job) r.fail(c, 1, "expected the JOB card (deck 0) first but found '" + trim(c.text.substr(0, 80)) + "'");
  r.warn("deck 0 card '" + kw + "' (line " + std::to_string(c.line) + ") ignored" + kSeeDocs);
}

void unknown_element(const Card& c, Reader& r, const std::string& kw) {
  if (kw.empty())
    r.fail(c, 7,
           "expected an element card (" + keywords_of(DeckKind::Elm) + ") in columns 7-10 but found a blank keyword");
  r.warn("element type '" + kw + "' (first at line " + std::to_string(c.line) +
         ") ignored: only QPPL/TPPL panels and PMAS are read" + kSeeDocs);
}

void unknown_geometry(const Card& c, Reader& r, const std::string& kw) {
  r.warn("geometry card '" + kw + "' (line " + std::to_string(c.line) + ") ignored: only PMAS is read" + kSeeDocs);
}

void unknown_global(const Card& c, Reader& r, const std::string& kw) {
  r.fail(c, 7, "expected " + keywords_of(DeckKind::Glob, "or") + " in columns 7-10 but found '" + kw + "'");
}

void unknown_fdr(const Card& c, Reader& r, const std::string& kw) {
  r.warn("deck 6 card '" + kw + "' (line " + std::to_string(c.line) + ") ignored" + kSeeDocs);
}

void unknown_wfs(const Card& c, Reader& r, const std::string& kw) {
  r.warn("deck 7 card '" + kw + "' (line " + std::to_string(c.line) + ") ignored: only " +
         keywords_of(DeckKind::Wfs, "and") + " are read" + kSeeDocs);
}

/// A deck the reader knows: its header (3 letters + the structure number for numbered decks).
struct DeckSpec {
  std::string_view header;
  DeckKind kind;
  bool numbered;
  std::string_view label;  ///< as in docs/aqwa_decks.md
  UnknownCard unknown;     ///< nullptr: the deck's data card reads every other card
};

constexpr DeckSpec kDecks[] = {
    {"", DeckKind::Job, false, "0", unknown_job_card},
    {"COOR", DeckKind::Coor, false, "1 COOR", nullptr},
    {"ELM", DeckKind::Elm, true, "2 ELMn", unknown_element},
    {"MATE", DeckKind::Mate, false, "3 MATE", nullptr},
    {"GEOM", DeckKind::Geom, false, "4 GEOM", unknown_geometry},
    {"GLOB", DeckKind::Glob, false, "5 GLOB", unknown_global},
    {"FDR", DeckKind::Fdr, true, "6 FDRn", unknown_fdr},
    {"WFS", DeckKind::Wfs, true, "7 WFSn", unknown_wfs},
};

const DeckSpec* deck_spec(DeckKind kind) {
  for (const auto& d : kDecks)
    if (d.kind == kind) return &d;
  return nullptr;
}

void read_ignored(const Card& c, Reader& r) {
  const std::string kw = c.keyword();
  if (!r.ignored.insert({r.deck, kw}).second) return;  // one warning per card and deck
  for (const auto& row : kCardTable)
    if (row.deck == r.deck && row.help.keyword == kw && row.read == read_ignored)
      r.warn(fmt::format(
          "{} card '{}' (first at line {}) {}; every AQWA card and what seabem does with it: docs/aqwa_decks.md",
          "deck " + std::string(deck_spec(r.deck)->label), kw, c.line, row.help.meaning));
}

/// The deck a header opens (nullptr: a deck that is not read).
const DeckSpec* deck_of_header(const std::string& header) {
  for (const auto& d : kDecks)
    if (d.kind != DeckKind::Job && (d.numbered ? numbered(header, d.header) != 0 : header == d.header)) return &d;
  return nullptr;
}

void dispatch(const Card& c, Reader& r, DeckKind deck, const std::string& kw) {
  if (const AqwaCardRow* row = find_card(deck, kw)) return row->read(c, r);
  const DeckSpec* d = deck_spec(deck);
  if (d && d->unknown) d->unknown(c, r, kw);
}

// ---- reading the cards -----------------------------------------------------------------------

std::vector<Card> read_cards(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open the AQWA deck (missing or unreadable)");
  std::vector<Card> cards;
  std::string s;
  int n = 0;
  while (std::getline(in, s)) {
    ++n;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    if (s.find_first_not_of(' ') == std::string::npos || s[0] == '*') continue;
    const auto tab = s.find('\t');
    if (tab != std::string::npos)
      throw InputError(path.string(), n, static_cast<int>(tab) + 1,
                       "expected spaces but found a tab character: AQWA cards are fixed-column (80 columns)");
    // Text beyond column 80 is ignored by AQWA; Workbench puts element ids there.
    cards.push_back({s + std::string(100, ' '), n});
  }
  return cards;
}

/// Deck 0: free cards from column 1 until the first deck header. Returns the index of that header.
std::size_t read_deck0(Reader& r) {
  std::size_t at = 0;
  for (; at < r.cards.size(); ++at) {
    const Card& c = r.cards[at];
    if (c.field(1, 10).empty()) break;  // a deck header (keyword in columns 11-14)
    const std::string head = upper(c.field(1, 10));
    dispatch(c, r, DeckKind::Job, head.substr(0, head.find(' ')));
  }
  if (!r.have_job) r.fail("expected a JOB card (deck 0) at the start of the AQWA deck");
  return at;
}

bool is_header(const Card& c) {
  return c.field(1, 10).empty() && c.field(11, 14).size() == 4 && c.field(15, 80).empty();
}

void open_deck(const Card& c, Reader& r) {
  const std::string header = upper(c.field(11, 14));
  if (header == "FINI" || header == "NONE") {
    r.deck = DeckKind::None;
    return;
  }
  const DeckSpec* d = deck_of_header(header);
  r.deck = d ? d->kind : DeckKind::Other;
  r.deck_index = d && d->numbered ? numbered(header, d->header) : 0;
  if (r.deck == DeckKind::Elm && !r.structure().seen) {
    r.structure().seen = true;
    r.structure().header_line = c.line;
  }
  if (!d)
    r.warn("deck '" + header + "' (line " + std::to_string(c.line) +
           ") and the decks after deck 7 are not read (drift, time-domain or other data)" + kSeeDocs);
}

/// A card of decks 1 and later: a header, a data card of the open deck, or a card closing it.
void read_deck_card(const Card& c, Reader& r) {
  if (is_header(c)) return open_deck(c, r);
  const bool ends = upper(c.field(1, 5)).rfind("END", 0) == 0;
  const std::string kw = c.keyword();
  if (r.deck == DeckKind::None) {
    if (ends && kw.empty()) return;
    r.fail(c, 7,
           "expected a deck header (keyword in columns 11-14, e.g. COOR, ELM1, GLOB, FDR1) but found '" +
               trim(c.text.substr(0, 80)) + "'");
  }
  if (!(ends && kw.empty() && c.field(11, 80).empty())) dispatch(c, r, r.deck, kw);
  if (ends) r.deck = DeckKind::None;
}

// ---- whole-deck checks and the conversion to seabem ------------------------------------------

void finish_environment(Reader& r) {
  RunConfig& cfg = r.out.config;
  if (!r.depth) r.fail("expected a DPTH card (deck 5 GLOB): AQWA needs the water depth");
  if (!(*r.depth > 0)) r.fail("expected a positive water depth (DPTH) but found " + std::to_string(*r.depth));
  cfg.depth = *r.depth;
  cfg.rho = r.dens.value_or(1025.0);
  cfg.g = r.accg.value_or(9.80665);
  if (!r.dens) r.warn("no DENS card: rho = 1025 kg/m^3 assumed");
  if (!r.accg) r.warn("no ACCG card: g = 9.80665 m/s^2 assumed");
  if (cfg.g < 9.7 || cfg.g > 9.9)
    r.warn(fmt::format("ACCG = {} is not in m/s^2: seabem assumes the deck is in SI units (kg, m, s)", cfg.g));
}

/// Frequencies and directions: AQWA gives them per structure (FDRn); seabem solves one set.
void finish_frequencies(Reader& r, const std::vector<int>& ids) {
  RunConfig& cfg = r.out.config;
  const Structure* fdr = nullptr;
  for (int id : ids)
    if (!r.structures[id].omega.empty()) {
      if (fdr && (r.structures[id].omega != fdr->omega || r.structures[id].direction != fdr->direction))
        r.fail(fmt::format(
            "expected the same frequencies and directions for every structure (FDR{} differs from the first FDR deck)",
            id));
      if (!fdr) fdr = &r.structures[id];
    }
  if (!fdr) r.fail("expected frequencies (FREQ, PERD or HRTZ cards in a deck 6 FDRn)");
  int expect = 1;
  for (const auto& [idx, w] : fdr->omega) {
    if (idx != expect)
      r.fail(
          fmt::format("expected frequency index {} (indices must run 1, 2, ... without gaps) but the next given is {}",
                      expect, idx));
    cfg.frequency_values.push_back(w);
    ++expect;
  }
  cfg.frequency_unit = FrequencyUnit::RadPerSecond;
  for (const auto& [idx, d] : fdr->direction) cfg.headings_deg.push_back(d);
  if (cfg.headings_deg.empty()) {
    cfg.headings_deg = {0.0};
    r.warn("no DIRN card: wave direction 0 deg (waves along +x) assumed");
  }
  if (fdr->speed) cfg.speed = *fdr->speed;
}

/// A structure's panels and, per panel, the line of its element card.
struct StructureMesh {
  Mesh mesh;
  std::vector<int> lines;
};

/// An element whose nodes coincide or lie on one line has no area and no normal: an error for a
/// diffracting panel (it would be solved), a warning for the others.
void check_element_areas(Reader& r, int id, const Structure& s, const Mesh& mesh) {
  const double mean = mesh.areas.mean();
  for (int p = 0; p < mesh.panel_count(); ++p) {
    if (mesh.areas(p) > 1e-12 * mean && mesh.normal(p).squaredNorm() > 0) continue;
    const RawElement& e = s.elements[static_cast<std::size_t>(p)];
    const std::string what = "an element of nonzero area but the nodes of this one coincide or lie on one line";
    if (e.diff) r.fail(e.line, e.column, "expected " + what);
    r.warn(fmt::format("structure {}: line {}: {} (a non-diffracting panel, kept for pictures only)", id, e.line,
                       "expected " + what));
  }
}

/// The panel mesh of structure `id`: the nodes used, in first-use order, shifted by -ZLWL; DIFF
/// panels diffracting; SYMX/SYMY halves expanded (a mirror image keeps its element's line).
StructureMesh build_mesh(Reader& r, int id, const Structure& s) {
  std::map<int, int> vertex_of;
  std::vector<Vec3> verts;
  const auto vertex = [&](int node, const RawElement& e) -> int {
    if (const auto it = vertex_of.find(node); it != vertex_of.end()) return it->second;
    const Vec3* x = r.node(id, node);
    if (!x)
      r.fail(e.line, e.column,
             fmt::format("expected a node defined in deck 1 (COOR) but node {} is not defined", node));
    verts.push_back(*x - Vec3(0, 0, s.zlwl));  // waterline at z = 0
    return vertex_of[node] = static_cast<int>(verts.size()) - 1;
  };
  Faces faces(static_cast<Eigen::Index>(s.elements.size()), 4);
  std::vector<Zone> zones;
  for (std::size_t p = 0; p < s.elements.size(); ++p) {
    const auto& e = s.elements[p];
    std::vector<int> v;
    for (int node : e.nodes) {
      const int k = vertex(node, e);
      if (std::find(v.begin(), v.end(), k) == v.end()) v.push_back(k);  // repeated node: triangle
    }
    if (v.size() < 3)
      r.fail(e.line, e.column, "expected at least 3 distinct nodes in a panel but found " + std::to_string(v.size()));
    for (int k = 0; k < 4; ++k)
      faces(static_cast<Eigen::Index>(p), k) = k < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(k)] : -1;
    zones.push_back(e.diff ? Zone::Diffracting : Zone::NonDiffracting);
  }
  Points P(static_cast<Eigen::Index>(verts.size()), 3);
  for (std::size_t k = 0; k < verts.size(); ++k) P.row(static_cast<Eigen::Index>(k)) = verts[k].transpose();
  StructureMesh out{make_mesh(std::move(P), std::move(faces), std::move(zones)), {}};
  Mesh& mesh = out.mesh;
  mesh.name = fmt::format("{}_structure{}", r.path().stem().string(), id);
  check_element_areas(r, id, s, mesh);
  for (const auto& e : s.elements) out.lines.push_back(e.line);
  if (s.symx || s.symy) {
    mesh.symmetry = Symmetry{s.symx, s.symy};
    mesh = expand_symmetry(mesh);
    // expand_symmetry appends the mirror image of the x = 0 plane (SYMY), then of y = 0 (SYMX).
    for (const bool mirrored : {s.symy, s.symx})
      if (mirrored) out.lines.insert(out.lines.end(), out.lines.begin(), out.lines.end());
  }
  SEABEM_REQUIRE(static_cast<int>(out.lines.size()) == mesh.panel_count(), "AQWA reader: one line per panel");
  return out;
}

/// The body of structure `id`: PMAS mass, CoG and inertia; FIDP / FISK.
BodySpec build_body(Reader& r, int id, const Structure& s) {
  BodySpec b;
  b.name = fmt::format("structure{}", id);
  b.extra_damping = s.fidp;
  b.extra_stiffness = s.fisk + s.sstf;
  b.fixed = s.fixed_line > 0;
  if (!s.pmas) {
    r.warn(fmt::format(
        "structure {}: no PMAS element: mass = displaced mass and CoG on the waterline are assumed by the run", id));
    return b;
  }
  const auto [node, mat, geo] = *s.pmas;
  const Vec3* x = r.node(id, node);
  if (!x)
    r.fail(s.pmas_line, 21,
           fmt::format("expected the PMAS CoG node defined in deck 1 but node {} is not defined", node));
  b.cog = Vec3((*x)(0), (*x)(1), (*x)(2) - s.zlwl);
  if (!r.materials.count(mat))
    r.fail(s.pmas_line, 21, fmt::format("expected material {} defined in deck 3 (MATE) but it is not", mat));
  b.mass = r.materials[mat];
  if (!r.geometries.count(geo))
    r.fail(s.pmas_line, 21, fmt::format("expected geometry {} defined in deck 4 (GEOM PMAS) but it is not", geo));
  b.inertia = r.geometries[geo];
  return b;
}

void finish_structures(Reader& r, const std::vector<int>& ids) {
  RunConfig& cfg = r.out.config;
  bool any_lid = false, all_symx = true, all_symy = true;
  for (int id : ids) {
    const Structure& s = r.structures[id];
    if (s.elements.empty()) r.fail(fmt::format("expected QPPL/TPPL panels in deck ELM{} but found none", id));
    StructureMesh built = build_mesh(r, id, s);
    Mesh& mesh = built.mesh;
    if (mesh.panels_in(Zone::Diffracting).empty())
      r.warn(fmt::format(
          "structure {}: no DIFF panel: every panel is non-diffracting (QPPL DIFF marks the wetted hull)", id));
    any_lid = any_lid || s.lid;
    all_symx = all_symx && s.symx;
    all_symy = all_symy && s.symy;
    cfg.bodies.push_back(build_body(r, id, s));
    r.out.meshes.push_back(std::move(mesh));
    r.out.panel_lines.push_back(std::move(built.lines));
    r.out.elm_lines.push_back(s.header_line);
    r.out.zlwl.push_back(s.zlwl);
  }
  cfg.lid = any_lid ? RunConfig::LidMode::On : RunConfig::LidMode::Auto;
  cfg.symmetry = all_symx && all_symy ? "xz+yz" : all_symx ? "xz" : all_symy ? "yz" : "auto";
  cfg.waterline_z = 0.0;
}

AqwaDeck parse(const std::filesystem::path& path) {
  Reader r(path);
  r.cards = read_cards(path);
  RunConfig& cfg = r.out.config;
  cfg.deck = std::filesystem::absolute(path);
  cfg.job = path.stem().string();
  cfg.output_dir = cfg.deck.parent_path() / (path.stem().string() + "_out");
  for (std::size_t at = read_deck0(r); at < r.cards.size(); ++at) read_deck_card(r.cards[at], r);
  finish_environment(r);
  std::vector<int> ids;
  for (const auto& [id, s] : r.structures)
    if (s.seen) ids.push_back(id);
  if (ids.empty()) r.fail("expected at least one ELMn deck (deck 2) with QPPL/TPPL panels");
  finish_frequencies(r, ids);
  finish_structures(r, ids);
  return r.out;
}

}  // namespace

std::vector<AqwaCardHelp> aqwa_cards() {
  std::vector<AqwaCardHelp> out;
  for (const auto& row : kCardTable) out.push_back({deck_spec(row.deck)->label, row.help});
  return out;
}

void print_aqwa_cards(std::ostream& out) {
  for (const auto& d : kDecks) {
    std::vector<CardHelp> cards;
    for (const auto& row : kCardTable)
      if (row.deck == d.kind) cards.push_back(row.help);
    out << "--- AQWA deck " << d.label << " (examples from column 1) ---\n"
        << "*********1*********2*********3*********4*********5*********6*********7*********8\n\n";
    print_cards(out, cards, true);
  }
}

AqwaDeck read_aqwa_deck(const std::filesystem::path& path) { return parse(path); }

bool looks_like_aqwa_deck(const std::filesystem::path& path) {
  // AQWA decks are .dat files; seabem's own decks may start with JOB too.
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".dat") return false;
  std::ifstream in(path);
  std::string s;
  int n = 0;
  while (n++ < 200 && std::getline(in, s)) {
    if (s.empty() || s[0] == '*' || s.find_first_not_of(" \r") == std::string::npos) continue;
    return upper(s.substr(0, 4)) == "JOB ";
  }
  return false;
}

RunConfig aqwa_run_config_with_mesh_files(const AqwaDeck& deck, const std::filesystem::path& mesh_dir) {
  RunConfig cfg = deck.config;
  SEABEM_REQUIRE(cfg.bodies.size() == deck.meshes.size(), "AqwaDeck: one mesh per body expected");
  for (std::size_t b = 0; b < cfg.bodies.size(); ++b) {
    const std::vector<int> diffracting = deck.meshes[b].panels_in(Zone::Diffracting);
    const Mesh hull = subset(deck.meshes[b], diffracting);
    MeshSpec ms;
    MeshOrigin origin;
    origin.file = cfg.deck;
    origin.line = b < deck.elm_lines.size() ? deck.elm_lines[b] : 0;
    origin.what = fmt::format("{} (the DIFF elements of its ELM deck)", cfg.bodies[b].name);
    if (b < deck.panel_lines.size())
      for (int p : diffracting) origin.panel_lines.push_back(deck.panel_lines[b][static_cast<std::size_t>(p)]);
    ms.origin = std::move(origin);
    ms.file = std::filesystem::absolute(mesh_dir / (deck.meshes[b].name + ".gdf"));
    ms.format = "gdf";
    ms.split_at_waterline = false;  // ZONE ALL: AQWA's DIFF panels are used as given
    WriteOptions wo;
    wo.format = MeshFormat::Gdf;
    wo.header = "seabem: DIFF panels of " + deck.config.deck.filename().string() + " " + cfg.bodies[b].name;
    wo.gravity = cfg.g;
    std::filesystem::create_directories(mesh_dir);
    write_mesh(hull, ms.file, wo);
    cfg.bodies[b].meshes = {ms};
  }
  return cfg;
}

double aqwa_phase_deg(std::complex<double> q, double k, double heading_deg, const Vec3& cog) {
  const double beta = heading_deg * std::numbers::pi / 180.0;
  const double d = cog(0) * std::cos(beta) + cog(1) * std::sin(beta);
  double p = (std::arg(q) - k * d) * 180.0 / std::numbers::pi;
  p = std::remainder(p, 360.0);  // (-180, 180]
  if (p <= -180.0) p += 360.0;
  return p;
}

std::complex<double> seabem_from_aqwa(double amplitude, double phase_deg, double k, double heading_deg,
                                      const Vec3& cog) {
  const double beta = heading_deg * std::numbers::pi / 180.0;
  const double d = cog(0) * std::cos(beta) + cog(1) * std::sin(beta);
  return std::polar(amplitude, phase_deg * std::numbers::pi / 180.0 + k * d);
}

}  // namespace seabem::app
