// SPDX-License-Identifier: GPL-3.0-or-later
// Exact panel integrals of 1/r and grad(1/r): Hess & Smith (1964), Newman (1986) edge-log form,
// solid angle by van Oosterom & Strackee (1983); away from the panel degree-5 and degree-3
// quadrature rules (rankine.hpp says where).
#include "seabem/green/rankine.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"

namespace seabem::green {
namespace {

// Degree-5 rule on a triangle (Radon 1948; the 7-point rule of Stroud 1971, T2:5-1), barycentric.
void triangle_rule5(const std::array<Vec3, 4>& v, double area, std::array<PanelQuadPoint, 9>& q) {
  const double r15 = std::sqrt(15.0);
  const double a1 = (6 - r15) / 21, b1 = (9 + 2 * r15) / 21, a2 = (6 + r15) / 21, b2 = (9 - 2 * r15) / 21;
  const double w1 = (155 - r15) / 1200, w2 = (155 + r15) / 1200;
  const double l[7][3] = {
      {1. / 3, 1. / 3, 1. / 3}, {a1, a1, b1}, {a1, b1, a1}, {b1, a1, a1}, {a2, a2, b2}, {a2, b2, a2}, {b2, a2, a2}};
  const double w[7] = {9. / 40, w1, w1, w1, w2, w2, w2};
  for (int i = 0; i < 7; ++i)
    q[static_cast<std::size_t>(i)] = {l[i][0] * v[0] + l[i][1] * v[1] + l[i][2] * v[2], w[i] * area};
}

// n x n Gauss-Legendre rule (n = 2 or 3, seabem::gauss_legendre on [0, 1]) on the bilinear map of
// the flat quad v[0..3].
template <std::size_t N>
int quad_gauss(const std::array<Vec3, 4>& v, int n, std::array<PanelQuadPoint, N>& q) {
  static const GaussRule rule2 = gauss_legendre(2, 0.0, 1.0), rule3 = gauss_legendre(3, 0.0, 1.0);
  const GaussRule& rule = n == 2 ? rule2 : rule3;
  const double* x = rule.x.data();
  const double* w = rule.w.data();
  int k = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double s = x[i], t = x[j];
      const Vec3 xs = (1 - t) * (v[1] - v[0]) + t * (v[2] - v[3]);
      const Vec3 xt = (1 - s) * (v[3] - v[0]) + s * (v[2] - v[1]);
      const Vec3 p = (1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] + s * t * v[2] + (1 - s) * t * v[3];
      q[static_cast<std::size_t>(k++)] = {p, w[i] * w[j] * xs.cross(xt).norm()};
    }
  return k;
}

// Sum of w / |x - xi| and its gradient over a rule.
RankineIntegral rule_sum(const PanelQuadPoint* q, int n, const Vec3& x) {
  double value = 0, gx = 0, gy = 0, gz = 0;
  for (int k = 0; k < n; ++k) {
    const PanelQuadPoint& p = q[k];
    const double dx = x.x() - p.xi.x(), dy = x.y() - p.xi.y(), dz = x.z() - p.xi.z();
    const double ir = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
    const double wi = p.w * ir, wi3 = wi * ir * ir;
    value += wi;
    gx -= wi3 * dx;
    gy -= wi3 * dy;
    gz -= wi3 * dz;
  }
  RankineIntegral out;
  out.value = value;
  out.gradient = Vec3(gx, gy, gz);
  return out;
}

// Signed solid angle of triangle (a, b, c) seen from x, positive on the side of (b-a)x(c-a).
// van Oosterom & Strackee (1983): tan(Omega/2) = R1.(R2xR3) / (r1 r2 r3 + (R1.R2) r3 + ...).
inline double triangle_solid_angle(const Vec3& r1v, const Vec3& r2v, const Vec3& r3v, double r1, double r2, double r3) {
  const double num = r1v.dot(r2v.cross(r3v));
  const double den = r1 * r2 * r3 + r1v.dot(r2v) * r3 + r1v.dot(r3v) * r2 + r2v.dot(r3v) * r1;
  // R_i = v_i - x: the triple product is negative when x is on the positive side.
  return -2.0 * std::atan2(num, den);
}

}  // namespace

PanelGeometry make_panel_geometry(const std::array<Vec3, 4>& vin, int nv) {
  SEABEM_REQUIRE(nv == 3 || nv == 4, "panel with " + std::to_string(nv) + " vertices");
  PanelGeometry p;
  Vec3 cr;
  if (nv == 3) {
    cr = (vin[1] - vin[0]).cross(vin[2] - vin[0]);
    p.plane_point = (vin[0] + vin[1] + vin[2]) / 3.0;
  } else {
    cr = (vin[2] - vin[0]).cross(vin[3] - vin[1]);
    // Same centroid as mesh.cpp (area-weighted over (v0,v1,v2), (v0,v2,v3)) so that a field
    // point at the mesh centroid is exactly in the plane.
    const double a1 = 0.5 * (vin[1] - vin[0]).cross(vin[2] - vin[0]).norm();
    const double a2 = 0.5 * (vin[2] - vin[0]).cross(vin[3] - vin[0]).norm();
    p.plane_point = a1 + a2 > 0
                        ? Vec3((a1 * (vin[0] + vin[1] + vin[2]) + a2 * (vin[0] + vin[2] + vin[3])) / (3.0 * (a1 + a2)))
                        : Vec3(0.25 * (vin[0] + vin[1] + vin[2] + vin[3]));
  }
  const double len = cr.norm();
  if (!(len > 0)) {  // degenerate panel: integrals are zero
    p.nv = 0;
    p.plane_point = p.centroid = vin[0];
    return p;
  }
  p.nv = nv;
  p.normal = cr / len;
  p.area = 0.5 * len;
  for (int k = 0; k < nv; ++k) p.v[k] = vin[k] - (vin[k] - p.plane_point).dot(p.normal) * p.normal;
  // Centroid of the projected polygon (fan from v0, signed areas along n).
  Vec3 c = Vec3::Zero();
  double atot = 0;
  for (int k = 1; k + 1 < nv; ++k) {
    const double a = 0.5 * (p.v[k] - p.v[0]).cross(p.v[k + 1] - p.v[0]).dot(p.normal);
    c += a * (p.v[0] + p.v[k] + p.v[k + 1]) / 3.0;
    atot += a;
  }
  p.centroid = atot != 0 ? Vec3(c / atot) : p.plane_point;
  for (int k = 0; k < nv; ++k) {
    const Vec3 e = p.v[(k + 1) % nv] - p.v[k];
    p.s[k] = e.norm();
    p.m[k] = p.s[k] > 0 ? Vec3((e / p.s[k]).cross(p.normal)) : Vec3::Zero();
    p.radius = std::max(p.radius, (p.v[k] - p.centroid).norm());
  }
  if (nv == 4) {
    p.n5 = quad_gauss(p.v, 3, p.rule5);
    p.n3 = quad_gauss(p.v, 2, p.rule3);
  } else {
    triangle_rule5(p.v, p.area, p.rule5);
    p.n5 = 7;
    p.n3 = 0;  // the degree-5 rule serves both tiers
  }
  return p;
}

PanelGeometry image_panel_geometry(const PanelGeometry& p, double z_scale, double z_shift) {
  SEABEM_REQUIRE(std::abs(std::abs(z_scale) - 1.0) < 1e-12, "image z_scale must be +1 or -1");
  PanelGeometry q = p;
  auto pt = [&](const Vec3& a) { return Vec3(a.x(), a.y(), z_scale * a.z() + z_shift); };
  auto dir = [&](const Vec3& a) { return Vec3(a.x(), a.y(), z_scale * a.z()); };
  for (int k = 0; k < p.nv; ++k) {
    q.v[k] = pt(p.v[k]);
    q.m[k] = dir(p.m[k]);  // edge normals reflect with the edges
  }
  q.plane_point = pt(p.plane_point);
  q.centroid = pt(p.centroid);
  // A mirror (z_scale = -1) reverses the handedness: the normal from the same vertex order is
  // -P n, so that m_k = t_k x n stays outward and Omega n is unchanged.
  q.normal = z_scale < 0 ? Vec3(-dir(p.normal)) : p.normal;
  for (int k = 0; k < p.n5; ++k) q.rule5[static_cast<std::size_t>(k)].xi = pt(p.rule5[static_cast<std::size_t>(k)].xi);
  for (int k = 0; k < p.n3; ++k) q.rule3[static_cast<std::size_t>(k)].xi = pt(p.rule3[static_cast<std::size_t>(k)].xi);
  return q;
}

RankineIntegral rankine_integral_exact(const PanelGeometry& p, const Vec3& x) {
  RankineIntegral out;
  const int nv = p.nv;
  if (nv == 0) return out;
  std::array<Vec3, 4> R;
  std::array<double, 4> r;
  for (int k = 0; k < nv; ++k) {
    R[k] = p.v[k] - x;
    r[k] = R[k].norm();
  }
  double value = 0;
  Vec3 grad = Vec3::Zero();
  for (int k = 0; k < nv; ++k) {
    const int k1 = (k + 1) % nv;
    const double a = r[k] + r[k1];
    const double s = p.s[k];
    const double den = a - s;
    // den <= 0 (to rounding): x on the edge segment, where d_k = 0 and L_k is log-infinite.
    if (s > 0 && den > 1e-14 * a) {
      const double L = std::log1p(2.0 * s / den);
      value += R[k].dot(p.m[k]) * L;
      grad -= L * p.m[k];
    }
  }
  const double h = (x - p.plane_point).dot(p.normal);
  if (std::abs(h) > 1e-10 * p.radius) {
    double omega = 0;
    for (int k = 1; k + 1 < nv; ++k) omega += triangle_solid_angle(R[0], R[k], R[k + 1], r[0], r[k], r[k + 1]);
    value -= h * omega;
    grad -= omega * p.normal;
  }
  out.value = value;
  out.gradient = grad;
  return out;
}

RankineIntegral rankine_integral(const PanelGeometry& p, const Vec3& x, double far_ratio) {
  if (p.nv == 0) return {};
  const int tier = rankine_tier(p, x, far_ratio);
  if (tier == 0) return rankine_integral_exact(p, x);
  int n = 0;
  const PanelQuadPoint* q = rankine_tier_rule(p, tier, n);
  return rule_sum(q, n, x);
}

RankineIntegral rankine_panel_integral(const Vec3& x, const std::array<Vec3, 4>& v, int nv, double far_ratio) {
  return rankine_integral(make_panel_geometry(v, nv), x, far_ratio);
}

}  // namespace seabem::green
