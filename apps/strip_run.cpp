// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem strip DECK`: strip theory through the run's own motion, table and statistics stages.
#include "strip_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <numbers>

#include "bodies.hpp"
#include "database.hpp"
#include "interrupt.hpp"
#include "motion_system.hpp"
#include "motions.hpp"
#include "progress.hpp"
#include "reference_point.hpp"
#include "sectional_loads.hpp"
#include "run_outputs.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/folder_lock.hpp"
#include "seabem/io/run_status.hpp"
#include "seabem/strip/hull.hpp"
#include "statistics.hpp"
#include "strip_nonlinear.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {
namespace {

using cplx = std::complex<double>;
constexpr double kDeg = std::numbers::pi / 180;

/// The strip coefficients are about the mesh's origin; the run's DOFs about the CoG. With
/// x_0 = T x_G (reference_point.hpp's map, d = origin - CoG), A_G = T^T A_0 T and F_G = T^T F_0.
Eigen::Matrix<double, 6, 6> to_cog(const Vec3& cog) { return rigid_body_map(-cog, 0.0); }

void check_strip_deck(const RunConfig& cfg) {
  if (cfg.bodies.size() != 1) throw deck_error(cfg, "BODY", "strip theory takes one body (a monohull or a catamaran)");
}

/// The zero-speed database of the strip coefficients at the wave frequencies (the motion system's
/// natural frequencies read it).
FrequencyDatabase strip_database(const strip::StripModel& model, const std::vector<double>& omegas,
                                 const Eigen::Matrix<double, 6, 6>& t, double depth) {
  FrequencyDatabase db;
  for (double w : omegas) {
    const strip::StripCoefficients c = model.coefficients(w);
    solver::FrequencyResult r;
    r.omega = w, r.wavenumber = wave_number(w, model.options().g, depth), r.ok = true;
    r.added_mass = t.transpose() * c.added_mass * t;
    r.damping = t.transpose() * c.damping * t;
    db.results.push_back(std::move(r));
  }
  db.problems = db.results.size();
  return db;
}

/// The pairs and, for each, the strip response its loads need (empty for a pair left out).
struct StripPairs {
  WavePairs pairs;
  std::vector<strip::StripResponse> responses;
};

/// Every (frequency, heading) pair by StripModel::forces at its (signed) encounter frequency; pairs
/// with |omega_e| below 2 % of omega (a wave keeping pace with the ship) left out, with a warning.
StripPairs strip_pairs(const RunConfig& cfg, const strip::StripModel& model, const std::vector<double>& omegas,
                       const Eigen::Matrix<double, 6, 6>& t, const std::function<void(int, int, double)>& progress) {
  StripPairs sp;
  WavePairs& out = sp.pairs;
  const strip::StripOptions& o = model.options();
  out.method = PairMethod::EncounterStf;
  out.frequencies = omegas.size();
  out.speed_method_name = "STRIP";
  out.header = {fmt::format(
      "strip theory (docs/strip.md): {} sections, {} segments per contour, close-fit sources with "
      "an interior lid{}, {}; speed terms of Salvesen, Tuck & Faltinsen (1970){}; "
      "diffraction in the Haskind form; no surge coefficients",
      o.stations, o.segments_per_contour, o.lewis ? " on each section's Lewis form (METH STRIP LEWIS)" : "",
      std::isfinite(o.depth) ? fmt::format("water depth {:g} m", o.depth) : std::string("deep water"),
      model.has_transom() ? fmt::format(" with the transom terms (transom at x = {:.4g} m)", model.x_transom())
                          : " (no transom: no transom terms)")};
  int left_out = 0, done = 0;
  double worst = 0, worst_omega = 0;
  const int total = static_cast<int>(omegas.size() * cfg.headings_deg.size());
  for (std::size_t f = 0; f < omegas.size(); ++f)
    for (std::size_t h = 0; h < cfg.headings_deg.size(); ++h) {
      WavePair p;
      p.frequency = f, p.heading = h, p.result = f, p.row = static_cast<int>(h);
      p.omega = omegas[f], p.wavenumber = wave_number(omegas[f], o.g, o.depth), p.heading_deg = cfg.headings_deg[h];
      p.omega_e = encounter_frequency(p.omega, p.wavenumber, cfg.speed, cfg.headings_deg[h] * kDeg);
      p.equation_omega = p.omega_e;
      strip::StripResponse r;
      if (std::abs(p.omega_e) < 0.02 * p.omega) {
        p.left_out = true;
        ++left_out;
      } else {
        r = model.forces(p.omega, cfg.headings_deg[h] * kDeg, cfg.speed);
        p.added_mass = t.transpose() * r.coefficients.added_mass * t;
        p.damping = t.transpose() * r.coefficients.damping * t;
        p.excitation = (t.transpose().cast<cplx>() * (r.froude_krylov + r.diffraction)).transpose();
        if (r.energy_mismatch > worst) worst = r.energy_mismatch, worst_omega = p.omega_e;
      }
      out.pairs.push_back(std::move(p));
      sp.responses.push_back(std::move(r));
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
        "{} (frequency, heading) pairs left out: |encounter frequency| below 2 % of the wave frequency (a wave "
        "keeping pace with the ship)",
        left_out));
  return sp;
}

using Load6 = Eigen::Matrix<cplx, 6, 1>;

/// The pressure-free part of a pair's loads from the 3-D load model (seabem::loads on the wetted
/// mesh: the exact hydrostatic pressure of the motions, the weight, the inertia, the external forces
/// spread like the inertia), to which the strips' wave and radiation forces are added; Fx NaN (the
/// strips have no longitudinal force).
loads::FrequencyLoads pair_loads(const loads::LoadModel& model3d, const strip::StripModel& model,
                                 const strip::StripResponse& r, const Eigen::RowVectorXcd& x_cog, const Load6& x_origin,
                                 const Eigen::RowVectorXcd& external, int panels) {
  solver::WavePressures none;
  none.omega_e = r.omega_e;
  none.radiation = Eigen::MatrixXcd::Zero(panels, 6);
  none.incident = none.diffraction = Eigen::VectorXcd::Zero(panels);
  loads::FrequencyLoads fl = model3d.evaluate(none, x_cog, external);
  for (loads::CutLoads& cl : fl.cuts) {
    const strip::StripCutLoads s = model.cut_loads(r, x_origin, cl.cut.position, *cl.cut.moment_point);
    cl.froude_krylov = s.froude_krylov.transpose(), cl.diffraction = s.diffraction.transpose();
    cl.radiation = s.radiation.transpose();
    cl.load += cl.froude_krylov + cl.diffraction + cl.radiation;
    cl.load(0, 0) = std::numeric_limits<double>::quiet_NaN();
  }
  return fl;
}

/// The strip loads at the deck's transverse cuts (CUTS): the strips' wave and radiation forces on
/// the aft part with the 3-D load model's hydrostatics, weight and inertia (sectional_loads.hpp's
/// mass distribution, corrected to the deck's mass properties); nothing without CUTS. The
/// centreplane cut is left out with a warning (the 2-D sections' split force is not computed).
std::optional<SectionalLoads> strip_loads(const RunConfig& cfg, const PreparedBody& b0, const Mesh& hull,
                                          const strip::StripModel& model, const StripPairs& sp, const Motions& motions,
                                          const MotionSystem& system, const Eigen::Matrix<double, 6, 6>& t) {
  if (cfg.cuts.empty() && cfg.distribution_cuts <= 0) return std::nullopt;
  const LoadsMass mass = loads_mass(cfg, b0, hull, {});
  SectionalLoads out;
  out.body_fixed = cfg.bodies.front().fixed;
  out.mass_distribution = mass.description;
  out.warnings = mass.warnings;
  std::vector<loads::Cut> cuts;
  for (const loads::Cut& c : load_cuts(cfg, hull, {}, b0)) {
    if (c.kind == loads::Cut::Kind::Transverse) {
      cuts.push_back(c);
    } else {
      out.warnings.push_back(
          "strip theory: the centreplane cut is left out (the sections' split force is not "
          "computed; use seabem run)");
    }
  }
  loads::LoadSettings ls;
  ls.rho = cfg.rho, ls.g = cfg.g, ls.neutral_axis_z = cfg.neutral_axis_z;
  ls.frame = cfg.load_frame_inertial ? loads::Frame::Inertial : loads::Frame::Body;
  const loads::LoadModel model3d(hull, Eigen::VectorXi::Zero(hull.panel_count()), 0, b0.cog, mass.distribution, cuts,
                                 ls);
  out.frequencies = stack_per_frequency(sp.pairs, [&](std::size_t i) {
    const WavePair& p = sp.pairs.pairs[i];
    if (p.left_out) return not_a_load(model3d);
    const Eigen::RowVectorXcd& x = motions.pair_rao[i];
    const Load6 x0 = t.cast<cplx>() * x.transpose();
    return pair_loads(model3d, model, sp.responses[i], x, x0, external_force(system, p.omega_e, x, 0),
                      hull.panel_count());
  });
  split_residual(out);
  return out;
}

/// loads.csv's lines on how strip theory makes its loads.
std::vector<std::string> strip_load_lines() {
  return {
      "strip theory (docs/strip.md): loads from the sections' wave and radiation forces on the aft "
      "part, with the 3-D load model's hydrostatic pressure, weight, inertia and external forces (as seabem run's) "
      "on the wetted mesh, at each pair's encounter frequency with the RAOs of rao.csv; complex amplitudes for "
      "exp(-i omega_e t); the strips have no longitudinal force (Fx not computed, left out)"};
}

}  // namespace

int run_strip(const RunConfig& deck, const RunOptions& opt) {
  const InterruptGuard interrupts;  // Ctrl-C: the pseudo-nonlinear cases stop, the solved ones are written
  RunConfig cfg = deck;
  cfg.method = RunConfig::Method::Strip;  // the provenance of the files: strip theory
  check_strip_deck(cfg);
  const auto say = [&](const std::string& s) {
    if (!opt.quiet) std::cout << s << std::flush;
  };
  say(fmt::format("seabem strip: job '{}' ({})\n", cfg.deck.string(), cfg.job));
  const PreparedBodies bodies = prepare_bodies(cfg);
  for (const auto& w : bodies.warnings) std::cerr << "seabem: warning: " << w << "\n";
  if (!bodies.motion_blocker.empty()) throw InputError(cfg.deck.string(), bodies.motion_blocker);
  const PreparedBody& body = bodies.bodies.front();
  const Mesh& hull = body.wetted;
  const std::vector<double> omegas = frequencies_rad_s(cfg, bodies.reference_length);
  strip::StripOptions o;
  o.rho = cfg.rho, o.g = cfg.g, o.depth = cfg.depth, o.lewis = cfg.strip_lewis;
  if (std::isfinite(cfg.depth) && -hull.vertices.col(2).minCoeff() >= cfg.depth)
    throw deck_error(cfg, "DPTH", "the hull reaches the sea bed: the water depth must exceed the draft");
  const strip::StripModel model(hull, o);
  if (model.lewis_adjusted() > 0)
    std::cerr << fmt::format(
        "seabem: warning: strip theory: {} section contours have no Lewis form of their area "
        "coefficient: they use the nearest that exists (towards a semicircle's), or their own "
        "contour where none does (very narrow end sections)\n",
        model.lewis_adjusted());
  const Eigen::Matrix<double, 6, 6> t = to_cog(body.cog);
  const FrequencyDatabase db = strip_database(model, omegas, t, cfg.depth);
  const MotionSystem system = motion_system(cfg, bodies, db);
  const StripPairs sp = strip_pairs(cfg, model, omegas, t, [&](int done, int total, double w) {
    if (opt.progress) opt.progress(done, total, w, "strip");
  });
  const WavePairs& pairs = sp.pairs;
  for (const auto& w : pairs.warnings) std::cerr << "seabem: warning: " << w << "\n";
  const Motions motions = solve_motions(pairs, system, db.results.size(), cfg.headings_deg.size());
  const std::optional<SectionalLoads> loads = strip_loads(cfg, body, hull, model, sp, motions, system, t);
  if (loads)
    for (const auto& w : loads->warnings) std::cerr << "seabem: warning: " << w << "\n";
  std::optional<PseudoNonlinearTable> nonlinear;
  if (!cfg.pseudo_nonlinear_amplitudes.empty()) {
    say(fmt::format("  pseudo-nonlinear strip theory (PNLA): {} amplitudes at each frequency\n",
                    cfg.pseudo_nonlinear_amplitudes.size()));
    std::vector<std::string> warnings;
    std::optional<ProgressBar> bar;  // on a terminal, and to opt.progress
    nonlinear = pseudo_nonlinear_table(
        cfg, bodies, model, system, omegas, warnings,
        [&](int done, int total, double w) {
          if (!bar) bar.emplace(total, !opt.quiet, opt.progress);
          bar->update(done, w, "pseudo-nonlinear");
        },
        InterruptGuard::stop_requested);
    if (bar) bar->finish();
    for (const auto& w : warnings) std::cerr << "seabem: warning: " << w << "\n";
  }
  const std::filesystem::path dir = cfg.output_dir / "strip";
  // The folder's lock, the earlier strip run's files removed, run.complete last (as seabem run's,
  // seabem/io/run_status.hpp): a folder without it is incomplete.
  const io::FolderLock lock(dir, "seabem strip " + cfg.deck.string());
  for (const auto& w : lock.warnings()) std::cerr << "seabem: warning: " << w << "\n";
  io::remove_earlier_outputs(dir, cfg.job);
  const auto put = [&](const std::string& name, const io::CsvTable& t) {
    t.require_finite(dir / (name + ".csv"));
    t.write(dir / (name + ".csv"));
    if (opt.records) opt.records->report.tables[name] = t.table();
  };
  put("rao", rao_table(cfg, bodies, pairs, motions));
  put("rao_nondimensional", rao_nondimensional_table(cfg, bodies, pairs, motions));
  if (loads) put("loads", loads_table(cfg, bodies, *loads, strip_load_lines()));
  if (nonlinear) put("pseudo_nonlinear", nonlinear->table);
  const auto stats = compute_statistics(cfg, statistics_input(bodies, pairs, motions, loads ? &*loads : nullptr, cfg));
  write_statistics(stats, dir);
  if (stats && opt.records) {
    opt.records->report.tables["statistics"] = stats->statistics.table();
    opt.records->report.tables["spectra"] = stats->spectra.table();
  }
  if (nonlinear && nonlinear->interrupted) {  // the files written, no run.complete: the folder is incomplete
    std::cerr << fmt::format(
        "seabem: interrupted ({}) after {} of {} pseudo-nonlinear cases: the strip RAOs, loads, statistics and the "
        "cases solved are in {} (pseudo_nonlinear.csv says where it stopped)\n",
        InterruptGuard::signal_name(), nonlinear->solved, nonlinear->total, dir.string());
    return InterruptGuard::exit_code();
  }
  io::write_run_complete(dir, cfg.job, {{"exit_code", kExitOk}, {"method", "strip"}, {"provenance", provenance(cfg)}});
  say(fmt::format("  strip theory: {} frequencies x {} headings, RAOs{}{} and statistics in {}\n", omegas.size(),
                  cfg.headings_deg.size(), loads ? ", loads" : "",
                  nonlinear ? ", pseudo-nonlinear RAOs (pseudo_nonlinear.csv)" : "", dir.string()));
  say(summary_text(cfg, bodies, system, motions));
  return kExitOk;
}

}  // namespace seabem::app
