// SPDX-License-Identifier: GPL-3.0-or-later
// A WAMIT v7 run into a RunConfig (wamit_input.hpp, docs/wamit_input.md). File layouts as in the
// WAMIT User Manual v7, chapter 4 (POT, FRC alternative forms 1 and 2, configuration files,
// fnames.wam) and chapter 8 (several bodies).
#include "wamit_input.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <limits>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "reference_point.hpp"
#include "seabem/error.hpp"

namespace seabem::app {
namespace {

/// exists() without throwing (a name too long for the file system is simply not there).
bool file_exists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec);
}

namespace fs = std::filesystem;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// A Fortran real or integer ("1.5", "-2", "3.0D0", "1.E5"), or nothing.
std::optional<double> fortran_number(std::string w) {
  for (char& c : w)
    if (c == 'd' || c == 'D') c = 'E';
  try {
    std::size_t used = 0;
    const double v = std::stod(w, &used);
    if (used != w.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// A WAMIT input file read as Fortran's list-directed READ does: a read takes its values from the
/// current line and, when they run out, the next ones (blank lines give none), then skips the rest
/// of its last line (where WAMIT files carry their comments). Blanks and commas separate values.
class ListReader {
 public:
  explicit ListReader(fs::path file) : file_(std::move(file)) {
    std::ifstream in(file_);
    if (!in) throw InputError(file_.string(), "cannot open the file (missing file or no permission)");
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }
  const fs::path& file() const { return file_; }

  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError(file_.string(), last_line_ + 1, last_column_, msg);
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& msg) const {
    throw InputError(file_.string(), static_cast<int>(line) + 1, 1, msg);
  }

  /// The title line (read whole).
  void header(const std::string& what) {
    if (next_ >= lines_.size()) fail_here("expected " + what + " but the file ends");
    last_line_ = next_++;
    last_column_ = 1;
  }

  /// n values; `what` names them in errors.
  std::vector<double> numbers(std::size_t n, const std::string& what) {
    std::vector<double> out;
    while (out.size() < n) {
      if (next_ >= lines_.size())
        fail_here(fmt::format("expected {} ({} values) but the file ends after {}", what, n, out.size()));
      const std::size_t line = next_++;
      for (const auto& [col, word] : words(lines_[line])) {
        last_line_ = line;
        last_column_ = col;
        const auto v = fortran_number(word);
        if (!v) fail(fmt::format("expected {} ({} values) but found '{}'", what, n, word));
        out.push_back(*v);
        if (out.size() == n) break;
      }
    }
    return out;
  }
  double number(const std::string& what) { return numbers(1, what)[0]; }
  std::vector<int> integers(std::size_t n, const std::string& what) {
    std::vector<int> out;
    for (double v : numbers(n, what)) {
      if (v != std::floor(v) || std::abs(v) > 1e9)
        fail("expected " + what + " (whole numbers) but found " + fmt::format("{:g}", v));
      out.push_back(static_cast<int>(v));
    }
    return out;
  }
  int integer(const std::string& what) { return integers(1, what)[0]; }

  /// The first word of the next non-blank line (a file name).
  std::string word(const std::string& what) {
    while (next_ < lines_.size() && words(lines_[next_]).empty()) ++next_;
    if (next_ >= lines_.size()) fail_here("expected " + what + " but the file ends");
    last_line_ = next_++;
    const auto w = words(lines_[last_line_]).front();
    last_column_ = w.first;
    return w.second;
  }

  /// How many values the next non-blank line starts with (for telling the files' forms apart),
  /// `ahead` non-blank lines further on.
  std::size_t leading_numbers(std::size_t ahead = 0) const {
    std::size_t i = next_;
    for (;; ++i) {
      while (i < lines_.size() && words(lines_[i]).empty()) ++i;
      if (i >= lines_.size()) return 0;
      if (ahead-- == 0) break;
    }
    std::size_t n = 0;
    for (const auto& w : words(lines_[i])) {
      if (!fortran_number(w.second)) break;
      ++n;
    }
    return n;
  }
  int line() const { return static_cast<int>(last_line_) + 1; }

 private:
  [[noreturn]] void fail_here(const std::string& msg) const {
    throw InputError(file_.string(), static_cast<int>(std::min(next_, lines_.size())), 0, msg);
  }
  static std::vector<std::pair<int, std::string>> words(const std::string& line) {
    std::vector<std::pair<int, std::string>> out;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (std::isspace(static_cast<unsigned char>(line[i])) || line[i] == ',')) ++i;
      const std::size_t b = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != ',') ++i;
      if (i > b) out.emplace_back(static_cast<int>(b) + 1, line.substr(b, i - b));
    }
    return out;
  }
  fs::path file_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0, last_line_ = 0;
  int last_column_ = 0;
};

// ---- configuration files and file names -------------------------------------------------------

/// One parameter of config.wam / *.cfg: its value (first word after '=') and where it stands.
struct Parameter {
  std::string value;
  fs::path file;
  int line = 0;
};
using Parameters = std::map<std::string, Parameter>;

/// Reads "NAME = value (comment)" lines ('!' starts a comment line); later files override.
void read_parameters(const fs::path& file, Parameters& out) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the configuration file");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto bang = line.find('!');
    if (bang != std::string::npos) line.erase(bang);
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    std::istringstream key(line.substr(0, eq)), value(line.substr(eq + 1));
    std::string k, v;
    if (!(key >> k) || !(value >> v)) continue;
    out[upper(k)] = {v, file, n};
  }
}

/// An integer parameter (default when absent); InputError at its line otherwise.
int integer_parameter(const Parameters& p, const std::string& name, int fallback) {
  const auto it = p.find(name);
  if (it == p.end()) return fallback;
  const auto v = fortran_number(it->second.value);
  if (!v || *v != std::floor(*v))
    throw InputError(it->second.file.string(), it->second.line, 0,
                     name + ": expected a whole number but found '" + it->second.value + "'");
  return static_cast<int>(*v);
}

/// The files of the run: fnames.wam beside the .pot names the .cfg, .frc (and, in the one-body
/// form of the .pot, the .gdf) when it lists this .pot or none; otherwise <pot stem>.frc, .gdf.
struct RunFiles {
  fs::path pot, frc, gdf;
  std::vector<fs::path> configs;  ///< config.wam, then the run's .cfg
};

RunFiles locate_files(const fs::path& pot) {
  RunFiles f;
  f.pot = fs::absolute(pot);
  const fs::path dir = f.pot.parent_path(), stem = f.pot.stem();
  std::map<std::string, fs::path> named;
  if (std::ifstream in(dir / "fnames.wam"); in) {
    std::string w;
    while (in >> w) named[upper(fs::path(w).extension().string())] = fs::path(w).is_relative() ? dir / w : fs::path(w);
  }
  const bool ours = !named.count(".POT") || fs::equivalent(named[".POT"], f.pot);
  if (!ours) named.clear();
  f.frc = named.count(".FRC") ? named[".FRC"] : dir / (stem.string() + ".frc");
  f.gdf = named.count(".GDF") ? named[".GDF"] : dir / (stem.string() + ".gdf");
  if (file_exists(dir / "config.wam")) f.configs.push_back(dir / "config.wam");
  const fs::path cfg = named.count(".CFG") ? named[".CFG"] : dir / (stem.string() + ".cfg");
  if (file_exists(cfg)) f.configs.push_back(cfg);
  if (!file_exists(f.frc))
    throw InputError(f.pot.string(), "no force control file: looked for " + f.frc.string() +
                                         " (fnames.wam beside the .pot names it, else <pot stem>.frc)");
  return f;
}

// ---- the POT file -----------------------------------------------------------------------------

struct PotBody {
  fs::path gdf;
  std::array<double, 4> xbody{};  ///< origin x, y, z (file units) and PHIBODY (deg)
  std::array<int, 6> imode{1, 1, 1, 1, 1, 1};
};

struct Pot {
  double hbot = -1;
  int irad = 1, idiff = 1;
  std::vector<double> periods;  ///< as written (IPERIN units; < 0: omega -> 0, 0: omega -> inf)
  std::vector<double> headings;
  std::vector<PotBody> bodies;
  bool one_body_form = false;  ///< HBOT and XBODY on line 2, IMODE on line 4, the .gdf from fnames.wam
};

/// NPER values, or for NPER < 0 |NPER| values from the first and the increment.
std::vector<double> value_list(ListReader& r, int n, const std::string& what) {
  if (n >= 0) return r.numbers(static_cast<std::size_t>(n), what);
  const auto fi = r.numbers(2, what + " (first value and increment, as N < 0)");
  std::vector<double> v;
  for (int i = 0; i < -n; ++i) v.push_back(fi[0] + i * fi[1]);
  return v;
}

void read_periods_and_headings(ListReader& r, Pot& p) {
  const int nper = r.integer("NPER");
  if (nper == 0) r.fail("NPER = 0 (hydrostatics only): seabem needs at least one period");
  p.periods = value_list(r, nper, "PER");
  const int nbeta = r.integer("NBETA");
  p.headings = value_list(r, nbeta, "BETA");
}

Pot read_pot(const RunFiles& files) {
  ListReader r(files.pot);
  Pot p;
  r.header("the header line");
  p.one_body_form = r.leading_numbers() >= 5 && r.leading_numbers(2) >= 6;
  if (p.one_body_form) {
    const auto line2 = r.numbers(5, "HBOT XBODY(1) XBODY(2) XBODY(3) XBODY(4)");
    p.hbot = line2[0];
    PotBody b;
    std::copy(line2.begin() + 1, line2.end(), b.xbody.begin());
    const auto rd = r.integers(2, "IRAD IDIFF");
    p.irad = rd[0], p.idiff = rd[1];
    const auto im = r.integers(6, "IMODE(1..6)");
    std::copy(im.begin(), im.end(), b.imode.begin());
    read_periods_and_headings(r, p);
    b.gdf = files.gdf;
    p.bodies.push_back(b);
    return p;
  }
  p.hbot = r.number("HBOT (water depth; <= 0: infinite)");
  const auto rd = r.integers(2, "IRAD IDIFF");
  p.irad = rd[0], p.idiff = rd[1];
  read_periods_and_headings(r, p);
  const int nbody = r.integer("NBODY");
  if (nbody < 1) r.fail(fmt::format("expected NBODY >= 1 but found {}", nbody));
  for (int k = 0; k < nbody; ++k) {
    PotBody b;
    const fs::path g = r.word(fmt::format("the GDF file name of body {}", k + 1));
    b.gdf = g.is_relative() ? files.pot.parent_path() / g : g;
    if (!file_exists(b.gdf)) r.fail("no such GDF file: " + b.gdf.string());
    const auto x = r.numbers(4, "XBODY(1..4)");
    std::copy(x.begin(), x.end(), b.xbody.begin());
    const auto im = r.integers(6, "IMODE(1..6)");
    for (int m : im)
      if (m != 0 && m != 1) r.fail(fmt::format("expected IMODE values 0 or 1 but found {}", m));
    std::copy(im.begin(), im.end(), b.imode.begin());
    p.bodies.push_back(b);
  }
  return p;
}

// ---- the FRC file -----------------------------------------------------------------------------

struct Frc {
  std::vector<int> ioptn;
  double rho = 1.0;
  std::vector<Eigen::Vector3d> xcg;       ///< per body, body coordinates (file units)
  std::vector<Eigen::Matrix3d> xprdct;    ///< form 1: radii of gyration about the body origin (file units)
  std::optional<Eigen::MatrixXd> exmass;  ///< form 2 IMASS = 1: 6Nb x 6Nb about the body origins, body axes
  std::optional<Eigen::MatrixXd> exdamp, exstif;
  int form = 1;
};

Eigen::MatrixXd square_matrix(ListReader& r, int n, const std::string& what) {
  const auto v = r.numbers(static_cast<std::size_t>(n) * n, what);
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = v[static_cast<std::size_t>(i * n + j)];
  return m;
}

/// IMASS / IDAMP / ISTIF and, when 1, the 6Nb x 6Nb matrix that follows.
std::optional<Eigen::MatrixXd> optional_matrix(ListReader& r, int nb, const std::string& flag,
                                               const std::string& name) {
  const int f = r.integer(flag);
  if (f != 0 && f != 1) r.fail(fmt::format("expected {} = 0 or 1 but found {}", flag, f));
  if (f == 0) return std::nullopt;
  return square_matrix(r, 6 * nb, fmt::format("{} ({} x {} values)", name, 6 * nb, 6 * nb));
}

Frc read_frc(const fs::path& file, int nb, int altfrc) {
  ListReader r(file);
  Frc f;
  f.form = altfrc;
  r.header("the header line");
  const std::size_t nopt = std::max<std::size_t>(r.leading_numbers(), 1);
  f.ioptn = r.integers(nopt, "IOPTN(1..9)");
  if (altfrc == 1 && r.leading_numbers() == 1 && r.leading_numbers(4) == 1)
    r.fail(
        "this .frc has the Version 6 form 1 (VCG and XPRDCT, no RHO or XCG): seabem reads the Version 7 forms "
        "(RHO, XCG(1..3), then XPRDCT or IMASS); add RHO and XCG");
  f.rho = r.number("RHO (water density)");
  if (!(f.rho > 0)) r.fail(fmt::format("expected a positive RHO but found {:g}", f.rho));
  const auto xcg = r.numbers(static_cast<std::size_t>(3 * nb), fmt::format("XCG(1..3) of the {} bodies", nb));
  for (int b = 0; b < nb; ++b) f.xcg.emplace_back(xcg[3 * b], xcg[3 * b + 1], xcg[3 * b + 2]);
  if (altfrc == 1) {
    for (int b = 0; b < nb; ++b) {
      const Eigen::MatrixXd x = square_matrix(r, 3, fmt::format("XPRDCT (3 x 3) of body {}", b + 1));
      f.xprdct.push_back(x);
    }
    return f;
  }
  f.exmass = optional_matrix(r, nb, "IMASS", "the mass matrix EXMASS");
  f.exdamp = optional_matrix(r, nb, "IDAMP", "the external damping matrix EXDAMP");
  f.exstif = optional_matrix(r, nb, "ISTIF", "the external stiffness matrix EXSTIF");
  return f;
}

// ---- units, frames and the bodies -------------------------------------------------------------

/// The file's units: metres or feet (from GRAV in the first .gdf), masses in kg or slugs.
struct Units {
  double length = 1.0, mass = 1.0;
  double gravity = 9.80665;  ///< m/s^2
  double ulen = 1.0;         ///< m
};

Units gdf_units(const fs::path& gdf) {
  ListReader r(gdf);
  r.header("the header line");
  const auto lg = r.numbers(2, "ULEN GRAV (line 2 of a .gdf)");
  Units u;
  if (lg[1] > 9.7 && lg[1] < 9.9) {
    u.length = 1.0;
  } else if (lg[1] > 31.8 && lg[1] < 32.6) {
    u.length = 0.3048, u.mass = 14.59390294;  // feet and slugs
  } else {
    r.fail(fmt::format("GRAV = {:g}: expected the gravity in m/s^2 (about 9.81) or ft/s^2 (about 32.17)", lg[1]));
  }
  if (!(lg[0] > 0)) r.fail(fmt::format("expected a positive ULEN but found {:g}", lg[0]));
  u.gravity = lg[1] * u.length;
  u.ulen = lg[0] * u.length;
  return u;
}

Eigen::Matrix3d yaw_matrix(double deg) {
  return Eigen::AngleAxisd(deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& d) {
  Eigen::Matrix3d m;
  m << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  return m;
}

/// 6 x 6 block scale of a WAMIT matrix in file units to SI: mass unit x length unit^k, k the number
/// of rotational indices (mass, damping and stiffness matrices alike).
Eigen::MatrixXd to_si(Eigen::MatrixXd m, const Units& u) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      m(i, j) *= u.mass * std::pow(u.length, (i % 6 >= 3 ? 1 : 0) + (j % 6 >= 3 ? 1 : 0));
  return m;
}

/// Mass, CoG offset and inertia about the CoG (body axes) from a 6 x 6 rigid-body mass matrix about
/// the body origin (WAMIT's EXMASS): M = [m I, -m [r]x; m [r]x, I_O], I_G = I_O + m [r]x [r]x.
struct RigidMass {
  double mass = 0;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  double mismatch = 0;  ///< largest |M - rebuilt| / max|M|
};

RigidMass decompose_mass(const Matrix6& M) {
  RigidMass r;
  r.mass = M(0, 0);
  const Eigen::Matrix3d S = (M.block<3, 3>(3, 0) - M.block<3, 3>(0, 3)) / (2 * r.mass);  // [r]x
  r.cog = Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1)) / 2;
  const Eigen::Matrix3d X = cross_matrix(r.cog);
  r.inertia = M.block<3, 3>(3, 3) + r.mass * X * X;
  Matrix6 rebuilt = Matrix6::Zero();
  rebuilt.block<3, 3>(0, 0) = r.mass * Eigen::Matrix3d::Identity();
  rebuilt.block<3, 3>(0, 3) = -r.mass * X;
  rebuilt.block<3, 3>(3, 0) = r.mass * X;
  rebuilt.block<3, 3>(3, 3) = M.block<3, 3>(3, 3);
  r.mismatch = (M - rebuilt).cwiseAbs().maxCoeff() / std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  return r;
}

std::string body_name(const fs::path& gdf, const std::vector<BodySpec>& earlier) {
  std::string n = gdf.stem().string();
  for (const auto& b : earlier)
    if (b.name == n) return n + "_" + std::to_string(earlier.size() + 1);
  return n;
}

/// The checks of the configuration parameters seabem cannot follow.
void check_parameters(const Parameters& par) {
  for (const auto& [key, p] : par) {
    const auto v = fortran_number(p.value);
    const bool nonzero = v && *v != 0;
    if (key == "ILOWHI" && nonzero)
      throw InputError(p.file.string(), p.line, 0,
                       "ILOWHI = " + p.value + ": the higher-order geometry is not supported (give low-order panels)");
    if ((key.rfind("NEWMDS", 0) == 0 || key.rfind("NMODESFSP", 0) == 0) && nonzero)
      throw InputError(p.file.string(), p.line, 0, key + " = " + p.value + ": generalised modes are not supported");
    if (key == "IALTFRC" && v && *v != 1 && *v != 2)
      throw InputError(p.file.string(), p.line, 0,
                       "IALTFRC = " + p.value + ": expected 1 or 2 (form 3 is not supported)");
  }
}

/// omega (rad/s) of a PER value by IPERIN: 1 period (s), 2 frequency (rad/s), 3 infinite-depth
/// wavenumber K L, 4 finite-depth wavenumber k L (L = ULEN).
double omega_of(double v, int iperin, const Units& u, double depth) {
  switch (iperin) {
    case 2:
      return v;
    case 3:
      return std::sqrt(v / u.ulen * u.gravity);
    case 4: {
      const double k = v / u.ulen;
      return std::sqrt(u.gravity * k * (std::isinf(depth) ? 1.0 : std::tanh(k * depth)));
    }
    default:
      return 2 * std::numbers::pi / v;
  }
}

void set_frequencies(const Pot& p, int iperin, const Units& u, const fs::path& pot, RunConfig& cfg) {
  if (iperin < 1 || iperin > 4)
    throw InputError(pot.string(),
                     fmt::format("IPERIN = {}: expected 1 (periods), 2 (rad/s), 3 or 4 (wavenumbers)", iperin));
  cfg.zero_frequency_limit = cfg.infinite_frequency_limit = false;
  for (double v : p.periods) {
    if (v < 0)
      cfg.zero_frequency_limit = true;
    else if (v == 0)
      cfg.infinite_frequency_limit = true;
    else
      cfg.frequency_values.push_back(omega_of(v, iperin, u, cfg.depth));
  }
  cfg.frequency_unit = FrequencyUnit::RadPerSecond;
  if (cfg.frequency_values.empty())
    throw InputError(pot.string(), "PER holds only the limits (PER <= 0): seabem needs at least one period");
}

/// Form 1: mass rho V (the default), inertia from XPRDCT: I_O,ij = m r_ij |r_ij| about the body
/// origin (WAMIT User Manual v7, section 3.4), moved to the CoG and turned into the global axes.
void set_radii(const Eigen::Matrix3d& xprdct, const Eigen::Vector3d& xcg, const Eigen::Matrix3d& Q, BodySpec& b,
               std::vector<std::string>& warnings) {
  if (xprdct.isZero(0)) {
    warnings.push_back("body '" + b.name +
                       "': XPRDCT is zero in the .frc: seabem's typical radii of gyration are used");
    return;
  }
  const Eigen::Matrix3d origin = xprdct.cwiseProduct(xprdct.cwiseAbs());
  const Eigen::Matrix3d cog = origin - (xcg.squaredNorm() * Eigen::Matrix3d::Identity() - xcg * xcg.transpose());
  b.gyration_tensor = Q * cog * Q.transpose();
}

/// Form 2: the body's 6 x 6 block of EXMASS (SI, body axes, about the body origin).
void set_mass_matrix(const Matrix6& M, const Eigen::Vector3d& xcg, const Eigen::Matrix3d& Q, const fs::path& frc,
                     BodySpec& b, std::vector<std::string>& warnings) {
  const RigidMass r = decompose_mass(M);
  if (!(r.mass > 0)) throw InputError(frc.string(), "body '" + b.name + "': EXMASS(1,1) is not a positive mass");
  if (r.mismatch > 1e-6)
    warnings.push_back(
        fmt::format("body '{}': EXMASS is not a rigid-body mass matrix (entries differ by {:.2g} of "
                    "its largest from one): its mass, CoG and inertia are used",
                    b.name, r.mismatch));
  if ((r.cog - xcg).norm() > 1e-6 * std::max(1.0, xcg.norm()))
    warnings.push_back(
        fmt::format("body '{}': EXMASS puts the CoG at ({:.6g}, {:.6g}, {:.6g}), XCG at ({:.6g}, "
                    "{:.6g}, {:.6g}) (body axes): seabem uses XCG and EXMASS's inertia about the origin",
                    b.name, r.cog.x(), r.cog.y(), r.cog.z(), xcg.x(), xcg.y(), xcg.z()));
  const Eigen::Matrix3d X = cross_matrix(xcg);
  b.mass = r.mass;
  b.inertia = Q * (M.block<3, 3>(3, 3) + r.mass * X * X) * Q.transpose();
}

/// EXDAMP / EXSTIF (6Nb x 6Nb, SI, body axes about the body origins) about the CoGs in global axes:
/// B_G = T^-T B_R T^-1, X_G = T X_R; the bodies' own blocks to BodySpec, the coupling to `coupling`.
void set_external(const Eigen::MatrixXd& ext, const std::vector<Matrix6>& T, bool damping, RunConfig& cfg) {
  const auto nb = static_cast<Eigen::Index>(T.size());
  Eigen::MatrixXd Tinv = Eigen::MatrixXd::Zero(6 * nb, 6 * nb);
  for (Eigen::Index b = 0; b < nb; ++b) Tinv.block<6, 6>(6 * b, 6 * b) = T[static_cast<std::size_t>(b)].inverse();
  Eigen::MatrixXd g = Tinv.transpose() * ext * Tinv;
  for (Eigen::Index b = 0; b < nb; ++b) {
    auto& own = damping ? cfg.bodies[static_cast<std::size_t>(b)].extra_damping
                        : cfg.bodies[static_cast<std::size_t>(b)].extra_stiffness;
    own = g.block<6, 6>(6 * b, 6 * b);
    g.block<6, 6>(6 * b, 6 * b).setZero();
  }
  if (!g.isZero(0)) (damping ? cfg.coupling_damping : cfg.coupling_stiffness) = g;
}

/// What IOPTN asks for that seabem does not compute, and IOPTN(4) = 0 (no motions).
void read_options(const Frc& f, const fs::path& frc, RunConfig& cfg) {
  static constexpr const char* kNames[] = {
      "added mass and damping", "Haskind exciting forces", "diffraction exciting forces",
      "motions (RAOs)",         "hydrodynamic pressure",   "free-surface elevation",
      "fluid velocity",         "mean drift (momentum)",   "mean drift (pressure)"};
  for (std::size_t i = 0; i < f.ioptn.size(); ++i) {
    if (i == 0 || i == 2 || i == 3 || f.ioptn[i] == 0) continue;
    cfg.warnings.push_back(fmt::format("{}: IOPTN({}) = {} ({}) is not computed by seabem", frc.string(), i + 1,
                                       f.ioptn[i], i < 9 ? kNames[i] : "a Version 7 option"));
  }
  if (f.ioptn.size() >= 4 && f.ioptn[3] == 0) cfg.hydrodynamics_only = true;
}

void set_lid(int irr, RunConfig& cfg) {
  cfg.lid = irr == 0 ? RunConfig::LidMode::Off : RunConfig::LidMode::On;
  if (irr == 2 || irr == 3)
    cfg.warnings.push_back(fmt::format(
        "IRR = {} (WAMIT's automatic free-surface panels): seabem generates its own irregular-frequency lid", irr));
}

/// The bodies: meshes, frames, mass and inertia, external matrices.
void set_bodies(const Pot& p, const Frc& f, const Units& u, const fs::path& frc, RunConfig& cfg) {
  std::vector<Matrix6> T;
  for (std::size_t k = 0; k < p.bodies.size(); ++k) {
    const PotBody& pb = p.bodies[k];
    BodySpec b;
    b.name = body_name(pb.gdf, cfg.bodies);
    MeshSpec m;
    m.file = pb.gdf;
    m.format = "gdf";
    m.length_scale = u.length;
    m.translation = Eigen::Vector3d(pb.xbody[0], pb.xbody[1], pb.xbody[2]) * u.length;
    m.yaw_deg = pb.xbody[3];
    b.meshes.push_back(m);
    b.reference_point = m.translation;
    b.reference_yaw_deg = pb.xbody[3];
    const Eigen::Matrix3d Q = yaw_matrix(pb.xbody[3]);
    const Eigen::Vector3d xcg = f.xcg[k] * u.length;
    b.cog = m.translation + Q * xcg;
    if (f.form == 1) set_radii(f.xprdct[k] * u.length, xcg, Q, b, cfg.warnings);
    if (f.exmass) {
      const Eigen::MatrixXd M = to_si(*f.exmass, u);
      set_mass_matrix(M.block<6, 6>(6 * static_cast<Eigen::Index>(k), 6 * static_cast<Eigen::Index>(k)), xcg, Q, frc, b,
                      cfg.warnings);
    } else if (f.form == 2 && !cfg.hydrodynamics_only) {
      cfg.warnings.push_back("body '" + b.name +
                             "': IMASS = 0 in the .frc: the mass is rho V and the radii of "
                             "gyration seabem's typical ones");
    }
    const auto fixed_modes = std::count(pb.imode.begin(), pb.imode.end(), 0);
    if (fixed_modes == 6) {
      b.fixed = true;  // every mode fixed: the body is held fixed as by FIXD
      cfg.warnings.push_back("body '" + b.name + "': IMODE(1..6) = 0: the body is held fixed (FIXD)");
    } else if (fixed_modes > 0 && !cfg.hydrodynamics_only) {
      cfg.warnings.push_back("body '" + b.name +
                             "': IMODE fixes some modes; seabem cannot fix single modes, so the "
                             "motions are not solved (HYDR ONLY); every mode's coefficients are written");
      cfg.hydrodynamics_only = true;
    }
    T.push_back(rigid_body_map(*b.cog - m.translation, pb.xbody[3]));
    cfg.bodies.push_back(b);
  }
  if (f.exmass && cfg.bodies.size() > 1) {
    Eigen::MatrixXd off = *f.exmass;
    for (Eigen::Index b = 0; b < static_cast<Eigen::Index>(cfg.bodies.size()); ++b)
      off.block<6, 6>(6 * b, 6 * b).setZero();
    if (!off.isZero(0)) cfg.warnings.push_back("EXMASS couples different bodies: those entries are not used");
  }
  if (f.exdamp) set_external(to_si(*f.exdamp, u), T, true, cfg);
  if (f.exstif) set_external(to_si(*f.exstif, u), T, false, cfg);
}

}  // namespace

RunConfig read_wamit_run(const fs::path& pot_path) {
  const RunFiles files = locate_files(pot_path);
  Parameters par;
  for (const auto& c : files.configs) read_parameters(c, par);
  check_parameters(par);
  const Pot pot = read_pot(files);
  if (pot.one_body_form && !file_exists(files.gdf))
    throw InputError(files.pot.string(), "no GDF file for the one-body .pot: looked for " + files.gdf.string());
  const Units u = gdf_units(pot.bodies.front().gdf);
  const Frc frc = read_frc(files.frc, static_cast<int>(pot.bodies.size()), integer_parameter(par, "IALTFRC", 1));

  RunConfig cfg;
  cfg.deck = files.pot;
  cfg.job = files.frc.stem().string();
  cfg.title = "WAMIT run " + files.pot.filename().string();
  cfg.output_dir = files.pot.parent_path() / (files.pot.stem().string() + "_out");
  cfg.rho = frc.rho * u.mass / std::pow(u.length, 3);
  cfg.g = u.gravity;
  cfg.depth = pot.hbot > 0 ? pot.hbot * u.length : std::numeric_limits<double>::infinity();
  cfg.wamit_ulen = u.ulen;
  cfg.headings_deg = pot.headings;
  if (pot.headings.empty())
    cfg.warnings.push_back("NBETA = 0 in the .pot: the excitation is solved for heading 180 deg");
  const int iperin = integer_parameter(par, "IPERIN", integer_parameter(par, "IPERIO", 1));
  set_frequencies(pot, iperin, u, files.pot, cfg);
  if (integer_parameter(par, "IPEROUT", integer_parameter(par, "IPERIO", 1)) != 1)
    cfg.warnings.push_back(
        "IPEROUT is not 1: seabem's WAMIT files give the period in their first column (IPEROUT = 1)");
  if (pot.irad < 1 || pot.idiff < 1)
    cfg.warnings.push_back(
        fmt::format("IRAD = {}, IDIFF = {}: seabem solves every radiation mode and the diffraction "
                    "problem anyway",
                    pot.irad, pot.idiff));
  set_lid(integer_parameter(par, "IRR", 0), cfg);
  read_options(frc, files.frc, cfg);
  set_bodies(pot, frc, u, files.frc, cfg);
  if (u.length != 1.0)
    cfg.warnings.push_back(
        "the .gdf's GRAV is in ft/s^2: lengths are read in feet and masses in slugs, converted to SI");
  return cfg;
}

bool is_wamit_pot(const fs::path& path) { return upper(path.extension().string()) == ".POT"; }

}  // namespace seabem::app
