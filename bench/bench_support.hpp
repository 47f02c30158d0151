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

/// The reference study's USV catamaran form (usv_catamaran_spec) as a wetted surface,
/// resolution panels along the draft (36.7 r^2 panels).
inline Mesh usv_catamaran(int resolution) { return generate_hull(usv_catamaran_spec(resolution)); }

}  // namespace seabem::bench
