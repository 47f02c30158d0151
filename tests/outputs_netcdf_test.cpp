// SPDX-License-Identifier: GPL-3.0-or-later
// Capytaine-style NetCDF: written, then read back with the netCDF C API. Names, dimension order
// and index convention as Capytaine's assemble_dataset + separate_complex_values
// (capytaine/io/xarray.py): added_mass(omega, radiating_dof, influenced_dof) holds A_ij at
// [w][j][i]; complex arrays carry a LEADING 'complex' dimension (re, im). Values exact (doubles).
#include <gtest/gtest.h>
#include <netcdf.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "outputs_test_support.hpp"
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
  std::string attribute(const char* name) const {
    std::size_t len = 0;
    if (nc_inq_attlen(id, NC_GLOBAL, name, &len) != NC_NOERR) return "";
    std::string s(len, ' ');
    nc_get_att_text(id, NC_GLOBAL, name, s.data());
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
  const std::string script = (fs::path(SEABEM_SOURCE_DIR) / "tests" / "outputs_netcdf_check.py").string();
  // Debian's interpreter first (python3-netcdf4 installs there; a pyenv python3 may shadow it).
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " '" + script + "' '" + p.string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_NE(status, -1);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 77 || code == 127) GTEST_SKIP() << "python3 with netCDF4 not available (Debian python3-netcdf4)";
  EXPECT_EQ(code, 0) << cmd;
}
