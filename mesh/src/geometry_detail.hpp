// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal helpers shared by split.cpp, quality.cpp and hydrostatics.cpp (not installed).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "seabem/mesh/mesh.hpp"

namespace seabem::detail {

/// Bounding-box diagonal of the vertices, m (1 for an empty mesh).
inline double bounding_diagonal(const Points& v) {
  if (v.rows() == 0) return 1.0;
  const Vec3 lo = v.colwise().minCoeff().transpose(), hi = v.colwise().maxCoeff().transpose();
  const double d = (hi - lo).norm();
  return d > 0 ? d : 1.0;
}

/// Representative vertex for each vertex: vertices closer than tol (m) share the lowest index of
/// their cluster. Sweep over vertices sorted by x.
inline std::vector<int> weld_map(const Points& v, double tol) {
  const int n = static_cast<int>(v.rows());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return v(a, 0) < v(b, 0); });
  std::vector<int> rep(static_cast<std::size_t>(n), -1);
  for (int a = 0; a < n; ++a) {
    const int i = order[static_cast<std::size_t>(a)];
    if (rep[static_cast<std::size_t>(i)] < 0) rep[static_cast<std::size_t>(i)] = i;
    const int r = rep[static_cast<std::size_t>(i)];
    for (int b = a + 1; b < n; ++b) {
      const int j = order[static_cast<std::size_t>(b)];
      if (v(j, 0) - v(i, 0) > tol) break;
      if (rep[static_cast<std::size_t>(j)] >= 0) continue;
      if ((v.row(j) - v.row(i)).norm() <= tol) rep[static_cast<std::size_t>(j)] = r;
    }
  }
  return rep;
}

/// Undirected edge usage over welded vertices.
struct EdgeUse {
  int a = 0, b = 0;       ///< Welded endpoints, a < b.
  int count = 0;          ///< Panels using the edge.
  int direction_sum = 0;  ///< +1 per panel traversing a->b, -1 per b->a (0 when consistent).
  int first_panel = -1;
  int last_panel = -1;  ///< the last panel using it (the other one of a shared edge)
};

inline std::vector<EdgeUse> edge_uses(const Mesh& m, const std::vector<int>& rep) {
  std::unordered_map<long long, std::size_t> index;
  std::vector<EdgeUse> edges;
  const long long nv = m.vertex_count() + 1;
  for (int i = 0; i < m.panel_count(); ++i) {
    const int k = m.vertex_count(i);
    for (int e = 0; e < k; ++e) {
      int a = rep[static_cast<std::size_t>(m.faces(i, e))];
      int b = rep[static_cast<std::size_t>(m.faces(i, (e + 1) % k))];
      if (a == b) continue;
      const int dir = a < b ? 1 : -1;
      if (a > b) std::swap(a, b);
      auto [it, inserted] = index.emplace(static_cast<long long>(a) * nv + b, edges.size());
      if (inserted) edges.push_back({a, b, 0, 0, i});
      EdgeUse& u = edges[it->second];
      ++u.count;
      u.direction_sum += dir;
      u.last_panel = i;
    }
  }
  return edges;
}

/// Fan triangles (v0, v_k, v_k+1) of panel i, calling f(a, b, c) with the vertex positions.
template <class F>
void for_each_triangle(const Mesh& m, int i, F&& f) {
  const int k = m.vertex_count(i);
  const Vec3 v0 = m.vertex(i, 0);
  for (int t = 1; t + 1 < k; ++t) f(v0, m.vertex(i, t), m.vertex(i, t + 1));
}

}  // namespace seabem::detail
