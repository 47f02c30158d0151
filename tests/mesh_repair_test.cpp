// SPDX-License-Identifier: GPL-3.0-or-later
// seabem::repair_mesh (CGAL Polygon Mesh Processing) on deliberately broken STL exports of a hull
// whose clean form is known: the repaired surface is closed (or open only at the waterline),
// manifold, oriented out of the body, free of duplicates and needles, and its hydrostatics equal the
// clean hull's to 1e-6. The checks of the result are written here (edge counts, signed volume),
// independent of CGAL.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <vector>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/io.hpp"
#include "seabem/mesh/repair.hpp"

namespace seabem {
namespace {

using Triangle = std::array<Vec3, 3>;

/// The panels as triangles (v0 v1 v2), (v0 v2 v3): the same surface.
std::vector<Triangle> triangles(const Mesh& m) {
  std::vector<Triangle> t;
  for (int i = 0; i < m.panel_count(); ++i) {
    t.push_back({m.vertex(i, 0), m.vertex(i, 1), m.vertex(i, 2)});
    if (!m.is_triangle(i)) t.push_back({m.vertex(i, 0), m.vertex(i, 2), m.vertex(i, 3)});
  }
  return t;
}

std::filesystem::path write_stl(const std::vector<Triangle>& tris, const std::string& name) {
  const auto path = std::filesystem::temp_directory_path() / ("seabem_repair_" + name + ".stl");
  std::ofstream f(path);
  f.precision(17);
  f << "solid broken\n";
  for (const auto& t : tris) {
    f << "facet normal 0 0 0\nouter loop\n";
    for (const auto& v : t) f << "vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
    f << "endloop\nendfacet\n";
  }
  f << "endsolid broken\n";
  return path;
}

/// Directed edges of the panels: closed and manifold when every edge appears once in each
/// direction; `borders` counts edges without their opposite.
struct EdgeCheck {
  int borders = 0, non_manifold = 0, same_direction = 0;
};
EdgeCheck edges(const Mesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (int i = 0; i < m.panel_count(); ++i)
    for (int k = 0; k < m.vertex_count(i); ++k) ++directed[{m.faces(i, k), m.faces(i, (k + 1) % m.vertex_count(i))}];
  EdgeCheck c;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    if (n > 1) ++c.same_direction;
    if (it == directed.end())
      ++c.borders;
    else if (it->second != 1 || n != 1)
      ++c.non_manifold;
  }
  return c;
}

/// Hydrostatics of the part below z = 0.
Hydrostatics wetted_hydrostatics(const Mesh& m) {
  return compute_hydrostatics(wetted_part(split_at_waterline(m).mesh));
}

void expect_same_hydrostatics(const Hydrostatics& a, const Hydrostatics& b) {
  EXPECT_NEAR(a.volume, b.volume, 1e-6 * b.volume);
  EXPECT_NEAR(a.waterplane_area, b.waterplane_area, 1e-6 * b.waterplane_area);
  EXPECT_LT((a.centre_of_buoyancy - b.centre_of_buoyancy).norm(), 1e-6);
  for (int k : {2, 3, 4}) EXPECT_NEAR(a.stiffness(k, k), b.stiffness(k, k), 1e-6 * std::abs(b.stiffness(k, k)));
}

double shortest_over_median_edge(const Mesh& m) {
  std::vector<double> len;
  for (int i = 0; i < m.panel_count(); ++i)
    for (int k = 0; k < m.vertex_count(i); ++k)
      len.push_back((m.vertex(i, k) - m.vertex(i, (k + 1) % m.vertex_count(i))).norm());
  std::nth_element(len.begin(), len.begin() + len.size() / 2, len.end());
  const double median = len[len.size() / 2];
  return *std::min_element(len.begin(), len.end()) / median;
}

Mesh closed_box() {
  HullSpec s;
  s.kind = HullKind::Box;
  s.length = 10;
  s.breadth = 2;
  s.draft = 1;
  s.closed = true;
  s.freeboard = 0.5;
  s.resolution = 4;
  return generate_hull(s);
}

// A closed box hull exported badly: every 7th triangle flipped, 5 triangles given twice (one the
// other way round), a quad of the bottom missing (a hole), vertices moved by 1e-9 m (not welded by
// the export) and 3 needle triangles (an edge of 1e-9 m).
TEST(MeshRepair, BrokenStlOfAClosedHullComesBackClean) {
  const Mesh clean = closed_box();
  std::vector<Triangle> tris = triangles(clean);
  const std::size_t n_clean = tris.size();
  std::vector<Triangle> broken;
  int hole = -1;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    Triangle t = tris[i];
    const Vec3 c = (t[0] + t[1] + t[2]) / 3;
    const bool bottom = std::abs(c.z() + 1) < 1e-9 && std::abs(c.x()) < 2 && std::abs(c.y()) < 0.6;
    // Both triangles of one bottom quad (the box has quads only: triangles 2j and 2j + 1).
    if ((bottom && hole < 0 && i % 2 == 0) || static_cast<int>(i) == hole + 1) {
      if (hole < 0) hole = static_cast<int>(i);
      continue;
    }
    if (i % 7 == 3) std::swap(t[1], t[2]);
    if (i % 11 == 5) t[0] += Vec3(1e-9, -1e-9, 1e-9);
    broken.push_back(t);
  }
  for (int k = 0; k < 5; ++k) {
    Triangle t = tris[n_clean - 1 - 10 * k];  // the deck's end of the list, away from the hole
    if (k == 2) std::swap(t[0], t[1]);
    broken.push_back(t);
  }
  for (int k = 0; k < 3; ++k) {
    const Triangle& t = tris[20 * k + 2];
    broken.push_back({t[0], t[0] + Vec3(1e-9, 0, 0), t[1]});
  }
  ASSERT_EQ(broken.size(), n_clean - 2 + 5 + 3);
  const Mesh input = read_mesh(write_stl(broken, "closed"));
  EXPECT_GT(edges(input).borders, 0);

  const RepairResult r = repair_mesh(input);
  for (const auto& line : r.report.lines()) std::cout << "  " << line << "\n";
  const EdgeCheck e = edges(r.mesh);
  EXPECT_EQ(e.borders, 0);
  EXPECT_EQ(e.non_manifold, 0);
  EXPECT_EQ(e.same_direction, 0);  // consistently oriented
  EXPECT_TRUE(r.report.closed);
  EXPECT_EQ(r.report.holes_filled, 1);
  EXPECT_EQ(r.report.largest_hole_edges, 4);
  EXPECT_EQ(r.report.self_intersecting_pairs, 0);
  EXPECT_GE(r.report.removed_polygons, 5 + 3);
  EXPECT_GT(r.report.reoriented_panels, 0);
  std::set<std::array<int, 3>> unique;
  for (int i = 0; i < r.mesh.panel_count(); ++i) {
    std::array<int, 3> k{r.mesh.faces(i, 0), r.mesh.faces(i, 1), r.mesh.faces(i, 2)};
    std::sort(k.begin(), k.end());
    EXPECT_TRUE(unique.insert(k).second) << "duplicate panel " << i;
  }
  EXPECT_GT(shortest_over_median_edge(r.mesh), 0.1);  // no needles
  // Outward: the signed volume (1/3) int r.n dS is the box's.
  double v = 0;
  for (int i = 0; i < r.mesh.panel_count(); ++i) v += r.mesh.areas(i) * r.mesh.centroid(i).dot(r.mesh.normal(i)) / 3;
  EXPECT_NEAR(v, 10 * 2 * 1.5, 1e-9);
  expect_same_hydrostatics(wetted_hydrostatics(r.mesh), wetted_hydrostatics(clean));
}

// The wetted surface of the box (open at z = 0) with flipped panels: the waterline opening is kept
// open, the orientation comes out of the body, the hydrostatics are the clean surface's.
TEST(MeshRepair, WetSurfaceKeepsItsWaterlineOpening) {
  const Mesh wet = wetted_part(split_at_waterline(closed_box()).mesh);
  std::vector<Triangle> tris = triangles(wet);
  for (std::size_t i = 0; i < tris.size(); ++i)
    if (i % 5 == 0 || i < tris.size() / 2) std::swap(tris[i][1], tris[i][2]);  // most of them flipped
  const RepairResult r = repair_mesh(read_mesh(write_stl(tris, "wet")));
  for (const auto& line : r.report.lines()) std::cout << "  " << line << "\n";
  EXPECT_EQ(r.report.waterline_openings, 1);
  EXPECT_EQ(r.report.holes_filled, 0);
  EXPECT_FALSE(r.report.closed);
  EXPECT_EQ(edges(r.mesh).same_direction, 0);
  expect_same_hydrostatics(compute_hydrostatics(r.mesh), compute_hydrostatics(wet));
}

// Self-intersections are reported with the panels, not changed: two copies of the box, the second
// moved 3 m forward and 0.2 m up, pass through each other.
TEST(MeshRepair, SelfIntersectionsAreReported) {
  std::vector<Triangle> tris = triangles(closed_box());
  const std::size_t n = tris.size();
  for (std::size_t i = 0; i < n; ++i) {
    Triangle t = tris[i];
    for (auto& v : t) v += Vec3(3, 0, 0.2);
    tris.push_back(t);
  }
  const RepairResult r = repair_mesh(read_mesh(write_stl(tris, "crossing")));
  EXPECT_GT(r.report.self_intersecting_pairs, 0);
  EXPECT_GE(r.report.first_self_intersection[0], 0);
  EXPECT_EQ(r.report.holes_filled, 0);
  EXPECT_EQ(r.mesh.panel_count(), static_cast<int>(2 * n));  // nothing removed
}

}  // namespace
}  // namespace seabem
