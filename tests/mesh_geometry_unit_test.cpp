// SPDX-License-Identifier: GPL-3.0-or-later
// Unit tests of the mesh geometry: generators (orientation, watertightness), the split's
// re-panelling, slivers, exact cut points and lids, connectivity, and the quality report.
#include <array>
#include <cstdlib>
#include <set>

#include "mesh_geometry_support.hpp"

namespace seabem {
namespace {

using namespace geometry_test;
using std::numbers::pi;

TEST(MeshGenerators, OpenSurfacesAreOutwardAndOpenOnlyAtTheWaterline) {
  for (HullSpec s : {spec(HullKind::Hemisphere, 6), cylinder_spec(1, 1, 6), box_spec(10, 10, 5, 3), wigley_spec(4),
                     catamaran_spec(3)}) {
    const Mesh m = generate_hull(s);
    const QualityReport q = check_quality(m, {});
    EXPECT_TRUE(q.ok()) << m.name << ": " << (q.errors.empty() ? "" : q.errors[0]);
    EXPECT_EQ(q.orientation, Orientation::Outward) << m.name;
    EXPECT_GT(q.boundary_edges, 0) << m.name;
    EXPECT_EQ(q.boundary_edges_off_waterline, 0) << m.name;
    EXPECT_EQ(q.degenerate, 0) << m.name;
    EXPECT_EQ(q.non_manifold_edges, 0) << m.name;
    EXPECT_GT(q.quads, q.triangles) << m.name;
  }
}

TEST(MeshGenerators, ClosedHullsAreWatertightAndOutward) {
  for (HullSpec s : {spec(HullKind::Hemisphere, 6, true), cylinder_spec(1, 1, 6, true), box_spec(10, 10, 5, 3, true),
                     wigley_spec(4, true), catamaran_spec(3, true)}) {
    const Mesh m = generate_hull(s);
    QualityOptions o;
    o.closed = true;
    const QualityReport q = check_quality(m, o);
    EXPECT_TRUE(q.ok()) << m.name << ": " << (q.errors.empty() ? "" : q.errors[0]);
    EXPECT_EQ(q.boundary_edges, 0) << m.name;
    EXPECT_EQ(q.inconsistent_edges, 0) << m.name;
    EXPECT_GT(q.signed_volume, 0) << m.name;
  }
}

TEST(MeshGenerators, RejectsBadSpecs) {
  EXPECT_THROW(generate_hull(box_spec(-1, 1, 1, 2)), Error);
  EXPECT_THROW(generate_hull(spec(HullKind::Box, 0)), Error);
  HullSpec w = wigley_spec(2, true);
  w.freeboard = 0.5;  // above the draft: the Wigley form closes up again
  EXPECT_THROW(generate_hull(w), Error);
}

// An already-open wetted surface is returned unchanged (nothing crosses z = 0).
TEST(WaterlineSplit, OpenSurfaceIsUnchanged) {
  const Mesh m = generate_hull(spec(HullKind::Hemisphere, 6));
  const SplitResult r = split_at_waterline(m);
  EXPECT_EQ(r.panels_split, 0);
  ASSERT_EQ(r.mesh.panel_count(), m.panel_count());
  EXPECT_EQ(r.mesh.faces, m.faces);
  EXPECT_EQ(r.mesh.panels_in(Zone::Diffracting).size(), static_cast<std::size_t>(m.panel_count()));
}

// Neighbouring panels that do not share vertex indices (an unmerged file) must get bit-identical cut
// points on their common edge: the crossing is computed exactly and rounded once, whatever the edge's
// direction. 200 random edges, each used by two triangles traversing it in opposite directions.
TEST(WaterlineSplit, CutPointsAreIndependentOfEdgeDirection) {
  std::srand(12345);
  auto rnd = [] { return std::rand() / static_cast<double>(RAND_MAX) - 0.5; };
  const int n = 200;
  Points v(6 * n, 3);
  Faces f(2 * n, 4);
  for (int e = 0; e < n; ++e) {
    const Vec3 a(rnd() * 7.3, rnd() * 3.1, -0.1 - std::abs(rnd())), b(rnd() * 7.3, rnd() * 3.1, 0.1 + std::abs(rnd()));
    const Vec3 c1 = 0.5 * (a + b) + Vec3(0, 1.0, 0), c2 = 0.5 * (a + b) - Vec3(0, 1.0, 0);
    v.row(6 * e) = a, v.row(6 * e + 1) = b, v.row(6 * e + 2) = c1;      // triangle a -> b -> c1
    v.row(6 * e + 3) = b, v.row(6 * e + 4) = a, v.row(6 * e + 5) = c2;  // triangle b -> a -> c2
    f.row(2 * e) << 6 * e, 6 * e + 1, 6 * e + 2, -1;
    f.row(2 * e + 1) << 6 * e + 3, 6 * e + 4, 6 * e + 5, -1;
  }
  const SplitResult r = split_at_waterline(make_mesh(v, f));
  EXPECT_EQ(r.panels_split, 2 * n);
  // New vertices follow the originals, in the order the edges were met: 2 per triangle.
  const int first = 6 * n;
  ASSERT_EQ(r.mesh.vertex_count(), first + 4 * n);
  // The crossing of edge a-b: created while cutting triangle 2e (first new vertex of that triangle
  // is on a-b, as a -> b is its first edge) and triangle 2e+1 (b -> a also its first edge).
  int same = 0;
  for (int e = 0; e < n; ++e) {
    const Vec3 p = r.mesh.vertices.row(first + 4 * e).transpose(),
               q = r.mesh.vertices.row(first + 4 * e + 2).transpose();
    same += p == q && p.z() == 0.0;
  }
  EXPECT_EQ(same, n);
}

// Lid panels are left as they are by the split.
TEST(WaterlineSplit, LidPanelsAreKept) {
  Mesh m = generate_hull(box_spec(4, 2, 1, 2, true));
  std::vector<Zone> z = m.zones;
  z[0] = Zone::Lid;
  m = make_mesh(m.vertices, m.faces, z, m.bodies);
  const SplitResult r = split_at_waterline(m);
  EXPECT_EQ(r.mesh.panels_in(Zone::Lid).size(), 1u);
  EXPECT_EQ(r.mesh.faces.row(0), m.faces.row(0));
}

// Pentagon pieces (a triangle panel corner below the plane leaves a quad; a quad with one vertex
// below leaves a pentagon above) are re-panelled into quads/triangles; total area conserved to 1e-14.
TEST(WaterlineSplit, PentagonIsRepanelledAndAreaConserved) {
  Points v(4, 3);
  v << 0, 0, -1, 2, 0, 1, 2, 0, 2, 0, 0, 2;  // quad in the xz plane, one vertex below z = 0
  Faces f(1, 4);
  f << 0, 3, 2, 1;  // n = (v2 - v0) x (v3 - v1) = (2,0,3) x (2,0,-1) ~ +y
  const Mesh m = make_mesh(v, f);
  const SplitResult r = split_at_waterline(m);
  EXPECT_EQ(r.panels_split, 1);
  EXPECT_EQ(r.mesh.panels_in(Zone::Diffracting).size(), 1u);
  EXPECT_EQ(r.mesh.panels_in(Zone::NonDiffracting).size(), 2u);  // pentagon -> quad + triangle
  EXPECT_NEAR(r.mesh.areas.sum(), m.areas(0), 1e-14 * m.areas(0));
  for (int i = 0; i < r.mesh.panel_count(); ++i) EXPECT_NEAR(r.mesh.normals(i, 1), 1.0, 1e-14);
  // The wetted triangle: vertices (0,0,-1), (1,0,0)?, (0,0,0): area 1/2 * 1 * 1 = 0.5... exact geometry:
  // edge (0,0,-1)-(2,0,1) crosses z = 0 at x = 1; edge (0,0,-1)-(0,0,2) at x = 0.
  const int wet = r.mesh.panels_in(Zone::Diffracting)[0];
  EXPECT_DOUBLE_EQ(r.mesh.areas(wet), 0.5);
}

// Sliver pieces: a panel dipping 1e-12 below the plane leaves a piece far below 1e-9 x mean area.
TEST(WaterlineSplit, SliversAreDroppedAndCounted) {
  Points v(4, 3);
  v << 0, 0, -1e-12, 1, 0, 1, 1, 0, 1, 0, 0, 1;
  v(2, 0) = 1, v(2, 2) = 1, v(1, 2) = 1e-3;
  Faces f(1, 4);
  f << 0, 1, 2, 3;
  const SplitResult r = split_at_waterline(make_mesh(v, f));
  EXPECT_EQ(r.slivers_dropped, 1);
  EXPECT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(r.mesh.panels_in(Zone::Diffracting).empty());
}

TEST(Connectivity, WeldsUnsharedCoincidentVertices) {
  // Two triangles sharing an edge geometrically but with duplicated vertices: one component.
  Points v(6, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Faces f(2, 4);
  f << 0, 1, 2, -1, 3, 4, 5, -1;
  EXPECT_EQ(connected_components(make_mesh(v, f)).maxCoeff(), 0);
  v.row(3) << 5, 0, 0;
  v.row(5) << 5, 1, 0;
  v.row(4) << 6, 1, 0;
  EXPECT_EQ(connected_components(make_mesh(v, f)).maxCoeff(), 1);
}

TEST(Quality, OneFlippedPanelIsMixedOrientation) {
  Mesh m = generate_hull(box_spec(4, 2, 1, 2));
  int p = -1;  // a bottom panel away from the bottom's rim: all four edges shared
  for (int i = 0; i < m.panel_count() && p < 0; ++i)
    if (m.centroids(i, 2) == -1.0 && std::abs(m.centroids(i, 0)) < 1.5 && std::abs(m.centroids(i, 1)) < 0.5) p = i;
  ASSERT_GE(p, 0);
  std::swap(m.faces(p, 1), m.faces(p, 3));
  update_geometry(m);
  const CheckedMesh c = check_and_orient(m, {});
  EXPECT_EQ(c.report.orientation, Orientation::Mixed);
  EXPECT_FALSE(c.report.ok());
  EXPECT_EQ(c.report.inconsistent_edges, 4);  // every edge of the flipped quad
}

TEST(Quality, FullyInvertedMeshIsFlippedWithAWarning) {
  const Mesh good = generate_hull(spec(HullKind::Hemisphere, 4));
  const Mesh bad = flipped(good);
  const QualityReport qb = check_quality(bad, {});
  EXPECT_EQ(qb.orientation, Orientation::Inverted);
  EXPECT_FALSE(qb.ok());
  const CheckedMesh c = check_and_orient(bad, {});
  EXPECT_EQ(c.report.orientation, Orientation::Outward);
  EXPECT_TRUE(c.report.ok());
  ASSERT_FALSE(c.report.warnings.empty());
  EXPECT_NE(c.report.warnings[0].find("flipped"), std::string::npos);
  EXPECT_NEAR((c.mesh.normals - good.normals).norm(), 0.0, 1e-12);
}

TEST(Quality, HoleIsReported) {
  const Mesh m = generate_hull(box_spec(4, 2, 1, 2));
  std::vector<int> keep;
  for (int i = 1; i < m.panel_count(); ++i) keep.push_back(i);
  const Mesh holed = subset(m, keep);  // panel 0 is a side panel at the keel
  const QualityReport q = check_quality(holed, {});
  EXPECT_GT(q.boundary_edges_off_waterline, 0);
  EXPECT_FALSE(q.warnings.empty());
  QualityOptions o;
  o.closed = true;
  const Mesh closed = generate_hull(box_spec(4, 2, 1, 2, true));
  EXPECT_TRUE(check_quality(closed, o).ok());
  std::vector<int> keep_closed;
  for (int i = 1; i < closed.panel_count(); ++i) keep_closed.push_back(i);
  const Mesh closed_holed = subset(closed, keep_closed);
  const QualityReport qc = check_quality(closed_holed, o);
  EXPECT_FALSE(qc.ok()) << "a hole in a closed hull is an error";
  EXPECT_EQ(qc.boundary_edges, 4);
}

// lambda = 2 pi g / omega^2 (deep water): with the largest panel s, the warning starts at
// omega* = sqrt(2 pi g / (6 s)).
TEST(Quality, LambdaOverSixWarningTriggersAtTheRightOmega) {
  const Mesh m = generate_hull(cylinder_spec(1, 1, 4));
  const double s = m.sizes.maxCoeff();
  const double omega_star = std::sqrt(2 * pi * grav / (6 * s));
  QualityOptions o;
  o.g = grav;
  o.omega_max = 0.99 * omega_star;
  const QualityReport below = check_quality(m, o);
  EXPECT_EQ(below.panels_too_large, 0);
  EXPECT_TRUE(below.warnings.empty());
  o.omega_max = 1.01 * omega_star;
  const QualityReport above = check_quality(m, o);
  EXPECT_GT(above.panels_too_large, 0);
  ASSERT_EQ(above.warnings.size(), 1u);
  EXPECT_NE(above.warnings[0].find("lambda/6"), std::string::npos);
  EXPECT_NEAR(above.wavelength, 2 * pi * grav / (o.omega_max * o.omega_max), 1e-12);
  const std::vector<std::string> lines = describe(above);
  EXPECT_EQ(lines.size(), 5u);  // counts, sizes, orientation/edges, wavelength, one warning
  EXPECT_EQ(lines.back().rfind("warning: ", 0), 0u);
}

TEST(Quality, SizesAspectsAndZones) {
  const Mesh m = generate_hull(box_spec(4, 2, 1, 2));  // all squares 0.5 x 0.5
  const QualityReport q = check_quality(m, {});
  EXPECT_NEAR(q.size_max, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.size_min, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.aspect_max, 1.0, 1e-12);
  EXPECT_EQ(q.diffracting, m.panel_count());
  EXPECT_EQ(q.quads, m.panel_count());
  const SplitResult r = split_at_waterline(generate_hull(box_spec(4, 2, 1, 2, true)));
  const QualityReport qs = check_quality(r.mesh, {});
  EXPECT_GT(qs.non_diffracting, 0);
  EXPECT_EQ(qs.diffracting_above_waterline, 0);
  // Tagging a dry panel as diffracting is reported.
  Mesh wrong = r.mesh;
  wrong.zones[static_cast<std::size_t>(r.mesh.panels_in(Zone::NonDiffracting)[0])] = Zone::Diffracting;
  EXPECT_EQ(check_quality(wrong, {}).diffracting_above_waterline, 1);
}

// find_intersections: neighbours sharing edges and vertices never count; panels that pass through
// one another do, within one label (a self-intersection) or between two (bodies overlapping).
TEST(MeshIntersections, SharedEdgesDoNotCountCrossingPanelsDo) {
  for (HullSpec s :
       {box_spec(10, 4, 2, 3), box_spec(10, 4, 2, 3, true), catamaran_spec(3, true), spec(HullKind::Hemisphere, 6)}) {
    const Mesh m = generate_hull(s);
    const IntersectionReport r = find_intersections(m, Eigen::VectorXi::Zero(m.panel_count()));
    EXPECT_EQ(r.crossing_pairs, 0) << m.name;
    EXPECT_EQ(r.overlapping_pairs, 0) << m.name;
  }
  const Mesh box = generate_hull(box_spec(10, 4, 2, 3));
  const int n = box.panel_count();
  // Two boxes side by side (1 m apart), as two bodies: nothing crosses.
  const Mesh apart = concatenate(box, transformed(box, Eigen::Matrix3d::Identity(), Vec3(0, 5, 0)));
  Eigen::VectorXi two(2 * n);
  two << Eigen::VectorXi::Zero(n), Eigen::VectorXi::Ones(n);
  EXPECT_EQ(find_intersections(apart, two).overlapping_pairs, 0);
  // Shifted by (3, 1, 0): their side walls cross (x = 2 and y = 2 of the first through the second).
  const Mesh crossing = concatenate(box, transformed(box, Eigen::Matrix3d::Identity(), Vec3(3, 1, 0)));
  const IntersectionReport between = find_intersections(crossing, two);
  EXPECT_GT(between.overlapping_pairs, 0);
  EXPECT_EQ(between.crossing_pairs, 0);
  EXPECT_NE(two(between.first_overlap[0]), two(between.first_overlap[1]));
  // The same two meshes as one body: a self-intersection.
  const IntersectionReport within = find_intersections(crossing, Eigen::VectorXi::Zero(2 * n));
  EXPECT_EQ(within.crossing_pairs, between.overlapping_pairs);
  EXPECT_EQ(within.overlapping_pairs, 0);
  // Boxes touching face to face (x = 5 of one on x = -5 of the other, normals opposite): touching, not
  // overlapping; the same box twice at the same place (a body given twice) overlaps everywhere.
  const Mesh touching = concatenate(box, transformed(box, Eigen::Matrix3d::Identity(), Vec3(10, 0, 0)));
  EXPECT_EQ(find_intersections(touching, two).overlapping_pairs, 0);
  const IntersectionReport twice = find_intersections(concatenate(box, box), two);
  EXPECT_GE(twice.overlapping_pairs, n);
}

}  // namespace
}  // namespace seabem
