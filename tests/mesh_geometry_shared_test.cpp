// SPDX-License-Identifier: GPL-3.0-or-later
// Hydrostatics of the shared reference meshes (shared/meshes): displaced volumes against the
// table of the shared folder's README.md (5 significant digits: 1e-4 relative) and the catamaran's restoring
// matrix against Capytaine 3.0 (reference/capytaine/usvcat_n960_hydrostatics.csv, 0.5 %).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <string>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/io.hpp"
#include "test_support.hpp"

namespace seabem {
namespace {

// The README's "panelled" volumes come from one-point panel formulas that are not exact for the
// polyhedron: the hemispheres' match int z n_z dS with the vertex-mean (not the area) centroid of each
// trapezoid (2.0777 / 2.0902), the catamarans' match Capytaine's mean of the three forms with quad
// areas taken as the sum of the two triangles' areas (15.567 / 15.683). seabem integrates the
// triangulated polyhedron exactly (all three forms agree to 1e-12), so the expected difference is the
// O(h^2) error of those formulas: 0.33 % / 0.08 % (hemispheres), 0.043 % / 0.014 % (catamarans n960 /
// n3840; 0.0003 % at n14400); the planar cylinder has none. Tolerances: 1e-4 plus that difference.
struct VolumeCase {
  const char* file;
  double volume;     // README.md "volume (m^3, panelled)"
  double tolerance;  // relative, see above
  int hulls;
};

/// The README's formulas, to confirm where its numbers come from (see above): z-form with each quad's
/// vertex-mean centre (vertex_mean = true), or Capytaine's mean of the three forms with the quad area
/// a1 + a2 and centre (a1 c1 + a2 c2) / (a1 + a2) of the triangles (v0 v1 v2), (v0 v2 v3).
double one_point_volume(const Mesh& m, bool vertex_mean) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < m.panel_count(); ++i) {
    const int k = m.vertex_count(i);
    Vec3 c = Vec3::Zero();
    double area = m.areas(i);
    if (vertex_mean) {
      // The file lists the pole triangles as quads with the pole twice; the README counted it twice.
      Vec3 lowest = m.vertex(i, 0);
      for (int j = 0; j < k; ++j) {
        c += m.vertex(i, j) / 4.0;
        if (m.vertex(i, j).z() < lowest.z()) lowest = m.vertex(i, j);
      }
      if (k == 3) c += lowest / 4.0;
    } else if (k == 4) {
      const Vec3 p0 = m.vertex(i, 0), p1 = m.vertex(i, 1), p2 = m.vertex(i, 2), p3 = m.vertex(i, 3);
      const double a1 = 0.5 * (p1 - p0).cross(p2 - p0).norm(), a2 = 0.5 * (p2 - p0).cross(p3 - p0).norm();
      area = a1 + a2;
      c = (a1 * (p0 + p1 + p2) + a2 * (p0 + p2 + p3)) / (3 * area);
    } else {
      c = m.centroid(i);
    }
    v += (c.array() * m.normal(i).array()).matrix() * area;
  }
  return vertex_mean ? v.z() : v.mean();
}

class SharedMeshVolume : public ::testing::TestWithParam<VolumeCase> {};

TEST_P(SharedMeshVolume, MatchesReadmeTo1e4AndIsClosedByTheWaterplane) {
  const VolumeCase c = GetParam();
  const std::string rel = std::string("meshes/") + c.file;
  SEABEM_REQUIRE_SHARED_FILE(rel);
  const Mesh m = read_mesh(test::shared_dir() / rel);
  const Hydrostatics h = compute_hydrostatics(m, {});
  EXPECT_NEAR(h.volume, c.volume, c.tolerance * c.volume) << c.file;
  // Warped quads make the flat-panel forms differ slightly; the triangulated surface is closed.
  EXPECT_LT(h.volume_spread, 1e-12) << c.file;
  // The README number itself, from its formula (this mesh read as the README's author read it).
  const bool hemisphere = std::string(c.file).rfind("hemisphere", 0) == 0;
  EXPECT_NEAR(one_point_volume(m, hemisphere), c.volume, 1e-4 * c.volume) << c.file;
  const QualityReport q = check_quality(m, {});
  EXPECT_EQ(q.orientation, Orientation::Outward) << c.file;
  EXPECT_EQ(q.boundary_edges_off_waterline, 0) << c.file;
  EXPECT_EQ(q.non_manifold_edges, 0) << c.file;
  int hulls = 0;
  label_bodies(m, &hulls);
  EXPECT_EQ(hulls, c.hulls) << c.file;
}

INSTANTIATE_TEST_SUITE_P(Crosscode, SharedMeshVolume,
                         ::testing::Values(VolumeCase{"hemisphere_n512.gdf", 2.0777, 1e-4 + 3.3e-3, 1},
                                           VolumeCase{"hemisphere_n2048.gdf", 2.0902, 1e-4 + 8.1e-4, 1},
                                           VolumeCase{"cylinder_n1200.gdf", 3.1359, 1e-4, 1},
                                           VolumeCase{"usvcat_n960.gdf", 15.567, 1e-4 + 4.3e-4, 2},
                                           VolumeCase{"usvcat_n3840.gdf", 15.683, 1e-4 + 1.4e-4, 2},
                                           VolumeCase{"usvcat_n14400.gdf", 15.710, 1e-4, 2}));

double capytaine_stiffness(const test::Table& t, const std::string& i, const std::string& j) {
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.text(r, "dof_i") == i && t.text(r, "dof_j") == j) return t.number(r, "hydrostatic_stiffness");
  throw std::runtime_error("no row " + i + "," + j);
}

// Capytaine 3.0 on usvcat_n960, mass = 1025 V, CoG (0, 0, 0.45) = rotation centre, rho 1025, g 9.81:
// C33, C44, C55 within 0.5 %.
TEST(HydrostaticsCrosscode, UsvcatN960StiffnessMatchesCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_hydrostatics.csv");
  const Mesh m = read_mesh(test::shared_dir() / "meshes/usvcat_n960.gdf");
  const auto t = test::read_csv(test::shared_dir() / "reference/capytaine/usvcat_n960_hydrostatics.csv");
  HydroInput in;
  in.rho = 1025.0, in.g = 9.81;
  in.cog = Vec3(0, 0, 0.45);
  in.reference_point = in.cog;
  in.mass = 0;  // 1025 V
  const Hydrostatics h = compute_hydrostatics(m, in);
  EXPECT_NEAR(h.stiffness(2, 2), capytaine_stiffness(t, "Heave", "Heave"), 5e-3 * h.stiffness(2, 2));
  EXPECT_NEAR(h.stiffness(3, 3), capytaine_stiffness(t, "Roll", "Roll"), 5e-3 * h.stiffness(3, 3));
  EXPECT_NEAR(h.stiffness(4, 4), capytaine_stiffness(t, "Pitch", "Pitch"), 5e-3 * h.stiffness(4, 4));
  // Symmetric hull: couplings vanish relative to the diagonal (Capytaine's are ~1e-4 of it).
  EXPECT_LT(std::abs(h.stiffness(2, 4)), 1e-3 * h.stiffness(2, 2) * 6.0);
  EXPECT_LT(std::abs(h.stiffness(3, 4)), 1e-3 * h.stiffness(3, 3));
  EXPECT_TRUE(h.warnings.empty()) << h.warnings.front();
}

// ---------------------------------------------------------------------------------------------
// Composite (overlapping) mesh of Capytaine's test_all_hydrostatics, reference values by Meshmagick
// (reference/analytic/hydrostatics_capytaine_meshmagick_case.csv).
// The three closed meshes are rebuilt here with the vertex layout the CSV header describes (Capytaine
// mesh_sphere / mesh_horizontal_cylinder / mesh_vertical_cylinder: uniform angles from the stated
// origins), concatenated, and cut at z = 0 by split_at_waterline.

/// Surface patch from a grid of points P(i, j) (i = 0..ni, j = 0..nj), coincident points shared,
/// flipped if it faces the interior point (each patch here is star-shaped about it).
Mesh grid_mesh(int ni, int nj, const std::function<Vec3(int, int)>& point, const Vec3& interior) {
  std::map<std::array<long long, 3>, int> index;
  std::vector<Vec3> pts;
  auto id = [&](const Vec3& p) {
    const std::array<long long, 3> key{std::llround(p.x() * 1e9), std::llround(p.y() * 1e9), std::llround(p.z() * 1e9)};
    auto [it, inserted] = index.emplace(key, static_cast<int>(pts.size()));
    if (inserted) pts.push_back(p);
    return it->second;
  };
  std::vector<std::array<int, 4>> faces;
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) {
      const int q[4] = {id(point(i, j)), id(point(i + 1, j)), id(point(i + 1, j + 1)), id(point(i, j + 1))};
      std::vector<int> u;
      for (int v : q)
        if (u.empty() || (v != u.back() && v != u.front())) u.push_back(v);
      if (u.size() >= 3) faces.push_back({u[0], u[1], u[2], u.size() == 4 ? u[3] : -1});
    }
  Points v(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t k = 0; k < pts.size(); ++k) v.row(static_cast<Eigen::Index>(k)) = pts[k].transpose();
  Faces f(static_cast<Eigen::Index>(faces.size()), 4);
  for (std::size_t k = 0; k < faces.size(); ++k)
    for (int c = 0; c < 4; ++c) f(static_cast<Eigen::Index>(k), c) = faces[k][static_cast<std::size_t>(c)];
  const Mesh m = make_mesh(v, f);
  double facing = 0;
  for (int i = 0; i < m.panel_count(); ++i) facing += (m.centroid(i) - interior).dot(m.normal(i)) * m.areas(i);
  return facing < 0 ? flipped(m) : m;
}

/// Closed cylinder: side points side(t, s) for angle index t of nt and axial index s of ns, and the two
/// end disks end(sign, r_index of nr, t) — as a sequence of grids: disk, side, disk.
Mesh closed_cylinder(int nr, int nt, int ns, const std::function<Vec3(double, double)>& side,
                     const std::function<Vec3(double, double, double)>& end, const Vec3& centre) {
  const double two_pi = 2 * std::numbers::pi;
  Mesh m = grid_mesh(
      ns, nt, [&](int s, int t) { return side(two_pi * t / nt, static_cast<double>(s) / ns); }, centre);
  for (const double e : {-1.0, 1.0})
    m = concatenate(
        m, grid_mesh(
               nr, nt, [&](int r, int t) { return end(e, static_cast<double>(r) / nr, two_pi * t / nt); }, centre));
  return m;
}

TEST(HydrostaticsCrosscode, CompositeMeshMatchesMeshmagick) {
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/hydrostatics_capytaine_meshmagick_case.csv");
  const auto t = test::read_csv(test::shared_dir() / "reference/analytic/hydrostatics_capytaine_meshmagick_case.csv");
  auto ref = [&](const std::string& q) {
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.text(r, "quantity") == q) return t.number(r, "value");
    throw std::runtime_error("no quantity " + q);
  };
  const double pi = std::numbers::pi;
  // Sphere R = 10, centre (0, 0, -1), resolution (ntheta, nphi) = (100, 50): meridian angle from the
  // bottom pole, uniform; 50 meridians.
  const Mesh sphere = grid_mesh(
      100, 50,
      [&](int i, int k) {
        const double th = pi * i / 100, ph = 2 * pi * (k % 50) / 50;
        return Vec3(10 * std::sin(th) * std::cos(ph), 10 * std::sin(th) * std::sin(ph), -1 - 10 * std::cos(th));
      },
      Vec3(0, 0, -1));
  // Horizontal cylinder (axis x) L = 10, R = 5, centre (0, 10, -1), resolution (nr, ntheta, nx) = (100, 10, 100);
  // angle from the bottom: (x, R sin t, -R cos t).
  const Mesh hcyl = closed_cylinder(
      100, 10, 100, [](double a, double s) { return Vec3(-5 + 10 * s, 10 + 5 * std::sin(a), -1 - 5 * std::cos(a)); },
      [](double e, double r, double a) { return Vec3(5 * e, 10 + 5 * r * std::sin(a), -1 - 5 * r * std::cos(a)); },
      Vec3(0, 10, -1));
  // Vertical cylinder L = 10, R = 5, centre (10, 0, 0), resolution (nr, ntheta, nz) = (200, 10, 200);
  // angle from +y: (R sin t, R cos t, z).
  const Mesh vcyl = closed_cylinder(
      200, 10, 200, [](double a, double s) { return Vec3(10 + 5 * std::sin(a), 5 * std::cos(a), -5 + 10 * s); },
      [](double e, double r, double a) { return Vec3(10 + 5 * r * std::sin(a), 5 * r * std::cos(a), 5 * e); },
      Vec3(10, 0, 0));
  SplitOptions so;
  so.keep_above = false;
  const Mesh wet = split_at_waterline(concatenate(concatenate(sphere, hcyl), vcyl), so).mesh;
  HydroInput in;
  in.rho = ref("rho_water");
  in.g = ref("grav");
  in.cog = Vec3(ref("cog[0]"), ref("cog[1]"), ref("cog[2]"));
  in.mass = ref("disp_mass");
  const Hydrostatics h = compute_hydrostatics(wet, in);
  // Capytaine's test_all_hydrostatics allows 1e-2; the mesh is rebuilt vertex for vertex here and the
  // integrals are exact for the polyhedron, so agreement is at rounding level (measured ~1e-13): 1e-9.
  const double rtol = 1e-9;
  EXPECT_NEAR(h.volume, ref("disp_volume"), rtol * ref("disp_volume"));
  EXPECT_NEAR(h.wetted_area, ref("wet_surface_area"), rtol * ref("wet_surface_area"));
  EXPECT_NEAR(h.waterplane_area, ref("waterplane_area"), rtol * ref("waterplane_area"));
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(h.centre_of_buoyancy[d], ref("buoyancy_center[" + std::to_string(d) + "]"), rtol * 4.0) << d;
    if (d < 2) {
      EXPECT_NEAR(h.centre_of_flotation[d], ref("waterplane_center[" + std::to_string(d) + "]"), rtol * 2.0) << d;
    }
  }
  // Meshmagick's metacentric radii take the waterplane moments about the rotation centre (here the
  // origin), not about the centre of flotation as seabem's BM (naval-architecture definition):
  // compare the same quantity, int y^2 dA / V = (I_T + Aw y_F^2) / V.
  const Vec3 f = h.centre_of_flotation;
  const double bm_t0 = (h.i_transverse + h.waterplane_area * f.y() * f.y()) / h.volume;
  const double bm_l0 = (h.i_longitudinal + h.waterplane_area * f.x() * f.x()) / h.volume;
  EXPECT_NEAR(bm_t0, ref("transversal_metacentric_radius"), rtol * ref("transversal_metacentric_radius"));
  EXPECT_NEAR(bm_l0, ref("longitudinal_metacentric_radius"), rtol * ref("longitudinal_metacentric_radius"));
  const double zbg = h.centre_of_buoyancy.z() - in.cog.z();
  EXPECT_NEAR(bm_t0 + zbg, ref("transversal_metacentric_height"), rtol * ref("transversal_metacentric_height"));
  EXPECT_NEAR(bm_l0 + zbg, ref("longitudinal_metacentric_height"), rtol * ref("longitudinal_metacentric_height"));
  // Heave, roll, pitch block (rows/cols 2, 3, 4 here); Meshmagick sets roll-pitch to 0, not compared.
  const int dof[3] = {2, 3, 4};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      if (a + b == 3 && a != 0 && b != 0) continue;  // (roll, pitch)
      const double r = ref("stiffness_matrix[" + std::to_string(a) + "][" + std::to_string(b) + "]");
      EXPECT_NEAR(h.stiffness(dof[a], dof[b]), r, rtol * std::abs(r)) << a << "," << b;
    }
}

}  // namespace
}  // namespace seabem
