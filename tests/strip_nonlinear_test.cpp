// SPDX-License-Identifier: GPL-3.0-or-later
// Pseudo-nonlinear strip theory (seabem/strip/nonlinear.hpp): sections on the instantaneous
// waterline against exact areas, its pressure force against the 3-D hydrostatics of the displaced
// hull, its small-amplitude limit against the linear strip theory, its convergence in phase steps.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/strip/hull.hpp"
#include "seabem/strip/nonlinear.hpp"

namespace {

using seabem::strip::Vec2;
constexpr double kPi = std::numbers::pi;

/// A closed Wigley hull L 10 m, B 1 m, T 0.625 m, its deck 0.5 m above the waterline (the form
/// continued above z = 0 narrows: its sides curve in and out of the water), split at z = 0.
seabem::Mesh closed_wigley() {
  seabem::HullSpec s;
  s.kind = seabem::HullKind::Wigley;
  s.length = 10, s.breadth = 1.0, s.draft = 0.625, s.resolution = 6;
  s.closed = true, s.freeboard = 0.5;
  return seabem::split_at_waterline(seabem::generate_hull(s)).mesh;
}

double area(const seabem::strip::Section& s) { return seabem::strip::properties(s).area; }

// A box section 2 m wide from z = -1 to a deck at 0.5 (a closed loop), a U-shaped wetted contour
// (open, wall-sided above), and a catamaran's Pi-shaped loop with a wet deck at z = 0.3: areas and
// breadths below a level are exact polygon areas.
TEST(StripNonlinear, ImmersedSectionsAreTheSlicesBelowTheLevel) {
  seabem::strip::HullSlice box{0, {{{1, -1}, {1, 0.5}, {-1, 0.5}, {-1, -1}, {1, -1}}}};
  for (const double level : {0.2, -0.5, 0.0}) {
    const seabem::strip::Section s = seabem::strip::immersed(box, level);
    ASSERT_EQ(s.contours.size(), 1u);
    EXPECT_NEAR(area(s), 2 * (1 + level), 1e-12) << level;
    EXPECT_NEAR(seabem::strip::properties(s).breadth, 2, 1e-12);
    for (const Vec2& p : s.contours.front()) EXPECT_LE(p.y(), 0.0);
    EXPECT_GT(s.contours.front().front().x(), s.contours.front().back().x());  // from the larger y
  }
  EXPECT_THROW(seabem::strip::immersed(box, 0.6), seabem::Error);    // the deck under water
  EXPECT_TRUE(seabem::strip::immersed(box, -1.2).contours.empty());  // out of the water

  const seabem::strip::HullSlice u{0, {{{1, 0}, {1, -1}, {-1, -1}, {-1, 0}}}};
  EXPECT_NEAR(area(seabem::strip::immersed(u, 0.3)), 2 * 1.3, 1e-12);  // continued vertically
  EXPECT_NEAR(area(seabem::strip::immersed(u, -0.25)), 2 * 0.75, 1e-12);

  // Two demihulls 1 m wide (y in [1, 2] and [-2, -1]) down to z = -1, joined by a deck at 0.3-0.6.
  const seabem::strip::HullSlice pi{
      0, {{{2, -1}, {2, 0.6}, {-2, 0.6}, {-2, -1}, {-1, -1}, {-1, 0.3}, {1, 0.3}, {1, -1}, {2, -1}}}};
  const seabem::strip::Section two = seabem::strip::immersed(pi, 0.1);
  EXPECT_EQ(two.contours.size(), 2u);
  EXPECT_NEAR(area(two), 2 * 1.1, 1e-12);
  const seabem::strip::Section tunnel = seabem::strip::immersed(pi, 0.4);  // the wet deck immersed
  EXPECT_EQ(tunnel.contours.size(), 1u);
  EXPECT_NEAR(area(tunnel), 4 * 1.4 - 2 * 1.3, 1e-12);
}

/// The hull's volume and centre of buoyancy after a heave dz (m, up) and a pitch theta (rad, bow
/// down) by the 3-D route: the vertices moved vertically by dz - x theta (strip theory's sections
/// stay vertical: a shear, the small-angle pitch), split at z = 0 and integrated over the panels.
seabem::Hydrostatics displaced(const seabem::Mesh& hull, double dz, double theta) {
  seabem::Mesh m = hull;
  for (int v = 0; v < m.vertices.rows(); ++v) m.vertices(v, 2) += dz - m.vertices(v, 0) * theta;
  for (auto& z : m.zones) z = seabem::Zone::Diffracting;
  const seabem::Mesh wet = seabem::split_at_waterline(m).mesh;
  return seabem::compute_hydrostatics(wet);
}

// The pressure force in calm water at heave and pitch offsets (a quarter of the draft, up and down;
// the Wigley form's sides curve both below and above the waterline, so the buoyancy is not linear in
// them) against rho g (V - V_0) and -rho g (V x_B - V_0 x_B0) of the displaced 3-D hull: 5e-5 of the
// buoyancy (its nonlinear part is 0.4-0.8 % of it; the moment 5e-5 of the buoyancy times L / 2) (the sections are
// integrated by a Gauss rule between the vertex stations, exact at rest and not across the cut's new vertices). And in
// a long wave of amplitude a the pressure is the hydrostatic one below the raised surface: the force of a heave -a in
// calm water.
TEST(StripNonlinear, PressureForceIsTheDisplacedHullsBuoyancy) {
  const seabem::Mesh hull = closed_wigley();
  const seabem::strip::StripModel linear(hull);
  const seabem::strip::PseudoNonlinearStrip nl(linear, hull);
  const double rg = 1025.0 * 9.81;
  const seabem::Hydrostatics rest = displaced(hull, 0, 0);
  const double buoyancy = rg * rest.volume;
  for (const auto& [dz, theta] :
       {std::pair{0.15, 0.0}, std::pair{-0.15, 0.0}, std::pair{0.0, 0.03}, std::pair{-0.1, -0.02}}) {
    const seabem::Hydrostatics h = displaced(hull, dz, theta);
    const Eigen::Vector2d f = nl.wave_force(0, kPi, 0, 0, dz, theta);
    EXPECT_NEAR(f(0), rg * (h.volume - rest.volume), 5e-5 * buoyancy) << dz << " " << theta;
    EXPECT_NEAR(f(1), -rg * (h.volume * h.centre_of_buoyancy.x() - rest.volume * rest.centre_of_buoyancy.x()),
                5e-5 * buoyancy * 5)
        << dz << " " << theta;
    if (theta == 0) {  // the nonlinear part itself, 100 times the tolerance
      EXPECT_GT(std::abs(f(0) + nl.section_stiffness()(0, 0) * dz), 5e-3 * buoyancy) << dz;
    }
  }
  const double a = 0.12;
  const Eigen::Vector2d wave = nl.wave_force(1e-9, kPi, 0, a, 0, 0), calm = nl.wave_force(0, kPi, 0, 0, -a, 0);
  EXPECT_NEAR((wave - calm).norm(), 0, 1e-6 * buoyancy);
  // Linear in small offsets: the sections' restoring.
  const double d = 1e-6;
  const Eigen::Vector2d dh = nl.wave_force(0, kPi, 0, 0, d, 0) / d, dp = nl.wave_force(0, kPi, 0, 0, 0, d) / d;
  const Eigen::Matrix2d& c = nl.section_stiffness();
  EXPECT_NEAR(-dh(0), c(0, 0), 1e-5 * c(0, 0));
  EXPECT_NEAR(-dp(1), c(1, 1), 1e-5 * c(1, 1));
  EXPECT_NEAR(-dh(1), c(1, 0), 1e-5 * c(1, 1));
}

/// Heave and pitch mass about the origin of the Wigley hull floating freely: m = rho V, the CoG
/// at the origin (x_B = 0 by symmetry), pitch radius of gyration L / 4.
struct Floating {
  Eigen::Matrix<double, 6, 6> mass = Eigen::Matrix<double, 6, 6>::Zero(), stiffness;
};
Floating floating(const seabem::Mesh& hull) {
  const seabem::strip::StripHydrostatics h = seabem::strip::strip_hydrostatics(hull, Eigen::Vector3d::Zero());
  Floating f;
  const double m = 1025.0 * h.volume;
  f.mass(0, 0) = f.mass(2, 2) = m, f.mass(4, 4) = m * 2.5 * 2.5;
  f.stiffness = h.stiffness;
  return f;
}

// As the wave amplitude tends to zero the motions tend to the linear strip theory's: on the Wigley
// hull at zero speed and Fn 0.3 in head seas, wavelengths 0.8-1.5 L, and in following seas at Fn 0.3
// (omega_e > 0 and < 0): a 0.1 mm wave's RAO within 2e-5 of the linear one (it is 1e-7 to 6e-6
// off), and the difference at 1 mm at least 5 times as large (it is of first order in the
// amplitude: the mesh's sides turn at the waterline vertices, so the sections' added mass and
// damping have a kink there); the mean sinkage and trim of second order (below 1e-2 of the
// amplitude at 1 mm).
TEST(StripNonlinear, SmallAmplitudeIsTheLinearStripTheory) {
  const seabem::Mesh hull = closed_wigley();
  const seabem::strip::StripModel linear(hull);
  const seabem::strip::PseudoNonlinearStrip nl(linear, hull);
  const Floating b = floating(hull);
  struct Case {
    double fn, wavelength, heading;
  };
  // Head seas; following seas, the waves overtaking the ship (11 m) and the ship them (4 m: omega_e < 0).
  const Case cases[] = {{0, 8, kPi},    {0, 11, kPi},   {0, 15, kPi}, {0.3, 8, kPi},
                        {0.3, 11, kPi}, {0.3, 15, kPi}, {0.3, 11, 0}, {0.3, 4, 0}};
  for (const auto& [fn, wavelength, heading] : cases) {
    const double omega = std::sqrt(9.81 * 2 * kPi / wavelength), speed = fn * std::sqrt(9.81 * 10);
    const seabem::strip::PseudoNonlinearResponse small = nl.response(omega, heading, speed, 1e-4, b.mass, b.stiffness),
                                                 mm = nl.response(omega, heading, speed, 1e-3, b.mass, b.stiffness);
    if (wavelength == 4) {
      EXPECT_LT(small.omega_e, 0);
    }
    EXPECT_TRUE(small.converged && mm.converged);
    for (const int j : {2, 4}) {
      const double lin = std::abs(small.linear_rao(j)), e4 = std::abs(small.rao(j) - small.linear_rao(j)),
                   e3 = std::abs(mm.rao(j) - mm.linear_rao(j));
      EXPECT_LT(e4, 2e-5 * lin) << "Fn " << fn << " lambda " << wavelength << " heading " << heading << " dof " << j;
      EXPECT_GT(e3, 5 * e4) << "Fn " << fn << " lambda " << wavelength << " heading " << heading << " dof " << j;
    }
    EXPECT_LT(std::abs(mm.sinkage), 1e-2 * mm.amplitude);
    EXPECT_LT(std::abs(mm.trim) * 5, 1e-2 * mm.amplitude);
  }
}

// At a finite amplitude (H / lambda = 1/75, a wavelength of 1.5 times the hull's length at Fn 0.3,
// near the heave and pitch resonance: the RAOs 5 % above the linear ones, the relative motion at the
// bow near the freeboard) the harmonic balance converges and its result does in the phase steps:
// 12 against 24 steps within 0.3 % of the RAO and 2 % of the mean sinkage.
TEST(StripNonlinear, FiniteAmplitudeConvergesInPhaseSteps) {
  const seabem::Mesh hull = closed_wigley();
  const seabem::strip::StripModel linear(hull);
  const Floating b = floating(hull);
  const double omega = std::sqrt(9.81 * 2 * kPi / 15), speed = 0.3 * std::sqrt(9.81 * 10), a = 0.1;
  seabem::strip::PseudoNonlinearOptions coarse, fine;
  fine.phase_steps = 24;
  const seabem::strip::PseudoNonlinearResponse r12 =
      seabem::strip::PseudoNonlinearStrip(linear, hull, coarse).response(omega, kPi, speed, a, b.mass, b.stiffness);
  const seabem::strip::PseudoNonlinearResponse r24 =
      seabem::strip::PseudoNonlinearStrip(linear, hull, fine).response(omega, kPi, speed, a, b.mass, b.stiffness);
  EXPECT_TRUE(r12.converged && r24.converged);
  for (const int j : {2, 4}) {
    EXPECT_LT(std::abs(r12.rao(j) - r24.rao(j)), 3e-3 * std::abs(r24.rao(j))) << j;
    std::printf("dof %d: linear %.5f, nonlinear %.5f (12 steps) %.5f (24); phase %.2f / %.2f deg\n", j,
                std::abs(r12.linear_rao(j)), std::abs(r12.rao(j)), std::abs(r24.rao(j)),
                std::arg(r12.linear_rao(j)) * 180 / kPi, std::arg(r24.rao(j)) * 180 / kPi);
  }
  std::printf("sinkage %.5g / %.5g m, trim %.5g / %.5g rad; iterations %d outer %d inner\n", r12.sinkage, r24.sinkage,
              r12.trim, r24.trim, r24.outer_iterations, r24.inner_iterations);
  EXPECT_NEAR(r12.sinkage, r24.sinkage, 0.02 * std::abs(r24.sinkage));
}

}  // namespace
