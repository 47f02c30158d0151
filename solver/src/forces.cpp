// SPDX-License-Identifier: GPL-3.0-or-later
// Coefficients, forces and panel pressures of one frequency from the potentials on the full hull
// (docs/solver.md, docs/motions.md). Conventions: exp(-i omega t), normals into the fluid,
// F_i = -int p n_i dS, per unit displacement for radiation and per metre of wave amplitude for
// the excitation. With speed U the pressure is p = rho (i omega_e phi - W . grad phi), W the steady
// flow (uniform stream: W = -U e_x, p = rho (i omega_e phi + U dphi/dx)).
#include <cmath>
#include <numbers>

#include "seabem/core/waves.hpp"
#include "solver_detail.hpp"

namespace seabem::solver::detail {
namespace {

const cplx I(0.0, 1.0);
constexpr double pi = std::numbers::pi;

/// The potential of column c in the wave's own time dependence (conjugated when sign < 0).
Eigen::VectorXcd in_own_time(const Eigen::MatrixXcd& a, int c, double sign) {
  return sign < 0 ? Eigen::VectorXcd(a.col(c).conjugate()) : Eigen::VectorXcd(a.col(c));
}

/// Area-weighted m-terms, 6Nb x hull (Tuck form only).
Eigen::MatrixXd weighted_m(const Geometry& g, const SteadyFlowField* flow) {
  return flow ? Eigen::MatrixXd(flow->m.transpose() * g.hull.areas.asDiagonal()) : Eigen::MatrixXd();
}

void radiation(const Geometry& g, const SolverSettings& s, const Eigen::MatrixXd& Nw, const Eigen::MatrixXd& Mw,
               const Solution& sol, const Eigen::MatrixXcd& grad_w, FrequencyResult& r) {
  const int nd = g.dofs;
  const double w = r.omega, rho = s.rho, U = r.speed;
  const bool waves = r.kind == green::Kind::Wave, tuck = Mw.size() > 0;
  // Per unit displacement phi = -i w phi_v; F = -rho w^2 int (phi_v + i (U/w) grad_w phi_v) n dS
  // (direct), or -rho w^2 [int phi_v n dS - i (U/w) int phi_v m dS] (Tuck form).
  const Eigen::MatrixXcd phi_v = sol.phi.leftCols(nd);
  Eigen::MatrixXcd psi = phi_v;
  if (U != 0 && !tuck) psi += (I * (U / w)) * grad_w.leftCols(nd);
  Eigen::MatrixXcd Irad = Nw.cast<cplx>() * psi;
  if (tuck) Irad -= (I * (U / w)) * (Mw.cast<cplx>() * phi_v);
  r.added_mass = -rho * Irad.real();
  r.damping = waves ? Eigen::MatrixXd(-w * rho * Irad.imag()) : Eigen::MatrixXd::Zero(nd, nd);
  if (!waves || !s.keep_panel_values) return;
  r.radiation_pressure = (rho * w * w) * psi;
  if (tuck) r.radiation_m_pressure = (-I * w * rho * U) * phi_v;
}

void excitation(const Geometry& g, const SolverSettings& s, const Eigen::MatrixXd& Nw, const Eigen::MatrixXd& Mw,
                const Problems& p, const Solution& sol, const Eigen::MatrixXcd& grad_w, FrequencyResult& r) {
  const bool tuck = Mw.size() > 0;
  const int nd = g.dofs, nf = g.hull.panel_count(), nw = static_cast<int>(r.waves.size());
  const double rho = s.rho, U = r.speed;
  r.froude_krylov.resize(nw, nd);
  r.diffraction.resize(nw, nd);
  if (s.keep_panel_values) {
    r.incident_pressure.resize(nf, nw);
    r.diffraction_pressure.resize(nf, nw);
    if (tuck) r.diffraction_m_pressure.resize(nf, nw);
  }
  for (int w = 0; w < nw; ++w) {
    const double sign = p.sign[static_cast<std::size_t>(w)];
    const double we = r.encounter_omega[static_cast<std::size_t>(w)],
                 omega = r.waves[static_cast<std::size_t>(w)].omega;
    const Eigen::VectorXcd phiD = in_own_time(sol.phi, nd + w, sign);
    // Froude-Krylov: rho (i omega_e + U d/dx) phi_0 = i omega rho phi_0 (the wave at its own frequency).
    r.froude_krylov.row(w) = ((-I * omega * rho) * (Nw.cast<cplx>() * p.phi0.col(w))).transpose();
    Eigen::VectorXcd F = (-I * we * rho) * (Nw.cast<cplx>() * phiD);
    Eigen::VectorXcd pD = (I * we * rho) * phiD;
    if (U != 0 && tuck) {
      F -= (rho * U) * (Mw.cast<cplx>() * phiD);
    } else if (U != 0) {
      const Eigen::VectorXcd gD = in_own_time(grad_w, nd + w, sign);
      F += (rho * U) * (Nw.cast<cplx>() * gD);
      pD -= (rho * U) * gD;
    }
    r.diffraction.row(w) = F.transpose();
    if (s.keep_panel_values) {
      r.incident_pressure.col(w) = (I * omega * rho) * p.phi0.col(w);
      r.diffraction_pressure.col(w) = pD;
      if (tuck) r.diffraction_m_pressure.col(w) = (rho * U) * phiD;
    }
  }
  r.excitation = r.froude_krylov + r.diffraction;
}

/// Haskind (Newman 1962), zero speed: X_i = -i omega rho int (phi0 dphi_i/dn - phi_i dphi0/dn) dS.
void haskind(const Geometry& g, const SolverSettings& s, const Problems& p, const Solution& sol, FrequencyResult& r) {
  const Eigen::VectorXcd ar = g.hull.areas.cast<cplx>();
  const Eigen::MatrixXcd W = ar.asDiagonal() * p.phi0;
  const Eigen::MatrixXcd Wd = ar.asDiagonal() * p.dphi0;
  const cplx pf = -I * r.omega * s.rho;
  r.haskind = (pf * (g.normals6.cast<cplx>().transpose() * W - sol.phi.leftCols(g.dofs).transpose() * Wd)).transpose();
}

}  // namespace

void compute_forces(const Geometry& g, const SolverSettings& s, const Problems& p, const Solution& sol,
                    const SteadyFlowField* flow, const Eigen::MatrixXcd& grad_w, FrequencyResult& r) {
  const Eigen::MatrixXd Nw = g.normals6.transpose() * g.hull.areas.asDiagonal();  // 6Nb x nf
  const Eigen::MatrixXd Mw = s.speed_pressure == SpeedPressure::Tuck ? weighted_m(g, flow) : Eigen::MatrixXd();
  radiation(g, s, Nw, Mw, sol, grad_w, r);
  if (r.waves.empty()) return;
  excitation(g, s, Nw, Mw, p, sol, grad_w, r);
  if (s.haskind && r.speed == 0) haskind(g, s, p, sol, r);
}

Eigen::MatrixXd kochin_damping(const Geometry& g, const SolverSettings& s, double omega, double k,
                               const Eigen::MatrixXcd& phi) {
  // Kochin function from Green's representation of the computed potential on the hull (the
  // equivalent source density dphi/dn - phi d/dn_xi) and the propagating mode of G,
  // G ~ 2 pi i C Z(z) Z(zeta) H0(k R) (John 1950; Z = cosh k(z+h)/cosh kh,
  // C = k^2 / (h k^2 sech^2 kh + K); deep water Z = e^{kz}, C = K):
  //   H_j(theta) = int (n_j Z - phi_j k (Z' n_z - i Z (n_x cos + n_y sin))) e^{-i k (x cos + y sin)} dS,
  // and the energy flux through a far cylinder gives
  //   B_ij = rho omega C^2 N / (2 pi) int_0^{2 pi} Re(H_i conj(H_j)) dtheta,  N = int_{-h}^0 Z^2 dz
  // (deep: rho omega K / (4 pi) int ...; cf. Newman 1977, sec. 6.17; docs/solver.md).
  const Mesh& hull = g.hull;
  const int nf = hull.panel_count(), nd = g.dofs;
  const double depth = s.depth, K = omega * omega / s.g;
  const bool deep = !std::isfinite(depth);
  const double th_kh = deep ? 1.0 : std::tanh(k * depth);
  const double sech2 = 1.0 - th_kh * th_kh;
  const double C = deep ? K : k * k / (depth * k * k * sech2 + K);
  const double N = deep ? 1.0 / (2.0 * K) : th_kh / (2.0 * k) + 0.5 * depth * sech2;
  const int na = std::max(8, s.kochin_angles);
  Eigen::VectorXd Zf(nf), Zpf(nf);
  for (int f = 0; f < nf; ++f) wave_profile(k, std::min(hull.centroids(f, 2), 0.0), depth, Zf(f), Zpf(f));
  Eigen::MatrixXcd H(na, nd);
  Eigen::VectorXcd e(nf), dn(nf);
  for (int a = 0; a < na; ++a) {
    const double th = 2.0 * pi * a / na, c = std::cos(th), sn = std::sin(th);
    for (int f = 0; f < nf; ++f) {
      const double x = hull.centroids(f, 0), y = hull.centroids(f, 1);
      const cplx ph = hull.areas(f) * std::exp(-I * (k * (x * c + y * sn)));
      e(f) = ph * Zf(f);
      dn(f) = ph * k * (Zpf(f) * hull.normals(f, 2) - I * Zf(f) * (hull.normals(f, 0) * c + hull.normals(f, 1) * sn));
    }
    H.row(a) = (e.transpose() * g.normals6.cast<cplx>()) - dn.transpose() * phi;
  }
  return (s.rho * omega * C * C * N / (2.0 * pi) * (2.0 * pi / na)) * (H.adjoint() * H).real().transpose();
}

}  // namespace seabem::solver::detail
