// SPDX-License-Identifier: GPL-3.0-or-later
// Capytaine-style NetCDF: written, then read back with the netCDF C API. Names, dimension order
// and index convention as Capytaine's assemble_dataset + separate_complex_values
// (capytaine/io/xarray.py): added_mass(omega, radiating_dof, influenced_dof) holds A_ij at
// [w][j][i]; complex arrays carry a LEADING 'complex' dimension (re, im). At forward speed (speed
// pairs) added_mass(omega, wave_direction, radiating_dof, influenced_dof) holds A_ij of the pair
// at [w][h][j][i], with encounter_omega(omega, wave_direction). Values exact (doubles).
#include <gtest/gtest.h>
#include <netcdf.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <numbers>

#include "outputs_test_support.hpp"
#include "seabem/error.hpp"
#include "seabem/io/netcdf.hpp"

namespace fs = std::filesystem;
using namespace seabem;

namespace {

struct Nc {
  int id = -1;
  explicit Nc(const fs::path& p) { EXPECT_EQ(nc_open(p.c_str(), NC_NOWRITE, &id), NC_NOERR); }
  ~Nc() { nc_close(id); }
  int var(const char* name) const {
    int v = -1;
    EXPECT_EQ(nc_inq_varid(id, name, &v), NC_NOERR) << "no variable " << name;
    return v;
  }
  std::vector<std::string> dims(const char* name) const {
    const int v = var(name);
    int nd = 0;
    nc_inq_varndims(id, v, &nd);
    std::vector<int> d(static_cast<std::size_t>(nd));
    nc_inq_vardimid(id, v, d.data());
    std::vector<std::string> out;
    for (int k : d) {
      char buf[NC_MAX_NAME + 1];
      nc_inq_dimname(id, k, buf);
      out.push_back(buf);
    }
    return out;
  }
  std::size_t dim_length(const char* name) const {
    int d;
    EXPECT_EQ(nc_inq_dimid(id, name, &d), NC_NOERR) << name;
    std::size_t n = 0;
    nc_inq_dimlen(id, d, &n);
    return n;
  }
  std::vector<double> doubles(const char* name) const {
    const int v = var(name);
    int nd = 0;
    nc_inq_varndims(id, v, &nd);
    std::vector<int> d(static_cast<std::size_t>(nd));
    nc_inq_vardimid(id, v, d.data());
    std::size_t total = 1;
    for (int k : d) {
      std::size_t n;
      nc_inq_dimlen(id, k, &n);
      total *= n;
    }
    std::vector<double> x(total);
    EXPECT_EQ(nc_get_var_double(id, v, x.data()), NC_NOERR);
    return x;
  }
  std::vector<std::string> strings(const char* name, std::size_t n) const {
    std::vector<char*> p(n);
    EXPECT_EQ(nc_get_var_string(id, var(name), p.data()), NC_NOERR);
    std::vector<std::string> out(p.begin(), p.end());
    nc_free_string(n, p.data());
    return out;
  }
  bool has_var(const char* name) const {
    int v = -1;
    return nc_inq_varid(id, name, &v) == NC_NOERR;
  }
  /// A text attribute of a variable (or global: variable nullptr); "" when absent.
  std::string attribute(const char* name, const char* variable = nullptr) const {
    const int v = variable ? var(variable) : NC_GLOBAL;
    std::size_t len = 0;
    if (nc_inq_attlen(id, v, name, &len) != NC_NOERR) return "";
    std::string s(len, ' ');
    nc_get_att_text(id, v, name, s.data());
    return s;
  }
};

fs::path write(const io::HydroDatabase& db, const char* name) {
  // One folder per test: ctest runs the tests of this file in parallel processes, and the
  // "no temporary file left" check must not see another test's file being written.
  const fs::path dir = fs::temp_directory_path() / "seabem_outputs_netcdf" /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(dir);
  const fs::path p = dir / name;
  io::write_netcdf(db, p);
  return p;
}

// A forward-speed database as the panel method's run fills it: two wave frequencies (not sorted),
// head and following seas, U = 10 m/s. Pair (f, h) has omega_e = omega - k U cos(beta) and
// A(i, j) = 1000 (f + 1) + 100 h + 10 i + j, B(i, j) = 50000 + A(i, j) + 0.5 i; pair (f = 1, h = 1)
// is left out (ok == false, NaN force rows). results[f] carry NaN placeholders for A and B (never
// written); the zero-speed limits are given but must not be written at speed.
constexpr double kSpeed = 10.0;
constexpr double kSpeedOmegas[2] = {1.2, 0.6};
constexpr double kSpeedHeadings[2] = {180.0, 0.0};

double speed_encounter(std::size_t f, std::size_t h) {
  const double w = kSpeedOmegas[f], k = w * w / 9.81;
  return w - k * kSpeed * std::cos(kSpeedHeadings[h] * std::numbers::pi / 180.0);
}
double speed_added_mass(std::size_t f, std::size_t h, std::size_t i, std::size_t j) {
  return 1000.0 * static_cast<double>(f + 1) + 100.0 * static_cast<double>(h) + 10.0 * static_cast<double>(i) +
         static_cast<double>(j);
}
double speed_damping(std::size_t f, std::size_t h, std::size_t i, std::size_t j) {
  return 5.0e4 + speed_added_mass(f, h, i, j) + 0.5 * static_cast<double>(i);
}

io::HydroDatabase speed_database() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  io::HydroDatabase db;
  db.title = "speed";
  db.body_names = {"barge"};
  db.headings_deg = {kSpeedHeadings[0], kSpeedHeadings[1]};
  db.forward_speed = kSpeed;
  for (std::size_t f = 0; f < 2; ++f) {
    solver::FrequencyResult r;
    r.ok = true;
    r.omega = kSpeedOmegas[f];
    r.wavenumber = r.omega * r.omega / 9.81;
    r.added_mass = r.damping = Eigen::MatrixXd::Constant(6, 6, nan);
    r.froude_krylov.resize(2, 6);
    r.diffraction.resize(2, 6);
    for (int h = 0; h < 2; ++h)
      for (int i = 0; i < 6; ++i) {
        r.froude_krylov(h, i) = {100.0 * static_cast<double>(f + 1) + 10.0 * h + i, -1.0 - i};
        r.diffraction(h, i) = {-3.0 * h, 20.0 * static_cast<double>(f) + i};
      }
    r.excitation = r.froude_krylov + r.diffraction;
    db.results.push_back(r);
    db.raos.push_back(Eigen::MatrixXcd::Constant(2, 6, {0.5, -0.25}));
    for (std::size_t h = 0; h < 2; ++h) {
      io::HydroDatabase::SpeedPair p;
      p.encounter_omega = speed_encounter(f, h);
      p.ok = !(f == 1 && h == 1);
      p.added_mass.resize(6, 6);
      p.damping.resize(6, 6);
      for (std::size_t i = 0; i < 6; ++i)
        for (std::size_t j = 0; j < 6; ++j) {
          p.added_mass(static_cast<int>(i), static_cast<int>(j)) = speed_added_mass(f, h, i, j);
          p.damping(static_cast<int>(i), static_cast<int>(j)) = speed_damping(f, h, i, j);
        }
      db.speed_pairs.push_back(p);
    }
  }
  db.results[1].froude_krylov.row(1).setConstant(nan);
  db.results[1].diffraction.row(1).setConstant(nan);
  db.results[1].excitation.row(1).setConstant(nan);
  solver::FrequencyResult limit;
  limit.ok = true;
  limit.added_mass = Eigen::MatrixXd::Constant(6, 6, 7.0);
  db.zero_frequency = db.infinite_frequency = limit;
  db.hydrostatic_stiffness = Eigen::MatrixXd::Identity(6, 6);
  return db;
}

/// Runs tests/outputs_netcdf_check.py with the given arguments; its exit code (77 / 127: skip).
int python_check(const std::string& args) {
  const std::string script = (fs::path(SEABEM_SOURCE_DIR) / "tests" / "outputs_netcdf_check.py").string();
  // Debian's interpreter first (python3-netcdf4 installs there; a pyenv python3 may shadow it).
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + script + "' " + args;
  const int status = std::system(cmd.c_str());
  EXPECT_NE(status, -1) << cmd;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(OutputsNetcdf, CapytaineNamesAndDimensionOrder) {
  const auto p = write(test::synthetic_database(), "names.nc");
  Nc f(p);
  using V = std::vector<std::string>;
  EXPECT_EQ(f.dims("added_mass"), (V{"omega", "radiating_dof", "influenced_dof"}));
  EXPECT_EQ(f.dims("radiation_damping"), (V{"omega", "radiating_dof", "influenced_dof"}));
  for (const char* v : {"excitation_force", "Froude_Krylov_force", "diffraction_force"})
    EXPECT_EQ(f.dims(v), (V{"complex", "omega", "wave_direction", "influenced_dof"})) << v;
  EXPECT_EQ(f.dims("RAO"), (V{"complex", "omega", "wave_direction", "radiating_dof"}));
  EXPECT_EQ(f.dims("hydrostatic_stiffness"), (V{"influenced_dof", "radiating_dof"}));
  EXPECT_EQ(f.dims("inertia_matrix"), (V{"influenced_dof", "radiating_dof"}));
  for (const char* v : {"period", "wavenumber", "wavelength"}) EXPECT_EQ(f.dims(v), (V{"omega"})) << v;
  for (const char* v : {"rho", "g", "water_depth", "forward_speed", "body_name"}) EXPECT_TRUE(f.dims(v).empty()) << v;
  EXPECT_EQ(f.dim_length("omega"), 5u);  // 0, three regular, inf
  EXPECT_EQ(f.dim_length("wave_direction"), 3u);
  EXPECT_EQ(f.dim_length("radiating_dof"), 12u);
  EXPECT_EQ(f.dim_length("complex"), 2u);
  EXPECT_EQ(f.strings("complex", 2), (V{"re", "im"}));
  const auto dofs = f.strings("radiating_dof", 12);
  EXPECT_EQ(dofs[0], "hull_a__Surge");
  EXPECT_EQ(dofs[11], "hull_b__Yaw");
  EXPECT_EQ(f.strings("influenced_dof", 12), dofs);
  EXPECT_EQ(f.strings("body_name", 1)[0], "hull_a+hull_b");
  EXPECT_NE(f.attribute("time_convention").find("exp(-i omega t)"), std::string::npos);
  EXPECT_FALSE(f.attribute("phase_reference").empty());
  EXPECT_FALSE(f.has_var("encounter_omega"));  // zero speed
  EXPECT_FALSE(f.has_var("encounter_wave_direction"));
}

TEST(OutputsNetcdf, ValuesRoundTripExactly) {
  const auto db = test::synthetic_database();
  const auto p = write(db, "values.nc");
  Nc f(p);
  const std::size_t n = 12, nh = 3, nw = 5;
  // omega ascending with the limits at both ends; period, wavenumber, wavelength consistent.
  const auto om = f.doubles("omega");
  ASSERT_EQ(om.size(), nw);
  EXPECT_EQ(om[0], 0.0);
  EXPECT_EQ(om[1], 0.5);
  EXPECT_EQ(om[2], 1.0);
  EXPECT_EQ(om[3], 1.5);
  EXPECT_TRUE(std::isinf(om[4]));
  const auto per = f.doubles("period");
  EXPECT_TRUE(std::isinf(per[0]));
  EXPECT_DOUBLE_EQ(per[1], 2 * std::numbers::pi / 0.5);
  EXPECT_EQ(per[4], 0.0);
  const auto k = f.doubles("wavenumber");
  EXPECT_DOUBLE_EQ(k[1], db.results[1].wavenumber);
  EXPECT_DOUBLE_EQ(f.doubles("wavelength")[1], 2 * std::numbers::pi / db.results[1].wavenumber);
  const auto dirs = f.doubles("wave_direction");
  EXPECT_DOUBLE_EQ(dirs[0], std::numbers::pi);
  EXPECT_DOUBLE_EQ(dirs[1], 0.75 * std::numbers::pi);
  EXPECT_EQ(f.doubles("rho")[0], 1025.0);
  EXPECT_EQ(f.doubles("water_depth")[0], 40.0);

  // Radiation, stored [w][j][i] = A(i, j); omega index 1 is db.results[1] (omega 0.5).
  const auto A = f.doubles("added_mass");
  const auto B = f.doubles("radiation_damping");
  const auto& r = db.results[1];
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t at = (1 * n + j) * n + i;
      EXPECT_EQ(A[at], r.added_mass(static_cast<int>(i), static_cast<int>(j)));
      EXPECT_EQ(B[at], r.damping(static_cast<int>(i), static_cast<int>(j)));
    }
  EXPECT_EQ(A[(0 * n + 4) * n + 2], db.zero_frequency->added_mass(2, 4));
  EXPECT_EQ(A[(4 * n + 4) * n + 2], db.infinite_frequency->added_mass(2, 4));
  EXPECT_EQ(B[(4 * n + 4) * n + 2], 0.0);

  // Forces: complex leading; the limits hold NaN.
  const auto X = f.doubles("excitation_force");
  ASSERT_EQ(X.size(), 2 * nw * nh * n);
  const std::size_t half = nw * nh * n;
  const auto& r15 = db.results[0];  // omega 1.5 -> index 3
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = (3 * nh + h) * n + i;
      EXPECT_EQ(X[at], r15.excitation(static_cast<int>(h), static_cast<int>(i)).real());
      EXPECT_EQ(X[half + at], r15.excitation(static_cast<int>(h), static_cast<int>(i)).imag());
    }
  EXPECT_TRUE(std::isnan(X[0]));
  const auto FK = f.doubles("Froude_Krylov_force");
  EXPECT_EQ(FK[half + (2 * nh + 1) * n + 7], db.results[2].froude_krylov(1, 7).imag());
  const auto D = f.doubles("diffraction_force");
  EXPECT_EQ(D[(2 * nh + 2) * n + 5], db.results[2].diffraction(2, 5).real());
  const auto R = f.doubles("RAO");
  EXPECT_EQ(R[half + (1 * nh + 2) * n + 9], db.raos[1](2, 9).imag());
  const auto C = f.doubles("hydrostatic_stiffness");
  EXPECT_EQ(C[3 * n + 8], db.hydrostatic_stiffness(3, 8));
  const auto M = f.doubles("inertia_matrix");
  EXPECT_EQ(M[5 * n + 1], db.mass_matrix(5, 1));
}

TEST(OutputsNetcdf, FailedFrequencyIsNanAndNoTemporaryLeft) {
  const auto db = test::synthetic_database(true);  // omega = 1.0 failed
  const auto p = write(db, "failed.nc");
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  Nc f(p);
  const auto A = f.doubles("added_mass");
  const std::size_t n = 12;
  EXPECT_TRUE(std::isnan(A[(2 * n + 0) * n + 0]));  // omega index 2 = 1.0
  EXPECT_FALSE(std::isnan(A[(1 * n + 0) * n + 0]));
}

TEST(OutputsNetcdf, UnwritablePathThrows) {
  auto db = test::synthetic_database();
  EXPECT_THROW(io::write_netcdf(db, "/proc/seabem_cannot_write_here/x.nc"), std::exception);
}

// Cross-check with an independent reader: netCDF4-python (Debian python3-netcdf4, the library
// under xarray's default engine) opens the file and checks names, dimension order and the
// A_ij index convention (tests/outputs_netcdf_check.py). Skips when python3 or netCDF4 is absent.
TEST(OutputsNetcdf, PythonReaderSeesCapytaineLayout) {
  io::HydroDatabase db;
  db.body_names = {"barge"};
  db.headings_deg = {180.0};
  solver::FrequencyResult r;
  r.ok = true;
  r.omega = 0.5;
  r.wavenumber = 0.5 * 0.5 / 9.81;
  r.added_mass = Eigen::MatrixXd::Zero(6, 6);
  r.damping = Eigen::MatrixXd::Zero(6, 6);
  r.added_mass(0, 1) = 1.0;  // force on surge due to sway motion
  r.added_mass(1, 0) = 2.0;
  r.excitation = Eigen::MatrixXcd::Zero(1, 6);
  r.excitation(0, 2) = std::complex<double>(3, -4);
  r.froude_krylov = r.diffraction = r.excitation;
  db.results.push_back(r);
  db.raos.push_back(Eigen::MatrixXcd::Zero(1, 6));
  db.hydrostatic_stiffness = Eigen::MatrixXd::Identity(6, 6);
  const auto p = write(db, "python.nc");
  const int code = python_check("'" + p.string() + "'");
  if (code == 77 || code == 127) GTEST_SKIP() << "python3 with netCDF4 not available (Debian python3-netcdf4)";
  EXPECT_EQ(code, 0);
}

TEST(OutputsNetcdf, SpeedPairsLayoutAndDimensions) {
  const auto p = write(speed_database(), "speed_layout.nc");
  Nc f(p);
  using V = std::vector<std::string>;
  for (const char* v : {"added_mass", "radiation_damping"})
    EXPECT_EQ(f.dims(v), (V{"omega", "wave_direction", "radiating_dof", "influenced_dof"})) << v;
  for (const char* v : {"encounter_omega", "encounter_wave_direction"})
    EXPECT_EQ(f.dims(v), (V{"omega", "wave_direction"})) << v;
  for (const char* v : {"excitation_force", "Froude_Krylov_force", "diffraction_force"})
    EXPECT_EQ(f.dims(v), (V{"complex", "omega", "wave_direction", "influenced_dof"})) << v;
  EXPECT_EQ(f.dims("RAO"), (V{"complex", "omega", "wave_direction", "radiating_dof"}));
  EXPECT_TRUE(f.dims("forward_speed").empty());
  EXPECT_EQ(f.doubles("forward_speed")[0], kSpeed);
  // The zero-speed limits are not on the omega axis at speed.
  EXPECT_EQ(f.dim_length("omega"), 2u);
  EXPECT_EQ(f.doubles("omega"), (std::vector<double>{0.6, 1.2}));
  EXPECT_EQ(f.dim_length("wave_direction"), 2u);
  EXPECT_EQ(f.doubles("added_mass").size(), 2u * 2 * 6 * 6);
  EXPECT_EQ(f.doubles("encounter_omega").size(), 4u);
  const std::string sign = f.attribute("sign_convention", "encounter_omega");
  EXPECT_NE(sign.find("omega_e = omega - k U cos(beta)"), std::string::npos) << sign;
  EXPECT_NE(sign.find("negative when the ship overtakes the waves"), std::string::npos) << sign;
  EXPECT_NE(sign.find("exp(-i omega_e t)"), std::string::npos) << sign;
  EXPECT_EQ(f.attribute("units", "encounter_omega"), "rad/s");
  const std::string coords = f.attribute("coordinates", "added_mass");
  EXPECT_NE(coords.find("encounter_omega"), std::string::npos) << coords;
  EXPECT_NE(f.attribute("index_convention").find("[omega][wave_direction][radiating_dof j]"), std::string::npos);
  EXPECT_NE(f.attribute("time_convention").find("exp(-i omega_e t)"), std::string::npos);
}

TEST(OutputsNetcdf, SpeedPairsValuesPerHeading) {
  const auto db = speed_database();
  const auto p = write(db, "speed_values.nc");
  Nc f(p);
  const std::size_t n = 6, nh = 2;
  const std::size_t result_of[2] = {1, 0};  // omega index 0 = 0.6 = results[1], 1 = 1.2 = results[0]
  const auto A = f.doubles("added_mass");
  const auto B = f.doubles("radiation_damping");
  auto at = [&](std::size_t a, std::size_t h, std::size_t j, std::size_t i) { return ((a * nh + h) * n + j) * n + i; };
  // Known entries: [omega 0.6][head seas][radiating Sway][influenced Surge] = A_01 of pair (f 1, h 0).
  EXPECT_EQ(A[at(0, 0, 1, 0)], 2001.0);
  EXPECT_EQ(A[at(0, 0, 0, 1)], 2010.0);
  EXPECT_EQ(A[at(1, 1, 4, 2)], 1124.0);  // omega 1.2 (f 0), following seas, A_24
  EXPECT_EQ(B[at(1, 1, 4, 2)], 51125.0);
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t h = 0; h < nh; ++h)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t r = result_of[a];
          if (r == 1 && h == 1) {  // the pair left out
            EXPECT_TRUE(std::isnan(A[at(a, h, j, i)]));
            EXPECT_TRUE(std::isnan(B[at(a, h, j, i)]));
          } else {
            EXPECT_EQ(A[at(a, h, j, i)], speed_added_mass(r, h, i, j)) << a << h << j << i;
            EXPECT_EQ(B[at(a, h, j, i)], speed_damping(r, h, i, j)) << a << h << j << i;
          }
        }
  const auto we = f.doubles("encounter_omega");
  const auto be = f.doubles("encounter_wave_direction");
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t h = 0; h < nh; ++h) EXPECT_EQ(we[a * nh + h], speed_encounter(result_of[a], h)) << a << h;
  EXPECT_NEAR(we[1 * nh + 1], 1.2 - 1.44 / 9.81 * 10.0, 1e-12);  // overtaking: negative
  EXPECT_LT(we[1 * nh + 1], 0.0);
  EXPECT_NEAR(we[0 * nh + 0], 0.6 + 0.36 / 9.81 * 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(be[0 * nh + 0], std::numbers::pi);
  EXPECT_DOUBLE_EQ(be[0 * nh + 1], 0.0);               // omega_e > 0: the wave direction
  EXPECT_DOUBLE_EQ(be[1 * nh + 1], std::numbers::pi);  // omega_e < 0: turned by pi
  // Forces as at zero speed: [complex][omega][heading][dof]; the pair left out is NaN.
  const auto X = f.doubles("excitation_force");
  const std::size_t half = 2 * nh * n;
  EXPECT_EQ(X[(1 * nh + 1) * n + 3], db.results[0].excitation(1, 3).real());
  EXPECT_EQ(X[half + (0 * nh + 0) * n + 5], db.results[1].excitation(0, 5).imag());
  EXPECT_EQ(X[half + (0 * nh + 0) * n + 5], 19.0);  // Im: Froude-Krylov -1 - i, diffraction 20 f + i (f 1, i 5)
  EXPECT_TRUE(std::isnan(X[(0 * nh + 1) * n + 0]));
}

TEST(OutputsNetcdf, SpeedPairsOfWrongCountThrow) {
  auto db = speed_database();
  db.speed_pairs.pop_back();
  EXPECT_THROW(io::write_netcdf(db, fs::temp_directory_path() / "seabem_outputs_netcdf_bad_speed.nc"), Error);
}

// The forward-speed file through netCDF4-python and xarray (tests/outputs_netcdf_check.py --speed):
// ds.added_mass.sel(omega, wave_direction, radiating_dof, influenced_dof) and encounter_omega.
TEST(OutputsNetcdf, PythonReaderSeesSpeedLayout) {
  const auto p = write(speed_database(), "python_speed.nc");
  const int code = python_check("--speed '" + p.string() + "'");
  if (code == 77 || code == 127) GTEST_SKIP() << "python3 with netCDF4 not available (Debian python3-netcdf4)";
  EXPECT_EQ(code, 0);
}
