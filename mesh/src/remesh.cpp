// SPDX-License-Identifier: GPL-3.0-or-later
// Isotropic remeshing with CGAL Polygon Mesh Processing (seabem/mesh/remesh.hpp).
#include "seabem/mesh/remesh.hpp"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cgal_surface.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"

namespace seabem {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using detail::CgalPoint;
using detail::SurfaceMesh;
using Edge = SurfaceMesh::Edge_index;

/// The panels as a triangulated CGAL surface (coincident points merged), or Error when they do not
/// form a manifold surface.
SurfaceMesh surface_of(const Mesh& m) {
  std::vector<CgalPoint> points;
  for (int v = 0; v < m.vertex_count(); ++v) points.emplace_back(m.vertices(v, 0), m.vertices(v, 1), m.vertices(v, 2));
  std::vector<std::vector<std::size_t>> polygons;
  for (int i = 0; i < m.panel_count(); ++i) {
    std::vector<std::size_t> p;
    for (int k = 0; k < m.vertex_count(i); ++k) p.push_back(static_cast<std::size_t>(m.faces(i, k)));
    polygons.push_back(std::move(p));
  }
  PMP::repair_polygon_soup(points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw Error("remesh: the panels do not form a consistently oriented manifold surface (run `seabem mesh repair` "
                "first)");
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  PMP::triangulate_faces(sm);
  return sm;
}

/// Feature lines: sharp edges, borders and edges lying in z = 0 (within z_tol).
int mark_features(SurfaceMesh& sm, double angle_deg, double z_tol, SurfaceMesh::Property_map<Edge, bool>& constrained) {
  PMP::detect_sharp_edges(sm, angle_deg, constrained);
  int n = 0;
  for (Edge e : sm.edges()) {
    const auto h = sm.halfedge(e);
    const bool waterline =
        std::abs(sm.point(sm.source(h)).z()) <= z_tol && std::abs(sm.point(sm.target(h)).z()) <= z_tol;
    if (sm.is_border(e) || waterline) constrained[e] = true;
    n += constrained[e] ? 1 : 0;
  }
  return n;
}

void edge_statistics(const Mesh& m, RemeshResult& r) {
  std::vector<double> len;
  for (int i = 0; i < m.panel_count(); ++i)
    for (int k = 0; k < m.vertex_count(i); ++k)
      len.push_back((m.vertex(i, k) - m.vertex(i, (k + 1) % m.vertex_count(i))).norm());
  std::sort(len.begin(), len.end());
  r.shortest_edge = len.front();
  r.median_edge = len[len.size() / 2];
  r.p90_edge = len[len.size() * 9 / 10];
}

}  // namespace

double target_size_for_frequency(double omega_max, double g, double per_wavelength) {
  if (!(omega_max > 0) || !(per_wavelength > 0)) throw Error("remesh: the frequency and panels per wavelength must be > 0");
  return 2 * std::numbers::pi * g / (omega_max * omega_max) / per_wavelength;
}

RemeshResult remesh(const Mesh& mesh, const RemeshOptions& o) {
  if (!(o.target_size > 0)) throw Error("remesh: the target panel size must be > 0");
  if (mesh.panel_count() == 0) throw Error("remesh: the mesh has no panels");
  RemeshResult r;
  r.input_panels = mesh.panel_count();
  const double diag = detail::bounding_diagonal(mesh);
  const double z_tol = 1e-9 * diag;
  const bool crosses = mesh.vertices.col(2).minCoeff() < -z_tol && mesh.vertices.col(2).maxCoeff() > z_tol;
  const Mesh cut = crosses ? split_at_waterline(mesh).mesh : mesh;  // the waterline becomes edges
  SurfaceMesh sm = surface_of(cut);
  auto constrained = sm.add_property_map<Edge, bool>("e:feature", false).first;
  r.feature_edges = mark_features(sm, o.feature_angle_deg, z_tol, constrained);
  // Corners (a vertex where the feature lines do not simply pass through: not two feature edges)
  // stay where they are; feature lines are remeshed between them.
  auto corner = sm.add_property_map<SurfaceMesh::Vertex_index, bool>("v:corner", false).first;
  for (auto v : sm.vertices()) {
    int n = 0;
    for (auto h : CGAL::halfedges_around_target(sm.halfedge(v), sm)) n += constrained[sm.edge(h)] ? 1 : 0;
    corner[v] = n > 0 && n != 2;
  }
  PMP::isotropic_remeshing(faces(sm), o.target_size, sm,
                           CGAL::parameters::number_of_iterations(static_cast<unsigned>(o.iterations))
                               .edge_is_constrained_map(constrained)
                               .vertex_is_constrained_map(corner)
                               .protect_constraints(false));
  sm.remove_property_map(constrained);
  sm.remove_property_map(corner);
  sm.collect_garbage();
  r.mesh = detail::to_mesh(sm);
  r.mesh.name = mesh.name;
  edge_statistics(r.mesh, r);
  return r;
}

}  // namespace seabem
