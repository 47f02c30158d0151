// SPDX-License-Identifier: GPL-3.0-or-later
// Panels that cross one another: a self-intersecting hull, or bodies that interpenetrate.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <set>
#include <utility>
#include <vector>

#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"

namespace seabem {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

/// A triangle of a panel (a quadrilateral gives two), shrunk towards its centroid.
struct PanelTriangle {
  Kernel::Triangle_3 triangle;
  int panel = 0;
};

/// The panels as triangles, each shrunk by `shrink` (relative) towards its centroid, so that
/// neighbours touching along an edge or at a vertex no longer touch while panels that truly cross
/// still do; degenerate (zero-area) triangles are left out.
std::vector<PanelTriangle> shrunk_triangles(const Mesh& m, double shrink) {
  std::vector<PanelTriangle> out;
  const auto add = [&](int panel, int a, int b, int c) {
    const Vec3 p[3] = {m.vertices.row(a), m.vertices.row(b), m.vertices.row(c)};
    const Vec3 centre = (p[0] + p[1] + p[2]) / 3.0;
    Kernel::Point_3 q[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 s = centre + (1.0 - shrink) * (p[k] - centre);
      q[k] = Kernel::Point_3(s.x(), s.y(), s.z());
    }
    const Kernel::Triangle_3 t(q[0], q[1], q[2]);
    if (!t.is_degenerate()) out.push_back({t, panel});
  };
  for (int i = 0; i < m.panel_count(); ++i) {
    add(i, m.faces(i, 0), m.faces(i, 1), m.faces(i, 2));
    if (!m.is_triangle(i)) add(i, m.faces(i, 0), m.faces(i, 2), m.faces(i, 3));
  }
  return out;
}

/// Two coplanar triangles facing opposite ways: the two sides of a zero-thickness part (a knife-edge
/// stem, a bow where both sides meet, two bodies touching face to face), not a crossing. Coplanar
/// triangles facing the same way are one surface given twice (a duplicated mesh or body).
bool back_to_back(const Kernel::Triangle_3& a, const Kernel::Triangle_3& b) {
  for (int k = 0; k < 3; ++k)
    if (!CGAL::coplanar(a[0], a[1], a[2], b[k])) return false;
  return CGAL::cross_product(a[1] - a[0], a[2] - a[0]) * CGAL::cross_product(b[1] - b[0], b[2] - b[0]) < 0;
}

}  // namespace

IntersectionReport find_intersections(const Mesh& mesh, const Eigen::VectorXi& labels) {
  SEABEM_REQUIRE(labels.size() == mesh.panel_count(), "find_intersections: one label per panel");
  const std::vector<PanelTriangle> tris = shrunk_triangles(mesh, 1e-6);
  std::vector<Box> boxes;
  boxes.reserve(tris.size());
  for (std::size_t k = 0; k < tris.size(); ++k) boxes.emplace_back(tris[k].triangle.bbox(), k);
  std::set<std::pair<int, int>> crossing;  // panel pairs (smaller index first)
  const auto test = [&](const Box& a, const Box& b) {
    const PanelTriangle &s = tris[a.info()], &t = tris[b.info()];
    if (s.panel == t.panel || !CGAL::do_intersect(s.triangle, t.triangle)) return;
    if (back_to_back(s.triangle, t.triangle)) return;
    crossing.emplace(std::min(s.panel, t.panel), std::max(s.panel, t.panel));
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  IntersectionReport r;
  for (const auto& [i, j] : crossing) {
    const bool same = labels(i) == labels(j);
    if (r.first_crossing[0] < 0 && same) r.first_crossing = {i, j};
    if (r.first_overlap[0] < 0 && !same) r.first_overlap = {i, j};
    (same ? r.crossing_pairs : r.overlapping_pairs)++;
  }
  return r;
}

}  // namespace seabem
