// SPDX-License-Identifier: GPL-3.0-or-later
#include "deck.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "seabem/error.hpp"

namespace seabem::app {
namespace {

const std::vector<std::string>& known_keywords() {
  static const std::vector<std::string> k = {
      "JOB",  "TITL", "BODY", "MESH", "MOVE", "ROTA", "DRFT", "ZONE", "SYMM", "DENS", "ACCG", "DPTH", "MASS", "COG",
      "GYRA", "INER", "FREQ", "PERD", "HRTZ", "WLEN", "LENG", "DIRN", "FWDS", "FSCO", "ZLWL", "ILID", "FIDP", "FISK",
      "OUTD", "CUTS", "NAXZ", "LFRM", "PMAS", "MDIS", "SEAS", "POIN", "DURA", "SPRD", "PVTK", "END"};
  return k;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

[[noreturn]] void fail(const RawCard& c, std::size_t word, const std::string& msg) {
  const int col = word < c.columns.size() ? c.columns[word] : c.keyword_column;
  throw InputError(c.file.string(), c.line, col, c.keyword + ": " + msg);
}

double number(const RawCard& c, std::size_t i, const std::string& what) {
  if (i >= c.words.size()) fail(c, i, "expected " + what + " but the line ends");
  const std::string& w = c.words[i];
  try {
    std::size_t used = 0;
    const double v = std::stod(w, &used);
    if (used != w.size() || !std::isfinite(v)) throw std::invalid_argument("x");
    return v;
  } catch (const std::exception&) {
    fail(c, i, "expected " + what + " (a number) but found '" + w + "'");
  }
}

void require_count(const RawCard& c, std::size_t n, const std::string& what) {
  if (c.words.size() != n)
    fail(c, std::min(c.words.size(), n),
         "expected " + what + " (" + std::to_string(n) + " values) but found " + std::to_string(c.words.size()));
}

Eigen::Vector3d vec3(const RawCard& c, const std::string& what) {
  require_count(c, 3, what);
  return {number(c, 0, what + " x"), number(c, 1, what + " y"), number(c, 2, what + " z")};
}

std::vector<double> number_list(const RawCard& c, const std::string& what) {
  if (c.words.empty()) fail(c, 0, "expected at least one " + what);
  std::vector<double> v;
  if (upper(c.words[0]) == "RANGE") {
    require_count(c, 4, "RANGE first last step");
    const double a = number(c, 1, "first value"), b = number(c, 2, "last value"), s = number(c, 3, "step");
    if (!(s > 0)) fail(c, 3, "expected a positive step");
    if (b < a) fail(c, 2, "expected last >= first");
    const int n = static_cast<int>(std::floor((b - a) / s + 1e-9)) + 1;
    for (int i = 0; i < n; ++i) v.push_back(a + i * s);
    return v;
  }
  for (std::size_t i = 0; i < c.words.size(); ++i) v.push_back(number(c, i, what));
  return v;
}

}  // namespace

int edit_distance(const std::string& a, const std::string& b) {
  // Optimal-string-alignment distance: insertions, deletions, substitutions and transpositions
  // of neighbours (the commonest typing slip) each cost 1.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::vector<RawCard> read_deck_cards(const std::filesystem::path& deck) {
  std::ifstream in(deck);
  if (!in) throw InputError(deck.string(), "cannot open the deck (missing file or no permission)");
  std::vector<RawCard> cards;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    RawCard card;
    card.file = deck;
    card.line = lineno;
    std::size_t pos = 0;
    bool first = true;
    while (pos < line.size()) {
      while (pos < line.size() && std::isspace(static_cast<unsigned char>(line[pos]))) ++pos;
      if (pos >= line.size()) break;
      std::size_t end = pos;
      std::string word;
      if (line[pos] == '"') {  // quoted word (paths with spaces)
        end = line.find('"', pos + 1);
        if (end == std::string::npos)
          throw InputError(deck.string(), lineno, static_cast<int>(pos + 1), "unclosed quote");
        word = line.substr(pos + 1, end - pos - 1);
        ++end;
      } else {
        while (end < line.size() && !std::isspace(static_cast<unsigned char>(line[end]))) ++end;
        word = line.substr(pos, end - pos);
      }
      if (first) {
        card.keyword = upper(word);
        card.keyword_column = static_cast<int>(pos + 1);
        first = false;
      } else {
        card.words.push_back(word);
        card.columns.push_back(static_cast<int>(pos + 1));
      }
      pos = end;
    }
    if (first) continue;  // blank or comment line
    const auto& known = known_keywords();
    if (std::find(known.begin(), known.end(), card.keyword) == known.end()) {
      std::string best;
      int best_d = 3;
      for (const auto& k : known) {
        const int d = edit_distance(card.keyword, k);
        if (d < best_d) best_d = d, best = k;
      }
      throw InputError(deck.string(), lineno, card.keyword_column,
                       "unknown card '" + card.keyword + "'" + (best.empty() ? "" : " (did you mean " + best + "?)") +
                           "; see docs/deck.md for the list of cards");
    }
    if (card.keyword == "END") break;
    cards.push_back(std::move(card));
  }
  return cards;
}

RunConfig parse_deck(const std::filesystem::path& deck_path) {
  const auto deck = std::filesystem::absolute(deck_path);
  const auto cards = read_deck_cards(deck);
  RunConfig cfg;
  cfg.deck = deck;
  const auto dir = deck.parent_path();
  cfg.output_dir = dir / (deck.stem().string() + "_out");
  bool have_frequencies = false;
  auto body = [&]() -> BodySpec& {
    if (cfg.bodies.empty()) cfg.bodies.emplace_back();
    return cfg.bodies.back();
  };
  auto mesh = [&](const RawCard& c) -> MeshSpec& {
    if (cfg.bodies.empty() || cfg.bodies.back().meshes.empty())
      fail(c, 0, "comes before any MESH card it could apply to");
    return cfg.bodies.back().meshes.back();
  };
  for (const RawCard& c : cards) {
    const std::string& k = c.keyword;
    if (k == "JOB") {
      if (c.words.empty()) fail(c, 0, "expected a job name");
      cfg.job = c.words[0];
    } else if (k == "TITL") {
      std::string t;
      for (const auto& w : c.words) t += (t.empty() ? "" : " ") + w;
      cfg.title = t;
    } else if (k == "BODY") {
      require_count(c, 1, "a body name");
      cfg.bodies.emplace_back();
      cfg.bodies.back().name = c.words[0];
    } else if (k == "MESH") {
      if (c.words.empty() || c.words.size() > 3) fail(c, 0, "expected MESH file [format] [m|mm|cm|ft]");
      MeshSpec m;
      m.file = c.words[0];
      if (m.file.is_relative()) m.file = dir / m.file;
      m.line = c.line;
      for (std::size_t i = 1; i < c.words.size(); ++i) {
        const std::string w = upper(c.words[i]);
        if (w == "M")
          m.length_scale = 1.0;
        else if (w == "MM")
          m.length_scale = 1e-3;
        else if (w == "CM")
          m.length_scale = 1e-2;
        else if (w == "FT")
          m.length_scale = 0.3048;
        else if (w == "AUTO" || w == "GDF" || w == "DAT" || w == "PNL" || w == "STL" || w == "OBJ" || w == "PLY" ||
                 w == "OFF" || w == "VTK" || w == "VTP")
          m.format = c.words[i];
        else
          fail(c, i,
               "expected a mesh format (gdf, dat, pnl, stl, obj, ply, off) or a unit (m, mm, cm, ft) but found '" +
                   c.words[i] + "'");
      }
      body().meshes.push_back(m);
    } else if (k == "MOVE") {
      mesh(c).translation = vec3(c, "translation (m)");
    } else if (k == "ROTA") {
      require_count(c, 2, "heel and trim in degrees");
      mesh(c).heel_deg = number(c, 0, "heel (deg)");
      mesh(c).trim_deg = number(c, 1, "trim (deg)");
    } else if (k == "DRFT") {
      require_count(c, 1, "the draft in metres");
      const double d = number(c, 0, "draft (m)");
      if (!(d > 0)) fail(c, 0, "expected a positive draft");
      mesh(c).draft = d;
    } else if (k == "ZONE") {
      require_count(c, 1, "CUT or ALL");
      const std::string w = upper(c.words[0]);
      if (w != "CUT" && w != "ALL")
        fail(c, 0,
             "expected CUT (split at the waterline) or ALL (every panel diffracts) but found '" + c.words[0] + "'");
      mesh(c).split_at_waterline = (w == "CUT");
    } else if (k == "SYMM") {
      require_count(c, 1, "auto, none, xz, yz or xz+yz");
      const std::string w = c.words[0];
      if (w != "auto" && w != "none" && w != "xz" && w != "yz" && w != "xz+yz")
        fail(c, 0, "expected auto, none, xz, yz or xz+yz but found '" + w + "'");
      cfg.symmetry = w;
    } else if (k == "DENS") {
      require_count(c, 1, "the water density (kg/m^3)");
      cfg.rho = number(c, 0, "density");
      if (!(cfg.rho > 0)) fail(c, 0, "expected a positive density");
    } else if (k == "ACCG") {
      require_count(c, 1, "the acceleration of gravity (m/s^2)");
      cfg.g = number(c, 0, "gravity");
      if (!(cfg.g > 0)) fail(c, 0, "expected a positive gravity");
    } else if (k == "DPTH") {
      require_count(c, 1, "a depth in metres or INF");
      if (upper(c.words[0]) == "INF") {
        cfg.depth = std::numeric_limits<double>::infinity();
      } else {
        cfg.depth = number(c, 0, "depth (m) or INF");
        if (!(cfg.depth > 0)) fail(c, 0, "expected a positive depth or INF");
      }
    } else if (k == "MASS") {
      require_count(c, 1, "the mass in kg");
      body().mass = number(c, 0, "mass (kg)");
      if (!(body().mass > 0)) fail(c, 0, "expected a positive mass");
    } else if (k == "COG") {
      body().cog = vec3(c, "centre of gravity (m)");
    } else if (k == "GYRA") {
      body().radii_of_gyration = vec3(c, "radii of gyration kxx kyy kzz (m)");
      if ((body().radii_of_gyration->array() < 0).any()) fail(c, 0, "expected non-negative radii of gyration");
    } else if (k == "INER") {
      require_count(c, 6, "Ixx Ixy Ixz Iyy Iyz Izz (kg m^2)");
      double v[6];
      for (int i = 0; i < 6; ++i) v[i] = number(c, static_cast<std::size_t>(i), "inertia component");
      Eigen::Matrix3d I;
      I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
      body().inertia = I;
    } else if (k == "FREQ" || k == "PERD" || k == "HRTZ" || k == "WLEN") {
      if (have_frequencies) fail(c, 0, "frequencies are already given by an earlier FREQ/PERD/HRTZ/WLEN card");
      have_frequencies = true;
      cfg.frequency_values = number_list(c, k == "FREQ"   ? "frequency (rad/s)"
                                            : k == "PERD" ? "period (s)"
                                            : k == "HRTZ" ? "frequency (Hz)"
                                                          : "wavelength/length ratio");
      cfg.frequency_unit = k == "FREQ"   ? FrequencyUnit::RadPerSecond
                           : k == "PERD" ? FrequencyUnit::Period
                           : k == "HRTZ" ? FrequencyUnit::Hertz
                                         : FrequencyUnit::WavelengthOverLength;
      for (std::size_t i = 0; i < cfg.frequency_values.size(); ++i)
        if (!(cfg.frequency_values[i] > 0))
          fail(c, upper(c.words[0]) == "RANGE" ? 1 : i,
               "expected positive values (a frequency of zero or less cannot be solved)");
    } else if (k == "LENG") {
      require_count(c, 1, "the reference length L (m)");
      cfg.reference_length = number(c, 0, "length (m)");
      if (!(cfg.reference_length > 0)) fail(c, 0, "expected a positive length");
    } else if (k == "DIRN") {
      cfg.headings_deg = number_list(c, "wave direction (deg)");
    } else if (k == "FWDS") {
      if (c.words.empty() || c.words.size() > 2) fail(c, 0, "expected FWDS speed [m/s|kn]");
      cfg.speed = number(c, 0, "speed");
      if (c.words.size() == 2) {
        const std::string u = upper(c.words[1]);
        if (u == "KN" || u == "KNOTS" || u == "KT")
          cfg.speed *= 1852.0 / 3600.0;
        else if (u != "M/S")
          fail(c, 1, "expected m/s or kn but found '" + c.words[1] + "'");
      }
      if (cfg.speed < 0) fail(c, 0, "expected a non-negative speed (give the heading by DIRN)");
    } else if (k == "FSCO") {
      require_count(c, 1, "PANEL, STF or NONE");
      const std::string w = upper(c.words[0]);
      if (w != "PANEL" && w != "STF" && w != "NONE")
        fail(c, 0, "expected PANEL, STF or NONE but found '" + c.words[0] + "'");
      cfg.speed_method = w == "PANEL" ? RunConfig::SpeedMethod::Panel
                         : w == "STF" ? RunConfig::SpeedMethod::Stf
                                      : RunConfig::SpeedMethod::None;
    } else if (k == "ZLWL") {
      require_count(c, 1, "the waterline height (m)");
      cfg.waterline_z = number(c, 0, "waterline z (m)");
    } else if (k == "ILID") {
      require_count(c, 1, "ON, OFF or AUTO");
      const std::string w = upper(c.words[0]);
      if (w != "ON" && w != "OFF" && w != "AUTO") fail(c, 0, "expected ON, OFF or AUTO but found '" + c.words[0] + "'");
      cfg.lid = w == "ON" ? RunConfig::LidMode::On : w == "OFF" ? RunConfig::LidMode::Off : RunConfig::LidMode::Auto;
    } else if (k == "FIDP" || k == "FISK") {
      auto& M = k == "FIDP" ? body().extra_damping : body().extra_stiffness;
      if (k == "FIDP" && !c.words.empty() && upper(c.words[0]) == "ROLL") {
        require_count(c, 2, "ROLL fraction-of-critical");
        body().roll_damping_fraction = number(c, 1, "fraction of critical roll damping");
        if (body().roll_damping_fraction < 0 || body().roll_damping_fraction >= 1)
          fail(c, 1, "expected a fraction in [0, 1)");
      } else if (c.words.size() == 3) {  // FIDP i j value (1-based DOFs)
        const double i = number(c, 0, "row DOF 1..6"), j = number(c, 1, "column DOF 1..6");
        if (i < 1 || i > 6 || i != std::floor(i)) fail(c, 0, "expected a DOF number 1..6");
        if (j < 1 || j > 6 || j != std::floor(j)) fail(c, 1, "expected a DOF number 1..6");
        M(static_cast<int>(i) - 1, static_cast<int>(j) - 1) = number(c, 2, "value (SI)");
      } else if (c.words.size() == 6) {  // diagonal
        for (int i = 0; i < 6; ++i) M(i, i) = number(c, static_cast<std::size_t>(i), "diagonal value (SI)");
      } else {
        fail(c, 0,
             "expected 'i j value', six diagonal values" + std::string(k == "FIDP" ? ", or 'ROLL fraction'" : ""));
      }
    } else if (k == "CUTS") {
      if (c.words.empty())
        fail(c, 0, "expected X f1 f2 ... (fractions of L), XM x1 x2 ... (metres), Y0 (centreplane) or DIST n");
      const std::string w = upper(c.words[0]);
      if (w == "Y0") {
        require_count(c, 1, "Y0 alone");
        cfg.cuts.push_back({CutSpec::Kind::Centreplane, 0.0, c.line});
      } else if (w == "DIST") {
        require_count(c, 2, "DIST and a number of cuts");
        const double n = number(c, 1, "number of cuts");
        if (n < 2 || n > 200 || n != std::floor(n)) fail(c, 1, "expected a whole number of cuts from 2 to 200");
        cfg.distribution_cuts = static_cast<int>(n);
      } else if (w == "X" || w == "XM") {
        if (c.words.size() < 2) fail(c, 1, "expected at least one position");
        for (std::size_t i = 1; i < c.words.size(); ++i) {
          const double v = number(c, i, w == "X" ? "fraction of L" : "x position (m)");
          if (w == "X" && (v <= 0 || v >= 1)) fail(c, i, "expected a fraction of L strictly between 0 and 1");
          cfg.cuts.push_back({w == "X" ? CutSpec::Kind::Fraction : CutSpec::Kind::Metres, v, c.line});
        }
      } else {
        fail(c, 0, "expected X, XM, Y0 or DIST but found '" + c.words[0] + "'");
      }
    } else if (k == "NAXZ") {
      require_count(c, 1, "the neutral-axis height z (m)");
      cfg.neutral_axis_z = number(c, 0, "neutral-axis z (m)");
    } else if (k == "LFRM") {
      require_count(c, 1, "BODY or EARTH");
      const std::string w = upper(c.words[0]);
      if (w != "BODY" && w != "EARTH") fail(c, 0, "expected BODY or EARTH but found '" + c.words[0] + "'");
      cfg.load_frame_inertial = (w == "EARTH");
    } else if (k == "PMAS") {
      if (c.words.size() != 4 && c.words.size() != 7) fail(c, 0, "expected PMAS m x y z [Ixx Iyy Izz]");
      LumpedMassSpec pm;
      pm.mass = number(c, 0, "mass (kg)");
      if (!(pm.mass > 0)) fail(c, 0, "expected a positive mass");
      pm.position = {number(c, 1, "x (m)"), number(c, 2, "y (m)"), number(c, 3, "z (m)")};
      if (c.words.size() == 7) pm.inertia = {number(c, 4, "Ixx"), number(c, 5, "Iyy"), number(c, 6, "Izz")};
      cfg.lumped_masses.push_back(pm);
    } else if (k == "MDIS") {
      if (c.words.size() != 5 && c.words.size() != 7) fail(c, 0, "expected MDIS x0 x1 mass-per-metre y z [ky kz]");
      MassStripSpec ms;
      ms.x0 = number(c, 0, "x0 (m)");
      ms.x1 = number(c, 1, "x1 (m)");
      if (!(ms.x1 > ms.x0)) fail(c, 1, "expected x1 > x0");
      ms.mass_per_metre = number(c, 2, "mass per metre (kg/m)");
      if (ms.mass_per_metre < 0) fail(c, 2, "expected a non-negative mass per metre");
      ms.y = number(c, 3, "y (m)");
      ms.z = number(c, 4, "z (m)");
      if (c.words.size() == 7) ms.k_y = number(c, 5, "k_y (m)"), ms.k_z = number(c, 6, "k_z (m)");
      cfg.mass_strips.push_back(ms);
    } else if (k == "SEAS") {
      if (c.words.empty())
        fail(c, 0,
             "expected ITTC Hs T1, BRET Hs Tp, JONS Hs Tp [gamma], PM Hs, SS n or OCHI Hs1 Tp1 lambda1 [Hs2 Tp2 "
             "lambda2]");
      SeaStateSpec ss;
      ss.kind = upper(c.words[0]);
      ss.line = c.line;
      if (ss.kind == "ITTC" || ss.kind == "BRET") {
        require_count(c, 3, ss.kind + " Hs period");
        ss.hs = number(c, 1, "Hs (m)");
        ss.period = number(c, 2, ss.kind == "ITTC" ? "mean period T1 (s)" : "peak period Tp (s)");
      } else if (ss.kind == "JONS") {
        if (c.words.size() != 3 && c.words.size() != 4) fail(c, 0, "expected JONS Hs Tp [gamma]");
        ss.hs = number(c, 1, "Hs (m)");
        ss.period = number(c, 2, "peak period Tp (s)");
        if (c.words.size() == 4) ss.gamma = number(c, 3, "peak enhancement gamma");
        if (ss.gamma < 1) fail(c, 3, "expected gamma >= 1");
      } else if (ss.kind == "PM") {
        require_count(c, 2, "PM Hs");
        ss.hs = number(c, 1, "Hs (m)");
      } else if (ss.kind == "SS") {
        require_count(c, 2, "SS and a sea-state number");
        const double n = number(c, 1, "sea-state number");
        if (n < 2 || n > 9 || n != std::floor(n))
          fail(c, 1, "expected a sea-state number from 2 to 9 (0 and 1 have no period)");
        ss.number = static_cast<int>(n);
      } else if (ss.kind == "OCHI") {
        if (c.words.size() < 4 || (c.words.size() - 1) % 3 != 0)
          fail(c, 0, "expected OCHI followed by Hs Tp lambda for each component (e.g. swell and wind sea: 6 numbers)");
        double m0 = 0;
        for (std::size_t i = 1; i + 2 < c.words.size(); i += 3) {
          const int k = static_cast<int>(i);
          const double hs = number(c, k, "component Hs (m)"), tp = number(c, k + 1, "component peak period Tp (s)"),
                       lambda = number(c, k + 2, "component shape lambda");
          if (!(hs > 0)) fail(c, k, "expected a positive component Hs");
          if (!(tp > 0)) fail(c, k + 1, "expected a positive component Tp");
          if (!(lambda > 0)) fail(c, k + 2, "expected a positive shape lambda (1 = Bretschneider)");
          ss.ochi.push_back({hs, tp, lambda});
          m0 += hs * hs / 16;
        }
        ss.hs = 4 * std::sqrt(m0);
      } else {
        fail(c, 0, "expected ITTC, BRET, JONS, PM, SS or OCHI but found '" + c.words[0] + "'");
      }
      if (ss.kind != "SS" && !(ss.hs > 0)) fail(c, 1, "expected a positive Hs");
      if ((ss.kind == "ITTC" || ss.kind == "BRET" || ss.kind == "JONS") && !(ss.period > 0))
        fail(c, 2, "expected a positive period");
      cfg.sea_states.push_back(ss);
    } else if (k == "POIN") {
      require_count(c, 4, "a name and x y z (m)");
      cfg.points.push_back({c.words[0], {number(c, 1, "x (m)"), number(c, 2, "y (m)"), number(c, 3, "z (m)")}});
    } else if (k == "DURA") {
      require_count(c, 1, "the storm duration in hours");
      cfg.duration_hours = number(c, 0, "duration (h)");
      if (!(cfg.duration_hours > 0)) fail(c, 0, "expected a positive duration");
    } else if (k == "SPRD") {
      require_count(c, 1, "the spreading exponent s of cos^2s");
      cfg.spreading_s = number(c, 0, "spreading exponent s");
      if (cfg.spreading_s < 0) fail(c, 0, "expected s >= 0");
    } else if (k == "PVTK") {
      cfg.pressure_vtk_omegas = number_list(c, "frequency (rad/s)");
    } else if (k == "OUTD") {
      require_count(c, 1, "an output folder");
      cfg.output_dir = c.words[0];
      if (cfg.output_dir.is_relative()) cfg.output_dir = dir / cfg.output_dir;
    }
  }
  // Whole-deck checks: what must be there.
  if (cfg.bodies.empty() || cfg.bodies.front().meshes.empty())
    throw InputError(deck.string(), "no MESH card: a deck needs at least one hull mesh");
  for (const auto& b : cfg.bodies)
    if (b.meshes.empty()) throw InputError(deck.string(), "body '" + b.name + "' has no MESH card");
  if (!have_frequencies) throw InputError(deck.string(), "no frequencies: give FREQ, PERD, HRTZ or WLEN");
  if (cfg.headings_deg.empty()) cfg.headings_deg = {180.0};
  if (cfg.frequency_unit == FrequencyUnit::WavelengthOverLength && std::isnan(cfg.reference_length))
    cfg.warnings.push_back("WLEN without LENG: the waterline length of the mesh is used as L");
  return cfg;
}

std::vector<double> frequencies_rad_s(const RunConfig& cfg, double length) {
  std::vector<double> w;
  for (double v : cfg.frequency_values) {
    switch (cfg.frequency_unit) {
      case FrequencyUnit::RadPerSecond:
        w.push_back(v);
        break;
      case FrequencyUnit::Period:
        w.push_back(2 * std::numbers::pi / v);
        break;
      case FrequencyUnit::Hertz:
        w.push_back(2 * std::numbers::pi * v);
        break;
      case FrequencyUnit::WavelengthOverLength: {
        const double k = 2 * std::numbers::pi / (v * length);
        const double t = std::isinf(cfg.depth) ? 1.0 : std::tanh(k * cfg.depth);
        w.push_back(std::sqrt(cfg.g * k * t));  // dispersion relation omega^2 = g k tanh(k h)
        break;
      }
    }
  }
  std::sort(w.begin(), w.end());
  return w;
}

}  // namespace seabem::app
