// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh quality report: sizes, aspect ratios, orientation, holes, non-manifold edges, lambda/6.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "geometry_detail.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/mesh/geometry.hpp"

namespace seabem {
namespace {

struct Range {
  double min = 0, median = 0, max = 0;
};

Range range_of(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {v.front(), med, v.back()};
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

/// Panel counts per kind and zone, size and aspect-ratio ranges, degenerate panels.
void count_panels(const Mesh& m, QualityReport& r) {
  std::vector<double> sizes, aspects;
  const double mean_area = m.areas.mean();
  for (int i = 0; i < r.panels; ++i) {
    const int k = m.vertex_count(i);
    (k == 3 ? r.triangles : r.quads)++;
    switch (m.zones[static_cast<std::size_t>(i)]) {
      case Zone::Diffracting:
        ++r.diffracting;
        break;
      case Zone::NonDiffracting:
        ++r.non_diffracting;
        break;
      case Zone::Lid:
        ++r.lid;
        break;
    }
    sizes.push_back(m.sizes(i));
    if (m.areas(i) <= 1e-12 * mean_area || m.normal(i).squaredNorm() == 0.0) {
      ++r.degenerate;
      r.degenerate_panels.push_back(i);
      continue;
    }
    double longest = 0;
    for (int e = 0; e < k; ++e) longest = std::max(longest, (m.vertex(i, (e + 1) % k) - m.vertex(i, e)).squaredNorm());
    // Normalised so that a square (L^2 / A = 1) and an equilateral triangle (L^2 / A = 4 / sqrt 3) give 1.
    aspects.push_back(longest / m.areas(i) * (k == 3 ? std::sqrt(3.0) / 4.0 : 1.0));
  }
  const Range sr = range_of(sizes), ar = range_of(aspects);
  r.size_min = sr.min, r.size_median = sr.median, r.size_max = sr.max;
  r.aspect_min = ar.min, r.aspect_median = ar.median, r.aspect_max = ar.max;
  if (r.degenerate > 0) r.warnings.push_back(std::to_string(r.degenerate) + " degenerate (zero-area) panels");
}

/// Boundary, inconsistently oriented and non-manifold edges over the welded vertices (tol: the
/// welding distance, zw: the waterline).
void check_edges(const Mesh& m, const QualityOptions& o, double tol, QualityReport& r) {
  const double zw = o.z_waterline;
  const std::vector<int> rep = detail::weld_map(m.vertices, tol);
  std::vector<detail::EdgeUse> edges;
  // Lid panels are interior: leave them out of the edge topology of the hull.
  std::vector<int> hull;
  for (int i = 0; i < r.panels; ++i)
    if (m.zones[static_cast<std::size_t>(i)] != Zone::Lid) hull.push_back(i);
  if (static_cast<int>(hull.size()) == r.panels) {
    edges = detail::edge_uses(m, rep);
  } else {
    Mesh h = m;
    Faces f(static_cast<Eigen::Index>(hull.size()), 4);
    for (std::size_t k = 0; k < hull.size(); ++k) f.row(static_cast<Eigen::Index>(k)) = m.faces.row(hull[k]);
    h.faces = f;
    edges = detail::edge_uses(h, rep);
  }
  const auto panel_of = [&](const detail::EdgeUse& e, bool last = false) {
    return hull[static_cast<std::size_t>(last ? e.last_panel : e.first_panel)];
  };
  auto on_symmetry_plane = [&](const Vec3& p) {
    return (m.symmetry.xz && std::abs(p.y()) <= tol) || (m.symmetry.yz && std::abs(p.x()) <= tol);
  };
  for (const auto& e : edges) {
    if (e.count == 1) {
      ++r.boundary_edges;
      const Vec3 a = m.vertices.row(e.a).transpose(), b = m.vertices.row(e.b).transpose();
      const bool at_waterline = std::abs(a.z() - zw) <= tol && std::abs(b.z() - zw) <= tol;
      const bool on_symmetry = on_symmetry_plane(a) && on_symmetry_plane(b);
      if (!on_symmetry && (o.closed || !at_waterline)) {
        ++r.boundary_edges_off_waterline;
        r.open_edge_panels.push_back(panel_of(e));
      }
    } else if (e.count == 2) {
      if (e.direction_sum != 0) {
        ++r.inconsistent_edges;
        r.inconsistent_edge_panels.push_back(panel_of(e));
        r.inconsistent_edge_panels.push_back(panel_of(e, true));
      }
    } else {
      ++r.non_manifold_edges;
      r.non_manifold_edge_panels.push_back(panel_of(e));
    }
  }
  for (auto* panels : {&r.open_edge_panels, &r.inconsistent_edge_panels, &r.non_manifold_edge_panels}) {
    std::sort(panels->begin(), panels->end());
    panels->erase(std::unique(panels->begin(), panels->end()), panels->end());
  }
  if (r.non_manifold_edges > 0)
    r.errors.push_back(std::to_string(r.non_manifold_edges) + " non-manifold edges (shared by more than two panels)");
  if (r.boundary_edges_off_waterline > 0) {
    const std::string what =
        std::to_string(r.boundary_edges_off_waterline) +
        (o.closed ? " boundary edges: the closed hull has holes"
                  : " boundary edges away from the waterline z = " + num(zw) + ": the wetted surface has holes");
    (o.closed ? r.errors : r.warnings).push_back(what);
  }
}

/// Panels per wavelength at omega_max, deep water.
void check_wavelength(const Mesh& m, const QualityOptions& o, QualityReport& r) {
  if (!(o.omega_max > 0)) return;
  r.wavelength = 2 * std::numbers::pi / wave_number(o.omega_max, o.g, std::numeric_limits<double>::infinity());
  const double limit = r.wavelength / o.panels_per_wavelength;
  double largest = 0;
  for (int i = 0; i < r.panels; ++i) {
    if (m.zones[static_cast<std::size_t>(i)] != Zone::Diffracting) continue;
    largest = std::max(largest, m.sizes(i));
    if (m.sizes(i) > limit) ++r.panels_too_large;
  }
  if (r.panels_too_large > 0)
    r.warnings.push_back(std::to_string(r.panels_too_large) + " panels exceed lambda/" + num(o.panels_per_wavelength) +
                         " = " + num(limit) + " m at omega = " + num(o.omega_max) + " rad/s (largest " + num(largest) +
                         " m)");
}

}  // namespace

QualityReport check_quality(const Mesh& m, const QualityOptions& o) {
  QualityReport r;
  r.panels = m.panel_count();
  if (r.panels == 0) {
    r.orientation = Orientation::Empty;
    r.errors.push_back("the mesh has no panels");
    return r;
  }
  const double diag = detail::bounding_diagonal(m.vertices);
  const double tol = o.tolerance * diag;
  const double zw = o.z_waterline;

  count_panels(m, r);

  // Signed volume, z-form: exact for a closed surface and for one open on z = z_w (the lid there
  // has (z - z_w) n_z = 0). Normals out of the body: V = int (z - z_w) n_z dS.
  double vol = 0;
  for (int i = 0; i < r.panels; ++i)
    if (m.zones[static_cast<std::size_t>(i)] != Zone::Lid)
      vol += (m.centroids(i, 2) - zw) * m.normals(i, 2) * m.areas(i);
  r.signed_volume = vol;

  check_edges(m, o, tol, r);

  // Orientation: mixed if any shared edge is traversed the same way by both of its panels;
  // otherwise inverted when the signed volume is negative.
  if (r.inconsistent_edges > 0) {
    r.orientation = Orientation::Mixed;
    r.errors.push_back("mixed panel orientation: " + std::to_string(r.inconsistent_edges) +
                       " shared edges are traversed in the same direction by both panels");
  } else {
    r.orientation = vol < 0 ? Orientation::Inverted : Orientation::Outward;
    if (vol < 0) r.errors.push_back("all normals point into the body (signed volume " + num(vol) + " m^3)");
  }

  // Diffracting panels above the waterline.
  for (int i = 0; i < r.panels; ++i) {
    if (m.zones[static_cast<std::size_t>(i)] != Zone::Diffracting) continue;
    for (int k = 0; k < m.vertex_count(i); ++k)
      if (m.vertex(i, k).z() > zw + tol) {
        ++r.diffracting_above_waterline;
        break;
      }
  }
  if (r.diffracting_above_waterline > 0)
    r.warnings.push_back(std::to_string(r.diffracting_above_waterline) +
                         " diffracting panels reach above the waterline (split the mesh at z = 0)");

  check_wavelength(m, o, r);
  return r;
}

std::vector<std::string> describe(const QualityReport& r) {
  std::vector<std::string> out;
  out.push_back("panels: " + std::to_string(r.panels) + " (" + std::to_string(r.quads) + " quads, " +
                std::to_string(r.triangles) + " triangles); diffracting " + std::to_string(r.diffracting) +
                ", non-diffracting " + std::to_string(r.non_diffracting) + ", lid " + std::to_string(r.lid));
  out.push_back("panel size min/median/max: " + num(r.size_min) + " / " + num(r.size_median) + " / " + num(r.size_max) +
                " m; aspect ratio min/median/max: " + num(r.aspect_min) + " / " + num(r.aspect_median) + " / " +
                num(r.aspect_max));
  static const char* names[] = {"outward", "inverted", "mixed", "empty"};
  out.push_back(std::string("orientation: ") + names[static_cast<int>(r.orientation)] + " (signed volume " +
                num(r.signed_volume) + " m^3); boundary edges " + std::to_string(r.boundary_edges) + " (" +
                std::to_string(r.boundary_edges_off_waterline) + " off the waterline), non-manifold edges " +
                std::to_string(r.non_manifold_edges));
  if (r.wavelength > 0)
    out.push_back("wavelength at omega_max: " + num(r.wavelength) +
                  " m; panels too large: " + std::to_string(r.panels_too_large));
  for (const auto& w : r.warnings) out.push_back("warning: " + w);
  for (const auto& e : r.errors) out.push_back("error: " + e);
  return out;
}

CheckedMesh check_and_orient(const Mesh& mesh, const QualityOptions& options) {
  QualityReport first = check_quality(mesh, options);
  if (first.orientation != Orientation::Inverted) return {mesh, first};
  CheckedMesh out{flipped(mesh), {}};
  out.report = check_quality(out.mesh, options);
  out.report.warnings.insert(out.report.warnings.begin(),
                             "all normals pointed into the body: every panel was flipped (signed volume " +
                                 num(first.signed_volume) + " -> " + num(out.report.signed_volume) + " m^3)");
  return out;
}

}  // namespace seabem
