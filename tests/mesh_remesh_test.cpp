// SPDX-License-Identifier: GPL-3.0-or-later
// seabem::remesh (CGAL isotropic remeshing) of hulls with a known geometry: edge lengths near the
// target, sharp edges and the waterline kept (a remeshed box has the box's volume to rounding; the
// waterline stays exactly on z = 0), and the volume of a remeshed hemisphere converging to the
// sphere's at second order in the panel size (down to the faceting of the fine input).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/remesh.hpp"

namespace seabem {
namespace {

HullSpec closed(HullKind kind, int resolution) {
  HullSpec s;
  s.kind = kind;
  s.radius = 1;
  s.length = 10;
  s.breadth = 2;
  s.draft = 1;
  s.closed = true;
  s.freeboard = 0.5;
  s.resolution = resolution;
  return s;
}

double wetted_volume(const Mesh& m) {
  const Mesh wet = wetted_part(split_at_waterline(m).mesh);
  return compute_hydrostatics(wet).volume;
}

// Box barge 10 x 2 x 1 m + 0.5 m freeboard: its twelve edges are feature lines, so every panel stays
// in a face plane: the wetted volume is 20 m^3 to 1e-9 and the waterline vertices sit on z = 0
// exactly (the split after remeshing cuts no panel). Edge lengths: median within 20 % of the
// target, 90 % below 1.4 times it (isotropic remeshing aims at 4/5 to 4/3 of the target).
TEST(MeshRemesh, BoxKeepsItsEdgesAndTheWaterline) {
  const Mesh box = generate_hull(closed(HullKind::Box, 4));
  RemeshOptions o;
  o.target_size = 0.2;
  const RemeshResult r = remesh(box, o);
  std::printf("box: %d panels -> %d, edges median %.4f p90 %.4f shortest %.4f m, %d feature edges\n", r.input_panels,
              r.mesh.panel_count(), r.median_edge, r.p90_edge, r.shortest_edge, r.feature_edges);
  EXPECT_NEAR(r.median_edge, o.target_size, 0.2 * o.target_size);
  EXPECT_LT(r.p90_edge, 1.4 * o.target_size);
  EXPECT_NEAR(wetted_volume(r.mesh), 20.0, 1e-9);
  const SplitResult again = split_at_waterline(r.mesh);
  EXPECT_EQ(again.panels_split, 0);
  int on_waterline = 0;
  for (int v = 0; v < r.mesh.vertex_count(); ++v) on_waterline += r.mesh.vertices(v, 2) == 0.0 ? 1 : 0;
  // The 24 m waterline in edges of at most 4/3 of the target (longer ones are split).
  EXPECT_GE(on_waterline, static_cast<int>(24.0 / (4.0 / 3.0 * o.target_size)));
}

// A hemisphere continued as a cylinder above z = 0 (fine input: 64 panels a quarter meridian),
// remeshed at h = 0.4, 0.2, 0.1 R: the wetted volume error against 2/3 pi R^3 falls with order >= 1.6
// per halving (second order expected for a polyhedral approximation whose vertices lie on the
// input surface) while above the input's own faceting error.
TEST(MeshRemesh, HemisphereVolumeConvergesAtSecondOrder) {
  const Mesh fine = generate_hull(closed(HullKind::Hemisphere, 64));
  const double exact = 2.0 / 3.0 * std::numbers::pi;
  const double input_error = std::abs(wetted_volume(fine) - exact) / exact;
  std::vector<double> errors;
  for (double h : {0.4, 0.2, 0.1}) {
    RemeshOptions o;
    o.target_size = h;
    const RemeshResult r = remesh(fine, o);
    const double e = std::abs(wetted_volume(r.mesh) - exact) / exact;
    std::printf("hemisphere h %.2f: %d panels, median edge %.4f, volume error %.3e (input %.3e)\n", h,
                r.mesh.panel_count(), r.median_edge, e, input_error);
    EXPECT_NEAR(r.median_edge, h, 0.25 * h);
    errors.push_back(e);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double order = std::log2(errors[k - 1] / errors[k]);
    std::printf("order %.2f\n", order);
    EXPECT_GT(order, 1.6);
  }
  EXPECT_GT(errors.back(), 3 * input_error);  // the rate is the remeshing's, not the input's
}

// A half-ellipsoid 2 x 1 x 0.6 m below z = 0 (semi-axes; the fine closed hemisphere-cylinder input
// scaled, vertices on the ellipsoid; above it an elliptic wall to z = 0.5 and a flat deck), radii
// of curvature from 0.18 m (the ends, in the xz plane) to 6.7 m. A uniform remesh at h = 0.3 m turns the normal by up
// to ~50 deg between neighbouring panels; with max_turn_deg 15 the curved faces are remeshed finer (h / 2, h / 4, h /
// 8), projected onto the input: the largest turn within 2.5 x 15 deg (h / 8 is the finest size, and the tip's radius is
// 0.18 m; single edges where patches meet may turn more than the uniform mesh's largest), the volume error against 2/3
// pi a b c under half the uniform mesh's, far fewer panels than a uniform h / 8, and a valid closed mesh.
TEST(MeshRemesh, CurvatureLimitsTheTurnBetweenPanels) {
  HullSpec spec = closed(HullKind::Hemisphere, 48);  // with a wall to z = 0.5 and a deck
  const Mesh m = generate_hull(spec);
  Points v = m.vertices;
  v.col(0) *= 2.0;
  for (int i = 0; i < v.rows(); ++i)
    if (v(i, 2) < 0) v(i, 2) *= 0.6;
  const Mesh ellipsoid = make_mesh(v, m.faces);
  const double exact = 2.0 / 3.0 * std::numbers::pi * 2.0 * 1.0 * 0.6;  // the wetted half-ellipsoid
  RemeshOptions uniform;
  uniform.target_size = 0.3;
  RemeshOptions adapted = uniform;
  adapted.max_turn_deg = 15;
  RemeshOptions fine = uniform;
  fine.target_size = 0.3 / 8;
  const RemeshResult u = remesh(ellipsoid, uniform), a = remesh(ellipsoid, adapted);
  const int fine_panels = remesh(ellipsoid, fine).mesh.panel_count();
  const double eu = std::abs(wetted_volume(u.mesh) - exact) / exact;
  const double ea = std::abs(wetted_volume(a.mesh) - exact) / exact;
  std::printf(
      "half-ellipsoid: uniform %d panels (largest turn %.1f deg), volume error %.2e; adapted %d panels (%d passes, "
      "largest turn %.1f deg), volume error %.2e; uniform h/8: %d panels\n",
      u.mesh.panel_count(), u.largest_turn_deg, eu, a.mesh.panel_count(), a.curvature_passes, a.largest_turn_deg, ea,
      fine_panels);
  EXPECT_EQ(u.curvature_passes, 0);
  EXPECT_GE(a.curvature_passes, 2);
  EXPECT_LE(a.largest_turn_deg, 2.5 * adapted.max_turn_deg);  // h / 8 is the finest size: the tip's 0.18 m
  EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
  EXPECT_LT(a.mesh.panel_count(), fine_panels / 4);
  EXPECT_LT(ea, 0.5 * eu);
  QualityOptions qo;
  qo.closed = true;
  const QualityReport q = check_quality(a.mesh, qo);
  EXPECT_TRUE(q.errors.empty()) << (q.errors.empty() ? "" : q.errors.front());
}

TEST(MeshRemesh, TargetFromTheHighestFrequency) {
  // Deep water, omega 2 rad/s: lambda = 2 pi g / omega^2 = 15.41 m, six panels a wavelength.
  EXPECT_NEAR(target_size_for_frequency(2.0), 2 * std::numbers::pi * 9.81 / 4 / 6, 1e-12);
  EXPECT_THROW(remesh(generate_hull(closed(HullKind::Box, 2)), RemeshOptions{}), Error);
}

}  // namespace
}  // namespace seabem
