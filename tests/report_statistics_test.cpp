// SPDX-License-Identifier: GPL-3.0-or-later
// Sea-state statistics of a run (apps/statistics.hpp): the statistics input is built in memory as
// the run hands it over (and, for the reader of `seabem report --deck`, from a fake rao.csv,
// hydrostatics.json and loads.csv), and statistics.csv is checked against hand results.
// References (docs/spectra.md): m0 of a spectrum = Hs^2/16, so a unit RAO has significant
// amplitude 2 sqrt(m0) = Hs/2; m0 of omega_e^n |H| = m_n of |H|; rigid-body point motion
// x_p = X + theta x r; cos^2 spreading integrals (2/pi) int cos^2 u cos^2 u du = 3/4 etc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include <unistd.h>

#include "deck.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/error.hpp"
#include "seabem/io/run_folder.hpp"
#include "statistics.hpp"
#include "test_support.hpp"

namespace {

using seabem::app::RunConfig;
using seabem::app::SeaStateSpec;
using seabem::app::StatisticsInput;
using Rao = std::function<std::complex<double>(double omega, double heading_deg, int dof)>;

constexpr double kDeg = 180.0 / std::numbers::pi;

/// A fresh folder under the system temporary directory, removed at the end of the test.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("seabem_stats_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

/// The wave frequencies of the fake runs: 0.05 .. 6 rad/s, step 0.025.
double fake_omega(int i) { return 0.05 + 0.025 * i; }
constexpr int kFakeOmegas = 240;

/// The statistics input of a run of one body (CoG at the origin, CoB (0, 0, -0.5), a symmetric
/// hull of waterline length 10 m) with the given RAOs, as the run hands it over in memory.
StatisticsInput fake_input(const std::vector<double>& headings, double speed, const Rao& rao, double cog_y = 0.0) {
  StatisticsInput in;
  in.bodies.push_back({"body", Eigen::Vector3d(0, cog_y, 0), Eigen::Vector3d(0, cog_y, -0.5), 10.0});
  in.speed = speed;
  std::vector<double> omega;
  for (int i = 0; i < kFakeOmegas; ++i) omega.push_back(fake_omega(i));
  const auto names = seabem::dof_names({"body"});
  std::vector<std::string> units;
  for (int k = 0; k < 6; ++k) units.push_back(k >= 3 ? "rad/m" : "m/m");
  in.rao = seabem::io::empty_transfer_table(omega, headings, std::vector<std::string>(6), names, units);
  for (const double w : omega)
    for (const double h : headings)
      for (int k = 0; k < 6; ++k) seabem::io::set_value(in.rao, w, h, static_cast<std::size_t>(k), rao(w, h, k));
  return in;
}

/// Writes rao.csv (the run's columns) on the same frequencies (descending, as a WLEN run writes
/// them) and a hydrostatics.json with the CoG at the origin and a symmetric hull.
void write_fake_run(const std::filesystem::path& d, const std::vector<double>& headings, double speed, const Rao& rao) {
  std::ofstream f(d / "rao.csv");
  f << "# fake RAOs for the statistics "
       "test\nomega,omega_e,heading_deg,speed,dof,amplitude,phase_deg,re,im,unit,amplitude_deg\n";
  const char* names[] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  f.precision(17);
  for (int i = kFakeOmegas - 1; i >= 0; --i) {
    const double w = fake_omega(i);
    for (const double h : headings)
      for (int k = 0; k < 6; ++k) {
        const auto x = rao(w, h, k);
        f << w << ',' << w << ',' << h << ',' << speed << ',' << names[k] << ',' << std::abs(x) << ",0," << x.real()
          << ',' << x.imag() << ',' << (k >= 3 ? "rad/m" : "m/m") << ',' << std::abs(x) * (k >= 3 ? kDeg : 1.0) << '\n';
      }
  }
  std::ofstream j(d / "hydrostatics.json");
  j << R"({"bodies": [{"name": "body", "cog": [0, 0, 0], "centre_of_buoyancy": [0, 0, -0.5], "waterline_length": 10}]})";
}

SeaStateSpec sea(const std::string& kind, double hs, double period, int number = 0) {
  SeaStateSpec s;
  s.kind = kind;
  s.hs = hs;
  s.period = period;
  s.number = number;
  return s;
}

/// The row of statistics.csv for (sea state, heading, crest, quantity, location, component).
struct Stats {
  seabem::test::Table t;
  std::size_t find(int sea_state, double heading, const std::string& crest, const std::string& quantity,
                   const std::string& location, const std::string& component) const {
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.number(r, "sea_state") == sea_state && t.number(r, "heading_deg") == heading &&
          t.text(r, "crest") == crest && t.text(r, "quantity") == quantity && t.text(r, "location") == location &&
          t.text(r, "component") == component)
        return r;
    throw std::runtime_error("no statistics row for " + quantity + " " + location + " " + component);
  }
  double get(int s, double h, const std::string& crest, const std::string& q, const std::string& loc,
             const std::string& c, const std::string& col) const {
    return t.number(find(s, h, crest, q, loc, c), col);
  }
};

Stats as_stats(const seabem::io::Table& t) {
  seabem::test::Table x;
  x.columns = t.columns;
  x.rows = t.rows;
  x.lines.assign(t.rows.size(), 0);
  return {x};
}

/// The statistics of an input in memory (the run's path).
Stats run(const StatisticsInput& in, const RunConfig& cfg) {
  const auto tables = seabem::app::compute_statistics(cfg, in);
  EXPECT_TRUE(tables.has_value());
  if (!tables) return {};
  EXPECT_GT(tables->statistics.size(), 0u);
  EXPECT_GT(tables->spectra.size(), 0u);
  return as_stats(tables->statistics.table());
}

/// The statistics of a run folder, through the files (the path of `seabem report --deck`).
Stats run_from_files(const std::filesystem::path& d, const RunConfig& cfg) {
  const auto tables =
      seabem::app::compute_statistics(cfg, seabem::app::statistics_input(seabem::io::read_run_folder(d)));
  seabem::app::write_statistics(tables, d);
  EXPECT_TRUE(std::filesystem::exists(d / "spectra.csv"));
  return {seabem::test::read_csv(d / "statistics.csv")};
}

// Unit heave and roll RAOs: significant amplitude Hs/2 (roll in degrees: (180/pi) Hs/2) for
// Bretschneider (m0 = Hs^2/16 exactly), ITTC 1978 (m0 = 1.00145 Hs^2/16), JONSWAP and a two-peak
// Ochi-Hubble sea (m0 = (Hs1^2 + Hs2^2)/16 exactly). Tolerance 0.5 %:
// the wave energy outside the RAO range [0.05, 6] rad/s is < 0.1 % of m0.
TEST(ReportStatistics, UnitRaoGivesHalfHsThroughTheChain) {
  const auto in = fake_input(
      {180.0}, 0.0, [](double, double, int k) { return (k == 2 || k == 3) ? std::complex<double>(0.6, 0.8) : 0.0; });
  RunConfig cfg;
  // and an Ochi-Hubble swell + wind sea (Hs 1.2 m Tp 13 s lambda 3; Hs 1.6 m Tp 7 s lambda 1.5):
  // Hs = 2 m, most of its energy inside the RAO range too.
  SeaStateSpec ochi = sea("OCHI", 2.0, 13.0);
  ochi.ochi = {{1.2, 13.0, 3.0}, {1.6, 7.0, 1.5}};
  cfg.sea_states = {sea("BRET", 2.0, 8.0), sea("ITTC", 3.0, 7.0), sea("JONS", 1.5, 9.0), ochi};
  const Stats s = run(in, cfg);
  const double hs[] = {2.0, 3.0, 1.5, 2.0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(s.get(i + 1, 180, "long", "motion", "CoG", "Heave", "significant_amplitude"), hs[i] / 2,
                0.005 * hs[i] / 2)
        << i;
    EXPECT_NEAR(s.get(i + 1, 180, "long", "motion", "CoG", "Roll", "significant_amplitude"), kDeg * hs[i] / 2,
                0.005 * kDeg * hs[i] / 2)
        << i;
    EXPECT_NEAR(s.get(i + 1, 180, "long", "motion", "CoG", "Heave", "significant_double_amplitude"), hs[i],
                0.005 * hs[i])
        << i;
    EXPECT_EQ(s.t.text(s.find(i + 1, 180, "long", "motion", "CoG", "Roll"), "unit"), "deg");
    EXPECT_NEAR(s.get(i + 1, 180, "long", "motion", "CoG", "Surge", "significant_amplitude"), 0.0, 1e-12);
  }
  // Most probable maximum in DURA hours (default 3 h): sqrt(2 m0 ln(T/Tz)) (Ochi 1998, ch. 8).
  const std::size_t r = s.find(1, 180, "long", "motion", "CoG", "Heave");
  const double m0 = s.t.number(r, "m0"), tz = s.t.number(r, "zero_upcrossing_period");
  EXPECT_NEAR(tz, 2 * std::numbers::pi * std::sqrt(m0 / s.t.number(r, "m2")), 1e-8 * tz);
  EXPECT_NEAR(s.t.number(r, "most_probable_maximum"), std::sqrt(2 * m0 * std::log(3 * 3600.0 / tz)), 1e-8);
  // Bretschneider S = a w^-5 exp(-b w^-4): m2 = (a/4) sqrt(pi/b) over [0, inf) (docs/spectra.md);
  // the RAO range [0.05, 6] rad/s drops the tail int_6^inf a w^-3 dw = a/72 (2.2 % of m2; exp(-b/6^4)
  // = 0.9996 neglected) and a negligible part below 0.05. Tz = 2 pi sqrt(m0/m2) to 0.1 %.
  const double wp = 2 * std::numbers::pi / 8.0, a = 5.0 / 16.0 * 4.0 * std::pow(wp, 4), b = 1.25 * std::pow(wp, 4);
  const double m2 = a / 4 * std::sqrt(std::numbers::pi / b) - a / 72;
  EXPECT_NEAR(tz, 2 * std::numbers::pi * std::sqrt(4.0 / 16 / m2), 1e-3 * tz);
}

// SS n uses the sea-state table (Bales 1983): SS 3 -> Hs 0.88 m, Tp 7.5 s, SS 5 -> 3.25 m, 9.7 s;
// WMO code of an explicit Hs from the table's ranges (1.0 m -> 3, 2.0 m -> 4).
TEST(ReportStatistics, SeaStateNumbersMapToTheTable) {
  const auto in = fake_input({90.0, 180.0}, 0.0, [](double, double, int k) { return k == 2 ? 1.0 : 0.0; });
  RunConfig cfg;
  cfg.sea_states = {sea("SS", 0, 0, 3), sea("SS", 0, 0, 5), sea("BRET", 1.0, 6.0), sea("PM", 2.0, 0.0)};
  const Stats s = run(in, cfg);
  const std::size_t r3 = s.find(1, 90, "long", "motion", "CoG", "Heave"),
                    r5 = s.find(2, 180, "long", "motion", "CoG", "Heave");
  EXPECT_DOUBLE_EQ(s.t.number(r3, "hs"), 0.88);
  EXPECT_DOUBLE_EQ(s.t.number(r3, "tp"), 7.5);
  EXPECT_EQ(s.t.text(r3, "wmo_code"), "3");
  EXPECT_EQ(s.t.text(r3, "label"), "SS 3");
  EXPECT_NEAR(s.t.number(r3, "significant_amplitude"), 0.44, 0.005 * 0.44);
  EXPECT_DOUBLE_EQ(s.t.number(r5, "hs"), 3.25);
  EXPECT_DOUBLE_EQ(s.t.number(r5, "tp"), 9.7);
  EXPECT_NEAR(s.t.number(r5, "significant_amplitude"), 3.25 / 2, 0.005 * 3.25 / 2);
  EXPECT_EQ(s.t.text(s.find(3, 90, "long", "motion", "CoG", "Heave"), "wmo_code"), "3");
  EXPECT_EQ(s.t.text(s.find(4, 90, "long", "motion", "CoG", "Heave"), "wmo_code"), "4");
  EXPECT_NEAR(s.get(4, 90, "long", "motion", "CoG", "Heave", "significant_amplitude"), 1.0, 0.005);
}

// Velocity and acceleration statistics are those of omega_e |H| and omega_e^2 |H|: m0(v) = m2(x),
// m0(a) = m4(x) (1e-9), with forward speed 5 m/s in head and bow seas (omega_e != omega). At zero
// speed and a narrow band the significant acceleration is omega^2 times the displacement one;
// checked with a resonant heave RAO at omega_0 = 1 rad/s: ratio within 10 % of omega_0^2.
TEST(ReportStatistics, AccelerationIsOmegaESquaredTimesDisplacement) {
  const Rao resonant = [](double w, double, int k) {
    const double r = w / 1.0;
    return k == 2 ? 1.0 / std::complex<double>(1 - r * r, 2 * 0.05 * r) : 0.0;
  };
  RunConfig cfg;
  cfg.sea_states = {sea("BRET", 2.0, 7.0)};
  cfg.points = {{"bow", {4.0, 0.0, 0.0}}};
  const Stats s = run(fake_input({135.0, 180.0}, 5.0, resonant), cfg);
  for (const double h : {135.0, 180.0}) {
    const std::size_t x = s.find(1, h, "long", "motion", "CoG", "Heave");
    EXPECT_NEAR(s.get(1, h, "long", "velocity", "CoG", "Heave", "m0"), s.t.number(x, "m2"), 1e-9 * s.t.number(x, "m2"));
    EXPECT_NEAR(s.get(1, h, "long", "acceleration", "CoG", "Heave", "m0"), s.t.number(x, "m4"),
                1e-9 * s.t.number(x, "m4"));
    EXPECT_EQ(s.t.text(s.find(1, h, "long", "acceleration", "CoG", "Heave"), "unit"), "m/s^2");
    // pure heave: the point's vertical motion is the heave
    EXPECT_NEAR(s.get(1, h, "long", "acceleration", "bow", "vertical", "m0"), s.t.number(x, "m4"),
                1e-9 * s.t.number(x, "m4"));
  }
  const Stats s0 = run(fake_input({180.0}, 0.0, resonant), cfg);
  const double ratio = s0.get(1, 180, "long", "acceleration", "CoG", "Heave", "significant_amplitude") /
                       s0.get(1, 180, "long", "motion", "CoG", "Heave", "significant_amplitude");
  EXPECT_NEAR(ratio, 1.0, 0.1);
}

// Point motion x_p = X + theta x (p - CoG): heave 1 m/m and pitch 0.1 rad/m in phase cancel at
// x = +10 m (z = 1 - 0.1 * 10 = 0) and add at x = -10 m (z = 2: significant amplitude Hs);
// roll 0.1 rad/m at z = 5 m gives lateral -0.5 m/m (0.25 Hs).
TEST(ReportStatistics, PointMotionIsRigidBodyKinematics) {
  const auto in = fake_input({180.0}, 0.0, [](double, double, int k) {
    if (k == 2) return std::complex<double>(0.0, 1.0);
    if (k == 3 || k == 4) return std::complex<double>(0.0, 0.1);
    return std::complex<double>(0.0);
  });
  RunConfig cfg;
  cfg.sea_states = {sea("BRET", 2.0, 8.0)};
  cfg.points = {{"fore", {10.0, 0.0, 0.0}}, {"aft", {-10.0, 0.0, 0.0}}, {"mast", {0.0, 0.0, 5.0}}};
  const Stats s = run(in, cfg);
  EXPECT_NEAR(s.get(1, 180, "long", "motion", "fore", "vertical", "significant_amplitude"), 0.0, 1e-9);
  EXPECT_NEAR(s.get(1, 180, "long", "motion", "aft", "vertical", "significant_amplitude"), 2.0, 0.005 * 2.0);
  EXPECT_NEAR(s.get(1, 180, "long", "motion", "mast", "lateral", "significant_amplitude"), 0.5, 0.005 * 0.5);
  EXPECT_NEAR(s.get(1, 180, "long", "motion", "mast", "vertical", "significant_amplitude"), 1.0, 0.005);
}

// Short-crested cos^2 spreading (s = 1, D = (2/pi) cos^2) with |H_heave|^2 = cos^2(beta) at zero
// speed: m0 / m0(unit RAO) = (2/pi) int cos^2(u) cos^2(beta0 + u) du = 1/4 about beta0 = 90 deg and
// 3/4 about 0 deg. Headings 0..180 deg every 10 deg only: the 0 deg case needs the mirrored
// headings -beta of the symmetric hull. Tolerance 2 %: |H|^2 is interpolated linearly in heading
// between the 10 deg steps (an O(h^2) error; measured +1.3 % about 90 deg).
TEST(ReportStatistics, ShortCrestedCosSquaredSpreading) {
  std::vector<double> headings;
  for (int h = 0; h <= 180; h += 10) headings.push_back(h);
  const auto in = fake_input(headings, 0.0, [](double, double h, int k) {
    if (k == 2) return std::complex<double>(std::abs(std::cos(h / kDeg)), 0.0);
    if (k == 0) return std::complex<double>(1.0, 0.0);  // heading-independent
    return std::complex<double>(0.0);
  });
  RunConfig cfg;
  cfg.sea_states = {sea("BRET", 2.0, 8.0)};
  cfg.spreading_s = 1.0;
  const auto tables = seabem::app::compute_statistics(cfg, in);
  ASSERT_TRUE(tables.has_value());
  EXPECT_TRUE(tables->mirrored);
  const Stats s = as_stats(tables->statistics.table());
  const double unit_m0 = s.get(1, 90, "long", "motion", "CoG", "Surge", "m0");
  EXPECT_NEAR(s.get(1, 90, "short", "motion", "CoG", "Surge", "m0"), unit_m0, 1e-9 * unit_m0);
  EXPECT_NEAR(s.get(1, 90, "short", "motion", "CoG", "Heave", "m0") / unit_m0, 0.25, 0.02 * 0.25);
  EXPECT_NEAR(s.get(1, 0, "short", "motion", "CoG", "Heave", "m0") / unit_m0, 0.75, 0.02 * 0.75);
  EXPECT_NEAR(s.get(1, 180, "short", "motion", "CoG", "Heave", "m0") / unit_m0, 0.75, 0.02 * 0.75);
  // long-crested: |cos|^2 at the heading itself
  EXPECT_NEAR(s.get(1, 60, "long", "motion", "CoG", "Heave", "m0") / unit_m0, 0.25, 1e-9);
}

// Headings 90..180 only on an asymmetric hull: no mirrors, so the short-crested rows whose spreading
// reaches beyond the solved headings are omitted with a warning, not computed from a wrong
// interpolation.
TEST(ReportStatistics, ShortCrestedNeedsHeadingsAroundTheCircle) {
  const auto in = fake_input(
      {90.0, 120.0, 150.0, 180.0}, 0.0, [](double, double, int k) { return k == 2 ? 1.0 : 0.0; }, /*cog_y=*/0.5);
  RunConfig cfg;
  cfg.sea_states = {sea("BRET", 2.0, 8.0)};
  cfg.spreading_s = 2.0;
  const auto tables = seabem::app::compute_statistics(cfg, in);
  ASSERT_TRUE(tables.has_value());
  EXPECT_FALSE(tables->mirrored);
  ASSERT_FALSE(tables->warnings.empty());
  EXPECT_NE(tables->warnings.front().find("short-crested statistics not computed"), std::string::npos)
      << tables->warnings.front();
  const Stats s = as_stats(tables->statistics.table());
  EXPECT_THROW(s.find(1, 180, "short", "motion", "CoG", "Heave"), std::runtime_error);
  EXPECT_NO_THROW(s.find(1, 180, "long", "motion", "CoG", "Heave"));
}

// Through the files (the reader of `seabem report --deck`): rao.csv, hydrostatics.json and loads.csv
// (the loads module's loads_csv() columns, quoted names): a constant vertical shear RAO of 1000 N/m
// gives the significant load 1000 Hs/2 N (0.5 %); moments are reported in N m.
TEST(ReportStatistics, LoadComponentsFromLoadsCsv) {
  const TempDir dir_loads("loads");
  const auto& d = dir_loads.path;
  write_fake_run(d, {180.0}, 0.0, [](double, double, int k) { return k == 2 ? 1.0 : 0.0; });
  std::ofstream f(d / "loads.csv");
  f << "# seabem sectional loads\nomega,heading_deg,cut,kind,position,component,re,im,abs,phase_deg\n";
  for (int i = 0; i < 240; ++i) {
    const double w = 0.05 + 0.025 * i;
    for (const char* cut : {"x=2", "x=5"}) {
      f << w << ",180,\"" << cut << "\",transverse,2,\"vertical shear force\",0,1000,1000,90\n";
      f << w << ",180,\"" << cut << "\",transverse,2,\"vertical bending moment\",3000,0,3000,0\n";
    }
  }
  f.close();
  RunConfig cfg;
  cfg.sea_states = {sea("BRET", 2.0, 8.0)};
  const Stats s = run_from_files(d, cfg);
  const std::size_t q = s.find(1, 180, "long", "load", "x=5", "vertical shear force");
  EXPECT_NEAR(s.t.number(q, "significant_amplitude"), 1000.0, 0.005 * 1000.0);
  EXPECT_EQ(s.t.text(q, "unit"), "N");
  const std::size_t m = s.find(1, 180, "long", "load", "x=2", "vertical bending moment");
  EXPECT_NEAR(s.t.number(m, "significant_amplitude"), 3000.0, 0.005 * 3000.0);
  EXPECT_EQ(s.t.text(m, "unit"), "N m");
}

TEST(ReportStatistics, MissingRunFilesAreClearErrors) {
  const TempDir dir_missing("missing");
  const auto& d = dir_missing.path;
  EXPECT_THROW(seabem::app::statistics_input(seabem::io::read_run_folder(d)), seabem::Error);  // no hydrostatics.json
  std::ofstream(d / "hydrostatics.json")
      << R"({"bodies": [{"name": "body", "cog": [0, 0, 0], "centre_of_buoyancy": [0, 0, -0.5]}]})";
  try {
    seabem::app::statistics_input(seabem::io::read_run_folder(d));
    ADD_FAILURE() << "no error without rao.csv";
  } catch (const seabem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rao.csv"), std::string::npos) << e.what();
  }
  RunConfig cfg;  // no SEAS card: nothing to do, and no stale file left
  std::ofstream(d / "statistics.csv") << "stale\n";
  EXPECT_FALSE(seabem::app::compute_statistics(cfg, fake_input({180.0}, 0.0, [](double, double, int) { return 1.0; })));
  seabem::app::write_statistics(std::nullopt, d);
  EXPECT_FALSE(std::filesystem::exists(d / "statistics.csv"));
}

// The reader of a run folder gives the statistics of the same results in memory: a fake rao.csv
// (descending frequencies, 17 digits) against the same RAOs handed over in memory, every number of
// statistics.csv within 1e-9 relative.
TEST(ReportStatistics, RunFolderReaderAgreesWithTheInMemoryInput) {
  const TempDir dir("reader");
  const Rao rao = [](double w, double h, int k) {
    return std::complex<double>(std::cos(w + k), std::sin(0.01 * h * w)) / (1.0 + w);
  };
  write_fake_run(dir.path, {150.0, 180.0}, 2.0, rao);
  RunConfig cfg;
  cfg.sea_states = {sea("JONS", 2.0, 8.0), sea("ITTC", 1.0, 6.0)};
  cfg.points = {{"bow", {4.0, 1.0, 2.0}}};
  const Stats a = run(fake_input({150.0, 180.0}, 2.0, rao), cfg), b = run_from_files(dir.path, cfg);
  ASSERT_EQ(a.t.rows.size(), b.t.rows.size());
  for (std::size_t r = 0; r < a.t.rows.size(); ++r)
    for (const std::string c : {"m0", "m2", "significant_amplitude", "most_probable_maximum"}) {
      const double x = a.t.number(r, c), y = b.t.number(r, c);
      EXPECT_NEAR(x, y, 1e-9 * std::max(1e-300, std::abs(x))) << "row " << r << " " << c;
    }
}

// The natural periods of summary.json are repeated in statistics.csv's header: T_n = 2 pi / omega_n
// (omega_n = 2 rad/s -> 3.14159 s to the 6 digits written), DOFs without restoring (null) left out,
// the condition stated; a folder without summary.json gives no such line.
TEST(ReportStatistics, NaturalPeriodsOfTheSummaryInTheHeader) {
  RunConfig cfg;
  cfg.sea_states = {sea("BRET", 2.0, 8.0)};
  auto in = fake_input({180.0}, 0.0, [](double, double, int k) { return k == 2 ? 1.0 : 0.0; });
  const auto header_of = [&](const StatisticsInput& x) {
    const auto t = seabem::app::compute_statistics(cfg, x);
    return t ? t->statistics.table().header : std::vector<std::string>{};
  };
  const auto count = [](const std::vector<std::string>& h, const std::string& s) {
    return std::count_if(h.begin(), h.end(), [&](const std::string& l) { return l.find(s) != std::string::npos; });
  };
  EXPECT_EQ(count(header_of(in), "natural period"), 0);
  seabem::app::add_natural_periods(in, nlohmann::json(nullptr));
  EXPECT_EQ(count(header_of(in), "natural period"), 0);
  const auto summary = nlohmann::json::parse(R"({"dofs": [{"dof": "Surge", "natural_frequency": null},
      {"dof": "Heave", "natural_frequency": 2.0}], "natural_period_condition": "undamped, zero speed"})");
  seabem::app::add_natural_periods(in, summary);
  const auto h = header_of(in);
  EXPECT_EQ(count(h, "natural period Heave: T_n = 3.14159 s (omega_n = 2 rad/s)"), 1);
  EXPECT_EQ(count(h, "natural period Surge"), 0);
  EXPECT_EQ(count(h, "undamped; zero speed"), 1);  // statistics.csv's header writes ';' for ','
}

}  // namespace
