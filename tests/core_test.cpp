// SPDX-License-Identifier: GPL-3.0-or-later
// seabem::core against closed forms and independent computations written here: the dispersion
// relation (deep-water and shallow-water limits, a long-double bisection in finite depth), the
// encounter frequency, Gauss-Legendre rules (polynomial exactness, the 5-point nodes and weights
// tabulated by Abramowitz & Stegun 1964, Table 25.4), DOF names and the CSV reader's errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "seabem/core/csv.hpp"
#include "seabem/core/special.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/core/gauss_legendre.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "test_support.hpp"

namespace {

constexpr double pi = std::numbers::pi;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double g = 9.81;

/// k of omega^2 = g k tanh(k h) by bisection in long double (independent of the library's Newton
/// solve). Bracket: k >= K = omega^2/g makes tanh(k h) >= tanh(K h), so k = K / tanh(k h) lies in
/// [0, K / tanh(K h)].
double bisection_wave_number(double omega, double h) {
  const long double w2 = static_cast<long double>(omega) * omega, K = w2 / g;
  long double lo = 0, hi = 1.01L * K / std::tanh(K * h);
  for (int it = 0; it < 300; ++it) {
    const long double m = 0.5L * (lo + hi);
    (g * m * std::tanh(m * h) < w2 ? lo : hi) = m;
  }
  return static_cast<double>(0.5L * (lo + hi));
}

}  // namespace

// ----------------------------------------------------------------------------------- dispersion

TEST(CoreDispersion, DeepWaterIsOmegaSquaredOverG) {
  for (double omega : {0.05, 0.3, 1.0, 2.5, 10.0}) {
    EXPECT_DOUBLE_EQ(seabem::wave_number(omega, g, inf), omega * omega / g);
    // k h > 40: tanh(k h) = 1 in double precision, so finite depth gives the deep-water root.
    EXPECT_DOUBLE_EQ(seabem::wave_number(omega, g, 50.0 / (omega * omega / g)), omega * omega / g);
  }
  EXPECT_EQ(seabem::dispersion_wavenumber(0.3, inf), 0.3);
  EXPECT_EQ(seabem::wave_number(0.0, g, 10.0), 0.0);
}

// k h = x with x tanh x = y = K h; for y -> 0, x = sqrt(y) (1 + y/6 + 11 y^2/360 + O(y^3)), whose
// leading term is the shallow-water limit k = omega / sqrt(g h). The series is checked to 1e-14
// relative (its O(y^3) remainder is < 4e-15 for y <= 1e-4), the limit to y/6.
TEST(CoreDispersion, ShallowWaterLimit) {
  const double h = 2.0;
  for (double y : {1e-10, 1e-8, 1e-6, 1e-4}) {
    const double omega = std::sqrt(y * g / h);
    const double k = seabem::wave_number(omega, g, h);
    const double shallow = omega / std::sqrt(g * h);
    EXPECT_NEAR(k / shallow - 1.0, 0.0, 1.01 * y / 6 + 1e-15) << "K h = " << y;
    EXPECT_GT(k, shallow);
    const double series = std::sqrt(y) * (1 + y / 6 + 11 * y * y / 360);
    EXPECT_NEAR(k * h, series, 1e-14 * series) << "K h = " << y;
  }
}

TEST(CoreDispersion, FiniteDepthMatchesBisectionTo1em12) {
  for (double h : {0.5, 7.5, 20.0, 200.0}) {
    for (double omega = 0.05; omega < 6.0; omega *= 1.3) {
      const double k = seabem::wave_number(omega, g, h), ref = bisection_wave_number(omega, h);
      EXPECT_NEAR(k, ref, 1e-12 * ref) << "h = " << h << " omega = " << omega;
    }
  }
}

// k tanh(k h) = K to 1e-14 over K h = 1e-8 .. 1e3, and k >= K (tanh < 1).
TEST(CoreDispersion, TanhIdentityTo1em14ForKh1em8To1e3) {
  for (double h : {1.0, 7.5}) {
    for (double lk = -8; lk <= 3.0001; lk += 0.25) {
      const double K = std::pow(10.0, lk) / h;
      const double k0 = seabem::dispersion_wavenumber(K, h);
      EXPECT_NEAR(k0 * std::tanh(k0 * h) / K, 1.0, 1e-14) << "K h = " << K * h;
      EXPECT_GE(k0, K);
    }
  }
}

TEST(CoreDispersion, OmegaFromWavenumberRoundTrip) {
  for (double h : {1.0, 15.0, inf}) {
    for (double omega : {0.1, 0.7, 1.5, 4.0}) {
      const double k = seabem::wave_number(omega, g, h);
      EXPECT_NEAR(seabem::omega_from_wavenumber(k, g, h), omega, 1e-14 * omega) << "h = " << h;
      const double lambda = 2 * pi / k;
      EXPECT_NEAR(seabem::omega_from_wavelength(lambda, g, h), omega, 1e-14 * omega) << "h = " << h;
    }
  }
  // Deep water closed forms: omega = sqrt(g k) and, for a wave of length lambda, sqrt(2 pi g / lambda).
  EXPECT_DOUBLE_EQ(seabem::omega_from_wavenumber(0.5, g, inf), std::sqrt(g * 0.5));
  EXPECT_DOUBLE_EQ(seabem::omega_from_wavelength(100.0, g, inf), std::sqrt(2 * pi * g / 100.0));
  EXPECT_DOUBLE_EQ(seabem::omega_from_period(8.0), 2 * pi / 8.0);
  EXPECT_DOUBLE_EQ(seabem::omega_from_hertz(0.25), 2 * pi * 0.25);
}

TEST(CoreDispersion, RejectsBadArguments) {
  EXPECT_THROW(seabem::dispersion_wavenumber(-1.0, 10.0), seabem::Error);
  EXPECT_THROW(seabem::dispersion_wavenumber(inf, 10.0), seabem::Error);
  EXPECT_THROW(seabem::dispersion_wavenumber(1.0, 0.0), seabem::Error);
  EXPECT_THROW(seabem::wave_number(1.0, 0.0, 10.0), seabem::Error);
  EXPECT_THROW(seabem::omega_from_wavelength(0.0, g, inf), seabem::Error);
}

// -------------------------------------------------------------------------------- encounter

// omega_e = omega - k U cos(beta), beta the propagation direction: head seas (pi) add k U,
// following seas (0) subtract it, beam seas (pi/2) leave omega (cos(pi/2) = 6e-17, hence 1e-15).
TEST(CoreEncounter, HeadFollowingAndBeamSeas) {
  const double omega = 0.8, k = omega * omega / g, U = 5.0;
  EXPECT_DOUBLE_EQ(seabem::encounter_frequency(omega, k, U, pi), omega + k * U);
  EXPECT_DOUBLE_EQ(seabem::encounter_frequency(omega, k, U, 0.0), omega - k * U);
  EXPECT_NEAR(seabem::encounter_frequency(omega, k, U, pi / 2), omega, 1e-15);
  EXPECT_NEAR(seabem::encounter_frequency(omega, k, U, pi / 3), omega - 0.5 * k * U, 1e-15);
  EXPECT_EQ(seabem::encounter_frequency(omega, k, 0.0, 0.0), omega);
  // Following seas faster than the phase speed omega/k: the ship overtakes the waves, omega_e < 0.
  EXPECT_LT(seabem::encounter_frequency(omega, k, 1.5 * omega / k, 0.0), 0.0);
  EXPECT_NEAR(seabem::encounter_frequency(omega, k, omega / k, 0.0), 0.0, 1e-15);
}

TEST(CoreEncounter, FroudeNumber) { EXPECT_DOUBLE_EQ(seabem::froude_number(3.0, g, 12.0), 3.0 / std::sqrt(g * 12.0)); }

// ---------------------------------------------------------------------------- Gauss-Legendre

// An n-point rule integrates x^p over [-1, 1] (2/(p+1) for even p, 0 for odd p) exactly for
// p <= 2n - 1 (to rounding, 1e-14) and misses x^(2n) by its known remainder; weights sum to 2.
TEST(CoreGaussLegendre, ExactToDegree2nMinus1) {
  for (int n : {1, 2, 3, 5, 8, 16, 24, 32, 64}) {
    const seabem::GaussRule r = seabem::gauss_legendre(n);
    ASSERT_EQ(r.x.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(r.w.size(), static_cast<std::size_t>(n));
    double wsum = 0;
    for (double w : r.w) wsum += w;
    EXPECT_NEAR(wsum, 2.0, 1e-14) << n;
    for (int p = 0; p <= 2 * n; ++p) {
      double q = 0;
      for (int i = 0; i < n; ++i) q += r.w[static_cast<std::size_t>(i)] * std::pow(r.x[static_cast<std::size_t>(i)], p);
      const double exact = p % 2 == 0 ? 2.0 / (p + 1) : 0.0;
      if (p <= 2 * n - 1) {
        EXPECT_NEAR(q, exact, 1e-14) << "n = " << n << " p = " << p;
      } else if (n <= 8) {
        // Degree 2n: the rule's remainder 2^(2n+1) (n!)^4 / ((2n+1) ((2n)!)^3) f^(2n), f^(2n) = (2n)!.
        const double remainder = std::pow(2.0, 2 * n + 1) * std::pow(std::tgamma(n + 1.0), 4) /
                                 ((2 * n + 1) * std::pow(std::tgamma(2 * n + 1.0), 2));
        EXPECT_NEAR(exact - q, remainder, 1e-13) << "n = " << n;
      }
    }
    for (int i = 1; i < n; ++i)
      EXPECT_LT(r.x[static_cast<std::size_t>(i)], r.x[static_cast<std::size_t>(i - 1)]) << "nodes descending";
  }
}

TEST(CoreGaussLegendre, FivePointRuleMatchesAbramowitzStegunTable) {
  // A&S Table 25.4, n = 5 (15 significant digits).
  const double x[5] = {0.906179845938664, 0.538469310105683, 0.0, -0.538469310105683, -0.906179845938664};
  const double w[5] = {0.236926885056189, 0.478628670499366, 0.568888888888889, 0.478628670499366, 0.236926885056189};
  const seabem::GaussRule r = seabem::gauss_legendre(5);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(r.x[i], x[i], 1e-15) << i;
    EXPECT_NEAR(r.w[i], w[i], 1e-15) << i;
  }
}

TEST(CoreGaussLegendre, MappedRuleOnAnInterval) {
  const double a = 0.5, b = 3.0;
  const seabem::GaussRule r = seabem::gauss_legendre(4, a, b);
  double wsum = 0, q = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_GT(r.x[i], a);
    EXPECT_LT(r.x[i], b);
    wsum += r.w[i];
    q += r.w[i] * std::pow(r.x[i], 7);
  }
  EXPECT_NEAR(wsum, b - a, 1e-14);
  EXPECT_NEAR(q, (std::pow(b, 8) - std::pow(a, 8)) / 8, 1e-12 * std::pow(b, 8) / 8);
  EXPECT_THROW(seabem::gauss_legendre(0), seabem::Error);
}

// --------------------------------------------------------------------------------- DOF names

TEST(CoreDofs, NamesForOneAndTwoBodies) {
  EXPECT_EQ(seabem::dof_name(2, {"hull"}), "Heave");
  EXPECT_EQ(seabem::dof_name(5, {"hull"}), "Yaw");
  EXPECT_EQ(seabem::dof_name(2, {"a", "b"}), "a__Heave");
  EXPECT_EQ(seabem::dof_name(9, {"a", "b"}), "b__Roll");
  const std::vector<std::string> names = seabem::dof_names({"a", "b"});
  ASSERT_EQ(names.size(), 12u);
  EXPECT_EQ(names.front(), "a__Surge");
  EXPECT_EQ(names.back(), "b__Yaw");
  EXPECT_FALSE(seabem::is_rotation(2));
  EXPECT_TRUE(seabem::is_rotation(3));
  EXPECT_TRUE(seabem::is_rotation(11));
  EXPECT_THROW(seabem::dof_name(6, {"hull"}), seabem::Error);
  EXPECT_THROW(seabem::dof_name(-1, {"hull"}), seabem::Error);
  EXPECT_THROW(seabem::dof_name(12, {"a", "b"}), seabem::Error);
}

// ----------------------------------------------------------------------------------------- CSV

TEST(CoreCsv, CommentsQuotedCellsAndSpecialNumbers) {
  const std::string text =
      "# title line\n"
      "#  units: SI\n"
      "\n"
      "name,value,note\n"
      "\"a, b\",1.5,plain\r\n"
      "c,inf,\"x\"\n"
      "d,-inf,y\n"
      "# a comment between rows\n"
      "e,nan,z\n";
  const seabem::CsvData t = seabem::parse_csv(text, "table.csv");
  ASSERT_EQ(t.comments.size(), 3u);
  EXPECT_EQ(t.comments[0], "title line");
  EXPECT_EQ(t.comments[1], " units: SI");
  ASSERT_EQ(t.columns, (std::vector<std::string>{"name", "value", "note"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.text(0, "name"), "a, b");
  EXPECT_EQ(t.text(0, "note"), "plain");
  EXPECT_EQ(t.number(0, "value"), 1.5);
  EXPECT_EQ(t.number(1, "value"), inf);
  EXPECT_EQ(t.number(2, "value"), -inf);
  EXPECT_TRUE(std::isnan(t.number(3, "value")));
  EXPECT_EQ(t.lines, (std::vector<int>{5, 6, 7, 9}));
  EXPECT_TRUE(t.has_column("note"));
  EXPECT_FALSE(t.has_column("other"));
  EXPECT_THROW(t.column("other"), seabem::InputError);
  const std::vector<std::string> cells = seabem::split_csv_line("1,\"2,3\",,4\r");
  EXPECT_EQ(cells, (std::vector<std::string>{"1", "2,3", "", "4"}));
}

TEST(CoreCsv, WrongCellCountIsAnInputErrorWithFileAndLine) {
  try {
    seabem::parse_csv("# c\na,b\n1,2\n3\n", "bad.csv");
    FAIL() << "no InputError";
  } catch (const seabem::InputError& e) {
    EXPECT_EQ(e.file(), "bad.csv");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(std::string(e.what()).rfind("bad.csv:4: ", 0), 0u) << e.what();
  }
}

TEST(CoreCsv, NonNumberIsAnInputErrorWithFileAndLine) {
  const seabem::CsvData t = seabem::parse_csv("a,b\n1,2\n\n3,x4\n5,1.5e\n6,\n", "num.csv");
  EXPECT_EQ(t.number(0, "b"), 2.0);
  for (std::size_t row : {1u, 2u, 3u}) {
    try {
      (void)t.number(row, "b");
      ADD_FAILURE() << "no InputError for row " << row;
    } catch (const seabem::InputError& e) {
      EXPECT_EQ(e.file(), "num.csv");
      EXPECT_EQ(e.line(), t.lines[row]);
      EXPECT_NE(std::string(e.what()).find("num.csv:" + std::to_string(t.lines[row]) + ": "), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(t.lines[1], 4);  // the empty line 3 is counted
  EXPECT_THROW(seabem::parse_csv("# only comments\n", "empty.csv"), seabem::InputError);
}

TEST(CoreCsv, ReadsAFileAndReportsAMissingOne) {
  const std::filesystem::path dir = seabem::test::test_temp_dir("core");
  const std::filesystem::path p = dir / "t.csv";
  {
    std::ofstream out(p);
    out << "# t\nx,y\n1,2\n3,4\n";
  }
  const seabem::CsvData t = seabem::read_csv(p);
  EXPECT_EQ(t.file, p);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.number(1, "y"), 4.0);
  try {
    seabem::read_csv(dir / "absent.csv");
    FAIL() << "no InputError";
  } catch (const seabem::InputError& e) {
    EXPECT_EQ(e.file(), (dir / "absent.csv").string());
  }
  // The test suite's Table is the same reader; it reads an empty cell as NaN.
  {
    std::ofstream out(p);
    out << "x,y\n1,\n";
  }
  const seabem::test::Table tt = seabem::test::read_csv(p);
  EXPECT_TRUE(std::isnan(tt.number(0, "y")));
  EXPECT_EQ(tt.number(0, "x"), 1.0);
}

// E1 against tabulated values (Abramowitz & Stegun table 5.1 and 5.6; E1(ix) = -Ci(x) + i (Si(x) - pi/2)
// with Ci, Si of A&S table 5.1; E1(-x + i0) = -Ei(x) - i pi): 1e-12 relative.
TEST(CoreSpecial, ExponentialIntegralE1MatchesTables) {
  using C = std::complex<double>;
  const double pi = std::numbers::pi;
  const struct {
    C z, e1;
  } cases[] = {{C(1, 0), C(0.21938393439552029, 0)},
               {C(10, 0), C(4.1569689296853243e-6, 0)},
               {C(0.01, 0), C(4.0379295765381135, 0)},
               {C(0, 1), C(-0.33740392290096813, 0.94608307036718301 - pi / 2)},
               {C(-1, 0), C(-1.8951178163559368, -pi)},
               {C(-5, 0), C(-40.185275355803177, -pi)}};
  for (const auto& c : cases) {
    const C v = seabem::exponential_integral_e1(c.z);
    EXPECT_LT(std::abs(v - c.e1), 1e-12 * std::abs(c.e1)) << c.z;
  }
  // Series and continued fraction agree where both are accurate (|z| ~ 20-30, Re z > 0), and the
  // reflection E1(conj z) = conj E1(z) holds off the cut.
  for (double arg : {-2.5, -1.5, -0.5, 0.0, 0.7, 1.4}) {
    const C z = std::polar(25.0, arg);
    const C a = seabem::exponential_integral_e1(z);
    const C b = std::conj(seabem::exponential_integral_e1(std::conj(z)));
    EXPECT_LT(std::abs(a - b), 1e-12 * std::abs(a)) << z;
  }
  // d/dz E1 = -exp(-z) / z, by central differences across the series / fraction switch.
  for (const C z : {C(19.99, 3.0), C(-3.0, 12.0), C(2.0, -25.0), C(-15.0, 0.5)}) {
    const double h = 1e-5;
    const C d = (seabem::exponential_integral_e1(z + h) - seabem::exponential_integral_e1(z - h)) / (2 * h);
    EXPECT_LT(std::abs(d + std::exp(-z) / z), 1e-7 * std::abs(std::exp(-z) / z)) << z;
  }
}
