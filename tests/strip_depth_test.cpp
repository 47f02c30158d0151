// SPDX-License-Identifier: GPL-3.0-or-later
// The 2-D free-surface Green function of finite depth (seabem::strip::Green2d) against John's
// eigenfunction series, its boundary conditions and its deep-water limit; sections in finite depth.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "seabem/core/waves.hpp"
#include "seabem/strip/green2d.hpp"
#include "seabem/strip/section.hpp"
#include "strip_sections.hpp"

namespace {

using seabem::test::extrapolated;
using seabem::test::twin;

using seabem::strip::cplx;
using seabem::strip::Green2d;
using seabem::strip::Vec2;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

/// John's (1950) eigenfunction series of the same G (grad^2 G = 2 pi delta, Neumann on the bottom,
/// G_z = K G on z = 0, outgoing), written from the channel's vertical modes: with
/// N(f) = int_{-h}^0 f^2 dz and the roots k_n tan(k_n h) = -K,
///   G = -(i pi / k0) cosh k0(z+h) cosh k0(zeta+h) e^{i k0 |X|} / N0
///       - sum_n (pi / k_n) cos k_n(z+h) cos k_n(zeta+h) e^{-k_n |X|} / N_n,
/// an independent route (no wavenumber integral); converges for X != 0.
cplx john_series(double K, double h, const Vec2& p, const Vec2& q) {
  const double X = std::abs(p.x() - q.x());
  const double k0 = seabem::dispersion_wavenumber(K, h);
  const double n0 = 0.5 * h * (1 + std::sinh(2 * k0 * h) / (2 * k0 * h));
  cplx g =
      cplx(0, -kPi / k0) * std::cosh(k0 * (p.y() + h)) * std::cosh(k0 * (q.y() + h)) * std::exp(cplx(0, k0 * X)) / n0;
  for (int n = 1; n < 400; ++n) {
    // x tan x = -K h on ((n - 1/2) pi, n pi), by bisection.
    double lo = (n - 0.5) * kPi + 1e-12, hi = n * kPi;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (mid * std::tan(mid) + K * h < 0 ? lo : hi) = mid;
    }
    const double kn = 0.5 * (lo + hi) / h;
    const double nn = 0.5 * h * (1 + std::sin(2 * kn * h) / (2 * kn * h));
    const double term = kPi / kn * std::cos(kn * (p.y() + h)) * std::cos(kn * (q.y() + h)) * std::exp(-kn * X) / nn;
    g -= term;
    if (std::abs(term) < 1e-17 && kn * X > 30) break;
  }
  return g;
}

struct Case {
  double K, h;
};
constexpr Case kCases[] = {{0.3, 1.0}, {1.0, 1.0}, {0.5, 4.0}, {2.0, 2.5}, {0.05, 10.0}, {2.0, 10.0}};

// G equals John's series to 1e-9 (relative to |G|) at separations from 0.2 h to 5 h, field points on
// the surface, mid-depth and near the bottom.
TEST(StripGreenDepth, EqualsJohnsEigenfunctionSeries) {
  for (const Case& c : kCases) {
    const Green2d g(c.K, c.h);
    for (const Vec2& q : {Vec2(0.0, -0.1 * c.h), Vec2(0.4, -0.6 * c.h)})
      for (const double x : {0.2, 0.7, 1.5, 5.0})
        for (const double z : {0.0, -0.3, -0.9}) {
          const Vec2 p(q.x() + x * c.h, z * c.h);
          const cplx expected = john_series(c.K, c.h, p, q);
          EXPECT_LT(std::abs(g.value(p, q) - expected), 1e-9 * std::abs(expected))
              << c.K << " " << c.h << " " << p.transpose() << " " << q.transpose();
        }
  }
}

// G_z = K G on z = 0, G_z = 0 on z = -h, harmonic, the gradient equals finite differences of the
// value, reciprocal, and the far field (the evanescent modes gone by 10 h).
TEST(StripGreenDepth, BoundaryConditionsGradientAndFarField) {
  for (const Case& c : kCases) {
    const Green2d g(c.K, c.h);
    const Vec2 q(0.3, -0.35 * c.h);
    for (const double y : {-2.0, 0.0, 0.2, 1.5}) {
      const Vec2 top(y * c.h, 0.0), bottom(y * c.h, -c.h);
      const cplx v = g.value(top, q);
      EXPECT_LT(std::abs(g.gradient(top, q).y() - c.K * v), 1e-9 * (std::abs(v) + g.gradient(top, q).norm())) << y;
      EXPECT_LT(std::abs(g.gradient(bottom, q).y()), 1e-9 * (1 + g.gradient(bottom, q).norm()) / c.h) << y;
    }
    const double d = 1e-4 * c.h;
    for (const Vec2& p : {Vec2(1.0 * c.h, -0.7 * c.h), Vec2(-0.4 * c.h, -0.1 * c.h), Vec2(0.31, -0.9 * c.h)}) {
      const auto at = [&](double dy, double dz) { return g.value(p + Vec2(dy, dz), q); };
      const cplx laplacian = (at(d, 0) + at(-d, 0) + at(0, d) + at(0, -d) - 4.0 * at(0, 0)) / (d * d);
      const seabem::strip::Vec2c grad = g.gradient(p, q);
      EXPECT_LT(std::abs(laplacian), 1e-4 * grad.norm() / c.h) << p.transpose();
      const cplx dy = (at(d, 0) - at(-d, 0)) / (2 * d), dz = (at(0, d) - at(0, -d)) / (2 * d);
      EXPECT_LT(std::abs(grad.x() - dy) + std::abs(grad.y() - dz), 1e-7 * grad.norm()) << p.transpose();
      EXPECT_LT(std::abs(g.value(p, q) - g.value(q, p)), 1e-12 * std::abs(g.value(p, q))) << p.transpose();
    }
    const Vec2 far(q.x() + 10 * c.h, -0.5 * c.h);
    // (absolute: where the wave is small, deep sources with large K, G is what is left of terms of
    // order ln(10 h) = 2-5 that cancel)
    EXPECT_LT(std::abs(g.value(far, q) - g.far_field(far, q)), 2e-7) << c.K;
  }
}

// Deep water is the limit: the outgoing waves (Im G) to 1e-9 at K h = 20, the rest like 1 / (K h)^2
// or faster (the bottom's reflection of the near field): the difference from deep water falls by
// more than 3.5 from K h = 20 to 40 (4 to 17 measured), and is below 2 / (K h)^2 at 20.
TEST(StripGreenDepth, TendsToDeepWater) {
  for (const double K : {0.2, 1.0, 3.0}) {
    const Green2d deep(K), h20(K, 20 / K), h40(K, 40 / K);
    for (const auto& [p, q] :
         {std::pair{Vec2(0.7, -0.2), Vec2(0.0, -0.3)}, std::pair{Vec2(-2.0, -1.0), Vec2(1.0, -0.1)},
          std::pair{Vec2(0.05, -0.02), Vec2(0.0, -0.01)}}) {
      const cplx e = deep.value(p, q);
      const double d20 = std::abs(h20.value(p, q) - e), d40 = std::abs(h40.value(p, q) - e);
      EXPECT_LT(std::abs(h20.value(p, q).imag() - e.imag()), 1e-9 * std::abs(e)) << K << " " << p.transpose();
      EXPECT_LT(d20, 2.0 / 400) << K << " " << p.transpose();
      EXPECT_GT(d20 / d40, 3.5) << K << " " << p.transpose();
    }
  }
}

// A semicircle and twin semicircles in water of depth 1.5 R and 3 R: the damping equals the radiated
// waves' energy flux with the finite-depth group velocity, |R|^2 + |T|^2 = 1, and the Haskind-form
// wave force (finite-depth incident wave) equals the direct diffraction solution, all extrapolated
// from two meshes to 2e-3; deep water is the limit.
TEST(StripSectionDepth, EnergyHaskindAndDeepLimit) {
  const double R = 1.0;
  for (const double h : {1.5, 3.0})
    for (const bool pair : {false, true}) {
      const seabem::strip::Section coarse = pair ? twin(R, 48) : seabem::strip::semicircle(R, 64);
      const seabem::strip::Section fine = pair ? twin(R, 96) : seabem::strip::semicircle(R, 128);
      for (const double kr : {0.2, 0.6, 1.2}) {
        const double omega = std::sqrt(kr * kG / R), k = seabem::wave_number(omega, kG, h);
        double energy[2];
        Eigen::Vector3d pressure[2], waves[2];
        Eigen::Vector3cd direct[2], haskind[2];
        for (int m = 0; m < 2; ++m) {
          const seabem::strip::Section& s = m == 0 ? coarse : fine;
          const auto r = seabem::strip::radiate(s, omega, kRho, kG, true, h);
          pressure[m] = r.damping.diagonal(), waves[m] = r.damping_from_waves;
          const auto d = seabem::strip::diffract(s, omega, 1.0, kRho, kG, true, h);
          energy[m] = std::norm(d.reflection) + std::norm(d.transmission);
          direct[m] = d.force;
          const auto e = seabem::strip::excitation(r, k, omega, kPi / 2, 0.0, kRho, kG);
          haskind[m] = e.froude_krylov + e.diffraction;
        }
        const std::string at = std::to_string(h) + (pair ? " twin " : " single ") + std::to_string(kr);
        // (relative to rho omega R^2 where the twin's heave waves cancel, b33 -> 0)
        for (int j = 0; j < 2; ++j) {
          const double w = extrapolated(waves[0](j), waves[1](j));
          EXPECT_LT(std::abs(extrapolated(pressure[0](j), pressure[1](j)) - w),
                    2e-3 * std::max(w, kRho * omega * R * R))
              << at << " mode " << j;
        }
        EXPECT_NEAR(extrapolated(energy[0], energy[1]), 1.0, 2e-3) << at;
        const Eigen::Vector3cd a = 2 * direct[1] - direct[0], b = 2 * haskind[1] - haskind[0];
        EXPECT_LT((a - b).head<2>().norm(), 2e-3 * a.head<2>().norm()) << at;
      }
    }
  // The deep-water limit, 1 / (K h)^2 as the Green function: the difference falls by 4 (3 to 5)
  // from h = 20 R to 40 R at K R = 1, and is below 1e-2 of the coefficients at 20 R.
  const seabem::strip::Section s = seabem::strip::semicircle(R, 64);
  const double omega = std::sqrt(1.0 * kG / R);
  const auto deep = seabem::strip::radiate(s, omega, kRho, kG);
  double difference[2];
  for (int m = 0; m < 2; ++m) {
    const auto finite = seabem::strip::radiate(s, omega, kRho, kG, true, (m == 0 ? 20.0 : 40.0) * R);
    difference[m] = (finite.added_mass - deep.added_mass).norm() + (finite.damping - deep.damping).norm() / omega;
  }
  EXPECT_LT(difference[0], 1e-2 * deep.added_mass.norm());
  EXPECT_NEAR(difference[0] / difference[1], 4.0, 1.0);
}

}  // namespace
