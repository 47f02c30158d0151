// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh convergence study of `seabem run` (mesh_convergence.hpp, docs/meshing.md).
#include "mesh_convergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "checks.hpp"
#include "database.hpp"
#include "interrupt.hpp"
#include "motion_system.hpp"
#include "run_outputs.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/solver/richardson.hpp"

namespace seabem::app {
namespace {

using io::CsvTable;

enum class Kind { AddedMass, Damping, Excitation, Rao };
constexpr const char* kKindNames[] = {"added_mass", "damping", "excitation", "rao"};

/// A quantity: its kind, DOFs (j = -1 for an amplitude) and heading (-1: the coefficients of a
/// zero-speed frequency, the same for every heading).
using Key = std::tuple<Kind, int, int, int>;

/// Per quantity, its value at each compared frequency (NaN: not solved on this level).
using Series = std::map<Key, std::vector<double>>;

/// The index of omega in the compared frequencies, or -1.
int frequency_index(const std::vector<double>& omegas, double omega) {
  for (std::size_t k = 0; k < omegas.size(); ++k)
    if (std::abs(omegas[k] - omega) <= 1e-12 * omegas[k]) return static_cast<int>(k);
  return -1;
}

/// A level's quantities from its pairs and motions as reported (REFP frames).
Series level_series(const WavePairs& pairs, const Motions& motions, const std::vector<double>& omegas) {
  Series s;
  const bool per_heading = pairs.method != PairMethod::ZeroSpeed;  // A, B at the pair's omega_e
  const auto put = [&](Key key, int f, double v) {
    auto& series = s[key];
    if (series.empty()) series.assign(omegas.size(), std::numeric_limits<double>::quiet_NaN());
    series[static_cast<std::size_t>(f)] = v;
  };
  const bool with_raos = !motions.pair_rao.empty();
  for (std::size_t p = 0; p < pairs.pairs.size(); ++p) {
    const WavePair& w = pairs.pairs[p];
    const int f = frequency_index(omegas, w.omega);
    if (w.left_out || f < 0) continue;
    const int h = static_cast<int>(w.heading);
    const int n = static_cast<int>(w.excitation.size());
    for (int i = 0; i < n; ++i) {
      put({Kind::Excitation, i, -1, h}, f, std::abs(w.excitation(i)));
      if (with_raos) put({Kind::Rao, i, -1, h}, f, std::abs(motions.pair_rao[p](i)));
      if (!per_heading && w.heading != 0) continue;
      for (int j = i; j < n; ++j) {
        put({Kind::AddedMass, i, j, per_heading ? h : -1}, f, w.added_mass(i, j));
        put({Kind::Damping, i, j, per_heading ? h : -1}, f, w.damping(i, j));
      }
    }
  }
  return s;
}

double largest(const std::vector<double>& v) {
  double m = 0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m;
}

/// Whether a quantity matters (kRelevantShare): M in the reporting frames.
bool relevant(const Series& fine, const Key& key, const Eigen::MatrixXd& M, const std::vector<double>& omegas) {
  const auto [kind, i, j, h] = key;
  const std::vector<double>& v = fine.at(key);
  if (kind == Kind::AddedMass || kind == Kind::Damping) {
    double m = 0;
    for (std::size_t f = 0; f < v.size(); ++f)
      if (std::isfinite(v[f])) m = std::max(m, std::abs(v[f]) / (kind == Kind::Damping ? omegas[f] : 1.0));
    return m >= kRelevantShare * std::sqrt(std::abs(M(i, i) * M(j, j)));
  }
  double group = 0;  // the same body's translations (rotations), every heading
  for (const auto& [k, series] : fine)
    if (std::get<0>(k) == kind && std::get<1>(k) / 3 == i / 3) group = std::max(group, largest(series));
  return largest(v) >= kRelevantShare * group;
}

struct Worst {
  double share = -1, omega = 0;
  std::string where;
};

std::vector<std::string> header(const RunConfig& cfg, const PreparedBodies& bodies,
                                const std::vector<MeshLevel>& levels) {
  std::vector<std::string> h =
      output_header(cfg, "mesh convergence study (MCNV)", static_cast<int>(bodies.bodies.size()));
  std::string sizes;
  for (std::size_t k = 0; k < levels.size(); ++k)
    sizes += fmt::format("{}level_{}: {} panels, h = {:.4g} m", k ? "; " : "", k + 1, levels[k].panels,
                         levels[k].panel_size);
  h.push_back("levels coarse to fine (the last is the run's own mesh, that of every other file): " + sizes +
              " (h = sqrt(wetted area / panels))");
  h.push_back(
      "extrapolated: to h -> 0, least squares of f = f0 + a h + b h^2 over the levels (two levels: f0 + a h); "
      "estimated_error = |finest - extrapolated|; the true value lies within extrapolated +- uncertainty = " +
      fmt::format("{:g}", solver::kRichardsonSafety) +
      " x the gap to the first-order extrapolation of the two finest levels (docs/meshing.md)");
  h.push_back(
      "error_share, uncertainty_share: over the quantity's largest |finest| over the frequencies; excitation and "
      "rao are amplitudes (N/m, N m/m, m/m, rad/m); added_mass and damping in kg, kg m, kg m^2 (kg/s, ...); "
      "heading_deg '-': a zero-speed coefficient, the same for every heading");
  h.push_back(
      fmt::format("a quantity takes part when it matters to the motions: max |A_ij| (|B_ij| / omega) at "
                  "least {:g} of sqrt(M_ii M_jj), an amplitude at least {:g} of the largest of the body's "
                  "translations (rotations) over the headings",
                  kRelevantShare, kRelevantShare));
  return h;
}

std::vector<std::string> columns(std::size_t levels) {
  std::vector<std::string> c{"omega", "heading_deg", "quantity", "dof_i", "dof_j"};
  for (std::size_t k = 0; k < levels; ++k) c.push_back(fmt::format("level_{}", k + 1));
  c.insert(c.end(), {"extrapolated", "estimated_error", "uncertainty", "error_share", "uncertainty_share"});
  return c;
}

}  // namespace

void check_mesh_convergence(const RunConfig& cfg) {
  if (!cfg.mesh_convergence.active()) return;
  for (const auto& b : cfg.bodies)
    for (const auto& m : b.meshes)
      if (!(m.remesh_size > 0))
        throw deck_error(cfg, "MCNV",
                         fmt::format("the mesh of the MESH card at line {} has no RMSH: the levels are remeshed from "
                                     "each mesh's input at RMSH h times the ratio, so every mesh needs RMSH h",
                                     m.line));
}

RunConfig level_config(const RunConfig& cfg, int k) {
  RunConfig c = cfg;
  const double scale = std::pow(cfg.mesh_convergence.ratio, k);
  for (auto& b : c.bodies)
    for (auto& m : b.meshes) m.remesh_size *= scale;
  c.refinement.on = false;
  c.zero_frequency_limit = c.infinite_frequency_limit = false;
  c.cuts.clear();
  c.distribution_cuts = 0;
  c.pressure_vtk_omegas.clear();
  c.output_dir = cfg.output_dir / "frequencies" / fmt::format("mesh_level_{}", k);
  return c;
}

MeshLevel level_record(const PreparedBodies& bodies, const WavePairs& pairs, const Motions& motions, double seconds) {
  MeshLevel l;
  double area = 0;
  for (const auto& b : bodies.bodies) {
    l.panels += b.wetted.panel_count();
    area += b.wetted.areas.sum();
  }
  l.panel_size = l.panels > 0 ? std::sqrt(area / l.panels) : 0;
  l.seconds = seconds;
  l.pairs = pairs;
  l.motions = motions;
  return l;
}

MeshLevel solve_level(const RunConfig& deck_cfg, const std::vector<double>& omegas, const RunOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  // The levels are solved on rank 0 alone (cluster.hpp): SOLV DISTRIBUTED becomes COMPRESSED there.
  RunConfig cfg = deck_cfg;
  if (cfg.operator_mode == RunConfig::OperatorMode::Distributed)
    cfg.operator_mode = RunConfig::OperatorMode::Compressed;
  const PreparedBodies bodies = prepare_bodies(cfg);
  const solver::Solver solver = make_solver(cfg, bodies, omegas, false, opt.green_factory);
  FrequencyDatabase db = solve_database(cfg, solver, omegas, opt, {});
  MeshLevel l;
  l.interrupted = db.interrupted;
  if (db.interrupted) return l;
  reject_non_finite(bodies, db);
  const WavePairs pairs = wave_pairs(cfg, db, bodies.reference_length);
  Motions motions;
  if (!cfg.hydrodynamics_only && bodies.motion_blocker.empty())
    motions = solve_motions(pairs, motion_system(cfg, bodies, db), pairs.frequencies, cfg.headings_deg.size());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return level_record(bodies, pairs, motions, seconds);
}

MeshConvergence mesh_convergence(const RunConfig& cfg, const PreparedBodies& bodies,
                                 const std::vector<MeshLevel>& levels, const std::vector<double>& omegas,
                                 const ReportFrames& frames, const Eigen::MatrixXd& mass) {
  const Eigen::MatrixXd M = reported_matrix(mass, frames);
  std::vector<Series> series;
  std::vector<double> h;
  for (const auto& l : levels) {
    series.push_back(
        level_series(reported_pairs(l.pairs, frames), reported_motions(l.motions, l.pairs, frames), omegas));
    h.push_back(l.panel_size);
  }
  const Series& fine = series.back();
  const auto names = dof_names(bodies.names());
  MeshConvergence mc{CsvTable(header(cfg, bodies, levels), columns(levels.size())), {}, {}};
  std::map<Kind, Worst> worst;
  std::vector<std::pair<double, std::string>> over;  // quantities above the tolerance
  int quantities = 0;
  const double tol = cfg.mesh_convergence.tolerance;
  for (const auto& [key, values] : fine) {
    const auto [kind, i, j, hd] = key;
    const double scale = largest(values);
    if (!(scale > 0) || !relevant(fine, key, M, omegas)) continue;
    ++quantities;
    const std::string heading = hd < 0 ? "-" : CsvTable::num(cfg.headings_deg[static_cast<std::size_t>(hd)]);
    const std::string what = fmt::format(
        "{} {}{}{}", kKindNames[static_cast<int>(kind)], names[static_cast<std::size_t>(i)],
        j < 0 ? "" : "-" + names[static_cast<std::size_t>(j)], hd < 0 ? "" : " at heading " + heading + " deg");
    double largest_share = 0, at = 0;
    for (std::size_t f = 0; f < omegas.size(); ++f) {
      std::vector<double> v;
      for (const auto& s : series) {
        const auto it = s.find(key);
        if (it != s.end() && std::isfinite(it->second[f])) v.push_back(it->second[f]);
      }
      if (v.size() != levels.size()) continue;  // a level lacks it (failed frequency)
      const solver::Extrapolated e = solver::richardson(h, v);
      std::vector<std::string> row{CsvTable::num(omegas[f]), heading, kKindNames[static_cast<int>(kind)],
                                   names[static_cast<std::size_t>(i)],
                                   j < 0 ? "-" : names[static_cast<std::size_t>(j)]};
      for (double x : v) row.push_back(CsvTable::num(x));
      row.insert(row.end(), {CsvTable::num(e.value), CsvTable::num(e.error), CsvTable::num(e.uncertainty),
                             CsvTable::num(e.error / scale), CsvTable::num(e.uncertainty / scale)});
      mc.table.row(row);
      if (e.error / scale > largest_share) largest_share = e.error / scale, at = omegas[f];
    }
    Worst& w = worst[kind];
    if (largest_share > w.share) w = {largest_share, at, what};
    if (largest_share > tol)
      over.push_back({largest_share, fmt::format("{} {:.2g} % (omega {:.4g} rad/s)", what, 100 * largest_share, at)});
  }
  std::sort(over.rbegin(), over.rend());
  if (!over.empty()) {
    std::string list;
    for (std::size_t k = 0; k < std::min<std::size_t>(over.size(), 5); ++k) list += (k ? "; " : "") + over[k].second;
    mc.warnings.push_back(fmt::format(
        "mesh convergence (MCNV): {} of {} quantities have an estimated discretisation error above {:g} % of their "
        "largest value on the run's mesh; the largest: {}{} (mesh_convergence.csv; refine with a smaller RMSH)",
        over.size(), quantities, 100 * tol, list, over.size() > 5 ? "; ..." : ""));
  }
  nlohmann::json& s = mc.summary;
  s["tolerance"] = tol;
  s["ratio"] = cfg.mesh_convergence.ratio;
  s["quantities"] = quantities;
  s["quantities_over_tolerance"] = over.size();
  for (const auto& l : levels)
    s["levels"].push_back({{"panels", l.panels}, {"panel_size_m", l.panel_size}, {"seconds", l.seconds}});
  for (const auto& [kind, w] : worst)
    s["largest_error_share"][kKindNames[static_cast<int>(kind)]] = {
        {"share", w.share}, {"quantity", w.where}, {"omega_rad_s", w.omega}};
  return mc;
}

}  // namespace seabem::app
