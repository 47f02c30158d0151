// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// seabem::spectra — one-sided wave spectra S(omega) [m^2 s/rad], directional spreading and the
/// sea-state table. Frequencies omega in rad/s, periods in s, heights in m, angles in rad.
/// Theory, formulas and sources: docs/spectra.md.
#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

namespace seabem::spectra {

/// Which formula a WaveSpectrum evaluates.
enum class SpectrumType {
  ittc_1978,          ///< ITTC 1978 two-parameter form in (Hs, T1): A = 173 Hs^2/T1^4, B = 691/T1^4.
  bretschneider,      ///< Bretschneider / ITTC two-parameter form in (Hs, Tp), exact m0 = Hs^2/16.
  pierson_moskowitz,  ///< Pierson & Moskowitz (1964), one parameter (wind speed at 19.5 m or Hs).
  jonswap,            ///< Hasselmann et al. (1973) peak enhancement over the (Hs, Tp) Bretschneider form.
  tabulated,          ///< User table (omega, S), linear interpolation, zero outside the table.
  ochi_hubble,        ///< Ochi & Hubble (1976): a sum of generalised Bretschneider components
                      ///< (Hs_j, Tp_j, shape lambda_j), e.g. swell + wind sea (two peaks).
};

/// One Ochi-Hubble component: significant height Hs_j (m), modal (peak) period Tp_j (s) and shape
/// lambda_j > 0 (1 = Bretschneider; larger = narrower peak):
///   S_j = (1/4) [(4 lambda + 1)/4 w_m^4]^lambda / Gamma(lambda) Hs^2 w^-(4 lambda + 1)
///         exp(-(4 lambda + 1)/4 (w_m/w)^4),   w_m = 2 pi / Tp,   m0_j = Hs_j^2 / 16.
struct OchiHubbleComponent {
  double hs = 0.0;
  double tp = 0.0;
  double lambda = 1.0;
};

/// How the JONSWAP spectrum is scaled to its Hs.
enum class JonswapNormalisation {
  numerical,  ///< default: scale factor computed by quadrature so that m0 = Hs^2/16 (to ~1e-12).
  goda_dnv,   ///< DNV-RP-C205 (2010) eq. 3.5.5.2 factor A_gamma = 1 - 0.287 ln(gamma): m0 off by < ~1 %.
};

/// A one-sided wave spectrum. All types share the base form S_B = a omega^-5 exp(-b omega^-4);
/// JONSWAP multiplies it by normalisation * gamma^r(omega); the tabulated type uses the table only.
/// Build it with the factory functions below, not by hand.
struct WaveSpectrum {
  SpectrumType type = SpectrumType::bretschneider;
  double hs = 0.0;                              ///< significant wave height 4 sqrt(m0) of the formula, m.
  double tp = 0.0;                              ///< peak period, s (for the tabulated type: the table's argmax).
  double a = 0.0;                               ///< base-form coefficient, m^2 rad^4 / s^4.
  double b = 0.0;                               ///< base-form coefficient, rad^4 / s^4.
  double gamma = 1.0;                           ///< JONSWAP peak enhancement factor (1 = Bretschneider).
  double sigma_a = 0.07;                        ///< JONSWAP width for omega <= omega_p.
  double sigma_b = 0.09;                        ///< JONSWAP width for omega > omega_p.
  double normalisation = 1.0;                   ///< JONSWAP scale factor (numerical or Goda/DNV, see above).
  std::vector<double> table_omega;              ///< tabulated type: strictly increasing, rad/s.
  std::vector<double> table_density;            ///< tabulated type: S >= 0, m^2 s/rad.
  std::vector<OchiHubbleComponent> components;  ///< ochi_hubble type: its components.
  std::string description;                      ///< e.g. "JONSWAP Hs=3 m Tp=10 s gamma=3.3 (numerical normalisation)".
};

/// ITTC 1978 spectrum, Hs [m], T1 = 2 pi m0/m1 the mean period [s]; uses the published rounded
/// constants 173 and 691, so its m0 = 173/(4*691) Hs^2 is 0.145 % above Hs^2/16 (docs/spectra.md).
WaveSpectrum ittc_1978(double hs, double t1);
/// Bretschneider (ITTC two-parameter) spectrum in the peak period: S = 5/16 Hs^2 wp^4 w^-5
/// exp(-5/4 (wp/w)^4), wp = 2 pi / Tp. m0 = Hs^2/16 exactly.
WaveSpectrum bretschneider(double hs, double tp);
/// Pierson-Moskowitz from the wind speed at 19.5 m above the sea, m/s: alpha = 0.0081, beta = 0.74.
WaveSpectrum pierson_moskowitz_from_wind(double wind_speed_19_5, double g = 9.81);
/// Pierson-Moskowitz from Hs [m]: S = 0.0081 g^2 w^-5 exp(-0.0324 g^2 / (Hs^2 w^4)); m0 = Hs^2/16.
WaveSpectrum pierson_moskowitz(double hs, double g = 9.81);
/// JONSWAP: Hs [m], Tp [s], gamma >= 1, widths sigma_a (w <= wp) and sigma_b (w > wp).
WaveSpectrum jonswap(double hs, double tp, double gamma = 3.3, double sigma_a = 0.07, double sigma_b = 0.09,
                     JonswapNormalisation normalisation = JonswapNormalisation::numerical);
/// Tabulated spectrum: omega (n >= 2, strictly increasing, rad/s) and S (n, >= 0, m^2 s/rad).
WaveSpectrum tabulated_spectrum(std::vector<double> omega, std::vector<double> density);

/// Ochi-Hubble spectrum, the sum of its components (one or more; two for swell + wind sea).
/// Hs = sqrt(sum Hs_j^2) exactly; Tp = the period of the highest peak of the sum.
WaveSpectrum ochi_hubble(std::vector<OchiHubbleComponent> components);
/// Regularised upper incomplete gamma function Q(a, x) = Gamma(a, x) / Gamma(a), a > 0, x >= 0
/// (series below a + 1, Lentz continued fraction above; relative accuracy ~1e-14). The energy of
/// an Ochi-Hubble component below omega is m0_j Q(lambda_j, (4 lambda_j + 1)/4 (w_m/omega)^4).
double regularized_gamma_q(double a, double x);

/// Spectral density S(omega), m^2 s/rad; zero for omega < 0 (and at 0 except for a table starting there).
double spectral_density(const WaveSpectrum& spectrum, double omega);
/// Spectral density on a grid: omega (n, rad/s) -> S (n, m^2 s/rad).
Eigen::VectorXd spectral_density(const WaveSpectrum& spectrum, const Eigen::VectorXd& omega);
/// Energy int_{omega_min}^{omega_max} S d omega, m^2 (omega_max may be +infinity). Closed form for
/// the base form (the cumulative is m0 exp(-b/omega^4)), quadrature for the JONSWAP peak
/// enhancement, exact trapezoid for the table.
double spectral_energy(const WaveSpectrum& spectrum, double omega_min, double omega_max);
/// Total m0 = int_0^inf S d omega, m^2.
double spectral_m0(const WaveSpectrum& spectrum);
/// Peak frequency 2 pi / Tp, rad/s.
double peak_frequency(const WaveSpectrum& spectrum);

/// Period ratios of the base form S = a w^-5 exp(-b w^-4) (exact, from its moments):
/// T1/Tp = (4/5)^(1/4) / Gamma(3/4) = 0.77178..., Tz/Tp = (4/(5 pi))^(1/4) = 0.71037...
double bretschneider_t1_over_tp();
double bretschneider_tz_over_tp();

// ---------------------------------------------------------------------------------------------
// Directional spreading (short-crested seas)

/// Spreading function form.
enum class SpreadingForm {
  cos_power,   ///< D = C cos^(2s)(theta - theta0) for |theta - theta0| <= pi/2 (DNV-RP-C205 3.5.8,
               ///< with n = 2s; s = 1 is the ITTC cos^2 spreading 2/pi cos^2).
  half_angle,  ///< D = C cos^(2s)((theta - theta0)/2) on the full circle (Longuet-Higgins et al. 1963).
};

/// Spreading about the mean propagation direction theta0 [rad]; s > 0 (dimensionless).
struct Spreading {
  SpreadingForm form = SpreadingForm::cos_power;
  double s = 1.0;
  double mean_direction = 0.0;
};

/// D(theta), 1/rad, normalised so that its integral over the circle is 1.
double spreading_density(const Spreading& spreading, double theta);
/// Normalisation constant C of D (1/rad): cos_power Gamma(s+1)/(sqrt(pi) Gamma(s+1/2)),
/// half_angle Gamma(s+1)/(2 sqrt(pi) Gamma(s+1/2)).
double spreading_normalisation(const Spreading& spreading);

/// One direction bin: centre, edges [rad] and weight = int_bin D d theta (dimensionless).
struct DirectionBin {
  double direction = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  double weight = 0.0;
};

/// Splits the support of D (pi wide for cos_power, 2 pi for half_angle) into n_bins equal bins
/// centred on theta0 + k * width; weights integrated by Gauss-Legendre quadrature (sum = 1 to
/// ~1e-12 for s <= 50; they are not rescaled).
std::vector<DirectionBin> discretise_spreading(const Spreading& spreading, int n_bins);

// ---------------------------------------------------------------------------------------------
// Sea states

/// One row of the sea-state table: WMO sea-state code (Hs ranges) with the open-ocean North
/// Atlantic "most probable" Hs and modal period of Bales (1983) / NATO STANAG 4194 (as tabulated
/// by Lee & Bales 1984 and by Fossen 2011, ch. 8). Sea states 0 and 1 have no period (NaN).
struct SeaState {
  int number = 0;
  double hs_min = 0.0;  ///< m
  double hs_max = 0.0;  ///< m (+infinity for 9)
  double hs = 0.0;      ///< most probable (table mean) Hs, m
  double tp_min = 0.0;  ///< modal period 5 % percentile, s (NaN when not tabulated)
  double tp_max = 0.0;  ///< modal period 95 % percentile, s
  double tp = 0.0;      ///< most probable modal (peak) period, s
  const char* description = "";
};

/// The table, sea states 0..9 (9 = "over 14 m", "phenomenal").
std::span<const SeaState> sea_state_table();
/// Lookup by number 0..9; throws seabem::Error otherwise.
const SeaState& sea_state(int number);
/// JONSWAP (gamma = 1: Bretschneider) spectrum with the table's Hs and Tp; throws for states 0, 1.
WaveSpectrum sea_state_spectrum(int number, double gamma = 1.0);

}  // namespace seabem::spectra
