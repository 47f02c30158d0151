// SPDX-License-Identifier: GPL-3.0-or-later
// Built with `pkg-config --cflags --libs seabem` only: a box's displaced volume.
#include <cmath>
#include <iostream>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"

int main() {
  seabem::HullSpec spec;  // a 1 x 1 x 1 m box: exact for flat panels
  const double v = seabem::compute_hydrostatics(seabem::generate_hull(spec)).volume;
  std::cout << "box volume " << v << " m^3\n";
  return std::abs(v - 1.0) < 1e-12 ? 0 : 1;
}
