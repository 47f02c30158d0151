// SPDX-License-Identifier: GPL-3.0-or-later
// seabem::loads on real BEM results (solver with the wave Green function): the equation-of-motion
// residual over the whole body, the long-wave limit of the vertical bending moment, convergence of
// the midship VBM with panel refinement, and a catamaran's centreplane cut. Small meshes (seconds).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "loads_test_support.hpp"
#include "seabem/loads/loads.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/solver/solver.hpp"

namespace {

using namespace seabem;
using namespace seabem::loads;
constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0, g = 9.81;

double max_abs(const Eigen::MatrixXcd& a) { return a.cwiseAbs().maxCoeff(); }

struct Case {
  Mesh mesh;
  MassProperties body;
  double length = 0, volume = 0;
};

/// A free-floating hull in equilibrium (m = rho V, CoG above the centre of buoyancy at z_G).
Case make_case(const HullSpec& spec, double z_g, const Eigen::Vector3d& radii_of_gyration) {
  Case c;
  c.mesh = generate_hull(spec);
  const Hydrostatics h = compute_hydrostatics(c.mesh);
  c.volume = h.volume;
  c.length = h.waterline_length;
  c.body.mass = rho * h.volume;
  c.body.cog = Vec3(h.centre_of_buoyancy.x(), 0, z_g);
  c.body.inertia = (c.body.mass * radii_of_gyration.cwiseProduct(radii_of_gyration)).asDiagonal();
  return c;
}

solver::SolverSettings settings(std::vector<double> headings) {
  solver::SolverSettings s;
  s.rho = rho;
  s.g = g;
  s.headings = std::move(headings);
  s.kochin = false;
  s.haskind = false;
  s.use_symmetry = false;  // the symmetric solve is being finished elsewhere; full meshes are small here
  return s;
}

HullSpec wigley(int resolution) {
  HullSpec s;
  s.kind = HullKind::Wigley;
  s.length = 20;
  s.breadth = 2;
  s.draft = 1.25;
  s.resolution = resolution;
  return s;
}

/// Midship VBM (aft part, about (0, 0, z_G)) per metre of wave amplitude for head waves.
struct Vbm {
  cplx vbm;
  cplx heave, pitch;
  double residual;  // |whole-body load| / |midship load|
};

Vbm midship_vbm(const Case& c, const solver::Solver& s, double omega) {
  Cut mid, outside;
  mid.position = 0;
  mid.moment_point = Vec3(0, 0, c.body.cog.z());
  outside.position = 1e3;  // everything on the negative side: the whole body
  const MassDistribution d = mass_from_sectional_area(s.hull_mesh(), c.body, 40);
  const LoadModel model(s, 0, c.body.cog, d, {mid, outside});
  const solver::FrequencyResult r = s.solve(omega);
  EXPECT_TRUE(r.ok) << r.error;
  const Eigen::MatrixXcd rao = solver::motion_rao(r, model.mass_matrix(), model.restoring_matrix());
  const FrequencyLoads fl = model.evaluate(r, rao);
  const double peak = max_abs(fl.cuts[0].load);
  return {fl.cuts[0].load(0, 4), rao(0, 2), rao(0, 4), max_abs(fl.cuts[1].load) / peak};
}

// Whole body with real BEM results: the pressure, weight and inertia loads over the whole hull
// sum to the equation-of-motion residual, which vanishes when the RAOs are solved with the load
// model's M and C (1e-6 of the midship load required). The load model integrates the hydrostatic
// pressure exactly, so its restoring matrix is compute_hydrostatics' C (1e-12 of the largest entry)
// and the RAOs solved with that C leave no whole-body load either (1e-9; measured ~1e-14; it was
// 0.6 % when the hydrostatic term used the centroid rule).
TEST(LoadsSolver, WholeBodyLoadVanishesWithTheRaos) {
  const Case c = make_case(wigley(4), 0.1, Eigen::Vector3d(0.7, 5.0, 5.0));
  const solver::Solver s({solver::RigidBody{"wigley", c.mesh, c.body.cog}}, settings({pi, 0.75 * pi, 0.5 * pi}));
  const MassDistribution d = mass_from_sectional_area(s.hull_mesh(), c.body, 30);
  std::vector<Cut> cuts(3);
  cuts[0].position = 0;
  cuts[1].position = 20;  // ahead of the bow: the aft side is the whole body
  cuts[1].moment_point = c.body.cog;
  cuts[2].kind = Cut::Kind::Longitudinal;
  const LoadModel model(s, 0, c.body.cog, d, cuts);
  const solver::FrequencyResult r = s.solve(1.8);
  ASSERT_TRUE(r.ok) << r.error;
  const Eigen::MatrixXcd rao = solver::motion_rao(r, model.mass_matrix(), model.restoring_matrix());
  const FrequencyLoads fl = model.evaluate(r, rao);
  const double peak = max_abs(fl.cuts[0].load);
  const double res = max_abs(fl.cuts[1].load) / peak;
  std::printf("[ measured ] Wigley whole-body residual / midship load = %.3g\n", res);
  EXPECT_LT(res, 1e-6);

  HydroInput in;
  in.mass = c.body.mass;
  in.cog = c.body.cog;
  in.reference_point = c.body.cog;
  const Matrix6 C_hyd = compute_hydrostatics(c.mesh, in).stiffness;
  EXPECT_LT((C_hyd - model.restoring_matrix()).cwiseAbs().maxCoeff(), 1e-12 * C_hyd.cwiseAbs().maxCoeff());
  const Eigen::MatrixXcd rao2 = solver::motion_rao(r, model.mass_matrix(), C_hyd);
  const Eigen::MatrixXcd whole2 = model.evaluate(r, rao2).cuts[1].load;
  std::printf("[ measured ] with compute_hydrostatics' C: whole-body load / midship load = %.3g\n",
              max_abs(whole2) / peak);
  EXPECT_LT(max_abs(whole2), 1e-9 * peak);
}

// Long-wave limit (a ship follows a long wave; the midship VBM vanishes as (kL)^2: the quasi-static
// estimate of loads_unit_test is rho g A B k^2 L^4 / 384). Box barge 20 x 2 x 1.25 m (flat panels:
// the centroid rule of the wave pressures and the exact integral of the hydrostatic pressure agree
// for a pressure constant on a panel, so the two cancel when the body follows the wave) in head
// waves at lambda / L = 10, 20, 40, 80: the heave RAO tends to 1, the VBM falls by about 4 per
// halving of k (measured 3.89, 4.02, 4.16; required between 3.5 and 5 for each halving), and the
// nondimensional VBM M = BM / (rho g V A) at lambda = 80 L is below 1e-3 (measured 2.4e-4). The mass
// sits at the height of the centre of buoyancy: otherwise the surge force (Froude-Krylov, at z_B)
// and the surge inertia (at z_G) form a couple ~ k (z_G - z_B) rho g V A, a physical O(kL) term of
// the VBM (docs/loads.md).
TEST(LoadsSolver, LongWaveVbmVanishesLikeKSquared) {
  HullSpec spec = wigley(4);
  spec.kind = HullKind::Box;
  const double z_b = compute_hydrostatics(generate_hull(spec)).centre_of_buoyancy.z();
  const Case c = make_case(spec, z_b, Eigen::Vector3d(0.7, 5.0, 5.0));
  const solver::Solver s({solver::RigidBody{"box", c.mesh, c.body.cog}}, settings({pi}));
  std::vector<double> m;
  for (double ratio : {10.0, 20.0, 40.0, 80.0}) {
    const double omega = seabem::omega_from_wavelength(ratio * c.length, g, s.settings().depth);
    const Vbm v = midship_vbm(c, s, omega);
    m.push_back(std::abs(v.vbm) / (rho * g * c.volume));
    std::printf("[ measured ] lambda/L = %g: |heave| = %.4f m/m, VBM/(rho g V A) = %.4g, residual %.2g\n", ratio,
                std::abs(v.heave), m.back(), v.residual);
    EXPECT_NEAR(std::abs(v.heave), 1.0, 0.1);
  }
  for (int i = 0; i + 1 < 4; ++i) {
    std::printf("[ measured ] VBM ratio for k -> k/2: %.3f\n", m[i] / m[i + 1]);
    EXPECT_GT(m[i] / m[i + 1], 3.5);
    EXPECT_LT(m[i] / m[i + 1], 5.0);
  }
  EXPECT_LT(m[3], 1e-3);
}

// Long-wave limit on warped panels (Wigley hull, z_G = z_B, head waves at lambda / L = 320, where
// the (kL)^2 part is negligible): the wave pressures are integrated with the solver's centroid rule
// (the flat panel through the centroid), the hydrostatic pressure exactly over the panel's two
// triangles; on a warped quad the moments of a constant pressure differ by
// a1 a2 / (a1 + a2) (g1 - g2) x (n1 - n2) (triangle areas, centroids, normals), O(h^2) per unit
// area, so a body following the wave keeps a VBM of that order instead of zero. It is a
// discretisation error: measured M = 6.8e-3, 1.6e-3, 3.8e-4 with 64, 256, 1024 panels (0.3 % of the
// VBM at lambda = L with 256 panels); required: falling by more than 3.5 per halving of the panel
// size and below 1e-3 with 1024 panels.
TEST(LoadsSolver, LongWaveVbmOnWarpedPanelsFallsAsPanelSizeSquared) {
  std::vector<double> m;
  for (int res : {2, 4, 8}) {
    const HullSpec spec = wigley(res);
    const double z_b = compute_hydrostatics(generate_hull(spec)).centre_of_buoyancy.z();
    const Case c = make_case(spec, z_b, Eigen::Vector3d(0.7, 5.0, 5.0));
    const solver::Solver s({solver::RigidBody{"wigley", c.mesh, c.body.cog}}, settings({pi}));
    const Vbm v = midship_vbm(c, s, seabem::omega_from_wavelength(320 * c.length, g, s.settings().depth));
    m.push_back(std::abs(v.vbm) / (rho * g * c.volume));
    std::printf("[ measured ] Wigley %d panels, lambda/L = 320: |heave| = %.4f m/m, VBM/(rho g V A) = %.3g\n",
                c.mesh.panel_count(), std::abs(v.heave), m.back());
    EXPECT_NEAR(std::abs(v.heave), 1.0, 0.01);
  }
  for (int i = 0; i + 1 < 3; ++i) {
    std::printf("[ measured ] long-wave VBM ratio for h -> h/2: %.3f\n", m[i] / m[i + 1]);
    EXPECT_GT(m[i] / m[i + 1], 3.5);
  }
  EXPECT_LT(m[2], 1e-3);
}

// Convergence of the midship VBM with panel refinement (Wigley, lambda = L head waves, resolution
// 2, 4, 8 panels over the draft): the change halves at least with each refinement (required:
// |V8 - V4| < 0.5 |V4 - V2|) and the finest change is below 3 % of the value.
TEST(LoadsSolver, MidshipVbmConvergesWithPanelRefinement) {
  std::vector<cplx> v;
  for (int res : {2, 4, 8}) {
    const Case c = make_case(wigley(res), 0.1, Eigen::Vector3d(0.7, 5.0, 5.0));
    const solver::Solver s({solver::RigidBody{"wigley", c.mesh, c.body.cog}}, settings({pi}));
    const double omega = seabem::omega_from_wavelength(c.length, g, s.settings().depth);
    v.push_back(midship_vbm(c, s, omega).vbm);
    std::printf("[ measured ] resolution %d (%d panels): midship VBM %.6g N m/m\n", res, c.mesh.panel_count(),
                std::abs(v.back()));
  }
  const double d1 = std::abs(v[1] - v[0]), d2 = std::abs(v[2] - v[1]);
  std::printf("[ measured ] changes %.4g, %.4g (ratio %.3g)\n", d1, d2, d2 / d1);
  EXPECT_LT(d2, 0.5 * d1);
  EXPECT_LT(d2, 0.03 * std::abs(v[2]));
}

// Catamaran (usvcat form) in beam and oblique waves: the centreplane cut of the cross-deck carries
// a transverse split force and a roll-type bending moment; its two sides are equal and opposite
// (1e-9 relative), and the whole body balances (1e-6).
TEST(LoadsSolver, CatamaranCentreplaneCut) {
  const HullSpec spec = usv_catamaran_spec(3);
  const Case c = make_case(spec, 0.5, Eigen::Vector3d(2.3, 3.0, 3.5));
  const solver::Solver s({solver::RigidBody{"cat", c.mesh, c.body.cog}}, settings({0.5 * pi, 0.75 * pi}));
  const MassDistribution d = mass_from_sectional_area(s.hull_mesh(), c.body, 24);
  Cut centre, outside;
  centre.kind = Cut::Kind::Longitudinal;
  centre.name = "cross-deck";
  outside.kind = Cut::Kind::Longitudinal;
  outside.position = 10;
  LoadSettings sn, sp;
  sp.side = Side::Positive;
  const LoadModel a(s, 0, c.body.cog, d, {centre, outside}, sn), b(s, 0, c.body.cog, d, {centre, outside}, sp);
  const solver::FrequencyResult r = s.solve(2.5);
  ASSERT_TRUE(r.ok) << r.error;
  const Eigen::MatrixXcd rao = solver::motion_rao(r, a.mass_matrix(), a.restoring_matrix());
  const FrequencyLoads la = a.evaluate(r, rao), lb = b.evaluate(r, rao);
  const double peak = max_abs(la.cuts[0].load);
  EXPECT_LT(max_abs(la.cuts[0].load + lb.cuts[0].load), 1e-9 * peak);
  EXPECT_LT(max_abs(la.cuts[1].load), 1e-6 * peak);
  const cplx split = la.cuts[0].load(0, 1), roll = la.cuts[0].load(0, 3);
  std::printf(
      "[ measured ] catamaran beam seas: split force %.4g N/m, transverse bending %.4g N m/m; "
      "nondimensional (L/(rho g V), 1/(rho g V)): %.4g, %.4g\n",
      std::abs(split), std::abs(roll), std::abs(split) * c.length / (rho * g * c.volume),
      std::abs(roll) / (rho * g * c.volume));
  EXPECT_GT(std::abs(split), 1e-3 * rho * g * c.volume / c.length);
  EXPECT_GT(std::abs(roll), 1e-3 * rho * g * c.volume);
}

}  // namespace

namespace seabem::loads {
namespace {

// Loads at forward speed: box barge at 4 m/s in bow seas (omega_e > omega) and at 9 m/s in following
// seas overtaking the waves (omega_e < 0), for both forms of the speed terms (SpeedPressure): with the
// RAOs solved from the same A, B, F and the load model's M and C at the signed omega_e, the whole-body
// load vanishes (1e-9 of the midship load), also with compute_hydrostatics' C in the motion solve
// (as seabem run does; 1e-9, measured ~1e-14), the two sides of each cut are equal and opposite
// (1e-9), and the loads differ from the zero-speed ones at the same wave (by more than 5 %).
TEST(LoadsSolver, LoadsAtSpeedBalanceAndChangeWithSpeed) {
  HullSpec spec;
  spec.kind = HullKind::Box;
  spec.length = 16;
  spec.breadth = 4;
  spec.draft = 1.5;
  spec.resolution = 3;
  const Case c = make_case(spec, 0.2, Eigen::Vector3d(1.4, 4.0, 4.0));
  for (solver::SpeedPressure form : {solver::SpeedPressure::Direct, solver::SpeedPressure::Tuck}) {
    solver::SolverSettings st = settings({});
    st.speed_pressure = form;
    const solver::Solver s({solver::RigidBody{"barge", c.mesh, c.body.cog}}, st);
    const MassDistribution d = mass_from_sectional_area(s.hull_mesh(), c.body, 30);
    std::vector<Cut> cuts(3);
    cuts[0].position = 0;
    cuts[1].position = 20;  // ahead of the bow: the whole body
    cuts[1].moment_point = c.body.cog;
    cuts[2].kind = Cut::Kind::Longitudinal;
    LoadSettings pos;
    pos.side = Side::Positive;
    const LoadModel model(s, 0, c.body.cog, d, cuts), other(s, 0, c.body.cog, d, cuts, pos);
    const Eigen::MatrixXd M = model.mass_matrix(), C = model.restoring_matrix();
    HydroInput in;
    in.mass = c.body.mass;
    in.cog = c.body.cog;
    in.reference_point = c.body.cog;
    const Eigen::MatrixXd C_hyd = compute_hydrostatics(c.mesh, in).stiffness;
    for (const auto& [U, beta] : {std::pair{4.0, 0.75 * pi}, std::pair{9.0, 0.1}, std::pair{0.0, 0.75 * pi}}) {
      const double w = 1.4, k = w * w / g, we = encounter_frequency(w, k, U, beta);
      const solver::FrequencyResult r = s.solve(solver::EncounterProblem{std::abs(we), U, {{w, beta}}});
      ASSERT_TRUE(r.ok) << r.error;
      const solver::WavePressures p = solver::wave_pressures(r, 0);
      const Eigen::RowVectorXcd x =
          solver::motion_response(p.omega_e, r.added_mass, r.damping, r.excitation.row(0), M, C);
      const FrequencyLoads a = model.evaluate(p, x), b = other.evaluate(p, x);
      const double peak = max_abs(a.cuts[0].load);
      std::printf("[ measured ] %s U %.1f beta %.2f (omega_e %+.3f): whole-body / midship %.3g, sides %.3g\n",
                  form == solver::SpeedPressure::Tuck ? "Tuck" : "direct", U, beta, we, max_abs(a.cuts[1].load) / peak,
                  std::max(max_abs(a.cuts[0].load + b.cuts[0].load), max_abs(a.cuts[2].load + b.cuts[2].load)) / peak);
      EXPECT_LT(max_abs(a.cuts[1].load), 1e-9 * peak);
      const Eigen::RowVectorXcd x_hyd =
          solver::motion_response(p.omega_e, r.added_mass, r.damping, r.excitation.row(0), M, C_hyd);
      const double whole_hyd = max_abs(model.evaluate(p, x_hyd).cuts[1].load);
      std::printf("[ measured ] with compute_hydrostatics' C: whole-body / midship %.3g\n", whole_hyd / peak);
      EXPECT_LT(whole_hyd, 1e-9 * peak);
      EXPECT_LT(max_abs(a.cuts[0].load + b.cuts[0].load), 1e-9 * peak);
      EXPECT_LT(max_abs(a.cuts[2].load + b.cuts[2].load), 1e-9 * peak);
      if (U == 0) continue;
      const solver::FrequencyResult r0 = s.solve(solver::EncounterProblem{w, 0.0, {{w, beta}}});
      const solver::WavePressures p0 = solver::wave_pressures(r0, 0);
      const Eigen::RowVectorXcd x0 = solver::motion_response(w, r0.added_mass, r0.damping, r0.excitation.row(0), M, C);
      EXPECT_GT(max_abs(a.cuts[0].load - model.evaluate(p0, x0).cuts[0].load), 0.05 * peak);
    }
  }
}

}  // namespace
}  // namespace seabem::loads
