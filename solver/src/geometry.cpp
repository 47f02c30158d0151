// SPDX-License-Identifier: GPL-3.0-or-later
// The problem geometry prepared once: symmetry (declared, detected, allowed), lids, the solved
// half/quarter mesh, its mirror images, the full hull and its generalised normals.
#include <Eigen/Geometry>

#include <cmath>

#include "seabem/error.hpp"
#include "solver_detail.hpp"

namespace seabem::solver::detail {
namespace {

/// The panels of a mesh in one zone, as a mesh (empty mesh if none).
Mesh zone_panels(const Mesh& m, Zone z) { return subset(m, m.panels_in(z)); }

Mesh concat_keep(const Mesh& a, const Mesh& b) {
  if (a.panel_count() == 0) return b;
  if (b.panel_count() == 0) return a;
  Mesh out = concatenate(a, b);
  out.bodies << a.bodies, b.bodies;
  return out;
}

/// Every body's full mesh (hull + lid, symmetry expanded, non-diffracting panels dropped).
std::vector<Mesh> full_body_meshes(const std::vector<RigidBody>& bodies, const SolverSettings& settings,
                                   Symmetry declared) {
  std::vector<Mesh> out;
  for (const auto& b : bodies) {
    Mesh m = b.mesh;
    std::vector<int> keep;
    for (int i = 0; i < m.panel_count(); ++i)
      if (m.zones[static_cast<std::size_t>(i)] != Zone::NonDiffracting && m.areas(i) > 0) keep.push_back(i);
    m = subset(m, keep);
    m.symmetry = declared;
    Mesh full = (declared.xz || declared.yz) ? expand_symmetry(m) : m;
    if (settings.lid && full.panels_in(Zone::Lid).empty()) {
      Mesh lid =
          make_lid(zone_panels(full, Zone::Diffracting), settings.lid_z, settings.lid_panel_size, settings.lid_inset);
      if (lid.panel_count() > 0) full = concat_keep(full, lid);
    }
    full.bodies.setZero();
    out.push_back(std::move(full));
  }
  return out;
}

/// Declared planes are kept only if every full body (with its lid) really maps onto itself: a
/// generated lid panel straddling a plane, for instance, switches that plane off.
Symmetry usable_symmetry(const std::vector<Mesh>& full_bodies, const SolverSettings& settings, Symmetry declared) {
  Symmetry s{};
  if (!settings.use_symmetry) return s;
  if (declared.xz || declared.yz)
    s = declared;
  else if (settings.detect_symmetry)
    s = {true, true};
  for (const auto& f : full_bodies) {
    if (!s.xz && !s.yz) break;
    const Symmetry d = detect_symmetry(f, settings.symmetry_tolerance);
    s.xz = s.xz && d.xz;
    s.yz = s.yz && d.yz;
  }
  s.xz = s.xz && settings.allowed_planes.xz;
  s.yz = s.yz && settings.allowed_planes.yz;
  return s;
}

/// Solved panels: the hull halves of every body, then the lid halves.
void solved_panels(const std::vector<Mesh>& full_bodies, Geometry& g) {
  Mesh hull_part, lid_part;
  std::vector<int> hull_b, lid_b;
  const bool half = g.symmetry.xz || g.symmetry.yz;
  for (std::size_t b = 0; b < full_bodies.size(); ++b) {
    Mesh h = half ? half_mesh(full_bodies[b], g.symmetry) : full_bodies[b];
    Mesh hh = zone_panels(h, Zone::Diffracting), hl = zone_panels(h, Zone::Lid);
    hull_part = concat_keep(hull_part, hh);
    lid_part = concat_keep(lid_part, hl);
    hull_b.insert(hull_b.end(), static_cast<std::size_t>(hh.panel_count()), static_cast<int>(b));
    lid_b.insert(lid_b.end(), static_cast<std::size_t>(hl.panel_count()), static_cast<int>(b));
  }
  SEABEM_REQUIRE(hull_part.panel_count() > 0, "solver: no wetted (diffracting) panel");
  g.solved = concat_keep(hull_part, lid_part);
  g.solved.symmetry = {};
  g.solved_hull = hull_part.panel_count();
  hull_b.insert(hull_b.end(), lid_b.begin(), lid_b.end());
  g.solved_body = Eigen::Map<const Eigen::VectorXi>(hull_b.data(), static_cast<Eigen::Index>(hull_b.size()));
  g.solved.bodies = g.solved_body;
}

/// Jump coefficient: 1/2, or 1 for a lid panel on z = 0 (its free-surface image coincides with it
/// and doubles the jump; as Capytaine's libDelhommeau add_diagonal_term).
void jump_coefficients(Geometry& g) {
  const int ns = g.solved.panel_count();
  g.jump = Eigen::VectorXd::Constant(ns, 0.5);
  g.surface_lid.clear();
  for (int i = g.solved_hull; i < ns; ++i)
    if (std::abs(g.solved.centroids(i, 2)) < 1e-8) {
      g.jump(i) = 1.0;
      g.surface_lid.push_back(i);
    }
}

/// The full hull (every image of the solved hull panels) and its generalised normals.
void full_hull(const std::vector<RigidBody>& bodies, Geometry& g) {
  const int m = g.classes(), nh = g.solved_hull, nf = m * nh;
  std::vector<int> hull_idx(static_cast<std::size_t>(nh));
  for (int i = 0; i < nh; ++i) hull_idx[static_cast<std::size_t>(i)] = i;
  g.hull = Mesh{};
  for (int k = 0; k < m; ++k)
    g.hull = concat_keep(g.hull, subset(g.image_meshes[static_cast<std::size_t>(k)], hull_idx));
  g.hull_body.resize(nf);
  for (int k = 0; k < m; ++k) g.hull_body.segment(k * nh, nh) = g.solved_body.head(nh);
  g.hull.bodies = g.hull_body;
  g.hull.name = bodies.size() == 1 ? bodies.front().mesh.name : std::string("bodies");
  g.normals6 = Eigen::MatrixXd::Zero(nf, g.dofs);
  for (int f = 0; f < nf; ++f) {
    const int b = g.hull_body(f);
    const Vec3 n = g.hull.normal(f);
    const Vec3 rn = (g.hull.centroid(f) - bodies[static_cast<std::size_t>(b)].reference_point).cross(n);
    for (int c = 0; c < 3; ++c) {
      g.normals6(f, 6 * b + c) = n(c);
      g.normals6(f, 6 * b + 3 + c) = rn(c);
    }
  }
}

}  // namespace

Geometry prepare_geometry(const std::vector<RigidBody>& bodies, const SolverSettings& settings) {
  SEABEM_REQUIRE(!bodies.empty(), "solver: no body");
  const Symmetry declared = bodies.front().mesh.symmetry;
  for (const auto& b : bodies)
    SEABEM_REQUIRE(b.mesh.symmetry == declared, "solver: bodies declare different symmetries");
  Geometry g;
  g.dofs = 6 * static_cast<int>(bodies.size());
  const std::vector<Mesh> full_bodies = full_body_meshes(bodies, settings, declared);
  g.symmetry = usable_symmetry(full_bodies, settings, declared);
  g.images = {Image{}};
  if (g.symmetry.xz) g.images.push_back({true, false});
  if (g.symmetry.yz) g.images.push_back({false, true});
  if (g.symmetry.xz && g.symmetry.yz) g.images.push_back({true, true});
  solved_panels(full_bodies, g);
  for (const auto& im : g.images)
    g.image_meshes.push_back(im.flip_y || im.flip_x ? reflected(g.solved, im.flip_y, im.flip_x) : g.solved);
  jump_coefficients(g);
  full_hull(bodies, g);
  return g;
}

}  // namespace seabem::solver::detail
