// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The 2-D sections the strip tests share.
#include "seabem/strip/section.hpp"

namespace seabem::test {

/// Two semicircles of radius R with n segments each, centres at y = +-1.5 R (3R apart).
inline strip::Section twin(double R, int n) {
  strip::Section s;
  s.contours.push_back(strip::semicircle(R, n, 1.5 * R).contours.front());
  s.contours.push_back(strip::semicircle(R, n, -1.5 * R).contours.front());
  return s;
}

/// Richardson's extrapolation of a first-order quantity from n and 2n segments.
inline double extrapolated(double coarse, double fine) { return 2 * fine - coarse; }

}  // namespace seabem::test
