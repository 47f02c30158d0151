// SPDX-License-Identifier: GPL-3.0-or-later
#include "aqwa_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>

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

class Parser {
 public:
  explicit Parser(std::filesystem::path path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const Card& c, int column, const std::string& msg) const {
    throw InputError(path_.string(), c.line, column, msg);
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
  int integer(const Card& c, int c1, int c2, const std::string& what) const {
    const std::string s = c.field(c1, c2);
    if (s.empty() || s.find_first_not_of("+-0123456789") != std::string::npos)
      fail(c, c1,
           "expected " + what + " (an integer) in columns " + std::to_string(c1) + "-" + std::to_string(c2) +
               " but found '" + s + "'");
    return std::stoi(s);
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
      if (inner.empty() || inner.find_first_not_of("+-0123456789") != std::string::npos)
        fail(c, static_cast<int>(i) + 2,
             "expected an integer inside the brackets of " + what + " but found '" + inner + "'");
      out.push_back(std::stoi(inner));
      i = close + 1;
    }
    return out;
  }
  /// The real value(s) "( v )" starting at column c1 (free format inside one bracket).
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

  AqwaDeck parse();

 private:
  std::filesystem::path path_;
};

const std::set<std::string>& deck_keywords() {
  static const std::set<std::string> k = {"COOR", "MATE", "GEOM", "GLOB", "NONE", "FINI", "CONS"};
  return k;
}

/// "ELM3" -> 3, else 0 (same for FDRn, WFSn, DRCn...).
int numbered(const std::string& kw, const std::string& prefix) {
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
  std::optional<std::array<int, 3>> pmas;  ///< cog node, material, geometry
  int pmas_line = 0;
  bool seen = false;
  // deck 6 / 7
  std::map<int, double> omega;  ///< index -> rad/s
  std::map<int, int> omega_line;
  std::map<int, double> direction;  ///< index -> deg
  std::optional<double> speed;
  Eigen::Matrix<double, 6, 6> fidp = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> fisk = Eigen::Matrix<double, 6, 6>::Zero();
  int fidp_rows = 0, fisk_rows = 0;
};

AqwaDeck Parser::parse() {
  std::ifstream in(path_);
  if (!in) fail("cannot open the AQWA deck (missing or unreadable)");
  std::vector<Card> cards;
  {
    std::string s;
    int n = 0;
    while (std::getline(in, s)) {
      ++n;
      if (!s.empty() && s.back() == '\r') s.pop_back();
      if (s.find_first_not_of(' ') == std::string::npos) continue;
      if (s[0] == '*') continue;
      const auto tab = s.find('\t');
      if (tab != std::string::npos)
        throw InputError(path_.string(), n, static_cast<int>(tab) + 1,
                         "expected spaces but found a tab character: AQWA cards are fixed-column (80 columns)");
      if (s.size() > 80 && s.find_first_not_of(' ', 80) != std::string::npos) {
        // Text beyond column 80 is ignored by AQWA; Workbench puts element ids there.
      }
      cards.push_back({s + std::string(100, ' '), n});
    }
  }
  AqwaDeck out;
  RunConfig& cfg = out.config;
  cfg.deck = std::filesystem::absolute(path_);
  cfg.job = path_.stem().string();
  cfg.output_dir = cfg.deck.parent_path() / (path_.stem().string() + "_out");
  auto warn = [&](const std::string& w) {
    if (std::find(cfg.warnings.begin(), cfg.warnings.end(), w) == cfg.warnings.end()) cfg.warnings.push_back(w);
  };

  // ---- deck 0: JOB ... RESTART (free cards at column 1 until the first deck header)
  std::size_t at = 0;
  bool have_job = false;
  for (; at < cards.size(); ++at) {
    const Card& c = cards[at];
    const std::string head = upper(c.field(1, 10));
    if (c.field(1, 10).empty()) break;  // a deck header (keyword in columns 11-14)
    std::string word = head.substr(0, head.find(' '));
    if (word == "JOB") {
      have_job = true;
      out.job_type = upper(c.field(11, 14));
      if (out.job_type.empty()) out.job_type = upper(trim(c.text.substr(8, 6)));
      if (out.job_type != "LINE")
        warn("JOB type '" + out.job_type + "': only the AQWA-LINE (radiation-diffraction) parts of the deck are read");
    } else if (word == "TITLE") {
      cfg.title = c.field(21, 80);
      if (cfg.title.empty()) cfg.title = trim(c.text.substr(5, 75));
    } else if (word == "OPTIONS") {
      std::string rest = c.text.substr(7);
      std::size_t i = 0;
      while (i < rest.size()) {
        while (i < rest.size() && rest[i] == ' ') ++i;
        std::size_t j = i;
        while (j < rest.size() && rest[j] != ' ') ++j;
        if (j > i) out.options.push_back(upper(rest.substr(i, j - i)));
        i = j;
      }
    } else if (word == "RESTART") {
      std::string rest = trim(c.text.substr(7));
      int a = 0, b = 0;
      if (std::sscanf(rest.c_str(), "%d %d", &a, &b) != 2)
        fail(c, 8, "expected 'RESTART first-stage last-stage' (two integers) but found '" + rest + "'");
      out.restart_first = a;
      out.restart_last = b;
      if (a != 1)
        fail(c, 8,
             "expected a restart from stage 1 (a complete deck) but found stage " + std::to_string(a) +
                 ": a later stage needs AQWA's own restart (.RES) file, which seabem cannot read");
      if (b < 2)
        fail(c, 8,
             "expected the last stage >= 2 (stage 2 is the radiation-diffraction analysis) but found " +
                 std::to_string(b));
    } else if (word == "NUM_CORES" || word == "LIMIT" || word == "NUMCORES") {
      // run-time settings of AQWA itself
    } else if (!have_job) {
      fail(c, 1, "expected the JOB card (deck 0) first but found '" + trim(c.text.substr(0, 80)) + "'");
    } else {
      warn("deck 0 card '" + word + "' (line " + std::to_string(c.line) + ") ignored");
    }
  }
  if (!have_job) fail("expected a JOB card (deck 0) at the start of the AQWA deck");

  // ---- decks 1..: headers with the keyword in columns 11-14
  std::map<std::pair<int, int>, Vec3> nodes;  // (STRC or 0, node) -> coordinates (deck frame)
  std::map<int, int> node_line;
  std::map<int, double> materials;
  std::map<int, Eigen::Matrix3d> geometries;
  std::map<int, Structure> structures;
  std::optional<double> depth, dens, accg;
  bool nod5 = false;
  int strc = 0;
  std::string deck;    // current deck keyword ("" = none open)
  int deck_index = 0;  // n of ELMn / FDRn / WFSn
  for (; at < cards.size(); ++at) {
    const Card& c = cards[at];
    const std::string end_field = upper(c.field(1, 5));
    const bool ends = end_field == "END" || end_field.rfind("END", 0) == 0;
    const std::string header = upper(c.field(11, 14));
    const bool is_header =
        c.field(1, 10).empty() &&
        (deck_keywords().count(header) || numbered(header, "ELM") || numbered(header, "FDR") ||
         numbered(header, "WFS") || numbered(header, "DRC") || header == "HLD1" || header.size() == 4) &&
        c.field(15, 80).empty();
    if (is_header && !ends) {
      if (header == "FINI" || header == "NONE") {
        deck.clear();
        continue;
      }
      deck = header;
      deck_index =
          numbered(header, "ELM") + numbered(header, "FDR") + numbered(header, "WFS") + numbered(header, "DRC");
      if (numbered(header, "ELM")) structures[deck_index].seen = true;
      if (!(header == "COOR" || numbered(header, "ELM") || header == "MATE" || header == "GEOM" || header == "GLOB" ||
            numbered(header, "FDR") || numbered(header, "WFS")))
        warn("deck '" + header + "' (line " + std::to_string(c.line) +
             ") and the decks after deck 7 are not read (drift, time-domain or other data)");
      continue;
    }
    const std::string kw = c.keyword();
    if (deck.empty()) {
      if (ends && kw.empty()) continue;
      fail(c, 7,
           "expected a deck header (keyword in columns 11-14, e.g. COOR, ELM1, GLOB, FDR1) but found '" +
               trim(c.text.substr(0, 80)) + "'");
    }
    if (!(ends && kw.empty() && c.field(11, 80).empty())) {
      if (deck == "COOR") {
        if (kw == "NOD5") {
          nod5 = true;
        } else if (kw == "STRC") {
          strc = integer(c, 11, 20, "the structure number");
        } else {
          const int node = integer(c, 7, nod5 ? 11 : 10, "the node number (columns 7-10, 7-11 after NOD5)");
          Vec3 x(number(c, 21, 30, "x"), number(c, 31, 40, "y"), number(c, 41, 50, "z"));
          if (nodes.count({strc, node}))
            fail(c, 7,
                 "expected a new node number but node " + std::to_string(node) + " was already defined at line " +
                     std::to_string(node_line[node]));
          nodes[{strc, node}] = x;
          node_line[node] = c.line;
        }
      } else if (numbered(deck, "ELM")) {
        Structure& s = structures[deck_index];
        if (kw == "QPPL" || kw == "TPPL") {
          const std::string opt = upper(c.field(11, 15));
          if (!opt.empty() && opt != "DIFF")
            fail(c, 12, "expected DIFF or a blank option in columns 12-15 but found '" + opt + "'");
          const auto b = brackets(c, 21, kw + " element topology");
          const std::size_t want = kw == "QPPL" ? 5 : 4;
          if (b.size() != want)
            fail(
                c, 21,
                fmt::format("expected {} brackets for {} (count)(node)x{} but found {}", want, kw, want - 1, b.size()));
          if (b[0] != 1)
            fail(c, 21,
                 "expected an element count (1) in the first bracket but found " + std::to_string(b[0]) +
                     ": element generation is not supported");
          s.elements.push_back({std::vector<int>(b.begin() + 1, b.end()), opt == "DIFF", c.line, 21});
        } else if (kw == "ZLWL") {
          s.zlwl = bracket_real(c, 11, "the waterline z (m)");
        } else if (kw == "SYMX") {
          s.symx = true;
        } else if (kw == "SYMY") {
          s.symy = true;
        } else if (kw == "ILID") {
          const std::string opt = upper(c.field(11, 15));
          if (!opt.empty() && opt != "AUTO")
            warn("ILID option '" + opt + "' read as ILID AUTO (seabem generates the lid)");
          s.lid = true;
        } else if (kw == "PMAS") {
          const auto b = brackets(c, 21, "PMAS (count)(node)(material)(geometry)");
          if (b.size() != 4)
            fail(c, 21,
                 fmt::format("expected 4 brackets for PMAS (count)(CoG node)(material)(geometry) but found {}",
                             b.size()));
          if (s.pmas)
            fail(c, 7,
                 "expected one PMAS element per structure but found a second one (first at line " +
                     std::to_string(s.pmas_line) + ")");
          s.pmas = std::array<int, 3>{b[1], b[2], b[3]};
          s.pmas_line = c.line;
        } else if (kw == "SEAG") {
          // plotting extent of the sea: not needed
        } else if (kw.empty()) {
          fail(c, 7,
               "expected an element card (QPPL, TPPL, PMAS, ZLWL, SYMX, SYMY, ILID) in columns 7-10 but found a blank "
               "keyword");
        } else {
          warn("element type '" + kw + "' (first at line " + std::to_string(c.line) +
               ") ignored: only QPPL/TPPL panels and PMAS are read");
        }
      } else if (deck == "MATE") {
        const int m = integer(c, 16, 20, "the material number");
        materials[m] = number(c, 21, 30, "the mass (kg)");
        if (!(materials[m] > 0)) fail(c, 21, "expected a positive mass");
      } else if (deck == "GEOM") {
        if (kw != "PMAS") {
          warn("geometry card '" + kw + "' (line " + std::to_string(c.line) + ") ignored: only PMAS is read");
        } else {
          const int g = integer(c, 16, 20, "the geometry number");
          double v[6];
          static const char* names[6] = {"Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
          for (int k = 0; k < 6; ++k) v[k] = optional_number(c, 21 + 10 * k, 30 + 10 * k, names[k]).value_or(0.0);
          Eigen::Matrix3d I;
          I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
          geometries[g] = I;
        }
      } else if (deck == "GLOB") {
        if (kw == "DPTH")
          depth = number(c, 11, 20, "the water depth (m)");
        else if (kw == "DENS")
          dens = number(c, 11, 20, "the water density (kg/m^3)");
        else if (kw == "ACCG")
          accg = number(c, 11, 20, "the acceleration of gravity (m/s^2)");
        else
          fail(c, 7, "expected DPTH, DENS or ACCG in columns 7-10 but found '" + kw + "'");
      } else if (numbered(deck, "FDR")) {
        Structure& s = structures[deck_index];
        if (kw == "FREQ" || kw == "PERD" || kw == "HRTZ" || kw == "DIRN" || kw == "FWDS") {
          const int first = integer(c, 11, 15, "the first index");
          const int last = c.field(16, 20).empty() ? first : integer(c, 16, 20, "the last index");
          if (first < 1 || last < first)
            fail(c, 11, fmt::format("expected 1 <= first <= last index but found {} and {}", first, last));
          std::vector<double> v;
          std::vector<int> col;
          for (int k = 0; k < 6; ++k)
            if (auto x = optional_number(c, 21 + 10 * k, 30 + 10 * k, "a value")) {
              v.push_back(*x);
              col.push_back(21 + 10 * k);
            }
          const int count = last - first + 1;
          std::vector<double> vals;
          if (static_cast<int>(v.size()) == count) {
            vals = v;
          } else if (v.size() == 2 && count > 2) {
            for (int k = 0; k < count; ++k) vals.push_back(v[0] + (v[1] - v[0]) * k / (count - 1));
          } else {
            fail(c, 21,
                 fmt::format(
                     "expected {} value(s) for indices {}..{} (or the first and last value of the range) but found {}",
                     count, first, last, v.size()));
          }
          for (int k = 0; k < count; ++k) {
            const double x = vals[static_cast<std::size_t>(k)];
            const int idx = first + k;
            const int column = static_cast<std::size_t>(k) < col.size() ? col[static_cast<std::size_t>(k)] : 21;
            if (kw == "DIRN") {
              s.direction[idx] = x;
            } else if (kw == "FWDS") {
              if (idx != 1) fail(c, 11, "expected a single forward speed (index 1): several speeds are not supported");
              s.speed = x;
            } else {
              if (!(x > 0))
                fail(c, column,
                     "expected a positive " + std::string(kw == "PERD" ? "period" : "frequency") +
                         fmt::format(" but found {}", x));
              if (s.omega.count(idx))
                fail(c, 11,
                     fmt::format("expected a new frequency index but index {} was given at line {}", idx,
                                 s.omega_line[idx]));
              s.omega[idx] = kw == "FREQ" ? x : kw == "HRTZ" ? 2 * std::numbers::pi * x : 2 * std::numbers::pi / x;
              s.omega_line[idx] = c.line;
            }
          }
        } else {
          warn("deck 6 card '" + kw + "' (line " + std::to_string(c.line) + ") ignored");
        }
      } else if (numbered(deck, "WFS")) {
        Structure& s = structures[deck_index];
        if (kw == "FIDP" || kw == "FISK") {
          // One card per matrix row: the row number in columns 11-20 (as Workbench writes it) or,
          // when blank, the next row in order.
          int& rows = kw == "FIDP" ? s.fidp_rows : s.fisk_rows;
          auto& M = kw == "FIDP" ? s.fidp : s.fisk;
          int row = rows;
          if (!c.field(11, 20).empty()) {
            row = integer(c, 11, 20, "the matrix row (1..6)") - 1;
            if (row < 0 || row > 5) fail(c, 11, fmt::format("expected a matrix row 1..6 but found {}", row + 1));
          }
          if (row >= 6) fail(c, 7, "expected at most six " + kw + " cards (one per matrix row) but found a seventh");
          for (int k = 0; k < 6; ++k)
            M(row, k) = optional_number(c, 21 + 10 * k, 30 + 10 * k, kw + " value").value_or(0.0);
          rows = row + 1;
        } else {
          warn("deck 7 card '" + kw + "' (line " + std::to_string(c.line) + ") ignored: only FIDP and FISK are read");
        }
      }
      // decks after 7: ignored (warned at their header)
    }
    if (ends) deck.clear();
  }

  // ---- whole-deck checks and conversion
  if (!depth) fail("expected a DPTH card (deck 5 GLOB): AQWA needs the water depth");
  if (!(*depth > 0)) fail("expected a positive water depth (DPTH) but found " + std::to_string(*depth));
  cfg.depth = *depth;
  cfg.rho = dens.value_or(1025.0);
  cfg.g = accg.value_or(9.80665);
  if (!dens) warn("no DENS card: rho = 1025 kg/m^3 assumed");
  if (!accg) warn("no ACCG card: g = 9.80665 m/s^2 assumed");
  if (cfg.g < 9.7 || cfg.g > 9.9)
    warn(fmt::format("ACCG = {} is not in m/s^2: seabem assumes the deck is in SI units (kg, m, s)", cfg.g));

  std::vector<int> ids;
  for (const auto& [id, s] : structures)
    if (s.seen) ids.push_back(id);
  if (ids.empty()) fail("expected at least one ELMn deck (deck 2) with QPPL/TPPL panels");
  // Frequencies and directions: AQWA gives them per structure (FDRn); seabem solves one set.
  const Structure* fdr = nullptr;
  for (int id : ids)
    if (!structures[id].omega.empty()) {
      if (fdr && (structures[id].omega != fdr->omega || structures[id].direction != fdr->direction))
        fail(fmt::format(
            "expected the same frequencies and directions for every structure (FDR{} differs from the first FDR deck)",
            id));
      if (!fdr) fdr = &structures[id];
    }
  if (!fdr) fail("expected frequencies (FREQ, PERD or HRTZ cards in a deck 6 FDRn)");
  int expect = 1;
  for (const auto& [idx, w] : fdr->omega) {
    if (idx != expect)
      fail(fmt::format("expected frequency index {} (indices must run 1, 2, ... without gaps) but the next given is {}",
                       expect, idx));
    cfg.frequency_values.push_back(w);
    ++expect;
  }
  cfg.frequency_unit = FrequencyUnit::RadPerSecond;
  for (const auto& [idx, d] : fdr->direction) cfg.headings_deg.push_back(d);
  if (cfg.headings_deg.empty()) {
    cfg.headings_deg = {0.0};
    warn("no DIRN card: wave direction 0 deg (waves along +x) assumed");
  }
  if (fdr->speed) cfg.speed = *fdr->speed;

  bool any_lid = false, all_symx = true, all_symy = true;
  for (int id : ids) {
    Structure& s = structures[id];
    if (s.elements.empty()) fail(fmt::format("expected QPPL/TPPL panels in deck ELM{} but found none", id));
    // Vertices: the nodes used, in first-use order.
    std::map<int, int> vertex_of;
    std::vector<Vec3> verts;
    Faces faces(static_cast<Eigen::Index>(s.elements.size()), 4);
    std::vector<Zone> zones;
    auto lookup = [&](int node, const RawElement& e) -> int {
      auto it = vertex_of.find(node);
      if (it != vertex_of.end()) return it->second;
      auto n = nodes.find({id, node});
      if (n == nodes.end()) n = nodes.find({0, node});
      if (n == nodes.end())
        throw InputError(path_.string(), e.line, e.column,
                         fmt::format("expected a node defined in deck 1 (COOR) but node {} is not defined", node));
      Vec3 x = n->second;
      x(2) -= s.zlwl;  // waterline at z = 0
      verts.push_back(x);
      return vertex_of[node] = static_cast<int>(verts.size()) - 1;
    };
    for (std::size_t p = 0; p < s.elements.size(); ++p) {
      const auto& e = s.elements[p];
      std::vector<int> v;
      for (int node : e.nodes) {
        const int k = lookup(node, e);
        if (std::find(v.begin(), v.end(), k) == v.end()) v.push_back(k);  // repeated node: triangle
      }
      if (v.size() < 3)
        throw InputError(path_.string(), e.line, e.column,
                         "expected at least 3 distinct nodes in a panel but found " + std::to_string(v.size()));
      for (int k = 0; k < 4; ++k)
        faces(static_cast<Eigen::Index>(p), k) = k < static_cast<int>(v.size()) ? v[static_cast<std::size_t>(k)] : -1;
      zones.push_back(e.diff ? Zone::Diffracting : Zone::NonDiffracting);
    }
    Points P(static_cast<Eigen::Index>(verts.size()), 3);
    for (std::size_t k = 0; k < verts.size(); ++k) P.row(static_cast<Eigen::Index>(k)) = verts[k].transpose();
    Mesh mesh = make_mesh(std::move(P), std::move(faces), std::move(zones));
    mesh.name = fmt::format("{}_structure{}", path_.stem().string(), id);
    if (s.symx || s.symy) {
      mesh.symmetry = Symmetry{s.symx, s.symy};
      mesh = expand_symmetry(mesh);
    }
    if (mesh.panels_in(Zone::Diffracting).empty())
      warn(fmt::format("structure {}: no DIFF panel: every panel is non-diffracting (QPPL DIFF marks the wetted hull)",
                       id));
    any_lid = any_lid || s.lid;
    all_symx = all_symx && s.symx;
    all_symy = all_symy && s.symy;

    BodySpec b;
    b.name = fmt::format("structure{}", id);
    if (s.pmas) {
      const auto [node, mat, geo] = *s.pmas;
      auto n = nodes.find({id, node});
      if (n == nodes.end()) n = nodes.find({0, node});
      if (n == nodes.end())
        throw InputError(path_.string(), s.pmas_line, 21,
                         fmt::format("expected the PMAS CoG node defined in deck 1 but node {} is not defined", node));
      b.cog = Vec3(n->second(0), n->second(1), n->second(2) - s.zlwl);
      if (!materials.count(mat))
        throw InputError(path_.string(), s.pmas_line, 21,
                         fmt::format("expected material {} defined in deck 3 (MATE) but it is not", mat));
      b.mass = materials[mat];
      if (!geometries.count(geo))
        throw InputError(path_.string(), s.pmas_line, 21,
                         fmt::format("expected geometry {} defined in deck 4 (GEOM PMAS) but it is not", geo));
      b.inertia = geometries[geo];
    } else {
      warn(fmt::format(
          "structure {}: no PMAS element: mass = displaced mass and CoG on the waterline are assumed by the run", id));
    }
    b.extra_damping = s.fidp;
    b.extra_stiffness = s.fisk;
    cfg.bodies.push_back(b);
    out.meshes.push_back(std::move(mesh));
    out.zlwl.push_back(s.zlwl);
  }
  cfg.lid = any_lid ? RunConfig::LidMode::On : RunConfig::LidMode::Auto;
  cfg.symmetry = all_symx && all_symy ? "xz+yz" : all_symx ? "xz" : all_symy ? "yz" : "auto";
  cfg.waterline_z = 0.0;
  return out;
}

}  // namespace

AqwaDeck read_aqwa_deck(const std::filesystem::path& path) { return Parser(path).parse(); }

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
    const Mesh hull = subset(deck.meshes[b], deck.meshes[b].panels_in(Zone::Diffracting));
    MeshSpec ms;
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
