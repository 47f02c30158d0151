// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Isotropic remeshing of a hull to a target panel size (docs/meshing.md), CGAL Polygon Mesh
/// Processing's isotropic_remeshing (edge splits, collapses, flips and tangential smoothing, new
/// vertices projected onto the input surface). Before it, a hull crossing z = 0 is cut there
/// exactly (split_at_waterline), so the waterline becomes a line of edges; the waterline, the
/// borders and the sharp edges (dihedral angle above feature_angle_deg: chines, transom, deck edge,
/// keel) are feature lines: they are split and collapsed along themselves but never moved off, so
/// the waterline stays exactly on z = 0 and a later split cuts no panel. The output is triangles.
/// With max_turn_deg > 0 the size follows the curvature: after the uniform pass, the panels next to
/// an edge (not a feature line) across which the surface turns by more than max_turn_deg are
/// remeshed again at half the size, down to h / 8 (up to five passes), with their vertices projected onto
/// the input surface (not the coarser pass's facets), so a bilge or a bulb gets panels of about
/// radius x max_turn and its true shape while flat sides keep h. (CGAL 5.5's isotropic_remeshing
/// has a uniform size only; each pass remeshes the curved faces as a patch.) Feature lines are
/// split at their midpoints in these passes: a curved waterline keeps the uniform pass's chords.
#include <string>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem {

struct RemeshOptions {
  double target_size = 0;         ///< m, the target edge length (> 0)
  double feature_angle_deg = 30;  ///< dihedral angle above which an edge is a feature line
  int iterations = 5;
  double max_turn_deg = 0;  ///< > 0: the largest turn of the normal between neighbouring panels (curvature)
};

struct RemeshResult {
  Mesh mesh;
  int input_panels = 0;
  int feature_edges = 0;              ///< edges kept as feature lines (sharp, waterline, border) before remeshing
  double median_edge = 0;             ///< m, of the output
  double p90_edge = 0;                ///< m, 90th percentile of the output's edge lengths
  double shortest_edge = 0;           ///< m
  int curvature_passes = 0;           ///< finer passes made for max_turn_deg
  double largest_turn_deg = 0;        ///< between neighbouring panels, across the edges that are not feature lines
  std::vector<std::string> warnings;  ///< e.g. the curvature-adapted mesh refused (the uniform one kept)
};

/// The target size from the highest frequency: lambda / per_wavelength with the deep-water
/// wavelength lambda = 2 pi g / omega^2 (the shortest wave of the run).
double target_size_for_frequency(double omega_max, double g = 9.81, double per_wavelength = 6.0);

/// The remeshed hull. Throws seabem::Error for a target size <= 0 or a mesh that is not a
/// manifold surface (run seabem::repair_mesh first).
RemeshResult remesh(const Mesh& mesh, const RemeshOptions& options);

}  // namespace seabem
