// SPDX-License-Identifier: GPL-3.0-or-later
#include "motion_system.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "seabem/error.hpp"

namespace seabem::app {
namespace {

double natural_frequency(double c, double m, int i, const FrequencyDatabase& db) {
  const auto a = [&](double w) { return interpolate(db, w).added_mass(i, i); };
  double prev_w = 0, prev_f = 0;
  for (const auto& r : db.results) {
    if (!r.ok) continue;
    const double f = c - r.omega * r.omega * (m + r.added_mass(i, i));
    if (prev_w > 0 && prev_f > 0 && f <= 0) {
      // Root of C - w^2 (M + A(w)) with A linearly interpolated between the two solved
      // frequencies (the same interpolation as the motions), by bisection.
      double lo = prev_w, hi = r.omega;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (c - mid * mid * (m + a(mid)) > 0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    prev_w = r.omega;
    prev_f = f;
  }
  double w = std::sqrt(c / m);
  for (int it = 0; it < 50 && std::isfinite(w); ++it) {
    const double mm = m + a(w);
    w = mm > 0 ? std::sqrt(c / mm) : std::numeric_limits<double>::quiet_NaN();
  }
  return w;
}

std::string matrix_source(const char* card, const std::vector<BodySpec>& bodies, bool damping) {
  bool any = false;
  for (const auto& b : bodies) any = any || !(damping ? b.extra_damping : b.extra_stiffness).isZero(0);
  return any ? fmt::format("{} cards of the deck", card) : fmt::format("zero (no {} card)", card);
}

}  // namespace

bool MotionSystem::any_fixed() const { return std::find(fixed.begin(), fixed.end(), true) != fixed.end(); }

Eigen::RowVectorXcd motion_response(const MotionSystem& s, double omega_e, const Eigen::MatrixXd& A,
                                    const Eigen::MatrixXd& B, const Eigen::RowVectorXcd& F) {
  if (!s.any_fixed())
    return solver::motion_response(omega_e, A, B, F, s.mass, s.stiffness, s.external_damping, s.external_stiffness);
  std::vector<Eigen::Index> free;
  for (Eigen::Index i = 0; i < s.mass.rows(); ++i)
    if (!s.fixed[static_cast<std::size_t>(i)]) free.push_back(i);
  Eigen::RowVectorXcd x = Eigen::RowVectorXcd::Zero(s.mass.rows());
  if (free.empty()) return x;
  const auto reduced = [&](const Eigen::MatrixXd& M) -> Eigen::MatrixXd { return M(free, free); };
  const Eigen::RowVectorXcd f = F(free);
  x(free) = solver::motion_response(omega_e, reduced(A), reduced(B), f, reduced(s.mass), reduced(s.stiffness),
                                    reduced(s.external_damping), reduced(s.external_stiffness));
  return x;
}

Eigen::RowVectorXcd external_force(const MotionSystem& s, double omega_e, const Eigen::RowVectorXcd& x, int body) {
  const std::complex<double> iw(0.0, omega_e);
  const Eigen::MatrixXcd E = iw * s.external_damping.middleRows(6 * body, 6).cast<std::complex<double>>() -
                             s.external_stiffness.middleRows(6 * body, 6).cast<std::complex<double>>();
  return x * E.transpose();
}

std::vector<double> natural_frequencies(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C,
                                        const FrequencyDatabase& db) {
  std::vector<double> natural(static_cast<std::size_t>(M.rows()), std::numeric_limits<double>::quiet_NaN());
  if (!db.any_ok()) return natural;
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    if (C(i, i) > 0)
      natural[static_cast<std::size_t>(i)] = natural_frequency(C(i, i), M(i, i), static_cast<int>(i), db);
  return natural;
}

namespace {

/// The blocks coupling two bodies (a WAMIT .frc's EXDAMP / EXSTIF between bodies) added as they are.
void add_coupling(const Eigen::MatrixXd& coupling, Eigen::MatrixXd& matrix, std::string& source) {
  if (coupling.size() == 0 || coupling.isZero(0)) return;
  SEABEM_REQUIRE(coupling.rows() == matrix.rows() && coupling.cols() == matrix.cols(),
                 "coupling matrix of the WAMIT .frc: wrong size for the run's bodies");
  matrix += coupling;
  source += "; the blocks coupling the bodies from the WAMIT .frc (EXDAMP / EXSTIF), moved to the CoGs";
}

}  // namespace

MotionSystem motion_system(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& db) {
  const int n = bodies.dof_count();
  MotionSystem s;
  s.mass = Eigen::MatrixXd::Zero(n, n);
  s.stiffness = s.external_damping = s.external_stiffness = s.mass;
  std::string mass_cards;
  s.fixed.assign(static_cast<std::size_t>(n), false);
  for (std::size_t b = 0; b < bodies.bodies.size(); ++b) {
    const auto o = static_cast<Eigen::Index>(6 * b);
    if (cfg.bodies[b].fixed) std::fill_n(s.fixed.begin() + o, 6, true);
    s.mass.block<6, 6>(o, o) = bodies.bodies[b].mass_matrix;
    s.stiffness.block<6, 6>(o, o) = bodies.bodies[b].hydro.stiffness;
    s.external_damping.block<6, 6>(o, o) = cfg.bodies[b].extra_damping;
    s.external_stiffness.block<6, 6>(o, o) = cfg.bodies[b].extra_stiffness;
    mass_cards +=
        fmt::format("{}body '{}': {}{}", b ? "; " : "", bodies.bodies[b].spec.name, bodies.bodies[b].mass_source,
                    cfg.bodies[b].fixed ? " (held fixed by FIXD: no motion DOFs, its RAOs are zero)" : "");
  }
  s.mass_source = "the deck's mass properties, rigid-body mass matrix about the CoG (" + mass_cards + ")";
  s.stiffness_source = kStiffnessSource;
  s.external_stiffness_source = matrix_source("FISK", cfg.bodies, false);
  s.damping_source = matrix_source("FIDP", cfg.bodies, true);
  add_coupling(cfg.coupling_damping, s.external_damping, s.damping_source);
  add_coupling(cfg.coupling_stiffness, s.external_stiffness, s.external_stiffness_source);
  s.natural_frequencies = natural_frequencies(s.mass, s.stiffness + s.external_stiffness, db);
  for (std::size_t i = 0; i < s.fixed.size(); ++i)
    if (s.fixed[i]) s.natural_frequencies[i] = std::numeric_limits<double>::quiet_NaN();
  // Roll damping as a fraction of critical: B44 = 2 zeta sqrt(C44 (I44 + A44(omega_n))).
  for (std::size_t b = 0; b < bodies.bodies.size(); ++b) {
    const double zeta = cfg.bodies[b].roll_damping_fraction;
    const auto i = static_cast<Eigen::Index>(6 * b + 3);
    const double wn = s.natural_frequencies[static_cast<std::size_t>(i)];
    if (zeta <= 0 || std::isnan(wn)) continue;
    const double add = 2 * zeta *
                       std::sqrt((s.stiffness(i, i) + s.external_stiffness(i, i)) *
                                 (s.mass(i, i) + interpolate(db, wn).added_mass(i, i)));
    s.external_damping(i, i) += add;
    s.damping_source += fmt::format(
        "; body '{}': FIDP ROLL {:g} of critical at the natural roll frequency {:.4g} "
        "rad/s adds {:.6g} N m s to B_ext44",
        cfg.bodies[b].name, zeta, wn, add);
  }
  return s;
}

}  // namespace seabem::app
