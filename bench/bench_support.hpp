// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers shared by the benchmarks: the process's peak resident memory and the USV catamaran form
// at a given resolution.
#include <sys/resource.h>

#include "seabem/mesh/geometry.hpp"

namespace seabem::bench {

/// The process's peak resident memory so far, GiB (ru_maxrss is in KiB on Linux).
inline double peak_rss_gib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / (1024.0 * 1024.0);
}

/// The reference study's USV catamaran form (demihulls L 11.91 m, b 1.5 m, T 0.65 m, centrelines
/// 4.5 m apart) as a wetted surface, resolution panels along the draft (36.7 r^2 panels).
inline Mesh usv_catamaran(int resolution) {
  HullSpec h;
  h.kind = HullKind::Catamaran;
  h.length = 11.91;
  h.breadth = 1.5;
  h.draft = 0.65;
  h.separation = 4.5;
  h.resolution = resolution;
  return generate_hull(h);
}

}  // namespace seabem::bench
