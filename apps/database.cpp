// SPDX-License-Identifier: GPL-3.0-or-later
#include "database.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cluster.hpp"
#include "interrupt.hpp"
#include "progress.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/frequency_cache.hpp"
#include "seabem/version.hpp"

namespace seabem::app {
namespace {

/// A limit of the added mass, or nothing with a warning when it fails.
std::optional<solver::FrequencyResult> solve_limit(const solver::Solver& solver, green::Kind kind, const char* name,
                                                   std::vector<std::string>& warnings) {
  try {
    solver::FrequencyResult r = solver.solve_limit(kind);
    if (r.ok) return r;
    warnings.push_back(fmt::format("{} added mass not computed: {}", name, r.error));
  } catch (const solver::Cancelled&) {
    throw;
  } catch (const Error& e) {
    warnings.push_back(fmt::format("{} added mass not computed: {}", name, e.what()));
  }
  return std::nullopt;
}

/// Finite depth: the radiation problem at the frequency of k0 h = kFiniteDepthZeroKh, as the
/// zero-frequency block (the notice says so). The modes without net volume flux (surge, sway, yaw)
/// are within O((k0 h)^2) of their limit; heave, roll and pitch have no finite limit in finite depth
/// (A grows like log(1 / k0 h) as the waves become long, the flux feeding a two-dimensional far field).
std::optional<solver::FrequencyResult> finite_depth_zero_block(const RunConfig& cfg, const solver::Solver& solver,
                                                               FrequencyDatabase& db) {
  const double k = kFiniteDepthZeroKh / cfg.depth;
  const double w = omega_from_wavenumber(k, cfg.g, cfg.depth);
  try {
    solver::FrequencyResult r = solver.solve_alone(solver::EncounterProblem{w, 0.0, {}});  // rank 0 only
    if (!r.ok) {
      db.warnings.push_back("zero-frequency block (finite depth) not computed: " + r.error);
      return std::nullopt;
    }
    db.warnings.push_back(fmt::format(
        "finite depth: the zero-frequency (PER = -1) block is the solution at omega = {:.4g} rad/s (k0 h = {:g}); "
        "surge, sway and yaw are within (k0 h)^2 of their limit, heave, roll and pitch have no finite limit in "
        "finite depth (docs/output_formats.md)",
        w, kFiniteDepthZeroKh));
    return r;
  } catch (const Error& e) {
    db.warnings.push_back(std::string("zero-frequency block (finite depth) not computed: ") + e.what());
  }
  return std::nullopt;
}

/// LIMS: the zero-frequency limit (deep water: solved with the rigid-lid Green function; finite
/// depth: the low-frequency block above), the infinite-frequency one in any depth.
void solve_limits(const RunConfig& cfg, const solver::Solver& solver, FrequencyDatabase& db) {
  if (InterruptGuard::stop_requested()) return;
  if (cfg.zero_frequency_limit && std::isinf(cfg.depth))
    db.zero_frequency = solve_limit(solver, green::Kind::ZeroFrequency, "zero-frequency", db.warnings);
  else if (cfg.zero_frequency_limit)
    db.zero_frequency = finite_depth_zero_block(cfg, solver, db);
  if (cfg.infinite_frequency_limit)
    db.infinite_frequency = solve_limit(solver, green::Kind::InfiniteFrequency, "infinite-frequency", db.warnings);
}

}  // namespace

int FrequencyDatabase::failed() const {
  int n = 0;
  for (const auto& r : results) n += r.ok ? 0 : 1;
  return n;
}

bool FrequencyDatabase::any_ok() const { return failed() < static_cast<int>(results.size()); }

double FrequencyDatabase::solved_min() const {
  double w = std::numeric_limits<double>::infinity();
  for (const auto& r : results)
    if (r.ok) w = std::min(w, r.omega);
  return w;
}

double FrequencyDatabase::solved_max() const {
  double w = 0;
  for (const auto& r : results)
    if (r.ok) w = std::max(w, r.omega);
  return w;
}

Coefficients interpolate(const FrequencyDatabase& db, double omega) {
  std::vector<const solver::FrequencyResult*> ok;
  for (const auto& r : db.results)
    if (r.ok) ok.push_back(&r);
  SEABEM_REQUIRE(!ok.empty(), "no solved frequency to interpolate the coefficients from");
  const auto at = [](const solver::FrequencyResult* r) { return Coefficients{r->added_mass, r->damping}; };
  if (omega <= ok.front()->omega) return at(ok.front());
  if (omega >= ok.back()->omega) return at(ok.back());
  for (std::size_t i = 0; i + 1 < ok.size(); ++i)
    if (omega <= ok[i + 1]->omega) {
      const double t = (omega - ok[i]->omega) / (ok[i + 1]->omega - ok[i]->omega);
      return {(1 - t) * ok[i]->added_mass + t * ok[i + 1]->added_mass,
              (1 - t) * ok[i]->damping + t * ok[i + 1]->damping};
    }
  return at(ok.back());
}

double scaled_smallest_eigenvalue(const Eigen::MatrixXd& B) {
  const Eigen::MatrixXd S = 0.5 * (B + B.transpose());
  const double top = S.diagonal().cwiseAbs().maxCoeff();
  if (!(top > 0)) return 0;
  const Eigen::VectorXd d = S.diagonal().cwiseAbs().cwiseMax(1e-12 * top).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * S * d.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

void check_damping(FrequencyDatabase& db) {
  if (db.plan) return;
  FrequencyDatabase::DampingCheck& c = db.damping_check;
  for (const auto& r : db.results) {
    if (!r.ok || r.damping.size() == 0) continue;
    const double e = scaled_smallest_eigenvalue(r.damping);
    if (!c.checked || e < c.smallest_eigenvalue) c.smallest_eigenvalue = e, c.omega = r.omega;
    c.checked = true;
    c.frequencies_not_psd += e < -kDampingTolerance ? 1 : 0;
  }
  if (c.frequencies_not_psd > 0)
    db.warnings.push_back(fmt::format(
        "the radiation damping B is not positive semi-definite at {} frequencies: smallest eigenvalue {:.3g} of the "
        "unit-diagonal scaled B at omega = {:.4g} rad/s (a coarse mesh near a gap resonance, or an irregular "
        "frequency without a lid: ILID ON)",
        c.frequencies_not_psd, c.smallest_eigenvalue, c.omega));
}

bool panel_speed(const RunConfig& cfg) { return cfg.speed > 0 && cfg.speed_method == RunConfig::SpeedMethod::Panel; }

std::vector<double> headings_rad(const RunConfig& cfg) {
  std::vector<double> out;
  for (double d : cfg.headings_deg) out.push_back(d * std::numbers::pi / 180.0);
  return out;
}

std::vector<solver::EncounterProblem> database_problems(const RunConfig& cfg, const std::vector<double>& omegas,
                                                        std::optional<solver::EncounterPlan>& plan) {
  const std::vector<double> beta = headings_rad(cfg);
  std::vector<solver::EncounterProblem> problems;
  if (panel_speed(cfg)) {
    plan = solver::plan_encounter_problems(omegas, beta, cfg.speed, cfg.g, cfg.depth, cfg.encounter_tolerance,
                                           cfg.encounter_max);
    return plan->problems;
  }
  for (double w : omegas) {
    solver::EncounterProblem p{w, 0.0, {}};
    for (double b : beta) p.waves.push_back({w, b});
    problems.push_back(std::move(p));
  }
  return problems;
}

LidChoice choose_lid(const RunConfig& cfg, const PreparedBodies& bodies, const std::vector<double>& omegas) {
  std::size_t given = 0;
  for (const auto& b : bodies.bodies) given += b.wetted.panels_in(Zone::Lid).size();
  if (given > 0)
    return {true, fmt::format("lid: the meshes' own {} interior free-surface panels (used whatever ILID says)", given)};
  if (cfg.lid != RunConfig::LidMode::Auto) return {cfg.lid == RunConfig::LidMode::On, ""};
  double highest = 0, lowest = std::numeric_limits<double>::infinity();
  std::optional<solver::EncounterPlan> plan;
  for (const auto& p : database_problems(cfg, omegas, plan)) highest = std::max(highest, p.omega_e);
  std::string body;
  for (const auto& b : bodies.bodies) {
    const Mesh full = b.wetted.symmetry.xz || b.wetted.symmetry.yz ? expand_symmetry(b.wetted) : b.wetted;
    const double w = solver::first_irregular_frequency(full, cfg.g);
    if (w < lowest) lowest = w, body = b.spec.name;
  }
  const bool on = highest >= 0.8 * lowest;
  return {on, fmt::format("ILID AUTO: lid {} (highest {} {:.3g} rad/s, first irregular frequency of body '{}' "
                          "estimated at {:.3g} rad/s from its waterplane)",
                          on ? "on" : "off", panel_speed(cfg) ? "encounter frequency" : "frequency", highest, body,
                          lowest)};
}

solver::SolverSettings solver_settings(const RunConfig& cfg, const PreparedBodies& bodies,
                                       const std::vector<double>& omegas, bool keep_panel_values) {
  solver::SolverSettings ss;
  ss.rho = cfg.rho;
  ss.g = cfg.g;
  ss.depth = cfg.depth;
  ss.headings = headings_rad(cfg);
  ss.lid = choose_lid(cfg, bodies, omegas).on;
  ss.steady_flow = cfg.steady_flow == RunConfig::SteadyFlow::DoubleBody ? solver::SteadyFlow::DoubleBody
                                                                        : solver::SteadyFlow::UniformStream;
  ss.speed_pressure = cfg.speed_pressure == RunConfig::SpeedPressure::Tuck ? solver::SpeedPressure::Tuck
                                                                           : solver::SpeedPressure::Direct;
  ss.use_symmetry = cfg.symmetry != "none";
  ss.detect_symmetry = true;
  if (cfg.symmetry == "xz" || cfg.symmetry == "yz") ss.allowed_planes = {cfg.symmetry == "xz", cfg.symmetry == "yz"};
  using O = RunConfig::OperatorMode;
  ss.operator_kind = cfg.operator_mode == O::Dense            ? solver::OperatorKind::Dense
                     : cfg.operator_mode == O::Compressed     ? solver::OperatorKind::Compressed
                     : cfg.operator_mode == O::Distributed    ? solver::OperatorKind::Distributed
                     : cfg.operator_mode == O::HierarchicalLu ? solver::OperatorKind::HierarchicalLu
                                                              : solver::OperatorKind::Automatic;
  ss.compression.tolerance = cfg.compression_tolerance;
  ss.keep_panel_values = keep_panel_values;
  ss.kochin = false;
  ss.cancel = InterruptGuard::abandon_flag();
  return ss;
}

solver::Solver make_solver(const RunConfig& cfg, const PreparedBodies& bodies, const std::vector<double>& omegas,
                           bool keep_panel_values, const GreenFactory& green_factory) {
  std::vector<solver::RigidBody> rigid;
  for (const auto& b : bodies.bodies) rigid.push_back({b.spec.name, b.wetted, b.cog});
  solver::SolverSettings ss = solver_settings(cfg, bodies, omegas, keep_panel_values);
  ss.green_factory = green_factory;
  return solver::Solver(std::move(rigid), std::move(ss));
}

namespace {

/// The content hash of panels given in memory: their vertices' and faces' bytes.
std::string panels_hash(const Mesh& m) {
  std::string bytes(reinterpret_cast<const char*>(m.vertices.data()), sizeof(double) * m.vertices.size());
  bytes.append(reinterpret_cast<const char*>(m.faces.data()), sizeof(m.faces(0, 0)) * m.faces.size());
  return io::content_hash(bytes);
}

}  // namespace

std::string fingerprint(const RunConfig& cfg) {
  // The version too: another seabem may compute the same inputs differently.
  std::string all =
      fmt::format("seabem={} rho={:.17g} g={:.17g} depth={:.17g} zlwl={:.17g} lid={} symm={} flow={} pressure={} ",
                  kVersion, cfg.rho, cfg.g, cfg.depth, cfg.waterline_z, static_cast<int>(cfg.lid), cfg.symmetry,
                  static_cast<int>(cfg.steady_flow), static_cast<int>(cfg.speed_pressure));
  for (double h : cfg.headings_deg) all += fmt::format("dirn={:.17g} ", h);
  if (cfg.operator_mode != RunConfig::OperatorMode::Auto || cfg.compression_tolerance != 1e-6)
    all += fmt::format("solv={} tol={:.17g} ", static_cast<int>(cfg.operator_mode), cfg.compression_tolerance);
  for (const auto& b : cfg.bodies) {
    all += "body=" + b.name +
           " cog=" + (b.cog ? fmt::format("{:.17g},{:.17g},{:.17g}", b.cog->x(), b.cog->y(), b.cog->z()) : "cob") + " ";
    for (const auto& m : b.meshes) {
      // The file's content and extension, not its path: a run folder copied elsewhere with its deck
      // and meshes resumes.
      all += fmt::format(
          "mesh={} ext={} fmt={} scale={:.17g} move={:.17g},{:.17g},{:.17g} rota={:.17g},{:.17g} draft={:.17g} "
          "split={} ",
          m.panels ? panels_hash(*m.panels) : io::content_hash(io::read_file(m.file)), m.file.extension().string(),
          m.format, m.length_scale, m.translation.x(), m.translation.y(), m.translation.z(), m.heel_deg, m.trim_deg,
          m.draft, m.split_at_waterline);
      if (m.yaw_deg != 0) all += fmt::format("yaw={:.17g} ", m.yaw_deg);
      if (m.remesh_size > 0)
        all += fmt::format("rmsh={:.17g},{:.17g},{:.17g} ", m.remesh_size, m.remesh_feature_deg, m.remesh_max_turn_deg);
    }
  }
  return io::content_hash(all);
}

namespace {

/// The earlier database's successful solution of the same problem (frequency, speed, waves), if any.
solver::FrequencyResult* solved_before(FrequencyDatabase* earlier, const solver::EncounterProblem& pb) {
  if (!earlier) return nullptr;
  for (auto& r : earlier->results) {
    if (!r.ok || r.omega != pb.omega_e || r.speed != pb.speed || r.waves.size() != pb.waves.size()) continue;
    if (std::equal(r.waves.begin(), r.waves.end(), pb.waves.begin(),
                   [](const auto& a, const auto& b) { return a.omega == b.omega && a.beta == b.beta; }))
      return &r;
  }
  return nullptr;
}

}  // namespace

FrequencyDatabase solve_database(const RunConfig& cfg, const solver::Solver& solver, const std::vector<double>& omegas,
                                 const RunOptions& opt, const FrequencyDone& after_each, FrequencyDatabase* earlier,
                                 bool distribute) {
  FrequencyDatabase db;
  const std::vector<solver::EncounterProblem> problems = database_problems(cfg, omegas, db.plan);
  db.problems = problems.size();
  if (db.plan && !db.plan->left_out.empty())
    db.warnings.push_back(fmt::format(
        "{} (frequency, heading) pairs have |omega_e| below 2 % of omega (waves keeping pace with the ship, no linear "
        "response): they are left out of rao.csv and loads.csv and contribute nothing to the statistics",
        db.plan->left_out.size()));
  const std::string fp = fingerprint(cfg);
  const bool need_panels = solver.settings().keep_panel_values;
  ProgressBar bar(static_cast<int>(problems.size()), !opt.quiet, opt.progress);
  // Taken from the earlier round or the cache first; the rest solved (over the MPI ranks when
  // `distribute`), the database filled in order as the results come.
  std::vector<std::optional<solver::FrequencyResult>> slot(problems.size());
  std::vector<std::size_t> unsolved;
  std::vector<solver::EncounterProblem> to_solve;
  for (std::size_t f = 0; f < problems.size(); ++f) {
    const solver::EncounterProblem& pb = problems[f];
    if (solver::FrequencyResult* before = solved_before(earlier, pb)) {
      slot[f] = std::move(*before);
      before->ok = false;  // taken
      continue;
    }
    std::string damaged;
    if (opt.resume) slot[f] = io::load_frequency(cfg.output_dir, fp, pb, need_panels, &damaged);
    if (!damaged.empty()) db.warnings.push_back("cache entry " + damaged + ": solved again");
    if (slot[f]) ++db.reused;
    if (!slot[f]) unsolved.push_back(f), to_solve.push_back(pb);
  }
  const auto flush = [&] {
    while (db.results.size() < problems.size() && slot[db.results.size()]) {
      const std::size_t f = db.results.size();
      db.results.push_back(std::move(*slot[f]));
      if (after_each) after_each(db);
      bar.update(static_cast<int>(f + 1), problems[f].omega_e, "done");
    }
  };
  flush();
  if (!unsolved.empty()) bar.update(static_cast<int>(unsolved.front()), to_solve.front().omega_e, "solving");
  try {
    solve_problems(solver, to_solve, distribute, InterruptGuard::stop_requested,
                   [&](std::size_t k, solver::FrequencyResult&& r) {
                     io::save_frequency(cfg.output_dir, fp, r);
                     slot[unsolved[k]] = std::move(r);
                     flush();
                     if (k + 1 < unsolved.size())
                       bar.update(static_cast<int>(unsolved[k + 1]), to_solve[k + 1].omega_e, "solving");
                   });
  } catch (const solver::Cancelled&) {
    // abandoned by a second interrupt: the finished frequencies stand
  }
  bar.finish();
  if (earlier && !InterruptGuard::stop_requested()) {
    db.zero_frequency = earlier->zero_frequency, db.infinite_frequency = earlier->infinite_frequency;
  } else if (!InterruptGuard::stop_requested()) {
    try {
      solve_limits(cfg, solver, db);
    } catch (const solver::Cancelled&) {
    }
  }
  check_damping(db);
  db.interrupted = InterruptGuard::stop_requested();
  return db;
}

}  // namespace seabem::app
