// SPDX-License-Identifier: GPL-3.0-or-later
// WAMIT numeric files (.1 .3 .3fk .3sc .4 .hst): written, read back by an independent parser,
// redimensionalised and conjugated back; must equal the database to the printed precision
// (7 significant digits: relative 1e-6). Reference for the layout and the nondimensionalisation:
// WAMIT User Manual v7, ch. 5 "Output files" (sec. 5.2 numeric output files, 5.6 .hst).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "outputs_test_support.hpp"
#include "test_support.hpp"
#include "seabem/io/wamit.hpp"

namespace fs = std::filesystem;
using namespace seabem;

namespace {

std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<double> r;
    std::string tok;
    while (ls >> tok) r.push_back(std::stod(tok));
    rows.push_back(r);
  }
  return rows;
}

// Independent statement of the WAMIT exponents: number of rotational modes among (i, j).
int nrot(int mode) { return ((mode - 1) % 6) >= 3 ? 1 : 0; }

const solver::FrequencyResult* by_period(const io::HydroDatabase& db, double per) {
  for (const auto& r : db.results)
    if (std::abs(2 * std::numbers::pi / r.omega - per) < 1e-5 * per) return &r;
  return nullptr;
}

void expect_rel(double expected, double got, double rel, const std::string& what) {
  EXPECT_NEAR(got, expected, rel * std::max(1.0, std::abs(expected))) << what;
}

}  // namespace

TEST(OutputsWamit, Dot1RoundTripWithLimitsRelative1e6) {
  const auto db = test::synthetic_database();
  const auto rows = rows_of(io::wamit_1_text(db));
  const int n = db.dof_count();
  ASSERT_EQ(rows.size(), static_cast<std::size_t>((2 + 3) * n * n));
  int zero = 0, inf = 0, regular = 0;
  const double L = db.ulen;
  for (const auto& r : rows) {
    const int i = static_cast<int>(r[1]), j = static_cast<int>(r[2]);
    const double k = 3 + nrot(i) + nrot(j);
    if (r[0] == -1.0) {  // zero frequency (infinite period)
      ASSERT_EQ(r.size(), 4u);
      expect_rel(db.zero_frequency->added_mass(i - 1, j - 1), r[3] * db.rho * std::pow(L, k), 1e-6, "A0");
      ++zero;
    } else if (r[0] == 0.0) {  // infinite frequency (zero period)
      ASSERT_EQ(r.size(), 4u);
      expect_rel(db.infinite_frequency->added_mass(i - 1, j - 1), r[3] * db.rho * std::pow(L, k), 1e-6, "Ainf");
      ++inf;
    } else {
      ASSERT_EQ(r.size(), 5u);
      const auto* res = by_period(db, r[0]);
      ASSERT_NE(res, nullptr) << "period " << r[0];
      expect_rel(res->added_mass(i - 1, j - 1), r[3] * db.rho * std::pow(L, k), 1e-6, "A");
      expect_rel(res->damping(i - 1, j - 1), r[4] * db.rho * res->omega * std::pow(L, k), 1e-6, "B");
      ++regular;
    }
  }
  EXPECT_EQ(zero, n * n);
  EXPECT_EQ(inf, n * n);
  EXPECT_EQ(regular, 3 * n * n);
}

TEST(OutputsWamit, Dot3ConjugatedAndScaledRelative1e6) {
  const auto db = test::synthetic_database();
  for (int which = 0; which < 3; ++which) {
    const auto rows = rows_of(io::wamit_3_text(db, which));
    ASSERT_EQ(rows.size(), 3u * 3u * 12u);
    for (const auto& r : rows) {
      ASSERT_EQ(r.size(), 7u);
      const auto* res = by_period(db, r[0]);
      ASSERT_NE(res, nullptr);
      int h = -1;
      for (int k = 0; k < 3; ++k)
        if (std::abs(db.headings_deg[static_cast<std::size_t>(k)] - r[1]) < 1e-9) h = k;
      ASSERT_GE(h, 0);
      const int i = static_cast<int>(r[2]);
      const double scale = db.rho * db.g * std::pow(db.ulen, 2 + nrot(i));
      const auto& F = which == 0 ? res->excitation : which == 1 ? res->froude_krylov : res->diffraction;
      const std::complex<double> x = F(h, i - 1);
      // WAMIT exp(+i omega t): Re equal, Im opposite (the conjugate).
      expect_rel(x.real(), r[5] * scale, 1e-6, "Re");
      expect_rel(-x.imag(), r[6] * scale, 1e-6, "Im");
      expect_rel(std::abs(x), r[3] * scale, 1e-6, "Mod");
      // Phase column consistent with Re, Im (degrees).
      EXPECT_NEAR(r[4], std::atan2(r[6], r[5]) * 180 / std::numbers::pi, 1e-4);
    }
  }
}

TEST(OutputsWamit, Dot4RaoRotationsScaledByLengthRelative1e6) {
  const auto db = test::synthetic_database();
  const auto rows = rows_of(io::wamit_4_text(db));
  ASSERT_EQ(rows.size(), 3u * 3u * 12u);
  for (const auto& r : rows) {
    const auto* res = by_period(db, r[0]);
    ASSERT_NE(res, nullptr);
    const std::size_t w = static_cast<std::size_t>(res - db.results.data());
    int h = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(db.headings_deg[static_cast<std::size_t>(k)] - r[1]) < 1e-9) h = k;
    const int i = static_cast<int>(r[2]);
    const double scale = nrot(i) ? 1.0 / db.ulen : 1.0;  // xi / (A / L^n)
    const std::complex<double> x = db.raos[w](h, i - 1);
    expect_rel(x.real(), r[5] * scale, 1e-6, "Re");
    expect_rel(-x.imag(), r[6] * scale, 1e-6, "Im");
  }
}

TEST(OutputsWamit, HstScaledRelative1e6) {
  const auto db = test::synthetic_database();
  const auto rows = rows_of(io::wamit_hst_text(db));
  ASSERT_EQ(rows.size(), 144u);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 3u);
    const int i = static_cast<int>(r[0]), j = static_cast<int>(r[1]);
    expect_rel(db.hydrostatic_stiffness(i - 1, j - 1), r[2] * db.rho * db.g * std::pow(db.ulen, 2 + nrot(i) + nrot(j)),
               1e-6, "C");
  }
}

// Hand-computed lines: one body, rho = 1025, L = 1, omega = pi (PER = 2 s): A33 = 2050 kg ->
// Abar = 2; B33 = 1025 pi kg/s -> Bbar = 1. Excitation X3 = rho g (3 - 4i) N/m (seabem
// exp(-i omega t)) -> WAMIT conjugate 3 + 4i: |X| = 5, phase = +53.130102 deg.
TEST(OutputsWamit, HandComputedLinesInWamitLayout) {
  io::HydroDatabase db;
  db.body_names = {"b"};
  db.headings_deg = {180.0};
  db.rho = 1025.0;
  db.g = 9.81;
  solver::FrequencyResult r;
  r.ok = true;
  r.omega = std::numbers::pi;
  r.added_mass = Eigen::MatrixXd::Zero(6, 6);
  r.damping = Eigen::MatrixXd::Zero(6, 6);
  r.added_mass(2, 2) = 2050.0;
  r.damping(2, 2) = 1025.0 * std::numbers::pi;
  r.excitation = Eigen::MatrixXcd::Zero(1, 6);
  r.excitation(0, 2) = std::complex<double>(3, -4) * db.rho * db.g;
  r.froude_krylov = r.diffraction = r.excitation;
  db.results.push_back(r);
  const std::string one = io::wamit_1_text(db);
  EXPECT_NE(one.find("  2.000000E+00     3     3  2.000000E+00  1.000000E+00\n"), std::string::npos) << one;
  // .hst: C33 = rho g Aw with Aw = 2 m^2 -> Cbar = 2, layout 2I6, E15.6 as WAMIT's .hst.
  db.hydrostatic_stiffness = Eigen::MatrixXd::Zero(6, 6);
  db.hydrostatic_stiffness(2, 2) = db.rho * db.g * 2.0;
  EXPECT_NE(io::wamit_hst_text(db).find("     3     3   2.000000E+00\n"), std::string::npos) << io::wamit_hst_text(db);
  const std::string three = io::wamit_3_text(db);
  EXPECT_NE(three.find("  2.000000E+00  1.800000E+02     3  5.000000E+00  5.313010E+01  3.000000E+00  4.000000E+00\n"),
            std::string::npos)
      << three;
}

TEST(OutputsWamit, WritesAllFilesAtomically) {
  const auto db = test::synthetic_database(true);
  const fs::path dir = seabem::test::test_temp_dir("seabem_outputs_wamit");
  fs::remove_all(dir);
  const auto written = io::write_wamit(db, dir / "case");
  EXPECT_EQ(written.size(), 6u);
  for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".4", ".hst"})
    EXPECT_TRUE(fs::exists(dir / (std::string("case") + ext))) << ext;
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "left over " << e.path();
  }
  EXPECT_EQ(files, 6);
  // The failed frequency (omega = 1.0, PER = 2 pi) is left out.
  std::ifstream in(dir / "case.1");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(rows_of(s.str()).size(), static_cast<std::size_t>((2 + 2) * 144));
}
