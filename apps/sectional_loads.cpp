// SPDX-License-Identifier: GPL-3.0-or-later
#include "sectional_loads.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mass_correction.hpp"

namespace seabem::app {
namespace {

constexpr const char* kWholeBody = "__whole_body__";

std::vector<int> body_panels(const solver::Solver& solver, int body) {
  std::vector<int> panels;
  for (int i = 0; i < solver.hull_mesh().panel_count(); ++i)
    if (solver.hull_body()(i) == body) panels.push_back(i);
  return panels;
}

}  // namespace

std::vector<loads::Cut> load_cuts(const RunConfig& cfg, const Mesh& hull, const std::vector<int>& panels0,
                                  const PreparedBody& b0) {
  std::vector<loads::Cut> cuts;
  for (const auto& c : cfg.cuts) {
    loads::Cut cut;
    if (c.kind == CutSpec::Kind::Fraction) {
      cut = loads::transverse_cut_at_fraction(hull, c.value, panels0);
      cut.name = fmt::format("x/L={:g}", c.value);
    } else if (c.kind == CutSpec::Kind::Metres) {
      cut.kind = loads::Cut::Kind::Transverse;
      cut.position = c.value;
      cut.name = fmt::format("x={:g}m", c.value);
    } else {
      cut.kind = loads::Cut::Kind::Longitudinal;
      cut.position = 0.0;
      cut.name = "centreplane";
    }
    cuts.push_back(cut);
  }
  if (cfg.distribution_cuts > 0)
    for (auto c : loads::load_distribution_cuts(hull, cfg.distribution_cuts, panels0)) {
      c.name = "dist:" + c.name;
      cuts.push_back(c);
    }
  loads::Cut whole;
  whole.kind = loads::Cut::Kind::Transverse;
  whole.position = hull.vertices.col(0).maxCoeff() + 1.0;
  whole.moment_point = b0.cog;
  whole.name = kWholeBody;
  cuts.push_back(whole);
  return cuts;
}

namespace {

/// One pair's loads from the pressures of its solution. With the zero-speed approximations (FSCO STF /
/// NONE) the pressures are the zero-speed ones at the wave frequency, and so are the motions used
/// here (not the pair's), so that pressure and inertia balance (stated in loads.csv).
loads::FrequencyLoads pair_loads(const loads::LoadModel& model, PairMethod method, const WavePair& p,
                                 const Eigen::RowVectorXcd& rao, const MotionSystem& s) {
  const solver::WavePressures pr = solver::wave_pressures(*p.panels, p.row);
  const solver::FrequencyResult& r = *p.panels;
  const Eigen::RowVectorXcd x = method == PairMethod::ZeroSpeed || method == PairMethod::Panel
                                    ? rao
                                    : motion_response(s, pr.omega_e, r.added_mass, r.damping, r.excitation.row(p.row));
  return model.evaluate(pr, x, external_force(s, pr.omega_e, x, 0));
}

}  // namespace

bool is_whole_body(const loads::Cut& cut) { return cut.name == kWholeBody; }

loads::FrequencyLoads not_a_load(const loads::LoadModel& model) {
  loads::FrequencyLoads fl;
  const Eigen::MatrixXcd nan = Eigen::MatrixXcd::Constant(1, 6, std::numeric_limits<double>::quiet_NaN());
  for (const auto& c : model.cuts()) {
    loads::CutLoads cl;
    cl.cut = c;
    cl.load = cl.froude_krylov = cl.diffraction = cl.radiation = cl.hydrostatic = cl.gravity = cl.inertia =
        cl.frame_rotation = cl.external = nan;
    fl.cuts.push_back(std::move(cl));
  }
  return fl;
}

void split_residual(SectionalLoads& out) {
  double max_force = 0, max_moment = 0, res_force = 0, res_moment = 0;
  for (auto& fl : out.frequencies) {
    for (const auto& cl : fl.cuts) {
      const bool whole = cl.cut.name == kWholeBody;
      for (Eigen::Index h = 0; h < cl.load.rows(); ++h)
        for (int k = 0; k < 6; ++k) {
          double& worst = whole ? (k < 3 ? res_force : res_moment) : (k < 3 ? max_force : max_moment);
          if (std::isfinite(std::abs(cl.load(h, k)))) worst = std::max(worst, std::abs(cl.load(h, k)));
        }
    }
    fl.cuts.erase(std::remove_if(fl.cuts.begin(), fl.cuts.end(),
                                 [](const loads::CutLoads& cl) { return cl.cut.name == kWholeBody; }),
                  fl.cuts.end());
  }
  out.residual_force = max_force > 0 ? res_force / max_force : 0.0;
  out.residual_moment = max_moment > 0 ? res_moment / max_moment : 0.0;
  if (!out.body_fixed && std::max(out.residual_force, out.residual_moment) > 0.01)
    out.warnings.push_back(
        fmt::format("loads: the whole-body residual is {:.2g} % of the largest sectional force and {:.2g} % of the "
                    "largest moment (loads.csv header): the body is not in equilibrium at its CoG (weight against "
                    "buoyancy, CoG against the centre of buoyancy), or the wetted surface is not closed by z = 0 "
                    "(docs/loads.md)",
                    100 * out.residual_force, 100 * out.residual_moment));
}

loads::MassDistribution deck_mass_distribution(const RunConfig& cfg, const PreparedBody& b0, const Mesh& hull,
                                               const std::vector<int>& panels, std::string& description) {
  loads::MassDistribution dist;
  if (cfg.lumped_masses.empty() && cfg.mass_strips.empty()) {
    description = "the body mass spread in proportion to the sectional area (40 strips)";
    return loads::mass_from_sectional_area(hull, {b0.mass, b0.cog, b0.inertia}, 40, panels);
  }
  description = "the deck's PMAS/MDIS items";
  for (const auto& pm : cfg.lumped_masses) {
    loads::LumpedMass lm;
    lm.mass = pm.mass;
    lm.position = pm.position;
    lm.inertia = pm.inertia.asDiagonal();
    dist.lumped.push_back(lm);
  }
  for (const auto& ms : cfg.mass_strips)
    dist.strips.push_back({ms.x0, ms.x1, ms.mass_per_metre, ms.y, ms.z, ms.k_y, ms.k_z});
  return dist;
}

SectionalLoads evaluate_sectional_loads(const RunConfig& cfg, const PreparedBody& b0, const solver::Solver& solver,
                                        const WavePairs& pairs, const Motions& motions, const MotionSystem& s,
                                        const loads::MassDistribution& mass) {
  loads::LoadSettings ls;
  ls.rho = cfg.rho;
  ls.g = cfg.g;
  ls.neutral_axis_z = cfg.neutral_axis_z;
  ls.frame = cfg.load_frame_inertial ? loads::Frame::Inertial : loads::Frame::Body;
  const loads::LoadModel model(solver, 0, b0.cog, mass, load_cuts(cfg, solver.hull_mesh(), body_panels(solver, 0), b0),
                               ls);
  SectionalLoads out;
  out.body_fixed = cfg.bodies.front().fixed;
  out.frequencies = stack_per_frequency(pairs, [&](std::size_t i) -> std::optional<loads::FrequencyLoads> {
    const WavePair& p = pairs.pairs[i];
    if (p.left_out) return not_a_load(model);
    if (p.panels->radiation_pressure.size() == 0) return std::nullopt;  // no panel values kept
    return pair_loads(model, pairs.method, p, motions.pair_rao[i], s);
  });
  split_residual(out);
  return out;
}

std::vector<loads::FrequencyLoads> stack_per_frequency(
    const WavePairs& pairs, const std::function<std::optional<loads::FrequencyLoads>(std::size_t)>& row) {
  std::vector<loads::FrequencyLoads> out, rows;  // rows: the pairs of one wave frequency
  for (std::size_t i = 0; i < pairs.pairs.size(); ++i) {
    if (std::optional<loads::FrequencyLoads> r = row(i)) rows.push_back(std::move(*r));
    const WavePair& p = pairs.pairs[i];
    const bool last = i + 1 == pairs.pairs.size() || pairs.pairs[i + 1].frequency != p.frequency;
    if (!last || rows.empty()) continue;
    out.push_back(loads::LoadModel::stack_rows(p.omega, rows));
    rows.clear();
  }
  return out;
}

LoadsMass loads_mass(const RunConfig& cfg, const PreparedBody& b0, const Mesh& hull, const std::vector<int>& panels) {
  const loads::MassProperties deck{b0.mass, b0.cog, b0.inertia};
  std::string source;
  const loads::MassDistribution dist = deck_mass_distribution(cfg, b0, hull, panels, source);
  const loads::MassCheck before = loads::check_mass(dist, deck, 0.01, b0.hydro.waterline_length);
  const CorrectedMass corrected = correct_mass_distribution(dist, deck);
  LoadsMass out{
      corrected.distribution, source + ", corrected to the deck's mass, CoG and inertia: " + corrected.summary, {}};
  for (const auto& w : dist.warnings) out.warnings.push_back("mass distribution: " + w);
  for (const auto& w : before.warnings)
    out.warnings.push_back(w + "; the loads use it corrected to the deck's mass properties (" + corrected.summary +
                           "), the motions the deck's");
  const loads::MassCheck after = loads::check_mass(corrected.distribution, deck, 0.01, b0.hydro.waterline_length);
  for (const auto& w : after.warnings) out.warnings.push_back("mass distribution after the correction: " + w);
  return out;
}

std::optional<SectionalLoads> sectional_loads(const RunConfig& cfg, const PreparedBodies& bodies,
                                              const solver::Solver& solver, const WavePairs& pairs,
                                              const Motions& motions, const MotionSystem& s) {
  if (cfg.cuts.empty() && cfg.distribution_cuts <= 0) return std::nullopt;
  const PreparedBody& b0 = bodies.bodies.front();
  const LoadsMass mass = loads_mass(cfg, b0, solver.hull_mesh(), body_panels(solver, 0));
  SectionalLoads out = evaluate_sectional_loads(cfg, b0, solver, pairs, motions, s, mass.distribution);
  out.mass_distribution = mass.description;
  std::vector<std::string> warnings = mass.warnings;
  warnings.insert(warnings.end(), out.warnings.begin(), out.warnings.end());
  out.warnings = std::move(warnings);
  return out;
}

}  // namespace seabem::app
