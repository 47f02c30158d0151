// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of seabem::spectra: wave spectra, spreading, sea states, encounter spectra and response
// statistics. Every test names its reference (closed form, textbook relation or a brute-force
// computation written here, independent of the library's quadrature) and its tolerance.
#include <gtest/gtest.h>

#include <seabem/error.hpp>
#include <seabem/spectra/linearisation.hpp>
#include <seabem/spectra/response.hpp>
#include <seabem/spectra/spectra.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace sp = seabem::spectra;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double g = 9.81;

/// Independent reference integral: trapezoid on a uniform grid (test-side, not the library's Gauss).
double trapezoid(const std::function<double(double)>& f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = 0.5 * (f(a) + f(b));
  for (int i = 1; i < n; ++i) s += f(a + i * h);
  return s * h;
}

/// m0 of a spectrum by brute force: trapezoid on [0.01, 40] rad/s with 4e5 intervals; the omega^-5
/// tail beyond 40 rad/s, m0 (1 - exp(-b/40^4)) ~ 1e-7 m0 for these spectra, is left out.
double brute_m0(const sp::WaveSpectrum& s) {
  return trapezoid([&](double w) { return sp::spectral_density(s, w); }, 0.01, 40.0, 400000);
}

/// argmax of S on a grid of spacing h over [0.05, 4] rad/s.
double brute_peak(const sp::WaveSpectrum& s, double h) {
  double best = 0.0, arg = 0.0;
  for (double w = 0.05; w < 4.0; w += h) {
    const double v = sp::spectral_density(s, w);
    if (v > best) best = v, arg = w;
  }
  return arg;
}

/// A spectrum and the Hs it was built for.
struct Case {
  sp::WaveSpectrum spectrum;
  double hs;
};

std::vector<Case> spectra_under_test() {
  const double hs_pm_wind = 2.0 * std::sqrt(0.0081 / 0.74) * 15.0 * 15.0 / g;  // Pierson & Moskowitz 1964
  std::vector<double> w, d;
  const auto j = sp::jonswap(2.5, 9.0, 3.3);
  for (int i = 0; i <= 3000; ++i) {
    w.push_back(0.1 + i * 1e-3);
    d.push_back(sp::spectral_density(j, w.back()));
  }
  return {{sp::ittc_1978(3.0, 8.0), 3.0},     {sp::bretschneider(3.0, 10.0), 3.0},
          {sp::pierson_moskowitz(4.0), 4.0},  {sp::pierson_moskowitz_from_wind(15.0), hs_pm_wind},
          {sp::jonswap(3.0, 10.0, 3.3), 3.0}, {sp::jonswap(2.0, 7.0, 7.0, 0.05, 0.12), 2.0},
          {sp::jonswap(5.0, 12.0, 1.0), 5.0}, {sp::tabulated_spectrum(w, d), 2.5}};
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Wave spectra

// Every spectrum integrates to Hs^2/16 (brute-force trapezoid; tolerance 0.5 %, as specified). The
// ITTC 1978 constants 173/691 give +0.145 % by construction.
TEST(WaveSpectrum, IntegratesToHsSquaredOver16Within0p5Percent) {
  for (const auto& [s, hs] : spectra_under_test()) {
    const double m0 = brute_m0(s);
    SCOPED_TRACE(s.description);
    const double target = hs * hs / 16.0;
    std::printf("m0 / (Hs^2/16) - 1 = %+.2e  %s\n", m0 / target - 1, s.description.c_str());
    EXPECT_NEAR(m0 / target, 1.0, 5e-3);
    // The library's closed-form / Gauss energy agrees with the brute force to 1e-6.
    EXPECT_NEAR(sp::spectral_m0(s) / m0, 1.0, 1e-6);
  }
}

// The ITTC 1978 closed form with its published constants (ITTC 1978; e.g. Journee & Massie 2001,
// ch. 5): S = A w^-5 exp(-B w^-4), A = 173 Hs^2/T1^4, B = 691/T1^4; tolerance 1e-13 relative.
TEST(WaveSpectrum, Ittc1978MatchesClosedForm) {
  const double hs = 4.5, t1 = 9.0;
  const auto s = sp::ittc_1978(hs, t1);
  const double A = 173.0 * hs * hs / std::pow(t1, 4), B = 691.0 / std::pow(t1, 4);
  for (double w = 0.2; w < 3.0; w += 0.05) {
    const double ref = A / std::pow(w, 5) * std::exp(-B / std::pow(w, 4));
    EXPECT_NEAR(sp::spectral_density(s, w) / ref, 1.0, 1e-13) << "omega " << w;
  }
  // m0 = A/(4B) = 173/(4*691) Hs^2 = 1.00145 Hs^2/16.
  EXPECT_NEAR(sp::spectral_m0(s), A / (4 * B), 1e-14);
  EXPECT_NEAR(s.hs / hs, std::sqrt(173.0 * 16.0 / (4.0 * 691.0)), 1e-14);
}

// The Tp form S = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4) (e.g. DNV-RP-C205 2010 eq. 3.5.5.1 with
// the PM spectrum in Hs, Tp); tolerance 1e-13. And the ITTC T1 form equals it with
// T1 = 0.7718 Tp up to the rounding of 173/691 (172.8/691.2 exact): 0.3 % on [0.8 wp, 3 wp].
TEST(WaveSpectrum, BretschneiderTpFormAndT1Relation) {
  const double hs = 3.0, tp = 10.0, wp = 2 * pi / tp;
  const auto s = sp::bretschneider(hs, tp);
  for (double w = 0.2; w < 3.0; w += 0.05) {
    const double ref = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) / std::pow(w, 5) * std::exp(-1.25 * std::pow(wp / w, 4));
    EXPECT_NEAR(sp::spectral_density(s, w) / ref, 1.0, 1e-13);
  }
  // T1/Tp = 2 pi m0/m1 / Tp = (4/5)^(1/4) / Gamma(3/4) from m_n = a/4 b^((n-4)/4) Gamma((4-n)/4).
  const double ratio = std::pow(0.8, 0.25) / std::tgamma(0.75);
  EXPECT_NEAR(ratio, 0.77178, 1e-5);
  EXPECT_NEAR(sp::bretschneider_t1_over_tp(), ratio, 1e-15);
  EXPECT_NEAR(sp::bretschneider_tz_over_tp(), 0.71037, 1e-5);
  const auto ittc = sp::ittc_1978(hs, ratio * tp);
  for (double w = 0.8 * wp; w < 3.0 * wp; w += 0.01)
    EXPECT_NEAR(sp::spectral_density(ittc, w) / sp::spectral_density(s, w), 1.0, 3e-3) << "omega " << w;
}

// Peaks: argmax on a 1e-3 rad/s grid within one grid spacing of 2 pi / Tp; PM peak at
// wp = 0.877 g / U19.5 and 0.401 sqrt(g / Hs) (textbook values, e.g. Faltinsen 1990 ch. 2; 1e-3 rel.).
TEST(WaveSpectrum, PeaksAtTpWithinGridSpacing) {
  const double h = 1e-3;
  for (const auto& [s, hs] : spectra_under_test()) {
    SCOPED_TRACE(s.description);
    EXPECT_NEAR(brute_peak(s, h), 2 * pi / s.tp, h);
  }
  EXPECT_NEAR(sp::peak_frequency(sp::bretschneider(2.0, 8.0)), 2 * pi / 8.0, 1e-15);
  EXPECT_NEAR(sp::peak_frequency(sp::pierson_moskowitz_from_wind(20.0)) / (0.877 * g / 20.0), 1.0, 1e-3);
  EXPECT_NEAR(sp::peak_frequency(sp::pierson_moskowitz(5.0)) / (0.401 * std::sqrt(g / 5.0)), 1.0, 1e-3);
  // ITTC: peak where the base form's derivative vanishes, w^4 = 4B/5, with B = 691/T1^4.
  const auto ittc = sp::ittc_1978(3.0, 8.0);
  EXPECT_NEAR(sp::peak_frequency(ittc), std::pow(0.8 * 691.0 / std::pow(8.0, 4), 0.25), 1e-14);
}

// PM from the wind: Hs = 0.21 U^2/g (2 sqrt(alpha/beta) = 0.2092; Pierson & Moskowitz 1964), 1e-3.
TEST(WaveSpectrum, PiersonMoskowitzWindHeight) {
  const auto s = sp::pierson_moskowitz_from_wind(15.0);
  EXPECT_NEAR(s.hs / (2.0 * std::sqrt(0.0081 / 0.74) * 15.0 * 15.0 / g), 1.0, 1e-12);
  EXPECT_NEAR(s.hs / (0.2092 * 15.0 * 15.0 / g), 1.0, 1e-3);
}

// JONSWAP with gamma = 1 is the Bretschneider (Hs, Tp) spectrum, and the PM(Hs) spectrum at PM's
// own Tp: relative 1e-12.
TEST(WaveSpectrum, JonswapGammaOneEqualsBretschneiderAndPM) {
  const auto j = sp::jonswap(3.0, 10.0, 1.0);
  const auto b = sp::bretschneider(3.0, 10.0);
  EXPECT_EQ(j.normalisation, 1.0);
  const auto pm = sp::pierson_moskowitz(3.0);
  const auto jpm = sp::jonswap(3.0, pm.tp, 1.0);
  for (double w = 0.1; w < 5.0; w += 0.01) {
    EXPECT_NEAR(sp::spectral_density(j, w), sp::spectral_density(b, w), 1e-12 * sp::spectral_density(b, w));
    EXPECT_NEAR(sp::spectral_density(jpm, w), sp::spectral_density(pm, w), 1e-12 * sp::spectral_density(pm, w));
  }
}

// JONSWAP numerical normalisation: m0 = Hs^2/16 by brute force to 1e-6 for gamma 2..7; the
// Goda / DNV-RP-C205 factor 1 - 0.287 ln(gamma) is approximate: within 2 % (measured values in
// docs/spectra.md).
TEST(WaveSpectrum, JonswapNormalisation) {
  for (double gamma : {1.5, 2.0, 3.3, 5.0, 7.0}) {
    const auto s = sp::jonswap(3.0, 10.0, gamma);
    EXPECT_NEAR(brute_m0(s) / (9.0 / 16.0), 1.0, 1e-6) << "gamma " << gamma;
    EXPECT_NEAR(s.hs, 3.0, 1e-9);
    const auto d = sp::jonswap(3.0, 10.0, gamma, 0.07, 0.09, sp::JonswapNormalisation::goda_dnv);
    EXPECT_NEAR(brute_m0(d) / (9.0 / 16.0), 1.0, 2e-2) << "gamma " << gamma;
    std::printf("JONSWAP gamma %.1f: numerical C = %.6f, Goda/DNV 1 - 0.287 ln(gamma) = %.6f, m0 ratio %.5f\n", gamma,
                s.normalisation, d.normalisation, brute_m0(d) / (9.0 / 16.0));
    EXPECT_NEAR(brute_m0(d) / sp::spectral_m0(d), 1.0, 1e-6);  // its hs reports the actual m0
  }
  EXPECT_THROW(sp::jonswap(3.0, 10.0, 0.5), seabem::Error);
}

// The tabulated spectrum reproduces a given spectrum: exact at its nodes (1e-15), within the linear
// interpolation error h^2/8 max|S''| (< 2e-4 of the peak for h = 1e-3) in between, and its m0 is the
// trapezoid of the table (closed form of the piecewise-linear integral, 1e-12).
TEST(WaveSpectrum, TabulatedReproducesGivenSpectrum) {
  const auto ref = sp::jonswap(2.5, 9.0, 3.3);
  std::vector<double> w, d;
  for (int i = 0; i <= 3000; ++i) {
    w.push_back(0.1 + i * 1e-3);
    d.push_back(sp::spectral_density(ref, w.back()));
  }
  const auto t = sp::tabulated_spectrum(w, d);
  const double peak = sp::spectral_density(ref, sp::peak_frequency(ref));
  for (std::size_t i = 0; i < w.size(); i += 7) {
    EXPECT_NEAR(sp::spectral_density(t, w[i]), d[i], 1e-15 * peak);
    if (i + 1 < w.size()) {
      const double mid = 0.5 * (w[i] + w[i + 1]);
      EXPECT_NEAR(sp::spectral_density(t, mid), sp::spectral_density(ref, mid), 2e-4 * peak);
    }
  }
  double trap = 0.0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) trap += 0.5 * (w[i + 1] - w[i]) * (d[i] + d[i + 1]);
  EXPECT_NEAR(sp::spectral_m0(t) / trap, 1.0, 1e-12);
  EXPECT_NEAR(sp::spectral_energy(t, 0.0, 10.0) / trap, 1.0, 1e-12);
  EXPECT_NEAR(t.tp, ref.tp, 2 * pi / (0.698 * 0.698) * 1e-3);  // argmax node within one spacing
  EXPECT_EQ(sp::spectral_density(t, 0.05), 0.0);               // zero outside the table
  EXPECT_EQ(sp::spectral_density(t, 3.2), 0.0);
  // Partial energy of a linear piece, by hand: [0.1, 0.1005] is half of the first interval.
  const double s05 = 0.5 * (d[0] + d[1]);
  EXPECT_NEAR(sp::spectral_energy(t, 0.1, 0.1005), 0.5 * 0.0005 * (d[0] + s05), 1e-18);
  EXPECT_THROW(sp::tabulated_spectrum({1.0, 0.5}, {1.0, 1.0}), seabem::Error);
  EXPECT_THROW(sp::tabulated_spectrum({0.5, 1.0}, {1.0, -1.0}), seabem::Error);
  EXPECT_THROW(sp::tabulated_spectrum({0.5}, {1.0}), seabem::Error);
}

// Cumulative energy of the base form, closed form m0 exp(-b/w^4) (integral of a w^-5 exp(-b w^-4)):
// spectral_energy over [0.5, 1.2] for Bretschneider, 1e-14 relative.
TEST(WaveSpectrum, PartialEnergyClosedForm) {
  const auto s = sp::bretschneider(3.0, 10.0);
  const double b = 1.25 * std::pow(2 * pi / 10.0, 4);
  const double ref = 9.0 / 16.0 * (std::exp(-b / std::pow(1.2, 4)) - std::exp(-b / std::pow(0.5, 4)));
  EXPECT_NEAR(sp::spectral_energy(s, 0.5, 1.2) / ref, 1.0, 1e-14);
  // JONSWAP partial energy against the brute-force trapezoid, 1e-7.
  const auto j = sp::jonswap(3.0, 10.0, 3.3);
  const double brute = trapezoid([&](double w) { return sp::spectral_density(j, w); }, 0.5, 1.2, 200000);
  EXPECT_NEAR(sp::spectral_energy(j, 0.5, 1.2) / brute, 1.0, 1e-7);
}

// ---------------------------------------------------------------------------------------------
// Spreading

// D integrates to 1 over the circle (brute-force trapezoid, 1e-9); cos^2 (s = 1) has C = 2/pi
// exactly (ITTC cos^2 spreading); the bins' weights sum to 1 (1e-10) and are symmetric about theta0.
TEST(Spreading, IntegratesToOneAndBins) {
  for (auto form : {sp::SpreadingForm::cos_power, sp::SpreadingForm::half_angle}) {
    for (double s : {1.0, 2.0, 5.0, 15.5, 40.0}) {
      const sp::Spreading d{form, s, 0.3};
      SCOPED_TRACE("s = " + std::to_string(s));
      const double total = trapezoid([&](double t) { return sp::spreading_density(d, t); }, 0.3 - pi, 0.3 + pi, 50000);
      EXPECT_NEAR(total, 1.0, 1e-9);
      for (int n : {1, 5, 12, 36}) {
        const auto bins = sp::discretise_spreading(d, n);
        ASSERT_EQ(static_cast<int>(bins.size()), n);
        double sum = 0.0;
        for (const auto& b : bins) sum += b.weight;
        EXPECT_NEAR(sum, 1.0, 1e-10) << n << " bins";
        for (int k = 0; k < n; ++k) {
          EXPECT_NEAR(bins[k].weight, bins[n - 1 - k].weight, 1e-12);
          EXPECT_NEAR(bins[k].direction - 0.3, -(bins[n - 1 - k].direction - 0.3), 1e-12);
        }
      }
    }
  }
  const sp::Spreading cos2{sp::SpreadingForm::cos_power, 1.0, 0.0};
  EXPECT_NEAR(sp::spreading_normalisation(cos2), 2.0 / pi, 1e-15);
  EXPECT_NEAR(sp::spreading_density(cos2, pi / 3), 2.0 / pi * 0.25, 1e-15);
  EXPECT_EQ(sp::spreading_density(cos2, 0.6 * pi), 0.0);
  EXPECT_NEAR(sp::spreading_density(cos2, 2 * pi + 0.1), sp::spreading_density(cos2, 0.1), 1e-15);  // periodic
}

// ---------------------------------------------------------------------------------------------
// Encounter frequency and spectra

// omega_e = omega - omega^2 U cos(beta)/g; head seas raise it (omega + kU), zero speed is identity
// (exact, bitwise), and every branch maps back to omega_e (1e-12) with Jacobian |1 - 2 tau omega|.
TEST(Encounter, FrequencyAndBranches) {
  EXPECT_NEAR(sp::encounter_frequency(0.8, 10.0, pi), 0.8 + 0.64 / g * 10.0, 1e-15);
  EXPECT_NEAR(sp::encounter_frequency(0.8, 10.0, 0.0), 0.8 - 0.64 / g * 10.0, 1e-15);
  EXPECT_EQ(sp::encounter_frequency(0.8, 0.0, 0.0), 0.8);
  for (double heading : {0.0, pi / 4, 2.0, pi}) {
    const double tau = 10.0 * std::cos(heading) / g;
    for (double we = 0.0; we < 3.0; we += 0.01) {
      const auto br = sp::encounter_branches(we, 10.0, heading);
      const int expected = tau > 0 ? (we < 0.25 / tau ? 3 : 1) : 1;
      EXPECT_EQ(br.count, expected) << we;
      for (int i = 0; i < br.count; ++i) {
        EXPECT_NEAR(std::abs(sp::encounter_frequency(br.omega[i], 10.0, heading)), we, 1e-12);
        EXPECT_NEAR(br.jacobian[i], std::abs(1.0 - 2.0 * tau * br.omega[i]), 1e-9);
        if (i > 0) {
          EXPECT_LE(br.omega[i - 1], br.omega[i]);
        }
      }
    }
  }
}

// Zero speed leaves the spectrum unchanged (exact equality) for every heading.
TEST(Encounter, ZeroSpeedIsIdentity) {
  const auto s = sp::jonswap(3.0, 10.0, 3.3);
  for (double heading : {0.0, pi / 2, pi, 4.0})
    for (double w = 0.05; w < 4.0; w += 0.01)
      EXPECT_EQ(sp::encounter_spectral_density(s, w, 0.0, heading), sp::spectral_density(s, w));
  // The fold of following seas is +infinity, not a division by zero.
  const double tau = 10.0 / g;
  EXPECT_TRUE(std::isinf(sp::encounter_spectral_density(s, 0.25 / tau, 10.0, 0.0)));
}

namespace {

/// int_0^inf S_e d omega_e by the test's own quadrature of the point-wise encounter density.
/// Following seas: the fold e* = 1/(4 tau) is an inverse-square-root singularity, removed by
/// omega_e = e* (1 - t^2) on [0, e*]; above e* the density is smooth (one branch).
double encounter_m0(const sp::WaveSpectrum& s, double speed, double heading, int moment = 0) {
  const double tau = speed * std::cos(heading) / g;
  auto se = [&](double we) { return sp::encounter_spectral_density(s, we, speed, heading) * std::pow(we, moment); };
  const double e_star = tau > 0.0 ? 0.25 / tau : 0.0;
  if (e_star <= 0.0 || e_star > 60.0) return trapezoid(se, 0.0, 60.0, 200000);
  const double low = trapezoid([&](double t) { return t == 0.0 ? 0.0 : 2.0 * e_star * t * se(e_star * (1.0 - t * t)); },
                               0.0, 1.0, 200000);
  // Just above e* the only branch is omega_3 (Jacobian sqrt(2) or more): smooth; start 1e-12 above.
  return low + trapezoid(se, e_star * (1.0 + 1e-12), 200.0, 400000);
}

}  // namespace

// The encounter transformation conserves m0: int S_e d omega_e = int S d omega (head seas, beam,
// following seas with the three-branch fold inside the spectrum's peak); specified tolerance 1 %,
// asserted 1e-3 (measured ~1e-5; the rest is the omega^-5 tail beyond omega_e = 60 / 200 rad/s).
TEST(Encounter, ConservesM0HeadAndFollowingSeas) {
  const auto s = sp::jonswap(3.0, 10.0, 3.3);
  const double m0 = sp::spectral_m0(s);
  for (double heading : {pi, 2.5, pi / 2, 1.0, 0.0}) {
    for (double speed : {5.0, 10.0}) {
      SCOPED_TRACE("heading " + std::to_string(heading) + " speed " + std::to_string(speed));
      const double ratio = encounter_m0(s, speed, heading) / m0;
      std::printf("encounter m0 conservation U=%.0f beta=%.0f deg: int S_e d omega_e / m0 - 1 = %+.2e\n", speed,
                  heading * 180 / pi, ratio - 1);
      EXPECT_NEAR(ratio, 1.0, 1e-3);
    }
  }
}

// The bin-averaged encounter spectrum for plotting: conserves energy (sum of cell energies = energy
// of the omega range whose |omega_e| lies in the cells, 1e-9) and equals the point-wise S_e at
// regular points (away from the fold, 1 %), following and head seas.
TEST(Encounter, GridSpectrumConservesAndMatchesPointwise) {
  const auto s = sp::bretschneider(3.0, 10.0);
  for (double heading : {0.0, pi}) {
    const double speed = 8.0;
    const Eigen::VectorXd grid = Eigen::VectorXd::LinSpaced(1201, 0.0, 12.0);
    const Eigen::VectorXd omega = Eigen::VectorXd::LinSpaced(40001, 0.05, 3.0);
    const Eigen::VectorXd dens = sp::spectral_density(s, omega);
    const Eigen::VectorXd se = sp::encounter_spectrum_on_grid(omega, dens, grid, speed, heading);
    double cells = 0.0;
    for (Eigen::Index j = 0; j < grid.size(); ++j) {
      const double lo = j == 0 ? 0.0 : 0.5 * (grid[j - 1] + grid[j]);
      const double hi = j + 1 == grid.size() ? grid[j] + 0.005 : 0.5 * (grid[j] + grid[j + 1]);
      cells += (hi - lo) * se[j];
    }
    double trap = 0.0;  // the density is linear between the omega nodes: trapezoid is its exact energy
    for (Eigen::Index i = 0; i + 1 < omega.size(); ++i)
      trap += 0.5 * (omega[i + 1] - omega[i]) * (dens[i] + dens[i + 1]);
    EXPECT_NEAR(cells / trap, 1.0, 1e-9) << "heading " << heading;
    const double tau = speed * std::cos(heading) / g;
    const double peak = se.maxCoeff();
    for (Eigen::Index j = 1; j < grid.size(); j += 10) {
      if (tau > 0 && std::abs(grid[j] - 0.25 / tau) < 0.05) continue;  // the fold's cell average is finite
      if (tau > 0 && grid[j] < 0.02) continue;                         // |omega_e| kink at omega = 1/tau
      EXPECT_NEAR(se[j], sp::encounter_spectral_density(s, grid[j], speed, heading), 1e-2 * peak + 1e-3 * se[j])
          << "omega_e " << grid[j] << " heading " << heading;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Response statistics

namespace {

/// A unit RAO on n frequencies over [lo, hi].
std::pair<Eigen::VectorXd, Eigen::VectorXd> unit_rao(double lo, double hi, int n) {
  return {Eigen::VectorXd::LinSpaced(n, lo, hi), Eigen::VectorXd::Ones(n)};
}

}  // namespace

// A unit RAO gives the wave's significant amplitude Hs/2 (0.5 %), and at zero speed the moments of
// the Bretschneider spectrum over [a, b] in closed form (1e-6): with S = A w^-5 exp(-B w^-4),
//  m0 = A/(4B) [e^{-B/b^4} - e^{-B/a^4}],  m2 = A/4 sqrt(pi/B) [erf(sqrt(B)/a^2) - erf(sqrt(B)/b^2)],
//  m4 = A/4 [E1(B/b^4) - E1(B/a^4)]  (substitutions x = w^-2 and x = w^-4).
TEST(Response, UnitRaoMatchesWaveStatistics) {
  const double hs = 3.0, tp = 10.0;
  const auto s = sp::bretschneider(hs, tp);
  const double A = 5.0 / 16.0 * hs * hs * std::pow(2 * pi / tp, 4), B = 1.25 * std::pow(2 * pi / tp, 4);
  const double a = 0.15, b = 8.0;
  const auto [w, h] = unit_rao(a, b, 25);
  sp::ResponseOptions opt;
  opt.speed = 0.0;
  const auto r = sp::response_statistics(w, h, s, opt);
  EXPECT_NEAR(r.significant_amplitude / (hs / 2), 1.0, 5e-3);
  EXPECT_NEAR(r.significant_double_amplitude, 2.0 * r.significant_amplitude, 1e-15);
  const double m0 = A / (4 * B) * (std::exp(-B / std::pow(b, 4)) - std::exp(-B / std::pow(a, 4)));
  const double m2 = A / 4 * std::sqrt(pi / B) * (std::erf(std::sqrt(B) / (a * a)) - std::erf(std::sqrt(B) / (b * b)));
  auto e1 = [](double x) { return -std::expint(-x); };
  const double m4 = A / 4 * (e1(B / std::pow(b, 4)) - e1(B / std::pow(a, 4)));
  EXPECT_NEAR(r.m0 / m0, 1.0, 1e-6);
  EXPECT_NEAR(r.m2 / m2, 1.0, 1e-6);
  EXPECT_NEAR(r.m4 / m4, 1.0, 1e-6);
  EXPECT_NEAR(r.zero_upcrossing_period, 2 * pi * std::sqrt(m0 / m2), 1e-6 * r.zero_upcrossing_period);
  // Over [0, inf) Tz/Tp = (4/(5 pi))^(1/4); truncation at 8 rad/s moves it by < 0.5 %.
  EXPECT_NEAR(r.zero_upcrossing_period / (tp * sp::bretschneider_tz_over_tp()), 1.0, 5e-3);
  EXPECT_TRUE(r.warnings.empty());
  // Complex RAO of modulus 1 gives the same numbers.
  const Eigen::VectorXcd hc = Eigen::VectorXcd::Constant(25, std::polar(1.0, 0.7));
  EXPECT_NEAR(sp::response_statistics_complex(w, hc, s, opt).m0 / r.m0, 1.0, 1e-14);
}

// The wave energy outside the RAO range is treated as zero and reported: missed fraction against
// the closed-form cumulative m0 exp(-B/w^4) (1e-12), with a warning above the threshold.
TEST(Response, MissedWaveEnergyIsReported) {
  const auto s = sp::bretschneider(3.0, 10.0);
  const double B = 1.25 * std::pow(2 * pi / 10.0, 4);
  const auto [w, h] = unit_rao(0.4, 1.5, 20);
  const auto r = sp::response_statistics(w, h, s);
  const double covered = std::exp(-B / std::pow(1.5, 4)) - std::exp(-B / std::pow(0.4, 4));
  EXPECT_NEAR(r.wave_m0_missed_fraction, 1.0 - covered, 1e-12);
  EXPECT_NEAR(r.wave_m0, 9.0 / 16.0, 1e-14);
  EXPECT_NEAR(r.m0 / r.wave_m0_covered, 1.0, 1e-6);  // unit RAO, zero speed: m0 = covered energy
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("outside the RAO frequency range"), std::string::npos);
}

// Velocity and acceleration: |H|^2 times omega_e^2 and omega_e^4, so m0(velocity) = m2(displacement)
// and m0(acceleration) = m4(displacement), with or without speed (relative 1e-12).
TEST(Response, VelocityAndAccelerationFactors) {
  const auto s = sp::jonswap(3.0, 9.0, 3.3);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(30, 0.2, 3.0);
  const Eigen::VectorXd h = (1.0 / (1.0 + (w.array() - 0.9).square() * 8.0)).matrix();  // a smooth peaked RAO
  for (double speed : {0.0, 7.0}) {
    sp::ResponseOptions o;
    o.speed = speed;
    o.heading = 0.3;  // quartering following seas: fold inside the range for 7 m/s
    const auto d = sp::response_statistics(w, h, s, o);
    o.kind = sp::ResponseKind::velocity;
    const auto v = sp::response_statistics(w, h, s, o);
    o.kind = sp::ResponseKind::acceleration;
    const auto acc = sp::response_statistics(w, h, s, o);
    EXPECT_NEAR(v.m0 / d.m2, 1.0, 1e-12);
    EXPECT_NEAR(v.m2 / d.m4, 1.0, 1e-12);
    EXPECT_NEAR(acc.m0 / d.m4, 1.0, 1e-12);
  }
}

// Interpolation of a coarse RAO: a damped-resonance |H|^2 = 1/((1 - r^2)^2 + (2 zeta r)^2), r = w/w0,
// sampled on 25 frequencies. Reference m0: the exact |H|^2 integrated by brute force. Linear within
// 5 %, monotone cubic within 2 % (measured in docs/spectra.md); the cubic never leaves the range of
// the two neighbouring samples (monotone, Fritsch & Carlson 1980).
TEST(Response, CoarseRaoInterpolation) {
  const auto s = sp::jonswap(3.0, 9.0, 3.3);
  const double w0 = 0.75, zeta = 0.2;
  auto h2 = [&](double w) {
    const double r = w / w0;
    return 1.0 / ((1 - r * r) * (1 - r * r) + 4 * zeta * zeta * r * r);
  };
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(25, 0.2, 2.6);
  Eigen::VectorXd h(w.size());
  for (Eigen::Index i = 0; i < w.size(); ++i) h[i] = std::sqrt(h2(w[i]));
  const double ref = trapezoid([&](double x) { return h2(x) * sp::spectral_density(s, x); }, 0.2, 2.6, 400000);
  sp::ResponseOptions o;
  o.speed = 0.0;
  o.interpolation = sp::RaoInterpolation::linear;
  const double lin = sp::response_statistics(w, h, s, o).m0;
  o.interpolation = sp::RaoInterpolation::monotone_cubic;
  const double cub = sp::response_statistics(w, h, s, o).m0;
  std::printf("coarse RAO m0: linear %+.3f %%, monotone cubic %+.3f %% vs exact |H|^2\n", 100 * (lin / ref - 1),
              100 * (cub / ref - 1));
  EXPECT_NEAR(lin / ref, 1.0, 5e-2);
  EXPECT_NEAR(cub / ref, 1.0, 2e-2);
  // zeta = 0.2 on this grid: linear and cubic differ by 2.1 %, above the 2 % resolution warning.
  EXPECT_EQ(sp::response_statistics(w, h, s, o).warnings.size(), 1u);
  o.interpolation_warning = 0.05;
  EXPECT_TRUE(sp::response_statistics(w, h, s, o).warnings.empty());
  const auto spec = sp::response_spectrum(w, h, s, o);
  for (Eigen::Index i = 0; i < spec.omega.size(); ++i) {
    const double x = spec.omega[i];
    Eigen::Index j = 0;
    while (j + 2 < w.size() && w[j + 1] <= x) ++j;
    const double lo = std::min(h[j] * h[j], h[j + 1] * h[j + 1]), hi = std::max(h[j] * h[j], h[j + 1] * h[j + 1]);
    EXPECT_GE(spec.rao_squared[i], lo * (1 - 1e-12));
    EXPECT_LE(spec.rao_squared[i], hi * (1 + 1e-12));
  }
}

// Zero speed: the statistics do not depend on the heading (exact equality), and the response
// spectrum's omega_e equals omega.
TEST(Response, ZeroSpeedHeadingIndependent) {
  const auto s = sp::jonswap(3.0, 9.0, 2.0);
  const auto [w, h] = unit_rao(0.2, 3.0, 20);
  sp::ResponseOptions o;
  o.heading = 0.0;
  const auto a = sp::response_statistics(w, h, s, o);
  o.heading = pi;
  const auto b = sp::response_statistics(w, h, s, o);
  EXPECT_EQ(a.m0, b.m0);
  EXPECT_EQ(a.m2, b.m2);
  EXPECT_EQ(a.m4, b.m4);
  const auto rs = sp::response_spectrum(w, h, s, o);
  EXPECT_EQ((rs.omega - rs.omega_e).cwiseAbs().maxCoeff(), 0.0);
}

// The moments in the omega domain (no Jacobian) equal the omega_e-domain integrals of the
// point-wise encounter spectrum with the fold's singularity removed (test-side quadrature):
// m0 and m2 for following and head seas, 1e-3. The spectrum is a JONSWAP table on [0.2, 3] rad/s
// (zero outside), because with speed m2 of an omega^-5 tail diverges like ln(omega_max) (S omega_e^2
// ~ tau^2 / omega), so both domains must integrate exactly the same support.
TEST(Response, OmegaDomainMomentsEqualEncounterDomain) {
  const auto j = sp::jonswap(3.0, 10.0, 3.3);
  std::vector<double> tw, td;
  for (int i = 0; i <= 2800; ++i) {
    tw.push_back(0.2 + i * 1e-3);
    td.push_back(sp::spectral_density(j, tw.back()));
  }
  const auto s = sp::tabulated_spectrum(tw, td);
  const auto [w, h] = unit_rao(0.2, 3.0, 2);
  for (double heading : {0.0, pi}) {
    sp::ResponseOptions o;
    o.speed = 10.0;
    o.heading = heading;
    o.fine_intervals = 40000;
    const auto r = sp::response_statistics(w, h, s, o);
    EXPECT_NEAR(r.m0 / encounter_m0(s, 10.0, heading, 0), 1.0, 1e-3) << heading;
    EXPECT_NEAR(r.m2 / encounter_m0(s, 10.0, heading, 2), 1.0, 1e-3) << heading;
  }
}

// Short-crested seas: with a heading-independent RAO the moments are the weighted sum of the
// long-crested moments at the bin directions (1e-12); at zero speed they equal the long-crested
// ones (1e-10, weights sum to 1).
TEST(Response, ShortCrestedCombination) {
  const auto s = sp::jonswap(3.0, 10.0, 3.3);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(25, 0.2, 3.0);
  const Eigen::VectorXd h = (1.0 / (1.0 + (w.array() - 0.8).square() * 5.0)).matrix();
  const Eigen::VectorXd headings = Eigen::VectorXd::LinSpaced(12, 0.0, 11 * pi / 6);
  Eigen::MatrixXd table(12, w.size());
  for (int k = 0; k < 12; ++k) table.row(k) = h.transpose();
  const auto bins = sp::discretise_spreading({sp::SpreadingForm::cos_power, 2.0, pi}, 9);
  sp::ResponseOptions o;
  o.speed = 6.0;
  const auto sc = sp::short_crested_response_statistics(w, headings, table, s, bins, o);
  double m0 = 0.0, m2 = 0.0;
  for (const auto& b : bins) {
    o.heading = b.direction;
    const auto r = sp::response_statistics(w, h, s, o);
    m0 += b.weight * r.m0;
    m2 += b.weight * r.m2;
  }
  EXPECT_NEAR(sc.m0 / m0, 1.0, 1e-12);
  EXPECT_NEAR(sc.m2 / m2, 1.0, 1e-12);
  o.speed = 0.0;
  o.heading = 1.0;
  const auto lc = sp::response_statistics(w, h, s, o);
  const auto sc0 = sp::short_crested_response_statistics(w, headings, table, s, bins, o);
  EXPECT_NEAR(sc0.m0 / lc.m0, 1.0, 1e-10);
  // A heading-dependent RAO |H|^2 = 1 + cos(beta) is linear-interpolated between the 30-degree table
  // headings: bins centred on table headings reproduce the table exactly (zero speed, 1e-12).
  for (int k = 0; k < 12; ++k) table.row(k) = (h.array() * std::sqrt(1.0 + std::cos(headings[k]))).matrix().transpose();
  const std::vector<sp::DirectionBin> on_table{{pi / 3, 0, 0, 0.25}, {pi, 0, 0, 0.5}, {-pi / 2, 0, 0, 0.25}};
  const auto sc1 = sp::short_crested_response_statistics(w, headings, table, s, on_table, o);
  const double expected = lc.m0 * (0.25 * (1 + std::cos(pi / 3)) + 0.5 * (1 + std::cos(pi)) + 0.25 * 1.0);
  EXPECT_NEAR(sc1.m0 / expected, 1.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Brute force: a random-phase superposition of wave components seen by an observer moving with
// x = U t (linear theory: eta = sum a_i cos(k_i x cos(beta) - omega_i t + phi_i), k_i = omega_i^2/g,
// a_i = sqrt(2 S(omega_i) d omega), omega_i jittered inside equal bins; fixed seed). Its sample
// variance and its zero-up-crossing period (crossings counted) against the library's encounter
// statistics for a unit RAO over the same band: m0 and Tz = 2 pi sqrt(m0/m2) within 4 %.
namespace {

struct TimeSeriesStats {
  double variance = 0.0;
  double tz = 0.0;
};

TimeSeriesStats moving_observer(const sp::WaveSpectrum& s, double lo, double hi, int n_components, double speed,
                                double heading, int realisations, double duration, double dt, unsigned seed) {
  // An ensemble of independent records (new phases and frequencies each): components with
  // omega_e ~ 0 (omega near g / (U cos beta)) are quasi-static within one record, so one long record
  // estimates their share of the variance poorly; the ensemble average does not. The true mean is
  // 0 and is not subtracted (that would remove the quasi-static energy).
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double dw = (hi - lo) / n_components;
  std::vector<double> amp(n_components), re(n_components), im(n_components), c(n_components), sn(n_components);
  const long steps = static_cast<long>(duration / dt);
  double sum2 = 0.0;
  long upcrossings = 0;
  for (int m = 0; m < realisations; ++m) {
    for (int i = 0; i < n_components; ++i) {
      const double w = lo + (i + u01(rng)) * dw;
      const double k = w * w / g;
      amp[i] = std::sqrt(2.0 * sp::spectral_density(s, w) * dw);
      const double phase = 2 * pi * u01(rng);
      re[i] = std::cos(phase);
      im[i] = std::sin(phase);
      const double rate = k * speed * std::cos(heading) - w;  // d/dt of the phase at x = U t
      c[i] = std::cos(rate * dt);
      sn[i] = std::sin(rate * dt);
    }
    double previous = 0.0;
    for (long t = 0; t < steps; ++t) {
      double eta = 0.0;
      for (int i = 0; i < n_components; ++i) {
        eta += amp[i] * re[i];
        const double r = re[i] * c[i] - im[i] * sn[i];
        im[i] = re[i] * sn[i] + im[i] * c[i];
        re[i] = r;
      }
      if (t > 0 && previous < 0.0 && eta >= 0.0) ++upcrossings;
      previous = eta;
      sum2 += eta * eta;
    }
  }
  TimeSeriesStats out;
  out.variance = sum2 / (static_cast<double>(steps) * realisations);
  out.tz = duration * realisations / upcrossings;
  return out;
}

}  // namespace

TEST(Response, TimeDomainMovingObserverFollowingAndHeadSeas) {
  const auto s = sp::bretschneider(3.0, 10.0);
  const double lo = 0.2, hi = 2.5;
  const auto [w, h] = unit_rao(lo, hi, 2);
  struct Case {
    double speed, heading, hours, dt;
  };
  // 10 m/s following seas: tau = 1.02 s, the fold 1/(2 tau) = 0.49 rad/s is inside the spectral
  // peak (wp = 0.63): three branches. Also quartering following (60 deg) and head seas.
  // Following seas have long encounter periods (Tz ~ 16 s) and the fold piles energy up near
  // omega_e = g/(4U) (a narrow-band part, slow to converge): 36 records of 1 h (~8000 crossings);
  // dt resolves the shortest encounter period (|omega_e(2.5)| = 3.9 rad/s following, 8.9 head) by 14+
  // samples. 300 components. Over 5 other seeds the errors stayed within 2.9 % (variance) and 1.9 % (Tz).
  for (const Case c : {Case{10.0, 0.0, 1.0, 0.1}, Case{10.0, pi / 3, 1.0, 0.1}, Case{10.0, pi, 0.5, 0.05}}) {
    sp::ResponseOptions o;
    o.speed = c.speed;
    o.heading = c.heading;
    const auto r = sp::response_statistics(w, h, s, o);
    const auto ts = moving_observer(s, lo, hi, 300, c.speed, c.heading, 36, c.hours * 3600.0, c.dt, 20261212u);
    std::printf(
        "moving observer U=%.0f beta=%.0f deg: variance %.5f vs m0 %.5f (%+.2f %%), "
        "Tz %.3f vs %.3f s (%+.2f %%)\n",
        c.speed, c.heading * 180 / pi, ts.variance, r.m0, 100 * (ts.variance / r.m0 - 1), ts.tz,
        r.zero_upcrossing_period, 100 * (ts.tz / r.zero_upcrossing_period - 1));
    EXPECT_NEAR(ts.variance / r.m0, 1.0, 4e-2) << "heading " << c.heading;
    EXPECT_NEAR(ts.tz / r.zero_upcrossing_period, 1.0, 4e-2) << "heading " << c.heading;
  }
}

// ---------------------------------------------------------------------------------------------
// Ochi-Hubble (1976) spectra

// Q(a, x) against closed forms: Q(1, x) = e^-x, Q(1/2, x) = erfc(sqrt x), Q(2, x) = (1 + x) e^-x,
// Q(3, x) = (1 + x + x^2/2) e^-x, on both sides of the series / continued-fraction switch x = a + 1:
// 1e-13 relative (absolute where Q < 1e-300 is not representable).
TEST(OchiHubble, IncompleteGammaClosedForms) {
  for (double x : {0.0, 1e-6, 0.1, 0.9, 1.4, 2.6, 3.9, 7.0, 25.0, 120.0}) {
    const double e = std::exp(-x);
    EXPECT_NEAR(sp::regularized_gamma_q(1.0, x), e, 1e-13 * e) << x;
    EXPECT_NEAR(sp::regularized_gamma_q(0.5, x), std::erfc(std::sqrt(x)), 1e-13 * std::erfc(std::sqrt(x))) << x;
    EXPECT_NEAR(sp::regularized_gamma_q(2.0, x), (1 + x) * e, 1e-13 * (1 + x) * e) << x;
    EXPECT_NEAR(sp::regularized_gamma_q(3.0, x), (1 + x + 0.5 * x * x) * e, 1e-13 * (1 + x + 0.5 * x * x) * e) << x;
  }
  EXPECT_EQ(sp::regularized_gamma_q(2.5, std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_THROW(sp::regularized_gamma_q(0.0, 1.0), std::exception);
  EXPECT_THROW(sp::regularized_gamma_q(1.0, -1.0), std::exception);
}

// One component with lambda = 1 is the Bretschneider spectrum (1e-13 relative); any lambda peaks
// at its modal frequency (d ln S / d omega = (4 lambda + 1)(w_m^4/w^5 - 1/w) = 0); two components
// (swell Hs 2 m, Tp 14 s, lambda 3 + wind sea Hs 3 m, Tp 7 s, lambda 1.5) have m0 = (Hs1^2 +
// Hs2^2)/16 by the closed form and by an independent quadrature of the density (1e-9), Hs =
// sqrt(13) m, two peaks with the highest at the (narrow) swell, and energies over frequency bands
// that add up.
TEST(OchiHubble, ReducesToBretschneiderAndKeepsItsEnergy) {
  const auto b = sp::bretschneider(2.5, 9.0);
  const auto o1 = sp::ochi_hubble({{2.5, 9.0, 1.0}});
  for (double w = 0.2; w < 3.0; w += 0.0137)
    EXPECT_NEAR(sp::spectral_density(o1, w), sp::spectral_density(b, w), 1e-13 * sp::spectral_density(b, 2 * pi / 9.0));
  EXPECT_NEAR(o1.tp, 9.0, 1e-6);
  for (double lambda : {0.6, 2.0, 6.5}) {
    const auto o = sp::ochi_hubble({{1.0, 8.0, lambda}});
    EXPECT_NEAR(o.tp, 8.0, 1e-6) << lambda;
    EXPECT_NEAR(sp::spectral_m0(o), 1.0 / 16.0, 1e-14) << lambda;
  }
  const auto two = sp::ochi_hubble({{2.0, 14.0, 3.0}, {3.0, 7.0, 1.5}});
  EXPECT_NEAR(two.hs, std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(sp::spectral_m0(two), 13.0 / 16.0, 1e-12);
  double quad = 0.0;  // midpoint rule on a fine grid, independent of the closed-form cumulative
  const double dw = 1e-4;
  for (double w = 0.5 * dw; w < 8.0; w += dw) quad += sp::spectral_density(two, w) * dw;
  EXPECT_NEAR(quad, sp::spectral_energy(two, 0.0, 8.0), 1e-9);
  EXPECT_LT(13.0 / 16.0 - quad, 3e-6);  // the tail beyond 8 rad/s (~ omega^-6)
  // Peak densities (Hs^2/4) ((4 lambda + 1)/4)^lambda e^-(4 lambda + 1)/4 / (Gamma(lambda) w_m):
  // 1.48 m^2 s for the narrow swell against 1.14 for the wind sea, so the swell's is the highest.
  EXPECT_NEAR(two.tp, 14.0, 0.1);
  double trough = 1e9;
  for (double w = 0.5; w < 0.85; w += 0.005) trough = std::min(trough, sp::spectral_density(two, w));
  EXPECT_GT(sp::spectral_density(two, 2 * pi / 7.0), 1.2 * trough);  // the wind sea's own peak
  const double e1 = sp::spectral_energy(two, 0.0, 0.6), e2 = sp::spectral_energy(two, 0.6, 1.2),
               e3 = sp::spectral_energy(two, 1.2, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(e1 + e2 + e3, 13.0 / 16.0, 1e-13);
  EXPECT_THROW(sp::ochi_hubble({}), std::exception);
  EXPECT_THROW(sp::ochi_hubble({{1.0, 8.0, 0.0}}), std::exception);
}

// ---------------------------------------------------------------------------------------------
// Encounter frequency with a finite-depth dispersion relation (ResponseOptions::wavenumber)

namespace {
/// k with omega^2 = g k tanh(k h), by bisection (independent of the library's Newton solvers).
double test_wavenumber(double omega, double g, double h) {
  double a = 0.0, b = std::max(omega * omega / g, omega / std::sqrt(g * h)) * 2.0 + 1.0;
  for (int it = 0; it < 64; ++it) {
    const double m = 0.5 * (a + b);
    (g * m * std::tanh(m * h) < omega * omega ? a : b) = m;
  }
  return 0.5 * (a + b);
}
}  // namespace

// Unit RAO, Bretschneider Hs 2 m Tp 8 s, U = 6 m/s, depth 8 m: m2 = int S(w) |w - k(w) U cos b|^2 dw
// over the RAO range [0.2, 3] rad/s against a brute-force midpoint sum (5e4 cells) with the test's
// own dispersion solve, head and following seas (where omega_e changes sign at the phase speed
// U cos b: the library puts a panel edge there), to 1e-6; a deep-water relation passed as a
// function gives the default's numbers to 1e-12; and depth matters here (m2 differs from the deep
// water one by more than 5 % in following seas).
TEST(EncounterFiniteDepth, MomentsUseTheGivenDispersionRelation) {
  const double g = 9.81, h = 8.0, U = 6.0;
  const auto spec = sp::bretschneider(2.0, 8.0);
  Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(57, 0.2, 3.0), one = Eigen::VectorXd::Ones(57);
  for (double beta : {pi, 0.0}) {
    sp::ResponseOptions deep, deep_fn, fin;
    deep.speed = deep_fn.speed = fin.speed = U;
    deep.heading = deep_fn.heading = fin.heading = beta;
    deep_fn.wavenumber = [g](double om) { return om * om / g; };
    fin.wavenumber = [g, h](double om) { return test_wavenumber(om, g, h); };
    const auto a = sp::response_statistics(w, one, spec, deep), b = sp::response_statistics(w, one, spec, deep_fn),
               c = sp::response_statistics(w, one, spec, fin);
    EXPECT_NEAR(b.m2, a.m2, 1e-12 * a.m2) << beta;
    EXPECT_NEAR(b.m4, a.m4, 1e-12 * a.m4) << beta;
    double m0 = 0, m2 = 0;
    const int n = 50000;
    const double dw = (3.0 - 0.2) / n;
    for (int i = 0; i < n; ++i) {
      const double om = 0.2 + (i + 0.5) * dw;
      const double we = om - test_wavenumber(om, g, h) * U * std::cos(beta);
      const double s = sp::spectral_density(spec, om) * dw;
      m0 += s;
      m2 += s * we * we;
    }
    EXPECT_NEAR(c.m0, m0, 1e-6 * m0) << beta;
    EXPECT_NEAR(c.m2, m2, 1e-6 * m2) << beta;
    if (beta == 0.0) {
      EXPECT_GT(std::abs(c.m2 / a.m2 - 1.0), 0.05);
    }
  }
}

namespace {

/// sigma of the velocity of I x'' + B x' + k x = F for a one-sided force spectrum S_F on [a, b]:
/// sigma_v^2 = int S_F w^2 / |k - I w^2 - i w B|^2 dw (trapezoid, test-side).
double linear_velocity_sigma(double inertia, double stiffness, double damping, const std::function<double(double)>& sf,
                             double a, double b) {
  const auto f = [&](double w) {
    const double re = stiffness - inertia * w * w, im = w * damping;
    return sf(w) * w * w / (re * re + im * im);
  };
  return std::sqrt(trapezoid(f, a, b, 200000));
}

}  // namespace

// Stochastic linearisation of quadratic damping against a time-domain simulation of the nonlinear
// oscillator I x'' + b1 x' + b2 |x'| x' + k x = F(t) (RK4, dt 0.1 s, 40,000 s; F a sum of 300
// random-phase cosines of a PM-shaped force spectrum at jittered frequencies, fixed seed).
// Reference: the simulated sigma of x' (independent of the library). Stochastic linearisation is
// known to be accurate to a few per cent for this lightly nonlinear, narrow-band case (Roberts and
// Spanos 1990, ch. 5); measured here: 2.8 % below the simulation; tolerance 5 % (fixed seed; the
// sampling error of the simulated sigma is about 1.5 %).
// Without the quadratic term sigma is 2.8 times larger and with the regular-wave coefficient
// 8/(3 pi) in place of sqrt(8/pi) 20 % larger, so the test tells the forms apart. The fixed point
// itself is checked to 1e-4.
TEST(Linearisation, QuadraticDampingMatchesTimeDomainSimulation) {
  const double I = 1.0, k = 1.0, b1 = 0.02, b2 = 0.3, wp = 0.9, a = 0.2, b = 3.0;
  const auto sf = [&](double w) { return 0.02 * std::pow(w, -5) * std::exp(-1.25 * std::pow(wp / w, 4)); };
  const auto sigma = [&](double B) { return linear_velocity_sigma(I, k, B, sf, a, b); };
  const sp::EquivalentDamping eq = sp::equivalent_linear_damping(b1, b2, sigma);
  ASSERT_TRUE(eq.converged);
  EXPECT_NEAR(eq.damping, b1 + std::sqrt(8 / pi) * b2 * sigma(eq.damping), 1e-4 * eq.damping);
  EXPECT_LT(eq.iterations, 20);

  // Time domain: force components with random phases at jittered frequencies.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 300;
  const double dw = (b - a) / n, dt = 0.1, duration = 40000.0;
  std::vector<std::complex<double>> phasor(n), step(n);  // a_n exp(i (w_n t + e_n)), advanced by dt/2
  for (int j = 0; j < n; ++j) {
    const double w = a + (j + u(rng)) * dw;
    phasor[j] = std::polar(std::sqrt(2 * sf(w) * dw), 2 * pi * u(rng));
    step[j] = std::polar(1.0, w * dt / 2);
  }
  auto force = [&]() {
    double f = 0;
    for (int j = 0; j < n; ++j) f += phasor[j].real();
    return f;
  };
  auto advance = [&]() {
    for (int j = 0; j < n; ++j) phasor[j] *= step[j];
  };
  const auto accel = [&](double x, double v, double f) { return (f - b1 * v - b2 * std::abs(v) * v - k * x) / I; };
  double x = 0, v = 0, sum = 0, sum2 = 0;
  long count = 0;
  const long steps = static_cast<long>(duration / dt);
  double f0 = force();
  for (long s = 0; s < steps; ++s) {
    advance();
    const double fh = force();
    advance();
    const double f1 = force();
    const double k1x = v, k1v = accel(x, v, f0);
    const double k2x = v + 0.5 * dt * k1v, k2v = accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v, fh);
    const double k3x = v + 0.5 * dt * k2v, k3v = accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v, fh);
    const double k4x = v + dt * k3v, k4v = accel(x + dt * k3x, v + dt * k3v, f1);
    x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    f0 = f1;
    if (s * dt < 500) continue;  // the start-up transient
    sum += v;
    sum2 += v * v;
    ++count;
  }
  const double mean = sum / count, simulated = std::sqrt(sum2 / count - mean * mean);
  const double regular = sp::equivalent_linear_damping(b1, b2 * 8 / (3 * pi) / std::sqrt(8 / pi), sigma).sigma_velocity;
  std::printf(
      "sigma_v: simulated %.5f, linearised %.5f (B_eq %.5f, %d iterations), linear only %.5f, "
      "regular-wave coefficient %.5f\n",
      simulated, eq.sigma_velocity, eq.damping, eq.iterations, sigma(b1), regular);
  EXPECT_NEAR(eq.sigma_velocity, simulated, 0.05 * simulated);
  EXPECT_GT(sigma(b1), 1.5 * simulated);
}
