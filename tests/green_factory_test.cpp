// SPDX-License-Identifier: GPL-3.0-or-later
// make_green_function: every kind builds, reports its parts, and the deep / finite-depth wave
// functions agree where depth no longer matters.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include <cmath>

#include "green_test_meshes.hpp"
#include "seabem/error.hpp"
#include "seabem/green/green.hpp"

using namespace seabem;
using namespace seabem::green;

TEST(GreenFactory, EveryKindBuildsAndDescribesItsParts) {
  for (Kind k : {Kind::Rankine, Kind::ZeroFrequency, Kind::InfiniteFrequency, Kind::Wave}) {
    GreenSettings s;
    s.kind = k;
    s.omega = 1.2;
    const auto g = make_green_function(s);
    const std::string d = g->settings();
    for (const char* part : {"green:", "green.rankine:", "green.images:", "green.wave"})
      EXPECT_NE(d.find(part), std::string::npos) << part << " in\n" << d;
  }
  GreenSettings s;
  s.depth = 20;
  EXPECT_NO_THROW(make_green_function(s));
  s.omega = 0;
  EXPECT_THROW(make_green_function(s), seabem::Error);
  s.omega = 1;
  s.kind = Kind::ZeroFrequency;
  EXPECT_THROW(make_green_function(s), seabem::Error);  // finite-depth limits not implemented
}

// Deep vs finite depth h = 200 m at omega = 2 rad/s (k0 h ~ 80, tanh = 1 to 1e-69): the
// influence matrices of a small body near the surface agree to 1e-3 of their largest entries
// (the finite-depth function differs from the deep one by O(e^(-2 k0 h)) plus its own accuracy).
TEST(GreenFactory, DeepAndVeryDeepFiniteDepthAgree) {
  const Mesh m = test::triangulated_sphere(2, 0.5, Vec3(0, 0, -0.6));
  GreenSettings s;
  s.omega = 2.0;
  MatrixXcdR S1, D1, S2, D2;
  assemble_dense(*make_green_function(s), {&m.centroids, &m.normals}, m, S1, D1);
  s.depth = 200;
  assemble_dense(*make_green_function(s), {&m.centroids, &m.normals}, m, S2, D2);
  EXPECT_LT((S1 - S2).cwiseAbs().maxCoeff(), 1e-3 * S1.cwiseAbs().maxCoeff());
  EXPECT_LT((D1 - D2).cwiseAbs().maxCoeff(), 1e-3 * D1.cwiseAbs().maxCoeff());
}

// point(): the total of the deep function equals 1/r + 1/r1 + wave at a sample pair, and the
// parts are finite.
TEST(GreenFactory, PointOfDeepFunction) {
  GreenSettings s;
  s.omega = 1.0;
  const auto g = make_green_function(s);
  const Vec3 x(1.0, 0.5, -0.3), xi(0.2, -0.1, -0.8);
  const PointGreen p = g->point(x, xi);
  EXPECT_NEAR(p.rankine.real(), 1 / (x - xi).norm(), 1e-15);
  EXPECT_NEAR(p.image.real(), 1 / (x - Vec3(xi.x(), xi.y(), -xi.z())).norm(), 1e-15);
  EXPECT_GT(p.wave.imag(), 0.0);  // exp(-i omega t): Im G > 0 near R = 0 (green.hpp)
  EXPECT_NEAR(std::abs(p.total - p.rankine - p.image - p.wave), 0.0, 1e-14);
}

// Finite-depth infinite-frequency function (image series of both planes, docs/green_rankine.md):
// G = 0 on the free surface z = 0 (exact: the images cancel in pairs, 1e-14 of 1/r) and dG/dz = 0
// on the bed z = -h to the series' truncation, 1e-5 of |grad(1/r)| + 1/h^2 (the truncated images
// are 2 N h = 240 m away: measured 2e-6), for sources
// at several depths and horizontal offsets up to 3 h; and at h = 400 m it is the deep-water
// 1/r - 1/r1 to 1e-6.
TEST(GreenFactory, FiniteDepthInfiniteFrequencyBoundaryConditions) {
  const double h = 5.0;
  seabem::green::GreenSettings s;
  s.kind = seabem::green::Kind::InfiniteFrequency;
  s.depth = h;
  const auto g = seabem::green::make_green_function(s);
  EXPECT_NE(g->settings().find("infinite frequency in depth"), std::string::npos);
  double worst_bed = 0;
  for (double zeta : {-0.3, -2.0, -4.6})
    for (double R : {0.0, 0.7, 4.0, 15.0}) {
      const seabem::Vec3 xi(0.0, 0.0, zeta);
      const seabem::Vec3 top(R + 0.1, 0.2, 0.0), bed(R + 0.1, 0.2, -h);
      const auto pt = g->point(top, xi), pb = g->point(bed, xi);
      const double scale_top = 1.0 / (top - xi).norm(), scale_bed = 1.0 / (bed - xi).squaredNorm() + 1.0 / (h * h);
      EXPECT_LT(std::abs(pt.total), 1e-14 * scale_top) << "zeta " << zeta << " R " << R;
      worst_bed = std::max(worst_bed, std::abs(pb.grad_total.z()) / scale_bed);
      EXPECT_LT(std::abs(pb.grad_total.z()), 1e-5 * scale_bed) << "zeta " << zeta << " R " << R;
    }
  std::printf("[ info ] finite-depth infinite frequency: worst |dG/dz| on the bed / (|grad 1/r| + 1/h^2) = %.1e\n",
              worst_bed);
  s.depth = 400.0;
  seabem::green::GreenSettings d = s;
  d.depth = std::numeric_limits<double>::infinity();
  const auto gd = seabem::green::make_green_function(s), gi = seabem::green::make_green_function(d);
  const seabem::Vec3 x(1.0, 0.5, -0.7), xi(0.0, 0.0, -1.2);
  EXPECT_NEAR(std::abs(gd->point(x, xi).total - gi->point(x, xi).total), 0.0, 1e-6 * std::abs(gi->point(x, xi).total));
}
