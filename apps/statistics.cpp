// SPDX-License-Identifier: GPL-3.0-or-later
// Sea-state statistics of a run (docs/report.md), from the run's results in memory or from the
// files of a run folder (the same StatisticsInput record either way).
#include "statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <unordered_map>

#include "bodies.hpp"
#include "motions.hpp"
#include "run_outputs.hpp"
#include "sectional_loads.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/spectra/response.hpp"
#include "seabem/version.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {
namespace {

using io::CsvTable;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr int kBins = 36;
constexpr std::array<spectra::ResponseKind, 3> kKinds{
    spectra::ResponseKind::displacement, spectra::ResponseKind::velocity, spectra::ResponseKind::acceleration};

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

std::string load_unit(const std::string& component) {
  return component.find("moment") != std::string::npos ? "N m/m" : "N/m";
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

Response make_response(spectra::ResponseKind kind, std::string location, std::string component, std::string unit,
                       const std::vector<double>& omega) {
  Response r;
  r.quantity = kind_quantity(kind);
  r.location = std::move(location);
  r.component = std::move(component);
  r.unit = std::move(unit);
  r.kind = kind;
  r.omega = &omega;
  return r;
}

/// Motions about each CoG; rotations in degrees. Mirror: |X_i(-beta)| = |X_i(beta)| for all six
/// (sway, roll and yaw change sign only).
void add_motion_responses(const StatisticsInput& in, std::vector<Response>& out) {
  const std::size_t nb = in.bodies.size(), nh = in.rao.headings_deg.size();
  for (std::size_t b = 0; b < nb; ++b)
    for (int k = 0; k < 6 && !in.bodies[b].fixed; ++k) {
      const auto col = static_cast<Eigen::Index>(6 * b) + k;
      const bool rot = is_rotation(k);
      for (const auto kind : kKinds) {
        Response r = make_response(kind, motion_location(in, b), kDofNames[static_cast<std::size_t>(k)],
                                   kind_unit(kind, rot), in.rao.omega);
        for (std::size_t h = 0; h < nh; ++h) {
          r.modulus.push_back(in.rao.values[h].col(col).cwiseAbs() * (rot ? kDeg : 1.0));
          r.mirror_modulus.push_back(r.modulus.back());
        }
        out.push_back(std::move(r));
      }
    }
}

/// Points of the first body: x_p = X_t + theta x (p - CoG). Mirror: at -beta the point p has the
/// modulus that the reflected point (x, -y, z) has at beta (vertical: theta_x r_y changes sign
/// with sway/roll/yaw; lateral does not depend on r_y).
void add_point_responses(const RunConfig& cfg, const StatisticsInput& in, std::vector<Response>& out) {
  const auto point_rao = [&](std::size_t h, const Eigen::Vector3d& r, int axis) {
    const Eigen::MatrixXcd& X = in.rao.values[h];
    const Eigen::VectorXcd tx = X.col(3), ty = X.col(4), tz = X.col(5);
    if (axis == 2) return Eigen::VectorXcd(X.col(2) + tx * r.y() - ty * r.x());
    return Eigen::VectorXcd(X.col(1) + tz * r.x() - tx * r.z());
  };
  const Eigen::Vector3d& cog = in.bodies.front().cog;
  if (in.bodies.front().fixed) return;  // points of a fixed body do not move
  for (const auto& p : cfg.points)
    for (const int axis : {2, 1})
      for (const auto kind : kKinds) {
        Response r =
            make_response(kind, p.name, axis == 2 ? "vertical" : "lateral", kind_unit(kind, false), in.rao.omega);
        const Eigen::Vector3d arm = p.position - cog;
        const Eigen::Vector3d arm_mirror(arm.x(), -p.position.y() - cog.y(), arm.z());
        for (std::size_t h = 0; h < in.rao.headings_deg.size(); ++h) {
          r.modulus.push_back(point_rao(h, arm, axis).cwiseAbs());
          r.mirror_modulus.push_back(point_rao(h, arm_mirror, axis).cwiseAbs());
        }
        out.push_back(std::move(r));
      }
}

/// Sectional loads (when the run has cuts); their headings must be the RAO headings.
void add_load_responses(const StatisticsInput& in, std::vector<Response>& out) {
  if (!in.loads) return;
  const io::TransferTable& loads = *in.loads;
  const std::size_t nh = in.rao.headings_deg.size();
  std::vector<std::size_t> map(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    map[h] = io::find_value(loads.headings_deg, in.rao.headings_deg[h]);
    if (map[h] == loads.headings_deg.size())
      throw Error(fmt::format("loads: no loads at heading {:g} deg", in.rao.headings_deg[h]));
  }
  for (std::size_t s = 0; s < loads.series(); ++s) {
    const std::string& unit = loads.units[s];
    Response r = make_response(spectra::ResponseKind::displacement, loads.locations[s], loads.components[s],
                               unit.substr(0, unit.size() - 2), loads.omega);
    r.quantity = "load";
    for (std::size_t h = 0; h < nh; ++h) {
      r.modulus.push_back(loads.values[map[h]].col(static_cast<Eigen::Index>(s)).cwiseAbs());
      r.mirror_modulus.push_back(r.modulus.back());
    }
    out.push_back(std::move(r));
  }
}

/// Headings around the circle for short-crested seas: the actual ones, plus the mirrors -beta of a
/// symmetric hull that are not already there.
struct HeadingCircle {
  struct Entry {
    double beta;
    std::size_t source;
    bool mirror;
  };
  std::vector<Entry> entries;
  Eigen::VectorXd beta;
  bool mirrored = false;

  /// A direction is covered when the gap between its neighbouring RAO headings is at most 90 deg
  /// (the library's own warning threshold for linear interpolation in heading).
  bool covered(double theta) const {
    theta = wrap_2pi(theta);
    const std::size_t n = entries.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double lo = entries[i].beta, hi = i + 1 < n ? entries[i + 1].beta : entries[0].beta + 2 * kPi;
      const double t = theta < lo ? theta + 2 * kPi : theta;
      if (t >= lo - 1e-12 && t <= hi + 1e-12) return hi - lo <= kPi / 2 + 1e-9;
    }
    return false;
  }
};

HeadingCircle heading_circle(const std::vector<double>& beta, bool add_mirrors) {
  HeadingCircle c;
  for (std::size_t h = 0; h < beta.size(); ++h) c.entries.push_back({beta[h], h, false});
  if (add_mirrors)
    for (std::size_t h = 0; h < beta.size(); ++h) {
      const double m = wrap_2pi(-beta[h]);
      bool present = false;
      for (const auto& e : c.entries) present = present || std::abs(std::remainder(e.beta - m, 2 * kPi)) < 1e-6;
      if (!present) {
        c.entries.push_back({m, h, true});
        c.mirrored = true;
      }
    }
  std::sort(c.entries.begin(), c.entries.end(), [](const auto& a, const auto& b) { return a.beta < b.beta; });
  c.beta.resize(static_cast<Eigen::Index>(c.entries.size()));
  for (std::size_t i = 0; i < c.entries.size(); ++i) c.beta(static_cast<Eigen::Index>(i)) = c.entries[i].beta;
  return c;
}

/// Library warnings, grouped: the missed wave energy is the same text for every response of a sea
/// state; the coarse-RAO check is summarised by its count and worst case.
class WarningGroups {
 public:
  void add(std::size_t sea, const std::string& context, const std::vector<std::string>& ws) {
    for (const auto& w : ws) {
      std::string key = fmt::format("sea state {} {}: {}", sea + 1, context, w);
      if (w.find("lies outside the RAO frequency range") != std::string::npos) {
        key = fmt::format("sea state {}: {}", sea + 1, w);
      } else if (const auto at = w.find("differ by ");
                 w.find("too coarse") != std::string::npos && at != std::string::npos) {
        Coarse& c = coarse_[sea];
        ++c.count;
        const double pct = std::atof(w.c_str() + at + 10);
        if (pct > c.worst) c.worst = pct, c.where = context;
        continue;
      }
      if (count_[key]++ == 0) order_.push_back(key);
    }
  }
  /// The coarse-RAO summary of a finished sea state.
  void end_sea_state(std::size_t sea, int responses) {
    const auto it = coarse_.find(sea);
    if (it == coarse_.end()) return;
    order_.push_back(fmt::format(
        "sea state {}: RAO frequencies too coarse for {} of {} long- and short-crested responses (m0 with linear and "
        "monotone-cubic interpolation of |H|^2 differ by more than 2 %, worst {:.3g} % for {}); refine the "
        "frequencies near the response peaks",
        sea + 1, it->second.count, responses, it->second.worst, it->second.where));
  }
  /// At most max_shown, with their counts.
  std::vector<std::string> lines(std::size_t max_shown) const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < order_.size() && i < max_shown; ++i) {
      const auto n = count_.find(order_[i]);
      out.push_back(n != count_.end() && n->second > 1 ? fmt::format("{} ({} responses)", order_[i], n->second)
                                                       : order_[i]);
    }
    if (order_.size() > max_shown)
      out.push_back(fmt::format("... and {} more response warnings", order_.size() - max_shown));
    return out;
  }

 private:
  struct Coarse {
    int count = 0;
    double worst = 0;
    std::string where;
  };
  std::map<std::string, int> count_;
  std::vector<std::string> order_;
  std::map<std::size_t, Coarse> coarse_;
};

/// k(omega) for the finite-depth encounter frequency, memoised: every response, heading and sea
/// state evaluates it at the same quadrature nodes (single-threaded here). Empty in deep water.
std::function<double(double)> memoised_wavenumber(const RunConfig& cfg) {
  if (!std::isfinite(cfg.depth)) return {};
  auto memo = std::make_shared<std::unordered_map<double, double>>();
  const double g = cfg.g, depth = cfg.depth;
  return [memo, g, depth](double w) {
    const auto it = memo->find(w);
    if (it != memo->end()) return it->second;
    const double k = wave_number(w, g, depth);
    memo->emplace(w, k);
    return k;
  };
}

/// "natural period <dof>: T_n = ... s (omega_n = ... rad/s)" of each DOF with restoring, then the
/// condition they hold for (summary.json's; docs/motions.md).
std::vector<std::string> natural_period_lines(const StatisticsInput& in) {
  std::vector<std::string> h;
  for (const auto& n : in.natural_periods)
    h.push_back(fmt::format("natural period {}: T_n = {:.6g} s (omega_n = {:.6g} rad/s)", n.dof,
                            2 * std::numbers::pi / n.omega_n, n.omega_n));
  if (!h.empty())
    h.push_back("natural periods: root of C_ii + C_ext_ii - omega^2 (M_ii + A_ii(omega)) (summary.json); " +
                no_commas(in.natural_period_condition));
  return h;
}

std::vector<std::string> statistics_header(const RunConfig& cfg, const StatisticsInput& in) {
  const double speed = in.speed;
  std::vector<std::string> h = output_title(cfg, "short-term response statistics");
  h.insert(
      h.end(),
      {"statistics of a zero-mean Gaussian narrow-band response (Rayleigh amplitudes); per metre of wave amplitude "
       "RAOs of rao.csv / loads.csv",
       "m_n = int |H(omega)|^2 S(omega) |omega_e|^n d omega over the solved frequency range (zero outside it), omega "
       "= wave frequency (rad/s)",
       std::isfinite(cfg.depth)
           ? fmt::format(
                 "encounter frequency (finite depth h = {:g} m, as in the RAOs): omega_e = omega - k U cos(beta), "
                 "omega^2 = g k tanh(k h), U = speed, beta = heading = direction of wave PROPAGATION (180 = head "
                 "seas)",
                 cfg.depth)
           : std::string("encounter frequency (deep water): omega_e = omega - omega^2 U cos(beta) / g, U = speed, "
                         "beta = heading = direction of wave PROPAGATION (180 = head seas)"),
       "significant_amplitude = 2 sqrt(m0); significant_double_amplitude = 4 sqrt(m0); Tz = 2 pi sqrt(m0/m2); "
       "most_probable_maximum = sqrt(2 m0 ln(T/Tz)), T = duration",
       "velocity / acceleration: |omega_e| and omega_e^2 times the motion RAO; points: x_p = X + theta x (p - CoG) of "
       "the first body, vertical = z, lateral = y",
       "units: motion m or deg (rotations in degrees), velocity m/s or deg/s, acceleration m/s^2 or deg/s^2, load N "
       "or N m; m2 and m4 in unit^2 rad^2/s^2 and unit^2 rad^4/s^4",
       "spectra: ITTC = ITTC 1978 (Hs, T1) A = 173 Hs^2/T1^4, B = 691/T1^4; BRET = Bretschneider (Hs, Tp); JONS = "
       "JONSWAP (Hs, Tp, gamma, numerical normalisation); "
       "PM = Pierson-Moskowitz (Hs); SS n = Bretschneider with the Hs and Tp of the sea-state table (Bales 1983); "
       "OCHI = Ochi-Hubble components (Hs Tp lambda); one-sided S(omega) in m^2 s/rad (docs/spectra.md)",
       fmt::format("crest: long = long-crested at the heading; short = cos^2s spreading about the heading, s = {:g}, "
                   "{} direction bins over +-90 deg",
                   cfg.spreading_s, kBins),
       fmt::format("duration T = {:g} h; speed U = {:g} m/s; g = {:g} m/s^2", cfg.duration_hours, speed, cfg.g)});
  for (auto& line : natural_period_lines(in)) h.push_back(std::move(line));
  return h;
}

std::string sea_state_label(const SeaStateSpec& sea) {
  if (sea.kind == "OCHI") {
    std::string label = "OCHI";
    for (const auto& c : sea.ochi) label += fmt::format(" (Hs {:g} Tp {:g} lambda {:g})", c[0], c[1], c[2]);
    return label;
  }
  if (sea.kind == "SS") return fmt::format("SS {}", sea.number);
  if (sea.kind == "PM") return fmt::format("PM Hs {:g}", sea.hs);
  if (sea.kind == "JONS") return fmt::format("JONS Hs {:g} Tp {:g} gamma {:g}", sea.hs, sea.period, sea.gamma);
  return fmt::format("{} Hs {:g} {} {:g}", sea.kind, sea.hs, sea.kind == "ITTC" ? "T1" : "Tp", sea.period);
}

const std::vector<std::string>& statistics_columns() {
  static const std::vector<std::string> c{"sea_state",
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
                                          "missed_wave_energy"};
  return c;
}

/// Everything one sea state needs while its rows are computed.
struct SeaState {
  std::size_t index = 0;
  std::string label;
  spectra::WaveSpectrum spectrum;
  double hs = 0;
};

struct Evaluation {
  const RunConfig& cfg;
  const StatisticsInput& in;
  const std::vector<Response>& responses;
  const HeadingCircle& circle;
  std::vector<double> beta;
  std::function<double(double)> wavenumber;
  StatisticsTables& out;
  WarningGroups& warnings;
  const StatisticsFilter& filter;
  std::vector<int> skipped_short;
  int responses_per_sea = 0;
};

void emit(Evaluation& ev, const SeaState& sea, std::size_t h, const Response& r, const spectra::ResponseStatistics& st,
          const char* crest) {
  ev.out.statistics.row({std::to_string(sea.index + 1),
                         sea.label,
                         no_commas(sea.spectrum.description),
                         std::to_string(wmo_code(sea.hs)),
                         CsvTable::num(sea.hs),
                         CsvTable::num(sea.spectrum.tp),
                         CsvTable::num(ev.in.rao.headings_deg[h]),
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
                         CsvTable::num(ev.cfg.duration_hours),
                         CsvTable::num(st.wave_m0_missed_fraction)});
  ++ev.responses_per_sea;
}

/// The long- (and short-, when short_ok) crested rows of one response at heading h.
void response_rows(Evaluation& ev, const SeaState& sea, std::size_t h, const Response& r,
                   const std::vector<spectra::DirectionBin>& bins, bool short_ok) {
  spectra::ResponseOptions opt;
  opt.speed = ev.in.speed;
  opt.heading = ev.beta[h];
  opt.g = ev.cfg.g;
  if (ev.wavenumber) opt.wavenumber = ev.wavenumber;  // finite-depth omega_e, as in the RAOs
  opt.kind = r.kind;
  opt.duration = ev.cfg.duration_hours * 3600.0;
  const Eigen::Map<const Eigen::VectorXd> omega(r.omega->data(), static_cast<Eigen::Index>(r.omega->size()));
  const std::string context =
      fmt::format("heading {:g} {} {} {}", ev.in.rao.headings_deg[h], r.quantity, r.location, r.component);
  // An identically zero transfer function (e.g. a DOF the run did not excite) needs no quadrature.
  bool zero = true;
  for (std::size_t k = 0; k < r.modulus.size() && zero; ++k)
    zero = r.modulus[k].maxCoeff() == 0.0 && r.mirror_modulus[k].maxCoeff() == 0.0;
  if (zero) {
    const auto st = spectra::statistics_from_moments(0.0, 0.0, 0.0, opt.duration);
    if (ev.filter.crest != "short") emit(ev, sea, h, r, st, "long");
    if (short_ok && ev.filter.crest != "long") emit(ev, sea, h, r, st, "short");
    return;
  }
  if (ev.filter.crest != "short") {
    const auto lc = spectra::response_statistics(omega, r.modulus[h], sea.spectrum, opt);
    ev.warnings.add(sea.index, context, lc.warnings);
    emit(ev, sea, h, r, lc, "long");
  }
  if (!short_ok || ev.filter.crest == "long") return;
  const auto& entries = ev.circle.entries;
  Eigen::MatrixXd m(static_cast<Eigen::Index>(entries.size()), omega.size());
  for (std::size_t c = 0; c < entries.size(); ++c)
    m.row(static_cast<Eigen::Index>(c)) =
        (entries[c].mirror ? r.mirror_modulus[entries[c].source] : r.modulus[entries[c].source]).transpose();
  const auto sc = spectra::short_crested_response_statistics(omega, ev.circle.beta, m, sea.spectrum, bins, opt);
  ev.warnings.add(sea.index, context + " short-crested", sc.warnings);
  emit(ev, sea, h, r, sc, "short");
}

void sea_state_rows(Evaluation& ev, std::size_t si) {
  const SeaStateSpec& spec = ev.cfg.sea_states[si];
  SeaState sea{si, sea_state_label(spec), spectrum_of(spec, ev.cfg.g),
               spec.kind == "SS" ? spectra::sea_state(spec.number).hs : spec.hs};
  ev.out.statistics.add_header(
      fmt::format("sea state {}: {} = {}", si + 1, sea.label, no_commas(sea.spectrum.description)));
  for (int i = 1; i <= 600; ++i) {
    const double w = 0.01 * i;
    ev.out.spectra.row({std::to_string(si + 1), sea.label, CsvTable::num(w),
                        CsvTable::num(spectra::spectral_density(sea.spectrum, w))});
  }
  ev.responses_per_sea = 0;
  for (std::size_t h = 0; h < ev.beta.size(); ++h) {
    if (ev.filter.heading && *ev.filter.heading != h) continue;
    bool short_ok = false;
    std::vector<spectra::DirectionBin> bins;
    if (ev.cfg.spreading_s > 0) {
      bins = spectra::discretise_spreading({spectra::SpreadingForm::cos_power, ev.cfg.spreading_s, ev.beta[h]}, kBins);
      short_ok = true;
      for (const auto& bin : bins) short_ok = short_ok && (bin.weight < 1e-12 || ev.circle.covered(bin.direction));
      if (!short_ok && si == 0) ev.skipped_short.push_back(static_cast<int>(h));
    }
    for (const Response& r : ev.responses) response_rows(ev, sea, h, r, bins, short_ok);
  }
  ev.warnings.end_sea_state(si, ev.responses_per_sea);
}

bool port_starboard_symmetric(const StatisticsInput& in) {
  bool symmetric = true;
  for (const auto& b : in.bodies) {
    const double length = std::max(1.0, b.waterline_length);
    symmetric = symmetric && std::abs(b.cog.y()) < 1e-6 * length && std::abs(b.centre_of_buoyancy.y()) < 1e-6 * length;
  }
  return symmetric;
}

std::string skipped_warning(const StatisticsInput& in, const std::vector<int>& skipped, bool symmetric) {
  std::string list;
  for (const int h : skipped)
    list += fmt::format("{}{:g}", list.empty() ? "" : ", ", in.rao.headings_deg[static_cast<std::size_t>(h)]);
  return fmt::format(
      "short-crested statistics not computed at headings {} deg: the spreading reaches directions in a gap wider "
      "than 90 deg "
      "between solved headings (solve headings around the circle{})",
      list, symmetric ? "" : "; the hull is not port/starboard symmetric, so no mirrored headings were used");
}

/// The RAOs of the pairs on their (omega, heading) grid, series k = DOF k.
io::TransferTable rao_transfer_table(const PreparedBodies& bodies, const WavePairs& pairs, const Motions& motions,
                                     const std::vector<double>& headings) {
  std::vector<double> omega;
  for (const auto& p : pairs.pairs)
    if (io::find_value(omega, p.omega) == omega.size()) omega.push_back(p.omega);
  const std::vector<std::string> names = dof_names(bodies.names());
  std::vector<std::string> units;
  for (std::size_t k = 0; k < names.size(); ++k) units.push_back(is_rotation(static_cast<int>(k)) ? "rad/m" : "m/m");
  io::TransferTable t =
      io::empty_transfer_table(std::move(omega), headings, std::vector<std::string>(names.size()), names, units);
  for (std::size_t i = 0; i < pairs.pairs.size(); ++i)
    for (std::size_t k = 0; k < names.size(); ++k)
      io::set_value(t, pairs.pairs[i].omega, pairs.pairs[i].heading_deg, k,
                    motions.pair_rao[i](static_cast<Eigen::Index>(k)));
  io::require_complete(t, "RAO", "the run's RAOs");
  return t;
}

/// A pair left out of the response (NaN loads, wave_pairs.hpp) counts as zero in the statistics.
std::complex<double> finite_or_zero(std::complex<double> v) { return std::isfinite(std::abs(v)) ? v : 0.0; }

/// Whether component k of cut c has a value in some pair (strip theory computes no Fx).
bool computed(const SectionalLoads& loads, std::size_t c, Eigen::Index k) {
  for (const auto& fl : loads.frequencies)
    if (fl.cuts[c].load.col(k).array().abs().isFinite().any()) return true;
  return false;
}

/// The sectional loads on their (omega, heading) grid, series (cut, component) of the components
/// computed.
io::TransferTable loads_transfer_table(const SectionalLoads& loads, const std::vector<double>& headings) {
  std::vector<double> omega;
  std::vector<std::string> cuts, components, units;
  std::vector<std::pair<std::size_t, Eigen::Index>> series;  // (cut, component)
  for (const auto& fl : loads.frequencies) omega.push_back(fl.omega);
  if (!loads.frequencies.empty())
    for (std::size_t c = 0; c < loads.frequencies.front().cuts.size(); ++c) {
      const loads::CutLoads& cl = loads.frequencies.front().cuts[c];
      const auto& names = loads::component_names(cl.cut.kind);
      for (Eigen::Index k = 0; k < 6; ++k) {
        if (!computed(loads, c, k)) continue;
        series.emplace_back(c, k);
        cuts.push_back(cl.cut.name);
        components.push_back(names[static_cast<std::size_t>(k)]);
        units.push_back(load_unit(components.back()));
      }
    }
  io::TransferTable t =
      io::empty_transfer_table(std::move(omega), headings, std::move(cuts), std::move(components), std::move(units));
  for (const auto& fl : loads.frequencies)
    for (std::size_t s = 0; s < series.size(); ++s)
      for (std::size_t h = 0; h < headings.size(); ++h)
        io::set_value(t, fl.omega, headings[h], s,
                      finite_or_zero(fl.cuts[series[s].first].load(static_cast<Eigen::Index>(h), series[s].second)));
  io::require_complete(t, "loads", "the run's loads");
  return t;
}

/// rao.csv's table with its series in DOF order (names: seabem::dof_names of the bodies).
io::TransferTable rao_transfer_table(const CsvData& csv, const std::vector<std::string>& names) {
  const io::TransferTable read = io::transfer_table(csv, "", "dof", "unit", "RAO");
  io::TransferTable t = read;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::size_t s = read.find("", names[k]);
    if (s == read.series())
      throw InputError(csv.file.string(),
                       fmt::format("no rows of DOF '{}' (the DOFs of the bodies in hydrostatics.json)", names[k]));
    t.components[k] = read.components[s];
    t.units[k] = read.units[s];
    for (std::size_t h = 0; h < t.values.size(); ++h)
      t.values[h].col(static_cast<Eigen::Index>(k)) = read.values[h].col(static_cast<Eigen::Index>(s));
  }
  if (read.series() != names.size())
    throw InputError(csv.file.string(), fmt::format("expected {} DOFs for {} bodies, found {}", names.size(),
                                                    names.size() / 6, read.series()));
  return t;
}

}  // namespace

std::string motion_location(const StatisticsInput& in, std::size_t b) {
  return in.bodies.size() > 1 ? in.bodies[b].name + " CoG" : "CoG";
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
  throw Error("unknown sea-state kind '" + sea.kind + "'");
}

std::optional<StatisticsTables> compute_statistics(const RunConfig& cfg, const StatisticsInput& in,
                                                   const StatisticsFilter& filter) {
  if (cfg.sea_states.empty()) return std::nullopt;
  SEABEM_REQUIRE(!in.bodies.empty() && in.rao.series() == 6 * in.bodies.size(),
                 "statistics: the RAO table does not have 6 DOFs per body");
  if (in.rao.omega.size() < 2)
    throw Error(fmt::format("statistics need at least 2 solved frequencies, found {}", in.rao.omega.size()));
  std::vector<Response> responses;
  add_motion_responses(in, responses);
  add_point_responses(cfg, in, responses);
  add_load_responses(in, responses);
  const auto unwanted = [&](const Response& r) {
    const auto differs = [](const std::string& want, const std::string& have) { return !want.empty() && want != have; };
    return differs(filter.quantity, r.quantity) || differs(filter.location, r.location) ||
           differs(filter.component, r.component);
  };
  responses.erase(std::remove_if(responses.begin(), responses.end(), unwanted), responses.end());
  std::vector<double> beta;
  for (double h : in.rao.headings_deg) beta.push_back(wrap_2pi(h / kDeg));
  const bool symmetric = port_starboard_symmetric(in);
  const HeadingCircle circle = heading_circle(beta, cfg.spreading_s > 0 && symmetric);
  StatisticsTables out{
      CsvTable(statistics_header(cfg, in), statistics_columns()),
      CsvTable({fmt::format("seabem {} wave spectra used for the statistics — job '{}'", kVersion, cfg.job),
                "one-sided S(omega), m^2 s/rad, omega = wave frequency rad/s (docs/spectra.md)"},
               {"sea_state", "label", "omega", "density"}),
      circle.mirrored,
      {}};
  if (circle.mirrored)
    out.statistics.add_header(
        "short-crested seas: the hull is port/starboard symmetric (CoG and CoB on y = 0), so the RAO moduli at the "
        "mirrored headings "
        "-beta were taken from beta (points: from the reflected point (x, -y, z))");
  WarningGroups warnings;
  Evaluation ev{cfg, in, responses, circle, beta, memoised_wavenumber(cfg), out, warnings, filter, {}, 0};
  for (std::size_t si = 0; si < cfg.sea_states.size(); ++si)
    if (!filter.sea_state || *filter.sea_state == si) sea_state_rows(ev, si);
  if (!ev.skipped_short.empty()) out.warnings.push_back(skipped_warning(in, ev.skipped_short, symmetric));
  for (auto& w : warnings.lines(20)) out.warnings.push_back(std::move(w));
  for (const auto& w : out.warnings) out.statistics.add_header("warning: " + no_commas(w));
  return out;
}

void write_statistics(const std::optional<StatisticsTables>& tables, const std::filesystem::path& outd) {
  if (!tables) {
    // Files of an earlier run of the same folder with SEAS cards would be stale: remove them.
    std::error_code ec;
    std::filesystem::remove(outd / "statistics.csv", ec);
    std::filesystem::remove(outd / "spectra.csv", ec);
    return;
  }
  tables->statistics.write(outd / "statistics.csv");
  tables->spectra.write(outd / "spectra.csv");
}

StatisticsInput statistics_input(const PreparedBodies& bodies, const WavePairs& pairs, const Motions& motions,
                                 const SectionalLoads* loads, const RunConfig& cfg) {
  StatisticsInput in;
  for (const auto& b : bodies.bodies)
    in.bodies.push_back({b.spec.name, b.cog, b.hydro.centre_of_buoyancy, b.hydro.waterline_length, b.spec.fixed});
  in.speed = cfg.speed;
  in.rao = rao_transfer_table(bodies, pairs, motions, cfg.headings_deg);
  if (loads) in.loads = loads_transfer_table(*loads, cfg.headings_deg);
  return in;
}

StatisticsInput statistics_input(const io::RunFolder& folder) {
  if (folder.hydrostatics.is_null())
    throw InputError((folder.dir / "hydrostatics.json").string(), "no such file (run the deck first)");
  StatisticsInput in;
  std::vector<std::string> names;
  try {
    for (const auto& b : folder.hydrostatics.at("bodies")) {
      const auto& c = b.at("cog");
      const auto& cb = b.at("centre_of_buoyancy");
      in.bodies.push_back({b.value("name", std::string("body")),
                           {c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>()},
                           {cb.at(0).get<double>(), cb.at(1).get<double>(), cb.at(2).get<double>()},
                           b.value("waterline_length", 1.0),
                           b.value("fixed", false)});
      names.push_back(in.bodies.back().name);
    }
  } catch (const std::exception& e) {
    throw InputError((folder.dir / "hydrostatics.json").string(), std::string("malformed: ") + e.what());
  }
  if (in.bodies.empty()) throw InputError((folder.dir / "hydrostatics.json").string(), "no bodies");
  const CsvData& rao = folder.table("rao");
  in.rao = rao_transfer_table(rao, dof_names(names));
  if (!rao.rows.empty()) in.speed = rao.number(0, "speed");
  if (folder.has("loads")) {
    in.loads = io::transfer_table(folder.table("loads"), "cut", "component", "", "loads");
    for (std::size_t s = 0; s < in.loads->series(); ++s) in.loads->units[s] = load_unit(in.loads->components[s]);
  }
  add_natural_periods(in, folder.summary);
  return in;
}

void add_natural_periods(StatisticsInput& in, const nlohmann::json& summary) {
  if (!summary.is_object() || !summary.contains("dofs") || !summary.at("dofs").is_array()) return;
  for (const auto& d : summary.at("dofs")) {
    const auto it = d.find("natural_frequency");
    if (it == d.end() || !it->is_number() || !(it->get<double>() > 0) || !d.contains("dof")) continue;
    in.natural_periods.push_back({d.at("dof").get<std::string>(), it->get<double>()});
  }
  const auto c = summary.find("natural_period_condition");
  in.natural_period_condition = c != summary.end() && c->is_string() ? c->get<std::string>() : "undamped";
}

}  // namespace seabem::app
