// SPDX-License-Identifier: GPL-3.0-or-later
// The 2-D deep-water Green function and the close-fit radiation of sections (seabem::strip).
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"
#include "seabem/strip/green2d.hpp"
#include "seabem/strip/section.hpp"
#include "strip_sections.hpp"

namespace {

using seabem::test::extrapolated;
using seabem::test::twin;

using seabem::strip::cplx;
using seabem::strip::DeepGreen2d;
using seabem::strip::Vec2;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1025.0, kG = 9.81;

/// PV int_0^inf exp(k Z) cos(k X) / (K - k) dk by quadrature: the pole subtracted on [0, 2K]
/// (its principal value over the symmetric interval is zero), Gauss-Legendre pieces beyond.
double pv_integral(double K, double Z, double X) {
  const auto f = [&](double k) { return std::exp(k * Z) * std::cos(k * X); };
  double sum = 0;
  const int pieces = 400;
  const double end = 2 * K + 60.0 / std::abs(Z);
  for (int p = 0; p < pieces; ++p) {
    const double a = 2 * K * p / pieces, b = 2 * K * (p + 1) / pieces;
    const seabem::GaussRule r = seabem::gauss_legendre(8, a, b);
    for (std::size_t k = 0; k < r.x.size(); ++k) sum += r.w[k] * (f(r.x[k]) - f(K)) / (K - r.x[k]);
    // beyond 2K: pieces clustered where 1 / (K - k) varies fastest
    const double c = 2 * K + (end - 2 * K) * std::pow(double(p) / pieces, 3),
                 d = 2 * K + (end - 2 * K) * std::pow(double(p + 1) / pieces, 3);
    const seabem::GaussRule t = seabem::gauss_legendre(8, c, d);
    for (std::size_t k = 0; k < t.x.size(); ++k) sum += t.w[k] * f(t.x[k]) / (K - t.x[k]);
  }
  return sum;
}

// G against its definition ln r - ln r1 + 2 PV int ... - 2 pi i exp(K Z) cos(K X): 1e-9 (the
// quadrature's accuracy).
TEST(StripGreen2d, EqualsItsIntegralDefinition) {
  for (const double K : {0.3, 1.0, 4.0}) {
    const DeepGreen2d g(K);
    for (const auto& [p, q] :
         {std::pair{Vec2(0.7, -0.2), Vec2(0.0, -0.3)}, std::pair{Vec2(-2.0, -1.0), Vec2(1.0, -0.1)},
          std::pair{Vec2(0.05, -0.02), Vec2(0.0, -0.01)}, std::pair{Vec2(0.0, -1.5), Vec2(0.0, -0.5)}}) {
      const double X = p.x() - q.x(), Z = p.y() + q.y();
      const Vec2 image(q.x(), -q.y());
      const cplx expected(std::log((p - q).norm()) - std::log((p - image).norm()) + 2 * pv_integral(K, Z, X),
                          -2 * kPi * std::exp(K * Z) * std::cos(K * X));
      EXPECT_LT(std::abs(g.value(p, q) - expected), 1e-9 * std::abs(expected)) << K << " " << p.transpose();
    }
  }
}

// Harmonic, G_z = K G on z = 0, the gradient = finite differences of the value, the far field.
TEST(StripGreen2d, FreeSurfaceConditionLaplaceAndFarField) {
  const double K = 0.8;
  const DeepGreen2d g(K);
  const Vec2 q(0.3, -0.4);
  for (const double y : {-3.0, 0.0, 0.2, 1.5, 7.0}) {
    const Vec2 p(y, 0.0);
    EXPECT_LT(std::abs(g.gradient(p, q).y() - K * g.value(p, q)), 1e-10 * std::abs(g.value(p, q))) << y;
  }
  const double h = 1e-4;
  for (const Vec2& p : {Vec2(1.0, -0.7), Vec2(-0.4, -0.1), Vec2(0.31, -2.0)}) {
    const cplx laplacian = (g.value(p + Vec2(h, 0), q) + g.value(p - Vec2(h, 0), q) + g.value(p + Vec2(0, h), q) +
                            g.value(p - Vec2(0, h), q) - 4.0 * g.value(p, q)) /
                           (h * h);
    EXPECT_LT(std::abs(laplacian), 2e-5 * std::abs(g.gradient(p, q).norm())) << p.transpose();
    const seabem::strip::Vec2c grad = g.gradient(p, q);
    const cplx dy = (g.value(p + Vec2(h, 0), q) - g.value(p - Vec2(h, 0), q)) / (2 * h);
    const cplx dz = (g.value(p + Vec2(0, h), q) - g.value(p - Vec2(0, h), q)) / (2 * h);
    EXPECT_LT(std::abs(grad.x() - dy) + std::abs(grad.y() - dz), 1e-7 * grad.norm()) << p.transpose();
  }
  // |G - far field| falls like 1 / (K |y|).
  for (const double y : {200.0, -400.0}) {
    const Vec2 p(y, -0.5);
    EXPECT_LT(std::abs(g.value(p, q) - g.far_field(p, q)), 3.0 / (K * std::abs(y))) << y;
  }
}

double heave_added_mass_coefficient(const seabem::strip::SectionRadiation& r, double radius) {
  return r.added_mass(1, 1) / (kRho * kPi * radius * radius / 2);
}

// The semicircle: roll about its centre moves no water (n_4 = 0); heave and sway do not couple;
// the damping equals the radiated waves' energy flux. The method converges at first order in the
// segment length (StripSection.SemicircleConvergesAtFirstOrder), so the energy balance is checked
// on the values extrapolated from 64 and 128 segments: 1e-3 (measured 1e-5 to 7e-4, growing with KR;
// 5e-3 at 64 segments alone).
TEST(StripSection, SemicircleEnergyAndRoll) {
  const double R = 1.0;
  const seabem::strip::Section coarse = seabem::strip::semicircle(R, 64), fine = seabem::strip::semicircle(R, 128);
  for (const double kr : {0.1, 0.5, 1.0, 1.5}) {
    const double omega = std::sqrt(kr * kG / R);
    const auto r = seabem::strip::radiate(coarse, omega, kRho, kG);
    const auto f = seabem::strip::radiate(fine, omega, kRho, kG);
    const double scale = kRho * R * R;
    EXPECT_LT(std::abs(r.added_mass(2, 2)) + std::abs(r.damping(2, 2)) / omega, 1e-10 * scale * R * R) << kr;
    EXPECT_LT(std::abs(r.added_mass(0, 1)) + std::abs(r.added_mass(1, 0)), 1e-9 * scale) << kr;
    for (int j = 0; j < 2; ++j) {
      const double pressure = extrapolated(r.damping(j, j), f.damping(j, j));
      const double waves = extrapolated(r.damping_from_waves(j), f.damping_from_waves(j));
      EXPECT_NEAR(pressure / waves, 1.0, 1e-3) << kr << " mode " << j;
      EXPECT_GT(pressure, 0);
    }
  }
}

// High frequency: the free surface acts as phi = 0, the heaving semicircle as half a circle in
// translation, A33 -> rho pi R^2 / 2 (Lewis 1929's coefficient 1).
TEST(StripSection, SemicircleHeaveTendsToLewisLimit) {
  const double R = 1.0;
  const auto r = seabem::strip::radiate(seabem::strip::semicircle(R, 128), std::sqrt(40.0 * kG / R), kRho, kG);
  EXPECT_NEAR(heave_added_mass_coefficient(r, R), 1.0, 0.02);
}

// First-order convergence of A33: the differences halve from 32-64 to 64-128 to 128-256 segments
// (ratios within 0.45-0.55), and the extrapolated values of the two finer pairs agree to 2e-4.
TEST(StripSection, SemicircleConvergesAtFirstOrder) {
  const double R = 2.0, omega = std::sqrt(0.8 * kG / R);
  double a[4];
  for (int k = 0; k < 4; ++k)
    a[k] = heave_added_mass_coefficient(seabem::strip::radiate(seabem::strip::semicircle(R, 32 << k), omega), R);
  for (int k = 0; k < 2; ++k) {
    const double ratio = (a[k + 2] - a[k + 1]) / (a[k + 1] - a[k]);
    EXPECT_GT(ratio, 0.45) << k;
    EXPECT_LT(ratio, 0.55) << k;
  }
  EXPECT_NEAR(extrapolated(a[1], a[2]) / extrapolated(a[2], a[3]), 1.0, 2e-4);
}

/// Ursell's (1949) multipole solution of the heaving semicircle, as an independent reference: a
/// source at the origin (the Green function, checked above against its integral definition) and
/// the wave-free potentials cos(2m t) / r^2m + K / (2m - 1) cos((2m - 1) t) / r^(2m - 1) (t from the
/// downward vertical), fitted to d psi / dr = n_z = -cos t on r = R by least squares at 400 angles.
/// Returns A33 + (i / omega) B33 per unit length.
cplx ursell_heave(double R, double omega, int multipoles = 24) {
  const double K = omega * omega / kG;
  const DeepGreen2d source(K);
  const int points = 400;
  Eigen::MatrixXcd a(points, multipoles + 1);
  Eigen::VectorXcd b(points);
  const auto angle = [&](int k) { return 0.5 * kPi * (k + 0.5) / points; };  // one side (symmetry)
  for (int k = 0; k < points; ++k) {
    const double t = angle(k);
    const Vec2 p(R * std::sin(t), -R * std::cos(t)), n(std::sin(t), -std::cos(t));
    a(k, 0) = n.cast<cplx>().dot(source.gradient(p, Vec2(0, 0)));
    for (int m = 1; m <= multipoles; ++m) {
      const double even = 2 * m, odd = 2 * m - 1;
      // d/dr of the wave-free potential, scaled by R^2m
      a(k, m) = -even * std::cos(even * t) / R - K * std::cos(odd * t);
    }
    b(k) = -std::cos(t);
  }
  const Eigen::VectorXcd c = a.colPivHouseholderQr().solve(b);
  cplx force = 0;  // -rho int psi n_z ds over both sides
  for (int k = 0; k < points; ++k) {
    const double t = angle(k);
    const Vec2 p(R * std::sin(t), -R * std::cos(t));
    cplx psi = c(0) * source.value(p, Vec2(0, 0));
    for (int m = 1; m <= multipoles; ++m) {
      const double even = 2 * m, odd = 2 * m - 1;
      psi += c(m) * (std::cos(even * t) + K * R / odd * std::cos(odd * t));
    }
    force += psi * (-std::cos(t)) * R * (0.5 * kPi / points);
  }
  return -kRho * 2.0 * force;
}

// The close-fit heave coefficients of the semicircle (extrapolated from 64 and 128 segments) against
// Ursell's multipole solution: 2e-3 of rho pi R^2 / 2 for the added mass, 2e-3 relative for the
// damping, KR from 0.05 to 1.5.
TEST(StripSection, SemicircleHeaveMatchesUrsellsMultipoles) {
  const double R = 1.0;
  const seabem::strip::Section coarse = seabem::strip::semicircle(R, 64), fine = seabem::strip::semicircle(R, 128);
  const double half = kRho * kPi * R * R / 2;
  for (const double kr : {0.05, 0.2, 0.5, 1.0, 1.5}) {
    const double omega = std::sqrt(kr * kG / R);
    const cplx ursell = ursell_heave(R, omega);
    const auto c = seabem::strip::radiate(coarse, omega, kRho, kG), f = seabem::strip::radiate(fine, omega, kRho, kG);
    const double a33 = extrapolated(c.added_mass(1, 1), f.added_mass(1, 1));
    const double b33 = extrapolated(c.damping(1, 1), f.damping(1, 1));
    EXPECT_NEAR(a33 / half, ursell.real() / half, 2e-3) << kr;
    EXPECT_NEAR(b33 / (ursell.imag() * omega), 1.0, 2e-3) << kr;
    std::printf("KR %.2f  A33/(rho pi R^2/2) %.5f (Ursell %.5f)  B33/(rho pi R^2 omega/2) %.5f (Ursell %.5f)\n", kr,
                a33 / half, ursell.real() / half, b33 / (half * omega), ursell.imag() * omega / (half * omega));
  }
}

// Irregular frequencies: the semicircle's first in heave lies near KR = 1.8. Without the lid the
// close-fit heave added mass there is off Ursell's (which has none) by several per cent and the
// energy balance breaks; with the lid both hold (2e-3 of rho pi R^2 / 2 extrapolated from 64 and
// 128 segments; the energy balance within 1 % on 64 segments alone) on a fine scan across it.
TEST(StripSection, LidRemovesTheIrregularFrequency) {
  const double R = 1.0, half = kRho * kPi * R * R / 2;
  const seabem::strip::Section coarse = seabem::strip::semicircle(R, 64), fine = seabem::strip::semicircle(R, 128);
  double worst_without = 0;
  for (double kr = 1.70; kr <= 1.90 + 1e-9; kr += 0.02) {
    const double omega = std::sqrt(kr * kG / R);
    const cplx ursell = ursell_heave(R, omega);
    const auto c = seabem::strip::radiate(coarse, omega, kRho, kG), f = seabem::strip::radiate(fine, omega, kRho, kG);
    EXPECT_NEAR(extrapolated(c.added_mass(1, 1), f.added_mass(1, 1)) / half, ursell.real() / half, 2e-3) << kr;
    EXPECT_NEAR(c.damping(1, 1) / c.damping_from_waves(1), 1.0, 0.01) << kr;
    const auto plain = seabem::strip::radiate(coarse, omega, kRho, kG, false);
    worst_without = std::max(worst_without, std::abs(plain.added_mass(1, 1) - ursell.real()) / half);
  }
  EXPECT_GT(worst_without, 0.02);  // the irregular frequency is there to remove
}

// Lewis forms: H = 1 and sigma = pi/4 is the semicircle (same coefficients to 1e-12); other forms
// have the requested breadth, draft and area (the polygon of 400 segments: 1e-4).
TEST(StripSection, LewisFormsHaveTheirBreadthDraftAndArea) {
  const double omega = std::sqrt(0.7 * kG);
  const auto lewis = seabem::strip::radiate(seabem::strip::lewis_form(2.0, 1.0, kPi / 4, 64), omega);
  const auto circle = seabem::strip::radiate(seabem::strip::semicircle(1.0, 64), omega);
  EXPECT_LT((lewis.added_mass - circle.added_mass).norm(), 1e-9 * circle.added_mass.norm());
  EXPECT_LT((lewis.damping - circle.damping).norm(), 1e-9 * circle.damping.norm());
  for (const auto& [b, t, sigma] : {std::tuple{2.0, 1.0, 0.9}, std::tuple{3.0, 1.0, 0.7}, std::tuple{1.0, 1.0, 0.6}}) {
    const auto c = seabem::strip::lewis_form(b, t, sigma, 400).contours.front();
    double area = 0, depth = 0, width = c.front().x() - c.back().x();
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      area += 0.5 * (c[k].x() * c[k + 1].y() - c[k + 1].x() * c[k].y());
      depth = std::min(depth, c[k].y());
    }
    EXPECT_NEAR(width, b, 1e-12) << sigma;
    EXPECT_NEAR(-depth, t, 1e-4 * t) << sigma;
    EXPECT_NEAR(std::abs(area) / (b * t), sigma, 1e-4) << b << " " << sigma;
  }
  EXPECT_THROW(seabem::strip::lewis_form(2.0, 1.0, 0.2, 32), seabem::Error);
}

// Twin semicircles 3R apart (centres at y = +-1.5 R): no sway-heave coupling, waves of equal
// height on both sides in heave, sway-roll reciprocity and the energy balance (extrapolated
// from 48 and 96 segments per hull).
TEST(StripSection, TwinSemicirclesEnergyAndSymmetry) {
  const double R = 1.0;
  const seabem::strip::Section coarse = twin(R, 48), fine = twin(R, 96);
  for (const double kr : {0.3, 0.7, 1.2}) {
    const double omega = std::sqrt(kr * kG / R);
    const auto r = seabem::strip::radiate(coarse, omega, kRho, kG);
    const auto f = seabem::strip::radiate(fine, omega, kRho, kG);
    for (int j = 0; j < 3; ++j) {
      const double pressure = extrapolated(r.damping(j, j), f.damping(j, j));
      const double waves = extrapolated(r.damping_from_waves(j), f.damping_from_waves(j));
      EXPECT_NEAR(pressure / waves, 1.0, 1e-3) << kr << " mode " << j;
    }
    EXPECT_NEAR(
        extrapolated(r.added_mass(0, 2), f.added_mass(0, 2)) / extrapolated(r.added_mass(2, 0), f.added_mass(2, 0)),
        1.0, 1e-3)
        << kr;
    EXPECT_LT(std::abs(f.added_mass(0, 1)), 1e-8 * kRho * R * R) << kr;
    EXPECT_NEAR(std::abs(f.wave_amplitude(1, 0)), std::abs(f.wave_amplitude(1, 1)), 1e-9) << kr;
  }
}

/// The heave of twin semicircles (radius R, centres y = +-s) by multipoles, as Ohkusu (1969)
/// solved it, an independent reference for the close-fit twin sections: about each centre a wave
/// source G, a wave horizontal dipole dG/d eta, and Ursell's wave-free multipoles, symmetric
/// cos(2m t) / r^2m + K / (2m - 1) cos((2m - 1) t) / r^(2m - 1) and antisymmetric
/// sin((2m + 1) t) / r^(2m + 1) + K / 2m sin(2m t) / r^2m (t from the downward vertical), the
/// left cylinder's the mirror image of the right's (heave is symmetric about y = 0); the body
/// condition d psi / dn = n_z fitted by least squares at 400 points on the right cylinder (the fit
/// converges slowly near the waterline corners, the force fast: the test checks 24 against 32
/// multipoles). Returns A33 + (i / omega) B33 per unit length of the pair.
cplx twin_multipole_heave(double R, double s, double omega, int multipoles) {
  const double K = omega * omega / kG;
  const DeepGreen2d green(K);
  const Vec2 centre(s, 0);
  const int n = 2 + 2 * multipoles;
  // The basis about the right centre at p: values and gradients. The multipoles are real and
  // imaginary parts of powers of u = -z + i (y - s) = r e^{i t}.
  const auto basis = [&](const Vec2& p, Eigen::VectorXcd& value, Eigen::MatrixXcd& gradient) {
    value.resize(n), gradient.resize(2, n);
    value(0) = green.value(p, centre);
    gradient.col(0) = green.gradient(p, centre);
    const double h = 1e-5 * R;
    const Vec2 dq(h, 0);
    value(1) = (green.value(p, centre + dq) - green.value(p, centre - dq)) / (2 * h);
    gradient.col(1) = (green.gradient(p, centre + dq) - green.gradient(p, centre - dq)) / (2 * h);
    const cplx u(-p.y() / R, (p.x() - s) / R);
    // Re and -Im of u^-k with their gradients: d/dy = i F', d/dz = -F' (in units of 1/R).
    const auto part = [&](int k, bool real, cplx& f, Eigen::Vector2cd& g) {
      const cplx F = std::pow(u, -k), dF = -double(k) * std::pow(u, -k - 1);
      f = real ? F.real() : -F.imag();
      const cplx dy = cplx(0, 1) * dF / R, dz = -dF / R;
      g = real ? Eigen::Vector2cd(dy.real(), dz.real()) : Eigen::Vector2cd(-dy.imag(), -dz.imag());
    };
    for (int m = 1; m <= multipoles; ++m) {
      cplx f1, f2;
      Eigen::Vector2cd g1, g2;
      part(2 * m, true, f1, g1), part(2 * m - 1, true, f2, g2);
      const double cs = K * R / (2 * m - 1);
      value(1 + m) = f1 + cs * f2, gradient.col(1 + m) = g1 + cs * g2;
      part(2 * m + 1, false, f1, g1), part(2 * m, false, f2, g2);
      const double ca = K * R / (2 * m);
      value(1 + multipoles + m) = f1 + ca * f2, gradient.col(1 + multipoles + m) = g1 + ca * g2;
    }
  };
  // The pair's basis: the right centre's at p plus its mirror image's, psi(y, z) = f(p) + f(-y, z).
  const auto pair_basis = [&](const Vec2& p, Eigen::VectorXcd& value, Eigen::MatrixXcd& gradient) {
    Eigen::VectorXcd v2;
    Eigen::MatrixXcd g2;
    basis(p, value, gradient);
    basis(Vec2(-p.x(), p.y()), v2, g2);
    value += v2;
    gradient.row(0) -= g2.row(0);
    gradient.row(1) += g2.row(1);
  };
  const int points = 400;
  const auto at = [&](int k) {
    const double t = -0.5 * kPi + kPi * (k + 0.5) / points;
    return std::pair{Vec2(s + R * std::sin(t), -R * std::cos(t)), Vec2(std::sin(t), -std::cos(t))};
  };
  Eigen::MatrixXcd a(points, n);
  Eigen::VectorXcd b(points);
  for (int k = 0; k < points; ++k) {
    const auto [p, normal] = at(k);
    Eigen::VectorXcd v;
    Eigen::MatrixXcd g;
    pair_basis(p, v, g);
    a.row(k) = normal.cast<cplx>().transpose() * g;
    b(k) = normal.y();
  }
  const Eigen::VectorXcd c = a.colPivHouseholderQr().solve(b);
  cplx force = 0;  // -rho int psi n_z ds over both cylinders
  for (int k = 0; k < points; ++k) {
    const auto [p, normal] = at(k);
    Eigen::VectorXcd v;
    Eigen::MatrixXcd g;
    pair_basis(p, v, g);
    force += v.cwiseProduct(c).sum() * normal.y() * R * kPi / double(points);
  }
  return -kRho * 2.0 * force;
}

// Twin semicircles 3R apart (centres +-1.5 R) heave as the multipole solution of Ohkusu's kind
// (converged to 1e-3 of rho pi R^2 between 24 and 32 multipoles): the close-fit A33 and B33
// (extrapolated from 48 and 96 segments per contour) within 2 % of rho pi R^2 (measured at most
// 0.01, in B33 at KR 0.6) over KR 0.2-1.2, on both sides of the gap's resonance near KR 0.7 where
// A33 changes sign (at 0.7 itself both methods' small errors shift the sharp peak: 2 % in B33).
TEST(StripSection, TwinSemicirclesHeaveMatchesMultipoles) {
  const double R = 1.0, s = 1.5 * R, scale = kRho * kPi * R * R;
  const seabem::strip::Section coarse = twin(R, 48), fine = twin(R, 96);
  for (const double kr : {0.2, 0.4, 0.6, 0.8, 1.2}) {
    const double omega = std::sqrt(kr * kG / R);
    const cplx reference = twin_multipole_heave(R, s, omega, 32), fewer = twin_multipole_heave(R, s, omega, 24);
    EXPECT_LT(std::abs(reference - fewer), 1e-3 * scale) << kr << ": the multipole reference has not converged";
    const auto c = seabem::strip::radiate(coarse, omega, kRho, kG), f = seabem::strip::radiate(fine, omega, kRho, kG);
    const double a33 = extrapolated(c.added_mass(1, 1), f.added_mass(1, 1));
    const double b33 = extrapolated(c.damping(1, 1), f.damping(1, 1));
    std::printf("twin KR %.2f  A33/(rho pi R^2) %.5f (multipoles %.5f)  B33/(rho pi R^2 omega) %.5f (%.5f)\n", kr,
                a33 / scale, reference.real() / scale, b33 / (scale * omega), reference.imag() / scale);
    EXPECT_NEAR(a33 / scale, reference.real() / scale, 0.02) << kr;
    EXPECT_NEAR(b33 / (scale * omega), reference.imag() / scale, 0.02) << kr;
  }
}

// Beam-sea diffraction of the semicircle and of twin semicircles: the energy of the reflected and
// transmitted waves is the incident wave's, |R|^2 + |T|^2 = 1; the Haskind form of the diffraction
// force (the radiation potentials, as strip theory uses it) equals the direct diffraction solution
// (both extrapolated from two meshes, 2e-3); long waves push the semicircle up by rho g B per metre.
TEST(StripSection, BeamSeaDiffractionEnergyAndHaskind) {
  const double R = 1.0;
  const std::pair<seabem::strip::Section, seabem::strip::Section> cases[] = {
      {seabem::strip::semicircle(R, 64), seabem::strip::semicircle(R, 128)}, {twin(R, 48), twin(R, 96)}};
  for (const auto& [coarse, fine] : cases)
    for (const double kr : {0.2, 0.6, 1.2}) {
      const double omega = std::sqrt(kr * kG / R), k = kr / R;
      double energy[2];
      Eigen::Vector3cd direct[2], haskind[2];
      for (int m = 0; m < 2; ++m) {
        const seabem::strip::Section& s = m == 0 ? coarse : fine;
        const auto d = seabem::strip::diffract(s, omega, 1.0, kRho, kG);
        energy[m] = std::norm(d.reflection) + std::norm(d.transmission);
        direct[m] = d.force;
        const auto e =
            seabem::strip::excitation(seabem::strip::radiate(s, omega, kRho, kG), k, omega, kPi / 2, 0.0, kRho, kG);
        haskind[m] = e.froude_krylov + e.diffraction;
      }
      EXPECT_NEAR(extrapolated(energy[0], energy[1]), 1.0, 1e-3) << kr;
      const Eigen::Vector3cd a = 2 * direct[1] - direct[0], b = 2 * haskind[1] - haskind[0];
      EXPECT_LT((a - b).head<2>().norm(), 2e-3 * a.head<2>().norm()) << kr;
      EXPECT_LT(std::abs(a(2) - b(2)), 2e-3 * a.head<2>().norm() * R) << kr;
    }
  const double omega = std::sqrt(0.005 * kG / R);
  const auto d = seabem::strip::diffract(seabem::strip::semicircle(R, 64), omega, 1.0, kRho, kG);
  EXPECT_NEAR(std::abs(d.force(1)) / (kRho * kG * 2 * R), 1.0, 0.02);
}

}  // namespace
