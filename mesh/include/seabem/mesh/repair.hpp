// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Repair of a hull mesh as CAD exports it (docs/meshing.md): CGAL Polygon Mesh Processing on the
/// panels as a polygon soup, then as a surface mesh. In order:
///  1. vertices closer than weld_tolerance x the bounding-box diagonal are welded into one (needle
///     triangles, whose short edge is below it, become degenerate);
///  2. repair_polygon_soup: polygons with a repeated vertex and duplicate polygons (the same vertices
///     in either orientation) are removed;
///  3. orient_polygon_soup: one orientation across each connected surface (non-manifold vertices
///     are duplicated, and reported);
///  4. polygon_soup_to_polygon_mesh, stitch_borders (coincident border edges joined);
///  5. triangle meshes only (an STL): remove_degenerate_faces (zero-area caps and needles left by
///     step 1, removed by edge collapses and flips that keep the surface);
///  6. openings: a border cycle whose vertices all lie on z = 0 (within waterline_tolerance x the
///     diagonal) is the waterline of a wetted surface and is kept; any other with at most
///     max_hole_edges edges is a hole and is filled (triangulate_hole: minimum-area triangulation);
///  7. orientation out of the body (into the fluid): a closed surface by orient_to_bound_a_volume, an
///     open wetted surface component by component by the sign of its volume int z n_z dS (closed by
///     the waterplane);
///  8. self-intersections are found (find_intersections) and reported, not changed.
/// Symmetry flags, zones and body labels are not kept (a repaired mesh is a whole hull, Diffracting).
#include <string>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem {

struct RepairOptions {
  double weld_tolerance = 1e-7;       ///< x bounding-box diagonal
  double waterline_tolerance = 1e-6;  ///< x bounding-box diagonal
  int max_hole_edges = 200;           ///< larger openings are left open (reported)
};

struct RepairReport {
  int input_panels = 0, output_panels = 0;
  int welded_vertices = 0;           ///< vertices merged into another (step 1)
  int removed_polygons = 0;          ///< degenerate or duplicate polygons removed from the soup (step 2)
  int reoriented_panels = 0;         ///< panels whose vertex order was reversed (steps 3 and 7)
  bool non_manifold = false;         ///< step 3 had to duplicate vertices
  int stitched_edges = 0;            ///< border edge pairs joined (step 4)
  int degenerate_faces_removed = 0;  ///< step 5 (triangle meshes)
  int holes_filled = 0, hole_triangles = 0, largest_hole_edges = 0;
  int waterline_openings = 0;                          ///< border cycles kept open on z = 0
  int openings_left = 0;                               ///< border cycles longer than max_hole_edges
  int self_intersecting_pairs = 0;                     ///< after the repair (step 8)
  std::array<int, 2> first_self_intersection{-1, -1};  ///< panels of the output
  bool closed = false;                                 ///< no border left (waterline openings aside: false then)
  /// One line per change or finding, for the CLI and the log.
  std::vector<std::string> lines() const;
};

struct RepairResult {
  Mesh mesh;
  RepairReport report;
};

/// The repaired mesh and what was changed. Throws seabem::Error for an empty mesh or when nothing
/// is left after removing degenerate panels.
RepairResult repair_mesh(const Mesh& mesh, const RepairOptions& options = {});

}  // namespace seabem
