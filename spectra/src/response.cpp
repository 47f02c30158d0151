// SPDX-License-Identifier: GPL-3.0-or-later
// Short-term response statistics from an RAO table (docs/spectra.md, "Response statistics").
// Moments are integrated in the WAVE-frequency domain,
//   m_n = int |H(omega)|^2 S(omega) |omega_e(omega)|^n d omega,
// which equals int S_R(omega_e) omega_e^n d omega_e with all encounter branches summed and needs no
// Jacobian (no singularity at the following-sea fold omega = g / (2 U cos beta)).
#include <seabem/error.hpp>
#include <seabem/spectra/response.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "encounter_detail.hpp"
#include "quadrature.hpp"

namespace seabem::spectra {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string number(double x, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << x;
  return s.str();
}

/// Interpolant of |H|^2 between RAO nodes: linear, or Fritsch-Carlson monotone cubic Hermite.
class SquaredRao {
 public:
  SquaredRao(const Eigen::VectorXd& x, Eigen::VectorXd y, RaoInterpolation kind)
      : x_(x),
        y_(std::move(y)),
        slope_(Eigen::VectorXd::Zero(x.size())),
        cubic_(kind == RaoInterpolation::monotone_cubic) {
    const Eigen::Index n = x_.size();
    if (!cubic_ || n < 3) {
      cubic_ = false;
      return;
    }
    Eigen::VectorXd h(n - 1), delta(n - 1);
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
      h[i] = x_[i + 1] - x_[i];
      delta[i] = (y_[i + 1] - y_[i]) / h[i];
    }
    // Interior slopes: weighted harmonic mean of the adjacent secants where they agree in sign,
    // zero otherwise (Fritsch & Carlson 1980; weights of Fritsch & Butland 1984).
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
      if (delta[i - 1] * delta[i] <= 0.0) continue;
      const double w1 = 2.0 * h[i] + h[i - 1], w2 = h[i] + 2.0 * h[i - 1];
      slope_[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i]);
    }
    // End slopes: one-sided three-point estimate, limited to keep monotonicity.
    auto end_slope = [](double h0, double h1, double d0, double d1) {
      double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
      if (s * d0 <= 0.0) return 0.0;
      if (d0 * d1 <= 0.0 && std::abs(s) > std::abs(3.0 * d0)) return 3.0 * d0;
      return s;
    };
    slope_[0] = end_slope(h[0], h[1], delta[0], delta[1]);
    slope_[n - 1] = end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  }

  double operator()(double w) const {
    const Eigen::Index n = x_.size();
    if (w <= x_[0]) return y_[0];
    if (w >= x_[n - 1]) return y_[n - 1];
    const double* begin = x_.data();
    const Eigen::Index i = static_cast<Eigen::Index>(std::upper_bound(begin, begin + n, w) - begin) - 1;
    const double h = x_[i + 1] - x_[i];
    const double t = (w - x_[i]) / h;
    if (!cubic_) return y_[i] + t * (y_[i + 1] - y_[i]);
    const double t2 = t * t, t3 = t2 * t;
    // Cubic Hermite basis h00, h10, h01, h11.
    const double v = (2 * t3 - 3 * t2 + 1) * y_[i] + (t3 - 2 * t2 + t) * h * slope_[i] +
                     (-2 * t3 + 3 * t2) * y_[i + 1] + (t3 - t2) * h * slope_[i + 1];
    return std::max(v, 0.0);  // monotone Hermite stays within the data, so this only guards rounding
  }

 private:
  Eigen::VectorXd x_, y_, slope_;
  bool cubic_;
};

void check_rao_grid(const Eigen::VectorXd& omega, Eigen::Index n_values) {
  SEABEM_REQUIRE(omega.size() >= 2, "response statistics: need an RAO on >= 2 frequencies");
  SEABEM_REQUIRE(n_values == omega.size(), "response statistics: RAO and frequency arrays differ in length (" +
                                               std::to_string(n_values) + " vs " + std::to_string(omega.size()) + ")");
  for (Eigen::Index i = 0; i < omega.size(); ++i) {
    SEABEM_REQUIRE(std::isfinite(omega[i]) && omega[i] > 0.0, "response statistics: RAO frequencies must be > 0");
    SEABEM_REQUIRE(i == 0 || omega[i] > omega[i - 1], "response statistics: RAO frequencies must increase strictly");
  }
}

/// Signed encounter frequency with the options' dispersion relation (deep water: k = omega^2/g).
struct Encounter {
  double tau = 0.0;                                  // U cos(beta) / g
  double speed = 0.0, heading = 0.0, g = 9.81;       // U, beta
  const std::function<double(double)>* k = nullptr;  // finite depth, or null
  double operator()(double w) const {
    return k ? detail::encounter_frequency(w, (*k)(w), speed, heading) : encounter_frequency(w, speed, heading, g);
  }
  /// The omega > 0 where omega_e changes sign (following seas), if any in (lo, hi): deep 1/tau; with
  /// a dispersion relation, where the phase speed omega/k equals U cos(beta) (bisection; the phase
  /// speed decreases with omega).
  bool zero(double lo, double hi, double& w0) const {
    if (!(tau > 0.0)) return false;
    if (!k) {
      w0 = 1.0 / tau;
      return w0 > lo && w0 < hi;
    }
    if (!((*this)(lo) > 0.0 && (*this)(hi) < 0.0)) return false;
    double a = lo, b = hi;
    for (int it = 0; it < 200 && b - a > 1e-14 * b; ++it) {
      const double m = 0.5 * (a + b);
      ((*this)(m) > 0.0 ? a : b) = m;
    }
    w0 = 0.5 * (a + b);
    return true;
  }
};

Encounter make_encounter(const ResponseOptions& o, double heading) {
  Encounter e;
  e.tau = encounter_tau(o.speed, heading, o.g);
  e.speed = o.speed;
  e.heading = heading;
  e.g = o.g;
  if (o.wavenumber) e.k = &o.wavenumber;
  return e;
}

/// The panel boundaries over the RAO range: the RAO nodes, the zero of omega_e (|omega_e| has a kink),
/// the spectral peak (JONSWAP switches sigma), each segment split into panels ~ range / fine_intervals.
std::vector<double> panel_edges(const Eigen::VectorXd& omega, const WaveSpectrum& spectrum, const Encounter& enc,
                                int fine_intervals) {
  std::vector<double> breaks(omega.data(), omega.data() + omega.size());
  const double lo = omega[0], hi = omega[omega.size() - 1];
  std::vector<double> extra{peak_frequency(spectrum)};
  double w0 = 0.0;
  if (enc.zero(lo, hi, w0)) extra.push_back(w0);
  for (double t : extra)
    if (t > lo && t < hi) breaks.push_back(t);
  std::sort(breaks.begin(), breaks.end());
  const double h = (hi - lo) / std::max(fine_intervals, 1);
  std::vector<double> edges{breaks.front()};
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    if (!(b > a)) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / h - 1e-9)));
    for (int k = 1; k <= n; ++k) edges.push_back(k == n ? b : a + (b - a) * k / n);
  }
  return edges;
}

double kind_factor(ResponseKind kind, double we) {
  switch (kind) {
    case ResponseKind::velocity:
      return we * we;
    case ResponseKind::acceleration:
      return we * we * we * we;
    default:
      return 1.0;
  }
}

struct Moments {
  double m0 = 0.0, m2 = 0.0, m4 = 0.0;
};

/// m0, m2, m4 of |H|^2 (given on the RAO nodes) for one heading.
Moments moments(const Eigen::VectorXd& omega, const Eigen::VectorXd& rao_squared, const WaveSpectrum& spectrum,
                const ResponseOptions& o, double heading) {
  const SquaredRao h2(omega, rao_squared, o.interpolation);
  const Encounter enc = make_encounter(o, heading);
  const std::vector<double> edges = panel_edges(omega, spectrum, enc, o.fine_intervals);
  Moments m;
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    detail::for_each_gauss5_point(edges[p], edges[p + 1], [&](double w, double weight) {
      const double we = std::abs(enc(w));
      const double we2 = we * we;
      const double f = weight * h2(w) * kind_factor(o.kind, we) * spectral_density(spectrum, w);
      m.m0 += f;
      m.m2 += f * we2;
      m.m4 += f * we2 * we2;
    });
  }
  return m;
}

void check_options(const ResponseOptions& o) {
  SEABEM_REQUIRE(std::isfinite(o.speed), "response statistics: speed must be finite");
  SEABEM_REQUIRE(o.g > 0.0, "response statistics: g must be > 0");
  SEABEM_REQUIRE(o.fine_intervals >= 1, "response statistics: fine_intervals must be >= 1");
  SEABEM_REQUIRE(o.duration > 0.0, "response statistics: duration must be > 0");
}

/// The other interpolation, for the resolution check.
ResponseOptions with_other_interpolation(ResponseOptions o) {
  o.interpolation =
      o.interpolation == RaoInterpolation::linear ? RaoInterpolation::monotone_cubic : RaoInterpolation::linear;
  return o;
}

/// Warns when the two interpolations of |H|^2 give m0 differing by more than the threshold.
void check_resolution(ResponseStatistics& r, double m0_other, const ResponseOptions& o) {
  if (!(o.interpolation_warning > 0.0) || !(r.m0 > 0.0)) return;
  const double diff = std::abs(m0_other / r.m0 - 1.0);
  if (diff > o.interpolation_warning)
    r.warnings.push_back(
        "RAO frequencies too coarse for this response: m0 with linear and with monotone-cubic "
        "interpolation of |H|^2 differ by " +
        number(100.0 * diff, 3) + " %; refine the frequencies near the response peak");
}

/// Fills the wave-energy bookkeeping and its warning.
void account_wave_energy(ResponseStatistics& r, const Eigen::VectorXd& omega, const WaveSpectrum& spectrum,
                         const ResponseOptions& o) {
  const double lo = omega[0], hi = omega[omega.size() - 1];
  r.wave_m0 = spectral_m0(spectrum);
  r.wave_m0_covered = spectral_energy(spectrum, lo, hi);
  r.wave_m0_missed_fraction = r.wave_m0 > 0.0 ? std::max(0.0, 1.0 - r.wave_m0_covered / r.wave_m0) : 0.0;
  if (r.wave_m0_missed_fraction > o.missed_energy_warning) {
    r.warnings.push_back(number(100.0 * r.wave_m0_missed_fraction, 3) + " % of the wave spectrum's m0 (" +
                         spectrum.description + ") lies outside the RAO frequency range [" + number(lo) + ", " +
                         number(hi) + "] rad/s and is not counted (treated as zero response)");
  }
}

}  // namespace

ResponseStatistics statistics_from_moments(double m0, double m2, double m4, double duration) {
  ResponseStatistics r;
  r.m0 = m0;
  r.m2 = m2;
  r.m4 = m4;
  r.rms = std::sqrt(m0);
  r.significant_amplitude = 2.0 * r.rms;
  r.significant_double_amplitude = 4.0 * r.rms;
  r.zero_upcrossing_period = m2 > 0.0 ? 2.0 * pi * std::sqrt(m0 / m2) : nan;
  r.mean_crest_period = m4 > 0.0 ? 2.0 * pi * std::sqrt(m2 / m4) : nan;
  r.bandwidth = (m0 > 0.0 && m4 > 0.0) ? std::sqrt(std::max(0.0, 1.0 - m2 * m2 / (m0 * m4))) : nan;
  r.duration = duration;
  r.number_of_cycles = std::isfinite(r.zero_upcrossing_period) ? duration / r.zero_upcrossing_period : nan;
  // Rayleigh amplitudes: the mode of the largest of N is sqrt(2 m0 ln N) (Ochi 1998, ch. 8; N >> 1).
  if (r.number_of_cycles > 1.0) {
    r.most_probable_maximum = std::sqrt(2.0 * m0 * std::log(r.number_of_cycles));
  } else {
    r.most_probable_maximum = nan;
    if (m0 > 0.0)
      r.warnings.push_back("most probable maximum undefined: fewer than one response cycle in the duration " +
                           number(duration) + " s");
  }
  return r;
}

ResponseSpectrum response_spectrum(const Eigen::VectorXd& rao_omega, const Eigen::VectorXd& rao_modulus,
                                   const WaveSpectrum& spectrum, const ResponseOptions& o) {
  check_rao_grid(rao_omega, rao_modulus.size());
  check_options(o);
  const SquaredRao h2(rao_omega, rao_modulus.array().square().matrix(), o.interpolation);
  const Encounter enc = make_encounter(o, o.heading);
  const std::vector<double> edges = panel_edges(rao_omega, spectrum, enc, o.fine_intervals);
  const Eigen::Index n = static_cast<Eigen::Index>(edges.size());
  ResponseSpectrum r;
  r.omega.resize(n);
  r.omega_e.resize(n);
  r.wave_density.resize(n);
  r.rao_squared.resize(n);
  r.response_density.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = edges[static_cast<std::size_t>(i)];
    r.omega[i] = w;
    r.omega_e[i] = enc(w);
    r.wave_density[i] = spectral_density(spectrum, w);
    r.rao_squared[i] = h2(w) * kind_factor(o.kind, std::abs(r.omega_e[i]));
    r.response_density[i] = r.rao_squared[i] * r.wave_density[i];
  }
  return r;
}

ResponseStatistics response_statistics(const Eigen::VectorXd& rao_omega, const Eigen::VectorXd& rao_modulus,
                                       const WaveSpectrum& spectrum, const ResponseOptions& o) {
  check_rao_grid(rao_omega, rao_modulus.size());
  check_options(o);
  const Eigen::VectorXd h2 = rao_modulus.array().square().matrix();
  const Moments m = moments(rao_omega, h2, spectrum, o, o.heading);
  ResponseStatistics r = statistics_from_moments(m.m0, m.m2, m.m4, o.duration);
  account_wave_energy(r, rao_omega, spectrum, o);
  if (o.interpolation_warning > 0.0)
    check_resolution(r, moments(rao_omega, h2, spectrum, with_other_interpolation(o), o.heading).m0, o);
  return r;
}

ResponseStatistics response_statistics_complex(const Eigen::VectorXd& rao_omega, const Eigen::VectorXcd& rao,
                                               const WaveSpectrum& spectrum, const ResponseOptions& o) {
  return response_statistics(rao_omega, Eigen::VectorXd(rao.cwiseAbs()), spectrum, o);
}

ResponseStatistics short_crested_response_statistics(const Eigen::VectorXd& rao_omega,
                                                     const Eigen::VectorXd& rao_headings,
                                                     const Eigen::MatrixXd& rao_modulus, const WaveSpectrum& spectrum,
                                                     const std::vector<DirectionBin>& bins, const ResponseOptions& o) {
  check_rao_grid(rao_omega, rao_modulus.cols());
  check_options(o);
  const Eigen::Index nh = rao_headings.size();
  SEABEM_REQUIRE(nh >= 1 && rao_modulus.rows() == nh,
                 "short-crested statistics: rao_modulus must be n_headings x n_omega");
  for (Eigen::Index j = 1; j < nh; ++j)
    SEABEM_REQUIRE(rao_headings[j] > rao_headings[j - 1], "short-crested statistics: headings must increase");
  SEABEM_REQUIRE(rao_headings[nh - 1] - rao_headings[0] < 2.0 * pi,
                 "short-crested statistics: headings must span less than 2 pi");
  SEABEM_REQUIRE(!bins.empty(), "short-crested statistics: no direction bins");
  const Eigen::MatrixXd h2 = rao_modulus.array().square().matrix();

  Moments total;
  double m0_other = 0.0;  // m0 with the other interpolation, for the resolution check
  double weight_sum = 0.0;
  int wide_gaps = 0;
  double widest_gap = 0.0;
  for (const DirectionBin& bin : bins) {
    if (bin.weight <= 0.0) continue;
    weight_sum += bin.weight;
    Eigen::VectorXd row;
    if (nh == 1) {
      row = h2.row(0).transpose();
    } else {
      // Periodic linear interpolation in heading: wrap into [h0, h0 + 2 pi).
      const double h0 = rao_headings[0];
      const double beta = h0 + std::fmod(std::fmod(bin.direction - h0, 2.0 * pi) + 2.0 * pi, 2.0 * pi);
      Eigen::Index j = 0;
      while (j + 1 < nh && rao_headings[j + 1] <= beta) ++j;
      const Eigen::Index k = (j + 1) % nh;
      const double upper = j + 1 < nh ? rao_headings[j + 1] : rao_headings[0] + 2.0 * pi;
      const double gap = upper - rao_headings[j];
      if (gap > 0.5 * pi + 1e-9) {
        ++wide_gaps;
        widest_gap = std::max(widest_gap, gap);
      }
      const double t = (beta - rao_headings[j]) / gap;
      row = ((1.0 - t) * h2.row(j) + t * h2.row(k)).transpose();
    }
    const Moments m = moments(rao_omega, row, spectrum, o, bin.direction);
    total.m0 += bin.weight * m.m0;
    total.m2 += bin.weight * m.m2;
    total.m4 += bin.weight * m.m4;
    if (o.interpolation_warning > 0.0)
      m0_other += bin.weight * moments(rao_omega, row, spectrum, with_other_interpolation(o), bin.direction).m0;
  }
  ResponseStatistics r = statistics_from_moments(total.m0, total.m2, total.m4, o.duration);
  account_wave_energy(r, rao_omega, spectrum, o);
  check_resolution(r, m0_other, o);
  if (wide_gaps > 0)
    r.warnings.push_back(std::to_string(wide_gaps) +
                         " direction bins interpolated the RAO across a heading gap of up to " +
                         number(widest_gap * 180.0 / pi) + " deg (give RAOs around the whole circle)");
  if (std::abs(weight_sum - 1.0) > 1e-6)
    r.warnings.push_back("direction-bin weights sum to " + number(weight_sum, 8) + ", not 1");
  return r;
}

}  // namespace seabem::spectra
