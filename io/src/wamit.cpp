// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/wamit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "seabem/core/dofs.hpp"
#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/version.hpp"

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

// ---- the formatted summary (.out) -------------------------------------------------------------
namespace {

constexpr const char* kStars = " ************************************************************************\n";
constexpr const char* kDashes = " ------------------------------------------------------------------------\n";

double period_of(double omega) { return 2 * std::numbers::pi / omega; }

std::string out_header(const HydroDatabase& db) {
  const std::size_t nb = db.body_names.size();
  std::string s = std::string(kDashes) + "\n" +
                  fmt::format("                        {}: WAMIT-format summary\n\n", build_id()) +
                  fmt::format("     {}\n", db.title) + (db.provenance.empty() ? "" : " " + db.provenance + "\n") +
                  kDashes + "\n\n Low-order panel method  (ILOWHI=0)\n\n";
  if (nb == 1) {
    s += fmt::format(" Input from Geometric Data File:         {}.gdf\n\n", db.body_names[0]);
  } else {
    s += " Input from Geometric Data Files:\n";
    for (std::size_t b = 0; b < nb; ++b)
      s += fmt::format("                               N={:3d}     {}.gdf\n", b + 1, db.body_names[b]);
    s += "\n";
  }
  s += " POTEN run date and starting time:        seabem\n    Period\n";
  if (db.zero_frequency) s += "   -1.0000\n";
  if (db.infinite_frequency) s += "    0.0000\n";
  for (const auto& r : db.results)
    if (r.ok) s += fmt::format(" {:9.4f}\n", period_of(r.omega));
  s += fmt::format("\n Gravity:     {:.6g}                Length scale:        {:.6g}\n", db.g, db.ulen);
  s += std::isinf(db.depth)
           ? fmt::format(" Water depth:        infinite    Water density:     {:.6g}\n", db.rho)
           : fmt::format(" Water depth:       {:.6g}    Water density:     {:.6g}\n", db.depth, db.rho);
  s += " Conventions: WAMIT's exp(+i omega t), phases in degrees relative to the incident wave at the origin;\n"
       " coefficients, forces and motions about each body's XBODY point in its PHIBODY axes (" +
       db.reference_description + ")\n\n BODY PARAMETERS:\n\n";
  return s;
}

std::string matrix_rows(const Eigen::MatrixXd& m, Eigen::Index o) {
  std::string s;
  for (Eigen::Index i = 0; i < 6; ++i) {
    for (Eigen::Index j = 0; j < 6; ++j) s += fmt::format(" {:11.4E}", m(o + i, o + j));
    s += "\n";
  }
  return s;
}

std::string out_body(const HydroDatabase& db, std::size_t b) {
  const HydroDatabase::BodySummary& p = db.body_summaries[b];
  const auto o = static_cast<Eigen::Index>(6 * b);
  std::string s = db.body_names.size() > 1 ? fmt::format(" Body number: N= {}   ", b + 1) : " ";
  s +=
      fmt::format("Total panels: {:5d}    Waterline panels: {:4d}      Symmetry: none\n", p.panels, p.waterline_panels);
  s += fmt::format(" Free surface panels: {:5d}\n\n", p.lid_panels);
  s += fmt::format(" XBODY = {:11.4f} YBODY = {:11.4f} ZBODY = {:11.4f} PHIBODY = {:7.2f}\n", p.origin.x(),
                   p.origin.y(), p.origin.z(), p.yaw_deg);
  s += fmt::format(" Volumes (VOLX,VOLY,VOLZ):      {:14.6E} {:14.6E} {:14.6E}\n", p.volume, p.volume, p.volume);
  s += fmt::format(" Center of Buoyancy (Xb,Yb,Zb): {:14.6E} {:14.6E} {:14.6E}\n", p.centre_of_buoyancy.x(),
                   p.centre_of_buoyancy.y(), p.centre_of_buoyancy.z());
  if (db.hydrostatic_stiffness.size() > 0) {
    const auto c = [&](int i, int j) {
      return db.hydrostatic_stiffness(o + i, o + j) / (db.rho * db.g * std::pow(db.ulen, 2 + rotations(i, j)));
    };
    s += " Hydrostatic and gravitational restoring coefficients:\n";
    s += fmt::format(" C(3,3),C(3,4),C(3,5): {:14.6E} {:14.6E} {:14.6E}\n", c(2, 2), c(2, 3), c(2, 4));
    s += fmt::format(" C(4,4),C(4,5),C(4,6):                {:14.6E} {:14.6E} {:14.6E}\n", c(3, 3), c(3, 4), c(3, 5));
    s += fmt::format("        C(5,5),C(5,6):                               {:14.6E} {:14.6E}\n", c(4, 4), c(4, 5));
  }
  s += fmt::format(" Center of Gravity  (Xg,Yg,Zg): {:14.6E} {:14.6E} {:14.6E}\n\n", p.cog.x(), p.cog.y(), p.cog.z());
  if (db.mass_matrix.size() > 0)
    s += " Global body and external mass matrix:\n" + matrix_rows(db.mass_matrix, o) + "\n";
  if (db.external_stiffness.size() > 0 && !db.external_stiffness.block(o, o, 6, 6).isZero(0))
    s += " Global external stiffness matrix    :\n" + matrix_rows(db.external_stiffness, o) + "\n";
  return s;
}

std::string out_limit(const HydroDatabase& db, const solver::FrequencyResult& r, bool zero) {
  const int n = db.dof_count();
  std::string s = std::string(kStars) + "\n" +
                  (zero ? " Wave period = infinite                                 Wavenumber = zero\n"
                        : " Wave period = zero                                     Wavenumber = infinite\n") +
                  kDashes + "\n\n    ADDED-MASS COEFFICIENTS\n     I     J         A(I,J)\n\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      s += fmt::format("{:6d}{:6d} {:14.6E}\n", i + 1, j + 1,
                       r.added_mass(i, j) / (db.rho * std::pow(db.ulen, 3 + rotations(i, j))));
  return s + "\n\n";
}

/// One "Wave Heading" block of moduli and phases (WAMIT's conjugate values / scale(i)).
template <class Scale>
std::string heading_block(const HydroDatabase& db, double beta, const Eigen::RowVectorXcd& v, Scale scale) {
  std::string s = fmt::format("  Wave Heading (deg) : {:10.4f}\n\n     I     Mod[Xh(I)]     Pha[Xh(I)]\n\n", beta);
  for (int i = 0; i < db.dof_count(); ++i) {
    const std::complex<double> w = std::conj(v(i)) / scale(i);
    s += fmt::format("{:6d} {:14.6E} {:12.4f}\n", i + 1, std::abs(w),
                     std::abs(w) > 0 ? std::arg(w) * 180 / std::numbers::pi : 0.0);
  }
  return s + "\n\n";
}

std::string out_frequency(const HydroDatabase& db, std::size_t k) {
  const solver::FrequencyResult& r = db.results[k];
  const int n = db.dof_count();
  std::string s = std::string(kStars) + "\n" +
                  fmt::format(" Wave period (sec) = {:13.6E}        Wavenumber (kL) = {:13.6E}\n", period_of(r.omega),
                              r.wavenumber * db.ulen) +
                  kDashes +
                  "\n\n    ADDED-MASS AND DAMPING COEFFICIENTS\n     I     J         A(I,J)         B(I,J)\n\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double nd = db.rho * std::pow(db.ulen, 3 + rotations(i, j));
      s += fmt::format("{:6d}{:6d} {:14.6E} {:14.6E}\n", i + 1, j + 1, r.added_mass(i, j) / nd,
                       r.damping(i, j) / (nd * r.omega));
    }
  s += "\n\n\n\n";
  if (r.excitation.size() > 0) {
    s += "    DIFFRACTION EXCITING FORCES AND MOMENTS\n\n";
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      s += heading_block(db, db.headings_deg[h], r.excitation.row(static_cast<Eigen::Index>(h)),
                         [&](int i) { return db.rho * db.g * std::pow(db.ulen, rotational(i) ? 3 : 2); });
  }
  if (k < db.raos.size()) {
    s += "    RESPONSE AMPLITUDE OPERATORS\n\n";
    for (std::size_t h = 0; h < db.headings_deg.size(); ++h)
      s += heading_block(db, db.headings_deg[h], db.raos[k].row(static_cast<Eigen::Index>(h)),
                         [&](int i) { return rotational(i) ? 1.0 / db.ulen : 1.0; });
  }
  return s;
}

}  // namespace

std::string wamit_out_text(const HydroDatabase& db) {
  check_sizes(db);
  SEABEM_REQUIRE(db.body_summaries.size() == db.body_names.size(), "WAMIT .out: one body summary per body expected");
  std::string s = out_header(db);
  for (std::size_t b = 0; b < db.body_names.size(); ++b) s += out_body(db, b);
  s += std::string("\n") + kDashes + "                            Output from  WAMIT\n" + kDashes + "\n";
  if (db.zero_frequency) s += out_limit(db, *db.zero_frequency, true);
  if (db.infinite_frequency) s += out_limit(db, *db.infinite_frequency, false);
  for (std::size_t k = 0; k < db.results.size(); ++k)
    if (db.results[k].ok) s += out_frequency(db, k);
  return s + kStars;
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
  if (!db.body_summaries.empty()) put(".out", wamit_out_text(db));
  return written;
}

}  // namespace seabem::io
