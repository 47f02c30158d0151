// SPDX-License-Identifier: GPL-3.0-or-later
// Rankine panel integrals: closed forms, gradients, far-field switch, jumps, Gauss theorem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "green_test_meshes.hpp"
#include "seabem/green/rankine.hpp"

using namespace seabem;
using namespace seabem::green;
using std::numbers::pi;

namespace {

std::array<Vec3, 4> rectangle(double a, double b, double z = 0) {
  return {Vec3(-a / 2, -b / 2, z), Vec3(a / 2, -b / 2, z), Vec3(a / 2, b / 2, z), Vec3(-a / 2, b / 2, z)};
}

// int_0^p int_0^q dx dy / sqrt(x^2 + y^2 + h^2), point above the corner (x=y=0) at height h:
// p ln((q + d)/sqrt(p^2 + h^2)) + q ln((p + d)/sqrt(q^2 + h^2)) - h atan(p q / (h d)),
// d = sqrt(p^2 + q^2 + h^2) (Gradshteyn & Ryzhik 2.27x by direct integration; h = 0 gives
// p asinh(q/p) + q asinh(p/q)).
// Signed in p and q (the integral over [0, p] x [0, q] for either sign).
double corner_integral(double p, double q, double h) {
  if (p == 0 || q == 0) return 0;
  if (p < 0) return -corner_integral(-p, q, h);
  if (q < 0) return -corner_integral(p, -q, h);
  const double d = std::sqrt(p * p + q * q + h * h);
  double v = p * std::log((q + d) / std::hypot(p, h)) + q * std::log((p + d) / std::hypot(q, h));
  if (h != 0) v -= std::abs(h) * std::atan(p * q / (std::abs(h) * d));
  return v;
}

// Above the point (x0, y0, h) of the a x b rectangle centred at 0: sum of four corner rectangles.
double rectangle_integral(double a, double b, double x0, double y0, double h) {
  const double xs[2] = {a / 2 - x0, a / 2 + x0}, ys[2] = {b / 2 - y0, b / 2 + y0};
  double v = 0;
  for (double p : xs)
    for (double q : ys) v += corner_integral(p, q, h);
  return v;
}

}  // namespace

// 4 ln(1 + sqrt 2) = 3.5254943... (rectangle formula below with a = b = 1), tolerance 1e-12.
TEST(RankinePanel, UnitSquareAtCentroid) {
  const auto r = rankine_panel_integral(Vec3::Zero(), rectangle(1, 1), 4);
  EXPECT_NEAR(r.value, 4.0 * std::log(1.0 + std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(r.gradient.norm(), 0.0, 1e-12);  // symmetry; normal part = in-plane limit 0
}

// a x b rectangle at its centre: 2 [a asinh(b/a) + b asinh(a/b)] (four corner integrals of
// int_0^p int_0^q dx dy / rho = p asinh(q/p) + q asinh(p/q), p = a/2, q = b/2). Tolerance 1e-12.
TEST(RankinePanel, RectangleAtCentroid) {
  for (auto [a, b] : {std::pair{2.0, 0.5}, std::pair{0.1, 3.0}, std::pair{1.0, 1.0}}) {
    const auto r = rankine_panel_integral(Vec3::Zero(), rectangle(a, b), 4);
    EXPECT_NEAR(r.value, 2.0 * (a * std::asinh(b / a) + b * std::asinh(a / b)), 1e-12 * (a + b));
  }
}

// Equilateral triangle of side a at its centroid: three apex-to-edge triangles with inradius
// d = a/(2 sqrt 3) and half-angle 60 deg: 3 * 2 d ln(sec 60 + tan 60) = sqrt(3) a ln(2 + sqrt 3).
TEST(RankinePanel, EquilateralTriangleAtCentroid) {
  const double a = 1.7;
  const double hgt = a * std::sqrt(3.0) / 2;
  std::array<Vec3, 4> v{Vec3(-a / 2, -hgt / 3, 0), Vec3(a / 2, -hgt / 3, 0), Vec3(0, 2 * hgt / 3, 0), Vec3::Zero()};
  const auto r = rankine_panel_integral(Vec3::Zero(), v, 3);
  EXPECT_NEAR(r.value, std::sqrt(3.0) * a * std::log(2.0 + std::sqrt(3.0)), 1e-12);
  EXPECT_NEAR(r.gradient.norm(), 0.0, 1e-12);
}

// Off the plane and off the centre, inside and outside the projection: corner-integral sums.
TEST(RankinePanel, RectangleOffPlaneClosedForm) {
  const double a = 1.3, b = 0.7;
  for (double h : {1e-3, 0.2, -0.5, 2.0})
    for (auto [x0, y0] : {std::pair{0.1, -0.2}, std::pair{0.4, 0.3}}) {
      const auto r = rankine_panel_integral(Vec3(x0, y0, h), rectangle(a, b), 4);
      EXPECT_NEAR(r.value, rectangle_integral(a, b, x0, y0, h), 1e-12) << h << " " << x0;
    }
}

// Vertex and edge points: the value is finite and equals the corner closed form (1e-12); values
// approaching the edge from inside and outside converge to the on-edge value (continuity).
TEST(RankinePanel, VertexAndEdgePointsFiniteAndContinuous) {
  const double a = 1.0, b = 2.0;
  const auto v = rectangle(a, b);
  const auto at_vertex = rankine_panel_integral(v[2], v, 4);
  EXPECT_NEAR(at_vertex.value, corner_integral(a, b, 0), 1e-12);
  const Vec3 on_edge(a / 2, 0.3, 0);
  const auto e0 = rankine_panel_integral(on_edge, v, 4);
  ASSERT_TRUE(std::isfinite(e0.value));
  // On the edge the point splits the rectangle into two corner pairs: closed form.
  const double expect = corner_integral(a, b / 2 - 0.3, 0) + corner_integral(a, b / 2 + 0.3, 0);
  EXPECT_NEAR(e0.value, expect, 1e-12);
  for (double delta : {1e-4, 1e-6, 1e-8})
    for (double side : {-1.0, 1.0}) {
      const auto e = rankine_panel_integral(on_edge + Vec3(side * delta, 0, 0), v, 4);
      // |dPhi/dx| ~ |log delta| near an edge: the change is O(delta log delta).
      EXPECT_NEAR(e.value, e0.value, 5 * delta * (1 + std::abs(std::log(delta)))) << delta;
    }
  // Extension of an edge line beyond the vertex: a regular point of the formula.
  const auto ext = rankine_panel_integral(Vec3(a / 2, b, 0), v, 4);
  EXPECT_NEAR(ext.value, rectangle_integral(a, b, a / 2, b, 0), 1e-12);
}

// Solid-angle property: just above (below) an interior point the normal derivative tends to
// -2 pi (+2 pi); in the plane it is the in-plane limit 0. Tolerance 1e-6 at h = 1e-9 size.
TEST(RankinePanel, NormalDerivativeJumpIsTwoPi) {
  const auto v = rectangle(1.0, 0.6);
  const Vec3 p(0.2, -0.1, 0);
  const auto up = rankine_panel_integral(p + Vec3(0, 0, 1e-9), v, 4);
  const auto dn = rankine_panel_integral(p - Vec3(0, 0, 1e-9), v, 4);
  const auto in = rankine_panel_integral(p, v, 4);
  EXPECT_NEAR(up.gradient.z(), -2 * pi, 1e-6);
  EXPECT_NEAR(dn.gradient.z(), 2 * pi, 1e-6);
  EXPECT_NEAR(in.gradient.z(), 0.0, 1e-12);
  EXPECT_NEAR(up.gradient.x(), in.gradient.x(), 1e-6);  // tangential part continuous
  // Outside the panel's projection there is no jump.
  const auto out_up = rankine_panel_integral(Vec3(0.8, 0, 1e-9), v, 4);
  EXPECT_NEAR(out_up.gradient.z(), 0.0, 1e-6);
}

// Gradient against central differences of the value (step 1e-5 of the panel size): 1e-6
// relative, for a triangle, a planar quad and a warped quad, at points near and at mid range.
TEST(RankinePanel, GradientMatchesCentralDifferences) {
  std::vector<std::pair<std::array<Vec3, 4>, int>> panels = {
      {{Vec3(0, 0, 0), Vec3(1, 0.1, 0.05), Vec3(0.3, 0.9, -0.1), Vec3::Zero()}, 3},
      {rectangle(0.8, 0.5), 4},
      {{Vec3(0, 0, 0), Vec3(1, 0, 0.1), Vec3(1.1, 0.8, 0), Vec3(-0.1, 0.9, 0.12)}, 4}};
  const std::vector<Vec3> pts = {Vec3(0.3, 0.2, 0.3), Vec3(-0.4, 0.5, -0.2), Vec3(1.5, -0.7, 0.9),
                                 Vec3(0.2, 0.1, -0.05), Vec3(3, 2, 1)};
  for (const auto& [v, nv] : panels) {
    const PanelGeometry g = make_panel_geometry(v, nv);
    for (const Vec3& x : pts) {
      const auto r = rankine_integral_exact(g, x);
      const double step = 1e-5;
      for (int c = 0; c < 3; ++c) {
        Vec3 e = Vec3::Zero();
        e[c] = step;
        const double fd =
            (rankine_integral_exact(g, x + e).value - rankine_integral_exact(g, x - e).value) / (2 * step);
        EXPECT_NEAR(r.gradient[c], fd, 1e-6 * std::max(1.0, r.gradient.norm())) << nv << " " << x.transpose();
      }
    }
  }
}

// Away from the panel: beyond each default switch (degree-5 rule from 8 panel radii, degree-3
// rule from 32) the rule agrees with the exact formula to 1e-6 relative (value and gradient), for
// a skinny and an equilateral triangle, a square, elongated quads (10:1 and 3:0.3), a trapezoid
// and a warped quad; 400 random directions each at 1, 1.5, 2, 2.5, 3 times the switch. Just
// inside the first switch the exact formula is used (bit-identical); the errors fall with the
// rules' orders (ratio^-6 and ratio^-4: a quarter of the distance costs ~4000x and 256x).
TEST(RankinePanel, QuadratureTiersKeepOneInAMillion) {
  std::vector<std::pair<std::array<Vec3, 4>, int>> panels = {
      {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.1, 0.3, 0), Vec3::Zero()}, 3},  // skinny triangle
      {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0.866, 0), Vec3::Zero()}, 3},
      {rectangle(1, 1), 4},
      {rectangle(3, 0.3), 4},
      {rectangle(10, 1), 4},
      {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.6, 0.5, 0), Vec3(0.4, 0.5, 0)}, 4},
      {{Vec3(0, 0, 0), Vec3(1, 0, 0.1), Vec3(1.1, 0.8, 0), Vec3(-0.1, 0.9, 0.12)}, 4}};
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  double worst5 = 0, worst3 = 0;
  for (const auto& [v, nv] : panels) {
    const PanelGeometry g = make_panel_geometry(v, nv);
    for (int t = 0; t < 400; ++t) {
      const Vec3 dir = Vec3(nd(rng), nd(rng), nd(rng)).normalized();
      for (double base : {default_far_field_ratio / 4, default_far_field_ratio}) {
        const double ratio = base * (1.0 + 1e-9 + 0.5 * (t % 5));
        const Vec3 x = g.centroid + ratio * g.radius * dir;
        const auto ex = rankine_integral_exact(g, x);
        const auto fa = rankine_integral(g, x);
        const double ev = std::abs(fa.value - ex.value) / std::abs(ex.value);
        const double eg = (fa.gradient - ex.gradient).norm() / ex.gradient.norm();
        double& worst = base == default_far_field_ratio ? worst3 : worst5;
        worst = std::max({worst, ev, eg});
      }
      const Vec3 inside = g.centroid + (default_far_field_ratio / 4) * (1.0 - 1e-9) * g.radius * dir;
      const auto a = rankine_integral(g, inside), b = rankine_integral_exact(g, inside);
      EXPECT_EQ(a.value, b.value);
      EXPECT_EQ(a.gradient, b.gradient);
    }
  }
  EXPECT_LT(worst5, 1e-6);
  EXPECT_LT(worst3, 1e-6);
  RecordProperty("worst_relative_error_degree5", std::to_string(worst5));
  RecordProperty("worst_relative_error_degree3", std::to_string(worst3));
  std::printf(
      "quadrature tiers, worst relative error beyond the switch: degree 5 (8 radii) %.2e, degree 3 "
      "(32 radii) %.2e\n",
      worst5, worst3);
}

// Reflected (image) panel: int over the mirror panel P' of 1/|x - xi'| equals int over P of
// 1/|Px - xi| (P = diag(1, 1, -1)), gradient P grad; and it matches a panel built directly from
// the mirrored vertices in reversed order (orientation independence). Tolerance 1e-12.
TEST(RankinePanel, ImagePanelReflectionAndOrientation) {
  const std::array<Vec3, 4> v{Vec3(0, 0, -0.2), Vec3(1, 0, -0.1), Vec3(1.1, 0.8, -0.3), Vec3(-0.1, 0.9, -0.25)};
  const PanelGeometry g = make_panel_geometry(v, 4);
  const PanelGeometry gi = image_panel_geometry(g, -1.0, 0.0);
  std::array<Vec3, 4> rev;
  for (int k = 0; k < 4; ++k) rev[k] = g.v[3 - k].cwiseProduct(Vec3(1, 1, -1));
  const PanelGeometry gr = make_panel_geometry(rev, 4);
  for (const Vec3& x : {Vec3(0.3, 0.2, -0.4), Vec3(2, -1, -0.1), Vec3(0.5, 0.4, 0.0)}) {
    const Vec3 px = x.cwiseProduct(Vec3(1, 1, -1));
    const auto a = rankine_integral_exact(gi, x);
    const auto b = rankine_integral_exact(g, px);
    const auto c = rankine_integral_exact(gr, x);
    EXPECT_NEAR(a.value, b.value, 1e-12);
    EXPECT_NEAR((a.gradient - b.gradient.cwiseProduct(Vec3(1, 1, -1))).norm(), 0.0, 1e-12);
    EXPECT_NEAR(a.value, c.value, 1e-12);
    EXPECT_NEAR((a.gradient - c.gradient).norm(), 0.0, 1e-12);
  }
  // Bottom image (z -> -zeta - 2h) and a pure shift (z -> zeta + 2h): compare with built panels.
  for (double sc : {-1.0, 1.0}) {
    const PanelGeometry gs = image_panel_geometry(g, sc, -6.0);
    std::array<Vec3, 4> w;
    for (int k = 0; k < 4; ++k) w[k] = Vec3(g.v[k].x(), g.v[k].y(), sc * g.v[k].z() - 6.0);
    const PanelGeometry gw = make_panel_geometry(w, 4);
    const Vec3 x(0.2, 0.7, -1.0);
    EXPECT_NEAR(rankine_integral_exact(gs, x).value, rankine_integral_exact(gw, x).value, 1e-12);
    EXPECT_NEAR((rankine_integral_exact(gs, x).gradient - rankine_integral_exact(gw, x).gradient).norm(), 0, 1e-12);
  }
}

// Gauss theorem on a closed polyhedron (flat triangles): the double-layer sum
// W(x) = sum_j int_j d/dn_xi (1/r) dS = -sum_j n_j . grad_x int_j 1/r dS is -4 pi inside,
// -2 pi at a panel centroid (flat face, self term = in-plane limit 0) and 0 outside; exact for
// polyhedra (it is minus the total solid angle). Tolerance 1e-9.
TEST(RankinePanel, DoubleLayerGaussTheoremOnClosedPolyhedron) {
  const Mesh m = test::triangulated_sphere(4, 1.5, Vec3(0.1, -0.2, -3.0));
  std::vector<PanelGeometry> g;
  for (int j = 0; j < m.panel_count(); ++j) {
    std::array<Vec3, 4> v{m.vertex(j, 0), m.vertex(j, 1), m.vertex(j, 2), Vec3::Zero()};
    g.push_back(make_panel_geometry(v, 3));
  }
  auto W = [&](const Vec3& x) {
    double s = 0;
    for (int j = 0; j < m.panel_count(); ++j) s -= m.normal(j).dot(rankine_integral_exact(g[j], x).gradient);
    return s;
  };
  EXPECT_NEAR(W(Vec3(0.3, -0.1, -2.7)), -4 * pi, 1e-9);
  EXPECT_NEAR(W(Vec3(0.1, -0.2, 2.0)), 0.0, 1e-9);
  EXPECT_NEAR(W(Vec3(10, 0, 0)), 0.0, 1e-9);
  for (int i : {0, 17, 95}) EXPECT_NEAR(W(m.centroid(i)), -2 * pi, 1e-9) << i;
}

// Single layer of unit density on a sphere of radius a: int_S 1/r dS = 4 pi a inside and
// 4 pi a^2/|x| outside, so on the surface the mean of the two normal derivatives is -2 pi
// (0 inside, -4 pi outside). The D-row sum sum_j n_i . grad int_j 1/r with the in-plane self
// term tends to -2 pi as the mesh is refined. Flat panels miss the self panel's curvature
// contribution (~ kappa h), so the error is first order in h: < 3 % on 6 x 2 x 8^2 triangles and
// it falls by ~2 each time n doubles (checked: ratio < 0.65).
TEST(RankinePanel, SingleLayerRowSumOnSphereTendsToMinusTwoPi) {
  auto row_err = [](int n) {
    const Mesh m = test::triangulated_sphere(n, 1.0);
    double worst = 0;
    for (int i : {0, m.panel_count() / 3, m.panel_count() - 1}) {
      double s = 0;
      for (int j = 0; j < m.panel_count(); ++j) {
        std::array<Vec3, 4> v{m.vertex(j, 0), m.vertex(j, 1), m.vertex(j, 2), Vec3::Zero()};
        s += m.normal(i).dot(rankine_panel_integral(m.centroid(i), v, 3).gradient);
      }
      worst = std::max(worst, std::abs(s + 2 * pi));
    }
    return worst;
  };
  const double e8 = row_err(8), e16 = row_err(16), e32 = row_err(32);
  EXPECT_LT(e8, 0.03 * 2 * pi);
  EXPECT_LT(e16, 0.65 * e8);
  EXPECT_LT(e32, 0.65 * e16);
  RecordProperty("err_n8", std::to_string(e8));
  RecordProperty("err_n16", std::to_string(e16));
  RecordProperty("err_n32", std::to_string(e32));
  std::printf("sphere D-row sum error: n=8 %.4f, n=16 %.4f, n=32 %.4f\n", e8, e16, e32);
}
