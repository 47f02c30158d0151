// SPDX-License-Identifier: GPL-3.0-or-later
// The close-fit source method for a 2-D section (section.hpp).
#include "seabem/strip/section.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"

namespace seabem::strip {
namespace {

constexpr double kPi = std::numbers::pi;

/// A straight segment: ends, midpoint, length, unit tangent and unit normal into the fluid.
struct Segment {
  Vec2 a, b, mid, tangent, normal;
  double length = 0;
};

/// The segments of the contours, normals out of the region each contour closes with the waterline.
std::vector<Segment> segments_of(const Section& s) {
  std::vector<Segment> out;
  for (const auto& c : s.contours) {
    SEABEM_REQUIRE(c.size() >= 2, "section: a contour needs at least two points");
    double area = 0;  // shoelace area of the contour closed along z = 0
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec2& p = c[k];
      const Vec2& q = c[(k + 1) % c.size()];
      area += p.x() * q.y() - q.x() * p.y();
    }
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      Segment g;
      g.a = c[k], g.b = c[k + 1], g.mid = 0.5 * (g.a + g.b), g.length = (g.b - g.a).norm();
      SEABEM_REQUIRE(g.length > 0, "section: two consecutive points coincide");
      SEABEM_REQUIRE(g.a.y() <= 1e-12 && g.b.y() <= 1e-12, "section: a point lies above the waterline z = 0");
      g.tangent = (g.b - g.a) / g.length;
      // Clockwise (area < 0): outward = the tangent turned anticlockwise; anticlockwise: clockwise.
      g.normal = area < 0 ? Vec2(-g.tangent.y(), g.tangent.x()) : Vec2(g.tangent.y(), -g.tangent.x());
      out.push_back(g);
    }
  }
  return out;
}

/// int over the segment of ln|p - q| ds and its gradient in p, in closed form (the in-plane part of
/// the gradient excluded on the segment itself: the caller adds the jump).
struct LogIntegral {
  double value = 0;
  Vec2 gradient = Vec2::Zero();
};

LogIntegral log_integral(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double length = (b - a).norm();
  const Vec2 e = (b - a) / length, m(-e.y(), e.x());
  const double u = (p - a).dot(e), v = (p - a).dot(m);
  const double t0 = -u, t1 = length - u;
  const bool on_line = std::abs(v) < 1e-13 * length;
  const auto f = [&](double t) {
    const double r2 = t * t + v * v;
    return (r2 > 0 ? 0.5 * t * std::log(r2) : 0.0) - t + (on_line ? 0.0 : v * std::atan(t / v));
  };
  const auto half_log = [&](double t) {
    const double r2 = t * t + v * v;
    return r2 > 0 ? 0.5 * std::log(r2) : 0.0;
  };
  LogIntegral r;
  r.value = f(t1) - f(t0);
  const double du = -(half_log(t1) - half_log(t0));
  const double dv = on_line ? 0.0 : std::atan(t1 / v) - std::atan(t0 / v);
  r.gradient = du * e + dv * m;
  return r;
}

/// The influence of segment j at point p: int G ds and int grad_p G ds (with the image logarithm
/// and the smooth part; the jump of the segment's own ln r excluded).
struct Influence {
  cplx value;
  Vec2c gradient;
};

Influence influence(const DeepGreen2d& green, const Vec2& p, const Segment& s, const GaussRule& rule) {
  const LogIntegral direct = log_integral(p, s.a, s.b);
  const LogIntegral image = log_integral(p, Vec2(s.a.x(), -s.a.y()), Vec2(s.b.x(), -s.b.y()));
  Influence r{direct.value + image.value, (direct.gradient + image.gradient).cast<cplx>()};
  for (std::size_t k = 0; k < rule.x.size(); ++k) {
    const Vec2 q = s.mid + 0.5 * rule.x[k] * s.length * s.tangent;
    const double w = 0.5 * rule.w[k] * s.length;
    r.value += w * green.smooth(p, q);
    r.gradient += w * green.smooth_gradient(p, q);
  }
  return r;
}

/// n_j of the three modes at a segment: sway n_y, heave n_z, roll y n_z - z n_y.
Eigen::Vector3d mode_normals(const Segment& s) {
  return {s.normal.x(), s.normal.y(), s.mid.x() * s.normal.y() - s.mid.y() * s.normal.x()};
}

}  // namespace

Section semicircle(double radius, int segments, double centre_y) {
  Section s;
  s.contours.emplace_back();
  for (int k = 0; k <= segments; ++k) {
    const double theta = -kPi * k / segments;  // from (R, 0) through the keel to (-R, 0)
    s.contours.back().emplace_back(centre_y + radius * std::cos(theta),
                                   k == segments || k == 0 ? 0.0 : radius * std::sin(theta));
  }
  return s;
}

SectionRadiation radiate(const Section& section, double omega, double rho, double g) {
  SEABEM_REQUIRE(omega > 0, "section radiation: omega must be positive");
  const std::vector<Segment> seg = segments_of(section);
  const int n = static_cast<int>(seg.size());
  const DeepGreen2d green(omega * omega / g);
  const GaussRule rule = gauss_legendre(8);
  Eigen::MatrixXcd normal_velocity(n, n), potential(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Influence f = influence(green, seg[i].mid, seg[j], rule);
      potential(i, j) = f.value;
      normal_velocity(i, j) = seg[i].normal.cast<cplx>().dot(f.gradient) + (i == j ? kPi : 0.0);
    }
  Eigen::MatrixXcd rhs(n, 3);
  for (int i = 0; i < n; ++i) rhs.row(i) = mode_normals(seg[i]).cast<cplx>().transpose();
  // psi_j: d psi_j / dn = n_j (phi_j = -i omega psi_j per unit displacement).
  const Eigen::MatrixXcd sigma = normal_velocity.partialPivLu().solve(rhs);
  const Eigen::MatrixXcd psi = potential * sigma;
  SectionRadiation r;
  r.omega = omega;
  // A_ij + (i / omega) B_ij = -rho int psi_j n_i ds.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      cplx force = 0;
      for (int k = 0; k < n; ++k) force += psi(k, j) * mode_normals(seg[k])(i) * seg[k].length;
      r.added_mass(i, j) = -rho * force.real();
      r.damping(i, j) = -rho * omega * force.imag();
    }
  // Far field: psi -> C exp(K z) exp(i K |y|); eta = (i omega / g) phi = (omega^2 / g) psi at z = 0.
  const double k = green.wavenumber();
  for (int j = 0; j < 3; ++j) {
    for (int side = 0; side < 2; ++side) {
      const double dir = side == 0 ? 1.0 : -1.0;
      cplx c = 0;
      for (int m = 0; m < n; ++m)
        for (std::size_t q = 0; q < rule.x.size(); ++q) {
          const Vec2 x = seg[m].mid + 0.5 * rule.x[q] * seg[m].length * seg[m].tangent;
          c += sigma(m, j) * 0.5 * rule.w[q] * seg[m].length * std::exp(cplx(k * x.y(), -dir * k * x.x()));
        }
      r.wave_amplitude(j, side) = (omega * omega / g) * (-2.0 * kPi * cplx(0, 1)) * c;
    }
    r.damping_from_waves(j) = rho * g * g * (std::norm(r.wave_amplitude(j, 0)) + std::norm(r.wave_amplitude(j, 1))) /
                              (2 * omega * omega * omega);
  }
  return r;
}

}  // namespace seabem::strip
