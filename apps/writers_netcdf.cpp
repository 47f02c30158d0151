// SPDX-License-Identifier: GPL-3.0-or-later
#include "writers_netcdf.hpp"

#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "seabem/error.hpp"

namespace seabem::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void check(int status, const std::string& what, const std::filesystem::path& path) {
  if (status != NC_NOERR)
    throw Error("seabem: NetCDF " + what + " failed for " + path.string() + ": " + nc_strerror(status));
}

/// One frequency of the omega dimension: the result it comes from (or a limit), in write order.
struct OmegaEntry {
  double omega = 0;
  double wavenumber = 0;
  const solver::FrequencyResult* result = nullptr;  ///< regular result (ok or not) or limit
  int result_index = -1;                            ///< index into db.results (for RAOs), -1 for a limit
  bool limit = false;
};

class File {
 public:
  File(const std::filesystem::path& path, const std::filesystem::path& shown) : shown_(shown) {
    check(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &id_), "create", shown_);
  }
  ~File() {
    if (open_) nc_close(id_);
  }
  void close() {
    open_ = false;
    check(nc_close(id_), "close", shown_);
  }
  int dim(const char* name, std::size_t n) {
    int d;
    check(nc_def_dim(id_, name, n, &d), std::string("define dimension ") + name, shown_);
    return d;
  }
  int var(const char* name, nc_type type, std::vector<int> dims) {
    int v;
    check(nc_def_var(id_, name, type, static_cast<int>(dims.size()), dims.data(), &v),
          std::string("define variable ") + name, shown_);
    return v;
  }
  void text_attribute(int var, const char* name, const std::string& value) {
    check(nc_put_att_text(id_, var, name, value.size(), value.c_str()), std::string("attribute ") + name, shown_);
  }
  void enddef() { check(nc_enddef(id_), "enddef", shown_); }
  void put(int var, const std::vector<double>& values) {
    check(nc_put_var_double(id_, var, values.data()), "write", shown_);
  }
  void put(int var, double value) { check(nc_put_var_double(id_, var, &value), "write", shown_); }
  void put_strings(int var, const std::vector<std::string>& values) {
    std::vector<const char*> p;
    for (const auto& s : values) p.push_back(s.c_str());
    check(nc_put_var_string(id_, var, p.data()), "write strings", shown_);
  }

 private:
  int id_ = -1;
  bool open_ = true;
  std::filesystem::path shown_;
};

void write_file(const HydroDatabase& db, const std::filesystem::path& tmp, const std::filesystem::path& path) {
  const int n = db.dof_count();
  const std::size_t nh = db.headings_deg.size();
  SEABEM_REQUIRE(n > 0, "HydroDatabase: no body");

  // ---- the omega axis, ascending as Capytaine's (pandas sorts the index): 0, regular..., inf
  std::vector<OmegaEntry> w;
  if (db.zero_frequency) w.push_back({0.0, 0.0, &*db.zero_frequency, -1, true});
  std::vector<OmegaEntry> regular;
  for (std::size_t k = 0; k < db.results.size(); ++k)
    regular.push_back({db.results[k].omega, db.results[k].wavenumber, &db.results[k], static_cast<int>(k), false});
  std::stable_sort(regular.begin(), regular.end(),
                   [](const OmegaEntry& a, const OmegaEntry& b) { return a.omega < b.omega; });
  w.insert(w.end(), regular.begin(), regular.end());
  if (db.infinite_frequency) w.push_back({kInf, kInf, &*db.infinite_frequency, -1, true});
  const std::size_t nw = w.size();

  for (const auto& e : w) {
    if (!e.result->ok && !e.limit) continue;
    SEABEM_REQUIRE(e.result->added_mass.rows() == n && e.result->added_mass.cols() == n,
                   "HydroDatabase: added mass is not 6Nb x 6Nb");
    if (!e.limit)
      for (const Eigen::MatrixXcd* f : {&e.result->excitation, &e.result->froude_krylov, &e.result->diffraction})
        SEABEM_REQUIRE(f->size() == 0 || (f->rows() == static_cast<Eigen::Index>(nh) && f->cols() == n),
                       "HydroDatabase: force array is not n_headings x 6Nb");
  }

  File f(tmp, path);
  const int d_omega = f.dim("omega", nw);
  const int d_dir = f.dim("wave_direction", nh);
  const int d_rad = f.dim("radiating_dof", static_cast<std::size_t>(n));
  const int d_inf = f.dim("influenced_dof", static_cast<std::size_t>(n));
  const int d_cplx = f.dim("complex", 2);

  auto unit = [&](int v, const char* long_name, const char* units) {
    f.text_attribute(v, "long_name", long_name);
    if (units) f.text_attribute(v, "units", units);
  };
  const int v_omega = f.var("omega", NC_DOUBLE, {d_omega});
  unit(v_omega, "Angular frequency", "rad/s");
  const int v_period = f.var("period", NC_DOUBLE, {d_omega});
  unit(v_period, "Period", "s");
  const int v_k = f.var("wavenumber", NC_DOUBLE, {d_omega});
  unit(v_k, "Angular wavenumber", "rad/m");
  const int v_lambda = f.var("wavelength", NC_DOUBLE, {d_omega});
  unit(v_lambda, "Wave length", "m");
  const int v_dir = f.var("wave_direction", NC_DOUBLE, {d_dir});
  unit(v_dir, "Wave direction", "rad");
  const int v_rad = f.var("radiating_dof", NC_STRING, {d_rad});
  unit(v_rad, "Radiating DOF", nullptr);
  const int v_inf = f.var("influenced_dof", NC_STRING, {d_inf});
  unit(v_inf, "Influenced DOF", nullptr);
  const int v_cplx = f.var("complex", NC_STRING, {d_cplx});
  const int v_rho = f.var("rho", NC_DOUBLE, {});
  unit(v_rho, "Water density", "kg/m^3");
  const int v_g = f.var("g", NC_DOUBLE, {});
  unit(v_g, "Acceleration of gravity", "m/s^2");
  const int v_depth = f.var("water_depth", NC_DOUBLE, {});
  unit(v_depth, "Water depth (inf = deep water)", "m");
  const int v_speed = f.var("forward_speed", NC_DOUBLE, {});
  unit(v_speed, "Forward speed", "m/s");
  const int v_body = f.var("body_name", NC_STRING, {});

  const std::string freq_coords = "period wavenumber wavelength rho g water_depth forward_speed body_name";
  const std::string scalar_coords = "rho g water_depth forward_speed body_name";
  auto data_var = [&](const char* name, std::vector<int> dims, const char* long_name, const char* units,
                      bool per_omega) {
    const int v = f.var(name, NC_DOUBLE, std::move(dims));
    unit(v, long_name, units);
    f.text_attribute(v, "coordinates", per_omega ? freq_coords : scalar_coords);
    return v;
  };
  const int v_A = data_var("added_mass", {d_omega, d_rad, d_inf}, "Added mass", "kg, kg m, kg m^2", true);
  const int v_B =
      data_var("radiation_damping", {d_omega, d_rad, d_inf}, "Radiation damping", "kg/s, kg m/s, kg m^2/s", true);
  const bool have_forces = nh > 0 && std::any_of(db.results.begin(), db.results.end(),
                                                 [](const auto& r) { return r.ok && r.diffraction.size() > 0; });
  int v_FK = -1, v_D = -1, v_X = -1, v_rao = -1, v_C = -1, v_M = -1;
  if (have_forces) {
    v_D = data_var("diffraction_force", {d_cplx, d_omega, d_dir, d_inf}, "Diffraction force", "N/m, N m/m", true);
    v_FK = data_var("Froude_Krylov_force", {d_cplx, d_omega, d_dir, d_inf}, "Froude Krylov force", "N/m, N m/m", true);
    v_X = data_var("excitation_force", {d_cplx, d_omega, d_dir, d_inf}, "Excitation force", "N/m, N m/m", true);
  }
  if (!db.raos.empty() && nh > 0)
    v_rao = data_var("RAO", {d_cplx, d_omega, d_dir, d_rad}, "Response amplitude operator", "m/m, rad/m", true);
  if (db.hydrostatic_stiffness.size() > 0) {
    SEABEM_REQUIRE(db.hydrostatic_stiffness.rows() == n && db.hydrostatic_stiffness.cols() == n,
                   "HydroDatabase: hydrostatic stiffness is not 6Nb x 6Nb");
    v_C = data_var("hydrostatic_stiffness", {d_inf, d_rad}, "Hydrostatic stiffness", "N/m, N, N m", false);
  }
  if (db.mass_matrix.size() > 0) {
    SEABEM_REQUIRE(db.mass_matrix.rows() == n && db.mass_matrix.cols() == n,
                   "HydroDatabase: mass matrix is not 6Nb x 6Nb");
    v_M = data_var("inertia_matrix", {d_inf, d_rad}, "Inertia matrix", "kg, kg m, kg m^2", false);
  }

  f.text_attribute(NC_GLOBAL, "title", db.title);
  f.text_attribute(NC_GLOBAL, "source", "seabem (3D panel method); variable names as Capytaine's assemble_dataset");
  f.text_attribute(NC_GLOBAL, "time_convention", "Re{X exp(-i omega t)} (Capytaine's); phases are lags");
  f.text_attribute(NC_GLOBAL, "phase_reference", "incident wave crest at the origin (0, 0, 0)");
  f.text_attribute(NC_GLOBAL, "wave_direction_convention",
                   "direction of propagation, radians from +x towards +y (pi = head seas)");
  f.text_attribute(NC_GLOBAL, "axes", "x forward, y to port, z up, z = 0 the mean free surface");
  f.text_attribute(
      NC_GLOBAL, "index_convention",
      "added_mass[omega][radiating_dof j][influenced_dof i] = A_ij, force on DOF i due to motion of DOF j; "
      "complex arrays have a leading 'complex' dimension (re, im) as Capytaine's separate_complex_values");
  f.text_attribute(NC_GLOBAL, "forces",
                   "per metre of wave amplitude; moments and rotations about each body's reference point");
  std::string refs;
  for (std::size_t b = 0; b < db.body_names.size(); ++b) {
    const Eigen::Vector3d p = b < db.reference_points.size() ? db.reference_points[b] : Eigen::Vector3d::Zero();
    refs += (b ? "; " : "") + db.body_names[b] + ": (" + std::to_string(p(0)) + ", " + std::to_string(p(1)) + ", " +
            std::to_string(p(2)) + ") m";
  }
  f.text_attribute(NC_GLOBAL, "rotation_centres", refs);
  f.enddef();

  // ---- coordinates
  std::vector<double> om(nw), per(nw), kk(nw), lam(nw);
  for (std::size_t a = 0; a < nw; ++a) {
    om[a] = w[a].omega;
    per[a] = w[a].omega == 0 ? kInf : std::isinf(w[a].omega) ? 0.0 : 2 * std::numbers::pi / w[a].omega;
    kk[a] = w[a].wavenumber;
    lam[a] = kk[a] == 0 ? kInf : std::isinf(kk[a]) ? 0.0 : 2 * std::numbers::pi / kk[a];
  }
  f.put(v_omega, om);
  f.put(v_period, per);
  f.put(v_k, kk);
  f.put(v_lambda, lam);
  std::vector<double> dirs;
  for (double h : db.headings_deg) dirs.push_back(h * std::numbers::pi / 180.0);
  if (nh > 0) f.put(v_dir, dirs);
  const auto names = capytaine_dof_names(db.body_names);
  f.put_strings(v_rad, names);
  f.put_strings(v_inf, names);
  f.put_strings(v_cplx, {"re", "im"});
  f.put(v_rho, db.rho);
  f.put(v_g, db.g);
  f.put(v_depth, db.depth);
  f.put(v_speed, db.forward_speed);
  std::string joined;
  for (std::size_t b = 0; b < db.body_names.size(); ++b) joined += (b ? "+" : "") + db.body_names[b];
  f.put_strings(v_body, {joined});

  // ---- radiation (note the transposed storage: [w][j][i] = A(i, j))
  const std::size_t nn = static_cast<std::size_t>(n);
  std::vector<double> A(nw * nn * nn, kNaN), B(nw * nn * nn, kNaN);
  for (std::size_t a = 0; a < nw; ++a) {
    const auto* r = w[a].result;
    if (!r->ok && !w[a].limit) continue;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::size_t at = (a * nn + static_cast<std::size_t>(j)) * nn + static_cast<std::size_t>(i);
        A[at] = r->added_mass(i, j);
        B[at] = w[a].limit ? 0.0 : r->damping(i, j);
      }
  }
  f.put(v_A, A);
  f.put(v_B, B);

  // ---- complex (complex, omega, direction, dof) arrays
  auto complex_array = [&](auto&& get) {  // get(entry) -> const Eigen::MatrixXcd* (nh x n) or nullptr
    std::vector<double> v(2 * nw * nh * nn, kNaN);
    for (std::size_t a = 0; a < nw; ++a) {
      const Eigen::MatrixXcd* m = get(w[a]);
      if (!m || m->size() == 0) continue;
      for (std::size_t h = 0; h < nh; ++h)
        for (std::size_t i = 0; i < nn; ++i) {
          const std::complex<double> z = (*m)(static_cast<Eigen::Index>(h), static_cast<Eigen::Index>(i));
          const std::size_t at = (a * nh + h) * nn + i;
          v[at] = z.real();
          v[nw * nh * nn + at] = z.imag();
        }
    }
    return v;
  };
  auto force = [&](int which) {
    return complex_array([&](const OmegaEntry& e) -> const Eigen::MatrixXcd* {
      if (e.limit || !e.result->ok) return nullptr;
      return which == 0 ? &e.result->diffraction : which == 1 ? &e.result->froude_krylov : &e.result->excitation;
    });
  };
  if (have_forces) {
    f.put(v_D, force(0));
    f.put(v_FK, force(1));
    f.put(v_X, force(2));
  }
  if (v_rao >= 0) {
    SEABEM_REQUIRE(db.raos.size() == db.results.size(), "HydroDatabase: one RAO array per result expected");
    f.put(v_rao, complex_array([&](const OmegaEntry& e) -> const Eigen::MatrixXcd* {
            if (e.limit || !e.result->ok) return nullptr;
            const auto& m = db.raos[static_cast<std::size_t>(e.result_index)];
            SEABEM_REQUIRE(m.size() == 0 || (m.rows() == static_cast<Eigen::Index>(nh) && m.cols() == n),
                           "HydroDatabase: RAO array is not n_headings x 6Nb");
            return &m;
          }));
  }
  auto matrix = [&](int v, const Eigen::MatrixXd& M) {  // [i][j] = M(i, j) (influenced, radiating)
    std::vector<double> x(nn * nn);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) x[static_cast<std::size_t>(i) * nn + static_cast<std::size_t>(j)] = M(i, j);
    f.put(v, x);
  };
  if (v_C >= 0) matrix(v_C, db.hydrostatic_stiffness);
  if (v_M >= 0) matrix(v_M, db.mass_matrix);
  f.close();
}

}  // namespace

void write_netcdf(const HydroDatabase& db, const std::filesystem::path& path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  try {
    write_file(db, tmp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error("seabem: cannot rename " + tmp.string() + " to " + path.string());
  }
}

}  // namespace seabem::app
