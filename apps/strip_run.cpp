// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem strip DECK`: strip theory through the run's own motion, table and statistics stages.
#include "strip_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "bodies.hpp"
#include "database.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "reference_point.hpp"
#include "run_outputs.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/strip/hull.hpp"
#include "statistics.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {
namespace {

using cplx = std::complex<double>;
constexpr double kDeg = std::numbers::pi / 180;

/// The strip coefficients are about (x_G, y_G, 0); the run's DOFs about the CoG. With
/// x_0 = T x_G (motions at the origin from those at the CoG: surge_0 = surge_G - z_G pitch,
/// sway_0 = sway_G + z_G roll; reference_point.hpp's map with d = (0, 0, -z_G)),
/// A_G = T^T A_0 T and F_G = T^T F_0.
Eigen::Matrix<double, 6, 6> to_cog(double zg) { return rigid_body_map(Eigen::Vector3d(0, 0, -zg), 0.0); }

void check_strip_deck(const RunConfig& cfg) {
  if (cfg.bodies.size() != 1) throw deck_error(cfg, "BODY", "strip theory takes one body (a monohull or a catamaran)");
  if (std::isfinite(cfg.depth)) throw deck_error(cfg, "DPTH", "strip theory is deep water only for now (DPTH INF)");
}

/// The zero-speed database of the strip coefficients at the wave frequencies (the motion system's
/// natural frequencies read it).
FrequencyDatabase strip_database(const Mesh& hull, const std::vector<double>& omegas, double zg,
                                 const strip::StripOptions& o) {
  FrequencyDatabase db;
  const Eigen::Matrix<double, 6, 6> t = to_cog(zg);
  for (double w : omegas) {
    const strip::StripCoefficients c = strip::strip_radiation(hull, w, o);
    solver::FrequencyResult r;
    r.omega = w, r.wavenumber = w * w / o.g, r.ok = true;
    r.added_mass = t.transpose() * c.added_mass * t;
    r.damping = t.transpose() * c.damping * t;
    db.results.push_back(std::move(r));
  }
  db.problems = db.results.size();
  return db;
}

/// Every (frequency, heading) pair by strip_forces at its encounter frequency; pairs with
/// omega_e below 2 % of omega (or negative: strip theory here does not take overtaking waves) left
/// out, with a warning.
WavePairs strip_pairs(const RunConfig& cfg, const Mesh& hull, const std::vector<double>& omegas, double zg,
                      const strip::StripOptions& o, const std::function<void(int, int, double)>& progress) {
  WavePairs out;
  out.method = PairMethod::EncounterStf;
  out.frequencies = omegas.size();
  out.speed_method_name = "STRIP";
  out.header = {
      fmt::format("strip theory (docs/strip.md): {} sections, {} segments per contour, close-fit sources with "
                  "an interior lid; speed terms of Salvesen, Tuck & Faltinsen (1970) without transom terms; "
                  "diffraction in the Haskind form; no surge coefficients",
                  o.stations, o.segments_per_contour)};
  const Eigen::Matrix<double, 6, 6> t = to_cog(zg);
  int left_out = 0, done = 0;
  double worst = 0, worst_omega = 0;
  const int total = static_cast<int>(omegas.size() * cfg.headings_deg.size());
  for (std::size_t f = 0; f < omegas.size(); ++f)
    for (std::size_t h = 0; h < cfg.headings_deg.size(); ++h) {
      WavePair p;
      p.frequency = f, p.heading = h, p.result = f, p.row = static_cast<int>(h);
      p.omega = omegas[f], p.wavenumber = omegas[f] * omegas[f] / o.g, p.heading_deg = cfg.headings_deg[h];
      p.omega_e = encounter_frequency(p.omega, p.wavenumber, cfg.speed, cfg.headings_deg[h] * kDeg);
      p.equation_omega = p.omega_e;
      if (p.omega_e < 0.02 * p.omega) {
        p.left_out = true;
        ++left_out;
      } else {
        const strip::StripResponse r = strip::strip_forces(hull, p.omega, cfg.headings_deg[h] * kDeg, cfg.speed, o);
        p.added_mass = t.transpose() * r.coefficients.added_mass * t;
        p.damping = t.transpose() * r.coefficients.damping * t;
        p.excitation = (t.transpose().cast<cplx>() * (r.froude_krylov + r.diffraction)).transpose();
        if (r.energy_mismatch > worst) worst = r.energy_mismatch, worst_omega = p.omega_e;
      }
      out.pairs.push_back(std::move(p));
      progress(++done, total, omegas[f]);
    }
  // The sections' damping against their radiated waves' energy: a check of the 2-D solutions
  // (an irregular frequency, too coarse a section).
  if (worst > 0.05)
    out.warnings.push_back(fmt::format(
        "the sections' damping and their radiated waves' energy differ by {:.1f} % (encounter frequency {:.4g} "
        "rad/s): the 2-D solutions are not accurate there (docs/strip.md)",
        100 * worst, worst_omega));
  if (left_out)
    out.warnings.push_back(fmt::format(
        "{} (frequency, heading) pairs left out: encounter frequency below 2 % of the wave frequency or waves "
        "overtaking the ship, which the strip mode does not take yet",
        left_out));
  return out;
}

}  // namespace

int run_strip(const RunConfig& cfg, const RunOptions& opt) {
  check_strip_deck(cfg);
  const auto say = [&](const std::string& s) {
    if (!opt.quiet) std::cout << s << std::flush;
  };
  say(fmt::format("seabem strip: job '{}' ({})\n", cfg.deck.string(), cfg.job));
  const PreparedBodies bodies = prepare_bodies(cfg);
  for (const auto& w : bodies.warnings) std::cerr << "seabem: warning: " << w << "\n";
  if (!bodies.motion_blocker.empty()) throw InputError(cfg.deck.string(), bodies.motion_blocker);
  const PreparedBody& body = bodies.bodies.front();
  const Mesh hull = transformed(body.wetted, Eigen::Matrix3d::Identity(), Vec3(-body.cog.x(), -body.cog.y(), 0));
  const std::vector<double> omegas = frequencies_rad_s(cfg, bodies.reference_length);
  strip::StripOptions o;
  o.rho = cfg.rho, o.g = cfg.g;
  const FrequencyDatabase db = strip_database(hull, omegas, body.cog.z(), o);
  const MotionSystem system = motion_system(cfg, bodies, db);
  const WavePairs pairs = strip_pairs(cfg, hull, omegas, body.cog.z(), o, [&](int done, int total, double w) {
    if (opt.progress) opt.progress(done, total, w, "strip");
  });
  for (const auto& w : pairs.warnings) std::cerr << "seabem: warning: " << w << "\n";
  const Motions motions = solve_motions(pairs, system, db.results.size(), cfg.headings_deg.size());
  const std::filesystem::path dir = cfg.output_dir / "strip";
  std::filesystem::create_directories(dir);
  const auto put = [&](const std::string& name, const io::CsvTable& t) {
    t.require_finite(dir / (name + ".csv"));
    t.write(dir / (name + ".csv"));
  };
  put("rao", rao_table(cfg, bodies, pairs, motions));
  put("rao_nondimensional", rao_nondimensional_table(cfg, bodies, pairs, motions));
  write_statistics(compute_statistics(cfg, statistics_input(bodies, pairs, motions, nullptr, cfg)), dir);
  say(fmt::format("  strip theory: {} frequencies x {} headings, RAOs and statistics in {}\n", omegas.size(),
                  cfg.headings_deg.size(), dir.string()));
  say(summary_text(cfg, bodies, system, motions));
  return kExitOk;
}

}  // namespace seabem::app
