// SPDX-License-Identifier: GPL-3.0-or-later
// Interior free-surface lid for irregular-frequency removal (extended boundary integral
// equation; as Capytaine 2.x "lid_mesh": lid panels join the source panels with zero normal
// velocity). The lid is meshed from each closed waterline loop of the hull: a loop elongated along x
// (twice as long as broad: barges, demihulls, slender hulls) by stations along x, each cut across into
// cells (panels of about the requested size, the pointed ends left open); a rounder loop by a polar quad
// mesher about its centroid (the loop must be star-shaped about it: true for the convex waterplanes of
// the hemisphere and the cylinder). Rings would over-refine an elongated waterplane (a 1320-panel
// catamaran got a 2420-panel lid).
#include <array>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numbers>

#include "seabem/error.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::solver {

std::vector<std::vector<Vec3>> waterline_loops(const Mesh& hull) {
  std::vector<std::vector<Vec3>> loops;
  const int n = hull.panel_count();
  if (n == 0) return loops;
  const Vec3 lo = hull.vertices.colwise().minCoeff().transpose(), hi = hull.vertices.colwise().maxCoeff().transpose();
  const double L = std::max((hi - lo).norm(), 1e-300);
  const double ztol = 1e-6 * L, q = 1e-6 * L;
  // Waterline edges (both ends on z = 0), keyed by quantised (x, y) to chain them into loops.
  using Key = std::array<std::int64_t, 2>;
  auto key = [&](const Vec3& v) { return Key{std::llround(v(0) / q), std::llround(v(1) / q)}; };
  std::map<Key, std::pair<Key, Vec3>> next;  // start -> (end, start point)
  for (int i = 0; i < n; ++i) {
    const int nv = hull.vertex_count(i);
    for (int e = 0; e < nv; ++e) {
      const Vec3 a = hull.vertex(i, e), b = hull.vertex(i, (e + 1) % nv);
      if (std::abs(a(2)) > ztol || std::abs(b(2)) > ztol) continue;
      if (key(a) == key(b)) continue;
      next[key(a)] = {key(b), a};
    }
  }
  while (!next.empty()) {
    std::vector<Vec3> loop;
    Key start = next.begin()->first, cur = start;
    bool closed = false;
    const std::size_t edges_left = next.size();
    for (std::size_t guard = 0; guard <= edges_left; ++guard) {
      auto it = next.find(cur);
      if (it == next.end()) break;
      loop.push_back(it->second.second);
      const Key nk = it->second.first;
      next.erase(it);
      cur = nk;
      if (cur == start) {
        closed = true;
        break;
      }
    }
    if (closed && loop.size() >= 3) loops.push_back(std::move(loop));  // open waterline (a half mesh): none
  }
  return loops;
}

namespace {

struct Extent {
  double x0, x1, y0, y1;
};
/// The bounding box of a waterline loop in the horizontal plane.
Extent loop_extent(const std::vector<Vec3>& loop) {
  Extent e{loop[0](0), loop[0](0), loop[0](1), loop[0](1)};
  for (const Vec3& p : loop) {
    e.x0 = std::min(e.x0, p(0)), e.x1 = std::max(e.x1, p(0));
    e.y0 = std::min(e.y0, p(1)), e.y1 = std::max(e.y1, p(1));
  }
  return e;
}

}  // namespace

double first_irregular_frequency(const Mesh& hull, double g) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& loop : waterline_loops(hull)) {
    const auto [x0, x1, y0, y1] = loop_extent(loop);
    // Draft under this waterplane: the deepest vertex of the panels whose centroid lies inside
    // the loop's bounding box.
    double T = 0;
    for (int f = 0; f < hull.panel_count(); ++f) {
      const Vec3 c = hull.centroid(f);
      if (c(0) < x0 || c(0) > x1 || c(1) < y0 || c(1) > y1) continue;
      for (int v = 0; v < hull.vertex_count(f); ++v) T = std::max(T, -hull.vertex(f, v)(2));
    }
    const double Lw = x1 - x0, Bw = y1 - y0;
    if (!(Lw > 0 && Bw > 0 && T > 0)) continue;
    const double k = std::numbers::pi * std::sqrt(1.0 / (Lw * Lw) + 1.0 / (Bw * Bw));
    lowest = std::min(lowest, std::sqrt(g * k / std::tanh(k * T)));
  }
  return lowest;
}

namespace {

using VertexAdder = std::function<int(const Vec3&)>;

/// The y-extent of the loop polygon on the line x = const (lowest and highest edge crossing);
/// false where the line misses it.
bool section_at(const std::vector<Vec3>& loop, double x, double& ylo, double& yhi) {
  bool hit = false;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[(i + 1) % loop.size()];
    if ((a(0) - x) * (b(0) - x) > 0 || a(0) == b(0)) continue;
    const double y = a(1) + (x - a(0)) / (b(0) - a(0)) * (b(1) - a(1));
    ylo = hit ? std::min(ylo, y) : y;
    yhi = hit ? std::max(yhi, y) : y;
    hit = true;
  }
  return hit;
}

/// Lid of a loop elongated along x (length at least twice the breadth, e.g. a demihull or a barge):
/// stations about panel_size apart along x, each station's y-extent (pulled back from the waterline
/// by `inset` panel sizes) cut into the same number of cells, quads between neighbouring stations.
/// False when fewer than two stations remain (the caller then meshes it by rings).
bool ladder_lid(const std::vector<Vec3>& loop, double x0, double x1, double breadth, double z, double ps, double inset,
                const VertexAdder& add, std::vector<std::array<int, 4>>& faces) {
  const double gap = inset * ps, a = x0 + gap, b = x1 - gap;
  const int nx = std::max(1, static_cast<int>(std::lround((b - a) / ps)));
  const int ny = std::max(1, static_cast<int>(std::lround((breadth - 2 * gap) / ps)));
  std::vector<std::vector<int>> stations;
  for (int i = 0; i <= nx; ++i) {
    const double x = a + (b - a) * i / nx;
    double lo = 0, hi = 0;
    if (!section_at(loop, x, lo, hi) || hi - lo - 2 * gap < 0.25 * ps) continue;  // the pointed ends stay open
    std::vector<int> row;
    for (int j = 0; j <= ny; ++j) row.push_back(add(Vec3(x, lo + gap + (hi - lo - 2 * gap) * j / ny, z)));
    stations.push_back(std::move(row));
  }
  if (stations.size() < 2) return false;
  for (std::size_t i = 0; i + 1 < stations.size(); ++i)
    for (int j = 0; j < ny; ++j)
      faces.push_back({stations[i][static_cast<std::size_t>(j)], stations[i + 1][static_cast<std::size_t>(j)],
                       stations[i + 1][static_cast<std::size_t>(j) + 1], stations[i][static_cast<std::size_t>(j) + 1]});
  return true;
}

/// Mean size of the hull panels touching the waterline (the lid's rim couples with them), else of all.
double waterline_panel_size(const Mesh& hull) {
  const double ztol = 1e-6 * std::max(1.0, hull.sizes.maxCoeff());
  double sum = 0;
  int n = 0;
  for (int f = 0; f < hull.panel_count(); ++f) {
    double top = -std::numeric_limits<double>::infinity();
    for (int v = 0; v < hull.vertex_count(f); ++v) top = std::max(top, hull.vertex(f, v)(2));
    if (top < -ztol) continue;
    sum += hull.sizes(f);
    ++n;
  }
  return n > 0 ? sum / n : hull.sizes.mean();
}

}  // namespace

Mesh make_lid(const Mesh& hull, double z_lid, double panel_size, double inset) {
  SEABEM_REQUIRE(z_lid <= 0, "make_lid: the lid must lie at or below the free surface");
  if (hull.panel_count() == 0) return Mesh{};
  if (panel_size <= 0) panel_size = waterline_panel_size(hull);
  std::vector<std::array<int, 4>> faces;
  std::vector<Vec3> vlist;
  const VertexAdder add_vertex = [&](const Vec3& v) {
    vlist.push_back(v);
    return static_cast<int>(vlist.size()) - 1;
  };
  for (const auto& loop : waterline_loops(hull)) {
    const auto [x0, x1, y0, y1] = loop_extent(loop);
    if (x1 - x0 >= 2 * (y1 - y0) && ladder_lid(loop, x0, x1, y1 - y0, z_lid, panel_size, inset, add_vertex, faces))
      continue;
    // Rounder waterplanes: rings about the centroid (shoelace) with the ring count from the mean radius.
    double area2 = 0, cx = 0, cy = 0;
    const std::size_t m = loop.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3& a = loop[i];
      const Vec3& b = loop[(i + 1) % m];
      const double cr = a(0) * b(1) - b(0) * a(1);
      area2 += cr;
      cx += (a(0) + b(0)) * cr;
      cy += (a(1) + b(1)) * cr;
    }
    if (std::abs(area2) < 1e-300) continue;
    const Vec3 c(cx / (3.0 * area2), cy / (3.0 * area2), z_lid);
    double mean_r = 0;
    for (const auto& p : loop) mean_r += std::hypot(p(0) - c(0), p(1) - c(1));
    mean_r /= static_cast<double>(m);
    const int rings = std::max(1, static_cast<int>(std::lround(mean_r / panel_size)));
    // 4. Rings of points c + (r / rings) (p_i - c), r = 1..rings; triangles at the centre.
    const int ic = add_vertex(c);
    std::vector<std::vector<int>> ring(static_cast<std::size_t>(rings) + 1);
    for (int r = 1; r <= rings; ++r) {
      const double t = static_cast<double>(r) / rings;
      for (const auto& p : loop) {
        // Pulled back from the waterline by `inset` panel sizes (capped at half the radius).
        const Vec3 d = Vec3(p(0), p(1), z_lid) - c;
        const double len = d.norm();
        const double shrink = len > 0 ? std::max(0.5, 1.0 - inset * panel_size / len) : 1.0;
        Vec3 v = c + t * shrink * d;
        v(2) = z_lid;
        ring[static_cast<std::size_t>(r)].push_back(add_vertex(v));
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t j = (i + 1) % m;
      faces.push_back({ic, ring[1][i], ring[1][j], -1});
      for (int r = 1; r < rings; ++r) {
        const auto& a = ring[static_cast<std::size_t>(r)];
        const auto& b = ring[static_cast<std::size_t>(r) + 1];
        faces.push_back({a[i], b[i], b[j], a[j]});
      }
    }
  }
  if (faces.empty()) return Mesh{};
  Points verts(static_cast<Eigen::Index>(vlist.size()), 3);
  for (std::size_t i = 0; i < vlist.size(); ++i) verts.row(static_cast<Eigen::Index>(i)) = vlist[i].transpose();
  Faces f(static_cast<Eigen::Index>(faces.size()), 4);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 4; ++k) f(static_cast<Eigen::Index>(i), k) = faces[i][static_cast<std::size_t>(k)];
  // Orientation: normal -z (pointing into the body's interior below the lid, as Capytaine's lid).
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const bool tri = f(i, 3) < 0;
    const Vec3 v0 = verts.row(f(i, 0)).transpose(), v1 = verts.row(f(i, 1)).transpose(),
               v2 = verts.row(f(i, 2)).transpose();
    const Vec3 nrm =
        tri ? Vec3((v1 - v0).cross(v2 - v0)) : Vec3((v2 - v0).cross(Vec3(verts.row(f(i, 3)).transpose()) - v1));
    if (nrm(2) > 0) {
      if (tri)
        std::swap(f(i, 1), f(i, 2));
      else
        std::swap(f(i, 1), f(i, 3));
    }
  }
  std::vector<Zone> zones(static_cast<std::size_t>(f.rows()), Zone::Lid);
  Mesh lid = make_mesh(std::move(verts), std::move(f), std::move(zones));
  lid.name = hull.name + "_lid";
  return lid;
}

}  // namespace seabem::solver
