// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh repair with CGAL Polygon Mesh Processing (steps in seabem/mesh/repair.hpp).
#include "seabem/mesh/repair.hpp"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <unordered_map>

#include "seabem/error.hpp"
#include "cgal_surface.hpp"
#include "seabem/mesh/geometry.hpp"

namespace seabem {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Point = detail::CgalPoint;
using detail::SurfaceMesh;
using Polygon = std::vector<std::size_t>;

/// Step 1: each vertex mapped to the first vertex within tol of it (a grid of cells of size tol,
/// neighbouring cells searched). Returns the soup's points and the map.
std::vector<Point> weld(const Mesh& m, double tol, std::vector<std::size_t>& map, int& welded) {
  std::map<std::array<long long, 3>, std::vector<std::size_t>> grid;
  std::vector<Point> points;
  map.assign(static_cast<std::size_t>(m.vertex_count()), 0);
  const auto cell = [&](double v) { return static_cast<long long>(std::floor(v / tol)); };
  for (int v = 0; v < m.vertex_count(); ++v) {
    const Vec3 p = m.vertices.row(v).transpose();
    const std::array<long long, 3> c{cell(p.x()), cell(p.y()), cell(p.z())};
    std::size_t found = points.size();
    for (long long dx = -1; dx <= 1 && found == points.size(); ++dx)
      for (long long dy = -1; dy <= 1 && found == points.size(); ++dy)
        for (long long dz = -1; dz <= 1 && found == points.size(); ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t q : it->second)
            if (std::sqrt(CGAL::squared_distance(points[q], Point(p.x(), p.y(), p.z()))) <= tol) {
              found = q;
              break;
            }
        }
    if (found == points.size()) {
      points.emplace_back(p.x(), p.y(), p.z());
      grid[c].push_back(found);
    } else {
      ++welded;
    }
    map[static_cast<std::size_t>(v)] = found;
  }
  return points;
}

/// int z n_z dS over one face (exact for flat triangles; polygons as fans). Summed over a
/// component it is the component's volume: closed, or open and closed by the waterplane z = 0.
double z_flux(const SurfaceMesh& sm, SurfaceMesh::Face_index f) {
  std::vector<Vec3> p;
  for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
    const Point& q = sm.point(v);
    p.emplace_back(q.x(), q.y(), q.z());
  }
  double flux = 0;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    const Vec3 n2 = (p[k] - p[0]).cross(p[k + 1] - p[0]);  // 2 A n
    flux += 0.5 * n2.z() * (p[0].z() + p[k].z() + p[k + 1].z()) / 3.0;
  }
  return flux;
}

/// Step 6: fills every border cycle that is not the waterline and has at most max_edges edges.
void fill_holes(SurfaceMesh& sm, double z_tol, int max_edges, RepairReport& r) {
  std::vector<SurfaceMesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(sm, std::back_inserter(cycles));
  for (auto h : cycles) {
    int edges = 0;
    bool waterline = true;
    for (auto e : CGAL::halfedges_around_face(h, sm)) {
      ++edges;
      waterline = waterline && std::abs(sm.point(sm.target(e)).z()) <= z_tol;
    }
    if (waterline) {
      ++r.waterline_openings;
      continue;
    }
    if (edges > max_edges) {
      ++r.openings_left;
      continue;
    }
    std::vector<SurfaceMesh::Face_index> added;
    PMP::triangulate_hole(sm, h, std::back_inserter(added));
    ++r.holes_filled;
    r.hole_triangles += static_cast<int>(added.size());
    r.largest_hole_edges = std::max(r.largest_hole_edges, edges);
  }
}

/// Step 7: every connected component turned so that its volume int z n_z dS is positive.
void orient_outward(SurfaceMesh& sm) {
  auto component = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0).first;
  const std::size_t n = PMP::connected_components(sm, component);
  std::vector<double> volume(n, 0.0);
  for (auto f : sm.faces()) volume[component[f]] += z_flux(sm, f);
  for (std::size_t c = 0; c < n; ++c) {
    if (volume[c] >= 0) continue;
    std::vector<SurfaceMesh::Face_index> faces;
    for (auto f : sm.faces())
      if (component[f] == c) faces.push_back(f);
    PMP::reverse_face_orientations(faces, sm);
  }
  sm.remove_property_map(component);
}

/// Panels of `after` whose normal is opposite to the input panel with the same centroid.
int reversed_panels(const Mesh& before, const Mesh& after, double tol) {
  std::map<std::array<long long, 3>, Vec3> normals;
  const auto key = [&](const Vec3& c) {
    return std::array<long long, 3>{std::llround(c.x() / tol), std::llround(c.y() / tol), std::llround(c.z() / tol)};
  };
  for (int i = 0; i < before.panel_count(); ++i) normals[key(before.centroid(i))] = before.normal(i);
  int n = 0;
  for (int i = 0; i < after.panel_count(); ++i) {
    const auto it = normals.find(key(after.centroid(i)));
    if (it != normals.end() && it->second.dot(after.normal(i)) < 0) ++n;
  }
  return n;
}

}  // namespace

std::vector<std::string> RepairReport::lines() const {
  std::vector<std::string> out;
  out.push_back(fmt::format("{} panels in, {} out", input_panels, output_panels));
  if (welded_vertices) out.push_back(fmt::format("welded {} vertices onto coincident ones", welded_vertices));
  if (removed_polygons) out.push_back(fmt::format("removed {} degenerate or duplicate panels", removed_polygons));
  if (non_manifold) out.push_back("non-manifold vertices were duplicated to orient the surface");
  if (stitched_edges) out.push_back(fmt::format("stitched {} pairs of coincident border edges", stitched_edges));
  if (degenerate_faces_removed)
    out.push_back(fmt::format("removed {} zero-area triangles (needles and caps)", degenerate_faces_removed));
  if (reoriented_panels) out.push_back(fmt::format("reversed {} panels to face out of the body", reoriented_panels));
  if (holes_filled)
    out.push_back(fmt::format("filled {} holes with {} triangles (the largest had {} edges)", holes_filled,
                              hole_triangles, largest_hole_edges));
  if (waterline_openings) out.push_back(fmt::format("kept {} waterline openings (z = 0) open", waterline_openings));
  if (openings_left)
    out.push_back(
        fmt::format("left {} openings longer than the hole limit open (they are not holes to fill)", openings_left));
  if (self_intersecting_pairs)
    out.push_back(fmt::format("{} pairs of panels cross one another (not repaired), e.g. panels {} and {}",
                              self_intersecting_pairs, first_self_intersection[0] + 1, first_self_intersection[1] + 1));
  out.push_back(closed ? "the surface is closed" : "the surface is open");
  return out;
}

RepairResult repair_mesh(const Mesh& mesh, const RepairOptions& o) {
  if (mesh.panel_count() == 0) throw Error("mesh repair: the mesh has no panels");
  RepairResult result;
  RepairReport& r = result.report;
  r.input_panels = mesh.panel_count();
  const double diag = detail::bounding_diagonal(mesh);
  std::vector<std::size_t> map;
  std::vector<Point> points = weld(mesh, o.weld_tolerance * diag, map, r.welded_vertices);
  std::vector<Polygon> polygons;
  for (int i = 0; i < mesh.panel_count(); ++i) {
    Polygon p;
    for (int k = 0; k < mesh.vertex_count(i); ++k) p.push_back(map[static_cast<std::size_t>(mesh.faces(i, k))]);
    polygons.push_back(std::move(p));
  }
  PMP::repair_polygon_soup(points, polygons);
  r.removed_polygons = r.input_panels - static_cast<int>(polygons.size());
  if (polygons.empty()) throw Error("mesh repair: no panel is left after removing the degenerate ones");
  r.non_manifold = !PMP::orient_polygon_soup(points, polygons);
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  r.stitched_edges = static_cast<int>(PMP::stitch_borders(sm));
  if (CGAL::is_triangle_mesh(sm)) {
    const auto before = sm.number_of_faces();
    PMP::remove_degenerate_faces(sm);
    sm.collect_garbage();
    r.degenerate_faces_removed = static_cast<int>(before - sm.number_of_faces());
  }
  fill_holes(sm, o.waterline_tolerance * diag, o.max_hole_edges, r);
  orient_outward(sm);
  sm.collect_garbage();
  r.closed = CGAL::is_closed(sm);
  result.mesh = detail::to_mesh(sm);
  result.mesh.name = mesh.name;
  r.output_panels = result.mesh.panel_count();
  r.reoriented_panels = reversed_panels(mesh, result.mesh, 1e-9 * diag);
  const IntersectionReport x = find_intersections(result.mesh, Eigen::VectorXi::Zero(result.mesh.panel_count()));
  r.self_intersecting_pairs = x.crossing_pairs;
  r.first_self_intersection = x.first_crossing;
  return result;
}

}  // namespace seabem
