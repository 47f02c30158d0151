// SPDX-License-Identifier: GPL-3.0-or-later
// Isotropic remeshing with CGAL Polygon Mesh Processing (seabem/mesh/remesh.hpp).
#include "seabem/mesh/remesh.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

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
    throw Error(
        "remesh: the panels do not form a consistently oriented manifold surface (run `seabem mesh repair` "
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

/// The angle (rad) between the normals of the faces on either side of an interior edge.
double turn(const SurfaceMesh& sm, Edge e) {
  const auto h = sm.halfedge(e);
  const auto n1 = PMP::compute_face_normal(sm.face(h), sm), n2 = PMP::compute_face_normal(sm.face(sm.opposite(h)), sm);
  return std::acos(std::clamp(n1 * n2, -1.0, 1.0));
}

using Constraints = SurfaceMesh::Property_map<Edge, bool>;
using Face = SurfaceMesh::Face_index;

/// The largest turn (deg) across the edges that are not feature lines.
double largest_turn_deg(const SurfaceMesh& sm, const Constraints& constrained) {
  double largest = 0;
  for (Edge e : sm.edges())
    if (!constrained[e] && !sm.is_border(e)) largest = std::max(largest, turn(sm, e));
  return largest * 180 / std::numbers::pi;
}

using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<detail::CgalKernel, Primitive>>;

CgalPoint face_centroid(const SurfaceMesh& sm, Face f) {
  double x = 0, y = 0, z = 0;
  int n = 0;
  for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
    x += sm.point(v).x(), y += sm.point(v).y(), z += sm.point(v).z();
    ++n;
  }
  return CgalPoint(x / n, y / n, z / n);
}

using VertexFlags = SurfaceMesh::Property_map<SurfaceMesh::Vertex_index, bool>;

/// The feature maps of a surface copied from the input (mark_features' properties come along).
Constraints features_of(SurfaceMesh& m) { return m.property_map<Edge, bool>("e:feature").first; }
VertexFlags corners_of(SurfaceMesh& m) { return m.property_map<SurfaceMesh::Vertex_index, bool>("v:corner").first; }

/// CGAL's isotropic remeshing of the faces at the size, the mesh's feature lines and corners kept.
template <class Faces>
void isotropic(SurfaceMesh& m, const Faces& patch, double size, const RemeshOptions& o) {
  PMP::isotropic_remeshing(patch, size, m,
                           CGAL::parameters::number_of_iterations(static_cast<unsigned>(o.iterations))
                               .edge_is_constrained_map(features_of(m))
                               .vertex_is_constrained_map(corners_of(m))
                               .protect_constraints(false));
}

/// Lowers the input faces' sizes where the candidate mesh turns too much: an edge of length l
/// across which its panels turn by theta > max_turn asks for l x max_turn / theta on both panels
/// (the turn grows with the size at a given radius of curvature); each input face takes the size
/// of its nearest candidate panel; then the sizes are graded (a size grows by at most kGrading
/// times the distance), so that they change over bands some panels wide. Returns whether a size
/// fell. (Measured on the input's own edges instead, the normals' noise of an irregular
/// triangulation is as large as the curvature's turn.)
/// centroid: of each input face.
bool lower_sizes(const SurfaceMesh& input, const std::vector<CgalPoint>& centroid, SurfaceMesh& candidate,
                 double max_turn, std::vector<double>& size) {
  constexpr double kGrading = 0.5;
  const Constraints cc = features_of(candidate);
  std::vector<double> need(candidate.number_of_faces(), std::numeric_limits<double>::infinity());
  for (Edge e : candidate.edges()) {
    if (cc[e] || candidate.is_border(e)) continue;
    const double t = turn(candidate, e);
    if (t <= max_turn) continue;
    const auto h = candidate.halfedge(e);
    for (Face f : {candidate.face(h), candidate.face(candidate.opposite(h))})
      need[f.idx()] = std::min(need[f.idx()], PMP::edge_length(e, candidate) * max_turn / t);
  }
  Tree tree(faces(candidate).first, faces(candidate).second, candidate);
  tree.accelerate_distance_queries();
  bool lowered = false;
  for (Face f : input.faces()) {
    const double n = need[tree.closest_point_and_primitive(centroid[f.idx()]).second.idx()];
    if (n < 0.999 * size[f.idx()]) size[f.idx()] = n, lowered = true;
  }
  using Item = std::pair<double, Face>;  // Dijkstra from the smallest sizes outwards
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (Face f : input.faces()) queue.push({size[f.idx()], f});
  while (!queue.empty()) {
    const auto [s, f] = queue.top();
    queue.pop();
    if (s > size[f.idx()]) continue;
    for (auto h : CGAL::halfedges_around_face(input.halfedge(f), input)) {
      if (input.is_border(input.opposite(h))) continue;
      const Face g = input.face(input.opposite(h));
      const double sg = s + kGrading * std::sqrt(CGAL::squared_distance(centroid[f.idx()], centroid[g.idx()]));
      if (sg < size[g.idx()]) size[g.idx()] = sg, queue.push({sg, g});
    }
  }
  return lowered;
}

/// Where patches of different sizes meet, the remeshing can leave a vertex folded over (neighbouring
/// panels turning by more than `limit`): each such vertex (off the feature lines) is moved to the
/// input surface's point nearest the centroid of its neighbours, a few rounds.
void unfold(SurfaceMesh& sm, const Tree& input, double limit) {
  const Constraints constrained = features_of(sm);
  const VertexFlags corner = corners_of(sm);
  for (int round = 0; round < 5; ++round) {
    std::vector<SurfaceMesh::Vertex_index> folded;
    for (Edge e : sm.edges())
      if (!constrained[e] && !sm.is_border(e) && turn(sm, e) > limit)
        for (auto v : {sm.source(sm.halfedge(e)), sm.target(sm.halfedge(e))}) folded.push_back(v);
    if (folded.empty()) return;
    for (auto v : folded) {
      bool on_feature = corner[v];
      double x = 0, y = 0, z = 0;
      int n = 0;
      for (auto h : CGAL::halfedges_around_target(sm.halfedge(v), sm)) {
        on_feature = on_feature || constrained[sm.edge(h)] || sm.is_border(sm.edge(h));
        const CgalPoint& p = sm.point(sm.source(h));
        x += p.x(), y += p.y(), z += p.z(), ++n;
      }
      if (!on_feature) sm.point(v) = input.closest_point(CgalPoint(x / n, y / n, z / n));
    }
  }
}

/// The input remeshed in patches of one size each, target / 2^k (k <= 3) rounded down from the
/// faces' sizes, coarsest first: each patch is still input surface, so its new vertices are
/// projected onto the input; where a finer patch meets a coarser one already remeshed, the border
/// edges are split along the coarser panels (graded sizes keep that step small). Returns the number
/// of finer sizes used.
int remesh_in_patches(SurfaceMesh& m, const std::vector<double>& size, const RemeshOptions& o) {
  m.set_recycle_garbage(false);  // new faces get new indices and the property's default, -1: done
  auto todo = m.add_property_map<Face, int>("f:size_class", -1).first;
  for (Face f : m.faces()) {
    int k = 0;
    while (k < 3 && o.target_size / std::pow(2.0, k) > 1.0001 * size[f.idx()]) ++k;
    todo[f] = k;
  }
  int finer = 0;
  for (int k = 0; k <= 3; ++k) {
    std::vector<Face> patch;
    for (Face f : m.faces())
      if (todo[f] == k) patch.push_back(f), todo[f] = -1;
    if (patch.empty()) continue;
    isotropic(m, patch, o.target_size / std::pow(2.0, k), o);
    m.collect_garbage();  // (the remeshing of a patch expects a mesh without removed elements)
    finer += k > 0 ? 1 : 0;
  }
  m.remove_property_map(todo);
  m.collect_garbage();
  m.set_recycle_garbage(true);
  return finer;
}

/// RemeshOptions::max_turn_deg: sm, remeshed uniformly from the input, is the first candidate; then
/// up to three rounds of sizes lowered where the candidate turns too much and the input remeshed in
/// patches of those sizes (each round from the input), the folds of the patches' borders smoothed out.
void remesh_by_curvature(SurfaceMesh& sm, const SurfaceMesh& input, const RemeshOptions& o, RemeshResult& r) {
  const double max_turn = o.max_turn_deg * std::numbers::pi / 180;
  Tree tree(faces(input).first, faces(input).second, input);
  tree.accelerate_distance_queries();
  std::vector<CgalPoint> centroid(input.number_of_faces());
  for (Face f : input.faces()) centroid[f.idx()] = face_centroid(input, f);
  const SurfaceMesh uniform = sm;
  std::vector<double> size(input.number_of_faces(), o.target_size);
  for (int round = 0; round < 3 && lower_sizes(input, centroid, sm, max_turn, size); ++round) {
    sm = input;
    r.curvature_passes = remesh_in_patches(sm, size, o);
    unfold(sm, tree, 1.5 * max_turn);
  }
  // CGAL 5.5's remeshing of a face range meets inconsistent patch-border states in its edge
  // collapses (its debug assertions in next_on_patch_border fire; release builds do not check):
  // the result is checked here and the uniform mesh kept if it is not a valid surface.
  if (r.curvature_passes > 0 && (!CGAL::is_valid_polygon_mesh(sm) || PMP::does_self_intersect(sm))) {
    sm = uniform;
    r.curvature_passes = 0;
    r.warnings.push_back(fmt::format(
        "the curvature-adapted remeshing (max turn {:g} deg) gave an invalid or self-intersecting surface: the "
        "uniform mesh at {:g} m is kept",
        o.max_turn_deg, o.target_size));
  }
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
  if (!(omega_max > 0) || !(per_wavelength > 0))
    throw Error("remesh: the frequency and panels per wavelength must be > 0");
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
  const SurfaceMesh input = o.max_turn_deg > 0 ? sm : SurfaceMesh();  // what the curvature passes remesh
  isotropic(sm, faces(sm), o.target_size, o);
  sm.collect_garbage();
  if (o.max_turn_deg > 0) {
    remesh_by_curvature(sm, input, o, r);
    constrained = features_of(sm);  // sm may have been assigned a copy: its maps are new
    corner = corners_of(sm);
  }
  r.largest_turn_deg = largest_turn_deg(sm, constrained);
  sm.remove_property_map(constrained);
  sm.remove_property_map(corner);
  sm.collect_garbage();
  r.mesh = detail::to_mesh(sm);
  r.mesh.name = mesh.name;
  edge_statistics(r.mesh, r);
  return r;
}

}  // namespace seabem
