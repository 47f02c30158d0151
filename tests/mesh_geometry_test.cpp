// SPDX-License-Identifier: GPL-3.0-or-later
// Verification of hydrostatics and the waterline split against closed-form values:
// shared/reference/analytic/hydrostatics_analytic.csv (Newman 1977 sec. 6.16) and the integrals
// named in each test.
#include <array>
#include <cstdlib>
#include <set>

#include "mesh_geometry_support.hpp"

namespace seabem {
namespace {

using namespace geometry_test;
using std::numbers::pi;

// Box: the panelled surface is the exact geometry, so every quantity is exact to rounding (1e-12).
TEST(HydrostaticsVerification, BoxesExactTo1e12) {
  SEABEM_REQUIRE_SHARED_FILE(kAnalytic);
  struct Case {
    double l, b, t;
    const char* params;
  };
  for (const Case c : {Case{10, 10, 5, "L=10.0,B=10.0,T=5.0"}, Case{100, 20, 5, "L=100.0,B=20.0,T=5.0"}}) {
    const AnalyticRow a = analytic_row("box", c.params);
    const Mesh m = generate_hull(box_spec(c.l, c.b, c.t, 2));
    const Hydrostatics h = compute_hydrostatics(m, floating(m, a.z_g));
    const double rg = rho * grav;
    EXPECT_NEAR(h.volume, a.v, 1e-12 * a.v);
    EXPECT_NEAR(h.volumes.minCoeff(), a.v, 1e-12 * a.v);
    EXPECT_NEAR(h.volumes.maxCoeff(), a.v, 1e-12 * a.v);
    EXPECT_NEAR(h.waterplane_area, a.aw, 1e-12 * a.aw);
    EXPECT_NEAR(h.centre_of_buoyancy.z(), a.z_b, 1e-12 * std::abs(a.z_b));
    EXPECT_NEAR(h.i_transverse, c.l * c.b * c.b * c.b / 12, 1e-12 * h.i_transverse);
    EXPECT_NEAR(h.stiffness(2, 2) / rg, a.k33, 1e-7 * a.k33);  // CSV has 8 digits
    EXPECT_NEAR(h.stiffness(3, 3) / rg, a.k44, 1e-7 * std::abs(a.k44));
    EXPECT_NEAR(h.stiffness(4, 4) / rg, a.k55, 1e-7 * std::abs(a.k55));
    EXPECT_NEAR(h.wetted_area, c.l * c.b + 2 * (c.l + c.b) * c.t, 1e-12 * h.wetted_area);
    EXPECT_NEAR(h.gm_transverse, a.k44 / a.v, 1e-7 * std::abs(a.k44 / a.v) + 1e-12);
    EXPECT_LT(h.volume_spread, 1e-13);
    EXPECT_TRUE(h.warnings.empty()) << h.warnings[0];
  }
}

// Hemisphere R = 1 and cylinders R = 1, T = 1 and T = 0.5: V, Aw, z_B, C33, C44, C55 within the
// faceting error of the resolution used (0.5 % at these resolutions; checked for rate below).
TEST(HydrostaticsVerification, HemisphereAndCylindersWithinHalfPercent) {
  SEABEM_REQUIRE_SHARED_FILE(kAnalytic);
  struct Case {
    HullSpec s;
    const char* body;
    const char* params;
  };
  for (const Case& c : {Case{spec(HullKind::Hemisphere, 16), "hemisphere", "R=1"},
                        Case{cylinder_spec(1, 1, 16), "vertical_cylinder", "R=1.0,T=1.0"},
                        Case{cylinder_spec(1, 0.5, 16), "vertical_cylinder", "R=1.0,T=0.5"}}) {
    const AnalyticRow a = analytic_row(c.body, c.params);
    const Mesh m = generate_hull(c.s);
    HydroInput in = floating(m, a.z_g);
    const Hydrostatics h = compute_hydrostatics(m, in);
    const double rg = rho * grav;
    EXPECT_NEAR(h.volume, a.v, 5e-3 * a.v) << c.params;
    EXPECT_NEAR(h.waterplane_area, a.aw, 5e-3 * a.aw) << c.params;
    EXPECT_NEAR(h.centre_of_buoyancy.z(), a.z_b, 5e-3 * std::abs(a.z_b)) << c.params;
    EXPECT_NEAR(h.i_transverse, a.i_t, 1e-2 * a.i_t) << c.params;
    EXPECT_NEAR(h.stiffness(2, 2) / rg, a.k33, 5e-3 * a.k33) << c.params;
    // K44 is a difference of similar terms (0 for the hemisphere): tolerance relative to I_T.
    EXPECT_NEAR(h.stiffness(3, 3) / rg, a.k44, 1e-2 * a.i_t) << c.params;
    EXPECT_NEAR(h.stiffness(4, 4) / rg, a.k55, 1e-2 * a.i_l) << c.params;
    EXPECT_NEAR(h.stiffness(2, 3), 0.0, 1e-9 * h.stiffness(2, 2)) << "symmetric body";
    EXPECT_NEAR(h.stiffness(3, 4), 0.0, 1e-9 * h.stiffness(2, 2)) << "symmetric body";
    EXPECT_LT(h.volume_spread, 1e-12) << "the panelled surface is closed by the waterplane";
  }
}

// Moments about a reference point r = CoG: C44 changes by -rho g V z_r + m g z_r = 0 for m = rho V;
// with m != rho V it warns and C44 gets g z_r (m - rho V). C35 = -rho g int (x - x_r) dA = rho g Aw x_r.
TEST(HydrostaticsVerification, ReferencePointShiftAndWarnings) {
  const Mesh m = generate_hull(box_spec(10, 4, 2, 2));
  HydroInput in;
  in.rho = rho, in.g = grav;
  in.cog = Vec3(0, 0, -0.5);
  const Hydrostatics h0 = compute_hydrostatics(m, in);
  in.reference_point = Vec3(1.0, 0.5, -0.5);
  const Hydrostatics h1 = compute_hydrostatics(m, in);
  const double rg = rho * grav, aw = 40.0, v = 80.0;
  EXPECT_NEAR(h1.stiffness(3, 3), h0.stiffness(3, 3) + rg * aw * 0.25, 1e-9 * h0.stiffness(3, 3));  // + Aw y_r^2
  EXPECT_NEAR(h1.stiffness(2, 4), rg * aw * 1.0, 1e-9 * rg * aw);
  EXPECT_NEAR(h1.stiffness(2, 3), -rg * aw * 0.5, 1e-9 * rg * aw);
  EXPECT_NEAR(h1.stiffness(3, 4), -rg * aw * 0.5, 1e-9 * rg * aw);  // -rho g int x'y' dA = -rho g Aw x_r y_r
  EXPECT_NEAR(h1.stiffness(3, 5), 0.0, 1e-9 * rg * v);              // x_B = x_G
  EXPECT_TRUE(h1.warnings.empty());
  in.mass = 1.05 * rho * v;
  in.cog = Vec3(0.2, 0, -0.5);  // 2 % of L off the LCB
  const Hydrostatics h2 = compute_hydrostatics(m, in);
  EXPECT_EQ(h2.warnings.size(), 2u);
  EXPECT_NEAR(h2.stiffness(3, 5), -rg * v * (0 - 1.0) + in.mass * grav * (0.2 - 1.0), 1e-9 * rg * v);
}

TEST(HydrostaticsVerification, HalfMeshIsExpanded) {
  const Mesh full = generate_hull(box_spec(10, 4, 2, 2));
  std::vector<int> port;
  for (int i = 0; i < full.panel_count(); ++i)
    if (full.centroids(i, 1) > 0) port.push_back(i);
  Mesh half = subset(full, port);
  half.symmetry.xz = true;
  const Hydrostatics h = compute_hydrostatics(half, {});
  EXPECT_NEAR(h.volume, 80.0, 1e-12 * 80);
  QualityReport q = check_quality(half, {});
  EXPECT_EQ(q.boundary_edges_off_waterline, 0) << "edges on y = 0 are allowed for a half mesh";
}

// A closed box split at z = 0: wetted area L B + 2 (L + B) T and volume L B T exactly (1e-12), and the
// panels wholly below z = 0 are the closed hull's panels, untouched.
TEST(WaterlineSplit, ClosedBoxGivesExactWettedSurface) {
  const double l = 10, b = 4, t = 2;
  HullSpec s = box_spec(l, b, t, 3, true);
  s.freeboard = 0.9;  // spacing 2/3 from z = -2: nodes at -0.0667 and 0.6, so the side rows straddle z = 0
  const Mesh closed = generate_hull(s);
  const SplitResult r = split_at_waterline(closed);
  EXPECT_GT(r.panels_split, 0);
  EXPECT_EQ(r.slivers_dropped, 0);
  const Mesh wet = wetted_part(r.mesh);
  const Hydrostatics h = compute_hydrostatics(wet, {});
  EXPECT_NEAR(h.volume, l * b * t, 1e-12 * l * b * t);
  EXPECT_NEAR(h.wetted_area, l * b + 2 * (l + b) * t, 1e-12 * h.wetted_area);
  EXPECT_NEAR(h.waterplane_area, l * b, 1e-12 * l * b);
  EXPECT_LT(h.volume_spread, 1e-13);
  // Untouched panels: every closed-hull panel with all vertices below 0 is in the result as a
  // Diffracting panel with the same vertex indices (the original vertices are kept in front).
  std::set<std::array<int, 4>> wet_faces;
  for (int j : r.mesh.panels_in(Zone::Diffracting))
    wet_faces.insert({r.mesh.faces(j, 0), r.mesh.faces(j, 1), r.mesh.faces(j, 2), r.mesh.faces(j, 3)});
  int below = 0, kept = 0;
  for (int i = 0; i < closed.panel_count(); ++i) {
    bool all_below = true;
    for (int k = 0; k < closed.vertex_count(i); ++k) all_below &= closed.vertex(i, k).z() < 0;
    if (!all_below) continue;
    ++below;
    kept += wet_faces.count({closed.faces(i, 0), closed.faces(i, 1), closed.faces(i, 2), closed.faces(i, 3)}) > 0;
  }
  EXPECT_EQ((r.mesh.vertices.topRows(closed.vertex_count()) - closed.vertices).norm(), 0.0);
  EXPECT_GT(below, 0);
  EXPECT_EQ(kept, below);
  QualityOptions o;
  o.closed = true;
  EXPECT_TRUE(check_quality(r.mesh, o).ok()) << "the split closed hull stays watertight";
  const QualityReport qw = check_quality(wet, {});
  EXPECT_TRUE(qw.ok());
  EXPECT_EQ(qw.boundary_edges_off_waterline, 0);
  EXPECT_EQ(qw.diffracting_above_waterline, 0);
  EXPECT_EQ(qw.diffracting, wet.panel_count());
}

// A closed box heeled by phi about the x axis through the waterplane centre (wall-sided, no deck
// immersion): submerged volume L B T, centre of buoyancy at body-frame y' = -B^2 tan(phi) / (12 T),
// z' = -T/2 + B^2 tan^2(phi) / (24 T) (integrals over the trapezoidal section), exact to 1e-12.
// Lowered by d: V = L B (T + d).
TEST(WaterlineSplit, HeeledAndShiftedBoxHaveExactSubmergedVolume) {
  const double l = 8, b = 4, t = 2, phi_deg = 5;
  HullSpec s = box_spec(l, b, t, 4, true);
  s.freeboard = 1.0;
  const Mesh closed = generate_hull(s);
  const Eigen::Matrix3d rot = heel_trim_rotation(phi_deg, 0.0);
  const Mesh heeled = transformed(closed, rot, Vec3::Zero());
  const SplitResult r = split_at_waterline(heeled);
  const Hydrostatics h = compute_hydrostatics(r.mesh, {});
  const double tn = std::tan(phi_deg * pi / 180);
  EXPECT_NEAR(h.volume, l * b * t, 1e-12 * l * b * t);
  const Vec3 body_b(0.0, -b * b * tn / (12 * t), -t / 2 + b * b * tn * tn / (24 * t));
  const Vec3 earth_b = rot * body_b;
  EXPECT_NEAR(h.centre_of_buoyancy.x(), earth_b.x(), 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy.y(), earth_b.y(), 1e-12);
  EXPECT_NEAR(h.centre_of_buoyancy.z(), earth_b.z(), 1e-12);
  EXPECT_NEAR(h.waterplane_area, l * b / std::cos(phi_deg * pi / 180), 1e-12 * l * b);
  const double d = 0.37;
  const Mesh lowered = transformed(closed, Eigen::Matrix3d::Identity(), Vec3(0, 0, -d));
  const Hydrostatics hl = compute_hydrostatics(split_at_waterline(lowered).mesh, {});
  EXPECT_NEAR(hl.volume, l * b * (t + d), 1e-12 * l * b * t);
  EXPECT_NEAR(hl.centre_of_buoyancy.z(), -(t + d) / 2, 1e-12);
  // Heel and trim together: a vertical prism cut by a plane through the centroid of its section keeps
  // the volume base area x height there, L B T (no deck or bottom crossing at 5 deg heel, 2 deg trim).
  const Mesh both = transformed(closed, heel_trim_rotation(phi_deg, 2.0), Vec3::Zero());
  EXPECT_NEAR(compute_hydrostatics(split_at_waterline(both).mesh, {}).volume, l * b * t, 1e-12 * l * b * t);
}

// Closed catamaran -> split -> two hulls; its wetted volume agrees with the open generator's at the
// same resolution to the O(h^2) discretisation difference (both within 1 % of the analytic
// 2 b (4L/5)(T 5.5/6.5), from int (1 - xi^4) dxi and int (1 - zeta^5.5) dzeta), and to 0.3 % of each other.
TEST(Connectivity, CatamaranSplitHasTwoHullsAndTheOpenSurfaceVolume) {
  const HullSpec open_spec = catamaran_spec(8);
  const SplitResult r = split_at_waterline(generate_hull(catamaran_spec(8, true)));
  int hulls = 0;
  const Mesh labelled = label_bodies(r.mesh, &hulls);
  EXPECT_EQ(hulls, 2);
  // Each hull's panels lie on one side of y = 0.
  for (int i = 0; i < labelled.panel_count(); ++i) EXPECT_EQ(labelled.bodies(i), labelled.centroids(i, 1) < 0 ? 0 : 1);
  const Mesh wet = wetted_part(labelled);
  int wet_hulls = 0;
  label_bodies(wet, &wet_hulls);
  EXPECT_EQ(wet_hulls, 2);
  const double v_exact = 2 * open_spec.breadth * 0.8 * open_spec.length * open_spec.draft * 5.5 / 6.5;
  const double v_split = compute_hydrostatics(wet, {}).volume;
  const double v_open = compute_hydrostatics(generate_hull(open_spec), {}).volume;
  EXPECT_NEAR(v_split, v_open, 3e-3 * v_open);
  EXPECT_NEAR(v_split, v_exact, 1e-2 * v_exact);
  EXPECT_NEAR(v_open, v_exact, 1e-2 * v_exact);
}

// The catamaran's waterline exponents solved for a volume and an LCB (the bundled example's: 16 062 kg
// of sea water, 0.355 m aft of midship, transom 0.4 b): the panelled hull meets both to 1e-12, the
// closed hull with its transom is watertight (no open, non-manifold or misoriented edge) and splits
// into two hulls; and the continuous form with the solved exponents,
// V = L b T (5.5/6.5) (A_f + A_a), A_f = p/(p+1), A_a = 1 - (1-t)/(q+1),
// differs from the target by the panelling's O(h^2) error: 1.6 % at resolution 6 (bound 2 %), 4 +- 1.5 times smaller at
// twice the resolution (open hull).
TEST(CatamaranShape, SolvedExponentsMeetVolumeAndLcbAndTheTransomHullIsClosed) {
  HullSpec s = catamaran_spec(6, true);
  s.freeboard = 0.55, s.transom = 0.4, s.target_volume = 16062.0 / 1025.0, s.target_lcb = -0.355;
  const HullSpec solved = solve_catamaran_shape(s);
  EXPECT_EQ(solved.target_volume, 0.0);
  const Mesh closed = generate_hull(solved);
  const QualityReport q = check_quality(closed);
  EXPECT_EQ(q.boundary_edges, 0);
  EXPECT_EQ(q.non_manifold_edges, 0);
  EXPECT_EQ(q.inconsistent_edges, 0);
  int hulls = 0;
  const Mesh wet = wetted_part(label_bodies(split_at_waterline(closed).mesh, &hulls));
  EXPECT_EQ(hulls, 2);
  const Hydrostatics h = compute_hydrostatics(wet, {});
  EXPECT_NEAR(h.volume, s.target_volume, 1e-12 * s.target_volume);
  EXPECT_NEAR(h.centre_of_buoyancy.x(), s.target_lcb, 1e-12 * s.length);

  auto continuous_error = [&](int res) {
    HullSpec o = catamaran_spec(res);
    o.transom = s.transom, o.target_volume = s.target_volume, o.target_lcb = s.target_lcb;
    const HullSpec p = solve_catamaran_shape(o);
    const double af = p.bow_exponent / (p.bow_exponent + 1), aa = 1 - (1 - p.transom) / (p.stern_exponent + 1);
    return p.length * p.breadth * p.draft * (5.5 / 6.5) * (af + aa) - s.target_volume;
  };
  const double e6 = continuous_error(6), e12 = continuous_error(12);
  EXPECT_LT(std::abs(e6), 2e-2 * s.target_volume);
  EXPECT_NEAR(e6 / e12, 4.0, 1.5);
}

}  // namespace
}  // namespace seabem
