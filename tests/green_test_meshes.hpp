// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Small closed and open meshes for the Green-function tests (built here, no mesh I/O needed).
#include <array>
#include <cmath>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem::test {

/// Closed triangulated sphere of radius a centred at c: a cube with n x n cells per face projected
/// radially, each cell split into two (flat) triangles; normals outward.
inline Mesh triangulated_sphere(int n, double a, const Vec3& c = Vec3::Zero()) {
  std::vector<Vec3> verts;
  std::vector<std::array<int, 4>> faces;
  auto add = [&](const Vec3& p) {
    verts.push_back(c + a * p.normalized());
    return static_cast<int>(verts.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::vector<int> id((n + 1) * (n + 1));
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Vec3 p;
          p[axis] = sign;
          p[u] = -1.0 + 2.0 * i / n;
          p[v] = -1.0 + 2.0 * j / n;
          id[i * (n + 1) + j] = add(p);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          int a0 = id[i * (n + 1) + j], a1 = id[(i + 1) * (n + 1) + j], a2 = id[(i + 1) * (n + 1) + j + 1],
              a3 = id[i * (n + 1) + j + 1];
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
          if (sign < 0) std::swap(a1, a3);
          faces.push_back({a0, a1, a2, -1});
          faces.push_back({a0, a2, a3, -1});
        }
    }
  // Shared vertices are duplicated between cube faces; that does not matter for the integrals.
  Points P(static_cast<int>(verts.size()), 3);
  for (std::size_t i = 0; i < verts.size(); ++i) P.row(static_cast<int>(i)) = verts[i].transpose();
  Faces F(static_cast<int>(faces.size()), 4);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 4; ++k) F(static_cast<int>(i), k) = faces[i][static_cast<std::size_t>(k)];
  return make_mesh(std::move(P), std::move(F));
}

/// Flat rectangular grid of nx x ny quads on [x0, x0+lx] x [y0, y0+ly] at height z, normal +z.
inline Mesh flat_grid(int nx, int ny, double x0, double y0, double lx, double ly, double z) {
  Points P((nx + 1) * (ny + 1), 3);
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) P.row(i * (ny + 1) + j) << x0 + lx * i / nx, y0 + ly * j / ny, z;
  Faces F(nx * ny, 4);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      F.row(i * ny + j) << i * (ny + 1) + j, (i + 1) * (ny + 1) + j, (i + 1) * (ny + 1) + j + 1, i * (ny + 1) + j + 1;
  return make_mesh(std::move(P), std::move(F));
}

}  // namespace seabem::test
