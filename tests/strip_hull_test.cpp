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
      const seabem::strip::StripCoefficients t = seabem::strip::StripModel(hull).coefficients(omega);
      EXPECT_NEAR(t.added_mass(2, 2) / r.added_mass(2, 2), 1.0, c.a33) << nd;
      EXPECT_NEAR(t.damping(2, 2) / r.damping(2, 2), 1.0, c.b33) << nd;
      EXPECT_NEAR(t.damping(4, 4) / r.damping(4, 4), 1.0, c.b55) << nd;
    }
  }
}

// The strips' cut loads close over the whole ship: with the mass at the stations (rho S dx at
// (x, 0, z_g), a roll inertia) and the equations of motion made of the same station sums (the
// sections' hydrostatics in body axes and the weight's tilt, whose longitudinal part strip theory has
// not), all five load components at a cut ahead of the bow vanish (1e-9 of the largest along the
// ship) in bow-quartering seas, at zero speed and at Fn 0.08 and 0.16 (the sectional forces with the
// convected terms whose integrals are STF's coefficients), and in stern-quartering seas at Fn 0.3
// with the ship overtaking the waves (omega_e < 0); the midship loads do not vanish.
/// A catamaran with a transom stern (60 % of the demihull breadth).
seabem::HullSpec transom_catamaran() {
  seabem::HullSpec s = seabem::usv_catamaran_spec(4);
  s.transom = 0.6;
  return s;
}

void check_cut_loads_close(const seabem::HullSpec& spec) {
  const seabem::Mesh hull = seabem::generate_hull(spec);
  const seabem::strip::StripModel model(hull);
  EXPECT_EQ(model.has_transom(), spec.kind == seabem::HullKind::Catamaran && spec.transom > 0);
  const seabem::strip::StripOptions& o = model.options();
  const double dx = model.interval(), zg = -0.1, g = o.g;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  Matrix6 mass = Matrix6::Zero(), c = Matrix6::Zero();
  std::vector<Matrix6> station_mass, station_gravity;  // per station: M_s and the weight's load per unit motion
  for (std::size_t s = 0; s < model.stations().size(); ++s) {
    const double x = model.stations()[s], m = o.rho * seabem::strip::properties(model.sections()[s]).area * dx;
    const Eigen::Matrix3d own = Eigen::Vector3d(0.02, 0.01, 0.01).asDiagonal() * m;
    station_mass.push_back(seabem::solver::rigid_body_mass_matrix(m, {x, 0, zg}, own, Eigen::Vector3d::Zero()));
    Matrix6 w = Matrix6::Zero();  // F_y = -m g roll, M_x = m g z_g roll, M_z = -m g x roll
    w(1, 3) = -m * g, w(3, 3) = m * g * zg, w(5, 3) = -m * g * x;
    station_gravity.push_back(w);
    mass += station_mass.back();
    c -= w;
  }
  // The sections' hydrostatic loads per unit motion, from cut_loads of unit motions at the bow.
  const double bow = hull.vertices.col(0).maxCoeff() + 1.0;
  const auto response0 = model.forces(1.0, 0.75 * std::numbers::pi, 0.0);
  for (int j = 1; j < 6; ++j) {
    Eigen::Matrix<seabem::strip::cplx, 6, 1> unit = Eigen::Matrix<seabem::strip::cplx, 6, 1>::Zero();
    unit(j) = 1;
    c.col(j) -= model.cut_loads(response0, unit, bow, Eigen::Vector3d::Zero()).hydrostatic.real();
  }
  const std::vector<int> dofs{1, 2, 3, 4, 5};
  struct Case {
    double omega, speed, heading;
  };
  const double bow_quartering = 0.75 * std::numbers::pi, stern_quartering = 0.25 * std::numbers::pi;
  for (const auto& [omega, speed, heading] :
       {Case{1.5, 0.0, bow_quartering}, Case{2.5, 0.0, bow_quartering}, Case{2.5, 0.8, bow_quartering},
        Case{3.5, 1.6, bow_quartering}, Case{5.5, 3.0, stern_quartering}}) {
    const auto r = model.response(omega, heading, speed, mass, c, dofs);
    if (heading == stern_quartering) EXPECT_LT(r.omega_e, 0);  // the ship overtakes the waves
    const auto total = [&](double cut) {
      const Eigen::Vector3d point(cut, 0, 0);
      const auto l = model.cut_loads(r, r.rao, cut, point);
      Eigen::Matrix<seabem::strip::cplx, 6, 1> v = l.froude_krylov + l.diffraction + l.radiation + l.hydrostatic;
      for (std::size_t s = 0; s < model.stations().size(); ++s) {
        if (model.stations()[s] > cut) continue;  // the cuts below lie between stations' intervals' ends
        // the station's inertia and weight about the origin, moved to the cut's point
        Eigen::Matrix<seabem::strip::cplx, 6, 1> f =
            (r.omega_e * r.omega_e * station_mass[s] + station_gravity[s]).cast<seabem::strip::cplx>() * r.rao;
        f(4) += cut * f(2), f(5) -= cut * f(1);  // M_P = M_O - P x F, P = (cut, 0, 0)
        f(0) = 0;
        v += f;
      }
      return v;
    };
    const double x0 = model.stations().front() - 0.5 * dx;
    const auto mid = total(x0 + 15 * dx), end = total(bow);
    for (int k = 1; k < 6; ++k)
      EXPECT_LT(std::abs(end(k)), 1e-9 * mid.cwiseAbs().maxCoeff()) << omega << " " << speed << " " << k;
    EXPECT_GT(std::abs(mid(4)), 0.01 * mid.cwiseAbs().maxCoeff()) << omega;
    EXPECT_GT(std::abs(mid(1)), 0.0) << omega;
  }
}

TEST(StripHull, CutLoadsCloseOverTheShip) { check_cut_loads_close(wigley()); }

// The same with a transom stern: the transom terms in the coefficients and the stern's end forces in
// the loads.
TEST(StripHull, CutLoadsCloseOverTheShipWithATransom) { check_cut_loads_close(transom_catamaran()); }

// The convected sectional forces are linear between the stations and continuous at each: on the
// transom hull at speed the loads at cuts just aft and just forward of the last station (1e-6 of an
// interval apart) agree to 1e-5 of the largest, and beyond it they fall to zero at the bow, not to the
// transom's value.
TEST(StripHull, CutLoadsAreContinuousAtTheBowStationWithATransom) {
  const seabem::Mesh hull = seabem::generate_hull(transom_catamaran());
  const seabem::strip::StripModel model(hull);
  ASSERT_TRUE(model.has_transom());
  const auto r = model.forces(2.5, 0.75 * std::numbers::pi, 1.6);
  Eigen::Matrix<seabem::strip::cplx, 6, 1> unit = Eigen::Matrix<seabem::strip::cplx, 6, 1>::Zero();
  unit(2) = 1, unit(4) = 0.1;  // heave and pitch
  const double last = model.stations().back(), eps = 1e-6 * model.interval();
  const auto at = [&](double cut) {
    const auto l = model.cut_loads(r, unit, cut, Eigen::Vector3d(cut, 0, 0));
    return Eigen::Matrix<seabem::strip::cplx, 6, 1>(l.radiation + l.diffraction);
  };
  const auto aft = at(last - eps), fore = at(last + eps);
  EXPECT_LT((aft - fore).cwiseAbs().maxCoeff(), 1e-5 * aft.cwiseAbs().maxCoeff());
}

// The transom terms are Salvesen, Tuck and Faltinsen's (1970, Table 1; exp(-i omega t) form, the
// transom section's a_A, b_A at x_A): A33 -= U/we^2 b_A, B33 += U a_A,
// A35 += U/we^2 x_A b_A - U^2/we^2 a_A, B35 += -U x_A a_A - U^2/we^2 b_A,
// A53 += U/we^2 x_A b_A, B53 += -U x_A a_A,
// A55 += -U/we^2 x_A^2 b_A + U^2/we^2 x_A a_A, B55 += U x_A^2 a_A + U^2/we^2 x_A b_A:
// the coefficients with the terms minus those without, to 1e-9.
TEST(StripHull, TransomTermsAreSalvesenTuckFaltinsens) {
  const seabem::Mesh hull = seabem::generate_hull(transom_catamaran());
  seabem::strip::StripOptions off;
  off.transom_terms = false;
  const seabem::strip::StripModel with(hull), without(hull, off);
  ASSERT_TRUE(with.has_transom());
  const double omega = 2.5, U = 3.0, beta = std::numbers::pi;
  const auto a = with.forces(omega, beta, U), b = without.forces(omega, beta, U);
  const double we = a.omega_e, xa = with.x_transom();
  const auto& stern = with.radiation(we).back();
  const double aa = stern.added_mass(1, 1), ba = stern.damping(1, 1), s = U / (we * we), s2 = U * U / (we * we);
  const Eigen::Matrix<double, 6, 6> dA = a.coefficients.added_mass - b.coefficients.added_mass;
  const Eigen::Matrix<double, 6, 6> dB = a.coefficients.damping - b.coefficients.damping;
  const double scale = std::abs(a.coefficients.added_mass(2, 2)) * (1 + xa * xa);
  EXPECT_NEAR(dA(2, 2), -s * ba, 1e-9 * scale);
  EXPECT_NEAR(dB(2, 2) / we, U * aa / we, 1e-9 * scale);
  EXPECT_NEAR(dA(2, 4), s * xa * ba - s2 * aa, 1e-9 * scale);
  EXPECT_NEAR(dB(2, 4) / we, (-U * xa * aa - s2 * ba) / we, 1e-9 * scale);
  EXPECT_NEAR(dA(4, 2), s * xa * ba, 1e-9 * scale);
  EXPECT_NEAR(dB(4, 2) / we, -U * xa * aa / we, 1e-9 * scale);
  EXPECT_NEAR(dA(4, 4), -s * xa * xa * ba + s2 * xa * aa, 1e-9 * scale);
  EXPECT_NEAR(dB(4, 4) / we, (U * xa * xa * aa + s2 * xa * ba) / we, 1e-9 * scale);
  EXPECT_GT(std::abs(dA(2, 2)), 1e-3 * std::abs(a.coefficients.added_mass(2, 2)));  // the terms matter
}

}  // namespace

namespace {

// Lewis-form sections (StripOptions::lewis: each contour's breadth, draft and area) against the
// close-fit sections of the same hull, zero speed, omega sqrt(L/g) = 2-4. The Wigley hull's sections
// are close to Lewis forms (area coefficient 0.67): A33, B33, A55, B55 and A22 within 8 % (measured
// 0.7-6.6 %; every section, the pointed ends' too, has its Lewis form). The catamaran's demihull sections are not
// (flat-bottomed, U-shaped): printed only, for docs/strip.md (A33 off by 10-50 % near the gap's
// trapped wave).
TEST(StripHull, LewisSectionsAgainstCloseFit) {
  for (const seabem::HullSpec& spec : {wigley(), seabem::usv_catamaran_spec(4)}) {
    const bool is_wigley = spec.kind == seabem::HullKind::Wigley;
    const seabem::Mesh hull = seabem::generate_hull(spec);
    seabem::strip::StripOptions lewis;
    lewis.lewis = true;
    const seabem::strip::StripModel exact(hull), cheap(hull, lewis);
    for (const double nd : {2.0, 3.0, 4.0}) {
      const double omega = nd * std::sqrt(9.81 / spec.length);
      const auto a = exact.coefficients(omega), b = cheap.coefficients(omega);
      const double ratios[] = {b.added_mass(2, 2) / a.added_mass(2, 2), b.damping(2, 2) / a.damping(2, 2),
                               b.added_mass(4, 4) / a.added_mass(4, 4), b.damping(4, 4) / a.damping(4, 4),
                               b.added_mass(1, 1) / a.added_mass(1, 1)};
      std::printf("%s nd %.1f  Lewis / close-fit: A33 %.4f B33 %.4f A55 %.4f B55 %.4f A22 %.4f\n",
                  is_wigley ? "wigley" : "catamaran", nd, ratios[0], ratios[1], ratios[2], ratios[3], ratios[4]);
      if (is_wigley)
        for (const double r : ratios) EXPECT_NEAR(r, 1.0, 0.08) << nd;
    }
    // None adjusted: before cut_at_x dropped spikes, the degenerate keel fin at the bow (a zero-width
    // contour) was the one kept as cut.
    if (is_wigley) {
      EXPECT_EQ(cheap.lewis_adjusted(), 0);
    }
  }
}

}  // namespace
