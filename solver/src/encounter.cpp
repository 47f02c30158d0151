// SPDX-License-Identifier: GPL-3.0-or-later
// The encounter-frequency problems of a forward-speed run: pairs, their signed encounter
// frequencies, and the groups of nearly equal |omega_e| solved together (docs/motions.md).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "seabem/error.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::solver {
namespace {

/// Groups of the sorted values, each spanning at most `tol` of its smallest member: the index
/// where each group starts.
std::vector<std::size_t> group_starts(const std::vector<double>& sorted, double tol) {
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < sorted.size(); ++i)
    if (starts.empty() || sorted[i] > sorted[starts.back()] * (1.0 + tol)) starts.push_back(i);
  return starts;
}

}  // namespace

EncounterPlan plan_encounter_problems(std::span<const double> omegas, std::span<const double> headings, double speed,
                                      double g, double depth, double tolerance, int max_problems, double min_ratio) {
  SEABEM_REQUIRE(tolerance >= 0 && tolerance < 0.5, "encounter frequencies: the merging tolerance must be in [0, 0.5)");
  EncounterPlan plan;
  std::vector<std::size_t> kept;
  for (std::size_t f = 0; f < omegas.size(); ++f)
    for (std::size_t h = 0; h < headings.size(); ++h) {
      EncounterPlan::Pair p;
      p.frequency = f;
      p.heading = h;
      p.omega = omegas[f];
      p.beta = headings[h];
      p.wavenumber = wave_number(p.omega, g, depth);
      p.omega_e = encounter_frequency(p.omega, p.wavenumber, speed, p.beta);
      (std::abs(p.omega_e) < min_ratio * p.omega ? plan.left_out : kept).push_back(plan.pairs.size());
      plan.pairs.push_back(p);
    }
  std::sort(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(plan.pairs[a].omega_e) < std::abs(plan.pairs[b].omega_e);
  });
  std::vector<double> values;
  for (std::size_t i : kept) values.push_back(std::abs(plan.pairs[i].omega_e));
  double tol = tolerance;
  std::vector<std::size_t> starts = group_starts(values, tol);
  while (max_problems > 0 && static_cast<int>(starts.size()) > max_problems) {
    tol = std::max(2.0 * tol, 1e-6);
    starts = group_starts(values, tol);
  }
  plan.tolerance = tol;
  starts.push_back(values.size());
  for (std::size_t gi = 0; gi + 1 < starts.size(); ++gi) {
    EncounterProblem pb;
    pb.omega_e = 0.5 * (values[starts[gi]] + values[starts[gi + 1] - 1]);
    pb.speed = speed;
    for (std::size_t i = starts[gi]; i < starts[gi + 1]; ++i) {
      EncounterPlan::Pair& p = plan.pairs[kept[i]];
      p.problem = static_cast<int>(plan.problems.size());
      p.row = static_cast<int>(pb.waves.size());
      pb.waves.push_back({p.omega, p.beta});
    }
    plan.problems.push_back(std::move(pb));
  }
  return plan;
}

}  // namespace seabem::solver
