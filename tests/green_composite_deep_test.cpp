// SPDX-License-Identifier: GPL-3.0-or-later
// The composite with the real deep-water wave term (wave_deep.cpp): panel quadrature of the wave
// term near the free surface, the low-frequency limit and the free-surface self term.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "green_test_meshes.hpp"
#include "seabem/green/green.hpp"

using namespace seabem;
using namespace seabem::green;
using std::numbers::pi;

namespace {

struct Influence {
  MatrixXcdR S, D;
};

Influence full(const GreenFunction& g, const Mesh& src, const Points& pts, const Points& nrm) {
  Influence r;
  assemble_dense(g, {&pts, &nrm}, src, r.S, r.D);
  return r;
}

// Vertical rectangle x in [0, w], y = 0, z in [-h, 0] split into nx x nz panels.
Mesh vertical_panel(int nx, int nz, double w, double h) {
  Mesh m = test::flat_grid(nx, nz, 0, 0, w, h, 0);
  for (int k = 0; k < m.vertex_count(); ++k) {
    const Vec3 p = m.vertices.row(k).transpose();
    m.vertices.row(k) << p.x(), 0.0, p.y() - h;
  }
  update_geometry(m);
  return m;
}

GreenSettings wave_settings(double omega, int order, bool force_near) {
  GreenSettings s;
  s.kind = Kind::Wave;
  s.omega = omega;
  s.wave_quadrature.near_order = order;
  if (force_near) s.wave_quadrature.one_point_ratio = s.wave_quadrature.gauss_ratio = 1e9;
  return s;
}

}  // namespace

// Waterline panel (top edge on z = 0) with field points at its centroid, beside it and near the
// free surface: the wave-term integral converges with the near-rule order to a 16 x 16
// subdivision at order 8 (K = 2 /m, panel 0.3 x 0.25 m, K size ~ 0.6); order 4 is within 1e-3.
TEST(CompositeDeep, WaterlinePanelQuadratureConverges) {
  const double omega = std::sqrt(2.0 * 9.81);
  const Mesh src = vertical_panel(1, 1, 0.3, 0.25), fine = vertical_panel(16, 16, 0.3, 0.25);
  Points pts(3, 3), nrm(3, 3);
  pts << 0.15, 0, -0.125, 0.45, 0, -0.125, 0.15, 0.05, -0.03;
  nrm << 0, 1, 0, 0, 1, 0, 0, 0.6, 0.8;
  const double K = omega * omega / 9.81;
  auto wave_part = [&](const Mesh& m, int order) {
    auto g = make_composite_green_function(wave_settings(omega, order, true), make_deep_wave_term(K));
    GreenSettings z;
    z.kind = Kind::ZeroFrequency;
    const Influence w = full(*g, m, pts, nrm), r = full(*make_composite_green_function(z, nullptr), m, pts, nrm);
    return std::pair<Eigen::VectorXcd, Eigen::VectorXcd>((w.S - r.S).rowwise().sum(), (w.D - r.D).rowwise().sum());
  };
  const auto ref = wave_part(fine, 8);
  for (int order : {1, 2, 3, 4, 6}) {
    const auto r = wave_part(src, order);
    const double es = (r.first - ref.first).cwiseAbs().maxCoeff() / ref.first.cwiseAbs().maxCoeff();
    const double ed = (r.second - ref.second).cwiseAbs().maxCoeff() / ref.second.cwiseAbs().maxCoeff();
    std::printf("deep wave term, waterline panel, near order %d: rel. error S %.2e, D %.2e\n", order, es, ed);
    if (order >= 4) {
      EXPECT_LT(es, 1e-3);
      EXPECT_LT(ed, 1e-3);
    }
  }
}

// Default tiers against everything-near (order 8) on a small catamaran-like patch of panels
// (3 x 4 waterline-touching panels and their neighbours): the tiered rule stays within 2e-3 of
// the wave part's largest entry (centroid rule beyond 6 radii, as Capytaine everywhere).
TEST(CompositeDeep, DefaultTiersCloseToFineQuadrature) {
  const double omega = 2.0;
  const double K = omega * omega / 9.81;
  const Mesh m = vertical_panel(8, 4, 2.0, 0.6);
  Points nrm(m.panel_count(), 3);
  // Tilted unit normals so that D sees the horizontal (g_R) and vertical (g_z) parts; the panels'
  // own normals (-y) are orthogonal to both in this coplanar patch.
  for (int i = 0; i < m.panel_count(); ++i) nrm.row(i) << 0.48, -0.6, 0.64;
  GreenSettings z;
  z.kind = Kind::ZeroFrequency;
  const Influence r = full(*make_composite_green_function(z, nullptr), m, m.centroids, nrm);
  const Influence a =
      full(*make_composite_green_function(wave_settings(omega, 4, false), make_deep_wave_term(K)), m, m.centroids, nrm);
  const Influence b =
      full(*make_composite_green_function(wave_settings(omega, 8, true), make_deep_wave_term(K)), m, m.centroids, nrm);
  const double scale_s = (b.S - r.S).cwiseAbs().maxCoeff(), scale_d = (b.D - r.D).cwiseAbs().maxCoeff();
  for (int i = 0; i < m.panel_count(); ++i)
    for (int j = 0; j < m.panel_count(); ++j)
      if (!std::isfinite(std::abs(a.D(i, j))) || !std::isfinite(std::abs(b.D(i, j))))
        ADD_FAILURE() << "non-finite D at " << i << " " << j << ": " << a.D(i, j) << " " << b.D(i, j);
  const double es = (a.S - b.S).cwiseAbs().maxCoeff() / scale_s, ed = (a.D - b.D).cwiseAbs().maxCoeff() / scale_d;
  std::printf("default tiers vs fine: S %.2e, D %.2e (of the wave part's max entry)\n", es, ed);
  EXPECT_LT(es, 2e-3);
  EXPECT_LT(ed, 2e-3);
}

// omega -> 0: the wave term vanishes (K F -> 0, 2 pi i K -> 0) and G -> 1/r + 1/r1 (the
// zero-frequency function). At omega = 0.01 rad/s (K = 1e-5 /m) on a sphere below the surface,
// S and D agree with Kind::ZeroFrequency to 1e-3 of their largest entries.
TEST(CompositeDeep, LowFrequencyLimitIsZeroFrequencyFunction) {
  const Mesh m = test::triangulated_sphere(3, 0.5, Vec3(0, 0, -0.7));
  GreenSettings z;
  z.kind = Kind::ZeroFrequency;
  const Influence r = full(*make_composite_green_function(z, nullptr), m, m.centroids, m.normals);
  const double omega = 0.01;
  const Influence w =
      full(*make_composite_green_function(wave_settings(omega, 4, false), make_deep_wave_term(omega * omega / 9.81)), m,
           m.centroids, m.normals);
  EXPECT_LT((w.S - r.S).cwiseAbs().maxCoeff(), 1e-3 * r.S.cwiseAbs().maxCoeff());
  EXPECT_LT((w.D - r.D).cwiseAbs().maxCoeff(), 1e-3 * r.D.cwiseAbs().maxCoeff());
}

// Free-surface panel (lid, z = 0) self term. On z = 0, F(X, 0) = -pi [H0(X) + Y0(X)] and
// Y0(X) = (2/pi)(log(X/2) + gamma) + O(X^2 log X), H0 = O(X) (Abramowitz & Stegun 9.1.13, 12.1.1),
// H0(X) = 2X/pi + O(X^3), so W = -2K log(K R) + 2K (log 2 - gamma) - 2 K^2 R + 2 pi i K
// + O(K^3 R^2 log); for a small square of side s, with int R dA = A s (sqrt 2 + ln(1 + sqrt 2))/6
// (mean distance from the centre of a square):
// int W dA = -2K [A log K + s^2 (log(s/2) + log(2)/2 - 3/2 + pi/4)] + A (2K (log 2 - gamma)
// + 2 pi i K) - 2 K^2 int R dA - 2 pi i K^3 A s^2/24. K s = 0.05: agreement to 3e-4 relative
// (measured 1.2e-4: the O(K^3 R^2 log R) remainder). Capytaine's
// disc-of-equal-area formula is printed for information.
TEST(CompositeDeep, FreeSurfaceSelfTermMatchesSingularExpansion) {
  const double K = 1.0, side = 0.05, A = side * side;
  const Mesh lid = test::flat_grid(1, 1, -side / 2, -side / 2, side, side, 0.0);
  Points nz(1, 3);
  nz << 0, 0, 1;
  auto g = make_composite_green_function(wave_settings(std::sqrt(K * 9.81), 4, false), make_deep_wave_term(K));
  GreenSettings zs;
  zs.kind = Kind::ZeroFrequency;
  const Influence w = full(*g, lid, lid.centroids, nz),
                  r = full(*make_composite_green_function(zs, nullptr), lid, lid.centroids, nz);
  const cplx got = w.S(0, 0) - r.S(0, 0);
  const double euler = std::numbers::egamma;
  const cplx expect = -2 * K * (A * std::log(K) + A * (std::log(side / 2) + 0.5 * std::log(2.0) - 1.5 + pi / 4)) +
                      A * cplx(2 * K * (std::log(2.0) - euler), 2 * pi * K) -
                      2 * K * K * A * side * (std::sqrt(2.0) + std::log(1 + std::sqrt(2.0))) / 6 -
                      cplx(0, 2 * pi * K * K * K * A * side * side / 24);  // J0 = 1 - X^2/4, int R^2 = A s^2/6
  const cplx capytaine_disc = K * A * cplx(1 - std::log(K * K * A / pi) + 2 * (euler - std::log(2.0)), 2 * pi);
  std::printf("lid self wave term: seabem %.6e%+.6ei, expansion %.6e%+.6ei, Capytaine disc %.6e%+.6ei\n", got.real(),
              got.imag(), expect.real(), expect.imag(), capytaine_disc.real(), capytaine_disc.imag());
  EXPECT_LT(std::abs(got - expect), 3e-4 * std::abs(expect));
}

// The split used by the solver's cache of the frequency-independent part: for a half-submerged
// sphere (panels touching z = 0, self terms, near and far pairs), influence() equals
// influence_static() + influence_wave() to rounding (1e-13 of the largest entry) at two
// frequencies in deep water and at 7 m depth; the static part is identical at both frequencies
// and so are the keys, while the keys of deep water and of finite depth (bottom image) differ.
TEST(CompositeDeep, StaticPlusWaveEqualsInfluence) {
  Mesh sphere = test::triangulated_sphere(6, 1.0, Vec3(0, 0, 0));
  std::vector<int> wet;
  for (int i = 0; i < sphere.panel_count(); ++i)
    if (sphere.centroids(i, 2) < 0) wet.push_back(i);
  const Mesh m = subset(sphere, wet);
  const Targets t{&m.centroids, &m.normals};
  const int n = m.panel_count();
  const Block all{0, n, 0, n};
  std::vector<std::string> keys;
  Eigen::MatrixXd first_S;
  for (double depth : {std::numeric_limits<double>::infinity(), 7.0})
    for (double omega : {0.8, 2.3}) {
      GreenSettings s;
      s.omega = omega;
      s.depth = depth;
      const auto g = make_green_function(s);
      MatrixXcdR S(n, n), D(n, n), Sw(n, n), Dw(n, n);
      Eigen::MatrixXd Ss(n, n), Ds(n, n);
      g->influence(t, m, all, S, D);
      g->influence_static(t, m, all, Ss, Ds);
      g->influence_wave(t, m, all, Sw, Dw);
      {  // the one-pass form gives the same two parts
        MatrixXcdR Sw2(n, n), Dw2(n, n);
        Eigen::MatrixXd Ss2(n, n), Ds2(n, n);
        g->influence_parts(t, m, all, Ss2, Ds2, Sw2, Dw2);
        EXPECT_EQ((Ss2 - Ss).cwiseAbs().maxCoeff(), 0.0);
        EXPECT_EQ((Ds2 - Ds).cwiseAbs().maxCoeff(), 0.0);
        EXPECT_EQ((Sw2 - Sw).cwiseAbs().maxCoeff(), 0.0);
        EXPECT_EQ((Dw2 - Dw).cwiseAbs().maxCoeff(), 0.0);
      }
      const double scale = S.cwiseAbs().maxCoeff() + D.cwiseAbs().maxCoeff();
      EXPECT_LE((S - Ss.cast<cplx>() - Sw).cwiseAbs().maxCoeff(), 1e-13 * scale)
          << "omega " << omega << " depth " << depth;
      EXPECT_LE((D - Ds.cast<cplx>() - Dw).cwiseAbs().maxCoeff(), 1e-13 * scale)
          << "omega " << omega << " depth " << depth;
      EXPECT_GT(Sw.cwiseAbs().maxCoeff(), 1e-3 * scale);  // the wave part is really there
      keys.push_back(g->static_key());
      EXPECT_FALSE(keys.back().empty());
      if (omega == 0.8)
        first_S = Ss;
      else
        EXPECT_EQ((Ss - first_S).cwiseAbs().maxCoeff(), 0.0) << "static part depends on omega, depth " << depth;
    }
  EXPECT_EQ(keys[0], keys[1]);
  EXPECT_EQ(keys[2], keys[3]);
  EXPECT_NE(keys[0], keys[2]);
}

// The AVX2 kernels (Rankine quadrature tiers, deep wave term) against the scalar code: the S and D
// of a half-submerged sphere (all tiers present) agree to 1e-12 of the largest entry in deep
// water and at 7 m depth (the AVX2 reciprocal square root is refined to ~1e-13). Skipped, with a
// message, on a CPU without AVX2 + FMA.
TEST(CompositeDeep, SimdKernelsMatchScalar) {
  GreenSettings probe;
  if (make_green_function(probe)->settings().find("AVX2") == std::string::npos)
    GTEST_SKIP() << "this CPU lacks AVX2 or FMA: only the scalar kernels run here";
  Mesh sphere = test::triangulated_sphere(8, 1.0, Vec3(0, 0, 0));
  std::vector<int> wet;
  for (int i = 0; i < sphere.panel_count(); ++i)
    if (sphere.centroids(i, 2) < 0) wet.push_back(i);
  const Mesh m = subset(sphere, wet);
  const Points far_pts = m.centroids.array() * 12.0;  // also field points well beyond 32 radii
  const Targets t{&m.centroids, &m.normals}, tf{&far_pts, &m.normals};
  for (double depth : {std::numeric_limits<double>::infinity(), 7.0}) {
    GreenSettings s;
    s.omega = 1.7;
    s.depth = depth;
    GreenSettings scalar = s;
    scalar.simd = false;
    const auto gv = make_green_function(s), gs = make_green_function(scalar);
    EXPECT_EQ(gs->settings().find("AVX2"), std::string::npos);
    for (const Targets* tt : {&t, &tf}) {
      MatrixXcdR Sv, Dv, Ss, Ds;
      assemble_dense(*gv, *tt, m, Sv, Dv);
      assemble_dense(*gs, *tt, m, Ss, Ds);
      const double scale = Ss.cwiseAbs().maxCoeff() + Ds.cwiseAbs().maxCoeff();
      EXPECT_LE((Sv - Ss).cwiseAbs().maxCoeff(), 1e-12 * scale) << "depth " << depth;
      EXPECT_LE((Dv - Ds).cwiseAbs().maxCoeff(), 1e-12 * scale) << "depth " << depth;
      EXPECT_GT((Sv - Ss).cwiseAbs().maxCoeff(), 0.0) << "the two paths are expected to differ by rounding";
    }
  }
}
