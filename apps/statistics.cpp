// SPDX-License-Identifier: GPL-3.0-or-later
// Sea-state statistics of a run (docs/report.md). The CSVs of the run are read back, so this file
// depends only on their documented columns (docs/output_formats.md), not on run.cpp internals.
#include "statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <complex>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <unordered_map>
#include <functional>
#include <memory>

#include "seabem/io/csv_table.hpp"
#include "seabem/io/files.hpp"
#include "seabem/error.hpp"
#include "seabem/solver/solver.hpp"
#include "seabem/spectra/response.hpp"

namespace seabem::app {
namespace {

using io::atomic_write;
using io::CsvTable;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / std::numbers::pi;

/// A CSV file read into rows of strings keyed by the column names of its first non-'#' line.
struct Csv {
  std::filesystem::path file;
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< 1-based line of each row
  std::size_t index(const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end()) throw Error(fmt::format("{}: missing column '{}'", file.string(), name));
    return it->second;
  }
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (const char ch : line) {
    if (ch == '"')
      quoted = !quoted;
    else if (ch == ',' && !quoted)
      cells.emplace_back();
    else if (ch != '\r')
      cells.back() += ch;
  }
  return cells;
}

Csv read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(fmt::format("{}: cannot open (run the deck first)", file.string()));
  Csv csv;
  csv.file = file;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    auto cells = split_csv_line(line);
    if (!header) {
      for (std::size_t i = 0; i < cells.size(); ++i) csv.column[cells[i]] = i;
      header = true;
      continue;
    }
    if (cells.size() != csv.column.size())
      throw Error(fmt::format("{}:{}: expected {} cells, found {}", file.string(), n, csv.column.size(), cells.size()));
    csv.rows.push_back(std::move(cells));
    csv.lines.push_back(n);
  }
  if (!header) throw Error(fmt::format("{}: no column header line", file.string()));
  return csv;
}

double to_double(const Csv& csv, std::size_t row, std::size_t col) {
  const std::string& s = csv.rows[row][col];
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw Error(fmt::format("{}:{}: expected a number but found '{}'", csv.file.string(), csv.lines[row], s));
}

/// Index of v in a sorted list of distinct values, matched to a relative 1e-9.
std::size_t find_value(const std::vector<double>& values, double v) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::abs(values[i] - v) <= 1e-9 * std::max(1.0, std::abs(v))) return i;
  return values.size();
}

void add_value(std::vector<double>& values, double v) {
  if (find_value(values, v) == values.size()) values.push_back(v);
}

/// Builds the omega x heading x series grid from (omega, heading, name, value) rows.
TransferTable read_table(const Csv& csv, const std::string& series_column_a, const std::string& series_column_b,
                         const std::string& what) {
  const std::size_t cw = csv.index("omega"), ch = csv.index("heading_deg"), cre = csv.index("re"),
                    cim = csv.index("im");
  const std::size_t ca = csv.index(series_column_a);
  const std::size_t cb = series_column_b.empty() ? ca : csv.index(series_column_b);
  TransferTable t;
  std::vector<double> omega, heading;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    add_value(omega, to_double(csv, r, cw));
    add_value(heading, to_double(csv, r, ch));
    const std::string name = series_column_b.empty() ? csv.rows[r][ca] : csv.rows[r][ca] + "|" + csv.rows[r][cb];
    if (std::find(t.names.begin(), t.names.end(), name) == t.names.end()) t.names.push_back(name);
  }
  if (omega.size() < 2)
    throw Error(fmt::format("{}: {} needs at least 2 frequencies, found {}", csv.file.string(), what, omega.size()));
  std::sort(omega.begin(), omega.end());
  t.omega = omega;
  t.headings_deg = heading;
  const auto n_w = static_cast<Eigen::Index>(omega.size()), n_s = static_cast<Eigen::Index>(t.names.size());
  const std::complex<double> unset(std::numeric_limits<double>::quiet_NaN(), 0.0);
  t.values.assign(heading.size(), Eigen::MatrixXcd::Constant(n_w, n_s, unset));
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const std::size_t w = find_value(omega, to_double(csv, r, cw)), h = find_value(heading, to_double(csv, r, ch));
    const std::string name = series_column_b.empty() ? csv.rows[r][ca] : csv.rows[r][ca] + "|" + csv.rows[r][cb];
    const auto s = std::find(t.names.begin(), t.names.end(), name) - t.names.begin();
    t.values[h](static_cast<Eigen::Index>(w), s) = {to_double(csv, r, cre), to_double(csv, r, cim)};
  }
  for (std::size_t h = 0; h < heading.size(); ++h)
    for (Eigen::Index w = 0; w < n_w; ++w)
      for (Eigen::Index s = 0; s < n_s; ++s)
        if (std::isnan(t.values[h](w, s).real()))
          throw Error(fmt::format("{}: incomplete {} table: no value for omega {:.6g}, heading {:g}, '{}'",
                                  csv.file.string(), what, omega[static_cast<std::size_t>(w)], heading[h],
                                  t.names[static_cast<std::size_t>(s)]));
  return t;
}

double wrap_2pi(double a) {
  a = std::fmod(a, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  if (a >= 2 * kPi - 1e-12) a = 0;
  return a;
}

/// WMO sea-state code of a significant wave height (Hs ranges of spectra::sea_state_table()).
int wmo_code(double hs) {
  for (const auto& s : spectra::sea_state_table())
    if (hs <= s.hs_max) return s.number;
  return 9;
}

std::string no_commas(std::string s) {
  std::replace(s.begin(), s.end(), ',', ';');
  return s;
}

/// One response: a complex transfer function per actual heading and, for the mirrored heading
/// -beta of a port/starboard symmetric hull, the transfer function whose modulus it has there.
struct Response {
  std::string quantity, location, component, unit;
  spectra::ResponseKind kind = spectra::ResponseKind::displacement;
  const std::vector<double>* omega = nullptr;
  std::vector<Eigen::VectorXd> modulus;         ///< per actual heading, n_omega
  std::vector<Eigen::VectorXd> mirror_modulus;  ///< per actual heading: |H| at -beta
};

const char* kind_quantity(spectra::ResponseKind k) {
  switch (k) {
    case spectra::ResponseKind::velocity:
      return "velocity";
    case spectra::ResponseKind::acceleration:
      return "acceleration";
    default:
      return "motion";
  }
}

std::string kind_unit(spectra::ResponseKind k, bool rotation) {
  const std::string base = rotation ? "deg" : "m";
  switch (k) {
    case spectra::ResponseKind::velocity:
      return base + "/s";
    case spectra::ResponseKind::acceleration:
      return base + "/s^2";
    default:
      return base;
  }
}

}  // namespace

TransferTable read_rao_csv(const std::filesystem::path& file) {
  const Csv csv = read_csv(file);
  TransferTable t = read_table(csv, "dof", "", "RAO");
  const std::size_t cs = csv.index("speed"), cd = csv.index("dof");
  if (!csv.rows.empty()) t.speed = to_double(csv, 0, cs);
  const auto cu = csv.column.find("unit");
  t.units.assign(t.names.size(), "");
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto s =
        static_cast<std::size_t>(std::find(t.names.begin(), t.names.end(), csv.rows[r][cd]) - t.names.begin());
    if (cu != csv.column.end()) t.units[s] = csv.rows[r][cu->second];
  }
  return t;
}

TransferTable read_loads_csv(const std::filesystem::path& file) {
  const Csv csv = read_csv(file);
  TransferTable t = read_table(csv, "cut", "component", "loads");
  for (const auto& n : t.names) t.units.push_back(n.find("moment") != std::string::npos ? "N m/m" : "N/m");
  return t;
}

spectra::WaveSpectrum spectrum_of(const SeaStateSpec& sea, double g) {
  if (sea.kind == "ITTC") return spectra::ittc_1978(sea.hs, sea.period);
  if (sea.kind == "BRET") return spectra::bretschneider(sea.hs, sea.period);
  if (sea.kind == "JONS") return spectra::jonswap(sea.hs, sea.period, sea.gamma);
  if (sea.kind == "PM") return spectra::pierson_moskowitz(sea.hs, g);
  if (sea.kind == "SS") return spectra::sea_state_spectrum(sea.number);
  if (sea.kind == "OCHI") {
    std::vector<spectra::OchiHubbleComponent> comps;
    for (const auto& c : sea.ochi) comps.push_back({c[0], c[1], c[2]});
    return spectra::ochi_hubble(std::move(comps));
  }
  throw Error("seabem: unknown sea-state kind '" + sea.kind + "'");
}

StatisticsSummary write_statistics(const RunConfig& cfg, const std::filesystem::path& outd) {
  StatisticsSummary summary;
  if (cfg.sea_states.empty()) {
    // Files of an earlier run of the same folder with SEAS cards would be stale: remove them.
    std::error_code ec;
    std::filesystem::remove(outd / "statistics.csv", ec);
    std::filesystem::remove(outd / "spectra.csv", ec);
    return summary;
  }
  const TransferTable rao = read_rao_csv(outd / "rao.csv");

  // CoG of each body, and whether the hull is port/starboard symmetric (CoG and CoB on y = 0).
  const std::filesystem::path hydro_file = outd / "hydrostatics.json";
  std::ifstream hin(hydro_file);
  if (!hin) throw Error(fmt::format("{}: cannot open (run the deck first)", hydro_file.string()));
  nlohmann::json hydro;
  try {
    hydro = nlohmann::json::parse(hin);
  } catch (const std::exception& e) {
    throw Error(fmt::format("{}: {}", hydro_file.string(), e.what()));
  }
  std::vector<Eigen::Vector3d> cogs;
  std::vector<std::string> body_names;
  bool symmetric = true;
  for (const auto& b : hydro.at("bodies")) {
    const auto& c = b.at("cog");
    cogs.emplace_back(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>());
    body_names.push_back(b.value("name", std::string("body")));
    const double length = std::max(1.0, b.value("waterline_length", 1.0));
    const double yb = b.contains("centre_of_buoyancy") ? b["centre_of_buoyancy"].at(1).get<double>() : 1.0;
    symmetric = symmetric && std::abs(cogs.back().y()) < 1e-6 * length && std::abs(yb) < 1e-6 * length;
  }
  if (cogs.empty()) throw Error(hydro_file.string() + ": no bodies");
  const int nb = static_cast<int>(cogs.size());
  if (static_cast<int>(rao.names.size()) != 6 * nb)
    throw Error(fmt::format("{}: expected {} DOFs for {} bodies, found {}", (outd / "rao.csv").string(), 6 * nb, nb,
                            rao.names.size()));

  const std::size_t nh = rao.headings_deg.size();
  std::vector<double> beta(nh), beta_mirror(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    beta[h] = wrap_2pi(rao.headings_deg[h] / kDeg);
    beta_mirror[h] = wrap_2pi(-beta[h]);
  }

  std::vector<Response> responses;
  const std::array<spectra::ResponseKind, 3> kinds{spectra::ResponseKind::displacement, spectra::ResponseKind::velocity,
                                                   spectra::ResponseKind::acceleration};
  // Motions about each CoG; rotations in degrees. Mirror: |X_i(-beta)| = |X_i(beta)| for all six
  // (sway, roll and yaw change sign only).
  for (int b = 0; b < nb; ++b)
    for (int k = 0; k < 6; ++k) {
      const int col = 6 * b + k;
      const bool rot = k >= 3;
      for (const auto kind : kinds) {
        Response r;
        r.quantity = kind_quantity(kind);
        r.location = nb > 1 ? body_names[static_cast<std::size_t>(b)] + " CoG" : "CoG";
        const std::string& name = rao.names[static_cast<std::size_t>(col)];
        r.component = name.substr(name.find('.') == std::string::npos ? 0 : name.find('.') + 1);
        r.unit = kind_unit(kind, rot);
        r.kind = kind;
        r.omega = &rao.omega;
        for (std::size_t h = 0; h < nh; ++h) {
          r.modulus.push_back(rao.values[h].col(col).cwiseAbs() * (rot ? kDeg : 1.0));
          r.mirror_modulus.push_back(r.modulus.back());
        }
        responses.push_back(std::move(r));
      }
    }
  // Points of the first body: x_p = X_t + theta x (p - CoG). Mirror: at -beta the point p has the
  // modulus that the reflected point (x, -y, z) has at beta (vertical: theta_x r_y changes sign
  // with sway/roll/yaw; lateral does not depend on r_y).
  auto point_rao = [&](std::size_t h, const Eigen::Vector3d& r, int axis) {
    const Eigen::MatrixXcd& X = rao.values[h];
    const Eigen::VectorXcd tx = X.col(3), ty = X.col(4), tz = X.col(5);
    if (axis == 2) return Eigen::VectorXcd(X.col(2) + tx * r.y() - ty * r.x());
    return Eigen::VectorXcd(X.col(1) + tz * r.x() - tx * r.z());
  };
  for (const auto& p : cfg.points)
    for (const int axis : {2, 1})
      for (const auto kind : kinds) {
        Response r;
        r.quantity = kind_quantity(kind);
        r.location = p.name;
        r.component = axis == 2 ? "vertical" : "lateral";
        r.unit = kind_unit(kind, false);
        r.kind = kind;
        r.omega = &rao.omega;
        const Eigen::Vector3d arm = p.position - cogs[0];
        const Eigen::Vector3d arm_mirror(arm.x(), -p.position.y() - cogs[0].y(), arm.z());
        for (std::size_t h = 0; h < nh; ++h) {
          r.modulus.push_back(point_rao(h, arm, axis).cwiseAbs());
          r.mirror_modulus.push_back(point_rao(h, arm_mirror, axis).cwiseAbs());
        }
        responses.push_back(std::move(r));
      }
  // Sectional loads (loads.csv, when the run has cuts). Their headings must be the RAO headings.
  TransferTable loads;
  if (std::filesystem::exists(outd / "loads.csv")) {
    loads = read_loads_csv(outd / "loads.csv");
    std::vector<std::size_t> map(nh);
    for (std::size_t h = 0; h < nh; ++h) {
      map[h] = find_value(loads.headings_deg, rao.headings_deg[h]);
      if (map[h] == loads.headings_deg.size())
        throw Error(
            fmt::format("{}: no loads at heading {:g} deg", (outd / "loads.csv").string(), rao.headings_deg[h]));
    }
    for (std::size_t s = 0; s < loads.names.size(); ++s) {
      Response r;
      const std::string& n = loads.names[s];
      r.quantity = "load";
      r.location = n.substr(0, n.find('|'));
      r.component = n.substr(n.find('|') + 1);
      r.unit = loads.units[s].substr(0, loads.units[s].size() - 2);
      r.omega = &loads.omega;
      for (std::size_t h = 0; h < nh; ++h) {
        r.modulus.push_back(loads.values[map[h]].col(static_cast<Eigen::Index>(s)).cwiseAbs());
        r.mirror_modulus.push_back(r.modulus.back());
      }
      responses.push_back(std::move(r));
    }
  }

  // Headings around the circle for short-crested seas: the actual ones, plus the mirrors -beta of
  // a symmetric hull that are not already there.
  struct CircleHeading {
    double beta;
    std::size_t source;
    bool mirror;
  };
  std::vector<CircleHeading> circle;
  for (std::size_t h = 0; h < nh; ++h) circle.push_back({beta[h], h, false});
  const bool short_crested = cfg.spreading_s > 0;
  if (short_crested && symmetric)
    for (std::size_t h = 0; h < nh; ++h) {
      bool present = false;
      for (const auto& c : circle)
        present = present || std::abs(std::remainder(c.beta - beta_mirror[h], 2 * kPi)) < 1e-6;
      if (!present) {
        circle.push_back({beta_mirror[h], h, true});
        summary.mirrored = true;
      }
    }
  std::sort(circle.begin(), circle.end(), [](const auto& a, const auto& b) { return a.beta < b.beta; });
  Eigen::VectorXd circle_beta(static_cast<Eigen::Index>(circle.size()));
  for (std::size_t i = 0; i < circle.size(); ++i) circle_beta(static_cast<Eigen::Index>(i)) = circle[i].beta;
  // A direction is covered when the gap between its neighbouring RAO headings is at most 90 deg
  // (the library's own warning threshold for linear interpolation in heading).
  auto covered = [&](double theta) {
    theta = wrap_2pi(theta);
    const std::size_t n = circle.size();
    if (n == 0) return false;
    for (std::size_t i = 0; i < n; ++i) {
      const double lo = circle[i].beta, hi = i + 1 < n ? circle[i + 1].beta : circle[0].beta + 2 * kPi;
      const double t = theta < lo ? theta + 2 * kPi : theta;
      if (t >= lo - 1e-12 && t <= hi + 1e-12) return hi - lo <= kPi / 2 + 1e-9;
    }
    return false;
  };
  constexpr int kBins = 36;

  // Library warnings, grouped: the missed wave energy is the same text for every response of a
  // sea state; the coarse-RAO check is summarised by its count and worst case.
  std::map<std::string, int> warning_count;
  std::vector<std::string> warning_order;
  struct Coarse {
    int count = 0;
    double worst = 0;
    std::string where;
  };
  std::map<std::size_t, Coarse> coarse;
  std::size_t current_sea = 0;
  int responses_per_sea = 0;
  auto warn = [&](const std::string& context, const std::vector<std::string>& ws) {
    for (const auto& w : ws) {
      std::string key = fmt::format("sea state {} {}: {}", current_sea + 1, context, w);
      if (w.find("lies outside the RAO frequency range") != std::string::npos) {
        key = fmt::format("sea state {}: {}", current_sea + 1, w);
      } else if (const auto at = w.find("differ by ");
                 w.find("too coarse") != std::string::npos && at != std::string::npos) {
        Coarse& c = coarse[current_sea];
        ++c.count;
        const double pct = std::atof(w.c_str() + at + 10);
        if (pct > c.worst) c.worst = pct, c.where = context;
        continue;
      }
      if (warning_count[key]++ == 0) warning_order.push_back(key);
    }
  };

  const double duration = cfg.duration_hours * 3600.0;
  // k(omega) for the finite-depth encounter frequency, memoised: every response, heading and sea
  // state evaluates it at the same quadrature nodes (single-threaded here).
  std::function<double(double)> wavenumber;
  if (std::isfinite(cfg.depth)) {
    auto memo = std::make_shared<std::unordered_map<double, double>>();
    const double g = cfg.g, depth = cfg.depth;
    wavenumber = [memo, g, depth](double w) {
      const auto it = memo->find(w);
      if (it != memo->end()) return it->second;
      const double k = solver::wave_number(w, g, depth);
      memo->emplace(w, k);
      return k;
    };
  }
  std::vector<std::string> header{
      fmt::format("seabem short-term response statistics — job '{}' {}", cfg.job,
                  cfg.title.empty() ? "" : "(" + cfg.title + ")"),
      fmt::format("deck: {}", cfg.deck.string()),
      "statistics of a zero-mean Gaussian narrow-band response (Rayleigh amplitudes); per metre of wave amplitude RAOs "
      "of rao.csv / loads.csv",
      "m_n = int |H(omega)|^2 S(omega) |omega_e|^n d omega over the solved frequency range (zero outside it), omega = "
      "wave frequency (rad/s)",
      std::isfinite(cfg.depth)
          ? fmt::format(
                "encounter frequency (finite depth h = {:g} m, as in the RAOs): omega_e = omega - k U cos(beta), "
                "omega^2 = g k tanh(k h), U = speed, beta = heading = direction of wave PROPAGATION (180 = head seas)",
                cfg.depth)
          : std::string("encounter frequency (deep water): omega_e = omega - omega^2 U cos(beta) / g, U = speed, beta "
                        "= heading = direction of wave PROPAGATION (180 = head seas)"),
      "significant_amplitude = 2 sqrt(m0); significant_double_amplitude = 4 sqrt(m0); Tz = 2 pi sqrt(m0/m2); "
      "most_probable_maximum = sqrt(2 m0 ln(T/Tz)), T = duration",
      "velocity / acceleration: |omega_e| and omega_e^2 times the motion RAO; points: x_p = X + theta x (p - CoG) of "
      "the first body, vertical = z, lateral = y",
      "units: motion m or deg (rotations in degrees), velocity m/s or deg/s, acceleration m/s^2 or deg/s^2, load N or "
      "N m; m2 and m4 in unit^2 rad^2/s^2 and unit^2 rad^4/s^4",
      "spectra: ITTC = ITTC 1978 (Hs, T1) A = 173 Hs^2/T1^4, B = 691/T1^4; BRET = Bretschneider (Hs, Tp); JONS = "
      "JONSWAP (Hs, Tp, gamma, numerical normalisation); "
      "PM = Pierson-Moskowitz (Hs); SS n = Bretschneider with the Hs and Tp of the sea-state table (Bales 1983); OCHI "
      "= Ochi-Hubble components (Hs Tp lambda); one-sided S(omega) in m^2 s/rad (docs/spectra.md)",
      fmt::format("crest: long = long-crested at the heading; short = cos^2s spreading about the heading, s = {:g}, {} "
                  "direction bins over +-90 deg",
                  cfg.spreading_s, kBins),
      fmt::format("duration T = {:g} h; speed U = {:g} m/s; g = {:g} m/s^2", cfg.duration_hours, rao.speed, cfg.g),
  };
  if (summary.mirrored)
    header.push_back(
        "short-crested seas: the hull is port/starboard symmetric (CoG and CoB on y = 0), so the RAO moduli at the "
        "mirrored headings "
        "-beta were taken from beta (points: from the reflected point (x, -y, z))");

  CsvTable table({}, {"sea_state",
                      "label",
                      "spectrum",
                      "wmo_code",
                      "hs",
                      "tp",
                      "heading_deg",
                      "crest",
                      "quantity",
                      "location",
                      "component",
                      "unit",
                      "m0",
                      "m2",
                      "m4",
                      "significant_amplitude",
                      "significant_double_amplitude",
                      "zero_upcrossing_period",
                      "most_probable_maximum",
                      "duration_h",
                      "missed_wave_energy"});
  CsvTable spectra_table({fmt::format("seabem wave spectra used for the statistics — job '{}'", cfg.job),
                          "one-sided S(omega), m^2 s/rad, omega = wave frequency rad/s (docs/spectra.md)"},
                         {"sea_state", "label", "omega", "density"});
  std::vector<int> skipped_short;
  for (std::size_t si = 0; si < cfg.sea_states.size(); ++si) {
    const SeaStateSpec& sea = cfg.sea_states[si];
    current_sea = si;
    responses_per_sea = 0;
    const spectra::WaveSpectrum spectrum = spectrum_of(sea, cfg.g);
    const double hs = sea.kind == "SS" ? spectra::sea_state(sea.number).hs : sea.hs;
    std::string ochi_label = "OCHI";
    for (const auto& c : sea.ochi) ochi_label += fmt::format(" (Hs {:g} Tp {:g} lambda {:g})", c[0], c[1], c[2]);
    const std::string label =
        sea.kind == "OCHI" ? ochi_label
        : sea.kind == "SS" ? fmt::format("SS {}", sea.number)
        : sea.kind == "PM" ? fmt::format("PM Hs {:g}", sea.hs)
        : sea.kind == "JONS"
            ? fmt::format("JONS Hs {:g} Tp {:g} gamma {:g}", sea.hs, sea.period, sea.gamma)
            : fmt::format("{} Hs {:g} {} {:g}", sea.kind, sea.hs, sea.kind == "ITTC" ? "T1" : "Tp", sea.period);
    header.push_back(fmt::format("sea state {}: {} = {}", si + 1, label, no_commas(spectrum.description)));
    for (int i = 1; i <= 600; ++i) {
      const double w = 0.01 * i;
      spectra_table.row(
          {std::to_string(si + 1), label, CsvTable::num(w), CsvTable::num(spectra::spectral_density(spectrum, w))});
    }
    for (std::size_t h = 0; h < nh; ++h) {
      bool short_ok = false;
      std::vector<spectra::DirectionBin> bins;
      if (short_crested) {
        bins = spectra::discretise_spreading({spectra::SpreadingForm::cos_power, cfg.spreading_s, beta[h]}, kBins);
        short_ok = true;
        for (const auto& bin : bins) short_ok = short_ok && (bin.weight < 1e-12 || covered(bin.direction));
        if (!short_ok && si == 0) skipped_short.push_back(static_cast<int>(h));
      }
      for (const Response& r : responses) {
        spectra::ResponseOptions opt;
        opt.speed = rao.speed;
        opt.heading = beta[h];
        opt.g = cfg.g;
        if (std::isfinite(cfg.depth)) opt.wavenumber = wavenumber;  // finite-depth omega_e, as in the RAOs
        opt.kind = r.kind;
        opt.duration = duration;
        const Eigen::Map<const Eigen::VectorXd> omega(r.omega->data(), static_cast<Eigen::Index>(r.omega->size()));
        auto emit = [&](const spectra::ResponseStatistics& st, const char* crest) {
          table.row({std::to_string(si + 1),
                     label,
                     no_commas(spectrum.description),
                     std::to_string(wmo_code(hs)),
                     CsvTable::num(hs),
                     CsvTable::num(spectrum.tp),
                     CsvTable::num(rao.headings_deg[h]),
                     crest,
                     r.quantity,
                     r.location,
                     r.component,
                     r.unit,
                     CsvTable::num(st.m0),
                     CsvTable::num(st.m2),
                     CsvTable::num(st.m4),
                     CsvTable::num(st.significant_amplitude),
                     CsvTable::num(st.significant_double_amplitude),
                     CsvTable::num(st.zero_upcrossing_period),
                     CsvTable::num(st.most_probable_maximum),
                     CsvTable::num(cfg.duration_hours),
                     CsvTable::num(st.wave_m0_missed_fraction)});
          ++summary.rows;
          ++responses_per_sea;
        };
        const std::string context =
            fmt::format("heading {:g} {} {} {}", rao.headings_deg[h], r.quantity, r.location, r.component);
        // An identically zero transfer function (e.g. a DOF the run did not excite) needs no quadrature.
        bool zero = true;
        for (std::size_t k = 0; k < nh && zero; ++k)
          zero = r.modulus[k].maxCoeff() == 0.0 && r.mirror_modulus[k].maxCoeff() == 0.0;
        if (zero) {
          const auto st = spectra::statistics_from_moments(0.0, 0.0, 0.0, duration);
          emit(st, "long");
          if (short_ok) emit(st, "short");
          continue;
        }
        const auto lc = spectra::response_statistics(omega, r.modulus[h], spectrum, opt);
        warn(context, lc.warnings);
        emit(lc, "long");
        if (short_ok) {
          Eigen::MatrixXd m(static_cast<Eigen::Index>(circle.size()), omega.size());
          for (std::size_t c = 0; c < circle.size(); ++c)
            m.row(static_cast<Eigen::Index>(c)) =
                (circle[c].mirror ? r.mirror_modulus[circle[c].source] : r.modulus[circle[c].source]).transpose();
          const auto sc = spectra::short_crested_response_statistics(omega, circle_beta, m, spectrum, bins, opt);
          warn(context + " short-crested", sc.warnings);
          emit(sc, "short");
        }
      }
    }
    if (const auto it = coarse.find(si); it != coarse.end())
      warning_order.push_back(
          fmt::format("sea state {}: RAO frequencies too coarse for {} of {} long- and short-crested responses (m0 "
                      "with linear and monotone-cubic "
                      "interpolation of |H|^2 differ by more than 2 %, worst {:.3g} % for {}); refine the frequencies "
                      "near the response peaks",
                      si + 1, it->second.count, responses_per_sea, it->second.worst, it->second.where));
  }
  if (!skipped_short.empty()) {
    std::string list;
    for (const int h : skipped_short)
      list += fmt::format("{}{:g}", list.empty() ? "" : ", ", rao.headings_deg[static_cast<std::size_t>(h)]);
    summary.warnings.push_back(fmt::format(
        "short-crested statistics not computed at headings {} deg: the spreading reaches directions in a gap wider "
        "than 90 deg "
        "between solved headings (solve headings around the circle{})",
        list, symmetric ? "" : "; the hull is not port/starboard symmetric, so no mirrored headings were used"));
  }
  constexpr std::size_t kMaxWarnings = 20;
  for (std::size_t i = 0; i < warning_order.size() && i < kMaxWarnings; ++i) {
    const auto n = warning_count.find(warning_order[i]);
    summary.warnings.push_back(n != warning_count.end() && n->second > 1
                                   ? fmt::format("{} ({} responses)", warning_order[i], n->second)
                                   : warning_order[i]);
  }
  if (warning_order.size() > kMaxWarnings)
    summary.warnings.push_back(fmt::format("... and {} more response warnings", warning_order.size() - kMaxWarnings));
  for (const auto& w : summary.warnings) header.push_back("warning: " + no_commas(w));

  CsvTable out(header, {"sea_state",
                        "label",
                        "spectrum",
                        "wmo_code",
                        "hs",
                        "tp",
                        "heading_deg",
                        "crest",
                        "quantity",
                        "location",
                        "component",
                        "unit",
                        "m0",
                        "m2",
                        "m4",
                        "significant_amplitude",
                        "significant_double_amplitude",
                        "zero_upcrossing_period",
                        "most_probable_maximum",
                        "duration_h",
                        "missed_wave_energy"});
  // CsvTable has no header setter: rebuild the text with the final header.
  std::string text = out.text();
  const std::string body = table.text();
  text += body.substr(body.find('\n') + 1);
  atomic_write(outd / "statistics.csv", text);
  spectra_table.write(outd / "spectra.csv");
  return summary;
}

}  // namespace seabem::app
