// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/netcdf.hpp"

#include <netcdf.h>
#include <netcdf_mem.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "seabem/core/dofs.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/version.hpp"

namespace seabem::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void check(int status, const std::string& what, const std::filesystem::path& path) {
  if (status != NC_NOERR) throw Error("NetCDF " + what + " failed for " + path.string() + ": " + nc_strerror(status));
}

/// One frequency of the omega dimension: the result it comes from (or a limit), in write order.
struct OmegaEntry {
  double omega = 0;
  double wavenumber = 0;
  const solver::FrequencyResult* result = nullptr;  ///< regular result (ok or not) or limit
  int result_index = -1;                            ///< index into db.results (for RAOs), -1 for a limit
  bool limit = false;
};

/// A NetCDF-4 file built in memory, its bytes returned by close() (write_netcdf writes them out whole
/// by atomic_write: the disk is touched once, by our own writer; a full disk gives a clear error and
/// no half file, whereas HDF5's own writes failing would leave its library in a state that crashes
/// at exit). The path names it in messages.
class File {
 public:
  explicit File(const std::filesystem::path& path) : path_(path) {
    check(nc_create_mem(path.c_str(), NC_NETCDF4, 64 * 1024, &id_), "create", path_);
  }
  ~File() {
    if (open_) release();
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  std::string close() { return release(); }
  int dim(const char* name, std::size_t n) {
    int d;
    check(nc_def_dim(id_, name, n, &d), std::string("define dimension ") + name, path_);
    return d;
  }
  int var(const char* name, nc_type type, std::vector<int> dims) {
    int v;
    check(nc_def_var(id_, name, type, static_cast<int>(dims.size()), dims.data(), &v),
          std::string("define variable ") + name, path_);
    return v;
  }
  void text_attribute(int var, const char* name, const std::string& value) {
    check(nc_put_att_text(id_, var, name, value.size(), value.c_str()), std::string("attribute ") + name, path_);
  }
  void enddef() { check(nc_enddef(id_), "enddef", path_); }
  void put(int var, const std::vector<double>& values) {
    check(nc_put_var_double(id_, var, values.data()), "write", path_);
  }
  void put(int var, double value) { check(nc_put_var_double(id_, var, &value), "write", path_); }
  void put_strings(int var, const std::vector<std::string>& values) {
    std::vector<const char*> p;
    for (const auto& s : values) p.push_back(s.c_str());
    check(nc_put_var_string(id_, var, p.data()), "write strings", path_);
  }

 private:
  /// Closes the file and returns its bytes.
  std::string release() {
    open_ = false;
    NC_memio mem{};
    const int status = nc_close_memio(id_, &mem);
    std::string bytes;
    if (mem.memory) bytes.assign(static_cast<const char*>(mem.memory), mem.size);
    std::free(mem.memory);
    check(status, "close", path_);
    return bytes;
  }

  int id_ = -1;
  bool open_ = true;
  std::filesystem::path path_;
};

/// Forward speed solved in the panel method: radiation per (omega, heading) pair.
bool at_speed(const HydroDatabase& db) { return !db.speed_pairs.empty(); }

/// Sizes of the arrays that will be written (the NaN placeholders of db.results at speed are not).
void check_sizes(const HydroDatabase& db, const std::vector<OmegaEntry>& w) {
  const int n = db.dof_count();
  const auto nh = static_cast<Eigen::Index>(db.headings_deg.size());
  auto square = [n](const Eigen::MatrixXd& m) { return m.rows() == n && m.cols() == n; };
  for (const auto& e : w) {
    if (!e.result->ok && !e.limit) continue;
    SEABEM_REQUIRE(at_speed(db) || square(e.result->added_mass), "HydroDatabase: added mass is not 6Nb x 6Nb");
    if (!e.limit)
      for (const Eigen::MatrixXcd* f : {&e.result->excitation, &e.result->froude_krylov, &e.result->diffraction})
        SEABEM_REQUIRE(f->size() == 0 || (f->rows() == nh && f->cols() == n),
                       "HydroDatabase: force array is not n_headings x 6Nb");
  }
  if (!at_speed(db)) return;
  SEABEM_REQUIRE(db.speed_pairs.size() == db.results.size() * db.headings_deg.size(),
                 "HydroDatabase: speed_pairs is not n_frequencies x n_headings");
  for (const auto& p : db.speed_pairs)
    SEABEM_REQUIRE(!p.ok || (square(p.added_mass) && square(p.damping)),
                   "HydroDatabase: added mass or damping of a speed pair is not 6Nb x 6Nb");
}

/// The omega axis, ascending as Capytaine's (pandas sorts the index): 0, regular..., inf. The
/// limits are zero-speed quantities: not on the axis at speed.
std::vector<OmegaEntry> omega_axis(const HydroDatabase& db) {
  const bool limits = !at_speed(db);
  std::vector<OmegaEntry> w;
  if (limits && db.zero_frequency) w.push_back({0.0, 0.0, &*db.zero_frequency, -1, true});
  std::vector<OmegaEntry> regular;
  for (std::size_t k = 0; k < db.results.size(); ++k)
    regular.push_back({db.results[k].omega, db.results[k].wavenumber, &db.results[k], static_cast<int>(k), false});
  std::stable_sort(regular.begin(), regular.end(),
                   [](const OmegaEntry& a, const OmegaEntry& b) { return a.omega < b.omega; });
  w.insert(w.end(), regular.begin(), regular.end());
  if (limits && db.infinite_frequency) w.push_back({kInf, kInf, &*db.infinite_frequency, -1, true});
  check_sizes(db, w);
  return w;
}

/// Variable ids of the file (-1: not written).
struct Variables {
  int omega = -1, period = -1, wavenumber = -1, wavelength = -1, direction = -1, radiating = -1, influenced = -1,
      complex = -1, rho = -1, g = -1, depth = -1, speed = -1, body = -1, encounter_omega = -1, encounter_direction = -1;
  int added_mass = -1, damping = -1, froude_krylov = -1, diffraction = -1, excitation = -1, rao = -1, stiffness = -1,
      mass = -1;
};

struct Dimensions {
  int omega, direction, radiating, influenced, complex;
};

void attributes(File& f, int v, const char* long_name, const char* units) {
  f.text_attribute(v, "long_name", long_name);
  if (units) f.text_attribute(v, "units", units);
}

void define_coordinates(File& f, const Dimensions& d, Variables& v) {
  v.omega = f.var("omega", NC_DOUBLE, {d.omega});
  attributes(f, v.omega, "Angular frequency", "rad/s");
  v.period = f.var("period", NC_DOUBLE, {d.omega});
  attributes(f, v.period, "Period", "s");
  v.wavenumber = f.var("wavenumber", NC_DOUBLE, {d.omega});
  attributes(f, v.wavenumber, "Angular wavenumber", "rad/m");
  v.wavelength = f.var("wavelength", NC_DOUBLE, {d.omega});
  attributes(f, v.wavelength, "Wave length", "m");
  v.direction = f.var("wave_direction", NC_DOUBLE, {d.direction});
  attributes(f, v.direction, "Wave direction", "rad");
  v.radiating = f.var("radiating_dof", NC_STRING, {d.radiating});
  attributes(f, v.radiating, "Radiating DOF", nullptr);
  v.influenced = f.var("influenced_dof", NC_STRING, {d.influenced});
  attributes(f, v.influenced, "Influenced DOF", nullptr);
  v.complex = f.var("complex", NC_STRING, {d.complex});
  v.rho = f.var("rho", NC_DOUBLE, {});
  attributes(f, v.rho, "Water density", "kg/m^3");
  v.g = f.var("g", NC_DOUBLE, {});
  attributes(f, v.g, "Acceleration of gravity", "m/s^2");
  v.depth = f.var("water_depth", NC_DOUBLE, {});
  attributes(f, v.depth, "Water depth (inf = deep water)", "m");
  v.speed = f.var("forward_speed", NC_DOUBLE, {});
  attributes(f, v.speed, "Forward speed", "m/s");
  v.body = f.var("body_name", NC_STRING, {});
}

/// encounter_omega and encounter_wave_direction (omega, wave_direction), coordinates at speed.
void define_encounter(File& f, const Dimensions& d, Variables& v) {
  v.encounter_omega = f.var("encounter_omega", NC_DOUBLE, {d.omega, d.direction});
  attributes(f, v.encounter_omega, "Encounter angular frequency", "rad/s");
  f.text_attribute(v.encounter_omega, "sign_convention",
                   "signed: omega_e = omega - k U cos(beta), U = forward_speed along +x, beta = wave_direction; "
                   "negative when the ship overtakes the waves; the complex amplitudes of the pair are for "
                   "exp(-i omega_e t) with this signed omega_e, added_mass and radiation_damping at |omega_e| "
                   "(Capytaine writes |omega_e| and turns encounter_wave_direction by pi instead)");
  v.encounter_direction = f.var("encounter_wave_direction", NC_DOUBLE, {d.omega, d.direction});
  attributes(f, v.encounter_direction, "Encounter wave direction", "rad");
  f.text_attribute(v.encounter_direction, "comment",
                   "as Capytaine: wave_direction + pi where encounter_omega < 0, else wave_direction");
}

bool have_forces(const HydroDatabase& db) {
  return !db.headings_deg.empty() && std::any_of(db.results.begin(), db.results.end(),
                                                 [](const auto& r) { return r.ok && r.diffraction.size() > 0; });
}

void define_data(File& f, const HydroDatabase& db, const Dimensions& d, Variables& v) {
  const int n = db.dof_count();
  const std::string freq_coords =
      std::string("period wavenumber wavelength rho g water_depth forward_speed body_name") +
      (at_speed(db) ? " encounter_omega encounter_wave_direction" : "");
  const std::string scalar_coords = "rho g water_depth forward_speed body_name";
  auto data_var = [&](const char* name, std::vector<int> dims, const char* long_name, const char* units,
                      bool per_omega) {
    const int id = f.var(name, NC_DOUBLE, std::move(dims));
    attributes(f, id, long_name, units);
    f.text_attribute(id, "coordinates", per_omega ? freq_coords : scalar_coords);
    return id;
  };
  const std::vector<int> radiation = at_speed(db) ? std::vector<int>{d.omega, d.direction, d.radiating, d.influenced}
                                                  : std::vector<int>{d.omega, d.radiating, d.influenced};
  v.added_mass = data_var("added_mass", radiation, "Added mass", "kg, kg m, kg m^2", true);
  v.damping = data_var("radiation_damping", radiation, "Radiation damping", "kg/s, kg m/s, kg m^2/s", true);
  const std::vector<int> forces{d.complex, d.omega, d.direction, d.influenced};
  if (have_forces(db)) {
    v.diffraction = data_var("diffraction_force", forces, "Diffraction force", "N/m, N m/m", true);
    v.froude_krylov = data_var("Froude_Krylov_force", forces, "Froude Krylov force", "N/m, N m/m", true);
    v.excitation = data_var("excitation_force", forces, "Excitation force", "N/m, N m/m", true);
  }
  if (!db.raos.empty() && !db.headings_deg.empty())
    v.rao = data_var("RAO", {d.complex, d.omega, d.direction, d.radiating}, "Response amplitude operator", "m/m, rad/m",
                     true);
  if (db.hydrostatic_stiffness.size() > 0) {
    SEABEM_REQUIRE(db.hydrostatic_stiffness.rows() == n && db.hydrostatic_stiffness.cols() == n,
                   "HydroDatabase: hydrostatic stiffness is not 6Nb x 6Nb");
    v.stiffness =
        data_var("hydrostatic_stiffness", {d.influenced, d.radiating}, "Hydrostatic stiffness", "N/m, N, N m", false);
  }
  if (db.mass_matrix.size() > 0) {
    SEABEM_REQUIRE(db.mass_matrix.rows() == n && db.mass_matrix.cols() == n,
                   "HydroDatabase: mass matrix is not 6Nb x 6Nb");
    v.mass = data_var("inertia_matrix", {d.influenced, d.radiating}, "Inertia matrix", "kg, kg m, kg m^2", false);
  }
}

void global_attributes(File& f, const HydroDatabase& db) {
  f.text_attribute(NC_GLOBAL, "title", db.title);
  f.text_attribute(NC_GLOBAL, "source",
                   build_id() + " (3D panel method); variable names as Capytaine's assemble_dataset");
  if (!db.provenance.empty()) f.text_attribute(NC_GLOBAL, "provenance", db.provenance);
  f.text_attribute(NC_GLOBAL, "time_convention",
                   at_speed(db) ? "Re{X exp(-i omega_e t)} at each (omega, wave_direction) pair's signed encounter "
                                  "frequency encounter_omega (Capytaine's exp(-i omega t) in axes moving with the "
                                  "ship); phases are lags"
                                : "Re{X exp(-i omega t)} (Capytaine's); phases are lags");
  f.text_attribute(NC_GLOBAL, "phase_reference", "incident wave crest at the origin (0, 0, 0)");
  f.text_attribute(NC_GLOBAL, "wave_direction_convention",
                   "direction of propagation, radians from +x towards +y (pi = head seas)");
  f.text_attribute(NC_GLOBAL, "axes", "x forward, y to port, z up, z = 0 the mean free surface");
  f.text_attribute(NC_GLOBAL, "index_convention",
                   std::string(at_speed(db) ? "added_mass[omega][wave_direction][radiating_dof j][influenced_dof i]"
                                            : "added_mass[omega][radiating_dof j][influenced_dof i]") +
                       " = A_ij, force on DOF i due to motion of DOF j; complex arrays have a leading 'complex' "
                       "dimension (re, im) as Capytaine's separate_complex_values");
  f.text_attribute(NC_GLOBAL, "forces",
                   "per metre of wave amplitude; moments and rotations about each body's reference point");
  f.text_attribute(NC_GLOBAL, "dof_names",
                   "one body: Surge .. Yaw; several bodies: <body>__Surge .. <body>__Yaw (docs/conventions.md)");
  std::string refs;
  for (std::size_t b = 0; b < db.body_names.size(); ++b) {
    const Eigen::Vector3d p = b < db.reference_points.size() ? db.reference_points[b] : Eigen::Vector3d::Zero();
    refs += (b ? "; " : "") + db.body_names[b] + ": (" + std::to_string(p(0)) + ", " + std::to_string(p(1)) + ", " +
            std::to_string(p(2)) + ") m";
  }
  f.text_attribute(NC_GLOBAL, "rotation_centres", refs);
  if (!db.reference_description.empty())
    f.text_attribute(NC_GLOBAL, "reference_frames", "coefficients, forces and motions " + db.reference_description);
}

void write_coordinates(File& f, const HydroDatabase& db, const std::vector<OmegaEntry>& w, const Variables& v) {
  const std::size_t nw = w.size();
  std::vector<double> om(nw), per(nw), kk(nw), lam(nw);
  for (std::size_t a = 0; a < nw; ++a) {
    om[a] = w[a].omega;
    per[a] = w[a].omega == 0 ? kInf : std::isinf(w[a].omega) ? 0.0 : 2 * std::numbers::pi / w[a].omega;
    kk[a] = w[a].wavenumber;
    lam[a] = kk[a] == 0 ? kInf : std::isinf(kk[a]) ? 0.0 : 2 * std::numbers::pi / kk[a];
  }
  f.put(v.omega, om);
  f.put(v.period, per);
  f.put(v.wavenumber, kk);
  f.put(v.wavelength, lam);
  std::vector<double> dirs;
  for (double h : db.headings_deg) dirs.push_back(h * std::numbers::pi / 180.0);
  if (!dirs.empty()) f.put(v.direction, dirs);
  const auto names = dof_names(db.body_names);
  f.put_strings(v.radiating, names);
  f.put_strings(v.influenced, names);
  f.put_strings(v.complex, {"re", "im"});
  f.put(v.rho, db.rho);
  f.put(v.g, db.g);
  f.put(v.depth, db.depth);
  f.put(v.speed, db.forward_speed);
  std::string joined;
  for (std::size_t b = 0; b < db.body_names.size(); ++b) joined += (b ? "+" : "") + db.body_names[b];
  f.put_strings(v.body, {joined});
}

/// Block `block` of a flattened radiation array, note the transposed storage: [block][j][i] = M(i, j).
void transposed_block(std::vector<double>& x, std::size_t block, const Eigen::MatrixXd& M) {
  const auto n = static_cast<std::size_t>(M.rows());
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i)
      x[(block * n + j) * n + i] = M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
}

/// Radiation coefficients at zero speed: [w][j][i] = A(i, j); the damping at the limits is 0.
void write_radiation(File& f, const HydroDatabase& db, const std::vector<OmegaEntry>& w, const Variables& v) {
  const int n = db.dof_count();
  const std::size_t nw = w.size(), nn = static_cast<std::size_t>(n);
  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> A(nw * nn * nn, kNaN), B(nw * nn * nn, kNaN);
  for (std::size_t a = 0; a < nw; ++a) {
    const auto* r = w[a].result;
    if (!r->ok && !w[a].limit) continue;
    transposed_block(A, a, r->added_mass);
    transposed_block(B, a, w[a].limit ? zero : r->damping);
  }
  f.put(v.added_mass, A);
  f.put(v.damping, B);
}

/// The speed pair of a regular omega entry e and heading h.
const HydroDatabase::SpeedPair& speed_pair(const HydroDatabase& db, const OmegaEntry& e, std::size_t h) {
  return db.speed_pairs[static_cast<std::size_t>(e.result_index) * db.headings_deg.size() + h];
}

/// Radiation coefficients at speed, per pair: [w][h][j][i] = A(i, j); NaN for a pair left out.
void write_speed_radiation(File& f, const HydroDatabase& db, const std::vector<OmegaEntry>& w, const Variables& v) {
  const std::size_t nw = w.size(), nh = db.headings_deg.size(), nn = static_cast<std::size_t>(db.dof_count());
  std::vector<double> A(nw * nh * nn * nn, kNaN), B(nw * nh * nn * nn, kNaN);
  for (std::size_t a = 0; a < nw; ++a)
    for (std::size_t h = 0; h < nh; ++h) {
      const auto& p = speed_pair(db, w[a], h);
      if (!p.ok) continue;
      transposed_block(A, a * nh + h, p.added_mass);
      transposed_block(B, a * nh + h, p.damping);
    }
  f.put(v.added_mass, A);
  f.put(v.damping, B);
}

/// encounter_omega (signed, as given) and Capytaine's encounter_wave_direction of every pair.
void write_encounter(File& f, const HydroDatabase& db, const std::vector<OmegaEntry>& w, const Variables& v) {
  const std::size_t nw = w.size(), nh = db.headings_deg.size();
  std::vector<double> we(nw * nh), be(nw * nh);
  for (std::size_t a = 0; a < nw; ++a)
    for (std::size_t h = 0; h < nh; ++h) {
      we[a * nh + h] = speed_pair(db, w[a], h).encounter_omega;
      be[a * nh + h] = db.headings_deg[h] * std::numbers::pi / 180.0 + (we[a * nh + h] < 0 ? std::numbers::pi : 0.0);
    }
  f.put(v.encounter_omega, we);
  f.put(v.encounter_direction, be);
}

/// A (complex, omega, direction, dof) array; get(entry) -> const Eigen::MatrixXcd* (nh x n) or nullptr.
template <class Get>
std::vector<double> complex_array(const std::vector<OmegaEntry>& w, std::size_t nh, std::size_t nn, Get&& get) {
  const std::size_t nw = w.size();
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
}

void write_forces_and_raos(File& f, const HydroDatabase& db, const std::vector<OmegaEntry>& w, const Variables& v) {
  const int n = db.dof_count();
  const std::size_t nh = db.headings_deg.size(), nn = static_cast<std::size_t>(n);
  auto force = [&](int which) {
    return complex_array(w, nh, nn, [&](const OmegaEntry& e) -> const Eigen::MatrixXcd* {
      if (e.limit || !e.result->ok) return nullptr;
      return which == 0 ? &e.result->diffraction : which == 1 ? &e.result->froude_krylov : &e.result->excitation;
    });
  };
  if (v.diffraction >= 0) {
    f.put(v.diffraction, force(0));
    f.put(v.froude_krylov, force(1));
    f.put(v.excitation, force(2));
  }
  if (v.rao >= 0) {
    SEABEM_REQUIRE(db.raos.size() == db.results.size(), "HydroDatabase: one RAO array per result expected");
    f.put(v.rao, complex_array(w, nh, nn, [&](const OmegaEntry& e) -> const Eigen::MatrixXcd* {
            if (e.limit || !e.result->ok) return nullptr;
            const auto& m = db.raos[static_cast<std::size_t>(e.result_index)];
            SEABEM_REQUIRE(m.size() == 0 || (m.rows() == static_cast<Eigen::Index>(nh) && m.cols() == n),
                           "HydroDatabase: RAO array is not n_headings x 6Nb");
            return &m;
          }));
  }
}

/// A 6Nb x 6Nb matrix as [i][j] = M(i, j) (influenced, radiating).
void write_matrix(File& f, int v, const Eigen::MatrixXd& M) {
  const auto n = static_cast<std::size_t>(M.rows());
  std::vector<double> x(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) x[i * n + j] = M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  f.put(v, x);
}

std::string file_bytes(const HydroDatabase& db, const std::filesystem::path& path) {
  const int n = db.dof_count();
  SEABEM_REQUIRE(n > 0, "HydroDatabase: no body");
  const std::vector<OmegaEntry> w = omega_axis(db);
  File f(path);
  const Dimensions d{f.dim("omega", w.size()), f.dim("wave_direction", db.headings_deg.size()),
                     f.dim("radiating_dof", static_cast<std::size_t>(n)),
                     f.dim("influenced_dof", static_cast<std::size_t>(n)), f.dim("complex", 2)};
  Variables v;
  define_coordinates(f, d, v);
  if (at_speed(db)) define_encounter(f, d, v);
  define_data(f, db, d, v);
  global_attributes(f, db);
  f.enddef();
  write_coordinates(f, db, w, v);
  if (at_speed(db)) {
    write_encounter(f, db, w, v);
    write_speed_radiation(f, db, w, v);
  } else {
    write_radiation(f, db, w, v);
  }
  write_forces_and_raos(f, db, w, v);
  if (v.stiffness >= 0) write_matrix(f, v.stiffness, db.hydrostatic_stiffness);
  if (v.mass >= 0) write_matrix(f, v.mass, db.mass_matrix);
  return f.close();
}

}  // namespace

void write_netcdf(const HydroDatabase& db, const std::filesystem::path& path) {
  atomic_write(path, file_bytes(db, path));
}

std::string netcdf_bytes(const HydroDatabase& db, const std::string& name) { return file_bytes(db, name); }

}  // namespace seabem::io
