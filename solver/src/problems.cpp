// SPDX-License-Identifier: GPL-3.0-or-later
// Right-hand sides of one frequency on the full hull (docs/motions.md, docs/conventions.md):
// radiation per unit velocity, dphi_j/dn = n_j + i (U / omega_e) m_j (the body condition
// -i omega_e n_j + U m_j per unit displacement, divided by -i omega_e), and diffraction
// dphi_D/dn = -dphi_0/dn with the incident wave at its own frequency and wavenumber, complex-
// conjugated when the wave's encounter frequency is negative (the time-reversed problem at
// |omega_e| is the one with outgoing waves).
#include <Eigen/Geometry>

#include <cmath>

#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "solver_detail.hpp"

namespace seabem::solver::detail {
namespace {

const cplx I(0.0, 1.0);

/// phi_0 = -i g / omega Z(z) exp(i k (x cos b + y sin b)) per metre of amplitude, and dphi_0/dn,
/// at the hull centroids (z clamped to <= 0).
void incident_wave(const Mesh& hull, double g, double depth, const WaveCase& wave, Eigen::Ref<Eigen::VectorXcd> phi0,
                   Eigen::Ref<Eigen::VectorXcd> dphi0) {
  const double k = wave_number(wave.omega, g, depth);
  const double cb = std::cos(wave.beta), sb = std::sin(wave.beta);
  for (int f = 0; f < hull.panel_count(); ++f) {
    const double x = hull.centroids(f, 0), y = hull.centroids(f, 1), z = std::min(hull.centroids(f, 2), 0.0);
    double Z, Zp;
    wave_profile(k, z, depth, Z, Zp);
    const cplx amp = -I * g / wave.omega * std::exp(I * (k * (x * cb + y * sb)));
    const Vec3 n = hull.normal(f);
    phi0(f) = amp * Z;
    dphi0(f) = amp * (I * k * cb * Z * n(0) + I * k * sb * Z * n(1) + k * Zp * n(2));
  }
}

}  // namespace

SteadyFlowField flow_with_m_terms(const Geometry& geometry, const std::vector<RigidBody>& bodies, Points velocity,
                                  const Points& normal_derivative) {
  const Mesh& hull = geometry.hull;
  SteadyFlowField flow;
  flow.m = Eigen::MatrixXd::Zero(hull.panel_count(), geometry.dofs);
  for (int f = 0; f < hull.panel_count(); ++f) {
    const int b = geometry.hull_body(f);
    const Vec3 n = hull.normal(f), w = velocity.row(f).transpose(), dw = normal_derivative.row(f).transpose();
    const Vec3 r = hull.centroid(f) - bodies[static_cast<std::size_t>(b)].reference_point;
    flow.m.block<1, 3>(f, 6 * b) = -dw.transpose();
    flow.m.block<1, 3>(f, 6 * b + 3) = (w.cross(n) - r.cross(dw)).transpose();
  }
  flow.velocity = std::move(velocity);
  return flow;
}

SteadyFlowField uniform_stream(const Geometry& geometry, const std::vector<RigidBody>& bodies) {
  // W = -U e_x, (n . grad) W = 0: m_1..4 = 0, (m_4, m_5, m_6) = (-e_x) x n = (0, n_3, -n_2) per unit U.
  Points w = Points::Zero(geometry.hull.panel_count(), 3);
  w.col(0).setConstant(-1.0);
  return flow_with_m_terms(geometry, bodies, std::move(w), Points::Zero(geometry.hull.panel_count(), 3));
}

Problems make_problems(const Geometry& geometry, const SolverSettings& settings, double omega_e, double speed,
                       const std::vector<WaveCase>& waves, const SteadyFlowField* flow) {
  const Mesh& hull = geometry.hull;
  const int nf = hull.panel_count(), nd = geometry.dofs, nw = static_cast<int>(waves.size());
  Problems p;
  p.radiation = nd;
  p.V.resize(nf, nd + nw);
  p.V.leftCols(nd) = geometry.normals6.cast<cplx>();
  if (speed != 0) {
    SEABEM_REQUIRE(flow != nullptr, "solver: a problem with speed needs the steady flow");
    p.V.leftCols(nd) += (I * (speed / omega_e)) * flow->m.cast<cplx>();
  }
  p.phi0.resize(nf, nw);
  p.dphi0.resize(nf, nw);
  for (int w = 0; w < nw; ++w) {
    const WaveCase& wave = waves[static_cast<std::size_t>(w)];
    SEABEM_REQUIRE(wave.omega > 0 && std::isfinite(wave.omega), "solver: wave frequencies must be positive and finite");
    incident_wave(hull, settings.g, settings.depth, wave, p.phi0.col(w), p.dphi0.col(w));
    const double k = wave_number(wave.omega, settings.g, settings.depth);
    const double we = encounter_frequency(wave.omega, k, speed, wave.beta);
    p.sign.push_back(we < 0 ? -1.0 : 1.0);
    p.V.col(nd + w) = we < 0 ? Eigen::VectorXcd(-p.dphi0.col(w).conjugate()) : Eigen::VectorXcd(-p.dphi0.col(w));
  }
  return p;
}

}  // namespace seabem::solver::detail
