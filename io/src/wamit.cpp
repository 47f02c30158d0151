// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/wamit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "seabem/io/files.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/error.hpp"

namespace seabem::io {

namespace {

bool rotational(int dof) { return is_rotation(dof); }
int rotations(int i, int j) { return (rotational(i) ? 1 : 0) + (rotational(j) ? 1 : 0); }

/// WAMIT's E14.6-style field (free-format readers only need the separating blank).
std::string e(double v) { return fmt::format(" {:13.6E}", v); }

void check_sizes(const HydroDatabase& db) {
  const int n = db.dof_count();
  SEABEM_REQUIRE(n > 0, "HydroDatabase: no body");
  const auto nh = static_cast<Eigen::Index>(db.headings_deg.size());
  for (const auto& r : db.results) {
    if (!r.ok) continue;
    SEABEM_REQUIRE(
        r.added_mass.rows() == n && r.added_mass.cols() == n && r.damping.rows() == n && r.damping.cols() == n,
        "HydroDatabase: added mass / damping is not 6Nb x 6Nb");
    for (const Eigen::MatrixXcd* f : {&r.excitation, &r.froude_krylov, &r.diffraction})
      SEABEM_REQUIRE(f->size() == 0 || (f->rows() == nh && f->cols() == n),
                     "HydroDatabase: force array is not n_headings x 6Nb");
  }
  for (const auto* lim : {&db.zero_frequency, &db.infinite_frequency})
    if (*lim)
      SEABEM_REQUIRE((*lim)->added_mass.rows() == n && (*lim)->added_mass.cols() == n,
                     "HydroDatabase: limit added mass is not 6Nb x 6Nb");
  SEABEM_REQUIRE(db.raos.empty() || db.raos.size() == db.results.size(),
                 "HydroDatabase: one RAO array per result expected");
  for (std::size_t k = 0; k < db.raos.size(); ++k)
    if (db.results[k].ok)
      SEABEM_REQUIRE(db.raos[k].rows() == nh && db.raos[k].cols() == n,
                     "HydroDatabase: RAO array is not n_headings x 6Nb");
  SEABEM_REQUIRE(db.hydrostatic_stiffness.size() == 0 ||
                     (db.hydrostatic_stiffness.rows() == n && db.hydrostatic_stiffness.cols() == n),
                 "HydroDatabase: hydrostatic stiffness is not 6Nb x 6Nb");
  SEABEM_REQUIRE(db.ulen > 0, "HydroDatabase: ULEN must be positive");
}

/// One line PER BETA I |v| phase(deg) Re Im of the WAMIT (conjugated) value.
std::string complex_line(double period, double beta, int mode, std::complex<double> seabem_value, double scale) {
  const std::complex<double> w = std::conj(seabem_value) / scale;
  const double phase = std::abs(w) > 0 ? std::arg(w) * 180.0 / std::numbers::pi : 0.0;
  return e(period) + e(beta) + fmt::format("{:6d}", mode) + e(std::abs(w)) + e(phase) + e(w.real()) + e(w.imag()) +
         "\n";
}

}  // namespace

std::string wamit_1_text(const HydroDatabase& db) {
  check_sizes(db);
  const int n = db.dof_count();
  const double L = db.ulen;
  std::string s;
  auto limit = [&](const solver::FrequencyResult& r, double per) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        s += e(per) + fmt::format("{:6d}{:6d}", i + 1, j + 1) +
             e(r.added_mass(i, j) / (db.rho * std::pow(L, 3 + rotations(i, j)))) + "\n";
  };
  if (db.zero_frequency) limit(*db.zero_frequency, -1.0);
  if (db.infinite_frequency) limit(*db.infinite_frequency, 0.0);
  for (const auto& r : db.results) {
    if (!r.ok) continue;
    const double per = 2 * std::numbers::pi / r.omega;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double nd = db.rho * std::pow(L, 3 + rotations(i, j));
        s += e(per) + fmt::format("{:6d}{:6d}", i + 1, j + 1) + e(r.added_mass(i, j) / nd) +
             e(r.damping(i, j) / (nd * r.omega)) + "\n";
      }
  }
  return s;
}

std::string wamit_3_text(const HydroDatabase& db, int which) {
  check_sizes(db);
  SEABEM_REQUIRE(which >= 0 && which <= 2, "wamit_3_text: which must be 0, 1 or 2");
  const int n = db.dof_count();
  std::string s;
  for (const auto& r : db.results) {
    if (!r.ok) continue;
    const Eigen::MatrixXcd& f = which == 0 ? r.excitation : which == 1 ? r.froude_krylov : r.diffraction;
    if (f.size() == 0) continue;
    const double per = 2 * std::numbers::pi / r.omega;
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      for (int i = 0; i < n; ++i)
        s += complex_line(per, db.headings_deg[h], i + 1, f(static_cast<Eigen::Index>(h), i),
                          db.rho * db.g * std::pow(db.ulen, rotational(i) ? 3 : 2));
  }
  return s;
}

std::string wamit_4_text(const HydroDatabase& db) {
  check_sizes(db);
  const int n = db.dof_count();
  std::string s;
  for (std::size_t k = 0; k < db.raos.size(); ++k) {
    const auto& r = db.results[k];
    if (!r.ok) continue;
    const double per = 2 * std::numbers::pi / r.omega;
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      for (int i = 0; i < n; ++i)
        s += complex_line(per, db.headings_deg[h], i + 1, db.raos[k](static_cast<Eigen::Index>(h), i),
                          rotational(i) ? 1.0 / db.ulen : 1.0);
  }
  return s;
}

std::string wamit_hst_text(const HydroDatabase& db) {
  check_sizes(db);
  std::string s;
  const auto& C = db.hydrostatic_stiffness;
  for (int i = 0; i < C.rows(); ++i)
    for (int j = 0; j < C.cols(); ++j)
      s += fmt::format("{:6d}{:6d}{:15.6E}\n", i + 1, j + 1,
                       C(i, j) / (db.rho * db.g * std::pow(db.ulen, 2 + rotations(i, j))));  // 2I6, E15.6 as WAMIT
  return s;
}

std::vector<std::filesystem::path> write_wamit(const HydroDatabase& db, const std::filesystem::path& stem) {
  SEABEM_REQUIRE(db.speed_pairs.empty(),
                 "WAMIT files: the format has no forward speed (write the zero-speed database, or NetCDF)");
  check_sizes(db);
  std::vector<std::filesystem::path> written;
  auto put = [&](const std::string& ext, const std::string& text) {
    const std::filesystem::path p = stem.string() + ext;
    atomic_write(p, text);
    written.push_back(p);
  };
  put(".1", wamit_1_text(db));
  put(".3", wamit_3_text(db, 0));
  put(".3fk", wamit_3_text(db, 1));
  put(".3sc", wamit_3_text(db, 2));
  if (db.hydrostatic_stiffness.size() > 0) put(".hst", wamit_hst_text(db));
  if (!db.raos.empty()) put(".4", wamit_4_text(db));
  return written;
}

}  // namespace seabem::io
