// SPDX-License-Identifier: GPL-3.0-or-later
// Transverse sections of a mesh (sections.hpp).
#include "seabem/mesh/sections.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry_detail.hpp"
#include "seabem/error.hpp"

namespace seabem {
namespace {

using Point2 = Eigen::Vector2d;

/// The piece of triangle (a, b, c) in the plane x = x0, if it crosses it (a segment).
bool triangle_cut(const Vec3& a, const Vec3& b, const Vec3& c, double x0, Point2& p, Point2& q) {
  const Vec3 v[3] = {a, b, c};
  Point2 found[2];
  int n = 0;
  for (int k = 0; k < 3 && n < 2; ++k) {
    const Vec3& s = v[k];
    const Vec3& t = v[(k + 1) % 3];
    const double ds = s.x() - x0, dt = t.x() - x0;
    if ((ds < 0) == (dt < 0)) continue;  // stations are never at a vertex: no zero to treat
    const double f = ds / (ds - dt);
    const Vec3 x = s + f * (t - s);
    found[n++] = Point2(x.y(), x.z());
  }
  if (n < 2) return false;
  p = found[0], q = found[1];
  return true;
}

/// Chains segments into polylines by matching ends within tol.
std::vector<std::vector<Point2>> chain(std::vector<std::pair<Point2, Point2>> pieces, double tol) {
  std::vector<std::vector<Point2>> out;
  while (!pieces.empty()) {
    std::vector<Point2> line{pieces.back().first, pieces.back().second};
    pieces.pop_back();
    for (bool grown = true; grown;) {
      grown = false;
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        const auto [p, q] = pieces[k];
        if ((p - line.back()).norm() < tol)
          line.push_back(q);
        else if ((q - line.back()).norm() < tol)
          line.push_back(p);
        else if ((p - line.front()).norm() < tol)
          line.insert(line.begin(), q);
        else if ((q - line.front()).norm() < tol)
          line.insert(line.begin(), p);
        else
          continue;
        pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(k));
        grown = true;
        break;
      }
    }
    // Points closer than tol (a piece of a triangle cut near its vertex) are one.
    std::vector<Point2> kept{line.front()};
    for (const Point2& p : line)
      if ((p - kept.back()).norm() >= tol) kept.push_back(p);
    line = std::move(kept);
    // A spike, out and back along itself (a fin of zero width, from degenerate panels at a hull's
    // ends), has no area and is no part of a contour: removed (a line that is only one, dropped).
    for (std::size_t i = 1; i + 1 < line.size();) {
      if ((line[i - 1] - line[i + 1]).norm() < tol) {
        line.erase(line.begin() + static_cast<std::ptrdiff_t>(i), line.begin() + static_cast<std::ptrdiff_t>(i + 2));
        i = std::max<std::size_t>(i - 1, 1);
      } else {
        ++i;
      }
    }
    if (line.size() < 2) continue;  // a piece shorter than tol
    if (line.front().x() < line.back().x()) std::reverse(line.begin(), line.end());
    out.push_back(std::move(line));
  }
  return out;
}

/// The cut at x of the panels whose zone `keep` accepts.
template <class Keep>
std::vector<std::vector<Point2>> cut_panels_at_x(const Mesh& mesh, double x, Keep keep) {
  std::vector<std::pair<Point2, Point2>> pieces;
  for (int i = 0; i < mesh.panel_count(); ++i) {
    if (!keep(mesh.zones[static_cast<std::size_t>(i)])) continue;
    detail::for_each_triangle(mesh, i, [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      Point2 p, q;
      if (triangle_cut(a, b, c, x, p, q) && (p - q).norm() > 0) pieces.emplace_back(p, q);
    });
  }
  const double tol = 1e-9 * detail::bounding_diagonal(mesh.vertices);
  return chain(std::move(pieces), tol);
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> cut_at_x(const Mesh& mesh, double x) {
  return cut_panels_at_x(mesh, x, [](Zone z) { return z == Zone::Diffracting; });
}

std::vector<std::vector<Eigen::Vector2d>> cut_hull_at_x(const Mesh& mesh, double x) {
  return cut_panels_at_x(mesh, x, [](Zone z) { return z != Zone::Lid; });
}

namespace {

/// The distinct x of the vertices of the panels whose zone `keep` accepts.
template <class Keep>
std::vector<double> vertex_stations(const Mesh& mesh, Keep keep, const char* panels) {
  std::vector<double> xs;
  for (int i = 0; i < mesh.panel_count(); ++i) {
    if (!keep(mesh.zones[static_cast<std::size_t>(i)])) continue;
    for (int k = 0; k < mesh.vertex_count(i); ++k) xs.push_back(mesh.vertex(i, k).x());
  }
  SEABEM_REQUIRE(!xs.empty(), std::string("sections: the mesh has no ") + panels);
  std::sort(xs.begin(), xs.end());
  const double tol = 1e-9 * detail::bounding_diagonal(mesh.vertices);
  std::vector<double> out{xs.front()};
  for (double x : xs)
    if (x - out.back() > tol) out.push_back(x);
  return out;
}

}  // namespace

std::vector<double> section_stations(const Mesh& mesh) {
  return vertex_stations(
      mesh, [](Zone z) { return z == Zone::Diffracting; }, "diffracting panels");
}

std::vector<double> hull_section_stations(const Mesh& mesh) {
  return vertex_stations(
      mesh, [](Zone z) { return z != Zone::Lid; }, "hull panels");
}

}  // namespace seabem
