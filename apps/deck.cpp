// SPDX-License-Identifier: GPL-3.0-or-later
#include "deck.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <ostream>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "wamit_input.hpp"

namespace seabem::app {
namespace {

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// "A, B or C".
std::string join_or(const std::vector<std::string_view>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i)
    s += std::string(i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + std::string(words[i]);
  return s;
}

// ---- located errors and the readers of one word ------------------------------------------------

[[noreturn]] void fail(const RawCard& c, std::size_t word, const std::string& msg) {
  const int col = word < c.columns.size() ? c.columns[word] : c.keyword_column;
  throw InputError(c.file.string(), c.line, col, c.keyword + ": " + msg);
}

double number(const RawCard& c, std::size_t i, const std::string& what) {
  if (i >= c.words.size()) fail(c, i, "expected " + what + " but the line ends");
  const std::string& w = c.words[i];
  // Decimal notation only: std::stod would also read hexadecimal (0x401), "inf" and "nan".
  if (w.find_first_not_of("0123456789+-.eE") != std::string::npos)
    fail(c, i, "expected " + what + " (a decimal number) but found '" + w + "'");
  try {
    std::size_t used = 0;
    const double v = std::stod(w, &used);
    if (used != w.size() || !std::isfinite(v)) throw std::invalid_argument("x");
    return v;
  } catch (const std::exception&) {
    fail(c, i, "expected " + what + " (a number) but found '" + w + "'");
  }
}

/// A number that must be > 0 ("expected a positive <noun>" otherwise).
double positive(const RawCard& c, std::size_t i, const std::string& what, const std::string& noun) {
  const double v = number(c, i, what);
  if (!(v > 0)) fail(c, i, "expected a positive " + noun);
  return v;
}

/// A whole number in [lo, hi]; `range` says so in the error.
int whole_number(const RawCard& c, std::size_t i, const std::string& what, double lo, double hi,
                 const std::string& range) {
  const double n = number(c, i, what);
  if (n < lo || n > hi || n != std::floor(n)) fail(c, i, "expected " + range);
  return static_cast<int>(n);
}

void require_count(const RawCard& c, std::size_t n, const std::string& what) {
  if (c.words.size() != n)
    fail(c, std::min(c.words.size(), n),
         "expected " + what + " (" + std::to_string(n) + " values) but found " + std::to_string(c.words.size()));
}

Eigen::Vector3d vec3(const RawCard& c, std::size_t first, const std::string& what) {
  return {number(c, first, what + " x"), number(c, first + 1, what + " y"), number(c, first + 2, what + " z")};
}

/// words[i] as one of the options (case-insensitive); `expected` describes them in the error
/// (default: the options joined by "or").
template <class T>
T choose(const RawCard& c, std::size_t i, std::span<const std::pair<std::string_view, T>> options,
         std::string expected = {}) {
  const std::string w = upper(c.words[i]);
  std::vector<std::string_view> words;
  for (const auto& [word, value] : options) {
    if (w == word) return value;
    words.push_back(word);
  }
  fail(c, i, "expected " + (expected.empty() ? join_or(words) : expected) + " but found '" + c.words[i] + "'");
}
template <class T>
T choose(const RawCard& c, std::size_t i, std::initializer_list<std::pair<std::string_view, T>> options,
         std::string expected = {}) {
  return choose<T>(c, i, std::span(options.begin(), options.size()), std::move(expected));
}

/// The words of the cards whose modes other outputs name (deck_word).
template <class T>
using Words = std::span<const std::pair<std::string_view, T>>;
constexpr std::pair<std::string_view, RunConfig::SpeedPressure> kPressureWords[] = {
    {"DIRECT", RunConfig::SpeedPressure::Direct}, {"TUCK", RunConfig::SpeedPressure::Tuck}};
constexpr std::pair<std::string_view, RunConfig::SteadyFlow> kFlowWords[] = {
    {"UNIFORM", RunConfig::SteadyFlow::UniformStream}, {"DOUBLEBODY", RunConfig::SteadyFlow::DoubleBody}};
constexpr std::pair<std::string_view, RunConfig::LidMode> kLidWords[] = {
    {"ON", RunConfig::LidMode::On}, {"OFF", RunConfig::LidMode::Off}, {"AUTO", RunConfig::LidMode::Auto}};
constexpr std::pair<std::string_view, RunConfig::Method> kMethWords[] = {{"PANEL", RunConfig::Method::Panel},
                                                                         {"STRIP", RunConfig::Method::Strip}};
constexpr std::pair<std::string_view, RunConfig::OperatorMode> kSolvWords[] = {
    {"AUTO", RunConfig::OperatorMode::Auto},
    {"DENSE", RunConfig::OperatorMode::Dense},
    {"COMPRESSED", RunConfig::OperatorMode::Compressed},
    {"DISTRIBUTED", RunConfig::OperatorMode::Distributed},
    {"HLU", RunConfig::OperatorMode::HierarchicalLu}};

template <class T>
std::string_view word_of(Words<T> words, T value) {
  for (const auto& [word, v] : words)
    if (v == value) return word;
  return "?";
}

/// The most values a list card (FREQ, DIRN, PVTK, ...) may hold, also the largest NFRQ bound.
constexpr int kMaxListValues = 1000000;

std::vector<double> number_list(const RawCard& c, const std::string& what) {
  std::vector<double> v;
  if (upper(c.words[0]) == "RANGE") {
    require_count(c, 4, "RANGE first last step");
    const double a = number(c, 1, "first value"), b = number(c, 2, "last value"), s = number(c, 3, "step");
    if (!(s > 0)) fail(c, 3, "expected a positive step");
    if (b < a) fail(c, 2, "expected last >= first");
    // The count as a double first: (b - a) / s may exceed any integer (RANGE 0.1 1e300 1e-300).
    const double n = std::floor((b - a) / s + 1e-9) + 1;
    if (!(n <= kMaxListValues))
      fail(c, 3,
           fmt::format("expected a step giving at most {} values but RANGE {} {} {} gives {:.3g}", kMaxListValues,
                       c.words[1], c.words[2], c.words[3], n));
    for (int k = 0; k < static_cast<int>(n); ++k) v.push_back(a + k * s);
    return v;
  }
  for (std::size_t i = 0; i < c.words.size(); ++i) v.push_back(number(c, i, what));
  return v;
}

// ---- the deck being built ----------------------------------------------------------------------

struct DeckBuilder {
  RunConfig cfg;
  std::filesystem::path dir;  ///< the deck's folder: relative paths start here
  bool have_frequencies = false;
  std::map<std::string, int> once;  ///< the once-only cards seen (keyword and scope) -> line

  BodySpec& body() {
    if (cfg.bodies.empty()) cfg.bodies.emplace_back();
    return cfg.bodies.back();
  }
  MeshSpec& mesh(const RawCard& c) {
    if (cfg.bodies.empty() || cfg.bodies.back().meshes.empty())
      fail(c, 0, "comes before any MESH card it could apply to");
    return cfg.bodies.back().meshes.back();
  }
  std::filesystem::path path(const std::string& word) const {
    const std::filesystem::path p = word;
    return p.is_relative() ? dir / p : p;
  }
};

// ---- one parser per card (or per family of cards); the word count is already checked ----------

/// JOB is the stem of output files inside OUTD: no folder separators, no "." or "..", nothing empty.
void parse_job(const RawCard& c, DeckBuilder& b) {
  if (c.words.size() != 1)
    fail(c, 1, "expected one name (the output file stem, without blanks) but found " + std::to_string(c.words.size()));
  const std::string& w = c.words[0];
  if (!is_file_stem(w))
    fail(c, 0,
         "expected a file stem (letters, digits, '-', '_', '.'; no folder: the files go into OUTD) but found '" + w +
             "'");
  b.cfg.job = w;
}

void parse_title(const RawCard& c, DeckBuilder& b) {
  std::string t;
  for (const auto& w : c.words) t += (t.empty() ? "" : " ") + w;
  b.cfg.title = t;
}

void parse_body(const RawCard& c, DeckBuilder& b) {
  b.cfg.bodies.emplace_back();
  b.cfg.bodies.back().name = c.words[0];
}

void read_mesh_option(const RawCard& c, std::size_t i, MeshSpec& m) {
  static constexpr std::pair<std::string_view, double> kUnits[] = {
      {"M", 1.0}, {"MM", 1e-3}, {"CM", 1e-2}, {"FT", 0.3048}};
  static constexpr std::string_view kFormats[] = {"AUTO", "GDF", "DAT", "PNL", "STL",
                                                  "OBJ",  "PLY", "OFF", "VTK", "VTP"};
  const std::string w = upper(c.words[i]);
  for (const auto& [unit, scale] : kUnits)
    if (w == unit) {
      m.length_scale = scale;
      return;
    }
  if (std::find(std::begin(kFormats), std::end(kFormats), w) == std::end(kFormats))
    fail(c, i,
         "expected a mesh format (gdf, dat, pnl, stl, obj, ply, off) or a unit (m, mm, cm, ft) but found '" +
             c.words[i] + "'");
  // A format word that contradicts a known extension is an error; with an unknown one it is the format.
  std::string ext = m.file.extension().string();
  if (!ext.empty()) ext = upper(ext.substr(1));
  if (w != "AUTO" && std::find(std::begin(kFormats), std::end(kFormats), ext) != std::end(kFormats) && ext != w)
    fail(c, i,
         "expected the format word to agree with the file's extension ." + m.file.extension().string().substr(1) +
             " but found '" + c.words[i] + "' (give auto, the extension's format, or rename the file)");
  m.format = lower(w);
}

void parse_mesh(const RawCard& c, DeckBuilder& b) {
  MeshSpec m;
  if (c.words[0].empty()) fail(c, 0, "expected a mesh file name but found an empty word");
  m.file = b.path(c.words[0]);
  m.line = c.line;
  for (std::size_t i = 1; i < c.words.size(); ++i) read_mesh_option(c, i, m);
  b.body().meshes.push_back(m);
}

void parse_move(const RawCard& c, DeckBuilder& b) { b.mesh(c).translation = vec3(c, 0, "translation (m)"); }

void parse_rota(const RawCard& c, DeckBuilder& b) {
  b.mesh(c).heel_deg = number(c, 0, "heel (deg)");
  b.mesh(c).trim_deg = number(c, 1, "trim (deg)");
  if (c.words.size() == 3) b.mesh(c).yaw_deg = number(c, 2, "yaw (deg)");
}

void parse_drft(const RawCard& c, DeckBuilder& b) {
  const double d = positive(c, 0, "draft (m)", "draft");
  b.mesh(c).draft = d;
}

void parse_rmsh(const RawCard& c, DeckBuilder& b) {
  b.mesh(c).remesh_size = positive(c, 0, "target panel size (m)", "panel size");
  if (c.words.size() == 2) {
    const double a = number(c, 1, "feature angle (deg)");
    if (!(a > 0 && a < 180)) fail(c, 1, "expected a feature angle between 0 and 180 deg");
    b.mesh(c).remesh_feature_deg = a;
  }
  if (c.words.size() == 3) {
    const double t = number(c, 2, "largest turn between neighbouring panels (deg)");
    if (!(t == 0 || (t >= 2 && t <= 60))) fail(c, 2, "expected a turn of 0 (uniform size) or from 2 to 60 deg");
    b.mesh(c).remesh_max_turn_deg = t;
  }
}

/// MCNV levels [ratio] [tolerance].
void parse_mcnv(const RawCard& c, DeckBuilder& b) {
  MeshConvergenceSpec& m = b.cfg.mesh_convergence;
  m.levels = whole_number(c, 0, "number of mesh levels", 2, 6, "a whole number of mesh levels from 2 to 6");
  if (c.words.size() >= 2) {
    m.ratio = number(c, 1, "ratio of panel sizes between levels");
    if (!(m.ratio >= 1.1 && m.ratio <= 2.5)) fail(c, 1, "expected a ratio of panel sizes from 1.1 to 2.5");
  }
  if (c.words.size() == 3) {
    m.tolerance = number(c, 2, "tolerance (share of each quantity's largest value)");
    if (!(m.tolerance > 0 && m.tolerance < 1)) fail(c, 2, "expected a tolerance between 0 and 1");
  }
}

void parse_zone(const RawCard& c, DeckBuilder& b) {
  b.mesh(c).split_at_waterline = choose<bool>(c, 0, {{"CUT", true}, {"ALL", false}},
                                              "CUT (split at the waterline) or ALL (every panel diffracts)");
}

void parse_symm(const RawCard& c, DeckBuilder& b) {
  static constexpr std::string_view kPlanes[] = {"auto", "none", "xz", "yz", "xz+yz"};
  const std::string& w = c.words[0];
  if (std::find(std::begin(kPlanes), std::end(kPlanes), w) == std::end(kPlanes))
    fail(c, 0,
         "expected " + join_or(std::vector<std::string_view>(std::begin(kPlanes), std::end(kPlanes))) + " but found '" +
             w + "'");
  b.cfg.symmetry = w;
}

/// A number within [lo, hi]: outside, the arithmetic of the run would under- or overflow (DENS 1e-300).
double bounded(const RawCard& c, std::size_t i, const std::string& what, double lo, double hi) {
  const double v = number(c, i, what);
  if (!(v >= lo && v <= hi))
    fail(c, i, fmt::format("expected {} from {:g} to {:g} but found {}", what, lo, hi, c.words[i]));
  return v;
}

void parse_dens(const RawCard& c, DeckBuilder& b) { b.cfg.rho = bounded(c, 0, "a density (kg/m^3)", 1, 1e5); }
void parse_accg(const RawCard& c, DeckBuilder& b) { b.cfg.g = bounded(c, 0, "a gravity (m/s^2)", 0.1, 100); }

void parse_dpth(const RawCard& c, DeckBuilder& b) {
  if (upper(c.words[0]) == "INF") {
    b.cfg.depth = std::numeric_limits<double>::infinity();
    return;
  }
  b.cfg.depth = number(c, 0, "depth (m) or INF");
  if (!(b.cfg.depth > 0)) fail(c, 0, "expected a positive depth or INF");
}

void parse_zlwl(const RawCard& c, DeckBuilder& b) { b.cfg.waterline_z = number(c, 0, "waterline z (m)"); }

void parse_mass(const RawCard& c, DeckBuilder& b) { b.body().mass = positive(c, 0, "mass (kg)", "mass"); }
void parse_cog(const RawCard& c, DeckBuilder& b) {
  b.body().cog = vec3(c, 0, "centre of gravity (m)");
  b.body().cog_line = c.line;
}

void parse_gyra(const RawCard& c, DeckBuilder& b) {
  const Eigen::Vector3d k = vec3(c, 0, "radii of gyration kxx kyy kzz (m)");
  b.body().radii_of_gyration = k;
  b.body().inertia_line = c.line;
  if ((k.array() < 0).any()) fail(c, 0, "expected non-negative radii of gyration");
}

void parse_iner(const RawCard& c, DeckBuilder& b) {
  double v[6];
  for (int i = 0; i < 6; ++i) v[i] = number(c, static_cast<std::size_t>(i), "inertia component");
  Eigen::Matrix3d I;
  I << v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5];
  b.body().inertia = I;
  b.body().inertia_line = c.line;
}

/// FREQ, PERD, HRTZ, WLEN: one of them gives the wave frequencies.
void parse_frequencies(const RawCard& c, DeckBuilder& b) {
  struct Unit {
    std::string_view keyword;
    FrequencyUnit unit;
    const char* what;
  };
  static constexpr Unit kUnits[] = {{"FREQ", FrequencyUnit::RadPerSecond, "frequency (rad/s)"},
                                    {"PERD", FrequencyUnit::Period, "period (s)"},
                                    {"HRTZ", FrequencyUnit::Hertz, "frequency (Hz)"},
                                    {"WLEN", FrequencyUnit::WavelengthOverLength, "wavelength/length ratio"}};
  if (b.have_frequencies) fail(c, 0, "frequencies are already given by an earlier FREQ/PERD/HRTZ/WLEN/WAMI card");
  b.have_frequencies = true;
  const Unit& u =
      *std::find_if(std::begin(kUnits), std::end(kUnits), [&](const Unit& x) { return x.keyword == c.keyword; });
  b.cfg.frequency_values = number_list(c, u.what);
  b.cfg.frequency_unit = u.unit;
  for (std::size_t i = 0; i < b.cfg.frequency_values.size(); ++i)
    if (!(b.cfg.frequency_values[i] > 0))
      fail(c, upper(c.words[0]) == "RANGE" ? 1 : i,
           "expected positive values (a frequency of zero or less cannot be solved)");
}

void parse_leng(const RawCard& c, DeckBuilder& b) { b.cfg.reference_length = positive(c, 0, "length (m)", "length"); }
void parse_dirn(const RawCard& c, DeckBuilder& b) {
  b.cfg.headings_deg = number_list(c, "wave direction (deg)");
  for (std::size_t i = 0; i < b.cfg.headings_deg.size(); ++i)
    if (std::abs(b.cfg.headings_deg[i]) > 360)
      fail(c, upper(c.words[0]) == "RANGE" ? 2 : i, "expected directions from -360 to 360 degrees");
}

void parse_fwds(const RawCard& c, DeckBuilder& b) {
  b.cfg.speed = number(c, 0, "speed");
  if (c.words.size() == 2)
    b.cfg.speed *= choose<double>(
        c, 1, {{"M/S", 1.0}, {"KN", 1852.0 / 3600.0}, {"KNOTS", 1852.0 / 3600.0}, {"KT", 1852.0 / 3600.0}},
        "m/s or kn");
  if (b.cfg.speed < 0) fail(c, 0, "expected a non-negative speed (give the heading by DIRN)");
}

void parse_fsco(const RawCard& c, DeckBuilder& b) {
  using M = RunConfig::SpeedMethod;
  using P = RunConfig::SpeedPressure;
  b.cfg.speed_method = choose<M>(c, 0, {{"PANEL", M::Panel}, {"STF", M::Stf}, {"NONE", M::None}});
  if (c.words.size() < 2) return;
  if (b.cfg.speed_method != M::Panel) fail(c, 1, "expected no second word after " + upper(c.words[0]));
  b.cfg.speed_pressure = choose<P>(c, 1, Words<P>(kPressureWords));
}

void parse_hydr(const RawCard& c, DeckBuilder& b) {
  b.cfg.hydrodynamics_only = choose<bool>(c, 0, {{"ONLY", true}, {"ALL", false}});
}

void parse_mchk(const RawCard& c, DeckBuilder& b) {
  b.cfg.mass_check = choose<bool>(c, 0, {{"ON", true}, {"OFF", false}});
}

void parse_fsfl(const RawCard& c, DeckBuilder& b) {
  using F = RunConfig::SteadyFlow;
  b.cfg.steady_flow = choose<F>(c, 0, Words<F>(kFlowWords));
}

/// A card of TOL value and/or MAX value pairs, either order, each at most once (ENCF, REFN): calls
/// tol(i) or max(i) with the index of the value. `expected` names what the card takes.
void tol_and_max(const RawCard& c, const std::string& expected, const std::function<void(std::size_t)>& tol,
                 const std::function<void(std::size_t)>& max) {
  bool seen_tol = false, seen_max = false;
  for (std::size_t i = 0; i < c.words.size(); i += 2) {
    const std::string w = upper(c.words[i]);
    if (w != "TOL" && w != "MAX") fail(c, i, "expected " + expected + " but found '" + c.words[i] + "'");
    bool& seen = w == "TOL" ? seen_tol : seen_max;
    if (seen) fail(c, i, "expected " + w + " at most once on the card");
    if (i + 1 >= c.words.size()) fail(c, i, "expected a value after " + w + " but the line ends");
    seen = true;
    (w == "TOL" ? tol : max)(i + 1);
  }
}

/// ENCF TOL tol, ENCF MAX n, or both on one card (either order).
void parse_encf(const RawCard& c, DeckBuilder& b) {
  tol_and_max(
      c, "TOL or MAX",
      [&](std::size_t i) {
        b.cfg.encounter_tolerance = number(c, i, "relative tolerance");
        if (!(b.cfg.encounter_tolerance > 0 && b.cfg.encounter_tolerance < 0.5))
          fail(c, i, "expected a relative tolerance greater than 0 and less than 0.5");
      },
      [&](std::size_t i) {
        b.cfg.encounter_max =
            whole_number(c, i, "largest number of encounter frequencies", 1, std::numeric_limits<int>::max(),
                         "a positive whole number of encounter frequencies");
      });
}

/// REFN OFF, REFN ON, or MAX n and/or TOL t (either order; switches it on).
void parse_refn(const RawCard& c, DeckBuilder& b) {
  RefinementSpec& r = b.cfg.refinement;
  const std::string first = upper(c.words[0]);
  if (first == "OFF" || first == "ON") {
    if (c.words.size() > 1) fail(c, 1, "expected nothing after " + first);
    r.on = first == "ON";
    return;
  }
  tol_and_max(
      c, "ON, OFF, TOL or MAX",
      [&](std::size_t i) {
        r.tolerance = number(c, i, "relative tolerance");
        if (!(r.tolerance > 0 && r.tolerance < 1)) fail(c, i, "expected a relative tolerance between 0 and 1");
      },
      [&](std::size_t i) {
        r.max_added = whole_number(c, i, "largest number of added frequencies", 0, 10000,
                                   "a whole number of added frequencies from 0 to 10000");
      });
  r.on = true;
}

void parse_ilid(const RawCard& c, DeckBuilder& b) {
  using L = RunConfig::LidMode;
  b.cfg.lid = choose<L>(c, 0, Words<L>(kLidWords));
}

void parse_meth(const RawCard& c, DeckBuilder& b) {
  using M = RunConfig::Method;
  b.cfg.method = choose<M>(c, 0, Words<M>(kMethWords));
  if (c.words.size() < 2) return;
  if (b.cfg.method != M::Strip || upper(c.words[1]) != "LEWIS")
    fail(c, 1, "expected nothing, or LEWIS after STRIP (Lewis-form sections)");
  b.cfg.strip_lewis = true;
}

/// PNLA a1 a2 ... [STEPS n].
void parse_pnla(const RawCard& c, DeckBuilder& b) {
  std::size_t n = c.words.size();
  if (n >= 2 && upper(c.words[n - 2]) == "STEPS") {
    b.cfg.pseudo_nonlinear_steps = whole_number(c, n - 1, "phase steps", 4, 360, "phase steps from 4 to 360");
    n -= 2;
  }
  if (n == 0) fail(c, 0, "expected wave amplitudes (m) before STEPS");
  for (std::size_t i = 0; i < n; ++i)
    b.cfg.pseudo_nonlinear_amplitudes.push_back(positive(c, i, "wave amplitude (m)", "amplitude"));
}

/// SOLV AUTO, DENSE, COMPRESSED, DISTRIBUTED or HLU [tolerance].
void parse_solv(const RawCard& c, DeckBuilder& b) {
  using O = RunConfig::OperatorMode;
  b.cfg.operator_mode = choose<O>(c, 0, Words<O>(kSolvWords));
  if (c.words.size() < 2) return;
  if (b.cfg.operator_mode == O::Dense)
    fail(c, 1, "expected nothing after DENSE (a tolerance is for COMPRESSED, DISTRIBUTED, HLU or AUTO)");
  const double t = number(c, 1, "compression tolerance");
  if (!(t >= 1e-12 && t <= 1e-2)) fail(c, 1, "expected a relative compression tolerance from 1e-12 to 1e-2");
  b.cfg.compression_tolerance = t;
}

void parse_lims(const RawCard& c, DeckBuilder& b) {
  using Limits = std::pair<bool, bool>;  // omega -> 0, omega -> inf
  const auto [zero, inf] = choose<Limits>(
      c, 0, {{"BOTH", {true, true}}, {"ZERO", {true, false}}, {"INF", {false, true}}, {"NONE", {false, false}}});
  b.cfg.zero_frequency_limit = zero;
  b.cfg.infinite_frequency_limit = inf;
}

int dof(const RawCard& c, std::size_t i, const std::string& what) {
  return whole_number(c, i, what, 1, 6, "a DOF number 1..6") - 1;
}

/// FIDP / FISK values: "i j value" (1-based DOFs) or the six diagonal values.
void read_extra_matrix(const RawCard& c, Eigen::Matrix<double, 6, 6>& M, const std::string& alternatives) {
  if (c.words.size() == 3) {
    const int i = dof(c, 0, "row DOF 1..6"), j = dof(c, 1, "column DOF 1..6");
    M(i, j) = number(c, 2, "value (SI)");
  } else if (c.words.size() == 6) {
    for (int i = 0; i < 6; ++i) M(i, i) = number(c, static_cast<std::size_t>(i), "diagonal value (SI)");
  } else {
    fail(c, 0, "expected 'i j value', six diagonal values" + alternatives);
  }
}

void parse_fidp(const RawCard& c, DeckBuilder& b) {
  BodySpec& body = b.body();
  if (upper(c.words[0]) == "QROLL") {
    require_count(c, 2, "QROLL b2 (N m s^2/rad^2)");
    body.quadratic_roll_damping = number(c, 1, "quadratic roll damping b2 (N m s^2/rad^2)");
    if (body.quadratic_roll_damping < 0) fail(c, 1, "expected a quadratic roll damping >= 0");
    return;
  }
  if (upper(c.words[0]) != "ROLL") return read_extra_matrix(c, body.extra_damping, ", 'ROLL fraction' or 'QROLL b2'");
  require_count(c, 2, "ROLL fraction-of-critical");
  body.roll_damping_fraction = number(c, 1, "fraction of critical roll damping");
  if (body.roll_damping_fraction < 0 || body.roll_damping_fraction >= 1) fail(c, 1, "expected a fraction in [0, 1)");
}

void parse_fisk(const RawCard& c, DeckBuilder& b) { read_extra_matrix(c, b.body().extra_stiffness, ""); }
void parse_fixd(const RawCard&, DeckBuilder& b) { b.body().fixed = true; }

void read_cut_positions(const RawCard& c, DeckBuilder& b, bool fractions) {
  if (c.words.size() < 2) fail(c, 1, "expected at least one position");
  for (std::size_t i = 1; i < c.words.size(); ++i) {
    const double v = number(c, i, fractions ? "fraction of L" : "x position (m)");
    if (fractions && (v <= 0 || v >= 1)) fail(c, i, "expected a fraction of L strictly between 0 and 1");
    b.cfg.cuts.push_back({fractions ? CutSpec::Kind::Fraction : CutSpec::Kind::Metres, v, c.line});
  }
}

void parse_cuts(const RawCard& c, DeckBuilder& b) {
  const std::string w = upper(c.words[0]);
  if (w == "Y0") {
    require_count(c, 1, "Y0 alone");
    b.cfg.cuts.push_back({CutSpec::Kind::Centreplane, 0.0, c.line});
  } else if (w == "DIST") {
    require_count(c, 2, "DIST and a number of cuts");
    b.cfg.distribution_cuts = whole_number(c, 1, "number of cuts", 2, 200, "a whole number of cuts from 2 to 200");
  } else if (w == "X" || w == "XM") {
    read_cut_positions(c, b, w == "X");
  } else {
    fail(c, 0, "expected X, XM, Y0 or DIST but found '" + c.words[0] + "'");
  }
}

void parse_naxz(const RawCard& c, DeckBuilder& b) { b.cfg.neutral_axis_z = number(c, 0, "neutral-axis z (m)"); }

void parse_lfrm(const RawCard& c, DeckBuilder& b) {
  b.cfg.load_frame_inertial = choose<bool>(c, 0, {{"BODY", false}, {"EARTH", true}});
}

void parse_pmas(const RawCard& c, DeckBuilder& b) {
  if (c.words.size() != 4 && c.words.size() != 7) fail(c, 0, "expected PMAS m x y z [Ixx Iyy Izz]");
  LumpedMassSpec pm;
  pm.mass = positive(c, 0, "mass (kg)", "mass");
  pm.position = {number(c, 1, "x (m)"), number(c, 2, "y (m)"), number(c, 3, "z (m)")};
  if (c.words.size() == 7) pm.inertia = {number(c, 4, "Ixx"), number(c, 5, "Iyy"), number(c, 6, "Izz")};
  b.cfg.lumped_masses.push_back(pm);
}

void parse_mdis(const RawCard& c, DeckBuilder& b) {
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
  b.cfg.mass_strips.push_back(ms);
}

// SEAS: one reader per spectrum kind (the words after the kind).

void read_seas_hs_period(const RawCard& c, SeaStateSpec& ss) {
  require_count(c, 3, ss.kind + " Hs period");
  ss.hs = number(c, 1, "Hs (m)");
  ss.period = number(c, 2, ss.kind == "ITTC" ? "mean period T1 (s)" : "peak period Tp (s)");
}

void read_seas_jonswap(const RawCard& c, SeaStateSpec& ss) {
  if (c.words.size() != 3 && c.words.size() != 4) fail(c, 0, "expected JONS Hs Tp [gamma]");
  ss.hs = number(c, 1, "Hs (m)");
  ss.period = number(c, 2, "peak period Tp (s)");
  if (c.words.size() == 4) ss.gamma = number(c, 3, "peak enhancement gamma");
  if (ss.gamma < 1) fail(c, 3, "expected gamma >= 1");
}

void read_seas_pm(const RawCard& c, SeaStateSpec& ss) {
  require_count(c, 2, "PM Hs");
  ss.hs = number(c, 1, "Hs (m)");
}

void read_seas_number(const RawCard& c, SeaStateSpec& ss) {
  require_count(c, 2, "SS and a sea-state number");
  ss.number = whole_number(c, 1, "sea-state number", 2, 9, "a sea-state number from 2 to 9 (0 and 1 have no period)");
}

void read_seas_ochi(const RawCard& c, SeaStateSpec& ss) {
  if (c.words.size() < 4 || (c.words.size() - 1) % 3 != 0)
    fail(c, 0, "expected OCHI followed by Hs Tp lambda for each component (e.g. swell and wind sea: 6 numbers)");
  double m0 = 0;
  for (std::size_t i = 1; i + 2 < c.words.size(); i += 3) {
    const double hs = number(c, i, "component Hs (m)"), tp = number(c, i + 1, "component peak period Tp (s)"),
                 lambda = number(c, i + 2, "component shape lambda");
    if (!(hs > 0)) fail(c, i, "expected a positive component Hs");
    if (!(tp > 0)) fail(c, i + 1, "expected a positive component Tp");
    if (!(lambda > 0)) fail(c, i + 2, "expected a positive shape lambda (1 = Bretschneider)");
    ss.ochi.push_back({hs, tp, lambda});
    m0 += hs * hs / 16;
  }
  ss.hs = 4 * std::sqrt(m0);
}

void parse_seas(const RawCard& c, DeckBuilder& b) {
  using Reader = void (*)(const RawCard&, SeaStateSpec&);
  static constexpr std::pair<std::string_view, Reader> kKinds[] = {
      {"ITTC", read_seas_hs_period}, {"BRET", read_seas_hs_period}, {"JONS", read_seas_jonswap},
      {"PM", read_seas_pm},          {"SS", read_seas_number},      {"OCHI", read_seas_ochi}};
  SeaStateSpec ss;
  ss.kind = upper(c.words[0]);
  ss.line = c.line;
  const auto* kind =
      std::find_if(std::begin(kKinds), std::end(kKinds), [&](const auto& k) { return k.first == ss.kind; });
  if (kind == std::end(kKinds)) {
    std::vector<std::string_view> names;
    for (const auto& k : kKinds) names.push_back(k.first);
    fail(c, 0, "expected " + join_or(names) + " but found '" + c.words[0] + "'");
  }
  kind->second(c, ss);
  if (ss.kind != "SS" && !(ss.hs > 0)) fail(c, 1, "expected a positive Hs");
  if ((ss.kind == "ITTC" || ss.kind == "BRET" || ss.kind == "JONS") && !(ss.period > 0))
    fail(c, 2, "expected a positive period");
  b.cfg.sea_states.push_back(ss);
}

void parse_poin(const RawCard& c, DeckBuilder& b) { b.cfg.points.push_back({c.words[0], vec3(c, 1, "point")}); }

void parse_dura(const RawCard& c, DeckBuilder& b) { b.cfg.duration_hours = positive(c, 0, "duration (h)", "duration"); }

void parse_sprd(const RawCard& c, DeckBuilder& b) {
  b.cfg.spreading_s = number(c, 0, "spreading exponent s");
  if (b.cfg.spreading_s < 0) fail(c, 0, "expected s >= 0");
}

/// REFP x y z [yaw] or REFP COG: the reporting point (and axes) of the current body.
void parse_refp(const RawCard& c, DeckBuilder& b) {
  BodySpec& body = b.body();
  if (upper(c.words[0]) == "COG") {
    if (c.words.size() != 1) fail(c, 1, "expected nothing after COG");
    body.reference_point.reset();
    body.reference_yaw_deg = 0;
    return;
  }
  if (c.words.size() < 3) fail(c, c.words.size(), "expected x y z [yaw] or COG");
  body.reference_point = vec3(c, 0, "reference point");
  body.reference_yaw_deg = c.words.size() == 4 ? number(c, 3, "axes yaw (deg)") : 0.0;
}

void parse_ulen(const RawCard& c, DeckBuilder& b) { b.cfg.wamit_ulen = positive(c, 0, "ULEN (m)", "length"); }

/// WAMI file.pot: the WAMIT run's bodies, environment, periods and headings (apps/wamit_input.hpp);
/// the cards after it may change them.
void parse_wami(const RawCard& c, DeckBuilder& b) {
  if (!b.cfg.bodies.empty()) fail(c, 0, "must come before any BODY or MESH card (it defines the bodies)");
  if (b.have_frequencies) fail(c, 0, "must come before FREQ/PERD/HRTZ/WLEN (it gives the periods)");
  RunConfig w;
  try {
    w = read_wamit_run(b.path(c.words[0]));
  } catch (const InputError& e) {  // the WAMIT file's own place, after the deck's line of the card
    fail(c, 0, std::string("reading ") + c.words[0] + ": " + e.what());
  }
  RunConfig& cfg = b.cfg;
  cfg.bodies = std::move(w.bodies);
  cfg.rho = w.rho;
  cfg.g = w.g;
  cfg.depth = w.depth;
  cfg.frequency_values = std::move(w.frequency_values);
  cfg.frequency_unit = w.frequency_unit;
  cfg.headings_deg = std::move(w.headings_deg);
  cfg.lid = w.lid;
  cfg.wamit_ulen = w.wamit_ulen;
  cfg.hydrodynamics_only = cfg.hydrodynamics_only || w.hydrodynamics_only;
  cfg.zero_frequency_limit = w.zero_frequency_limit;
  cfg.infinite_frequency_limit = w.infinite_frequency_limit;
  cfg.coupling_damping = std::move(w.coupling_damping);
  cfg.coupling_stiffness = std::move(w.coupling_stiffness);
  if (cfg.job == RunConfig{}.job) cfg.job = w.job;
  if (cfg.title.empty()) cfg.title = w.title;
  cfg.warnings.insert(cfg.warnings.end(), w.warnings.begin(), w.warnings.end());
  b.have_frequencies = true;
}

void parse_pvtk(const RawCard& c, DeckBuilder& b) { b.cfg.pressure_vtk_omegas = number_list(c, "frequency (rad/s)"); }
void parse_outd(const RawCard& c, DeckBuilder& b) {
  if (c.words[0].find_first_not_of(" \t") == std::string::npos)
    fail(c, 0, "expected a folder name but found an empty one (the output would land among the inputs)");
  b.cfg.output_dir = b.path(c.words[0]);
}

void parse_nfrq(const RawCard& c, DeckBuilder& b) {
  b.cfg.max_frequencies = whole_number(c, 0, "largest number of frequencies", 1, kMaxListValues,
                                       fmt::format("a whole number of frequencies from 1 to {}", kMaxListValues));
}
void parse_end(const RawCard&, DeckBuilder&) {}  // read_deck_cards stops at END

// ---- the card table: keyword, word count, parser, help (docs/deck.md lists the same) ---------

using CardParser = void (*)(const RawCard&, DeckBuilder&);

/// How often a card may stand in a deck: once (a second DENS is an error naming both lines), once per
/// body (MASS, COG, GYRA or INER), once per MESH card (MOVE, ROTA, DRFT, ZONE), or any number of times
/// (cards that add an item: BODY, MESH, CUTS, SEAS, ...).
enum class Repeat { OncePerDeck, OncePerBody, OncePerMesh, Many };

struct CardRow {
  CardHelp help;
  CardParser parse;
  Repeat repeat = Repeat::OncePerDeck;
};

constexpr int kAny = kNoWordLimit;

/// The card table: one row per card, in the order docs/deck.md lists them.
constexpr CardRow kCardTable[] = {
    {{"JOB", 1, kAny, "name", "job name (output file stem)", "JOB usvcat"}, parse_job},
    {{"TITL", 0, kAny, "text", "title for reports", "TITL USV catamaran"}, parse_title},
    {{"BODY", 1, 1, "name", "starts a new body (several bodies are coupled hydrodynamically); cards below apply to it",
      "BODY barge"},
     parse_body,
     Repeat::Many},
    {{"MESH", 1, 3, "file [format] [unit]",
      "hull mesh; format auto gdf dat pnl stl obj ply off vtk vtp (default auto: by extension); unit m mm cm ft "
      "(default m)",
      "MESH hull.stl mm"},
     parse_mesh,
     Repeat::Many},
    {{"MOVE", 3, 3, "dx dy dz", "translate the preceding mesh (m)", "MOVE -5.6 0 -0.65"},
     parse_move,
     Repeat::OncePerMesh},
    {{"ROTA", 2, 3, "heel trim [yaw]",
      "rotate the preceding mesh, degrees: heel about x (positive starboard down), then trim about y (positive bow "
      "down), then yaw about z (positive bow to port; WAMIT's PHIBODY)",
      "ROTA 0 0.5, ROTA 0 0 90"},
     parse_rota,
     Repeat::OncePerMesh},
    {{"DRFT", 1, 1, "T", "shift the preceding mesh vertically so that its keel is at z = -T (m)", "DRFT 0.65"},
     parse_drft,
     Repeat::OncePerMesh},
    {{"RMSH", 1, 3, "h [angle] [turn]",
      "remesh the preceding mesh to panels of about h m before anything else (CGAL isotropic remeshing: sharp edges "
      "above angle deg, default 30, and the waterline kept; docs/meshing.md); turn > 0: smaller panels where the hull "
      "is curved, down to h/8, so that neighbouring panels turn by about turn deg at most (default 0: uniform)",
      "RMSH 0.25, RMSH 0.5 30 15"},
     parse_rmsh,
     Repeat::OncePerMesh},
    {{"ZONE", 1, 1, "CUT or ALL",
      "CUT (default): split the preceding mesh at z = 0 into diffracting / non-diffracting zones; ALL: every panel "
      "diffracts",
      "ZONE CUT"},
     parse_zone,
     Repeat::OncePerMesh},
    {{"SYMM", 1, 1, "auto, none, xz, yz or xz+yz",
      "planes of symmetry to exploit (lower case): auto (default) = detected from the mesh, none, xz (the plane "
      "y = 0), yz (the plane x = 0), xz+yz (both)",
      "SYMM xz"},
     parse_symm},
    {{"DENS", 1, 1, "rho", "water density, kg/m^3 (default 1025)", "DENS 1025"}, parse_dens},
    {{"ACCG", 1, 1, "g", "gravity, m/s^2 (default 9.81)", "ACCG 9.80665"}, parse_accg},
    {{"DPTH", 1, 1, "h or INF", "water depth, m (default INF)", "DPTH 20"}, parse_dpth},
    {{"ZLWL", 1, 1, "z", "waterline height in the mesh's frame before the transform (m)", "ZLWL 0"}, parse_zlwl},
    {{"MASS", 1, 1, "m", "body mass, kg (default: displaced mass)", "MASS 16062"}, parse_mass, Repeat::OncePerBody},
    {{"COG", 3, 3, "x y z", "centre of gravity, m", "COG 5.6 0 0.45"}, parse_cog, Repeat::OncePerBody},
    {{"GYRA", 3, 3, "kxx kyy kzz", "radii of gyration about the CoG, m", "GYRA 1.68 2.98 2.98"},
     parse_gyra,
     Repeat::OncePerBody},
    {{"INER", 6, 6, "Ixx Ixy Ixz Iyy Iyz Izz", "inertia tensor about the CoG, kg m^2 (alternative to GYRA)",
      "INER 4.5e4 0 0 1.4e5 0 1.4e5"},
     parse_iner,
     Repeat::OncePerBody},
    {{"REFP", 1, 4, "x y z [yaw] or COG",
      "the body's reference point (m): added mass, damping, excitation, C, M and the RAO rotations are reported about "
      "it, with the DOF axes turned by yaw degrees about z (WAMIT's body axes); COG (default) = about the CoG, global "
      "axes; a WAMI run's default is each body's origin XBODY, PHIBODY",
      "REFP 0 0 0, REFP 5 0 0 90"},
     parse_refp,
     Repeat::OncePerBody},
    {{"FREQ", 1, kAny, "w1 w2 ... or RANGE a b step", "wave frequencies, rad/s (one of FREQ, PERD, HRTZ, WLEN)",
      "FREQ RANGE 0.2 3.0 0.1"},
     parse_frequencies,
     Repeat::Many},
    {{"PERD", 1, kAny, "T1 T2 ... or RANGE a b step", "wave periods, s (instead of FREQ)", "PERD 4 6 8 10"},
     parse_frequencies,
     Repeat::Many},
    {{"HRTZ", 1, kAny, "f1 f2 ... or RANGE a b step", "wave frequencies, Hz (instead of FREQ)", "HRTZ 0.1 0.2"},
     parse_frequencies,
     Repeat::Many},
    {{"WLEN", 1, kAny, "r1 r2 ... or RANGE a b step",
      "wavelength over ship length lambda/L (instead of FREQ); omega from the dispersion relation at the deck's "
      "depth",
      "WLEN RANGE 0.4 2.0 0.1"},
     parse_frequencies,
     Repeat::Many},
    {{"LENG", 1, 1, "L", "the length L used by WLEN and nondimensional outputs (default: waterline length)",
      "LENG 11.91"},
     parse_leng},
    {{"DIRN", 1, kAny, "b1 b2 ... or RANGE a b step",
      "wave directions (direction of propagation), degrees: 0 = along +x (following seas), 90 = towards +y (beam "
      "seas from starboard), 180 = head seas (default 180)",
      "DIRN 90 120 150 180"},
     parse_dirn},
    {{"FWDS", 1, 2, "U [m/s or kn]", "forward speed along +x (default 0)", "FWDS 3 kn"}, parse_fwds},
    {{"FSCO", 1, 2, "PANEL [DIRECT or TUCK], STF or NONE",
      "how forward speed enters (docs/motions.md): PANEL (default) = the speed terms inside the panel solve at the "
      "encounter frequencies, with the convective pressure integrated over the panels (DIRECT, default) or moved onto "
      "the m-terms by Tuck's theorem (TUCK); STF = zero-speed coefficients at |omega_e| with the "
      "Salvesen-Tuck-Faltinsen (1970) "
      "corrections of added mass, damping and diffraction excitation; NONE = zero-speed coefficients at |omega_e| "
      "only",
      "FSCO STF"},
     parse_fsco},
    {{"HYDR", 1, 1, "ONLY or ALL",
      "ONLY: hydrodynamic coefficients, excitation and the database files only, no motions, loads or statistics "
      "(e.g. a placeholder mass); ALL (default): the whole run",
      "HYDR ONLY"},
     parse_hydr},
    {{"MCHK", 1, 1, "ON or OFF",
      "mass against displacement: ON (default) stops the motions when MASS is more than 10 % from rho V (the "
      "coefficients are still written); OFF solves them with the given mass (an intended mass)",
      "MCHK OFF"},
     parse_mchk},
    {{"FSFL", 1, 1, "UNIFORM or DOUBLEBODY",
      "the steady flow used by FSCO PANEL's m-terms and pressure: UNIFORM = the uniform stream -U e_x (default), "
      "DOUBLEBODY = the double-body flow about the hull",
      "FSFL DOUBLEBODY"},
     parse_fsfl},
    {{"ENCF", 2, 4, "TOL tol and/or MAX n",
      "merging of encounter frequencies: distinct |omega_e| within the relative tolerance tol are solved once "
      "(0 < tol < 0.5, default 1e-6); at most n encounter frequencies are solved (a positive whole number; default: "
      "no bound; with a bound the tolerance is widened until the count fits)",
      "ENCF TOL 1e-4 MAX 40"},
     parse_encf},
    {{"MCNV", 1, 3, "levels [ratio] [tolerance]",
      "mesh convergence study (docs/meshing.md): every mesh needs RMSH h; the run's meshes are the finest of levels "
      "(2 to 6) remeshed from the same input at h, h ratio, h ratio^2, ... (default ratio 1.4142: half the panels per "
      "level); mesh_convergence.csv gives the coefficients, excitation and RAOs extrapolated to h -> 0 with the finest "
      "mesh's estimated error and the uncertainty, and a quantity whose estimated error exceeds tolerance (default "
      "0.01) of its largest value gets a warning",
      "MCNV 3"},
     parse_mcnv},
    {{"REFN", 1, 4, "ON, OFF, or MAX n and/or TOL t",
      "resonance refinement after the solve (docs/motions.md): wave frequencies are added where an RAO or load has a "
      "peak narrower than the spacing or a natural frequency lies between solved frequencies, until the significant "
      "amplitudes and peaks change by less than t between rounds (default 0.005) or n frequencies are added (default "
      "24); OFF: the deck's frequencies only; MAX or TOL switch it on. Default: ON in a deck with SEAS, else OFF",
      "REFN MAX 40 TOL 0.005"},
     parse_refn},
    {{"ILID", 1, 1, "ON, OFF or AUTO",
      "irregular-frequency removal lid: AUTO (default) = on when the highest (encounter) frequency reaches the "
      "first irregular frequency estimated from the waterplane, else off; ON; OFF",
      "ILID ON"},
     parse_ilid},
    {{"METH", 1, 2, "PANEL, STRIP or STRIP LEWIS",
      "the hydrodynamic method: PANEL (default) = the 3-D panel method; STRIP = strip theory (docs/strip.md: one "
      "body, deep water or finite depth; the run writes its RAOs, loads and statistics into OUTD/strip/, as seabem "
      "strip does); STRIP LEWIS = strip theory on each section's Lewis form (its breadth, draft and area)",
      "METH STRIP"},
     parse_meth},
    {{"PNLA", 1, kAny, "a1 a2 ... [STEPS n]",
      "pseudo-nonlinear strip theory (with METH STRIP or seabem strip, docs/strip.md; a panel run leaves it out "
      "with a warning): heave and pitch in the "
      "head and following seas of DIRN (0 and 180 deg) at each wave amplitude a (m), the sections on the "
      "instantaneous waterline, n phase steps per encounter period (default 12); OUTD/strip/pseudo_nonlinear.csv",
      "PNLA 0.1 0.25 0.5"},
     parse_pnla},
    {{"SOLV", 1, 2, "AUTO, DENSE, COMPRESSED, DISTRIBUTED or HLU [tolerance]",
      "how the influence operators are stored and solved: DENSE = full matrices and LU (memory 40 N^2/m bytes, "
      "time N^3), COMPRESSED = H-matrices (ACA to the tolerance, default 1e-6) and GMRES with a sparse near-field "
      "LU (UMFPACK), memory and time about N^1.3; DISTRIBUTED = COMPRESSED with each frequency shared out over "
      "the MPI ranks of mpirun -np P seabem run (PETSc GMRES, MUMPS near-field LU; memory per rank about 1/P); "
      "HLU = H-matrices solved directly by hmat-oss's H-LU instead of GMRES (one thread, time about N^2: for "
      "systems GMRES does not converge on); AUTO (default) = COMPRESSED from 5000 unknowns per symmetry class",
      "SOLV COMPRESSED 1e-6"},
     parse_solv},
    {{"LIMS", 1, 1, "BOTH, ZERO, INF or NONE",
      "which added-mass limits the run computes: BOTH (default) = omega -> 0 and omega -> infinity, ZERO = "
      "omega -> 0 only, INF = omega -> infinity only, NONE = neither",
      "LIMS INF"},
     parse_lims},
    {{"FIDP", 2, 6, "i j value, or 6 diagonal values, or ROLL fraction, or QROLL b2",
      "additional frequency-independent damping (SI), DOFs 1..6; ROLL: a fraction of the critical roll damping; "
      "QROLL: quadratic roll damping b2 (N m s^2/rad^2), linearised per sea state for the statistics",
      "FIDP ROLL 0.05"},
     parse_fidp,
     Repeat::Many},
    {{"FISK", 3, 6, "i j value, or 6 diagonal values", "additional stiffness (SI), DOFs 1..6", "FISK 1 1 2.0e4"},
     parse_fisk,
     Repeat::Many},
    {{"FIXD", 0, 0, "none",
      "the current body is held fixed (e.g. a quay, a breakwater, a moored platform taken as rigid): no motion "
      "DOFs, its RAOs are zero; it still diffracts and radiates in the coupled solve, so the free bodies feel it "
      "(docs/motions.md)",
      "FIXD"},
     parse_fixd,
     Repeat::OncePerBody},
    {{"CUTS", 1, kAny, "X f1 f2 ... / XM x1 x2 ... / Y0 / DIST n",
      "load cuts (docs/loads.md): transverse cuts at fractions of L from the aft end of the waterline, or at x in "
      "metres (mesh frame after MOVE/ROTA), the catamaran centreplane y = 0, or n evenly spaced transverse cuts "
      "(2 to 200) for load distributions",
      "CUTS X 0.25 0.5 0.75"},
     parse_cuts,
     Repeat::Many},
    {{"NAXZ", 1, 1, "z", "height of the neutral axis: the moment points' z (m, default 0 = waterline)", "NAXZ 0.3"},
     parse_naxz},
    {{"LFRM", 1, 1, "BODY or EARTH", "axes of the sectional loads: body-fixed (default) or earth-fixed", "LFRM BODY"},
     parse_lfrm},
    {{"PMAS", 4, 7, "m x y z [Ixx Iyy Izz]",
      "a lumped mass item of the first body's mass distribution for loads (own inertia about its CoG)",
      "PMAS 2000 3.0 0 0.8"},
     parse_pmas,
     Repeat::Many},
    {{"MDIS", 5, 7, "x0 x1 m' y z [ky kz]",
      "a strip of distributed mass (kg/m) from x0 to x1 with section CoG (y, z) and section radii of gyration",
      "MDIS 0 11.91 1348 2.25 0.45"},
     parse_mdis,
     Repeat::Many},
    {{"SEAS", 1, kAny,
      "ITTC Hs T1 / BRET Hs Tp / JONS Hs Tp [gamma] / PM Hs / SS n / OCHI Hs1 Tp1 lambda1 [Hs2 Tp2 lambda2 ...]",
      "a sea state for the statistics (docs/spectra.md; SS n: sea-state number 2 to 9; OCHI = Ochi-Hubble "
      "components, e.g. swell + wind sea)",
      "SEAS SS 3, SEAS OCHI 1.2 13 3 1.6 7 1.5"},
     parse_seas,
     Repeat::Many},
    {{"POIN", 4, 4, "name x y z", "a point where motions, velocities and accelerations are reported",
      "POIN bridge 9.0 0 2.5"},
     parse_poin,
     Repeat::Many},
    {{"DURA", 1, 1, "hours", "duration for the most probable maximum (default 3 h)", "DURA 3"}, parse_dura},
    {{"SPRD", 1, 1, "s", "short-crested seas with cos^2s spreading (0 = long-crested, default)", "SPRD 2"}, parse_sprd},
    {{"PVTK", 1, kAny, "w1 w2 ... or RANGE a b step",
      "write the panel pressures (incident, diffraction, radiation, total, hydrostatic) of the solved frequencies "
      "nearest to these (rad/s), every heading, as VTK for ParaView",
      "PVTK 1.0 2.0"},
     parse_pvtk},
    {{"NFRQ", 1, 1, "n",
      "the largest number of distinct wave frequencies the deck may give (default 1000, at most 1000000): a guard "
      "against a mistyped RANGE step",
      "NFRQ 5000"},
     parse_nfrq},
    {{"WAMI", 1, 1, "file.pot",
      "read a WAMIT v7 run (docs/wamit_input.md): the .pot and its .frc, .gdf, config.wam / .cfg and fnames.wam give "
      "the bodies, XBODY / PHIBODY, depth, IRR, periods, headings, mass, external matrices and ULEN; first card of the "
      "deck (after JOB, TITL); later cards may change what it set",
      "WAMI model.pot"},
     parse_wami},
    {{"ULEN", 1, 1, "L", "length scale L (m) of the WAMIT files' nondimensional values (default 1; WAMI: the .gdf's)",
      "ULEN 10"},
     parse_ulen},
    {{"OUTD", 1, 1, "folder", "output folder (default: <deck stem>_out beside the deck)", "OUTD results"}, parse_outd},
    {{"END", 0, kAny, "", "end of the deck: the lines after it are not read", "END"}, parse_end, Repeat::Many},
};

const CardRow* find_card(const std::string& keyword) {
  for (const CardRow& row : kCardTable)
    if (row.help.keyword == keyword) return &row;
  return nullptr;
}

/// "3 values", "at least 1 value", "2 to 6 values".
std::string word_count_text(int min, int max) {
  const auto values = [](int n) { return std::to_string(n) + (n == 1 ? " value" : " values"); };
  if (max == kNoWordLimit) return "at least " + values(min);
  if (min == max) return values(min);
  return std::to_string(min) + " to " + values(max);
}

void check_word_count(const RawCard& c, const CardHelp& h) {
  const auto n = static_cast<int>(c.words.size());
  if (n >= h.min_words && (h.max_words == kNoWordLimit || n <= h.max_words)) return;
  const int at = n < h.min_words ? n : h.max_words;  // the first extra word, or the end of the line
  fail(c, static_cast<std::size_t>(at),
       "expected " + std::string(h.values) + " (" + word_count_text(h.min_words, h.max_words) + ") but found " +
           std::to_string(n) + "; e.g. " + std::string(h.example));
}

// ---- tokenising ------------------------------------------------------------------------------

/// The words of one line (comment removed), keyword first; nothing for a blank or comment line.
std::optional<RawCard> tokenise(std::string line, int lineno, const std::filesystem::path& deck) {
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
  if (first) return std::nullopt;
  return card;
}

/// Throws for a keyword the table does not know, with the nearest known keyword as a hint.
void check_known(const RawCard& card) {
  if (find_card(card.keyword)) return;
  std::string best;
  int best_d = 3;
  for (const auto& row : kCardTable) {
    const int d = edit_distance(card.keyword, std::string(row.help.keyword));
    if (d < best_d) best_d = d, best = row.help.keyword;
  }
  throw InputError(card.file.string(), card.line, card.keyword_column,
                   "unknown card '" + card.keyword + "'" + (best.empty() ? "" : " (did you mean " + best + "?)") +
                       "; see docs/deck.md or `seabem run --list-cards` for the list of cards");
}

/// A card that may stand once (in the deck, per body or per mesh: CardRow::repeat) and stands twice is
/// an error naming both lines; GYRA and INER give the same thing and count as one.
void check_repeat(const RawCard& c, Repeat repeat, DeckBuilder& b) {
  if (repeat == Repeat::Many) return;
  const std::string slot = c.keyword == "INER" ? "GYRA" : c.keyword;
  std::string key = slot, scope;
  const std::size_t body = b.cfg.bodies.empty() ? 0 : b.cfg.bodies.size() - 1;
  const std::string body_name = b.cfg.bodies.empty() ? "body" : b.cfg.bodies.back().name;
  if (repeat == Repeat::OncePerBody) {
    key += fmt::format("#{}", body);
    scope = " for body '" + body_name + "'";
  } else if (repeat == Repeat::OncePerMesh) {
    if (b.cfg.bodies.empty() || b.cfg.bodies.back().meshes.empty()) return;  // the parser says what is missing
    key += fmt::format("#{}#{}", body, b.cfg.bodies.back().meshes.size());
    scope = " for the MESH card at line " + std::to_string(b.cfg.bodies.back().meshes.back().line);
  }
  const auto [it, fresh] = b.once.emplace(key, c.line);
  if (fresh) return;
  const bool inertia = slot == "GYRA";
  fail(c, std::string::npos,
       fmt::format("given a second time{}: the first {} is at line {}; give it once{}", scope,
                   inertia ? "GYRA or INER" : c.keyword, it->second,
                   inertia ? " (GYRA and INER both give the inertia)" : ""));
}

/// The wave frequencies as written, each value once (FREQ 1 1 1 solves once, with a warning), and at
/// most NFRQ of them.
void merge_frequencies(RunConfig& cfg) {
  std::vector<double>& v = cfg.frequency_values;
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<bool> repeated(v.size(), false);
  for (std::size_t k = 1; k < order.size(); ++k)  // equal to the value before it in sorted order (1e-12 relative)
    repeated[order[k]] = v[order[k]] - v[order[k - 1]] <= 1e-12 * v[order[k]];
  std::vector<double> distinct;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!repeated[i]) distinct.push_back(v[i]);
  if (distinct.size() > static_cast<std::size_t>(cfg.max_frequencies))
    throw deck_error(cfg, frequency_keyword(cfg.frequency_unit),
                     fmt::format("{} distinct frequencies, more than the bound of {} (NFRQ): check the RANGE step, "
                                 "or give NFRQ {} to solve them all",
                                 distinct.size(), cfg.max_frequencies, distinct.size()));
  if (distinct.size() < v.size())
    cfg.warnings.push_back(
        fmt::format("{}: {} repeated frequencies merged ({} given, {} distinct are solved once each)",
                    frequency_keyword(cfg.frequency_unit), v.size() - distinct.size(), v.size(), distinct.size()));
  v = std::move(distinct);
}

/// The same mesh file twice in a body with the same transform would double its panels.
void check_repeated_meshes(const RunConfig& cfg) {
  for (const auto& body : cfg.bodies)
    for (std::size_t i = 0; i < body.meshes.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) {
        const MeshSpec &a = body.meshes[j], &m = body.meshes[i];
        const bool same_place = a.translation == m.translation && a.heel_deg == m.heel_deg &&
                                a.trim_deg == m.trim_deg && a.yaw_deg == m.yaw_deg &&
                                a.length_scale == m.length_scale &&
                                (a.draft == m.draft || (std::isnan(a.draft) && std::isnan(m.draft)));
        std::error_code ea, em;
        const bool same_file = a.file == m.file || std::filesystem::equivalent(a.file, m.file, ea);
        if (same_file && same_place && !ea && !em)
          throw InputError(cfg.deck.string(), m.line, 1,
                           fmt::format("MESH: {} is already a mesh of body '{}' at the same place (line {}): the "
                                       "panels would be doubled; give it once, or MOVE one of them",
                                       m.file.filename().string(), body.name, a.line));
      }
}

/// Wraps text into lines of at most `width` characters, each starting with `indent`.
std::string wrap(std::string_view text, const std::string& indent, std::size_t width) {
  std::istringstream in{std::string(text)};
  std::string out, line, word;
  while (in >> word) {
    if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

}  // namespace

std::vector<double> distinct_headings(const std::vector<double>& headings, std::vector<std::string>& warnings) {
  std::vector<double> out;
  for (double h : headings) {
    const auto same = std::find_if(out.begin(), out.end(), [&](double k) {
      const double d = std::remainder(h - k, 360.0);
      return std::abs(d) < 1e-9;
    });
    if (same == out.end()) {
      out.push_back(h);
      continue;
    }
    warnings.push_back(fmt::format(
        "heading {:g} deg is heading {:g} deg modulo 360: solved and written once, as {:g} deg", h, *same, *same));
  }
  return out;
}

void finish_config(RunConfig& cfg, bool have_frequencies) {
  const std::string deck = cfg.deck.string();
  if (cfg.bodies.empty() || cfg.bodies.front().meshes.empty())
    throw InputError(deck, "no MESH card: a deck needs at least one hull mesh");
  for (const auto& b : cfg.bodies)
    if (b.meshes.empty()) throw InputError(deck, "body '" + b.name + "' has no MESH card");
  if (!have_frequencies) throw InputError(deck, "no frequencies: give FREQ, PERD, HRTZ or WLEN");
  merge_frequencies(cfg);
  check_repeated_meshes(cfg);
  if (cfg.headings_deg.empty()) cfg.headings_deg = {180.0};
  cfg.headings_deg = distinct_headings(cfg.headings_deg, cfg.warnings);
  if (cfg.frequency_unit == FrequencyUnit::WavelengthOverLength && std::isnan(cfg.reference_length))
    cfg.warnings.push_back("WLEN without LENG: the waterline length of the mesh is used as L");
}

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

std::vector<CardHelp> deck_cards() {
  std::vector<CardHelp> out;
  for (const auto& row : kCardTable) out.push_back(row.help);
  return out;
}

void print_cards(std::ostream& out, const std::vector<CardHelp>& cards, bool examples_verbatim) {
  for (const auto& c : cards) {
    out << c.keyword << std::string(c.keyword.size() < 6 ? 6 - c.keyword.size() : 1, ' ') << c.values << "\n"
        << wrap(c.meaning, "      ", 100);
    if (examples_verbatim)
      out << c.example << "\n\n";
    else
      out << "      e.g. " << c.example << "\n\n";
  }
}

namespace {

std::vector<RawCard> deck_cards_of(std::string text, const std::filesystem::path& deck) {
  std::vector<RawCard> cards;
  int lineno = 0;
  for (const std::string& line : text_lines(std::move(text))) {
    std::optional<RawCard> card = tokenise(line, ++lineno, deck);
    if (!card) continue;
    check_known(*card);
    if (card->keyword == "END") break;
    cards.push_back(std::move(*card));
  }
  return cards;
}

RunConfig parse_cards(const std::vector<RawCard>& cards, const std::filesystem::path& deck);

}  // namespace

std::vector<RawCard> read_deck_cards(const std::filesystem::path& deck) {
  std::ifstream in(deck, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(deck, ec))
    throw InputError(deck.string(), "cannot open the deck (missing file, a folder, or no permission)");
  std::ostringstream text;
  text << in.rdbuf();
  return deck_cards_of(std::move(text).str(), deck);
}

std::string_view deck_word(RunConfig::OperatorMode m) { return word_of(Words<RunConfig::OperatorMode>(kSolvWords), m); }
std::string_view deck_word(RunConfig::LidMode m) { return word_of(Words<RunConfig::LidMode>(kLidWords), m); }
std::string_view deck_word(RunConfig::SteadyFlow f) { return word_of(Words<RunConfig::SteadyFlow>(kFlowWords), f); }
std::string_view deck_word(RunConfig::SpeedPressure p) {
  return word_of(Words<RunConfig::SpeedPressure>(kPressureWords), p);
}

RunConfig parse_deck(const std::filesystem::path& deck_path) {
  const auto deck = std::filesystem::absolute(deck_path);
  return parse_cards(read_deck_cards(deck), deck);
}

RunConfig parse_deck_text(const std::string& text, const std::filesystem::path& deck_path) {
  const auto deck = std::filesystem::absolute(deck_path);
  return parse_cards(deck_cards_of(text, deck), deck);
}

namespace {

RunConfig parse_cards(const std::vector<RawCard>& cards, const std::filesystem::path& deck) {
  DeckBuilder b;
  b.cfg.deck = deck;
  b.dir = deck.parent_path();
  b.cfg.output_dir = b.dir / (deck.stem().string() + "_out");
  for (const RawCard& c : cards) {
    const CardRow& row = *find_card(c.keyword);  // read_deck_cards rejected unknown keywords
    check_word_count(c, row.help);
    check_repeat(c, row.repeat, b);
    b.cfg.card_lines.emplace(c.keyword, c.line);
    row.parse(c, b);
  }
  // Statistics are what a narrow resonance between solved frequencies spoils: a deck with SEAS
  // refines unless its REFN card says otherwise (docs/motions.md).
  if (!b.cfg.card_lines.count("REFN") && !b.cfg.sea_states.empty()) b.cfg.refinement.on = true;
  finish_config(b.cfg, b.have_frequencies);
  return b.cfg;
}

}  // namespace

std::vector<std::string> text_lines(std::string text) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte-order mark (Windows Notepad)
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n' && text[i] != '\r') continue;
    lines.push_back(text.substr(start, i - start));
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    start = i + 1;
  }
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

bool is_file_stem(const std::string& w) {
  const bool control =
      std::any_of(w.begin(), w.end(), [](char ch) { return std::iscntrl(static_cast<unsigned char>(ch)); });
  return !w.empty() && w != "." && w != ".." && w.find_first_of("/\\:") == std::string::npos && !control;
}

std::string frequency_keyword(FrequencyUnit unit) {
  switch (unit) {
    case FrequencyUnit::Period:
      return "PERD";
    case FrequencyUnit::Hertz:
      return "HRTZ";
    case FrequencyUnit::WavelengthOverLength:
      return "WLEN";
    default:
      return "FREQ";
  }
}

InputError deck_error(const RunConfig& cfg, const std::string& keyword, const std::string& message) {
  const auto it = cfg.card_lines.find(keyword);
  if (it == cfg.card_lines.end()) return InputError(cfg.deck.string(), message);
  return InputError(cfg.deck.string(), it->second, 1, keyword + ": " + message);
}

std::vector<double> frequencies_rad_s(const RunConfig& cfg, double length) {
  std::vector<double> w;
  for (double v : cfg.frequency_values) {
    switch (cfg.frequency_unit) {
      case FrequencyUnit::RadPerSecond:
        w.push_back(v);
        break;
      case FrequencyUnit::Period:
        w.push_back(omega_from_period(v));
        break;
      case FrequencyUnit::Hertz:
        w.push_back(omega_from_hertz(v));
        break;
      case FrequencyUnit::WavelengthOverLength:
        w.push_back(omega_from_wavelength(v * length, cfg.g, cfg.depth));
        break;
    }
  }
  std::sort(w.begin(), w.end());
  return w;
}

}  // namespace seabem::app
