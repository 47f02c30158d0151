// SPDX-License-Identifier: GPL-3.0-or-later
// Meshes with panels on the free surface, as real client files bring them: a low-order WAMIT .gdf made
// for irregular-frequency removal (IRR = 1) lists the interior free-surface panels with the hull (all
// of them "diffracting" in the file, normals either way), and CAD/Workbench exports carry waterline
// vertices a few 1e-8 m off z = 0. mesh_pipeline must take the first as the irregular-frequency lid
// and snap the second onto the waterline, so that both run as the clean hull does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh_pipeline.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/io.hpp"
#include "seabem/solver/solver.hpp"
#include "test_support.hpp"

namespace seabem::test {
namespace {

/// Truncated vertical cylinder R = 1 m, draft 1 m: the wetted surface (open at z = 0).
Mesh cylinder() {
  HullSpec spec;
  spec.kind = HullKind::Cylinder;
  spec.radius = 1.0;
  spec.draft = 1.0;
  spec.resolution = 4;
  return generate_hull(spec);
}

/// The mesh with the panels of `extra` appended (zones and normals as they come).
Mesh with(const Mesh& a, const Mesh& extra) {
  Mesh b = extra;
  b.zones.assign(b.zones.size(), Zone::Diffracting);  // as a .gdf lists them
  return concatenate(a, b);
}

solver::FrequencyResult solve(const Mesh& wetted, bool lid, double omega) {
  solver::SolverSettings s;
  s.lid = lid;
  s.kochin = false;
  s.headings = {0.0};
  return solver::Solver({solver::RigidBody{"cyl", wetted, Vec3(0, 0, -0.5)}}, s).solve(omega);
}

double relative(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

// A .gdf with the interior free-surface panels of IRR = 1 (here the lid seabem would generate, its
// normals turned up as a file might list them): they are recognised (counted, reported), left out of
// the hydrostatics (identical to 1e-12) and used as the lid: the results equal those of the bare hull
// with ILID ON to 1e-9, at omega = 2 rad/s and at the cylinder's first irregular frequency (4.9 rad/s),
// where the bare hull without a lid is visibly wrong (the test checks that too).
TEST(RunFreeSurface, InteriorFreeSurfacePanelsOfAGdfAreTheLid) {
  const auto dir = test_temp_dir("free_surface");
  const Mesh hull = cylinder();
  Mesh lid = solver::make_lid(hull, 0.0, 0.0, 0.5);
  for (int f = 0; f < lid.panel_count(); ++f) std::swap(lid.faces(f, 1), lid.faces(f, lid.is_triangle(f) ? 2 : 3));
  update_geometry(lid);
  ASSERT_GT(lid.normals(0, 2), 0);  // turned up
  write_mesh(with(hull, lid), dir / "irr1.gdf");
  write_mesh(hull, dir / "hull.gdf");
  const app::PreparedMesh p = app::prepare_mesh(dir / "irr1.gdf", {});
  const app::PreparedMesh q = app::prepare_mesh(dir / "hull.gdf", {});
  EXPECT_EQ(p.free_surface.lid_panels, lid.panel_count());
  EXPECT_EQ(p.hulls, 1);  // the lid belongs to its hull
  EXPECT_EQ(p.wetted.panels_in(Zone::Lid).size(), static_cast<std::size_t>(lid.panel_count()));
  bool reported = false;
  for (const auto& w : p.warnings) reported = reported || w.find("interior free-surface") != std::string::npos;
  EXPECT_TRUE(reported);
  const Hydrostatics hp = compute_hydrostatics(p.wetted), hq = compute_hydrostatics(q.wetted);
  EXPECT_NEAR(hp.volume, hq.volume, 1e-12 * hq.volume);
  EXPECT_NEAR(hp.waterplane_area, hq.waterplane_area, 1e-12 * hq.waterplane_area);
  EXPECT_LT((hp.stiffness - hq.stiffness).cwiseAbs().maxCoeff(), 1e-12 * hq.stiffness.cwiseAbs().maxCoeff());
  for (double w : {2.0, 4.9}) {
    const auto a = solve(p.wetted, false, w), b = solve(q.wetted, true, w), c = solve(q.wetted, false, w);
    ASSERT_TRUE(a.ok && b.ok && c.ok);
    EXPECT_LT(relative(a.added_mass.cast<std::complex<double>>(), b.added_mass.cast<std::complex<double>>()), 1e-9)
        << w;
    EXPECT_LT(relative(a.damping.cast<std::complex<double>>(), b.damping.cast<std::complex<double>>()), 1e-9) << w;
    EXPECT_LT(relative(a.excitation, b.excitation), 1e-9) << w;
    if (w > 4) {
      EXPECT_GT(relative(c.excitation, b.excitation), 0.05) << "no lid at the irregular frequency";
    }
  }
}

// Waterline vertices perturbed by up to 1e-7 m (Workbench: 9.5e-8, 3.0e-9): the mesh is read as the
// open wetted surface it is (not a closed hull with holes), snapped onto z = 0, and gives the clean
// mesh's results to 1e-6.
TEST(RunFreeSurface, FloatNoiseOnTheWaterlineIsSnapped) {
  const auto dir = test_temp_dir("free_surface");
  const Mesh hull = cylinder();
  Mesh noisy = hull;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> noise(-1e-7, 1e-7);
  int moved = 0;
  for (int v = 0; v < noisy.vertex_count(); ++v)
    if (noisy.vertices(v, 2) == 0) noisy.vertices(v, 2) = noise(gen), ++moved;
  update_geometry(noisy);
  ASSERT_GT(moved, 8);
  write_mesh(noisy, dir / "noisy.gdf");
  write_mesh(hull, dir / "clean.gdf");
  const app::PreparedMesh p = app::prepare_mesh(dir / "noisy.gdf", {});
  const app::PreparedMesh q = app::prepare_mesh(dir / "clean.gdf", {});
  EXPECT_EQ(p.free_surface.snapped_vertices, moved);
  EXPECT_FALSE(p.was_closed);
  const auto a = solve(p.wetted, false, 2.0), b = solve(q.wetted, false, 2.0);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_LT(relative(a.added_mass.cast<std::complex<double>>(), b.added_mass.cast<std::complex<double>>()), 1e-6);
  EXPECT_LT(relative(a.excitation, b.excitation), 1e-6);
}

}  // namespace seabem::test
