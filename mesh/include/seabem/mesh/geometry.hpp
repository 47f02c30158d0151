// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Mesh geometry: hull generators, the waterline split, connected components (hulls) and the mesh
/// quality report. Hydrostatics are in seabem/mesh/hydrostatics.hpp.
///
/// Conventions (docs/conventions.md): x forward, y to port, z up, z = 0 the mean free surface,
/// normals out of the body into the fluid, metres. CGAL is used inside the implementation only.
#include <array>
#include <string>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem {

// ---------------------------------------------------------------------------------------------
// Generators
// ---------------------------------------------------------------------------------------------

/// Analytical hull forms.
///  - Hemisphere: radius, centre on z = 0.
///  - Cylinder: vertical truncated cylinder, radius, draft, flat bottom.
///  - Box: barge length x breadth x draft, centred on x = y = 0.
///  - Wigley: y = (B/2)(1 - (2x/L)^2)(1 - (z/T)^2) (the simple parabolic Wigley form).
///  - Catamaran: two demihulls y - y_c = +-(b/2) w(xi) (1 - zeta^5.5), xi = 2x/L, zeta = -z/T,
///    centrelines y_c = +-separation/2, with the waterline shape w = 1 - xi^p_bow forward of midship
///    and w = 1 - (1 - t) |xi|^p_stern aft of it (t = transom: the stern's breadth as a fraction of b;
///    t > 0 closes the stern with a flat vertical transom at x = -L/2). p_bow = p_stern = 4, t = 0 is
///    the shared reference usvcat form (L 11.91, b 1.5, T 0.65, y_c +-2.25). With a target volume and
///    LCB the exponents are solved so that the panelled wetted surface (below z = 0, after the
///    waterline split for closed hulls) has exactly that displacement and centre of buoyancy.
enum class HullKind { Hemisphere, Cylinder, Box, Wigley, Catamaran };

struct HullSpec {
  HullKind kind = HullKind::Box;
  double radius = 1.0;      ///< m (hemisphere, cylinder).
  double length = 1.0;      ///< m (box, Wigley, catamaran demihull).
  double breadth = 1.0;     ///< m (box, Wigley; catamaran: demihull breadth b).
  double draft = 1.0;       ///< m (cylinder, box, Wigley, catamaran).
  double separation = 4.5;  ///< m, distance between the catamaran's demihull centrelines.
  /// Catamaran waterline shape: exponents of the entrance (forward of midship) and the run (aft),
  /// and the transom breadth as a fraction of the demihull breadth (0: pointed stern).
  double bow_exponent = 4.0, stern_exponent = 4.0, transom = 0.0;
  /// Catamaran targets (both or neither): displaced volume of both demihulls (m^3) and the x of the
  /// centre of buoyancy from midship (m, + forward). When set, bow_exponent and stern_exponent are
  /// solved (Newton on the panelled hydrostatics, to 1e-12 relative) and the given ones ignored.
  double target_volume = 0.0;  ///< <= 0: no target.
  double target_lcb = 0.0;
  /// Hemisphere and cylinder: panels along a quarter of the circumference (4 x resolution around;
  /// hemisphere: resolution along the meridian). Box, Wigley, catamaran: panels along the draft.
  /// The other directions get counts giving panels of about the same size (Wigley and catamaran:
  /// twice as long as deep; uniform spacing).
  int resolution = 8;
  /// false: the wetted surface only (open at z = 0, all panels Diffracting).
  /// true: a closed hull up to a flat deck at z = freeboard, panelled uniformly from keel to deck so
  /// that panels generally straddle z = 0 (all panels tagged Diffracting; run split_at_waterline).
  /// Above z = 0 the hemisphere continues as a vertical cylinder, the catamaran's demihulls are
  /// wall-sided (the waterline's half-breadth) and the Wigley form is continued as written.
  bool closed = false;
  double freeboard = 0.5;  ///< m, deck height above z = 0 (closed hulls; Wigley: < draft).
};

/// The shared reference usvcat form (demihulls L 11.91 m, b 1.5 m, T 0.65 m, centrelines 4.5 m
/// apart) as a wetted surface with `resolution` panels along the draft (about 36.7 r^2 panels).
HullSpec usv_catamaran_spec(int resolution);

/// Quad (and, at poles/ends, triangle) panel mesh of the hull, normals out of the body; bodies
/// labelled (catamaran: 0 and 1). Throws seabem::Error on non-positive dimensions or resolution.
Mesh generate_hull(const HullSpec& spec);

/// The catamaran exponents generate_hull uses for spec: the given ones, or those solved for the
/// targets (then the returned spec has target_volume = 0). Throws seabem::Error when the targets
/// cannot be met with the transom given (a fuller run than a parallel body, or a finer one than a
/// wedge: exponents outside [1, 50]).
HullSpec solve_catamaran_shape(const HullSpec& spec);

// ---------------------------------------------------------------------------------------------
// Waterline split and connectivity
// ---------------------------------------------------------------------------------------------

struct SplitResult {
  Mesh mesh;                          ///< Panels below z_cut Diffracting, above NonDiffracting; Lid kept.
  int panels_split = 0;               ///< Panels that crossed the plane and were cut.
  int pieces_added = 0;               ///< Panels created by the cut (both sides, after re-panelling).
  int slivers_dropped = 0;            ///< Pieces with area < sliver_ratio x mean panel area, dropped.
  std::vector<std::string> warnings;  ///< Grouped, human-readable.
};

struct SplitOptions {
  double z_cut = 0.0;          ///< m, the cutting plane z = z_cut.
  double sliver_ratio = 1e-9;  ///< Pieces smaller than this fraction of the mean panel area are dropped.
  bool keep_above =
      true;  ///< false: drop the parts above (and panels in) the plane instead of tagging them NonDiffracting.
};

/// Cuts every panel crossing z = z_cut exactly along the plane (side tests are exact comparisons;
/// intersection points are computed in exact rational arithmetic, CGAL::Exact_rational, and rounded
/// once, z set to z_cut exactly, so neighbouring panels get bit-identical points on a common edge even
/// when they do not share vertex indices, and the cut surface stays watertight). Panels wholly on one side keep
/// their vertices untouched. Pieces with more than four vertices are re-panelled into quads and a
/// triangle. Panels lying in the plane are NonDiffracting; Lid panels are kept as they are. Body
/// labels are carried over to the pieces.
SplitResult split_at_waterline(const Mesh& mesh, const SplitOptions& options = {});

/// The wetted surface a solver takes: the Diffracting panels and any interior free-surface (Lid)
/// panels of a mesh (a subset, vertices compacted).
Mesh wetted_part(const Mesh& mesh);

/// Panels on the free surface. Vertex heights within tolerance x the bounding-box diagonal of z = 0
/// snap to 0 (the float noise of CAD and Workbench exports, 1e-7 m and below); every Diffracting
/// panel then lying wholly in z = 0 is an interior free-surface panel — WAMIT's IRR = 1 panels, or an
/// AQWA deck's diffracting faces on the waterline — and becomes Zone::Lid with its normal turned to -z:
/// the solver uses such panels as the irregular-frequency lid, the hydrostatics leave them out.
struct FreeSurfaceInfo {
  int snapped_vertices = 0;  ///< vertices moved onto z = 0
  int lid_panels = 0;        ///< panels reclassified as interior free surface
};
FreeSurfaceInfo classify_free_surface(Mesh& mesh, double tolerance = 1e-6);

/// Connected components (hulls) over shared vertices, vertices welded by position within
/// tolerance x bounding-box diagonal: N labels 0.. in order of first appearance.
Eigen::VectorXi connected_components(const Mesh& mesh, double tolerance = 1e-9);

/// A copy with mesh.bodies set to connected_components(mesh); count receives the number of hulls.
Mesh label_bodies(const Mesh& mesh, int* count = nullptr);

/// Panels that cross one another (CGAL: a box-intersection sweep over the panels' triangles, then exact
/// triangle-triangle tests). Each triangle is first shrunk by 1e-6 towards its centroid, so that
/// neighbours sharing an edge or a vertex (welded or not) do not count, while panels that pass
/// through one another, fold back or lie on top of each other facing the same way (a surface given
/// twice) do. Coplanar panels facing opposite ways (the two sides of a zero-thickness stem, bodies
/// touching face to face) do not count. labels: one per panel (e.g. the
/// body of each panel); a crossing of two panels with the same label is a self-intersection, of two
/// labels an overlap of bodies.
struct IntersectionReport {
  int crossing_pairs = 0;                     ///< pairs of panels of one label that cross
  int overlapping_pairs = 0;                  ///< pairs of panels of different labels that cross
  std::array<int, 2> first_crossing{-1, -1};  ///< an example pair of each (panel indices)
  std::array<int, 2> first_overlap{-1, -1};
};
IntersectionReport find_intersections(const Mesh& mesh, const Eigen::VectorXi& labels);

// ---------------------------------------------------------------------------------------------
// Quality report
// ---------------------------------------------------------------------------------------------

enum class Orientation { Outward, Inverted, Mixed, Empty };

struct QualityOptions {
  /// true: the mesh is a closed hull (boundary edges are errors); false: a wetted surface whose
  /// boundary must lie on z = z_waterline (or on the symmetry planes the mesh stands for).
  bool closed = false;
  double z_waterline = 0.0;            ///< m.
  double omega_max = 0.0;              ///< rad/s; > 0 enables the panels-per-wavelength check.
  double g = 9.81;                     ///< m/s^2, for the deep-water wavelength 2 pi / k, k = omega^2 / g.
  double panels_per_wavelength = 6.0;  ///< Warn when a diffracting panel is larger than lambda / this.
  double tolerance = 1e-9;             ///< Relative to the bounding-box diagonal (welding, "on z = 0").
};

struct QualityReport {
  int panels = 0, triangles = 0, quads = 0;
  int diffracting = 0, non_diffracting = 0, lid = 0;
  double size_min = 0, size_median = 0, size_max = 0;  ///< m, panel diameters.
  /// Aspect ratio: longest edge^2 / area, scaled so a square or an equilateral triangle gives 1.
  double aspect_min = 0, aspect_median = 0, aspect_max = 0;
  int degenerate = 0;        ///< Panels with area < 1e-12 x mean area (zero normal).
  double signed_volume = 0;  ///< m^3, -int (z - z_w) n_z dS over all panels (> 0: outward).
  Orientation orientation = Orientation::Empty;
  int inconsistent_edges = 0;            ///< Shared edges traversed in the same direction by both panels.
  int boundary_edges = 0;                ///< Edges of one panel only.
  int boundary_edges_off_waterline = 0;  ///< Boundary edges not on z = z_w (nor on a symmetry plane).
  int non_manifold_edges = 0;            ///< Edges shared by more than two panels.
  int diffracting_above_waterline = 0;   ///< Diffracting panels with a vertex above z_w.
  double wavelength = 0;                 ///< m, deep water at omega_max (0 if not checked).
  int panels_too_large = 0;              ///< Diffracting panels larger than wavelength / panels_per_wavelength.
  /// The panels (indices into the checked mesh, sorted, without repeats) where the problems above
  /// are, so that a reader can name them in its own file: the panel of each boundary edge off the
  /// waterline (or, for a closed hull, of each boundary edge), both panels of each inconsistently
  /// oriented edge, the first panel of each non-manifold edge, the degenerate panels.
  std::vector<int> open_edge_panels, inconsistent_edge_panels, non_manifold_edge_panels, degenerate_panels;
  std::vector<std::string> warnings;
  std::vector<std::string> errors;
  bool ok() const { return errors.empty(); }
};

/// Checks a mesh; never modifies it, never throws on bad geometry (it reports).
QualityReport check_quality(const Mesh& mesh, const QualityOptions& options = {});

struct CheckedMesh {
  Mesh mesh;             ///< The input, flipped when it was wholly inverted.
  QualityReport report;  ///< Of the returned mesh; a flip adds a warning.
};

/// The report as short lines for a log ("panels: 960 (960 quads) ...", then warnings and errors).
std::vector<std::string> describe(const QualityReport& report);

/// check_quality, and a wholly inverted mesh is flipped (with a warning). Mixed orientation stays an
/// error in the report (it cannot be fixed without guessing).
CheckedMesh check_and_orient(const Mesh& mesh, const QualityOptions& options = {});

}  // namespace seabem
