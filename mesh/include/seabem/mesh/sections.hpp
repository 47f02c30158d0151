// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Transverse sections of a hull mesh (the strip-theory mode, docs/strip.md): the cut of the
/// diffracting panels (each split into triangles from its first vertex, as the hydrostatics does)
/// by a plane x = const, as polylines in (y, z).
#include <Eigen/Core>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem {

/// The cut at x: each contour a polyline of (y, z) points, chained from the triangles' pieces; an
/// open contour (a wetted hull's section) runs from one waterline point to the other, starting at
/// the one with the larger y. A demihull gives one contour, a catamaran two.
std::vector<std::vector<Eigen::Vector2d>> cut_at_x(const Mesh& mesh, double x);

/// The cut at x of the whole hull, the panels above the waterline too (every zone but the lid): a
/// closed hull gives closed loops (the first point repeated last), a wetted surface the contours of
/// cut_at_x (the pseudo-nonlinear strip theory's sections on the instantaneous waterline).
std::vector<std::vector<Eigen::Vector2d>> cut_hull_at_x(const Mesh& mesh, double x);

/// The distinct x of the diffracting panels' vertices, ascending (duplicates within 1e-9 of the
/// mesh size merged): between two of them a section's shape varies smoothly (its points move
/// linearly with x), so an integral along x is exact by a Gauss rule on each interval.
std::vector<double> section_stations(const Mesh& mesh);

/// The same over the whole hull's panels (every zone but the lid; cut_hull_at_x's).
std::vector<double> hull_section_stations(const Mesh& mesh);

}  // namespace seabem
