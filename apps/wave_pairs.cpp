// SPDX-License-Identifier: GPL-3.0-or-later
#include "wave_pairs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "seabem/solver/stf.hpp"
#include "seabem/core/waves.hpp"

namespace seabem::app {
namespace {

std::vector<std::string> method_header(const RunConfig& cfg, PairMethod method, double L) {
  if (method == PairMethod::ZeroSpeed) return {};
  if (method == PairMethod::Panel)
    return {fmt::format(
        "forward speed U = {} m/s (Fn = {:.4f}, L = {:.4g} m), FSCO PANEL {}: each (omega, heading) solved at its "
        "encounter frequency omega_e = omega - k U cos(heading) with the zero-speed free-surface Green function at "
        "|omega_e|, the m-terms of the {} in the radiation condition, the incident wave at omega, and the "
        "pressure rho (i omega_e phi - U W . grad phi){}; equation of motion at the signed omega_e, complex amplitudes "
        "for exp(-i omega_e t) (time-reversed problem for omega_e < 0) (docs/motions.md)",
        cfg.speed, froude_number(cfg.speed, cfg.g, L), L, deck_word(cfg.speed_pressure),
        cfg.steady_flow == RunConfig::SteadyFlow::DoubleBody ? "double-body steady flow W (FSFL DOUBLEBODY)"
                                                             : "uniform stream W = -U e_x (FSFL UNIFORM)",
        cfg.speed_pressure == RunConfig::SpeedPressure::Tuck ? " with its convective term moved onto the m-terms "
                                                               "(Ogilvie-Tuck theorem)"
                                                             : " integrated over the panels")};
  std::vector<std::string> h{fmt::format(
      "forward speed U = {} m/s (Fn = {:.4f}, L = {:.4g} m): omega_e = omega - k U cos(heading); added mass and "
      "damping "
      "interpolated linearly in omega over the solved zero-speed frequencies at |omega_e| (clamped at the ends), "
      "excitation at the wave frequency omega{}; the equations of motion at the signed omega_e (omega_e < 0: the "
      "time-reversed problem) (docs/motions.md)",
      cfg.speed, froude_number(cfg.speed, cfg.g, L), L,
      method == PairMethod::EncounterStf
          ? "; Salvesen-Tuck-Faltinsen (1970) corrections of A, B and the diffraction force (FSCO STF)"
          : "; no STF corrections (FSCO NONE)")};
  return h;
}

std::string method_name(const RunConfig& cfg, PairMethod method) {
  switch (method) {
    case PairMethod::ZeroSpeed:
      return "zero speed";
    case PairMethod::EncounterStf:
      return "STF";
    case PairMethod::Panel:
      return cfg.speed_pressure == RunConfig::SpeedPressure::Tuck ? "PANEL TUCK" : "PANEL DIRECT";
    default:
      return "NONE";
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
  // The equations of motion at the signed omega_e: for omega_e < 0 (the ship overtaking the waves)
  // the time-reversed problem, with A and B of |omega_e| (the damping force i omega_e B x still
  // opposes the velocity -i omega_e x) and the excitation as it is.
  p.equation_omega = std::abs(p.omega_e) > 1e-9 ? p.omega_e : r.omega;
  p.panels = &r;
  p.result = f;
  p.row = static_cast<int>(h);
  Eigen::RowVectorXcd diffraction = r.diffraction.row(hh);
  if (method == PairMethod::ZeroSpeed) {
    p.added_mass = r.added_mass;
    p.damping = r.damping;
  } else {
    const double w = std::abs(p.equation_omega);
    p.outside_solved_range = w < db.solved_min() * (1 - 1e-12) || w > db.solved_max() * (1 + 1e-12);
    Coefficients c = interpolate(db, w);
    p.added_mass = std::move(c.added_mass);
    p.damping = std::move(c.damping);
    if (method == PairMethod::EncounterStf) {
      // Salvesen, Tuck & Faltinsen (1970), Table 1, each body's own 6 x 6 block (docs/motions.md).
      Eigen::MatrixXcd d = diffraction;
      for (int b = 0; b < static_cast<int>(p.added_mass.rows()) / 6; ++b) {
        solver::stf_correct_coefficients(p.added_mass, p.damping, cfg.speed, p.equation_omega, 6 * b);
        solver::stf_correct_diffraction(d, cfg.speed, p.equation_omega, 6 * b);
      }
      diffraction = d;
    }
  }
  p.excitation = r.froude_krylov.row(hh) + diffraction;
  return p;
}

/// A pair of the forward-speed plan: A, B and F of its encounter problem, the signed omega_e.
WavePair panel_pair(const RunConfig& cfg, const FrequencyDatabase& db, const solver::EncounterPlan::Pair& q) {
  WavePair p;
  p.frequency = q.frequency;
  p.heading = q.heading;
  p.omega = q.omega;
  p.wavenumber = q.wavenumber;
  p.heading_deg = cfg.headings_deg[q.heading];
  p.omega_e = q.omega_e;
  p.equation_omega = q.omega_e;
  const auto k = static_cast<std::size_t>(q.problem);
  p.left_out = q.problem < 0 || k >= db.results.size() || !db.results[k].ok;
  if (p.left_out) return p;
  const solver::FrequencyResult& r = db.results[k];
  p.result = k;
  p.row = q.row;
  p.panels = &r;
  p.added_mass = r.added_mass;
  p.damping = r.damping;
  p.excitation = r.excitation.row(q.row);
  return p;
}

std::vector<std::string> range_warnings(const FrequencyDatabase& db, const std::vector<WavePair>& pairs) {
  int outside = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const auto& p : pairs)
    if (p.outside_solved_range) {
      ++outside;
      lo = std::min(lo, std::abs(p.equation_omega));
      hi = std::max(hi, std::abs(p.equation_omega));
    }
  if (!outside) return {};
  return {fmt::format(
      "{} (frequency, heading) pairs have an encounter frequency outside the solved range "
      "{:.4g}..{:.4g} rad/s (|omega_e| {:.4g}..{:.4g}): their coefficients are those of the nearest end of the range",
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
    case RunConfig::SpeedMethod::Panel:
      return PairMethod::Panel;
  }
  return PairMethod::Encounter;
}

std::vector<std::string> speed_warnings(const RunConfig& cfg, double L) {
  const double fn = froude_number(cfg.speed, cfg.g, L);
  if (cfg.speed <= 0 || fn <= 0.4) return {};
  return {fmt::format(
      "Froude number U/sqrt(g L) = {:.3f} > 0.4 (U = {} m/s, L = {:.4g} m): {} outside their range of validity "
      "(docs/motions.md)",
      fn, cfg.speed, L,
      pair_method(cfg) == PairMethod::Panel ? "the linear speed terms about the uniform stream (zero-speed Green "
                                              "function at the encounter frequency) are"
      : pair_method(cfg) == PairMethod::EncounterStf ? "the zero-speed coefficients with the STF corrections are"
                                                     : "the zero-speed coefficients at the encounter frequency are")};
}

WavePairs wave_pairs(const RunConfig& cfg, const FrequencyDatabase& db, double L) {
  WavePairs out;
  out.method = pair_method(cfg);
  out.header = method_header(cfg, out.method, L);
  out.speed_method_name = method_name(cfg, out.method);
  if (out.method == PairMethod::Panel) {
    out.frequencies = db.plan ? db.plan->pairs.size() / std::max<std::size_t>(1, cfg.headings_deg.size()) : 0;
    if (db.plan)
      for (const auto& q : db.plan->pairs) out.pairs.push_back(panel_pair(cfg, db, q));
    return out;
  }
  out.frequencies = db.results.size();
  for (std::size_t f = 0; f < db.results.size(); ++f) {
    if (!db.results[f].ok) continue;
    for (std::size_t h = 0; h < cfg.headings_deg.size(); ++h) out.pairs.push_back(make_pair(cfg, db, out.method, f, h));
  }
  out.warnings = range_warnings(db, out.pairs);
  return out;
}

}  // namespace seabem::app
