// SPDX-License-Identifier: GPL-3.0-or-later
// Resonance refinement: where to add wave frequencies, and the loop that adds them (refinement.hpp).
#include "refinement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "motion_system.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {

namespace {

/// Half-power half-width of the peak at sample i from the parabola through 1/|H|^2 at i-1, i, i+1
/// (exact for a resonance 1/|c - m w^2 - i b w|^2 near its peak): sqrt(beta/alpha) of
/// alpha (w - w0)^2 + beta; 0 when the parabola dips below zero (sharper than a resonance).
double peak_half_width(std::span<const double> w, const Eigen::VectorXd& a, std::size_t i) {
  const auto k = static_cast<Eigen::Index>(i);
  const double y0 = 1 / (a[k - 1] * a[k - 1]), y1 = 1 / (a[k] * a[k]), y2 = 1 / (a[k + 1] * a[k + 1]);
  const double d01 = (y1 - y0) / (w[i] - w[i - 1]), d12 = (y2 - y1) / (w[i + 1] - w[i]);
  const double alpha = (d12 - d01) / (w[i + 1] - w[i - 1]);
  if (!(alpha > 0)) return 0;
  const double w0 = 0.5 * (w[i - 1] + w[i]) - d01 / (2 * alpha);
  const double beta = y1 - alpha * (w[i] - w0) * (w[i] - w0);
  return beta > 0 ? std::sqrt(beta / alpha) : 0.0;
}

}  // namespace

std::vector<Candidate> narrow_peak_frequencies(std::span<const double> omega, const Eigen::VectorXd& amplitude,
                                               double floor) {
  std::vector<Candidate> out;
  const double largest = amplitude.maxCoeff();
  for (std::size_t i = 1; i + 1 < omega.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double a = amplitude[k];
    if (!std::isfinite(a) || a < floor || !(a > amplitude[k - 1] && a >= amplitude[k + 1]) || !(a > 0)) continue;
    const double spacing = std::max(omega[i] - omega[i - 1], omega[i + 1] - omega[i]);
    if (spacing <= kResolvedSpacing * peak_half_width(omega, amplitude, i)) continue;
    const double weight = kPeakWeight * (1 + a / std::max(largest, std::max(floor, a)));
    out.push_back({0.5 * (omega[i - 1] + omega[i]), weight});
    out.push_back({0.5 * (omega[i] + omega[i + 1]), weight});
  }
  return out;
}

std::vector<Candidate> coarse_interval_frequencies(std::span<const double> omega, const Eigen::VectorXd& amplitude,
                                                   double tolerance) {
  std::vector<Candidate> out;
  const std::size_t n = omega.size();
  std::vector<double> gap(n > 0 ? n - 1 : 0, 0.0);
  double total = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = omega[i + 1] - omega[i];
    const double p = amplitude[static_cast<Eigen::Index>(i)], q = amplitude[static_cast<Eigen::Index>(i + 1)];
    const double a = p * p, b = q * q, linear = 0.5 * h * (a + b);
    // |H|^2 = 1/y with y linear between the samples (a resonance's 1/|H|^2 is nearly so)
    const double harmonic = (a > 0 && b > 0 && a != b) ? h * a * b * std::log(a / b) / (a - b) : linear;
    if (!std::isfinite(linear) || !std::isfinite(harmonic)) continue;
    gap[i] = std::abs(linear - harmonic);
    total += linear;
  }
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (gap[i] > kIntervalShare * tolerance * total) out.push_back({0.5 * (omega[i] + omega[i + 1]), gap[i] / total});
  return out;
}

std::vector<Candidate> sign_change_frequencies(std::span<const double> omega, std::span<const double> f) {
  std::vector<Candidate> out;
  for (std::size_t i = 0; i + 1 < omega.size(); ++i)
    if (std::isfinite(f[i]) && std::isfinite(f[i + 1]) && (f[i] > 0) != (f[i + 1] > 0) && f[i] != f[i + 1])
      out.push_back({omega[i] + (omega[i + 1] - omega[i]) * f[i] / (f[i] - f[i + 1]), kCrossingWeight});
  return out;
}

std::vector<Candidate> resonance_crossing_frequencies(const WavePairs& pairs, const MotionSystem& system) {
  std::vector<Candidate> out;
  const auto n = system.mass.rows();
  std::size_t headings = 0;
  for (const WavePair& p : pairs.pairs) headings = std::max(headings, p.heading + 1);
  for (std::size_t h = 0; h < headings; ++h) {
    std::vector<const WavePair*> of_heading;  // in frequency order
    for (const WavePair& p : pairs.pairs)
      if (p.heading == h && !p.left_out) of_heading.push_back(&p);
    std::vector<double> omega;
    for (const WavePair* p : of_heading) omega.push_back(p->omega);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double c = system.stiffness(j, j) + system.external_stiffness(j, j);
      const auto k = static_cast<std::size_t>(j);
      if (!(c > 0) || (k < system.fixed.size() && system.fixed[k])) continue;
      std::vector<double> f;
      for (const WavePair* p : of_heading)
        f.push_back(c - p->equation_omega * p->equation_omega * (system.mass(j, j) + p->added_mass(j, j)));
      const auto found = sign_change_frequencies(omega, f);
      out.insert(out.end(), found.begin(), found.end());
    }
  }
  return out;
}

std::vector<Candidate> table_peak_frequencies(const io::TransferTable& table, double tolerance) {
  std::vector<Candidate> out;
  for (Eigen::Index s = 0; s < static_cast<Eigen::Index>(table.series()); ++s) {
    double largest = 0;
    for (const Eigen::MatrixXcd& v : table.values)
      for (Eigen::Index i = 0; i < v.rows(); ++i)
        if (std::isfinite(std::abs(v(i, s)))) largest = std::max(largest, std::abs(v(i, s)));
    for (const Eigen::MatrixXcd& v : table.values) {
      const Eigen::VectorXd a = v.col(s).cwiseAbs();
      if (!(a.maxCoeff() >= kRelevantPeak * largest)) continue;  // e.g. zero by symmetry at this heading
      const auto peaks = narrow_peak_frequencies(table.omega, a, kRelevantPeak * largest);
      const auto coarse = coarse_interval_frequencies(table.omega, a, tolerance);
      out.insert(out.end(), peaks.begin(), peaks.end());
      out.insert(out.end(), coarse.begin(), coarse.end());
    }
  }
  return out;
}

std::vector<Measure> peak_measures(const io::TransferTable& table, const std::string& prefix) {
  std::vector<Measure> out;
  for (std::size_t h = 0; h < table.values.size(); ++h)
    for (std::size_t s = 0; s < table.series(); ++s) {
      const Eigen::VectorXd a = table.values[h].col(static_cast<Eigen::Index>(s)).cwiseAbs();
      const double peak = a.array().isFinite().all() ? a.maxCoeff() : 0.0;
      out.push_back({fmt::format("peak {} {} {} at {} deg", prefix, table.locations[s], table.components[s],
                                 table.headings_deg[h]),
                     table.units[s], peak});
    }
  return out;
}

std::vector<Measure> statistics_measures(const io::Table& statistics) {
  const auto column = [&](std::string_view name) { return statistics.column(name); };
  const std::size_t value = column("significant_amplitude"), unit = column("unit");
  const std::vector<std::size_t> key{column("sea_state"), column("heading_deg"), column("crest"),
                                     column("quantity"),  column("location"),    column("component")};
  std::vector<Measure> out;
  if (value >= statistics.columns.size() || unit >= statistics.columns.size()) return out;
  for (const auto& row : statistics.rows) {
    std::string name = "significant amplitude";
    for (std::size_t k : key)
      if (k < row.size()) name += " " + row[k];
    out.push_back({name, row[unit], std::stod(row[value])});
  }
  return out;
}

double largest_change(const std::vector<Measure>& before, const std::vector<Measure>& after, std::string& where) {
  std::map<std::string, double> scale;
  for (const Measure& m : before) scale[m.group] = std::max(scale[m.group], std::abs(m.value));
  std::map<std::string, double> old;
  for (const Measure& m : before) old[m.name] = m.value;
  double worst = 0;
  for (const Measure& m : after) {
    const auto it = old.find(m.name);
    if (it == old.end()) continue;
    const double floor = 1e-3 * scale[m.group];
    const double denom = std::max(std::abs(it->second), floor);
    const double change = denom > 0 ? std::abs(m.value - it->second) / denom : 0.0;
    if (change > worst) worst = change, where = m.name;
  }
  return worst;
}

std::string RefinementLog::text() const {
  if (!enabled) return "resonance refinement: off (REFN OFF)";
  if (rounds == 0)
    return "resonance refinement (REFN): no peak narrower than the frequency spacing, no frequency added";
  return fmt::format(
      "resonance refinement (REFN): {} wave frequencies added in {} rounds; the last round changed the significant "
      "amplitudes and peaks by at most {:.3g} %{}{}",
      added.size(), rounds, 100 * change, where.empty() ? "" : " (" + where + ")",
      converged ? ""
                : (bounded ? "; stopped at the bound on added frequencies (REFN MAX): not converged" : "; stopped"));
}

namespace {

/// The heaviest candidates first, without those within 1e-3 (relative) of the grid or of a kept one,
/// at most `room`; returned in ascending order.
std::vector<double> new_frequencies(std::vector<Candidate> candidates, const std::vector<double>& grid, int room) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.weight > b.weight; });
  std::vector<double> kept;
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-3 * std::max(std::abs(a), std::abs(b)); };
  auto near_any = [&](const std::vector<double>& sorted, double c) {
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), c);
    return (it != sorted.end() && near(*it, c)) || (it != sorted.begin() && near(*(it - 1), c));
  };
  for (const Candidate& c : candidates) {
    if (static_cast<int>(kept.size()) >= room) break;
    if (!(c.omega > 0) || !std::isfinite(c.omega) || near_any(grid, c.omega) || near_any(kept, c.omega)) continue;
    kept.insert(std::lower_bound(kept.begin(), kept.end(), c.omega), c.omega);
  }
  return kept;
}

}  // namespace

RefinementLog refine_frequencies(std::vector<double>& omegas, const RefinementSpec& spec,
                                 const std::function<bool(const std::vector<double>&, RefinementRound&)>& evaluate) {
  RefinementLog log;
  log.enabled = spec.active();
  RefinementRound round;
  if (!evaluate(omegas, round)) return log;
  while (log.enabled) {
    const int room = spec.max_added - static_cast<int>(log.added.size());
    const std::vector<double> extra = new_frequencies(round.candidates, omegas, std::min(room, std::max(4, room / 3)));
    if (extra.empty()) {
      log.converged = room > 0 || round.candidates.empty();
      log.bounded = !log.converged;
      break;
    }
    std::vector<double> grid = omegas;
    grid.insert(grid.end(), extra.begin(), extra.end());
    std::sort(grid.begin(), grid.end());
    RefinementRound next;
    if (!evaluate(grid, next)) break;
    omegas = grid;
    log.added.insert(log.added.end(), extra.begin(), extra.end());
    ++log.rounds;
    log.change = largest_change(round.measures, next.measures, log.where);
    round = std::move(next);
    if (log.change < spec.tolerance) {
      log.converged = true;
      break;
    }
  }
  return log;
}

}  // namespace seabem::app
