// SPDX-License-Identifier: GPL-3.0-or-later
// The composite Green function with test-only wave terms (independent of the deep / finite-depth
// engineers' code): block indexing, image signs, wave-term panel quadrature (exactness for
// polynomials, convergence for the deep-water free-surface log singularity).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <omp.h>

#include "green_test_meshes.hpp"
#include "seabem/error.hpp"
#include "seabem/green/green.hpp"
#include "seabem/green/rankine.hpp"

using namespace seabem;
using namespace seabem::green;
using std::numbers::pi;

namespace {

// g = c0 + c1 R^2 + c2 (z + zeta): integrable in closed form over any flat panel.
class PolynomialWave final : public WaveTerm {
 public:
  cplx c0{0.3, -0.2}, c1{0.7, 0.4}, c2{-0.5, 1.1};
  std::string settings() const override { return "test polynomial wave term"; }
  std::vector<Image> images() const override { return {}; }
  void evaluate(std::span<const WavePoint> p, std::span<WaveValue> out) const override {
    for (std::size_t i = 0; i < p.size(); ++i)
      out[i] = {c0 + c1 * p[i].R * p[i].R + c2 * (p[i].z + p[i].zeta), 2.0 * c1 * p[i].R, c2};
  }
};

// The free-surface singular part of the deep-water wave term, -2K log(K (r1 + a)), a = -(z+zeta),
// r1 = sqrt(R^2 + a^2) (Newman 1985), with its derivatives
// d/dR = -2K R / (r1 (r1 + a)) and d/dz = 2K / r1. Declares the 1/r1 image like the deep term.
class LogWave final : public WaveTerm {
 public:
  explicit LogWave(double K) : K_(K) {}
  std::string settings() const override { return "test log wave term"; }
  std::vector<Image> images() const override { return {{-1.0, 0.0, 1.0}}; }
  void evaluate(std::span<const WavePoint> p, std::span<WaveValue> out) const override {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double a = -(p[i].z + p[i].zeta), R = p[i].R;
      const double r1 = std::hypot(R, a);
      out[i] = {-2 * K_ * std::log(K_ * (r1 + a)), -2 * K_ * R / (r1 * (r1 + a)), 2 * K_ / r1};
    }
  }

 private:
  double K_;
};

struct Influence {
  MatrixXcdR S, D;
};

Influence full(const GreenFunction& g, const Mesh& src, const Points& pts, const Points& nrm) {
  Influence r;
  const Targets t{&pts, &nrm};
  assemble_dense(g, t, src, r.S, r.D);
  return r;
}

Points unit_z(int n) {
  Points p(n, 3);
  for (int i = 0; i < n; ++i) p.row(i) << 0, 0, 1;
  return p;
}

}  // namespace

// Rankine kind: every entry of an offset block equals the panel integral (1e-13), and the
// block filled by assemble_dense equals one influence() call.
TEST(CompositeGreen, RankineBlockMatchesPanelIntegrals) {
  const Mesh m = test::triangulated_sphere(3, 1.0, Vec3(0, 0, -2));
  GreenSettings s;
  s.kind = Kind::Rankine;
  auto g = make_composite_green_function(s, nullptr);
  const Block b{5, 40, 7, 61};
  MatrixXcdR S(b.row_end - b.row_begin, b.col_end - b.col_begin), D(S.rows(), S.cols());
  g->influence({&m.centroids, &m.normals}, m, b, S, D);
  for (int i = b.row_begin; i < b.row_end; ++i)
    for (int j = b.col_begin; j < b.col_end; ++j) {
      std::array<Vec3, 4> v{m.vertex(j, 0), m.vertex(j, 1), m.vertex(j, 2), Vec3::Zero()};
      const auto r = rankine_panel_integral(m.centroid(i), v, 3);
      EXPECT_NEAR(S(i - b.row_begin, j - b.col_begin).real(), r.value, 1e-13);
      EXPECT_NEAR(D(i - b.row_begin, j - b.col_begin).real(), m.normal(i).dot(r.gradient), 1e-13);
      EXPECT_EQ(S(i - b.row_begin, j - b.col_begin).imag(), 0.0);
    }
  const Influence f = full(*g, m, m.centroids, m.normals);
  EXPECT_LT((f.S.block(b.row_begin, b.col_begin, S.rows(), S.cols()) - S).norm(), 1e-12);
  EXPECT_LT((f.D.block(b.row_begin, b.col_begin, S.rows(), S.cols()) - D).norm(), 1e-12);
}

// Image signs: with the zero-frequency function 1/r + 1/r1 the vertical derivative vanishes on
// z = 0 (phi_z = 0 there); with the infinite-frequency one 1/r - 1/r1 the value vanishes on z = 0.
// Field points on z = 0, sources below: 1e-12 absolute.
TEST(CompositeGreen, ZeroAndInfiniteFrequencyFreeSurfaceConditions) {
  const Mesh m = test::triangulated_sphere(3, 0.5, Vec3(0.2, 0, -0.8));
  Points pts(4, 3);
  pts << 0, 0, 0, 0.3, 0.1, 0, 2, -1, 0, 0.25, 0.05, 0;
  const Points nz = unit_z(4);
  GreenSettings s;
  s.kind = Kind::ZeroFrequency;
  const Influence z = full(*make_composite_green_function(s, nullptr), m, pts, nz);
  s.kind = Kind::InfiniteFrequency;
  const Influence inf = full(*make_composite_green_function(s, nullptr), m, pts, nz);
  EXPECT_LT(z.D.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(z.S.cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(inf.S.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(inf.D.cwiseAbs().maxCoeff(), 1e-3);
  // Finite depth: the infinite-frequency series still vanishes on z = 0 (S = 0 on the surface
  // targets); the zero-frequency function is not implemented there.
  s.depth = 10;
  const Influence infd = full(*make_composite_green_function(s, nullptr), m, pts, nz);
  EXPECT_LT(infd.S.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(infd.D.cwiseAbs().maxCoeff(), 1e-3);
  s.kind = Kind::ZeroFrequency;
  EXPECT_THROW(make_composite_green_function(s, nullptr), seabem::Error);
}

// Polynomial wave term g = c0 + c1 R^2 + c2 (z + zeta) over a horizontal and a vertical grid of
// rectangles (a x b): int g dS = c0 A + c1 (A |x_h - c_h|^2 + J) + c2 A (z + c_z), with
// J = A (a^2 + b^2)/12 (horizontal) or A a^2/12 (vertical, a horizontal side); gradient
// 2 c1 A (x_h - c_h) + c2 A e_z. Every rule above the centroid rule is exact for it (1e-12);
// the centroid rule misses exactly c1 J.
TEST(CompositeGreen, WaveQuadratureExactForPolynomialTerm) {
  auto wave = std::make_shared<PolynomialWave>();
  const Mesh horiz = test::flat_grid(3, 2, -0.6, -0.4, 1.2, 0.8, -0.35);
  // Vertical grid in the x-z plane at y = 0.2: rotate a flat grid (x, y, 0) -> (x, 0.2, y - 0.5).
  Mesh vert = test::flat_grid(3, 2, -0.6, 0.0, 1.2, 0.5, 0.0);
  for (int k = 0; k < vert.vertex_count(); ++k) {
    const Vec3 p = vert.vertices.row(k).transpose();
    vert.vertices.row(k) << p.x(), 0.2, p.y() - 0.5;
  }
  update_geometry(vert);
  Points pts(5, 3), nrm(5, 3);
  pts << 0.1, 0.05, -0.3, horiz.centroid(0).transpose(), vert.centroid(3).transpose(), 3, 2, -1, 0.5, -0.5, -0.1;
  nrm << 0, 0, 1, 0.6, 0, 0.8, 0, 1, 0, 1, 0, 0, 0, -0.6, 0.8;
  for (const Mesh* m : std::array<const Mesh*, 2>{&horiz, &vert}) {
    const bool is_h = m == &horiz;
    for (int config = 0; config < 3; ++config) {  // default tiers / all Duffy fan / all Gauss
      GreenSettings s;
      s.kind = Kind::Wave;
      if (config > 0) s.wave_quadrature.one_point_ratio = 1e9;
      if (config == 1) s.wave_quadrature.gauss_ratio = 1e9;
      if (config == 2) s.wave_quadrature.gauss_ratio = 0;
      const Influence w = full(*make_composite_green_function(s, wave), *m, pts, nrm);
      GreenSettings r;
      r.kind = Kind::Rankine;
      const Influence rk = full(*make_composite_green_function(r, nullptr), *m, pts, nrm);
      int n_one = 0, n_exact = 0;
      for (int i = 0; i < pts.rows(); ++i)
        for (int j = 0; j < m->panel_count(); ++j) {
          const Vec3 x = pts.row(i).transpose(), c = m->centroid(j), n = nrm.row(i).transpose();
          const double A = m->areas(j);
          const double a = 1.2 / 3, b = is_h ? 0.8 / 2 : 0.5 / 2;
          const double J = is_h ? A * (a * a + b * b) / 12 : A * a * a / 12;
          const Vec3 dh(x.x() - c.x(), x.y() - c.y(), 0);
          const cplx ev = wave->c0 * A + wave->c1 * (A * dh.squaredNorm() + J) + wave->c2 * A * (x.z() + c.z());
          const cplx ed = 2.0 * wave->c1 * A * n.dot(dh) + wave->c2 * A * n.z();
          const cplx sv = w.S(i, j) - rk.S(i, j), dv = w.D(i, j) - rk.D(i, j);
          const double dist = std::min((x - c).norm(), (Vec3(x.x(), x.y(), -x.z()) - c).norm());
          const double rel = dist / (s.wave_quadrature.one_point_ratio * m->radii(j));
          if (std::abs(rel - 1) < 1e-6) continue;  // on the tier boundary
          const bool one_point = rel > 1;
          n_one += one_point;
          n_exact += !one_point;
          EXPECT_NEAR(std::abs(sv - (one_point ? ev - wave->c1 * J : ev)), 0.0, 1e-12)
              << i << " " << j << " " << config;
          EXPECT_NEAR(std::abs(dv - ed), 0.0, 1e-12) << i << " " << j << " " << config;  // g_R linear in R
        }
      if (config == 0) {
        EXPECT_GT(n_one, 0);
      }
      EXPECT_GT(n_exact, 0);
    }
  }
}

// Free-surface (lid) panel, self term, log singularity at the centroid: the square of side s at
// z = 0 with g = -2K log(K R): int log R dA = s^2 [log(s/2) + log(2)/2 - 3/2 + pi/4] (polar
// integration over 8 right triangles), and int g_z dA = 2K int dA/R = 8 K s ln(1 + sqrt 2).
// The graded Duffy fan (apex at the singular point) converges fast with its order: relative
// error < 2e-4 (S) and 1e-3 (D) at the default order 4, < 1e-6 at order 8.
TEST(CompositeGreen, LidSelfTermLogSingularityAnalytic) {
  const double K = 1.7, side = 0.3;
  const Mesh lid = test::flat_grid(1, 1, -side / 2, -side / 2, side, side, 0.0);
  auto wave = std::make_shared<LogWave>(K);
  double prev_s = 1e300, prev_d = 1e300;
  for (int order : {2, 4, 8}) {
    GreenSettings s;
    s.wave_quadrature.near_order = order;
    auto g = make_composite_green_function(s, wave);
    GreenSettings zr;
    zr.kind = Kind::ZeroFrequency;  // the same images (1/r + 1/r1) without the wave term
    MatrixXcdR S(1, 1), D(1, 1), S0(1, 1), D0(1, 1);
    const Points nz = unit_z(1);
    g->influence({&lid.centroids, &nz}, lid, {0, 1, 0, 1}, S, D);
    make_composite_green_function(zr, nullptr)->influence({&lid.centroids, &nz}, lid, {0, 1, 0, 1}, S0, D0);
    const double A = side * side;
    const double int_log = A * (std::log(side / 2) + 0.5 * std::log(2.0) - 1.5 + pi / 4);
    const double expect_s = -2 * K * (A * std::log(K) + int_log);
    const double expect_d = 8 * K * side * std::log(1 + std::sqrt(2.0));
    const double es = std::abs((S(0, 0) - S0(0, 0)).real() - expect_s) / std::abs(expect_s);
    const double ed = std::abs((D(0, 0) - D0(0, 0)).real() - expect_d) / std::abs(expect_d);
    std::printf("lid self term, near order %d: rel. error S %.2e, D %.2e\n", order, es, ed);
    EXPECT_LT(es, prev_s);
    EXPECT_LT(ed, prev_d);
    prev_s = es;
    prev_d = ed;
    if (order == 4) {
      EXPECT_LT(es, 2e-4);
      EXPECT_LT(ed, 1e-3);
    }
    if (order == 8) {
      EXPECT_LT(es, 1e-6);
      EXPECT_LT(ed, 1e-6);
    }
  }
}

// Waterline panel (vertical, top edge on z = 0), field points at its own centroid and at the
// neighbours' centroids: the near rule converges with its order to a reference from a 16 x 16
// subdivision at order 8; the default order 4 is within 1e-3 of the panel's wave integral
// (measured 3e-4; order 6: 3e-5), and the error falls monotonically with the order.
TEST(CompositeGreen, WaterlinePanelWaveQuadratureConverges) {
  const double K = 2.0, hgt = 0.25, wid = 0.3;
  // Source: the vertical panel x in [0, wid], y = 0, z in [-hgt, 0], normal -y... orientation does
  // not matter for S; targets: its centroid, a point beside it and one below.
  Mesh src = test::flat_grid(1, 1, 0, 0, wid, hgt, 0);
  Mesh fine = test::flat_grid(16, 16, 0, 0, wid, hgt, 0);
  for (Mesh* m : {&src, &fine}) {
    for (int k = 0; k < m->vertex_count(); ++k) {
      const Vec3 p = m->vertices.row(k).transpose();
      m->vertices.row(k) << p.x(), 0.0, p.y() - hgt;
    }
    update_geometry(*m);
  }
  Points pts(3, 3), nrm(3, 3);
  pts << wid / 2, 0, -hgt / 2, 1.5 * wid, 0, -hgt / 2, wid / 2, 0.05, -0.03;
  nrm << 0, 1, 0, 0, 1, 0, 0, 0.6, 0.8;
  auto wave = std::make_shared<LogWave>(K);
  auto wave_part = [&](const Mesh& m, int order) {
    GreenSettings s;
    s.wave_quadrature.near_order = order;
    s.wave_quadrature.one_point_ratio = 1e9;  // force the near rule on every sub-panel
    s.wave_quadrature.gauss_ratio = 1e9;
    GreenSettings zr;
    zr.kind = Kind::ZeroFrequency;
    const Influence w = full(*make_composite_green_function(s, wave), m, pts, nrm);
    const Influence z = full(*make_composite_green_function(zr, nullptr), m, pts, nrm);
    return std::pair<Eigen::VectorXcd, Eigen::VectorXcd>((w.S - z.S).rowwise().sum(), (w.D - z.D).rowwise().sum());
  };
  const auto ref = wave_part(fine, 8);
  double prev = 1e300;
  for (int order : {1, 2, 3, 4, 6}) {
    const auto r = wave_part(src, order);
    const double es = (r.first - ref.first).cwiseAbs().maxCoeff() / ref.first.cwiseAbs().maxCoeff();
    const double ed = (r.second - ref.second).cwiseAbs().maxCoeff() / ref.second.cwiseAbs().maxCoeff();
    std::printf("waterline panel, near order %d: rel. error S %.2e, D %.2e\n", order, es, ed);
    if (order == 4) {
      EXPECT_LT(es, 1e-3);
      EXPECT_LT(ed, 1e-3);
    }
    if (order >= 2) {
      EXPECT_LT(es, prev);
    }
    prev = es;
  }
}

// point(): parts add up, gradients match central differences of the total (1e-6 relative).
TEST(CompositeGreen, PointSplitAndGradient) {
  GreenSettings s;
  auto g = make_composite_green_function(s, std::make_shared<LogWave>(1.3));
  const Vec3 x(0.3, -0.2, -0.4), xi(-0.1, 0.25, -0.7);
  const PointGreen p = g->point(x, xi);
  EXPECT_NEAR(p.rankine.real(), 1 / (x - xi).norm(), 1e-15);
  EXPECT_NEAR(p.image.real(), 1 / (x - Vec3(xi.x(), xi.y(), -xi.z())).norm(), 1e-15);
  EXPECT_NEAR(std::abs(p.total - (p.rankine + p.image + p.wave)), 0, 1e-15);
  for (int c = 0; c < 3; ++c) {
    Vec3 e = Vec3::Zero();
    e[c] = 1e-6;
    const cplx fd = (g->point(x + e, xi).total - g->point(x - e, xi).total) / 2e-6;
    EXPECT_NEAR(std::abs(p.grad_total[c] - fd), 0, 1e-6 * p.grad_total.norm()) << c;
  }
  EXPECT_NE(g->settings().find("green.wave: test log wave term"), std::string::npos);
}

// assemble_dense on 1 and 2 OpenMP threads gives identical matrices (tiles are independent and
// influence() is const): bitwise equality.
TEST(CompositeGreen, AssembleDenseThreadIndependent) {
  const Mesh m = test::triangulated_sphere(6, 0.5, Vec3(0, 0, -0.8));
  GreenSettings s;
  s.omega = 1.3;
  auto g = make_composite_green_function(s, std::make_shared<LogWave>(s.omega * s.omega / s.g));
  MatrixXcdR S1, D1, S2, D2;
  omp_set_num_threads(1);
  assemble_dense(*g, {&m.centroids, &m.normals}, m, S1, D1);
  omp_set_num_threads(2);
  assemble_dense(*g, {&m.centroids, &m.normals}, m, S2, D2);
  EXPECT_EQ((S1 - S2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((D1 - D2).cwiseAbs().maxCoeff(), 0.0);
}
