// SPDX-License-Identifier: GPL-3.0-or-later
#include "roll_linearisation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seabem/core/dofs.hpp"
#include "seabem/error.hpp"
#include "seabem/spectra/linearisation.hpp"

namespace seabem::app {
namespace {

using io::CsvTable;

struct Case {
  std::size_t sea;
  std::size_t heading_index;
  std::string heading;  ///< as written in statistics.csv
  std::string crest;
  StatisticsFilter filter() const { return {sea, heading_index, crest, "", "", ""}; }
};

/// Whether a statistics.csv row belongs to the case (its sea state, heading and crest).
bool row_of(const io::Table& t, const std::vector<std::string>& row, const Case& c) {
  return row[t.column("sea_state")] == std::to_string(c.sea + 1) && row[t.column("heading_deg")] == c.heading &&
         row[t.column("crest")] == c.crest;
}

/// sigma of the roll rate (rad/s) of body b in the case: the one row the filter leaves.
double roll_rate_sigma(const RunConfig& cfg, const StatisticsInput& in, std::size_t b, const Case& c) {
  StatisticsFilter only = c.filter();
  only.quantity = "velocity";
  only.location = motion_location(in, b);
  only.component = kDofNames[3];
  const auto tables = compute_statistics(cfg, in, only);
  SEABEM_REQUIRE(tables.has_value(), "roll linearisation: no statistics");
  const io::Table& t = tables->statistics.table();
  if (t.rows.size() != 1)
    throw Error(fmt::format("roll linearisation: {} roll-rate rows for sea state {} heading {} {}-crested, expected 1",
                            t.rows.size(), c.sea + 1, c.heading, c.crest));
  return std::sqrt(std::stod(t.rows.front()[t.column("m0")])) * std::numbers::pi / 180.0;  // m0 in deg^2/s^2
}

/// B44_eq of every QROLL body for one case: scalar fixed points body by body, swept until none moves.
RollLinearisation linearise(const RunConfig& cfg, const MotionSystem& system, const ResponsesWith& responses,
                            const Case& c, double heading_deg) {
  MotionSystem s = system;
  RollLinearisation out{c.sea, heading_deg, c.crest, {}, {}, 0, true};
  const std::size_t nb = cfg.bodies.size();
  for (std::size_t b = 0; b < nb; ++b) out.damping.push_back(system.external_damping(6 * b + 3, 6 * b + 3));
  out.sigma_rate.assign(nb, 0.0);
  for (int sweep = 0; sweep < 10; ++sweep) {
    bool moved = false;
    for (std::size_t b = 0; b < nb; ++b) {
      const double b2 = cfg.bodies[b].quadratic_roll_damping;
      if (b2 <= 0) continue;
      const auto i = static_cast<Eigen::Index>(6 * b + 3);
      const auto sigma = [&](double damping) {
        s.external_damping(i, i) = damping;
        return roll_rate_sigma(cfg, responses(s, false), b, c);
      };
      // Below 1e-6 of the critical roll damping (head seas: no roll) the quadratic part does not matter.
      const double critical =
          2 * std::sqrt(std::max(0.0, (system.stiffness(i, i) + system.external_stiffness(i, i)) * system.mass(i, i)));
      const auto eq =
          spectra::equivalent_linear_damping(system.external_damping(i, i), b2, sigma, 1e-4, 1e-6 * critical);
      moved = moved || std::abs(eq.damping - out.damping[b]) > 1e-4 * eq.damping;
      s.external_damping(i, i) = out.damping[b] = eq.damping;
      out.sigma_rate[b] = eq.sigma_velocity;
      out.iterations += eq.iterations;
      out.converged = out.converged && eq.converged;
    }
    if (!moved || nb == 1) break;
  }
  return out;
}

}  // namespace

std::string RollLinearisation::text() const {
  std::string bodies;
  for (std::size_t b = 0; b < damping.size(); ++b)
    bodies += fmt::format("{}body {}: B44_eq {:.6g} N m s/rad, sigma of the roll rate {:.4g} rad/s", b ? "; " : "",
                          b + 1, damping[b], sigma_rate[b]);
  return fmt::format("roll damping linearised for sea state {}, heading {:g} deg, {}-crested: {} ({} evaluations{})",
                     sea_state + 1, heading_deg, crest, bodies, iterations, converged ? "" : ", NOT converged");
}

bool has_quadratic_roll_damping(const RunConfig& cfg) {
  for (const auto& b : cfg.bodies)
    if (b.quadratic_roll_damping > 0) return true;
  return false;
}

LinearisedStatistics linearised_statistics(const RunConfig& cfg, const MotionSystem& system,
                                           const ResponsesWith& responses) {
  LinearisedStatistics out;
  const StatisticsInput linear = responses(system, true);
  out.tables = compute_statistics(cfg, linear);
  if (!out.tables || !has_quadratic_roll_damping(cfg)) return out;
  const io::Table& first = out.tables->statistics.table();
  CsvTable merged(first.header, first.columns);
  merged.add_header(
      "roll damping: FIDP QROLL, the quadratic roll damping b2 |roll rate| roll rate, linearised per sea state, "
      "heading and crest, B44_eq = B44_ext + sqrt(8/pi) b2 sigma_rolldot (stochastic linearisation; docs/motions.md); "
      "each row below uses the motions and loads solved with its B44_eq");
  std::vector<std::string> crests{"long"};
  if (cfg.spreading_s > 0) crests.push_back("short");
  for (std::size_t si = 0; si < cfg.sea_states.size(); ++si)
    for (std::size_t hi = 0; hi < linear.rao.headings_deg.size(); ++hi)
      for (const auto& crest : crests) {
        const double h = linear.rao.headings_deg[hi];
        const Case c{si, hi, CsvTable::num(h), crest};
        if (std::none_of(first.rows.begin(), first.rows.end(), [&](const auto& row) { return row_of(first, row, c); }))
          continue;  // a short-crested sea the headings do not cover (stated in the header)
        RollLinearisation lin = linearise(cfg, system, responses, c, h);
        MotionSystem s = system;
        for (std::size_t b = 0; b < lin.damping.size(); ++b) s.external_damping(6 * b + 3, 6 * b + 3) = lin.damping[b];
        const auto tables = compute_statistics(cfg, responses(s, true), c.filter());  // the case's rows only
        for (const auto& row : tables->statistics.table().rows) merged.row(row);
        merged.add_header(lin.text());
        out.linearisations.push_back(std::move(lin));
      }
  out.tables->statistics = std::move(merged);
  return out;
}

}  // namespace seabem::app
