// SPDX-License-Identifier: GPL-3.0-or-later
// Encounter spectra in deep water (docs/spectra.md, "Encounter"): the transform of S(omega) to
// omega_e = omega - k U cos(beta), k = omega^2/g (the formula itself: seabem::encounter_frequency,
// seabem/core/waves.hpp). Inverting it for omega (the up to three branches of following seas) is
// this file's own work.
#include <seabem/core/waves.hpp>
#include <seabem/error.hpp>
#include <seabem/spectra/response.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "encounter_detail.hpp"

namespace seabem::spectra {

namespace {

// Beam seas given in degrees never give cos(beta) = 0 exactly in floating point (cos(pi/2) =
// 6e-17): |cos(beta)| < 1e-12 counts as beam seas, where omega_e = omega, as for zero speed.
bool beam_seas(double heading) { return std::abs(std::cos(heading)) < 1e-12; }

}  // namespace

double detail::encounter_frequency(double omega, double k, double speed, double heading) {
  return seabem::encounter_frequency(omega, k, beam_seas(heading) ? 0.0 : speed, heading);
}

double encounter_tau(double speed, double heading, double g) {
  return beam_seas(heading) ? 0.0 : speed * std::cos(heading) / g;
}

double encounter_frequency(double omega, double speed, double heading, double g) {
  return detail::encounter_frequency(omega, seabem::wave_number(omega, g, std::numeric_limits<double>::infinity()),
                                     speed, heading);
}

EncounterBranches encounter_branches(double omega_e, double speed, double heading, double g) {
  SEABEM_REQUIRE(omega_e >= 0.0, "encounter_branches: omega_e must be >= 0");
  SEABEM_REQUIRE(g > 0.0, "encounter_branches: g must be > 0");
  EncounterBranches out;
  const double tau = encounter_tau(speed, heading, g);
  auto push = [&](double w, double jac) {
    out.omega[static_cast<std::size_t>(out.count)] = w;
    out.jacobian[static_cast<std::size_t>(out.count)] = jac;
    ++out.count;
  };
  if (tau == 0.0) {
    push(omega_e, 1.0);
  } else if (tau < 0.0) {
    // omega_e = omega + |tau| omega^2: one root; 2 omega_e / (1 + sqrt(.)) avoids cancellation.
    const double root = std::sqrt(1.0 - 4.0 * tau * omega_e);
    push(2.0 * omega_e / (1.0 + root), root);
  } else {
    // omega_e(omega) = omega - tau omega^2 rises to 1/(4 tau) at omega = 1/(2 tau), returns to 0 at
    // 1/tau and is negative beyond. Positive branch: tau w^2 - w + we = 0, roots (1 -/+ sqrt(d))/(2 tau),
    // d = 1 - 4 tau we, both with |1 - 2 tau w| = sqrt(d). Negative branch (|omega_e| = we):
    // tau w^2 - w - we = 0, root (1 + sqrt(1 + 4 tau we))/(2 tau), |1 - 2 tau w| = sqrt(1 + 4 tau we).
    const double d = 1.0 - 4.0 * tau * omega_e;
    if (d >= 0.0) {
      const double root = std::sqrt(d);
      push(2.0 * omega_e / (1.0 + root), root);
      push((1.0 + root) / (2.0 * tau), root);
    }
    const double root3 = std::sqrt(1.0 + 4.0 * tau * omega_e);
    push((1.0 + root3) / (2.0 * tau), root3);
  }
  return out;
}

double encounter_spectral_density(const WaveSpectrum& spectrum, double omega_e, double speed, double heading,
                                  double g) {
  if (omega_e < 0.0) return 0.0;
  const EncounterBranches br = encounter_branches(omega_e, speed, heading, g);
  double sum = 0.0;
  for (int i = 0; i < br.count; ++i) {
    const double s = spectral_density(spectrum, br.omega[static_cast<std::size_t>(i)]);
    if (s == 0.0) continue;
    const double jac = br.jacobian[static_cast<std::size_t>(i)];
    if (jac == 0.0) return std::numeric_limits<double>::infinity();  // the fold: integrable singularity
    sum += s / jac;
  }
  return sum;
}

Eigen::VectorXd encounter_spectrum_on_grid(const Eigen::VectorXd& omega, const Eigen::VectorXd& density,
                                           const Eigen::VectorXd& grid, double speed, double heading, double g) {
  SEABEM_REQUIRE(omega.size() == density.size() && omega.size() >= 2,
                 "encounter_spectrum_on_grid: omega and density need the same size >= 2");
  SEABEM_REQUIRE(grid.size() >= 2, "encounter_spectrum_on_grid: the omega_e grid needs >= 2 points");
  const Eigen::Index m = grid.size();
  for (Eigen::Index j = 0; j < m; ++j) {
    SEABEM_REQUIRE(grid[j] >= 0.0 && (j == 0 || grid[j] > grid[j - 1]),
                   "encounter_spectrum_on_grid: omega_e grid must be >= 0 and strictly increasing");
  }
  for (Eigen::Index i = 1; i < omega.size(); ++i) {
    SEABEM_REQUIRE(omega[i] > omega[i - 1], "encounter_spectrum_on_grid: omega must increase strictly");
  }
  // Cell edges: midpoints; outer cells symmetric about their node, clipped at 0.
  std::vector<double> edge(static_cast<std::size_t>(m + 1));
  edge[0] = std::max(0.0, grid[0] - 0.5 * (grid[1] - grid[0]));
  for (Eigen::Index j = 1; j < m; ++j) edge[static_cast<std::size_t>(j)] = 0.5 * (grid[j - 1] + grid[j]);
  edge[static_cast<std::size_t>(m)] = grid[m - 1] + 0.5 * (grid[m - 1] - grid[m - 2]);
  double min_cell = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < m; ++j)
    min_cell = std::min(min_cell, edge[static_cast<std::size_t>(j + 1)] - edge[static_cast<std::size_t>(j)]);

  std::vector<double> energy(static_cast<std::size_t>(m), 0.0);
  // Adds energy e spread uniformly over the |omega_e| interval [lo, hi] to the overlapped cells.
  auto deposit = [&](double e, double lo, double hi) {
    if (e == 0.0) return;
    if (hi <= lo) {
      const auto it = std::upper_bound(edge.begin(), edge.end(), lo);
      if (it == edge.begin() || it == edge.end()) return;
      energy[static_cast<std::size_t>(it - edge.begin() - 1)] += e;
      return;
    }
    if (hi <= edge.front() || lo >= edge.back()) return;
    auto it = std::upper_bound(edge.begin(), edge.end(), lo);
    std::size_t j = it == edge.begin() ? 0 : static_cast<std::size_t>(it - edge.begin() - 1);
    for (; j < static_cast<std::size_t>(m) && edge[j] < hi; ++j) {
      const double overlap = std::min(hi, edge[j + 1]) - std::max(lo, edge[j]);
      if (overlap > 0.0) energy[j] += e * overlap / (hi - lo);
    }
  };

  const double tau = encounter_tau(speed, heading, g);
  auto we = [&](double w) { return std::abs(encounter_frequency(w, speed, heading, g)); };
  for (Eigen::Index i = 0; i + 1 < omega.size(); ++i) {
    // Split the interval where |omega_e| turns: the fold 1/(2 tau) and the zero 1/tau (tau > 0).
    std::vector<double> x{omega[i]};
    if (tau > 0.0) {
      for (double t : {0.5 / tau, 1.0 / tau})
        if (t > omega[i] && t < omega[i + 1]) x.push_back(t);
    }
    x.push_back(omega[i + 1]);
    const double h = omega[i + 1] - omega[i];
    auto dens = [&](double w) { return density[i] + (density[i + 1] - density[i]) * (w - omega[i]) / h; };
    for (std::size_t p = 0; p + 1 < x.size(); ++p) {
      const double a = x[p], b = x[p + 1];
      // Sub-divide so that each piece's image spans at most half the narrowest cell.
      const double span = std::abs(we(b) - we(a));
      const int pieces = std::clamp(static_cast<int>(std::ceil(2.0 * span / min_cell)), 1, 256);
      for (int q = 0; q < pieces; ++q) {
        const double x0 = a + (b - a) * q / pieces;
        const double x1 = a + (b - a) * (q + 1) / pieces;
        const double e = 0.5 * (x1 - x0) * (dens(x0) + dens(x1));
        const double e0 = we(x0), e1 = we(x1);
        deposit(e, std::min(e0, e1), std::max(e0, e1));
      }
    }
  }
  Eigen::VectorXd out(m);
  for (Eigen::Index j = 0; j < m; ++j)
    out[j] = energy[static_cast<std::size_t>(j)] /
             (edge[static_cast<std::size_t>(j + 1)] - edge[static_cast<std::size_t>(j)]);
  return out;
}

Eigen::VectorXd encounter_spectrum_on_grid(const WaveSpectrum& spectrum, const Eigen::VectorXd& omega_e_grid,
                                           double speed, double heading, double g, double omega_min, double omega_max,
                                           int n_fine) {
  SEABEM_REQUIRE(omega_max > omega_min && omega_min >= 0.0 && n_fine >= 2,
                 "encounter_spectrum_on_grid: need 0 <= omega_min < omega_max and n_fine >= 2");
  const Eigen::VectorXd omega = Eigen::VectorXd::LinSpaced(n_fine, omega_min, omega_max);
  return encounter_spectrum_on_grid(omega, spectral_density(spectrum, omega), omega_e_grid, speed, heading, g);
}

}  // namespace seabem::spectra
