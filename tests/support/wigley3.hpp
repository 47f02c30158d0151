// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The Wigley III hull of Journee (1992, Delft report 909) as a wetted-surface mesh:
/// y = +-(B/2)(1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2), xi = 2x/L, zeta = z/d, L 3 m, B 0.3 m, d 0.1875 m;
/// nx x nz quads per side, cosine spacing along x, normals out of the hull.
#include <cmath>
#include <numbers>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem::test {

inline Mesh wigley3_mesh(int nx, int nz) {
  const double L = 3.0, B = 0.3, d = 0.1875;
  const auto y = [&](double x, double z) {
    const double xi = 2 * x / L, ze = z / d;
    return 0.5 * B * (1 - ze * ze) * (1 - xi * xi) * (1 + 0.2 * xi * xi);
  };
  Points v(2 * nx * nz * 4, 3);
  Faces f(2 * nx * nz, 4);
  int n = 0;
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k) {
        const double x0 = -0.5 * L * std::cos(std::numbers::pi * i / nx),
                     x1 = -0.5 * L * std::cos(std::numbers::pi * (i + 1) / nx);
        const double z0 = -d + d * k / nz, z1 = -d + d * (k + 1) / nz;
        const double sg = side == 0 ? 1.0 : -1.0;
        // Starboard (y < 0): order (x0,z0) (x1,z0) (x1,z1) (x0,z1) gives the normal -y; port reversed.
        double q[4][2] = {{x0, z0}, {x1, z0}, {x1, z1}, {x0, z1}};
        if (side == 0) std::swap(q[1], q[3]);
        const int panel = n / 4;
        for (int c = 0; c < 4; ++c, ++n) {
          v.row(n) << q[c][0], sg * y(q[c][0], q[c][1]), q[c][1];
          f(panel, c) = n;
        }
      }
  return make_mesh(v, f);
}

}  // namespace seabem::test
