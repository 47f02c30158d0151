// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The panel mesh: flat triangles and quadrilaterals as contiguous arrays, one entry per panel in
/// one consistent order. Conventions (docs/conventions.md): x forward, y to port, z up, z = 0 the
/// mean free surface, fluid in z < 0; normals point OUT of the body INTO the fluid; metres.
///
/// Vertex order: the normal is n = (v2 - v0) x (v3 - v1) / |...| for quads and
/// (v1 - v0) x (v2 - v0) / |...| for triangles, i.e. vertices counter-clockwise seen from the fluid
/// (the WAMIT .gdf order). A triangle stores faces(i, 3) == -1.
///
/// Warped quadrilaterals are treated as flat panels in the plane through their centroid with the
/// diagonal-cross-product normal (as Capytaine, WAMIT low order and NEMOH do).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace seabem {

using Vec3 = Eigen::Vector3d;
/// N x 3 row-major array of points or vectors.
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// N x 4 row-major vertex indices; faces(i, 3) == -1 for a triangle.
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

/// Per-panel zone tag (AQWA's diffracting / non-diffracting split, plus the irregular-frequency lid).
enum class Zone : std::int8_t { Diffracting = 0, NonDiffracting = 1, Lid = 2 };

/// Planes of symmetry that the listed panels stand for (WAMIT ISX/ISY). When set, the panels are
/// one half (or quarter) of the body and the reflected panels are implied.
struct Symmetry {
  bool xz = false;  ///< y -> -y (port-starboard), WAMIT ISY = 1
  bool yz = false;  ///< x -> -x (fore-aft), WAMIT ISX = 1
  bool operator==(const Symmetry&) const = default;
};

struct Mesh {
  Points vertices;          ///< V x 3, metres.
  Faces faces;              ///< N x 4 vertex indices (-1 in column 3 for a triangle).
  Points centroids;         ///< N x 3, metres: area-weighted centroid of the flat panel.
  Points normals;           ///< N x 3, unit, out of the body into the fluid.
  Eigen::VectorXd areas;    ///< N, m^2.
  Eigen::VectorXd sizes;    ///< N, metres: the panel's diameter (largest vertex-vertex distance).
  Eigen::VectorXd radii;    ///< N, metres: largest centroid-vertex distance (for far-field switches).
  std::vector<Zone> zones;  ///< N zone tags.
  Eigen::VectorXi bodies;   ///< N connected-component (hull) labels, 0-based; all 0 until labelled.
  Symmetry symmetry;        ///< What the panels stand for (half/quarter meshes).
  std::string name;         ///< Free text (file stem), for reports.

  int panel_count() const { return static_cast<int>(faces.rows()); }
  int vertex_count() const { return static_cast<int>(vertices.rows()); }
  bool is_triangle(int i) const { return faces(i, 3) < 0; }
  int vertex_count(int i) const { return is_triangle(i) ? 3 : 4; }
  Vec3 vertex(int i, int k) const { return vertices.row(faces(i, k)).transpose(); }
  Vec3 centroid(int i) const { return centroids.row(i).transpose(); }
  Vec3 normal(int i) const { return normals.row(i).transpose(); }
  /// Indices of the panels in zone z.
  std::vector<int> panels_in(Zone z) const;
};

/// Builds a mesh and computes every per-panel quantity. zones defaults to Diffracting, bodies to 0.
/// Throws seabem::Error on an index out of range. Degenerate (zero-area) panels are kept with a
/// zero normal so that quality checks can report them.
Mesh make_mesh(Points vertices, Faces faces, std::vector<Zone> zones = {}, Eigen::VectorXi bodies = {});

/// Recomputes centroids, normals, areas, sizes and radii from vertices and faces.
void update_geometry(Mesh& mesh);

/// The panels listed by index, as a new mesh (vertices compacted, tags carried over).
Mesh subset(const Mesh& mesh, const std::vector<int>& panels);

/// Concatenates meshes (tags carried over; body labels of b shifted past those of a).
Mesh concatenate(const Mesh& a, const Mesh& b);

/// Rigid transform x' = R x + t (returns a new mesh; normals rotate with it).
Mesh transformed(const Mesh& mesh, const Eigen::Matrix3d& rotation, const Vec3& translation);

/// Rotation for heel (about x, degrees, positive = starboard down... see docs/conventions.md),
/// trim (about y, degrees, positive = bow down) applied in that order: R = R_y(trim) R_x(heel).
Eigen::Matrix3d heel_trim_rotation(double heel_deg, double trim_deg);

/// Scales every coordinate (e.g. 1e-3 for a file in millimetres).
Mesh scaled(const Mesh& mesh, double factor);

/// Mirror image about y = 0 (xz = true) or x = 0 (yz = true); vertex order is reversed so that the
/// normals still point into the fluid.
Mesh reflected(const Mesh& mesh, bool about_xz, bool about_yz);

/// The full body: the listed panels plus their mirror images for every symmetry flag; the result
/// has symmetry {false, false}.
Mesh expand_symmetry(const Mesh& mesh);

/// Flips every panel's orientation (reverses vertex order).
Mesh flipped(const Mesh& mesh);

}  // namespace seabem
