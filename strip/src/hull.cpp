// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/strip/hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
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
    const double area = contour_area(c);
    double ym = 0, zm = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec2& a = c[k];
      const Vec2& b = c[(k + 1) % c.size()];
      const double cross = a.x() * b.y() - b.x() * a.y();
      ym += cross * (a.x() + b.x()) / 6, zm += cross * (a.y() + b.y()) / 6;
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

/// rho g int (u_z + y u_roll) (n_y, n_z, y n_z - z n_y) dl over the section's contours, as a 3x3 on
/// u = (sway, heave, roll), normals into the fluid (segments_of's orientation rule: the contour's
/// shoelace sign). Exact: the integrands are at most quadratic along each straight segment (Simpson).
Eigen::Matrix3d section_hydrostatics(const Section& s, double rho, double g) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (const auto& c : s.contours) {
    const double sign = contour_area(c) < 0 ? 1.0 : -1.0;  // clockwise: outward = tangent turned anticlockwise
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      const Vec2 a = c[k], b = c[k + 1], t = b - a;
      const Vec2 n = sign * Vec2(-t.y(), t.x());  // times the segment's length
      for (const auto& [f, w] : {std::pair{0.0, 1.0 / 6}, std::pair{0.5, 4.0 / 6}, std::pair{1.0, 1.0 / 6}}) {
        const Vec2 p = a + f * t;
        const Eigen::Vector3d nj(n.x(), n.y(), p.x() * n.y() - p.y() * n.x());
        h.col(1) += w * nj;
        h.col(2) += w * p.x() * nj;
      }
    }
  }
  return rho * g * h;
}

}  // namespace

namespace {

/// The Lewis form of a contour (its waterline breadth, draft and area, centred on its waterline),
/// the area coefficient moved towards pi/4 until a Lewis form exists, or the contour as cut when
/// none does; adjusted counts the contours moved or kept.
std::vector<Vec2> lewis_contour(const std::vector<Vec2>& c, int segments, int& adjusted) {
  const double y0 = std::min(c.front().x(), c.back().x()), y1 = std::max(c.front().x(), c.back().x());
  double draft = 0;
  for (const Vec2& p : c) draft = std::max(draft, -p.y());
  const double breadth = y1 - y0, sigma = std::abs(contour_area(c)) / (breadth * draft);
  for (int step = 0; step <= 20; ++step) {
    try {
      const double s = sigma + step / 20.0 * (std::numbers::pi / 4 - sigma);
      std::vector<Vec2> out = lewis_form(breadth, draft, s, segments, 0.5 * (y0 + y1)).contours.front();
      adjusted += step > 0;
      return out;
    } catch (const Error&) {
    }
  }
  ++adjusted;  // no Lewis form for this breadth-draft ratio (a very narrow end section): kept as cut
  return resampled(c, segments);
}

/// The 6 load components (StripCutLoads' convention) about c of a sectional force
/// f = (f_y, f_z, m_x) at x over a length l.
Eigen::Matrix<cplx, 6, 1> sectional_load(const Eigen::Vector3cd& f, double x, double l, const Eigen::Vector3d& c) {
  Eigen::Matrix<cplx, 6, 1> v;
  v << 0, f(0), f(1), f(2) - c.y() * f(1) + c.z() * f(0), (c.x() - x) * f(1), (x - c.x()) * f(0);
  return l * v;
}

/// Z = a + i b / omega_e of a section's solution (3x3; omega_e signed, a and b of |omega_e|).
Eigen::Matrix3cd impedance(const SectionRadiation& r, double omega_e) {
  return r.added_mass.cast<cplx>() + cplx(0, 1 / omega_e) * r.damping.cast<cplx>();
}

}  // namespace

Section StripModel::prepared(const Section& cut) {
  Section c = cut;
  for (auto& contour : c.contours)
    contour = options_.lewis ? lewis_contour(contour, options_.segments_per_contour, lewis_adjusted_)
                             : resampled(contour, options_.segments_per_contour);
  return c;
}

StripModel::StripModel(const Mesh& mesh, const StripOptions& o) : options_(o) {
  x_ = strip_stations(mesh, o, &dx_);
  double largest = 0;
  for (const double x : x_) {
    sections_.push_back(prepared(section_of(mesh, x)));
    largest = std::max(largest, properties(sections_.back()).area);
  }
  mesh_ = mesh;
  vertex_stations_ = section_stations(mesh);
  for (std::size_t k = 0; k + 1 < vertex_stations_.size(); ++k) {
    const GaussRule rule = gauss_legendre(2, vertex_stations_[k], vertex_stations_[k + 1]);
    for (std::size_t q = 0; q < rule.x.size(); ++q) {
      fk_x_.push_back(rule.x[q]), fk_w_.push_back(rule.w[q]);
      fk_sections_.push_back(section_of(mesh, rule.x[q]));
    }
  }
  // A transom: the section just inside the stern end has an area (1 % of the largest or more).
  x_transom_ = x_.front() - 0.5 * dx_;
  if (o.transom_terms) {
    const Section stern = section_of(mesh, transom_cut_x());
    if (!stern.contours.empty() && properties(stern).area > 0.01 * largest) {
      sections_.push_back(prepared(stern));
      transom_ = true;
    }
  }
}

std::vector<double> StripModel::section_x() const {
  std::vector<double> x = x_;
  if (transom_) x.push_back(transom_cut_x());
  return x;
}

StripModel StripModel::with_sections(const std::vector<Section>& cut) const {
  SEABEM_REQUIRE(cut.size() == sections_.size(), "strip theory: one section for each of the model's");
  StripModel m = *this;  // without the cache
  m.lewis_adjusted_ = 0;
  for (std::size_t s = 0; s < cut.size(); ++s) m.sections_[s] = m.prepared(cut[s]);
  return m;
}

const std::vector<SectionRadiation>& StripModel::radiation(double omega) const {
  const auto found = cache_.find(omega);
  if (found != cache_.end()) return found->second;
  std::vector<SectionRadiation> r(sections_.size());  // the stations', then the transom's
  const int n = static_cast<int>(sections_.size());
  const StripOptions& o = options_;
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (sections_[i].contours.empty()) {  // out of the water (a section on the instantaneous waterline)
      r[i].omega = omega, r[i].depth = o.depth, r[i].wave_number = wave_number(omega, o.g, o.depth);
      continue;
    }
    r[i] = radiate(sections_[i], omega, o.rho, o.g, true, o.depth);
    // Reciprocity (a_ij = a_ji) holds to the discretisation error; made exact, so that the sectional
    // forces with speed integrate to the STF coefficients, which take a24 for a42.
    r[i].added_mass = 0.5 * (r[i].added_mass + r[i].added_mass.transpose()).eval();
    r[i].damping = 0.5 * (r[i].damping + r[i].damping.transpose()).eval();
  }
  return cache_.emplace(omega, std::move(r)).first->second;
}

StripCoefficients StripModel::coefficients(double omega) const {
  const std::vector<SectionRadiation>& all = radiation(omega);
  StripCoefficients out;
  out.omega = omega;
  for (std::size_t k = 0; k < x_.size(); ++k) {
    const Eigen::Matrix<double, 3, 6> t = section_motion(x_[k]);
    out.added_mass += dx_ * t.transpose() * all[k].added_mass * t;
    out.damping += dx_ * t.transpose() * all[k].damping * t;
  }
  return out;
}

StripResponse StripModel::forces(double omega, double heading, double speed) const {
  const StripOptions& o = options_;
  StripResponse out;
  out.omega = omega, out.heading = heading, out.speed = speed;
  out.wavenumber = wave_number(omega, o.g, o.depth);
  out.omega_e = encounter_frequency(omega, out.wavenumber, speed, heading);
  SEABEM_REQUIRE(std::abs(out.omega_e) > 1e-6 * omega,
                 "strip theory: the encounter frequency must not vanish (a wave keeping pace with the ship)");
  // The ship overtaking the waves (omega_e < 0): the radiation at |omega_e| with its potentials
  // conjugated (the outgoing solution for exp(-i omega_e t)); a and b are those of |omega_e|.
  const double we = std::abs(out.omega_e);
  const bool overtaking = out.omega_e < 0;
  out.coefficients = coefficients(we);
  out.coefficients.omega = out.omega_e;
  out.froude_krylov.setZero(), out.diffraction.setZero(), out.rao.setZero();
  const std::vector<SectionRadiation>& all = radiation(we);
  Eigen::Vector3d pressure = Eigen::Vector3d::Zero(), waves = Eigen::Vector3d::Zero();  // int b_jj, energy flux
  for (std::size_t s = 0; s < sections_.size(); ++s) {
    const SectionRadiation& r = all[s];
    const double x = station_x(s);
    if (overtaking) {
      SectionRadiation conjugate = r;
      conjugate.psi = r.psi.conjugate();
      out.sections.push_back(excitation(conjugate, out.wavenumber, omega, heading, x, o.rho, o.g));
    } else {
      out.sections.push_back(excitation(r, out.wavenumber, omega, heading, x, o.rho, o.g));
    }
    if (s >= x_.size()) continue;  // the transom: its terms below
    pressure += dx_ * r.damping.diagonal(), waves += dx_ * r.damping_from_waves;
    const Eigen::Matrix<cplx, 6, 3> t = section_motion(x).transpose().cast<cplx>();
    out.diffraction += dx_ * t * out.sections.back().diffraction;
  }
  out.froude_krylov = froude_krylov_between(out, -std::numeric_limits<double>::infinity(),
                                            std::numeric_limits<double>::infinity(), Eigen::Vector3d::Zero());
  for (int j = 0; j < 3; ++j)
    if (pressure(j) > 1e-6 * pressure.maxCoeff() && waves(j) > 0)
      out.energy_mismatch = std::max(out.energy_mismatch, std::abs(pressure(j) / waves(j) - 1));
  StripCoefficients& c = out.coefficients;
  Eigen::MatrixXd a = c.added_mass, b = c.damping;
  solver::stf_correct_coefficients(a, b, speed, out.omega_e);
  c.added_mass = a, c.damping = b;
  Eigen::MatrixXcd d = out.diffraction.transpose();
  solver::stf_correct_diffraction(d, speed, out.omega_e);
  out.diffraction = d.transpose();
  if (transom_ && speed != 0) add_transom_terms(out, all.back());
  return out;
}

Eigen::Matrix<cplx, 3, 6> StripModel::convected_velocity(double x, double omega_e, double speed) {
  Eigen::Matrix<cplx, 3, 6> d = cplx(0, -omega_e) * section_motion(x).cast<cplx>();
  d(0, 5) -= speed, d(1, 4) += speed;  // V = -i we u - U u': u' = (yaw, -pitch, 0)
  return d;
}

void StripModel::add_transom_terms(StripResponse& out, const SectionRadiation& stern) const {
  // The stern's end terms of the convected sectional forces (cut_loads): the radiation force
  // -U Z_A V_A and the diffraction force -(U / (i we)) h_A at x_A, as coefficients
  // (we^2 A + i we B) x = -U T^T Z_A D x and a wave force.
  const double we = out.omega_e, U = out.speed;
  const Eigen::Matrix<cplx, 6, 3> t = section_motion(x_transom_).transpose().cast<cplx>();
  const Eigen::Matrix<cplx, 6, 6> m = -U * t * impedance(stern, we) * convected_velocity(x_transom_, we, U);
  out.coefficients.added_mass += m.real() / (we * we);
  out.coefficients.damping += m.imag() / we;
  out.diffraction -= U / cplx(0, we) * t * out.sections.back().diffraction;
}

StripResponse StripModel::response(double omega, double heading, double speed, const Eigen::Matrix<double, 6, 6>& mass,
                                   const Eigen::Matrix<double, 6, 6>& stiffness, const std::vector<int>& dofs) const {
  StripResponse out = forces(omega, heading, speed);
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

StripCutLoads StripModel::cut_loads(const StripResponse& r, const Eigen::Matrix<cplx, 6, 1>& rao, double cut,
                                    const Eigen::Vector3d& c) const {
  SEABEM_REQUIRE(r.sections.size() == sections_.size(), "strip cut loads: the response is not this model's");
  const std::vector<SectionRadiation>& all = radiation(std::abs(r.omega_e));
  const double we = r.omega_e, U = r.speed;  // signed: a and b of |omega_e| in (we^2 a + i we b) u
  const cplx i(0, 1);
  // Per station: the radiation density i we Z V and the convected Z V (Z = a + i b / we, V the
  // section's velocity with the convection, V = -i we u - U u': sway -i we v - U yaw, heave
  // -i we w + U pitch, roll -i we roll), the diffraction density h.
  std::vector<Eigen::Vector3cd> zv(sections_.size()), h(sections_.size());  // the transom's last
  for (std::size_t s = 0; s < sections_.size(); ++s) {
    const Eigen::Vector3cd v = convected_velocity(station_x(s), we, U) * rao;
    zv[s] = impedance(all[s], we) * v;
    h[s] = r.sections[s].diffraction;
  }
  StripCutLoads out;
  for (auto* v : {&out.froude_krylov, &out.diffraction, &out.radiation, &out.hydrostatic}) v->setZero();
  const auto load = [&](const Eigen::Vector3cd& f, double x, double l) { return sectional_load(f, x, l, c); };
  // A convected term kappa g'(x) (STF's U d/dx): on the aft part a force kappa g(x_c) at the cut,
  // the moments kappa int g_z (My) and -kappa int g_y (Mz), and at a transom the stern's end force
  // -kappa g(x_A) (the transom terms of the integrated coefficients; none without a transom).
  const auto convected = [&](const std::vector<Eigen::Vector3cd>& g, cplx kappa) {
    Eigen::Matrix<cplx, 6, 1> v = kappa * load(interpolated(g, cut), c.x(), 1.0);
    if (transom_ && cut > x_transom_) v -= kappa * load(g.back(), x_transom_, 1.0);
    for (std::size_t s = 0; s < x_.size(); ++s) {
      const double l = std::clamp((cut - (x_[s] - 0.5 * dx_)) / dx_, 0.0, 1.0) * dx_;
      v(4) += kappa * l * g[s](1), v(5) -= kappa * l * g[s](0);
    }
    return v;
  };
  for (std::size_t s = 0; s < x_.size(); ++s) {
    // The share of station s's interval aft of the cut (the midpoint rule's interval) and its centre.
    const double lo = x_[s] - 0.5 * dx_;
    const double l = std::clamp((cut - lo) / dx_, 0.0, 1.0) * dx_;
    if (l <= 0) continue;
    const double centre = lo + 0.5 * l;
    const Eigen::Vector3cd u = section_motion(x_[s]).cast<cplx>() * rao;
    out.diffraction += load(h[s], centre, l);
    out.radiation += load(i * we * zv[s], centre, l);
    out.hydrostatic += load(section_hydrostatics(sections_[s], options_.rho, options_.g).cast<cplx>() * u, centre, l);
  }
  out.froude_krylov = froude_krylov_between(r, -std::numeric_limits<double>::infinity(), cut, c);
  if (U != 0) {
    out.radiation += convected(zv, U);
    out.diffraction += convected(h, U / (i * we));
  }
  return out;
}

Eigen::Matrix<cplx, 6, 1> StripModel::froude_krylov_between(const StripResponse& r, double from, double to,
                                                            const Eigen::Vector3d& c) const {
  const StripOptions& o = options_;
  const auto add = [&](Eigen::Matrix<cplx, 6, 1>& v, const Section& s, double x, double w) {
    v += sectional_load(froude_krylov(s, r.wavenumber, r.omega, r.heading, x, o.depth, o.rho, o.g), x, w, c);
  };
  Eigen::Matrix<cplx, 6, 1> v = Eigen::Matrix<cplx, 6, 1>::Zero();
  for (std::size_t k = 0; k + 1 < vertex_stations_.size(); ++k) {
    const double a = std::max(from, vertex_stations_[k]), b = std::min(to, vertex_stations_[k + 1]);
    if (b <= a) continue;
    if (a == vertex_stations_[k] && b == vertex_stations_[k + 1]) {  // a whole interval: the sections cut once
      for (std::size_t q = 2 * k; q < 2 * k + 2; ++q) add(v, fk_sections_[q], fk_x_[q], fk_w_[q]);
      continue;
    }
    const GaussRule rule = gauss_legendre(2, a, b);  // a cut inside the interval
    for (std::size_t q = 0; q < rule.x.size(); ++q) add(v, section_of(mesh_, rule.x[q]), rule.x[q], rule.w[q]);
  }
  return v;
}

Eigen::Vector3cd StripModel::interpolated(const std::vector<Eigen::Vector3cd>& g, double x) const {
  // Linear between the stations, to zero at the ends of the hull (half an interval beyond the end
  // stations) or, at a transom, to the transom's value.
  const double start = x_.front() - 0.5 * dx_, end = x_.back() + 0.5 * dx_;
  if (x <= start || x >= end) return Eigen::Vector3cd::Zero();
  const Eigen::Vector3cd stern = transom_ ? g.back() : Eigen::Vector3cd::Zero();
  if (x < x_.front()) return stern + (x - start) / (x_.front() - start) * (g.front() - stern);
  if (x >= x_.back()) return (end - x) / (end - x_.back()) * g[x_.size() - 1];  // the bow station, not the transom
  const auto k = static_cast<std::size_t>(std::min<double>(std::floor((x - x_.front()) / dx_), x_.size() - 2.0));
  const double f = (x - x_[k]) / dx_;
  return (1 - f) * g[k] + f * g[k + 1];
}

}  // namespace seabem::strip
