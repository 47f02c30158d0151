// SPDX-License-Identifier: GPL-3.0-or-later
// Waterline split (exact plane cut of every panel crossing z = z_cut) and connected components.
#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "geometry_detail.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"

namespace seabem {
namespace {

using Rational = CGAL::Exact_rational;

/// Point where segment a-b crosses z = c, computed in exact rational arithmetic and rounded once
/// per coordinate, so that the result does not depend on the order of a and b (the two panels
/// sharing an edge get bit-identical points even when their vertices are not shared); z = c exactly.
Vec3 exact_crossing(const Vec3& a, const Vec3& b, double c) {
  const Rational za(a.z()), zb(b.z()), zc(c);
  const Rational t = (zc - za) / (zb - za);
  Vec3 p;
  for (int d = 0; d < 2; ++d) {
    const Rational pa(a[d]), pb(b[d]);
    p[d] = CGAL::to_double(pa + t * (pb - pa));
  }
  p.z() = c;
  return p;
}

double polygon_area(const std::vector<Vec3>& p) {
  Vec3 s = Vec3::Zero();
  for (std::size_t k = 1; k + 1 < p.size(); ++k) s += (p[k] - p[0]).cross(p[k + 1] - p[0]);
  return 0.5 * s.norm();
}

/// Smallest (area / longest edge^2) over the sub-panels of a fan of quads starting at vertex s.
double fan_quality(const std::vector<Vec3>& p, std::size_t s) {
  const std::size_t n = p.size();
  double worst = 1e300;
  for (std::size_t k = 1; k + 1 < n; k += 2) {
    std::vector<Vec3> sub{p[s], p[(s + k) % n], p[(s + k + 1) % n]};
    if (k + 2 < n) sub.push_back(p[(s + k + 2) % n]);
    double longest = 0;
    for (std::size_t e = 0; e < sub.size(); ++e)
      longest = std::max(longest, (sub[(e + 1) % sub.size()] - sub[e]).squaredNorm());
    worst = std::min(worst, longest > 0 ? polygon_area(sub) / longest : 0.0);
  }
  return worst;
}

/// A polygon of more than four vertices (ids, positions p) as a fan of quads (and one triangle for
/// an odd count) from the vertex that gives the best-shaped pieces.
std::vector<std::vector<int>> fan_of_quads(const std::vector<int>& ids, const std::vector<Vec3>& p) {
  std::size_t best = 0;
  double best_q = -1;
  for (std::size_t s = 0; s < ids.size(); ++s) {
    const double q = fan_quality(p, s);
    if (q > best_q) best_q = q, best = s;
  }
  const std::size_t n = ids.size();
  std::vector<std::vector<int>> pieces;
  for (std::size_t k = 1; k + 1 < n; k += 2) {
    std::vector<int> sub{ids[best], ids[(best + k) % n], ids[(best + k + 1) % n]};
    if (k + 2 < n) sub.push_back(ids[(best + k + 2) % n]);
    pieces.push_back(std::move(sub));
  }
  return pieces;
}

/// The mesh of a vertex list and panel lists (faces with -1 in column 3 for triangles).
Mesh mesh_of(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& faces, std::vector<Zone> zones,
             const std::vector<int>& bodies) {
  Points v(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t k = 0; k < points.size(); ++k) v.row(static_cast<Eigen::Index>(k)) = points[k].transpose();
  Faces f(static_cast<Eigen::Index>(faces.size()), 4);
  Eigen::VectorXi b(static_cast<Eigen::Index>(faces.size()));
  for (std::size_t k = 0; k < faces.size(); ++k) {
    for (int col = 0; col < 4; ++col) f(static_cast<Eigen::Index>(k), col) = faces[k][static_cast<std::size_t>(col)];
    b(static_cast<Eigen::Index>(k)) = bodies[k];
  }
  return make_mesh(std::move(v), std::move(f), std::move(zones), std::move(b));
}

}  // namespace

SplitResult split_at_waterline(const Mesh& mesh, const SplitOptions& options) {
  const double c = options.z_cut;
  SplitResult out;
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(mesh.vertex_count()));
  for (int v = 0; v < mesh.vertex_count(); ++v) points.push_back(mesh.vertices.row(v).transpose());
  const double mean_area = mesh.panel_count() > 0 ? mesh.areas.mean() : 0.0;
  const double sliver = options.sliver_ratio * mean_area;

  std::map<std::pair<int, int>, int> crossing_of_edge;
  auto crossing = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    auto it = crossing_of_edge.find(key);
    if (it != crossing_of_edge.end()) return it->second;
    points.push_back(
        exact_crossing(points[static_cast<std::size_t>(key.first)], points[static_cast<std::size_t>(key.second)], c));
    const int id = static_cast<int>(points.size()) - 1;
    crossing_of_edge.emplace(key, id);
    return id;
  };

  std::vector<std::array<int, 4>> faces;
  std::vector<Zone> zones;
  std::vector<int> bodies;
  auto emit = [&](const std::vector<int>& f, Zone z, int body) {
    faces.push_back({f[0], f[1], f[2], f.size() == 4 ? f[3] : -1});
    zones.push_back(z);
    bodies.push_back(body);
  };

  // Re-panels a clipped polygon (ids) into a triangle, a quad or a fan of quads (+ one triangle).
  auto add_piece = [&](std::vector<int> ids, Zone zone, int body) {
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    while (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
    if (ids.size() < 3) return;
    std::vector<Vec3> p;
    for (int id : ids) p.push_back(points[static_cast<std::size_t>(id)]);
    if (polygon_area(p) < sliver || polygon_area(p) == 0.0) {
      ++out.slivers_dropped;
      return;
    }
    if (zone == Zone::NonDiffracting && !options.keep_above) return;
    if (ids.size() <= 4) {
      emit(ids, zone, body);
      ++out.pieces_added;
      return;
    }
    for (const std::vector<int>& sub : fan_of_quads(ids, p)) {
      emit(sub, zone, body);
      ++out.pieces_added;
    }
  };

  for (int i = 0; i < mesh.panel_count(); ++i) {
    const Zone zone_in = mesh.zones[static_cast<std::size_t>(i)];
    const int body = mesh.bodies(i);
    const int nv = mesh.vertex_count(i);
    std::vector<int> ids;
    for (int k = 0; k < nv; ++k) ids.push_back(mesh.faces(i, k));
    if (zone_in == Zone::Lid) {
      emit(ids, zone_in, body);
      continue;
    }
    // Exact classification: comparing doubles with c is exact.
    std::vector<int> side;
    bool below = false, above = false;
    for (int id : ids) {
      const double z = points[static_cast<std::size_t>(id)].z();
      side.push_back(z < c ? -1 : (z > c ? 1 : 0));
      below |= z < c;
      above |= z > c;
    }
    if (!above) {
      // Panels lying in the plane (a deck at the waterline) are dry: NonDiffracting.
      if (below)
        emit(ids, Zone::Diffracting, body);
      else if (options.keep_above)
        emit(ids, Zone::NonDiffracting, body);
      continue;
    }
    if (!below) {
      if (options.keep_above) emit(ids, Zone::NonDiffracting, body);
      continue;
    }
    // Sutherland-Hodgman against the two half-spaces, on the loop with the crossing points inserted.
    ++out.panels_split;
    std::vector<int> lower, upper;
    for (int k = 0; k < nv; ++k) {
      const int kn = (k + 1) % nv;
      const auto sk = static_cast<std::size_t>(k), skn = static_cast<std::size_t>(kn);
      if (side[sk] <= 0) lower.push_back(ids[sk]);
      if (side[sk] >= 0) upper.push_back(ids[sk]);
      if (side[sk] * side[skn] < 0) {
        const int x = crossing(ids[sk], ids[skn]);
        lower.push_back(x);
        upper.push_back(x);
      }
    }
    add_piece(lower, Zone::Diffracting, body);
    add_piece(upper, Zone::NonDiffracting, body);
  }

  out.mesh = mesh_of(points, faces, std::move(zones), bodies);
  out.mesh.symmetry = mesh.symmetry;
  out.mesh.name = mesh.name;
  if (out.slivers_dropped > 0)
    out.warnings.push_back(std::to_string(out.slivers_dropped) + " sliver pieces (area < " +
                           std::to_string(options.sliver_ratio) + " x mean panel area) dropped by the waterline split");
  return out;
}

Mesh wetted_part(const Mesh& mesh) {
  std::vector<int> keep = mesh.panels_in(Zone::Diffracting);
  const std::vector<int> lid = mesh.panels_in(Zone::Lid);
  keep.insert(keep.end(), lid.begin(), lid.end());
  std::sort(keep.begin(), keep.end());
  return subset(mesh, keep);
}

FreeSurfaceInfo classify_free_surface(Mesh& mesh, double tolerance) {
  FreeSurfaceInfo info;
  if (mesh.vertex_count() == 0) return info;
  const double tol = tolerance * detail::bounding_diagonal(mesh.vertices);
  for (int v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.vertices(v, 2) != 0 && std::abs(mesh.vertices(v, 2)) <= tol) {
      mesh.vertices(v, 2) = 0;
      ++info.snapped_vertices;
    }
  for (int f = 0; f < mesh.panel_count(); ++f) {
    if (mesh.zones[static_cast<std::size_t>(f)] != Zone::Diffracting) continue;
    bool flat = true;
    for (int k = 0; k < mesh.vertex_count(f) && flat; ++k) flat = mesh.vertex(f, k)(2) == 0;
    if (!flat) continue;
    mesh.zones[static_cast<std::size_t>(f)] = Zone::Lid;
    ++info.lid_panels;
    if (mesh.normal(f)(2) > 0) {  // the lid's normal points down, into the body's interior below it
      const bool tri = mesh.is_triangle(f);
      std::swap(mesh.faces(f, 1), mesh.faces(f, tri ? 2 : 3));
    }
  }
  if (info.snapped_vertices > 0 || info.lid_panels > 0) update_geometry(mesh);
  return info;
}

Eigen::VectorXi connected_components(const Mesh& mesh, double tolerance) {
  const std::vector<int> rep = detail::weld_map(mesh.vertices, tolerance * detail::bounding_diagonal(mesh.vertices));
  // Union-find over welded vertices.
  std::vector<int> parent(static_cast<std::size_t>(mesh.vertex_count()));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  };
  for (int i = 0; i < mesh.panel_count(); ++i) {
    const int r0 = find(rep[static_cast<std::size_t>(mesh.faces(i, 0))]);
    for (int k = 1; k < mesh.vertex_count(i); ++k) {
      const int rk = find(rep[static_cast<std::size_t>(mesh.faces(i, k))]);
      if (rk != r0) parent[static_cast<std::size_t>(rk)] = r0;
    }
  }
  Eigen::VectorXi labels(mesh.panel_count());
  std::map<int, int> label_of_root;
  for (int i = 0; i < mesh.panel_count(); ++i) {
    const int root = find(rep[static_cast<std::size_t>(mesh.faces(i, 0))]);
    auto [it, inserted] = label_of_root.emplace(root, static_cast<int>(label_of_root.size()));
    labels(i) = it->second;
  }
  return labels;
}

Mesh label_bodies(const Mesh& mesh, int* count) {
  Mesh out = mesh;
  // Hulls are the connected parts of the hull panels; an interior free-surface (lid) panel, which need
  // not share a vertex with its hull, takes the label of the nearest hull panel.
  std::vector<int> hull, lid;
  for (int f = 0; f < mesh.panel_count(); ++f)
    (mesh.zones[static_cast<std::size_t>(f)] == Zone::Lid ? lid : hull).push_back(f);
  out.bodies = Eigen::VectorXi::Zero(mesh.panel_count());
  if (!hull.empty()) {
    const Eigen::VectorXi labels = connected_components(subset(mesh, hull));
    for (std::size_t i = 0; i < hull.size(); ++i) out.bodies(hull[i]) = labels(static_cast<Eigen::Index>(i));
    for (int f : lid) {
      int best = hull.front();
      for (int h : hull)
        if ((mesh.centroid(h) - mesh.centroid(f)).head<2>().norm() <
            (mesh.centroid(best) - mesh.centroid(f)).head<2>().norm())
          best = h;
      out.bodies(f) = out.bodies(best);
    }
  }
  if (count) *count = out.panel_count() > 0 ? out.bodies.maxCoeff() + 1 : 0;
  return out;
}

}  // namespace seabem
