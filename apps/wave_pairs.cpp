// SPDX-License-Identifier: GPL-3.0-or-later
#include "wave_pairs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "forward_speed.hpp"
#include "seabem/core/waves.hpp"

namespace seabem::app {
namespace {

std::vector<std::string> method_header(const RunConfig& cfg, PairMethod method, double L) {
  if (method == PairMethod::ZeroSpeed) return {};
  std::vector<std::string> h{fmt::format(
      "forward speed U = {} m/s (Fn = {:.4f}, L = {:.4g} m): omega_e = omega - k U cos(heading); added mass and "
      "damping "
      "interpolated linearly in omega over the solved zero-speed frequencies at |omega_e| (clamped at the ends), "
      "excitation at the wave frequency omega{} (docs/motions.md)",
      cfg.speed, froude_number(cfg.speed, cfg.g, L), L,
      method == PairMethod::EncounterStf
          ? "; Salvesen-Tuck-Faltinsen (1970) corrections of A, B and the diffraction force (FSCO STF)"
          : "; no STF corrections (FSCO NONE)")};
  if (cfg.speed_method == RunConfig::SpeedMethod::Panel)
    h.push_back(
        "FSCO PANEL (the default): the forward-speed panel solve is not available yet, so this run used FSCO NONE");
  return h;
}

std::string method_name(const RunConfig& cfg, PairMethod method) {
  switch (method) {
    case PairMethod::ZeroSpeed:
      return "zero speed";
    case PairMethod::EncounterStf:
      return "STF";
    default:
      return cfg.speed_method == RunConfig::SpeedMethod::Panel ? "PANEL (as NONE)" : "NONE";
  }
}

/// One pair of frequency f, heading h, filled by the method of the run.
WavePair make_pair(const RunConfig& cfg, const FrequencyDatabase& db, PairMethod method, std::size_t f, std::size_t h) {
  const solver::FrequencyResult& r = db.results[f];
  const auto hh = static_cast<Eigen::Index>(h);
  WavePair p;
  p.frequency = f;
  p.heading = h;
  p.omega = r.omega;
  p.wavenumber = r.wavenumber;
  p.heading_deg = cfg.headings_deg[h];
  p.omega_e = encounter_frequency(r.omega, r.wavenumber, cfg.speed, p.heading_deg * std::numbers::pi / 180.0);
  p.equation_omega = std::abs(p.omega_e) > 1e-9 ? std::abs(p.omega_e) : r.omega;
  p.panels = &r;
  Eigen::RowVectorXcd diffraction = r.diffraction.row(hh);
  if (method == PairMethod::ZeroSpeed) {
    p.added_mass = r.added_mass;
    p.damping = r.damping;
  } else {
    const double w = p.equation_omega;
    p.outside_solved_range = w < db.solved_min() * (1 - 1e-12) || w > db.solved_max() * (1 + 1e-12);
    Coefficients c = interpolate(db, w);
    p.added_mass = std::move(c.added_mass);
    p.damping = std::move(c.damping);
    if (method == PairMethod::EncounterStf) {
      // Salvesen, Tuck & Faltinsen (1970), Table 1, each body's own 6 x 6 block (docs/motions.md).
      Eigen::MatrixXcd d = diffraction;
      for (int b = 0; b < static_cast<int>(p.added_mass.rows()) / 6; ++b) {
        stf_correct_coefficients(p.added_mass, p.damping, cfg.speed, w, 6 * b);
        stf_correct_diffraction(d, cfg.speed, w, 6 * b);
      }
      diffraction = d;
    }
  }
  p.excitation = r.froude_krylov.row(hh) + diffraction;
  return p;
}

std::vector<std::string> range_warnings(const FrequencyDatabase& db, const std::vector<WavePair>& pairs) {
  int outside = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const auto& p : pairs)
    if (p.outside_solved_range) {
      ++outside;
      lo = std::min(lo, p.equation_omega);
      hi = std::max(hi, p.equation_omega);
    }
  if (!outside) return {};
  return {fmt::format(
      "{} (frequency, heading) pairs have an encounter frequency outside the solved range "
      "{:.4g}..{:.4g} rad/s (omega_e {:.4g}..{:.4g}): their coefficients are those of the nearest end of the range",
      outside, db.solved_min(), db.solved_max(), lo, hi)};
}

}  // namespace

PairMethod pair_method(const RunConfig& cfg) {
  if (cfg.speed == 0) return PairMethod::ZeroSpeed;
  switch (cfg.speed_method) {
    case RunConfig::SpeedMethod::Stf:
      return PairMethod::EncounterStf;
    case RunConfig::SpeedMethod::None:
      return PairMethod::Encounter;
    case RunConfig::SpeedMethod::Panel:  // the forward-speed panel solve replaces this line
      return PairMethod::Encounter;
  }
  return PairMethod::Encounter;
}

std::vector<std::string> speed_warnings(const RunConfig& cfg, double L) {
  const double fn = froude_number(cfg.speed, cfg.g, L);
  if (cfg.speed <= 0 || fn <= 0.4) return {};
  return {fmt::format(
      "Froude number U/sqrt(g L) = {:.3f} > 0.4 (U = {} m/s, L = {:.4g} m): the zero-speed coefficients{} are outside "
      "their range of validity (docs/motions.md)",
      fn, cfg.speed, L,
      pair_method(cfg) == PairMethod::EncounterStf ? " with the STF corrections" : " at the encounter frequency")};
}

WavePairs wave_pairs(const RunConfig& cfg, const FrequencyDatabase& db, double L) {
  WavePairs out;
  out.method = pair_method(cfg);
  out.header = method_header(cfg, out.method, L);
  out.speed_method_name = method_name(cfg, out.method);
  for (std::size_t f = 0; f < db.results.size(); ++f) {
    if (!db.results[f].ok) continue;
    for (std::size_t h = 0; h < cfg.headings_deg.size(); ++h) out.pairs.push_back(make_pair(cfg, db, out.method, f, h));
  }
  out.warnings = range_warnings(db, out.pairs);
  return out;
}

}  // namespace seabem::app
