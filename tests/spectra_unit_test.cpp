// SPDX-License-Identifier: GPL-3.0-or-later
// Unit tests of seabem::spectra: the sea-state table, the statistics helper and input checks
// (label unit; the physics checks are in spectra_test.cpp, label verification).
#include <gtest/gtest.h>

#include <seabem/error.hpp>
#include <seabem/spectra/response.hpp>
#include <seabem/spectra/spectra.hpp>

#include <cmath>
#include <numbers>

namespace sp = seabem::spectra;

namespace {
constexpr double pi = std::numbers::pi;
}  // namespace

// ---------------------------------------------------------------------------------------------
// Sea states (WMO code 3700 ranges; Bales 1983 / STANAG 4194 North Atlantic most probable values)

TEST(SeaStates, TableLookups) {
  const auto table = sp::sea_state_table();
  ASSERT_EQ(table.size(), 10u);
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(table[i].number, static_cast<int>(i));
    EXPECT_GE(table[i].hs, table[i].hs_min);
    EXPECT_LE(table[i].hs, table[i].hs_max);
    if (i + 1 < table.size()) {
      EXPECT_EQ(table[i].hs_max, table[i + 1].hs_min);  // ranges are contiguous
    }
    if (i >= 2) {
      EXPECT_LE(table[i].tp_min, table[i].tp);
      EXPECT_GE(table[i].tp_max, table[i].tp);
    }
  }
  EXPECT_EQ(sp::sea_state(5).hs, 3.25);
  EXPECT_EQ(sp::sea_state(5).tp, 9.7);
  EXPECT_EQ(sp::sea_state(6).hs_min, 4.0);
  EXPECT_EQ(sp::sea_state(6).hs_max, 6.0);
  EXPECT_EQ(sp::sea_state(4).tp, 8.8);
  EXPECT_EQ(sp::sea_state(8).hs, 11.5);
  EXPECT_THROW(sp::sea_state(10), seabem::Error);
  EXPECT_THROW(sp::sea_state(-1), seabem::Error);
  EXPECT_THROW(sp::sea_state_spectrum(1), seabem::Error);  // no period tabulated
  const auto s = sp::sea_state_spectrum(5, 3.3);
  EXPECT_NEAR(s.hs, 3.25, 1e-9);
  EXPECT_EQ(s.tp, 9.7);
  EXPECT_EQ(s.type, sp::SpectrumType::jonswap);
}

// Most probable maximum sqrt(2 m0 ln N), N = T/Tz (Rayleigh; Ochi 1998): with m0 = m2 = 1 (Tz = 2 pi)
// and T = 2 pi e^8, MPM = 4 exactly; fewer than one cycle gives NaN and a warning.
TEST(Response, MostProbableMaximum) {
  const auto r = sp::statistics_from_moments(1.0, 1.0, 2.0, 2 * pi * std::exp(8.0));
  EXPECT_NEAR(r.zero_upcrossing_period, 2 * pi, 1e-15);
  EXPECT_NEAR(r.number_of_cycles, std::exp(8.0), 1e-9);
  EXPECT_NEAR(r.most_probable_maximum, 4.0, 1e-14);
  EXPECT_NEAR(r.mean_crest_period, 2 * pi * std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(r.bandwidth, std::sqrt(0.5), 1e-15);
  const auto short_run = sp::statistics_from_moments(1.0, 1.0, 2.0, 3.0);
  EXPECT_TRUE(std::isnan(short_run.most_probable_maximum));
  EXPECT_EQ(short_run.warnings.size(), 1u);
}

// Bad input throws seabem::Error with a message (no silent NaN).
TEST(SpectraInput, RejectsBadValues) {
  EXPECT_THROW(sp::bretschneider(-1.0, 10.0), seabem::Error);
  EXPECT_THROW(sp::bretschneider(3.0, 0.0), seabem::Error);
  EXPECT_THROW(sp::ittc_1978(3.0, std::nan("")), seabem::Error);
  EXPECT_THROW(sp::jonswap(3.0, 10.0, 3.3, -0.07), seabem::Error);
  EXPECT_THROW(sp::discretise_spreading({sp::SpreadingForm::cos_power, 1.0, 0.0}, 0), seabem::Error);
  EXPECT_THROW(sp::spreading_density({sp::SpreadingForm::cos_power, 0.0, 0.0}, 0.0), seabem::Error);
  const auto s = sp::bretschneider(3.0, 10.0);
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(5, 0.2, 2.0);
  EXPECT_THROW(sp::response_statistics(w, Eigen::VectorXd::Ones(4), s), seabem::Error);  // length mismatch
  Eigen::VectorXd bad = w;
  bad[2] = bad[1];
  EXPECT_THROW(sp::response_statistics(bad, Eigen::VectorXd::Ones(5), s), seabem::Error);  // not increasing
  EXPECT_THROW(sp::encounter_branches(-0.1, 5.0, 0.0), seabem::Error);
  try {
    sp::sea_state(12);
    FAIL() << "no exception";
  } catch (const seabem::Error& e) {
    EXPECT_NE(std::string(e.what()).find("0..9"), std::string::npos);
  }
}

// A table may start at omega = 0: its energy is the trapezoid of the table (1 + 0.5 here, exact).
TEST(SpectraInput, TableStartingAtZero) {
  const auto t = sp::tabulated_spectrum({0.0, 1.0, 2.0}, {1.0, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(sp::spectral_m0(t), 1.5);
  EXPECT_DOUBLE_EQ(sp::spectral_density(t, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sp::spectral_density(t, 1.5), 0.5);
  EXPECT_EQ(sp::spectral_density(t, -0.1), 0.0);
}
