// SPDX-License-Identifier: GPL-3.0-or-later
// WAMIT numeric files (.1 .3 .3fk .3sc .4 .hst): written, read back by an independent parser,
// redimensionalised and conjugated back; must equal the database to the printed precision
// (7 significant digits: relative 1e-6). Reference for the layout and the nondimensionalisation:
// WAMIT User Manual v7, ch. 5 "Output files" (sec. 5.2 numeric output files, 5.6 .hst).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "outputs_test_support.hpp"
#include "test_support.hpp"
#include "seabem/io/wamit.hpp"
#include "seabem/version.hpp"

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

namespace {

/// An independent reader of the .out summary written from the rules WEC-Sim's BEMIO (readWAMIT.m)
/// and BEMRosetta apply: blank lines dropped; the key phrases; after "Wave period ..." the
/// coefficient rows start 4 non-blank lines on and end at the next section; each "Wave Heading
/// (deg) :" line (exactly five words) is followed by a column header and rows "I Mod Pha".
struct OutFile {
  std::vector<std::string> bodies;
  double g = 0, length = 0, depth = 0, rho = 0;
  std::vector<Eigen::Vector3d> xbody, cob;
  std::vector<double> volume;
  std::vector<std::vector<std::vector<double>>> c345;  ///< the three printed rows: C(3,3..5), C(4,4..6), C(5,5..6)
  std::vector<Eigen::MatrixXd> mass;
  std::map<int, std::map<std::pair<int, int>, std::pair<double, double>>> ab;  ///< -1 zero freq, -2 inf, else index
  std::vector<double> periods;
  /// [kind 0 excitation, 1 RAO][period index][heading][mode] = (mod, phase deg)
  std::map<int, std::map<int, std::map<double, std::map<int, std::pair<double, double>>>>> forces;
};

std::vector<double> numbers_after(const std::string& line, char c) {
  std::istringstream s(line.substr(line.find(c) + 1));
  std::vector<double> v;
  double x;
  while (s >> x) v.push_back(x);
  return v;
}

bool has(const std::string& line, const char* what) { return line.find(what) != std::string::npos; }

OutFile parse_out(const std::string& text) {
  std::vector<std::string> raw;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.find_first_not_of(" \t") != std::string::npos) raw.push_back(l);
  OutFile o;
  int block = -3, kind = -1;
  double heading = 0;
  for (std::size_t n = 0; n < raw.size(); ++n) {
    const std::string& l = raw[n];
    std::istringstream w(l);
    std::vector<std::string> t;
    for (std::string x; w >> x;) t.push_back(x);
    if ((has(l, "Input from Geometric Data File") || has(l, "N=")) && has(l, ".gdf"))
      o.bodies.push_back(t.back().substr(0, t.back().size() - 4));
    if (has(l, "Gravity:")) o.g = std::stod(t[1]), o.length = std::stod(t[4]);
    if (has(l, "Water depth:")) o.depth = t[2] == "infinite" ? INFINITY : std::stod(t[2]), o.rho = std::stod(t[5]);
    if (has(l, "XBODY =")) o.xbody.emplace_back(std::stod(t[2]), std::stod(t[5]), std::stod(t[8]));
    if (has(l, "Volumes (VOLX,VOLY,VOLZ):")) o.volume.push_back(numbers_after(l, ':')[0]);
    if (has(l, "Center of Buoyancy (Xb,Yb,Zb):")) {
      const auto v = numbers_after(l, ':');
      o.cob.emplace_back(v[0], v[1], v[2]);
    }
    if (has(l, "Hydrostatic and gravitational")) {
      std::vector<std::vector<double>> c;
      for (int r = 0; r < 3; ++r) c.push_back(numbers_after(raw[n + 1 + r], ':'));
      o.c345.push_back(c);
    }
    if (has(l, "Global body and external mass matrix:")) {
      Eigen::MatrixXd m(6, 6);
      for (int r = 0; r < 6; ++r) {
        std::istringstream s(raw[n + 1 + r]);
        for (int k = 0; k < 6; ++k) s >> m(r, k);
      }
      o.mass.push_back(m);
    }
    if (has(l, "Wave period")) {
      block = has(l, "Wave period = infinite") ? -1
              : has(l, "Wave period = zero")   ? -2
                                               : static_cast<int>(o.periods.size());
      if (block >= 0) o.periods.push_back(numbers_after(l, '=')[0]);
      for (std::size_t i = n + 4; i < raw.size() && !has(raw[i], "****") && !has(raw[i], "EXCITING FORCES") &&
                                  !has(raw[i], "RESPONSE AMPLITUDE");
           ++i) {
        std::istringstream s(raw[i]);
        int a, b;
        double x, y = NAN;
        s >> a >> b >> x;
        if (block >= 0) s >> y;
        o.ab[block][{a, b}] = {x, y};
      }
    }
    if (has(l, "DIFFRACTION EXCITING FORCES AND MOMENTS")) kind = 0;
    if (has(l, "RESPONSE AMPLITUDE OPERATORS")) kind = 1;
    if (has(l, "Wave Heading (deg) :")) {
      EXPECT_EQ(t.size(), 5u) << l;  // BEMRosetta reads the heading only from a five-word line
      heading = numbers_after(l, ':')[0];
      for (std::size_t i = n + 2;
           i < raw.size() && !has(raw[i], "Wave Heading") && !has(raw[i], "****") && !has(raw[i], "RESPONSE AMPLITUDE");
           ++i) {
        std::istringstream s(raw[i]);
        int mode;
        double mod, pha;
        s >> mode >> mod >> pha;
        o.forces[kind][block][heading][mode] = {mod, pha};
      }
    }
  }
  return o;
}

}  // namespace

TEST(OutputsWamit, DotOutParsedBackByAnIndependentReaderRelative1e6) {
  io::HydroDatabase db = test::synthetic_database();
  for (std::size_t b = 0; b < 2; ++b) {
    io::HydroDatabase::BodySummary s;
    s.origin = db.reference_points[b];
    s.yaw_deg = 0;
    s.panels = 100;
    s.volume = 12.5 + b;
    s.centre_of_buoyancy = Eigen::Vector3d(0.1, -0.2, -0.6 - b);
    s.cog = Eigen::Vector3d(0.0, 0.0, 0.3);
    db.body_summaries.push_back(s);
  }
  db.reference_description = "about each body's CoG";
  db.provenance = "provenance: seabem test build; solver: SOLV AUTO";
  const std::string text = io::wamit_out_text(db);
  // The build and the settings under the title; the version and revision in the banner.
  EXPECT_NE(text.find("\n " + db.provenance + "\n"), std::string::npos);
  EXPECT_NE(text.find(std::string(" (git ") + revision() + "): WAMIT-format summary"), std::string::npos);
  const OutFile o = parse_out(text);
  const double L = db.ulen, rho = db.rho, g = db.g;
  ASSERT_EQ(o.bodies, db.body_names);
  EXPECT_DOUBLE_EQ(o.g, g);
  EXPECT_DOUBLE_EQ(o.length, L);
  EXPECT_DOUBLE_EQ(o.depth, db.depth);
  EXPECT_DOUBLE_EQ(o.rho, rho);
  ASSERT_EQ(o.xbody.size(), 2u);
  ASSERT_EQ(o.c345.size(), 2u);
  ASSERT_EQ(o.mass.size(), 2u);
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_LT((o.xbody[b] - db.reference_points[b]).norm(), 1e-4);
    expect_rel(db.body_summaries[b].volume, o.volume[b], 1e-6, "volume");
    EXPECT_LT((o.cob[b] - db.body_summaries[b].centre_of_buoyancy).norm(), 1e-6);
    const int off = static_cast<int>(6 * b);
    ASSERT_EQ(o.c345[b][0].size(), 3u);
    ASSERT_EQ(o.c345[b][1].size(), 3u);
    ASSERT_EQ(o.c345[b][2].size(), 2u);
    for (int row = 0; row < 3; ++row)
      for (std::size_t c = 0; c < o.c345[b][static_cast<std::size_t>(row)].size(); ++c) {
        const int i = 2 + row, j = i + static_cast<int>(c);  // 0-based modes: C(3,3) is (2, 2)
        const double k = 2 + nrot(i + 1) + nrot(j + 1);
        expect_rel(db.hydrostatic_stiffness(off + i, off + j),
                   o.c345[b][static_cast<std::size_t>(row)][c] * rho * g * std::pow(L, k), 1e-6, "C");
      }
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) expect_rel(db.mass_matrix(off + i, off + j), o.mass[b](i, j), 1e-4, "M");  // 5 digits
  }
  const int n = db.dof_count();
  // Limits and every regular period: Abar = A / (rho L^k), Bbar = B / (rho omega L^k).
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      const double k = 3 + nrot(i) + nrot(j);
      expect_rel(db.zero_frequency->added_mass(i - 1, j - 1), o.ab.at(-1).at({i, j}).first * rho * std::pow(L, k), 1e-6,
                 "A0");
      expect_rel(db.infinite_frequency->added_mass(i - 1, j - 1), o.ab.at(-2).at({i, j}).first * rho * std::pow(L, k),
                 1e-6, "Ainf");
    }
  ASSERT_EQ(o.periods.size(), db.results.size());
  for (std::size_t p = 0; p < o.periods.size(); ++p) {
    const auto* r = by_period(db, o.periods[p]);
    ASSERT_NE(r, nullptr);
    const std::size_t k_res = static_cast<std::size_t>(r - db.results.data());
    for (int i = 1; i <= n; ++i) {
      for (int j = 1; j <= n; ++j) {
        const double k = 3 + nrot(i) + nrot(j);
        const auto [a, b] = o.ab.at(static_cast<int>(p)).at({i, j});
        expect_rel(r->added_mass(i - 1, j - 1), a * rho * std::pow(L, k), 1e-6, "A");
        expect_rel(r->damping(i - 1, j - 1), b * rho * r->omega * std::pow(L, k), 1e-6, "B");
      }
      for (std::size_t h = 0; h < db.headings_deg.size(); ++h) {
        // WAMIT's exp(+i omega t): the conjugate, so the phase is -arg of seabem's value.
        const auto [xm, xp] = o.forces.at(0).at(static_cast<int>(p)).at(db.headings_deg[h]).at(i);
        const std::complex<double> x =
            std::polar(xm * rho * g * std::pow(L, nrot(i) ? 3 : 2), -xp * std::numbers::pi / 180);
        const std::complex<double> want = r->excitation(static_cast<Eigen::Index>(h), i - 1);
        EXPECT_LT(std::abs(x - want), 2e-6 * std::abs(want)) << "X mode " << i;
        const auto [rm, rp] = o.forces.at(1).at(static_cast<int>(p)).at(db.headings_deg[h]).at(i);
        const std::complex<double> xi = std::polar(rm * (nrot(i) ? 1 / L : 1.0), -rp * std::numbers::pi / 180);
        const std::complex<double> want_rao = db.raos[k_res](static_cast<Eigen::Index>(h), i - 1);
        EXPECT_LT(std::abs(xi - want_rao), 2e-6 * std::abs(want_rao)) << "RAO mode " << i;
      }
    }
  }
}
