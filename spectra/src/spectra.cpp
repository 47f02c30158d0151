// SPDX-License-Identifier: GPL-3.0-or-later
// Wave spectra, directional spreading and the sea-state table (docs/spectra.md).
#include <seabem/core/waves.hpp>
#include <seabem/error.hpp>
#include <seabem/spectra/spectra.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "quadrature.hpp"

namespace seabem::spectra {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

/// Base form a w^-5 exp(-b w^-4); 0 where the exponential underflows (also avoids inf * 0 at w -> 0).
double base_density(double a, double b, double omega) {
  if (!(omega > 0.0)) return 0.0;
  const double w4 = omega * omega * omega * omega;
  const double e = b / w4;
  if (e > 700.0) return 0.0;
  return a / (w4 * omega) * std::exp(-e);
}

/// A spectrum of the base form with the Hs and Tp of its formula: m0 = a/(4b) and the peak where
/// d/dw of the base form vanishes, w^4 = 4b/5.
WaveSpectrum base_form(SpectrumType type, double a, double b) {
  WaveSpectrum s;
  s.type = type;
  s.a = a;
  s.b = b;
  s.hs = 4.0 * std::sqrt(a / (4.0 * b));
  s.tp = 2.0 * pi / std::pow(0.8 * b, 0.25);
  return s;
}

/// Cumulative of the base form: int_0^w a x^-5 exp(-b x^-4) dx = a/(4b) exp(-b w^-4).
double base_cumulative(double a, double b, double omega) {
  if (!(omega > 0.0)) return 0.0;
  if (std::isinf(omega)) return a / (4.0 * b);
  const double w4 = omega * omega * omega * omega;
  return a / (4.0 * b) * std::exp(-b / w4);
}

/// JONSWAP peak-enhancement exponent r(w) = exp(-(w - wp)^2 / (2 sigma^2 wp^2)).
double jonswap_r(const WaveSpectrum& s, double omega, double wp) {
  const double sigma = omega <= wp ? s.sigma_a : s.sigma_b;
  const double d = (omega - wp) / (sigma * wp);
  return std::exp(-0.5 * d * d);
}

/// int_lo^hi S_B (gamma^r - 1) d omega: the excess energy of the peak enhancement. The integrand is
/// negligible (< ln(gamma) e^-72 S_B) beyond 12 sigma from the peak; the kink of sigma at wp is a
/// panel boundary.
double jonswap_excess(const WaveSpectrum& s, double lo, double hi) {
  const double wp = peak_frequency(s);
  const double lng = std::log(s.gamma);
  if (lng == 0.0) return 0.0;
  auto f = [&](double w) { return base_density(s.a, s.b, w) * std::expm1(lng * jonswap_r(s, w, wp)); };
  const double left_lo = std::max({lo, wp * (1.0 - 12.0 * s.sigma_a), 1e-3 * wp});
  const double left_hi = std::min(hi, wp);
  const double right_lo = std::max(lo, wp);
  const double right_hi = std::min(hi, wp * (1.0 + 12.0 * s.sigma_b));
  return detail::integrate_gauss(f, left_lo, left_hi, 200) + detail::integrate_gauss(f, right_lo, right_hi, 200);
}

/// (4 lambda + 1)/4 w_m^4 of an Ochi-Hubble component, rad^4/s^4.
double ochi_b(const OchiHubbleComponent& c) {
  const double wm = omega_from_period(c.tp);
  return (4.0 * c.lambda + 1.0) / 4.0 * wm * wm * wm * wm;
}

double ochi_density(const OchiHubbleComponent& c, double omega) {
  if (!(omega > 0.0)) return 0.0;
  const double b = ochi_b(c), w4 = omega * omega * omega * omega;
  const double e = b / w4;
  if (e > 700.0) return 0.0;
  // (1/4) b^lambda / Gamma(lambda) Hs^2 w^-(4 lambda + 1) e^-e = (Hs^2/4) e^lambda exp(-e) / (Gamma(lambda) w)
  return 0.25 * c.hs * c.hs * std::exp(c.lambda * std::log(e) - e - std::lgamma(c.lambda)) / omega;
}

/// m0_j Q(lambda, b / omega^4): the component's energy between 0 and omega.
double ochi_cumulative(const OchiHubbleComponent& c, double omega) {
  if (!(omega > 0.0)) return 0.0;
  const double m0 = c.hs * c.hs / 16.0;
  if (std::isinf(omega)) return m0;
  return m0 * regularized_gamma_q(c.lambda, ochi_b(c) / (omega * omega * omega * omega));
}

void require_positive(double x, const char* what) {
  SEABEM_REQUIRE(std::isfinite(x) && x > 0.0, std::string(what) + " must be finite and > 0, got " + number(x));
}

}  // namespace

double bretschneider_t1_over_tp() { return std::pow(0.8, 0.25) / std::tgamma(0.75); }
double bretschneider_tz_over_tp() { return std::pow(4.0 / (5.0 * pi), 0.25); }

WaveSpectrum ittc_1978(double hs, double t1) {
  require_positive(hs, "ITTC 1978 spectrum: Hs");
  require_positive(t1, "ITTC 1978 spectrum: T1");
  const double t4 = t1 * t1 * t1 * t1;
  // ITTC (1978), 15th ITTC Seakeeping Committee: S = 173 Hs^2 T1^-4 w^-5 exp(-691 T1^-4 w^-4).
  WaveSpectrum s = base_form(SpectrumType::ittc_1978, 173.0 * hs * hs / t4, 691.0 / t4);
  s.description = "ITTC 1978 Hs=" + number(hs) + " m T1=" + number(t1) + " s";
  return s;
}

WaveSpectrum bretschneider(double hs, double tp) {
  require_positive(hs, "Bretschneider spectrum: Hs");
  require_positive(tp, "Bretschneider spectrum: Tp");
  const double wp = omega_from_period(tp);
  const double wp4 = wp * wp * wp * wp;
  WaveSpectrum s = base_form(SpectrumType::bretschneider, 5.0 / 16.0 * hs * hs * wp4, 1.25 * wp4);
  s.hs = hs;  // the given values, not their round trip through a and b
  s.tp = tp;
  s.description = "Bretschneider Hs=" + number(hs) + " m Tp=" + number(tp) + " s";
  return s;
}

WaveSpectrum pierson_moskowitz_from_wind(double wind_speed_19_5, double g) {
  require_positive(wind_speed_19_5, "Pierson-Moskowitz spectrum: wind speed");
  require_positive(g, "Pierson-Moskowitz spectrum: g");
  // Pierson & Moskowitz (1964): S = alpha g^2 w^-5 exp(-beta (g / (U w))^4), alpha 0.0081, beta 0.74.
  const double r = g / wind_speed_19_5;
  WaveSpectrum s = base_form(SpectrumType::pierson_moskowitz, 0.0081 * g * g, 0.74 * r * r * r * r);
  s.description = "Pierson-Moskowitz U19.5=" + number(wind_speed_19_5) + " m/s (Hs=" + number(s.hs) + " m)";
  return s;
}

WaveSpectrum pierson_moskowitz(double hs, double g) {
  require_positive(hs, "Pierson-Moskowitz spectrum: Hs");
  require_positive(g, "Pierson-Moskowitz spectrum: g");
  // m0 = a/(4b) = Hs^2/16  =>  b = 4 alpha g^2 / Hs^2 = 0.0324 g^2 / Hs^2.
  WaveSpectrum s = base_form(SpectrumType::pierson_moskowitz, 0.0081 * g * g, 4.0 * 0.0081 * g * g / (hs * hs));
  s.hs = hs;  // the given value, not its round trip through a and b
  s.description = "Pierson-Moskowitz Hs=" + number(hs) + " m";
  return s;
}

WaveSpectrum jonswap(double hs, double tp, double gamma, double sigma_a, double sigma_b,
                     JonswapNormalisation normalisation) {
  SEABEM_REQUIRE(std::isfinite(gamma) && gamma >= 1.0, "JONSWAP spectrum: gamma must be >= 1, got " + number(gamma));
  require_positive(sigma_a, "JONSWAP spectrum: sigma_a");
  require_positive(sigma_b, "JONSWAP spectrum: sigma_b");
  WaveSpectrum s = bretschneider(hs, tp);
  s.type = SpectrumType::jonswap;
  s.gamma = gamma;
  s.sigma_a = sigma_a;
  s.sigma_b = sigma_b;
  if (normalisation == JonswapNormalisation::numerical) {
    // m0 = C (Hs^2/16 + excess) = Hs^2/16. For gamma = 1 the excess is exactly 0 and C exactly 1.
    const double m0 = hs * hs / 16.0;
    s.normalisation = m0 / (m0 + jonswap_excess(s, 0.0, inf));
  } else {
    s.normalisation = 1.0 - 0.287 * std::log(gamma);  // Goda; DNV-RP-C205 (2010) eq. 3.5.5.2
  }
  s.hs = 4.0 * std::sqrt(s.normalisation * (hs * hs / 16.0 + jonswap_excess(s, 0.0, inf)));
  s.description = "JONSWAP Hs=" + number(hs) + " m Tp=" + number(tp) + " s gamma=" + number(gamma) + " (" +
                  (normalisation == JonswapNormalisation::numerical ? "numerical" : "Goda/DNV") + " normalisation)";
  return s;
}

WaveSpectrum tabulated_spectrum(std::vector<double> omega, std::vector<double> density) {
  SEABEM_REQUIRE(omega.size() >= 2 && omega.size() == density.size(),
                 "tabulated spectrum: need >= 2 (omega, S) pairs of equal length, got " + std::to_string(omega.size()) +
                     " and " + std::to_string(density.size()));
  std::size_t imax = 0;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    SEABEM_REQUIRE(std::isfinite(omega[i]) && omega[i] >= 0.0, "tabulated spectrum: omega must be >= 0");
    SEABEM_REQUIRE(i == 0 || omega[i] > omega[i - 1],
                   "tabulated spectrum: omega must increase strictly (row " + std::to_string(i) + ")");
    SEABEM_REQUIRE(std::isfinite(density[i]) && density[i] >= 0.0,
                   "tabulated spectrum: S must be finite and >= 0 (row " + std::to_string(i) + ")");
    if (density[i] > density[imax]) imax = i;
  }
  WaveSpectrum s;
  s.type = SpectrumType::tabulated;
  s.table_omega = std::move(omega);
  s.table_density = std::move(density);
  s.hs = 4.0 * std::sqrt(spectral_energy(s, 0.0, inf));
  s.tp = s.table_omega[imax] > 0.0 ? 2.0 * pi / s.table_omega[imax] : inf;
  s.description = "tabulated (" + std::to_string(s.table_omega.size()) + " points, Hs=" + number(s.hs) + " m)";
  return s;
}

double regularized_gamma_q(double a, double x) {
  SEABEM_REQUIRE(a > 0.0 && std::isfinite(a), "regularized_gamma_q: a must be finite and > 0");
  SEABEM_REQUIRE(x >= 0.0, "regularized_gamma_q: x must be >= 0");
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    // P(a, x) = x^a e^-x / Gamma(a + 1) sum_n x^n / ((a + 1) ... (a + n)) (A&S 6.5.29).
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < 1e-17 * std::abs(sum)) break;
    }
    return 1.0 - sum * std::exp(log_prefactor);
  }
  // Q(a, x) = x^a e^-x / Gamma(a) / (x + 1 - a - 1 (1 - a) / (x + 3 - a - ...)) (A&S 6.5.31),
  // modified Lentz evaluation.
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return std::exp(log_prefactor) * h;
}

WaveSpectrum ochi_hubble(std::vector<OchiHubbleComponent> components) {
  SEABEM_REQUIRE(!components.empty(), "Ochi-Hubble spectrum: no component");
  WaveSpectrum s;
  s.type = SpectrumType::ochi_hubble;
  double m0 = 0.0;
  std::string d = "Ochi-Hubble";
  for (const auto& c : components) {
    require_positive(c.hs, "Ochi-Hubble component Hs (m)");
    require_positive(c.tp, "Ochi-Hubble component Tp (s)");
    require_positive(c.lambda, "Ochi-Hubble component shape lambda");
    m0 += c.hs * c.hs / 16.0;
    d += " (Hs=" + number(c.hs) + " m Tp=" + number(c.tp) + " s lambda=" + number(c.lambda) + ")";
  }
  s.components = std::move(components);
  s.hs = 4.0 * std::sqrt(m0);
  // Highest peak of the sum: each component peaks at its own w_m; search between the extreme
  // modal frequencies (grid, then golden-section refinement).
  double wlo = inf, whi = 0.0;
  for (const auto& c : s.components) {
    wlo = std::min(wlo, omega_from_period(c.tp));
    whi = std::max(whi, omega_from_period(c.tp));
  }
  wlo *= 0.8;
  whi *= 1.25;
  double best = wlo, fbest = -1.0;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double w = wlo + (whi - wlo) * i / n;
    const double f = spectral_density(s, w);
    if (f > fbest) fbest = f, best = w;
  }
  double a = std::max(wlo, best - (whi - wlo) / n), b = std::min(whi, best + (whi - wlo) / n);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 80; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (spectral_density(s, x1) > spectral_density(s, x2))
      b = x2;
    else
      a = x1;
  }
  s.tp = 2.0 * pi / (0.5 * (a + b));
  s.description = d + ", Hs=" + number(s.hs) + " m, highest peak Tp=" + number(s.tp) + " s";
  return s;
}

double spectral_density(const WaveSpectrum& s, double omega) {
  if (!(omega >= 0.0)) return 0.0;
  switch (s.type) {
    case SpectrumType::ochi_hubble: {
      double sum = 0.0;
      for (const auto& c : s.components) sum += ochi_density(c, omega);
      return sum;
    }
    case SpectrumType::tabulated: {  // the table may start at omega = 0
      const auto& x = s.table_omega;
      const auto& y = s.table_density;
      if (omega < x.front() || omega > x.back()) return 0.0;
      const auto it = std::upper_bound(x.begin(), x.end(), omega);
      if (it == x.end()) return y.back();
      const std::size_t i = static_cast<std::size_t>(it - x.begin()) - 1;
      const double t = (omega - x[i]) / (x[i + 1] - x[i]);
      return y[i] + t * (y[i + 1] - y[i]);
    }
    case SpectrumType::jonswap:
      return s.normalisation * base_density(s.a, s.b, omega) *
             std::pow(s.gamma, jonswap_r(s, omega, peak_frequency(s)));
    default:
      return base_density(s.a, s.b, omega);
  }
}

Eigen::VectorXd spectral_density(const WaveSpectrum& s, const Eigen::VectorXd& omega) {
  Eigen::VectorXd out(omega.size());
  for (Eigen::Index i = 0; i < omega.size(); ++i) out[i] = spectral_density(s, omega[i]);
  return out;
}

double spectral_energy(const WaveSpectrum& s, double omega_min, double omega_max) {
  const double lo = std::max(omega_min, 0.0);
  const double hi = omega_max;
  if (!(hi > lo)) return 0.0;
  switch (s.type) {
    case SpectrumType::tabulated: {
      // Exact integral of the piecewise-linear interpolant restricted to [lo, hi].
      const auto& x = s.table_omega;
      double sum = 0.0;
      for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        const double a = std::max(lo, x[i]);
        const double b = std::min(hi, x[i + 1]);
        if (b > a) sum += 0.5 * (b - a) * (spectral_density(s, a) + spectral_density(s, b));
      }
      return sum;
    }
    case SpectrumType::jonswap:
      return s.normalisation *
             (base_cumulative(s.a, s.b, hi) - base_cumulative(s.a, s.b, lo) + jonswap_excess(s, lo, hi));
    case SpectrumType::ochi_hubble: {
      double sum = 0.0;
      for (const auto& c : s.components) sum += ochi_cumulative(c, hi) - ochi_cumulative(c, lo);
      return sum;
    }
    default:
      return base_cumulative(s.a, s.b, hi) - base_cumulative(s.a, s.b, lo);
  }
}

double spectral_m0(const WaveSpectrum& s) { return spectral_energy(s, 0.0, inf); }

double peak_frequency(const WaveSpectrum& s) { return omega_from_period(s.tp); }

// ---------------------------------------------------------------------------------------------

double spreading_normalisation(const Spreading& sp) {
  SEABEM_REQUIRE(std::isfinite(sp.s) && sp.s > 0.0, "spreading: s must be > 0, got " + number(sp.s));
  // int_{-pi/2}^{pi/2} cos^(2s) u du = sqrt(pi) Gamma(s + 1/2) / Gamma(s + 1) (Gradshteyn & Ryzhik 3.621).
  const double c = std::exp(std::lgamma(sp.s + 1.0) - std::lgamma(sp.s + 0.5)) / std::sqrt(pi);
  return sp.form == SpreadingForm::cos_power ? c : 0.5 * c;
}

double spreading_density(const Spreading& sp, double theta) {
  const double c = spreading_normalisation(sp);
  // Angle from the mean direction wrapped into (-pi, pi].
  double d = std::remainder(theta - sp.mean_direction, 2.0 * pi);
  if (sp.form == SpreadingForm::cos_power) {
    if (std::abs(d) >= 0.5 * pi) return 0.0;
    return c * std::pow(std::cos(d), 2.0 * sp.s);
  }
  return c * std::pow(std::cos(0.5 * d), 2.0 * sp.s);
}

std::vector<DirectionBin> discretise_spreading(const Spreading& sp, int n_bins) {
  SEABEM_REQUIRE(n_bins >= 1, "spreading: need at least one direction bin");
  const double span = sp.form == SpreadingForm::cos_power ? pi : 2.0 * pi;
  const double width = span / n_bins;
  std::vector<DirectionBin> bins(static_cast<std::size_t>(n_bins));
  for (int k = 0; k < n_bins; ++k) {
    DirectionBin& b = bins[static_cast<std::size_t>(k)];
    b.lower = sp.mean_direction - 0.5 * span + k * width;
    b.upper = b.lower + width;
    b.direction = 0.5 * (b.lower + b.upper);
    // D is smooth inside the support; 2000/n panels per bin integrate cos^(2s) to ~1e-13.
    const int panels = std::max(8, 2000 / n_bins);
    b.weight = detail::integrate_gauss([&](double t) { return spreading_density(sp, t); }, b.lower, b.upper, panels);
  }
  return bins;
}

// ---------------------------------------------------------------------------------------------

std::span<const SeaState> sea_state_table() {
  // WMO sea-state code 3700 (Hs ranges) and, for states 2..9, the open-ocean North Atlantic annual
  // statistics of Bales (1983), "Designing ships to the natural environment", Naval Engineers
  // Journal 95(2), adopted by NATO STANAG 4194 (Lee & Bales 1984): most probable Hs (the table's
  // mean of the range) and modal period Tp (most probable, 5 % and 95 % percentiles). States 0 and
  // 1 share one row there (0-0.1 m, no period); seabem gives state 0 Hs = 0.
  static const std::array<SeaState, 10> table{{
      {0, 0.0, 0.0, 0.0, nan, nan, nan, "calm (glassy)"},
      {1, 0.0, 0.1, 0.05, nan, nan, nan, "calm (rippled)"},
      {2, 0.1, 0.5, 0.3, 3.3, 12.8, 7.5, "smooth (wavelets)"},
      {3, 0.5, 1.25, 0.88, 5.0, 14.8, 7.5, "slight"},
      {4, 1.25, 2.5, 1.88, 6.1, 15.2, 8.8, "moderate"},
      {5, 2.5, 4.0, 3.25, 8.3, 15.5, 9.7, "rough"},
      {6, 4.0, 6.0, 5.0, 9.8, 16.2, 12.4, "very rough"},
      {7, 6.0, 9.0, 7.5, 11.8, 18.5, 15.0, "high"},
      {8, 9.0, 14.0, 11.5, 14.2, 18.6, 16.4, "very high"},
      {9, 14.0, inf, 14.0, 18.0, 23.7, 20.0, "phenomenal (Hs > 14 m; Hs given is the lower bound)"},
  }};
  return table;
}

const SeaState& sea_state(int number) {
  SEABEM_REQUIRE(number >= 0 && number <= 9, "sea state must be 0..9, got " + std::to_string(number));
  return sea_state_table()[static_cast<std::size_t>(number)];
}

WaveSpectrum sea_state_spectrum(int number, double gamma) {
  const SeaState& st = sea_state(number);
  SEABEM_REQUIRE(std::isfinite(st.tp), "sea state " + std::to_string(number) +
                                           " has no modal period in the table; give Hs and Tp explicitly");
  WaveSpectrum s = jonswap(st.hs, st.tp, gamma);
  s.description = "sea state " + std::to_string(number) + " (" + st.description + "): " + s.description;
  return s;
}

}  // namespace seabem::spectra
