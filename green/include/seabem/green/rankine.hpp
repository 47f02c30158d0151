// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Exact integrals of 1/r and grad(1/r) over flat triangles and quadrilaterals
/// (Hess & Smith 1964; Newman 1986), with Gauss rules away from the panel: within
/// far_ratio / 4 panel radii the closed form, up to far_ratio a degree-5 rule (3 x 3 Gauss on a
/// quad, 7-point Radon rule on a triangle), beyond it a degree-3 rule (2 x 2 Gauss; the 7-point
/// rule on a triangle). Each rule's error at its switch is below 1e-6 relative for value and
/// gradient with the default far_ratio 32 (tests/green_rankine_test.cpp).
///
/// Closed form (Newman 1986, J. Eng. Math. 20, eqs. 2.5-2.9; Hess & Smith 1964), for a flat
/// polygon with unit normal n, vertices v_k counter-clockwise about n, edges s_k = |v_k+1 - v_k|,
/// in-plane outward edge normals m_k = t_k x n, field point x at height h = (x - c) . n:
///   int 1/r dS      = sum_k d_k L_k - h Omega,   d_k = (v_k - x) . m_k,
///   grad_x int 1/r  = -sum_k m_k L_k - Omega n,
///   L_k = log((r_k + r_k+1 + s_k) / (r_k + r_k+1 - s_k)),  r_k = |x - v_k|,
/// Omega = the solid angle of the panel seen from x, signed (+ on the side n points to),
/// by van Oosterom & Strackee (1983) on a fan of triangles.
#include <array>

#include "seabem/mesh/mesh.hpp"

namespace seabem::green {

/// Value int_P 1/|x - xi| dS_xi (m) and gradient with respect to x (dimensionless).
struct RankineIntegral {
  double value = 0;
  Vec3 gradient = Vec3::Zero();
};

/// Default far-field switch |x - c| / radius beyond which the degree-3 rule is used; the
/// degree-5 rule starts at a quarter of it. At 32 (and 8) the worst errors measured over
/// skinny, elongated and warped panels are 5e-7 (and 6e-7) relative; both fall as ratio^-4 and
/// ratio^-6: far_field_ratio 12 gives about 3e-5.
inline constexpr double default_far_field_ratio = 32.0;

/// Quadrature point of a panel rule: position (m) and weight (m^2).
struct PanelQuadPoint {
  Vec3 xi = Vec3::Zero();
  double w = 0;
};

/// Precomputed data of one flat panel (projected on its mean plane): what the exact formula and the
/// quadrature rules need, so that a source panel is prepared once per block column.
struct PanelGeometry {
  int nv = 0;                       ///< 3 or 4
  std::array<Vec3, 4> v;            ///< projected vertices, m
  std::array<Vec3, 4> m;            ///< outward in-plane unit edge normals (edge k: v_k -> v_k+1)
  std::array<double, 4> s{};        ///< edge lengths, m
  Vec3 normal = Vec3::Zero();       ///< unit normal (diagonal cross product)
  Vec3 plane_point = Vec3::Zero();  ///< point of the mean plane (the mesh's centroid), m
  Vec3 centroid = Vec3::Zero();     ///< centroid of the projected polygon, m (tier distances from it)
  double area = 0;                  ///< m^2
  double radius = 0;                ///< largest centroid-vertex distance, m
  /// Degree-5 rule (n5 = 9 points on a quad, 7 on a triangle) and degree-3 rule (n3 = 4 on a
  /// quad; a triangle uses its 7-point rule again), on the projected panel.
  std::array<PanelQuadPoint, 9> rule5{};
  std::array<PanelQuadPoint, 4> rule3{};
  int n5 = 0, n3 = 0;
};

/// Prepares a panel from its vertices v[0..nv-1] (nv = 3 or 4, WAMIT order). A warped quad is
/// projected on the plane through its area-weighted centroid with the diagonal-cross normal
/// (mesh.hpp). Orientation: reversing the vertex order flips normal and edges together, so every
/// result of rankine_integral is independent of the orientation.
PanelGeometry make_panel_geometry(const std::array<Vec3, 4>& v, int nv);

/// The panel of p reflected as zeta -> z_scale * zeta + z_shift (z_scale = +-1), prepared.
PanelGeometry image_panel_geometry(const PanelGeometry& p, double z_scale, double z_shift);

/// int_P 1/|x - xi| dS and its gradient w.r.t. x for a prepared panel. For x in the panel's plane
/// (|h| < 1e-10 radius) the normal gradient is the in-plane limit (the mean of the two one-sided
/// limits: 0 inside the panel, no +-2 pi jump). On an edge segment the value is finite and
/// continuous, the in-plane gradient is log-singular (the singular edge term is dropped there).
/// far_ratio <= 0 selects default_far_field_ratio.
RankineIntegral rankine_integral(const PanelGeometry& p, const Vec3& x, double far_ratio = 0);

/// Which rule rankine_integral uses at x: 0 = the closed form, 5 = the degree-5 rule, 3 = the
/// degree-3 rule (far_ratio <= 0 selects default_far_field_ratio).
inline int rankine_tier(const PanelGeometry& p, const Vec3& x, double far_ratio = 0) {
  if (far_ratio <= 0) far_ratio = default_far_field_ratio;
  const double d2 = (x - p.centroid).squaredNorm();
  const double lim = far_ratio * p.radius;
  if (d2 > lim * lim) return 3;
  if (d2 > 0.0625 * lim * lim) return 5;
  return 0;
}

/// The rule of a tier (5 or 3) and its point count (a triangle's degree-3 tier uses its
/// degree-5 rule).
inline const PanelQuadPoint* rankine_tier_rule(const PanelGeometry& p, int tier, int& n) {
  if (tier == 3 && p.n3 > 0) {
    n = p.n3;
    return p.rule3.data();
  }
  n = p.n5;
  return p.rule5.data();
}

/// The exact closed form only (no far-field switch), for tests and the far-field rule's check.
RankineIntegral rankine_integral_exact(const PanelGeometry& p, const Vec3& x);

/// Integral over the flat panel with vertices v[0..nv-1] (nv = 3 or 4, counter-clockwise about
/// its normal; a warped quad is projected on the plane through its centroid with the
/// diagonal-cross normal). For x on the panel's plane inside the panel, gradient's normal part is
/// the in-plane limit 0 (no jump). far_ratio: the tiers' switch distance in panel radii
/// (0 = tested default).
RankineIntegral rankine_panel_integral(const Vec3& x, const std::array<Vec3, 4>& v, int nv, double far_ratio = 0);

}  // namespace seabem::green
