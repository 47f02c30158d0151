// SPDX-License-Identifier: GPL-3.0-or-later
// Sections cut from hull meshes and the hydrostatics integrated from them (seabem::strip).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/sections.hpp"
#include "seabem/solver/solver.hpp"
#include "seabem/strip/hull.hpp"

namespace {

/// A Wigley hull L 10 m, B 1 m, T 0.625 m (L/B 10, B/T 1.6), 6 panels along the draft.
seabem::HullSpec wigley() {
  seabem::HullSpec s;
  s.kind = seabem::HullKind::Wigley;
  s.length = 10, s.breadth = 1.0, s.draft = 0.625, s.resolution = 6;
  return s;
}

// The restoring of a twin hull (the USV catamaran form, and a Wigley hull) from its sections
// against the 3-D hydrostatics of the same panels: 1e-6 of the largest coefficient, the volume and
// the centre of buoyancy 1e-9 (both are exact for the flat-panel hull; the sections are integrated
// exactly between the vertex stations).
TEST(StripHull, SectionRestoringEqualsTheHydrostatics) {
  for (const seabem::HullSpec& spec : {seabem::usv_catamaran_spec(4), wigley()}) {
    const seabem::Mesh hull = seabem::generate_hull(spec);
    const Eigen::Vector3d cog(0.3, 0.0, 0.4);
    seabem::HydroInput in;
    in.cog = cog;
    const seabem::Hydrostatics h = seabem::compute_hydrostatics(hull, in);
    const seabem::strip::StripHydrostatics s = seabem::strip::strip_hydrostatics(hull, cog);
    EXPECT_NEAR(s.volume / h.volume, 1.0, 1e-9);
    EXPECT_LT((s.centre_of_buoyancy - h.centre_of_buoyancy).norm(), 1e-9 * spec.length);
    const double scale = h.stiffness.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(s.stiffness(i, j), h.stiffness(i, j), 1e-6 * scale) << i << j << " " << static_cast<int>(spec.kind);
  }
}

// The catamaran's midship section: two contours, from waterline to waterline, each demihull's
// breadth and draft.
TEST(StripHull, CatamaranSectionHasTwoDemihulls) {
  const seabem::HullSpec spec = seabem::usv_catamaran_spec(4);
  const seabem::Mesh hull = seabem::generate_hull(spec);
  const auto contours = seabem::cut_at_x(hull, 0.01);
  ASSERT_EQ(contours.size(), 2u);
  for (const auto& c : contours) {
    EXPECT_NEAR(c.front().y(), 0.0, 1e-9);
    EXPECT_NEAR(c.back().y(), 0.0, 1e-9);
    EXPECT_GT(c.front().x(), c.back().x());
    double zmin = 0;
    for (const auto& p : c) zmin = std::min(zmin, p.y());
    EXPECT_NEAR(zmin, -spec.draft, 0.02 * spec.draft);
    EXPECT_NEAR(c.front().x() - c.back().x(), spec.breadth, 0.02 * spec.breadth);
  }
}

// Zero-speed strip theory against the 3-D panel solver on the same meshes, heave and pitch, at
// omega sqrt(L / g) = 3 and 4 (measured, docs/strip.md). The expected differences are those of
// strip theory: no 3-D end effects (largest at low frequency, in pitch and in added mass) and, on the
// catamaran, the 2-D demihull interaction (a trapped wave between the hulls near omega^2 s / g ~ 1
// that 3-D flow about finite hulls does not have; at omega sqrt(L/g) = 2 the strip A33 is even
// negative, which this test leaves out). Wigley (L/B 10): A33 within 15 %, B33 6 %, B55 12 %;
// catamaran at 4: A33 6 %, B33 and B55 20 % (measured 16 % and 15 %: strip theory's 12 % and the
// lid's discretisation error at 40 segments per contour, 1 % in the sections, gone with refinement).
TEST(StripHull, ZeroSpeedStripTheoryAgainstThePanelMethod) {
  struct Case {
    seabem::HullSpec spec;
    std::vector<double> nd;
    double a33, b33, b55;
  };
  for (const Case& c :
       {Case{wigley(), {3.0, 4.0}, 0.15, 0.06, 0.12}, Case{seabem::usv_catamaran_spec(4), {4.0}, 0.06, 0.2, 0.2}}) {
    const seabem::Mesh hull = seabem::generate_hull(c.spec);
    seabem::solver::SolverSettings st;
    st.headings = {std::numbers::pi};
    st.kochin = false, st.haskind = false;
    const seabem::solver::Solver panel({seabem::solver::RigidBody{"hull", hull, {0, 0, 0}}}, st);
    for (const double nd : c.nd) {
      const double omega = nd * std::sqrt(9.81 / c.spec.length);
      const seabem::solver::FrequencyResult r = panel.solve(omega);
      ASSERT_TRUE(r.ok) << r.error;
      const seabem::strip::StripCoefficients t = seabem::strip::strip_radiation(hull, omega);
      EXPECT_NEAR(t.added_mass(2, 2) / r.added_mass(2, 2), 1.0, c.a33) << nd;
      EXPECT_NEAR(t.damping(2, 2) / r.damping(2, 2), 1.0, c.b33) << nd;
      EXPECT_NEAR(t.damping(4, 4) / r.damping(4, 4), 1.0, c.b55) << nd;
    }
  }
}

// Strip vertical loads close over the whole ship: with the mass distributed as the displacement and
// the equations of motion made of the same station sums (C55 without its rho g V z_B - m g z_G part,
// which has no vertical sectional force), the shear and the bending moment at a cut ahead of the bow
// are zero (1e-9 of the largest along the ship), and the loads at midship are not.
TEST(StripHull, VerticalLoadsCloseOverTheShip) {
  const seabem::Mesh hull = seabem::generate_hull(wigley());
  const seabem::strip::StripOptions o;
  double dx = 0;
  const std::vector<double> xs = seabem::strip::strip_stations(hull, o, &dx);
  const auto area = [&](double x) { return seabem::strip::properties(seabem::strip::section_of(hull, x)).area; };
  const auto mass = [&](double x) { return o.rho * area(x); };
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Identity(), c = Eigen::Matrix<double, 6, 6>::Zero();
  m(2, 2) = m(4, 4) = m(2, 4) = m(4, 2) = 0;
  for (const double x : xs) {
    const double mx = mass(x) * dx, b = seabem::strip::properties(seabem::strip::section_of(hull, x)).breadth;
    m(2, 2) += mx, m(2, 4) -= x * mx, m(4, 2) -= x * mx, m(4, 4) += x * x * mx;
    c(2, 2) += o.rho * o.g * b * dx, c(2, 4) -= o.rho * o.g * x * b * dx, c(4, 2) -= o.rho * o.g * x * b * dx;
    c(4, 4) += o.rho * o.g * x * x * b * dx;
  }
  for (const double omega : {1.5, 2.5}) {
    const auto r = seabem::strip::strip_response(hull, omega, std::numbers::pi, 0.0, m, c, {2, 4}, o);
    const auto loads = seabem::strip::strip_vertical_loads(hull, r, mass, {-2.5, 0.0, 2.5, 6.0}, o);
    const double scale = loads.bending.head(3).cwiseAbs().maxCoeff(), shear = loads.shear.head(3).cwiseAbs().maxCoeff();
    EXPECT_GT(std::abs(loads.bending(1)), 0.1 * scale) << omega;
    EXPECT_LT(std::abs(loads.shear(3)), 1e-9 * shear) << omega;
    EXPECT_LT(std::abs(loads.bending(3)), 1e-9 * scale * 1.0) << omega;
  }
}

}  // namespace
