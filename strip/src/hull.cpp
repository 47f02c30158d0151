// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/strip/hull.hpp"

#include <algorithm>
#include <cmath>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/mesh/sections.hpp"
#include "seabem/solver/solver.hpp"
#include "seabem/solver/stf.hpp"

namespace seabem::strip {

Section section_of(const Mesh& mesh, double x) { return Section{cut_at_x(mesh, x)}; }

SectionProperties properties(const Section& s) {
  SectionProperties p;
  for (const auto& c : s.contours) {
    // The contour closed along z = 0 (its ends are on the waterline): area and first moments by
    // the shoelace formulas, taken positive for the region below the waterline.
    double area = 0, ym = 0, zm = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec2& a = c[k];
      const Vec2& b = c[(k + 1) % c.size()];
      const double cross = a.x() * b.y() - b.x() * a.y();
      area += cross / 2, ym += cross * (a.x() + b.x()) / 6, zm += cross * (a.y() + b.y()) / 6;
    }
    const double sign = area < 0 ? -1 : 1;
    p.area += sign * area, p.y_moment += sign * ym, p.z_moment += sign * zm;
    const double y0 = std::min(c.front().x(), c.back().x()), y1 = std::max(c.front().x(), c.back().x());
    p.breadth += y1 - y0;
    p.waterline_y += (y1 * y1 - y0 * y0) / 2;
    p.waterline_y2 += (y1 * y1 * y1 - y0 * y0 * y0) / 3;
  }
  return p;
}

StripHydrostatics strip_hydrostatics(const Mesh& mesh, const Eigen::Vector3d& cog, double rho, double g) {
  const std::vector<double> stations = section_stations(mesh);
  SEABEM_REQUIRE(stations.size() >= 2, "strip hydrostatics: the mesh has no length");
  // int over x of: S, S y_c, S z_c, b, x b, x^2 b, int y, x int y, int y^2, x S
  Eigen::Matrix<double, 10, 1> sum = Eigen::Matrix<double, 10, 1>::Zero();
  for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
    const GaussRule rule = gauss_legendre(2, stations[k], stations[k + 1]);
    for (std::size_t q = 0; q < rule.x.size(); ++q) {
      const double x = rule.x[q];
      const SectionProperties p = properties(section_of(mesh, x));
      Eigen::Matrix<double, 10, 1> f;
      f << p.area, p.y_moment, p.z_moment, p.breadth, x * p.breadth, x * x * p.breadth, p.waterline_y,
          x * p.waterline_y, p.waterline_y2, x * p.area;  // S quadratic between stations, x S cubic
      sum += rule.w[q] * f;
    }
  }
  StripHydrostatics h;
  const double v = sum(0);
  h.volume = v;
  h.centre_of_buoyancy = Eigen::Vector3d(sum(9) / v, sum(1) / v, sum(2) / v);
  const double rg = rho * g, mg = rho * v * g;
  const Eigen::Vector3d& b = h.centre_of_buoyancy;
  auto& c = h.stiffness;
  c(2, 2) = rg * sum(3);
  c(2, 3) = c(3, 2) = rg * sum(6);
  c(2, 4) = c(4, 2) = -rg * sum(4);
  c(3, 3) = rg * (sum(8) + v * b.z()) - mg * cog.z();
  c(4, 4) = rg * (sum(5) + v * b.z()) - mg * cog.z();
  c(3, 4) = c(4, 3) = -rg * sum(7);
  c(3, 5) = -rg * v * b.x() + mg * cog.x();
  c(4, 5) = -rg * v * b.y() + mg * cog.y();
  return h;
}

std::vector<Vec2> resampled(const std::vector<Vec2>& c, int segments) {
  SEABEM_REQUIRE(c.size() >= 2 && segments >= 1, "resampled: a contour needs two points and a segment");
  std::vector<double> s{0};  // arc length at each point
  for (std::size_t k = 1; k < c.size(); ++k) s.push_back(s.back() + (c[k] - c[k - 1]).norm());
  SEABEM_REQUIRE(s.back() > 0, "resampled: a contour of zero length");
  std::vector<Vec2> out{c.front()};
  std::size_t k = 1;
  for (int j = 1; j < segments; ++j) {
    const double target = s.back() * j / segments;
    while (k + 1 < c.size() && s[k] < target) ++k;
    const double piece = s[k] - s[k - 1];
    const double f = piece > 0 ? (target - s[k - 1]) / piece : 0.0;
    out.push_back(c[k - 1] + f * (c[k] - c[k - 1]));
  }
  out.push_back(c.back());
  return out;
}

std::vector<double> strip_stations(const Mesh& mesh, const StripOptions& o, double* interval) {
  const std::vector<double> ends = section_stations(mesh);
  const double dx = (ends.back() - ends.front()) / o.stations;
  if (interval) *interval = dx;
  std::vector<double> x;
  for (int k = 0; k < o.stations; ++k) x.push_back(ends.front() + (k + 0.5) * dx);
  return x;
}

namespace {

/// The section DOFs (sway, heave, roll) moved by each global DOF at x: sway + x yaw, heave - x pitch, roll.
Eigen::Matrix<double, 3, 6> section_motion(double x) {
  Eigen::Matrix<double, 3, 6> t = Eigen::Matrix<double, 3, 6>::Zero();
  t(0, 1) = 1, t(0, 5) = x;
  t(1, 2) = 1, t(1, 4) = -x;
  t(2, 3) = 1;
  return t;
}

/// The sections of the mesh at the stations' midpoints, resampled, with each one's x and the interval.
struct Stations {
  std::vector<double> x;
  std::vector<Section> sections;
  double dx = 0;
};

Stations stations_of(const Mesh& mesh, const StripOptions& o) {
  Stations s;
  s.x = strip_stations(mesh, o, &s.dx);
  for (const double x : s.x) {
    Section c = section_of(mesh, x);
    for (auto& contour : c.contours) contour = resampled(contour, o.segments_per_contour);
    s.sections.push_back(std::move(c));
  }
  return s;
}

/// Every station's radiation at omega, the sections solved in parallel (OpenMP).
std::vector<SectionRadiation> radiate_all(const Stations& st, double omega, const StripOptions& o) {
  std::vector<SectionRadiation> r(st.x.size());
  const int n = static_cast<int>(st.x.size());
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < n; ++k)
    r[static_cast<std::size_t>(k)] = radiate(st.sections[static_cast<std::size_t>(k)], omega, o.rho, o.g);
  return r;
}

}  // namespace

StripCoefficients strip_radiation(const Mesh& mesh, double omega, const StripOptions& o) {
  const Stations st = stations_of(mesh, o);
  const std::vector<SectionRadiation> all = radiate_all(st, omega, o);
  StripCoefficients out;
  out.omega = omega;
  for (std::size_t k = 0; k < st.x.size(); ++k) {
    const SectionRadiation& r = all[k];
    const Eigen::Matrix<double, 3, 6> t = section_motion(st.x[k]);
    out.added_mass += st.dx * t.transpose() * r.added_mass * t;
    out.damping += st.dx * t.transpose() * r.damping * t;
  }
  return out;
}

StripResponse strip_forces(const Mesh& mesh, double omega, double heading, double speed, const StripOptions& o) {
  const double k = omega * omega / o.g;
  StripResponse out;
  out.omega = omega, out.heading = heading;
  out.omega_e = encounter_frequency(omega, k, speed, heading);
  SEABEM_REQUIRE(out.omega_e > 0, "strip theory: the encounter frequency must be positive (waves not overtaking)");
  const Stations st = stations_of(mesh, o);
  StripCoefficients& c = out.coefficients;
  c.omega = out.omega_e;
  out.froude_krylov.setZero(), out.diffraction.setZero(), out.rao.setZero();
  const std::vector<SectionRadiation> all = radiate_all(st, out.omega_e, o);
  Eigen::Vector3d pressure = Eigen::Vector3d::Zero(), waves = Eigen::Vector3d::Zero();  // int b_jj, energy flux
  for (std::size_t s = 0; s < st.x.size(); ++s) {
    const SectionRadiation& r = all[s];
    pressure += st.dx * r.damping.diagonal(), waves += st.dx * r.damping_from_waves;
    const SectionExcitation e = excitation(r, k, omega, heading, st.x[s], o.rho, o.g);
    const Eigen::Matrix<double, 3, 6> t = section_motion(st.x[s]);
    c.added_mass += st.dx * t.transpose() * r.added_mass * t;
    c.damping += st.dx * t.transpose() * r.damping * t;
    out.froude_krylov += st.dx * t.transpose().cast<cplx>() * e.froude_krylov;
    out.diffraction += st.dx * t.transpose().cast<cplx>() * e.diffraction;
  }
  for (int j = 0; j < 3; ++j)
    if (pressure(j) > 1e-6 * pressure.maxCoeff() && waves(j) > 0)
      out.energy_mismatch = std::max(out.energy_mismatch, std::abs(pressure(j) / waves(j) - 1));
  Eigen::MatrixXd a = c.added_mass, b = c.damping;
  solver::stf_correct_coefficients(a, b, speed, out.omega_e);
  c.added_mass = a, c.damping = b;
  Eigen::MatrixXcd d = out.diffraction.transpose();
  solver::stf_correct_diffraction(d, speed, out.omega_e);
  out.diffraction = d.transpose();
  return out;
}

StripResponse strip_response(const Mesh& mesh, double omega, double heading, double speed,
                             const Eigen::Matrix<double, 6, 6>& mass, const Eigen::Matrix<double, 6, 6>& stiffness,
                             const std::vector<int>& dofs, const StripOptions& o) {
  StripResponse out = strip_forces(mesh, omega, heading, speed, o);
  const Eigen::MatrixXd a = out.coefficients.added_mass, b = out.coefficients.damping;
  const int n = static_cast<int>(dofs.size());
  Eigen::MatrixXd ms(n, n), as(n, n), bs(n, n), cs(n, n);
  Eigen::RowVectorXcd fs(n);
  for (int i = 0; i < n; ++i) {
    fs(i) = out.froude_krylov(dofs[i]) + out.diffraction(dofs[i]);
    for (int j = 0; j < n; ++j) {
      ms(i, j) = mass(dofs[i], dofs[j]), as(i, j) = a(dofs[i], dofs[j]);
      bs(i, j) = b(dofs[i], dofs[j]), cs(i, j) = stiffness(dofs[i], dofs[j]);
    }
  }
  const Eigen::RowVectorXcd x = solver::motion_response(out.omega_e, as, bs, fs, ms, cs);
  for (int i = 0; i < n; ++i) out.rao(dofs[i]) = x(i);
  return out;
}

StripVerticalLoads strip_vertical_loads(const Mesh& mesh, const StripResponse& r,
                                        const std::function<double(double)>& mass_per_length,
                                        const std::vector<double>& cuts, const StripOptions& o) {
  const Stations st = stations_of(mesh, o);
  const std::vector<SectionRadiation> all = radiate_all(st, r.omega_e, o);
  const double k = r.omega * r.omega / o.g, we = r.omega_e;
  std::vector<cplx> q(st.x.size());  // the sectional load, N/m per metre of amplitude
  for (std::size_t s = 0; s < st.x.size(); ++s) {
    const SectionExcitation e = excitation(all[s], k, r.omega, r.heading, st.x[s], o.rho, o.g);
    const cplx w = r.rao(2) - st.x[s] * r.rao(4);
    const double b = properties(st.sections[s]).breadth;
    q[s] = e.froude_krylov(1) + e.diffraction(1) +
           (we * we * all[s].added_mass(1, 1) + cplx(0, we) * all[s].damping(1, 1)) * w - o.rho * o.g * b * w +
           we * we * mass_per_length(st.x[s]) * w;
  }
  StripVerticalLoads out;
  out.cuts = cuts;
  out.shear = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(cuts.size()));
  out.bending = out.shear;
  for (std::size_t c = 0; c < cuts.size(); ++c)
    for (std::size_t s = 0; s < st.x.size(); ++s) {
      // The share of station s's interval aft of the cut (the midpoint rule's interval).
      const double lo = st.x[s] - 0.5 * st.dx;
      const double part = std::clamp((cuts[c] - lo) / st.dx, 0.0, 1.0);
      if (part <= 0) continue;
      const double centre = lo + 0.5 * part * st.dx;  // of the share
      out.shear(static_cast<Eigen::Index>(c)) += q[s] * part * st.dx;
      out.bending(static_cast<Eigen::Index>(c)) += q[s] * part * st.dx * (cuts[c] - centre);
    }
  return out;
}

}  // namespace seabem::strip
