// SPDX-License-Identifier: GPL-3.0-or-later
// Resonance refinement (apps/refinement.hpp) on analytic transfer functions: a one-DOF oscillator
// H = 1 / (c - m w^2 - i b w) with a peak 10 times narrower than the grid spacing, whose spectral
// moment m0 = int |H|^2 S dw is known to 1e-10 (composite Simpson, 2e6 intervals).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <vector>

#include "refinement.hpp"

namespace seabem::app {
namespace {

// m = 1, natural frequency 1.05 rad/s (between grid points), 1 % of critical damping: half-width
// gamma = zeta w_n = 0.0105 rad/s against a grid spacing of 0.2 rad/s.
constexpr double kMass = 1.0, kOmegaN = 1.05, kZeta = 0.01;
constexpr double kStiffness = kMass * kOmegaN * kOmegaN, kDamping = 2 * kZeta * kOmegaN * kMass;
constexpr double kLo = 0.2, kHi = 3.0;

double h2(double w) { return 1.0 / std::norm(std::complex<double>(kStiffness - kMass * w * w, -kDamping * w)); }
double spectrum(double w) { return std::exp(-(w - 1.2) * (w - 1.2) / 0.5); }

double m0_reference() {
  const int n = 2000000;
  const double dx = (kHi - kLo) / n;
  double sum = h2(kLo) * spectrum(kLo) + h2(kHi) * spectrum(kHi);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * h2(kLo + i * dx) * spectrum(kLo + i * dx);
  return sum * dx / 3;
}

/// As the statistics integrate: |H|^2 linear between samples, trapezoidal rule with S.
double m0_on(const std::vector<double>& w) {
  double m0 = 0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    m0 += 0.5 * (w[i + 1] - w[i]) * (h2(w[i]) * spectrum(w[i]) + h2(w[i + 1]) * spectrum(w[i + 1]));
  return m0;
}

std::vector<double> coarse_grid() {
  std::vector<double> w;
  for (int i = 0; i <= 14; ++i) w.push_back(kLo + 0.2 * i);
  return w;
}

/// The callback a run gives the driver, here on the analytic oscillator.
bool evaluate(const std::vector<double>& w, RefinementRound& round) {
  Eigen::VectorXd amplitude(static_cast<Eigen::Index>(w.size()));
  std::vector<double> restoring;
  for (std::size_t i = 0; i < w.size(); ++i) {
    amplitude[static_cast<Eigen::Index>(i)] = std::sqrt(h2(w[i]));
    restoring.push_back(kStiffness - kMass * w[i] * w[i]);
  }
  round.candidates = narrow_peak_frequencies(w, amplitude);
  const auto coarse = coarse_interval_frequencies(w, amplitude, RefinementSpec{}.tolerance);
  round.candidates.insert(round.candidates.end(), coarse.begin(), coarse.end());
  const auto crossings = sign_change_frequencies(w, restoring);
  round.candidates.insert(round.candidates.end(), crossings.begin(), crossings.end());
  round.measures = {{"m0", "m^2", m0_on(w)}, {"peak", "m/m", amplitude.maxCoeff()}};
  return true;
}

TEST(ResonanceRefinement, NarrowOneDofPeakReproducedWithinOnePercentFromACoarseGrid) {
  const double reference = m0_reference();
  std::vector<double> grid = coarse_grid();
  const double coarse = m0_on(grid);
  RefinementSpec spec;  // REFN ON with MAX 60 and the default tolerance
  spec.on = true;
  spec.max_added = 60;
  const RefinementLog log = refine_frequencies(grid, spec, evaluate);
  const double refined = m0_on(grid);
  std::cout << "m0: reference " << reference << ", coarse grid " << coarse << " (" << 100 * (coarse / reference - 1)
            << " %), refined " << refined << " (" << 100 * (refined / reference - 1) << " %); " << log.text() << "\n";
  EXPECT_GT(std::abs(coarse / reference - 1), 0.2);  // the coarse grid misses the peak
  EXPECT_NEAR(refined, reference, 0.01 * reference);
  EXPECT_TRUE(log.converged);
  EXPECT_LE(log.added.size(), 60u);
  // The peak itself: |H| at resonance 1 / (b w_n) within 1 %.
  double peak = 0;
  for (double w : grid) peak = std::max(peak, std::sqrt(h2(w)));
  EXPECT_NEAR(peak, 1 / (kDamping * kOmegaN), 0.01 / (kDamping * kOmegaN));
}

TEST(ResonanceRefinement, BoundOnAddedFrequenciesStopsUnconverged) {
  std::vector<double> grid = coarse_grid();
  RefinementSpec spec;
  spec.on = true;
  spec.max_added = 3;
  const RefinementLog log = refine_frequencies(grid, spec, evaluate);
  EXPECT_EQ(log.added.size(), 3u);
  EXPECT_EQ(grid.size(), coarse_grid().size() + 3);
  EXPECT_FALSE(log.converged);
  EXPECT_NE(log.text().find("not converged"), std::string::npos) << log.text();
  spec.on = false;
  std::vector<double> same = coarse_grid();
  const RefinementLog off = refine_frequencies(same, spec, evaluate);
  EXPECT_EQ(same, coarse_grid());
  EXPECT_TRUE(off.added.empty());
  EXPECT_FALSE(off.enabled);
}

TEST(ResonanceRefinement, DetectorsFindPeaksAndRootsAndLeaveSmoothCurvesAlone) {
  const std::vector<double> w{1, 2, 3, 4, 5};
  Eigen::VectorXd smooth(5), spike(5);
  smooth << 1, 1.1, 1.2, 1.1, 1.0;
  spike << 1, 1, 3, 1, 1;
  EXPECT_TRUE(narrow_peak_frequencies(w, smooth).empty());
  const auto found = narrow_peak_frequencies(w, spike);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].omega, 2.5);
  EXPECT_EQ(found[1].omega, 3.5);
  EXPECT_TRUE(narrow_peak_frequencies(w, spike, 5.0).empty());  // below the relevance floor
  const std::vector<double> f{3, 1, -1, -3, -5};
  const auto roots = sign_change_frequencies(w, f);
  ASSERT_EQ(roots.size(), 1u);
  EXPECT_DOUBLE_EQ(roots[0].omega, 2.5);
  std::string where;
  EXPECT_NEAR(largest_change({{"a", "m", 1.0}, {"b", "m", 1e-9}}, {{"a", "m", 1.02}, {"b", "m", 2e-9}}, where), 0.02,
              1e-12);
  EXPECT_EQ(where, "a");  // b changes by 100 % but is below 1e-3 of its group's scale
}

}  // namespace
}  // namespace seabem::app
