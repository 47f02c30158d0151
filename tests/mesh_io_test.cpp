// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh readers and writers (seabem::read_mesh / write_mesh / write_vtk).
// References: panel counts and volumes of the shared folder's README.md; the .gdf/.dat/.stl copies of
// usvcat_n960 in shared/meshes (the same body in three formats); everything else is a round
// trip or a hand-made file whose correct content is known by construction.
#include "seabem/mesh/io.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <random>

#include "seabem/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using seabem::InputError;
using seabem::Mesh;
using seabem::Vec3;

namespace {

// Divergence theorem, V = int_S z n_z dS over the body surface; the lid z = 0 adds nothing, so the
// open wetted surface suffices (normals out of the body). z_c = the panel's area centroid.
double volume(const Mesh& m) {
  double v = 0;
  for (int i = 0; i < m.panel_count(); ++i) v += m.normals(i, 2) * m.centroids(i, 2) * m.areas(i);
  return v;
}

// The same sum with z_c = the mean of the four listed .gdf vertices. This is how the volumes of
// the shared folder's README.md were obtained: for hemisphere_n512 it gives 2.07766 (README 2.0777) while
// the exact volume of the polyhedron is 2.07094 (area centroids or a tetrahedron sum).
double volume_vertex_mean(const Mesh& m) {
  double v = 0;
  for (int i = 0; i < m.panel_count(); ++i) {
    double z = 0;
    for (int k = 0; k < 4; ++k) z += m.vertices(m.faces(i, m.is_triangle(i) && k == 3 ? 2 : k), 2);
    v += m.normals(i, 2) * 0.25 * z * m.areas(i);
  }
  return v;
}

// Exact volume of the polyhedron closed by the lid (tetrahedra from the origin, which lies on z = 0),
// with each quad split as (v0 v1 v2), (v0 v2 v3).
double volume_tetrahedra(const Mesh& m) {
  double v = 0;
  for (int i = 0; i < m.panel_count(); ++i)
    for (int t = 1; t + 1 < m.vertex_count(i); ++t)
      v += m.vertex(i, 0).dot(m.vertex(i, t).cross(m.vertex(i, t + 1))) / 6.0;
  return v;
}

double total_area(const Mesh& m) { return m.areas.sum(); }

// Edges used by one panel only that do not lie on the waterline z = 0 (0 for a merged, watertight
// wetted surface), and edges used by more than two panels.
std::pair<int, int> open_and_nonmanifold_edges(const Mesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (int i = 0; i < m.panel_count(); ++i)
    for (int k = 0; k < m.vertex_count(i); ++k) {
      const int a = m.faces(i, k), b = m.faces(i, (k + 1) % m.vertex_count(i));
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  int open = 0, nonmanifold = 0;
  for (const auto& [e, n] : uses) {
    if (n == 1 && (std::abs(m.vertices(e.first, 2)) > 1e-9 || std::abs(m.vertices(e.second, 2)) > 1e-9)) ++open;
    if (n > 2) ++nonmanifold;
  }
  return {open, nonmanifold};
}

fs::path temp_dir() {
  const fs::path d = seabem::test::binary_dir() / "tests" / "mesh_io_tmp" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The panel-by-panel vertex coordinates agree within tol (relative to the largest coordinate),
// faces have the same vertex counts.
void expect_same_panels(const Mesh& a, const Mesh& b, double tol) {
  ASSERT_EQ(a.panel_count(), b.panel_count());
  const double scale = a.vertices.cwiseAbs().maxCoeff();
  double worst = 0;
  for (int i = 0; i < a.panel_count(); ++i) {
    ASSERT_EQ(a.vertex_count(i), b.vertex_count(i)) << "panel " << i;
    for (int k = 0; k < a.vertex_count(i); ++k) worst = std::max(worst, (a.vertex(i, k) - b.vertex(i, k)).norm());
  }
  EXPECT_LE(worst, tol * scale);
}

Mesh shared_mesh(const char* rel) { return seabem::read_mesh(seabem::test::shared_dir() / rel); }

// Runs f, expects an InputError whose message names the file and (line > 0) the line.
void expect_input_error(const std::function<void()>& f, const fs::path& file, int line,
                        const std::string& fragment = {}) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << file;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << what;
      EXPECT_NE(what.find(file.string() + ":" + std::to_string(line) + ":"), std::string::npos) << what;
    } else {
      EXPECT_NE(what.find(file.string() + ": "), std::string::npos) << what;
    }
    if (!fragment.empty()) {
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type for " << file << ": " << e.what();
  }
}

const char* kGdfHeader = "test\n 1.0 9.81  ULEN GRAV\n 0 0  ISX ISY\n";

}  // namespace

// ------------------------------------------------------------------ shared meshes

TEST(MeshIoShared, GdfPanelCountsAndVolumesMatchSharedReadme) {
  struct Case {
    const char* file;
    int panels;
    double volume;
  };
  // Panel counts and panelled volumes of the shared folder's README.md, volume within 1e-3 relative.
  const Case cases[] = {{"meshes/hemisphere_n512.gdf", 512, 2.0777}, {"meshes/hemisphere_n2048.gdf", 2048, 2.0902},
                        {"meshes/cylinder_n1200.gdf", 1200, 3.1359}, {"meshes/usvcat_n960.gdf", 960, 15.567},
                        {"meshes/usvcat_n3840.gdf", 3840, 15.683},   {"meshes/usvcat_n14400.gdf", 14400, 15.710}};
  for (const Case& c : cases) {
    SEABEM_REQUIRE_SHARED_FILE(c.file);
    const auto r = seabem::read_mesh_with_info(seabem::test::shared_dir() / c.file);
    EXPECT_EQ(r.mesh.panel_count(), c.panels) << c.file;
    EXPECT_NEAR(volume_vertex_mean(r.mesh), c.volume, 1e-3 * c.volume) << c.file;
    // The exact polyhedron volume (tetrahedra) agrees with the area-centroid divergence sum: to
    // round-off for the planar panels of the hemispheres and the cylinder, within 1e-5 for the
    // warped catamaran quads (measured 9.6e-6 for usvcat_n960); checked at 1e-4.
    EXPECT_NEAR(volume(r.mesh), volume_tetrahedra(r.mesh), 1e-4 * c.volume) << c.file;
    EXPECT_EQ(r.info.format, seabem::MeshFormat::Gdf);
    EXPECT_EQ(r.info.ulen, 1.0);
    EXPECT_EQ(r.info.gravity, 9.80665);
    EXPECT_EQ(r.info.panels_in_file, c.panels);
    EXPECT_EQ(r.mesh.symmetry, seabem::Symmetry{});
    EXPECT_EQ(r.mesh.name, fs::path(c.file).stem().string());
    // Merged: a closed-up quad mesh has about one vertex per panel, and only the waterline is open.
    EXPECT_LT(r.mesh.vertex_count(), 2 * r.mesh.panel_count()) << c.file;
    EXPECT_EQ(open_and_nonmanifold_edges(r.mesh), std::make_pair(0, 0)) << c.file;
    EXPECT_EQ(r.mesh.areas.minCoeff() > 0, true) << c.file;
  }
}

TEST(MeshIoShared, GdfPoleTrianglesAndWatertightHemisphere) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n512.gdf");
  const Mesh m = shared_mesh("meshes/hemisphere_n512.gdf");
  // 8 rings x 64 sectors; the ring at the pole has 64 quads with a repeated vertex -> triangles.
  int triangles = 0;
  for (int i = 0; i < m.panel_count(); ++i) triangles += m.is_triangle(i);
  EXPECT_EQ(triangles, 64);
  // 64 x 8 ring vertices on the sphere + the pole: merging found every shared vertex.
  EXPECT_EQ(m.vertex_count(), 64 * 8 + 1);
  // Normals out of the body: n . x > 0 at every centroid of a sphere centred at the origin.
  for (int i = 0; i < m.panel_count(); ++i) EXPECT_GT(m.normal(i).dot(m.centroid(i)), 0) << i;
}

TEST(MeshIoShared, Usvcat960SameBodyFromGdfDatStl) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.dat");
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.stl");
  const Mesh gdf = shared_mesh("meshes/usvcat_n960.gdf");
  const auto dat = seabem::read_mesh_with_info(seabem::test::shared_dir() / "meshes/usvcat_n960.dat");
  const Mesh stl = shared_mesh("meshes/usvcat_n960.stl");
  EXPECT_EQ(dat.info.format, seabem::MeshFormat::NemohDat);
  EXPECT_EQ(dat.mesh.symmetry, seabem::Symmetry{});
  // NEMOH lists the same panels in the same vertex order: identical panels and normals.
  expect_same_panels(gdf, dat.mesh, 1e-15);
  EXPECT_LE((gdf.normals - dat.mesh.normals).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(total_area(dat.mesh), total_area(gdf), 1e-9 * total_area(gdf));
  EXPECT_NEAR(volume(dat.mesh), volume(gdf), 1e-9 * volume(gdf));
  // The STL splits every quad into two triangles (0 1 2), (0 2 3).
  ASSERT_EQ(stl.panel_count(), 2 * gdf.panel_count());
  EXPECT_EQ(stl.vertex_count(), gdf.vertex_count());  // assimp-free ASCII STL reader merged them
  EXPECT_EQ(open_and_nonmanifold_edges(stl), std::make_pair(0, 0));
  for (int i = 0; i < stl.panel_count(); ++i) ASSERT_TRUE(stl.is_triangle(i));
  // Normals point the same way, panel by panel: the two triangles' vector areas add up to the
  // quad's, (v1-v0)x(v2-v0) + (v2-v0)x(v3-v0) = (v2-v0)x(v3-v1), to round-off (1e-12 of the area);
  // each triangle's normal is within 13 degrees of its warped quad's (measured minimum cosine 0.977).
  double worst = 0, min_dot = 1;
  for (int i = 0; i < gdf.panel_count(); ++i) {
    const Vec3 q = gdf.normal(i) * gdf.areas(i);
    const Vec3 t = stl.normal(2 * i) * stl.areas(2 * i) + stl.normal(2 * i + 1) * stl.areas(2 * i + 1);
    worst = std::max(worst, (q - t).norm() / gdf.areas(i));
    for (int k = 0; k < 2; ++k) min_dot = std::min(min_dot, gdf.normal(i).dot(stl.normal(2 * i + k)));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(min_dot, 0.97);
  // Same surface: the triangulated area and the tetrahedron volume of the quads equal the STL's
  // (1e-9). The quads are warped, so their flat (diagonal cross product) area differs from the two
  // triangles' at second order: measured 3.6e-4 relative, checked at 1e-3.
  double tri_area = 0;
  for (int i = 0; i < gdf.panel_count(); ++i)
    tri_area += 0.5 * ((gdf.vertex(i, 1) - gdf.vertex(i, 0)).cross(gdf.vertex(i, 2) - gdf.vertex(i, 0)).norm() +
                       (gdf.vertex(i, 2) - gdf.vertex(i, 0)).cross(gdf.vertex(i, 3) - gdf.vertex(i, 0)).norm());
  EXPECT_NEAR(total_area(stl), tri_area, 1e-9 * tri_area);
  EXPECT_NEAR(volume_tetrahedra(stl), volume_tetrahedra(gdf), 1e-9 * volume_tetrahedra(gdf));
  EXPECT_NEAR(total_area(stl), total_area(gdf), 1e-3 * total_area(gdf));
  EXPECT_NEAR(volume(stl), volume(gdf), 1e-3 * volume(gdf));
}

// ------------------------------------------------------------------ round trips

TEST(MeshIoRoundTrip, GdfDatPnlVtkVtpObjGiveIdenticalMeshes) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n512.gdf");
  // The catamaran (warped quads) and the hemisphere (64 triangles at the pole).
  for (const char* source : {"meshes/usvcat_n960.gdf", "meshes/hemisphere_n512.gdf"}) {
    SCOPED_TRACE(source);
    const Mesh m = shared_mesh(source);
    const fs::path d = temp_dir();
    for (const char* name : {"a.gdf", "a.dat", "a.pnl", "a.vtk", "a.vtp", "a.obj"}) {
      seabem::write_mesh(m, d / name);
      const Mesh r = seabem::read_mesh(d / name);
      // OBJ comes back through assimp in single precision.
      const double tol = std::string(name) == "a.obj" ? 1e-6 : 1e-12;
      ASSERT_EQ(r.vertex_count(), m.vertex_count()) << name;
      EXPECT_LE((r.vertices - m.vertices).cwiseAbs().maxCoeff(), tol * m.vertices.cwiseAbs().maxCoeff()) << name;
      EXPECT_EQ(r.faces, m.faces) << name;
      EXPECT_LE((r.areas - m.areas).cwiseAbs().maxCoeff(), tol * m.areas.maxCoeff()) << name;
      EXPECT_EQ(r.name, "a");
    }
    // No temporary files are left behind.
    int files = 0;
    for (const auto& e : fs::directory_iterator(d)) {
      ++files;
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
    }
    EXPECT_EQ(files, 6);
  }
}

TEST(MeshIoRoundTrip, StlTrianglesAndQuadSplit) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.stl");
  const Mesh tri = shared_mesh("meshes/usvcat_n960.stl");
  const fs::path d = temp_dir();
  seabem::write_mesh(tri, d / "t.stl");
  const Mesh r = seabem::read_mesh(d / "t.stl");
  EXPECT_EQ(r.faces, tri.faces);
  EXPECT_LE((r.vertices - tri.vertices).cwiseAbs().maxCoeff(), 1e-12 * tri.vertices.cwiseAbs().maxCoeff());
  EXPECT_LE((r.areas - tri.areas).cwiseAbs().maxCoeff(), 1e-12 * tri.areas.maxCoeff());
  // A quad mesh written as STL: two triangles per quad, same tetrahedron volume.
  const Mesh quads = shared_mesh("meshes/usvcat_n960.gdf");
  seabem::write_mesh(quads, d / "q.stl");
  const Mesh rq = seabem::read_mesh(d / "q.stl");
  EXPECT_EQ(rq.panel_count(), 2 * quads.panel_count());
  EXPECT_NEAR(volume_tetrahedra(rq), volume_tetrahedra(quads), 1e-12 * volume_tetrahedra(quads));
}

TEST(MeshIoRoundTrip, BinaryStlThroughAssimp) {
  // One unit right triangle in the plane z = -1, listed counter-clockwise seen from below (normal -z).
  const fs::path d = temp_dir();
  std::string bin(80, ' ');
  auto put_u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) bin += static_cast<char>((v >> (8 * k)) & 0xff);
  };
  auto put_f = [&](float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put_u32(u);
  };
  put_u32(2);
  const float tris[2][3][3] = {{{0, 0, -1}, {0, 1, -1}, {1, 0, -1}}, {{1, 0, -1}, {0, 1, -1}, {1, 1, -1}}};
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) put_f(0);  // normal (ignored)
    for (const auto& v : t)
      for (float c : v) put_f(c);
    bin += std::string(2, '\0');
  }
  write_file(d / "b.stl", bin);
  const Mesh m = seabem::read_mesh(d / "b.stl");
  ASSERT_EQ(m.panel_count(), 2);
  EXPECT_EQ(m.vertex_count(), 4);  // the two shared vertices are merged
  EXPECT_NEAR(total_area(m), 1.0, 1e-12);
  EXPECT_NEAR(m.normals(0, 2), -1.0, 1e-12);
  EXPECT_NEAR(m.normals(1, 2), -1.0, 1e-12);
}

TEST(MeshIoRoundTrip, ObjPlyOffKeepQuads) {
  // A unit square at z = -1 as one quad, normal -z (vertices counter-clockwise seen from below).
  const fs::path d = temp_dir();
  write_file(d / "q.obj", "v 0 0 -1\nv 0 1 -1\nv 1 1 -1\nv 1 0 -1\nf 1 2 3 4\n");
  write_file(d / "q.off", "OFF\n4 1 0\n0 0 -1\n0 1 -1\n1 1 -1\n1 0 -1\n4 0 1 2 3\n");
  write_file(d / "q.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 -1\n0 1 -1\n1 1 -1\n1 0 -1\n4 0 "
             "1 2 3\n");
  for (const char* name : {"q.obj", "q.off", "q.ply"}) {
    const Mesh m = seabem::read_mesh(d / name);
    ASSERT_EQ(m.panel_count(), 1) << name;
    EXPECT_FALSE(m.is_triangle(0)) << name;
    EXPECT_NEAR(m.areas(0), 1.0, 1e-12) << name;
    EXPECT_NEAR(m.normals(0, 2), -1.0, 1e-12) << name;
  }
}

// OFF as writers make it (Geomview's grammar): comments, blank lines, counts on the keyword line,
// colours after a vertex (COFF) and after a face, points and lines skipped; read in double precision.
TEST(MeshIoFormats, OffVariantsAndDoublePrecision) {
  const fs::path d = temp_dir();
  write_file(d / "c.off",
             "# a comment line\nCOFF 5 3 0  # counts on the keyword line\n\n"
             "0 0 -1.000000000123 255 0 0 255\n0 1 -1 0 255 0 255\n1 1 -1 0 0 255 255\n1 0 -1 1 1 1 1\n"
             "0.5 0.5 -1 0 0 0 0\n4 0 1 2 3 0.5 0.5 0.5\n1 4\n2 0 4 # a line\n");
  const Mesh m = seabem::read_mesh(d / "c.off");
  ASSERT_EQ(m.panel_count(), 1);
  EXPECT_NEAR(m.areas(0), 1.0, 1e-12);
  EXPECT_NEAR(m.normals(0, 2), -1.0, 1e-12);
  double zmin = 0;
  for (int v = 0; v < m.vertex_count(); ++v) zmin = std::min(zmin, m.vertices(v, 2));
  EXPECT_EQ(zmin, -1.000000000123);  // single precision (assimp) would give -1
  write_file(d / "cr.off", "OFF\r3 1 0\r0 0 -1\r1 0 -1\r\n0 1 -1\r3 0 1 2\r");
  EXPECT_EQ(seabem::read_mesh(d / "cr.off").panel_count(), 1);
  write_file(d / "4d.off", "4OFF\n3 1 0\n");
  expect_input_error([&] { seabem::read_mesh(d / "4d.off"); }, d / "4d.off", 1, "only 3D OFF");
}

TEST(MeshIoRoundTrip, VtkKeepsZonesAndBodiesAndWritesFields) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/cylinder_n1200.gdf");
  Mesh m = shared_mesh("meshes/cylinder_n1200.gdf");
  for (int i = 0; i < m.panel_count(); ++i) {
    m.zones[static_cast<std::size_t>(i)] = static_cast<seabem::Zone>(i % 3);
    m.bodies(i) = i % 2;
  }
  const Eigen::Index n = m.panel_count();
  Eigen::VectorXd p = m.centroids.col(2);
  Eigen::VectorXcd c(n);
  for (Eigen::Index i = 0; i < n; ++i) c(i) = std::complex<double>(3.0, 4.0) * static_cast<double>(i);
  const std::vector<seabem::PanelField> fields{
      {"pressure", p}, {"potential", c}, {"normal", seabem::Points(m.normals)}};
  const fs::path d = temp_dir();
  for (const char* name : {"f.vtk", "f.vtp"}) {
    seabem::write_vtk(d / name, m, fields);
    const Mesh r = seabem::read_mesh(d / name);
    EXPECT_EQ(r.faces, m.faces) << name;
    EXPECT_EQ(r.zones, m.zones) << name;
    EXPECT_EQ(r.bodies, m.bodies) << name;
    std::ifstream in(d / name);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* key : {"pressure", "potential_re", "potential_im", "potential_abs", "normal", "zone", "body"})
      EXPECT_NE(text.find(key), std::string::npos) << name << " lacks " << key;
    // |3 + 4i| x 7 = 35 is written for panel 7's potential_abs.
    EXPECT_NE(text.find("\n35\n"), std::string::npos) << name;
  }
  // A field of the wrong length is refused before anything is written.
  EXPECT_THROW(seabem::write_vtk(d / "bad.vtk", m, {{"short", Eigen::VectorXd(3)}}), seabem::Error);
  EXPECT_FALSE(fs::exists(d / "bad.vtk"));
}

// ------------------------------------------------------------------ symmetry and units

TEST(MeshIoSymmetry, HalfCatamaranWithIsyAndQuarterHemisphereWithIsxIsy) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n512.gdf");
  const fs::path d = temp_dir();
  struct Case {
    const char* file;
    bool xz, yz;
    const char* out;
  };
  for (const Case& c : {Case{"meshes/usvcat_n960.gdf", true, false, "half.gdf"},
                        Case{"meshes/usvcat_n960.gdf", true, false, "half.dat"},
                        Case{"meshes/usvcat_n960.gdf", true, false, "half.pnl"},
                        Case{"meshes/hemisphere_n512.gdf", true, true, "quarter.gdf"},
                        Case{"meshes/hemisphere_n512.gdf", true, true, "quarter.pnl"}}) {
    const Mesh full = shared_mesh(c.file);
    std::vector<int> keep;
    for (int i = 0; i < full.panel_count(); ++i)
      if ((!c.xz || full.centroids(i, 1) > 0) && (!c.yz || full.centroids(i, 0) > 0)) keep.push_back(i);
    Mesh part = seabem::subset(full, keep);
    part.symmetry = {c.xz, c.yz};
    const int factor = (c.xz ? 2 : 1) * (c.yz ? 2 : 1);
    ASSERT_EQ(factor * part.panel_count(), full.panel_count()) << c.file;
    seabem::write_mesh(part, d / c.out);

    const Mesh expanded = seabem::read_mesh(d / c.out);
    EXPECT_EQ(expanded.panel_count(), full.panel_count()) << c.out;
    EXPECT_EQ(expanded.symmetry, seabem::Symmetry{}) << c.out;
    EXPECT_NEAR(volume(expanded), volume(full), 1e-12 * volume(full)) << c.out;
    EXPECT_NEAR(total_area(expanded), total_area(full), 1e-12 * total_area(full)) << c.out;

    seabem::ReadOptions keep_half;
    keep_half.expand_symmetry = false;
    const auto half = seabem::read_mesh_with_info(d / c.out, keep_half);
    EXPECT_EQ(half.mesh.panel_count(), part.panel_count()) << c.out;
    EXPECT_EQ(half.mesh.symmetry.xz, c.xz) << c.out;
    EXPECT_EQ(half.mesh.symmetry.yz, c.yz) << c.out;
    EXPECT_EQ(half.info.symmetry, half.mesh.symmetry) << c.out;
    EXPECT_NEAR(factor * volume(half.mesh), volume(full), 1e-12 * volume(full)) << c.out;
  }
  // NEMOH stores only the y = 0 plane, VTK none: refused rather than silently dropped.
  Mesh quarter = seabem::read_mesh(d / "quarter.gdf", {.expand_symmetry = false});
  EXPECT_THROW(seabem::write_mesh(quarter, d / "q.dat"), seabem::Error);
  EXPECT_THROW(seabem::write_mesh(quarter, d / "q.vtk"), seabem::Error);
  EXPECT_THROW(seabem::write_mesh(quarter, d / "q.stl"), seabem::Error);
}

TEST(MeshIoUnits, MillimetreFileWithLengthScale) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n960.gdf");
  const Mesh m = shared_mesh("meshes/usvcat_n960.gdf");
  const fs::path d = temp_dir();
  seabem::write_mesh(seabem::scaled(m, 1000.0), d / "mm.gdf");
  seabem::ReadOptions o;
  o.length_scale = 1e-3;
  const Mesh r = seabem::read_mesh(d / "mm.gdf", o);
  EXPECT_LE((r.areas - m.areas).cwiseAbs().maxCoeff(), 1e-12 * m.areas.maxCoeff());
  EXPECT_LE((r.vertices - m.vertices).cwiseAbs().maxCoeff(), 1e-12 * m.vertices.cwiseAbs().maxCoeff());
  EXPECT_EQ(r.faces, m.faces);
  o.length_scale = -1;
  EXPECT_THROW(seabem::read_mesh(d / "mm.gdf", o), InputError);
}

// ------------------------------------------------------------------ hand-made files

TEST(MeshIoGdf, NumbersAsAStreamTrianglesAndMerging) {
  const fs::path d = temp_dir();
  // Two panels sharing an edge, coordinates spread freely over lines; the second is a triangle
  // written as a quad with its first vertex repeated at the end. Fortran D exponents accepted.
  const fs::path f = write_file(d / "two.gdf",
                                std::string("two panels\n 1.0 9.81  ULEN GRAV\n 0 1  ISX ISY\n 2\n") +
                                    "0 0 -1  0 1 -1  1 1 -1  1 0 -1\n"           // unit square at z = -1, normal -z
                                    "1 0 -1\n 1 1 -1 2.0D+00\n0 -1  1 0 -1\n");  // triangle (1,0) (1,1) (2,0), v3 = v0
  seabem::ReadOptions o;
  o.expand_symmetry = false;
  const auto r = seabem::read_mesh_with_info(f, o);
  const Mesh& m = r.mesh;
  ASSERT_EQ(m.panel_count(), 2);
  EXPECT_FALSE(m.is_triangle(0));
  EXPECT_TRUE(m.is_triangle(1));
  EXPECT_EQ(m.vertex_count(), 5);
  EXPECT_NEAR(m.areas(0), 1.0, 1e-15);
  EXPECT_NEAR(m.areas(1), 0.5, 1e-15);
  EXPECT_NEAR(m.normals(1, 2), -1.0, 1e-15);
  EXPECT_TRUE(m.symmetry.xz);
  EXPECT_FALSE(m.symmetry.yz);
  EXPECT_EQ(r.info.header, "two panels");
  EXPECT_EQ(r.info.gravity, 9.81);
  EXPECT_EQ(r.info.vertices_in_file, 8);
  // Vertices differing by less than the merge tolerance (1e-7 of the size) are merged; with a
  // zero tolerance only exact duplicates are.
  const fs::path g = write_file(d / "near.gdf", std::string(kGdfHeader) +
                                                    " 2\n0 0 -1  0 1 -1  1 1 -1  1 0 -1\n"
                                                    "1 1e-9 -1  1 1 -1  2 1 -1  2 0 -1\n");
  EXPECT_EQ(seabem::read_mesh(g).vertex_count(), 6);
  EXPECT_EQ(seabem::read_mesh(g, {.merge_tolerance = 0}).vertex_count(), 7);
}

TEST(MeshIoVtk, ReadsVtk9LegacyLayoutWithMetadata) {
  // ParaView 5.10 / VTK 9 writes legacy files in version 5.1: OFFSETS / CONNECTIVITY and
  // METADATA blocks. A unit square (normal -z) and a triangle.
  const fs::path d = temp_dir();
  const fs::path f = write_file(d / "v51.vtk",
                                "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET POLYDATA\n"
                                "POINTS 5 float\n0 0 -1 0 1 -1 1 1 -1\n1 0 -1 2 0 -1\n"
                                "METADATA\nINFORMATION 0\n\n"
                                "POLYGONS 3 7\nOFFSETS vtktypeint64\n0 4 7\nCONNECTIVITY vtktypeint64\n0 1 2 3\n3 2 4\n"
                                "CELL_DATA 2\nFIELD FieldData 1\nPressure 1 2 double\n1.5 2.5\n");
  const Mesh m = seabem::read_mesh(f);
  ASSERT_EQ(m.panel_count(), 2);
  EXPECT_FALSE(m.is_triangle(0));
  EXPECT_TRUE(m.is_triangle(1));
  EXPECT_NEAR(m.areas(0), 1.0, 1e-15);
  EXPECT_NEAR(m.areas(1), 0.5, 1e-15);
  EXPECT_NEAR(m.normals(0, 2), -1.0, 1e-15);
  EXPECT_NEAR(m.normals(1, 2), -1.0, 1e-15);
}

TEST(MeshIoHams, ReadsHamsLayoutWithTriangleAndSymmetry) {
  const fs::path d = temp_dir();
  const fs::path f = write_file(d / "HullMesh.pnl",
                                "    --------------Hull Mesh File---------------\n\n"
                                "    # Number of Panels, Nodes, X-Symmetry and Y-Symmetry\n"
                                "         2         5         0         1\n\n"
                                "    #Start Definition of Node Coordinates     ! node_number   x   y   z\n"
                                "    1   0.0 1.0 -1.0\n    2   0.0 2.0 -1.0\n    3   1.0 2.0 -1.0\n"
                                "    4   1.0 1.0 -1.0\n    5   2.0 1.0 -1.0\n"
                                "    #End Definition of Node Coordinates\n\n"
                                "    #Start Definition of Node Relations   ! panel_number  number_of_vertices   ...\n"
                                "    1   4   1 2 3 4\n    2   3   4 3 5\n"
                                "    #End Definition of Node Relations\n");
  const auto r = seabem::read_mesh_with_info(f, {.expand_symmetry = false});
  ASSERT_EQ(r.mesh.panel_count(), 2);
  EXPECT_TRUE(r.mesh.is_triangle(1));
  EXPECT_TRUE(r.mesh.symmetry.xz);
  EXPECT_EQ(r.info.header, "--------------Hull Mesh File---------------");
  EXPECT_NEAR(r.mesh.areas.sum(), 1.5, 1e-15);
  EXPECT_NEAR(r.mesh.normals(0, 2), -1.0, 1e-15);
  const Mesh full = seabem::read_mesh(f);
  EXPECT_EQ(full.panel_count(), 4);
  EXPECT_NEAR(full.normals.col(2).sum(), -4.0, 1e-14);  // the mirror images still face down
}

// ------------------------------------------------------------------ bad input

TEST(MeshIoBadInput, MissingEmptyAndUnknown) {
  const fs::path d = temp_dir();
  expect_input_error([&] { seabem::read_mesh(d / "nothing.gdf"); }, d / "nothing.gdf", 0, "not found");
  expect_input_error([&] { seabem::read_mesh(d / "nothing.stl"); }, d / "nothing.stl", 0, "not found");
  for (const char* name : {"e.gdf", "e.dat", "e.pnl", "e.vtk", "e.vtp", "e.stl"}) {
    write_file(d / name, "");
    expect_input_error([&] { seabem::read_mesh(d / name); }, d / name, 1, "empty");
  }
  write_file(d / "mesh.xyz", "1 2 3\n");
  expect_input_error([&] { seabem::read_mesh(d / "mesh.xyz"); }, d / "mesh.xyz", 0, "unknown mesh file extension");
  write_file(d / "garbage.obj", "this is not\nan obj file at all\n");
  EXPECT_THROW(seabem::read_mesh(d / "garbage.obj"), InputError);
}

TEST(MeshIoBadInput, GdfTruncatedWrongCountsNanTextFlags) {
  const fs::path d = temp_dir();
  const std::string panel = "0 0 -1  0 1 -1  1 1 -1  1 0 -1\n";
  struct Case {
    const char* name;
    std::string text;
    int line;
    const char* fragment;
  };
  const Case cases[] = {
      // Long enough for NPAN = 2 by its size (at least 2 bytes a number), cut off in panel 2.
      {"truncated.gdf", std::string(kGdfHeader) + " 2\n" + panel + "1.00 0.00 -1.00  1.00 1.00 -1.00\n", 6,
       "end of file"},
      // NPAN is checked against the file's size before anything is allocated from it.
      {"npan_2e9.gdf", std::string(kGdfHeader) + " 2000000000\n" + panel, 4, "(a wrong count, or a truncated file)"},
      {"too_few_npan.gdf", std::string(kGdfHeader) + " 1\n" + panel + panel, 6, "NPAN"},
      {"nan.gdf", std::string(kGdfHeader) + " 1\n0 0 -1\n0 nan -1\n1 1 -1 1 0 -1\n", 6, "nan"},
      {"inf.gdf", std::string(kGdfHeader) + " 1\n0 0 -1\n0 1 -inf\n1 1 -1 1 0 -1\n", 6, "-inf"},
      {"text.gdf", std::string(kGdfHeader) + " 1\n0 0 -1\n0 1 -1\n1 one -1 1 0 -1\n", 7, "'one'"},
      {"overflow.gdf", std::string(kGdfHeader) + " 1\n0 0 -1\n0 1 -1e999\n1 1 -1 1 0 -1\n", 6, "finite"},
      {"isx.gdf", "t\n 1.0 9.81\n 2 0\n 1\n" + panel, 3, "ISX"},
      {"npan.gdf", std::string(kGdfHeader) + " many\n" + panel, 4, "NPAN"},
      {"npan0.gdf", std::string(kGdfHeader) + " 0\n", 4, "NPAN > 0"},
      {"ulen.gdf", "t\n one 9.81\n 0 0\n 1\n" + panel, 2, "ULEN"},
      {"header_only.gdf", "just a title\n", 1, "ULEN"},
  };
  for (const Case& c : cases) {
    write_file(d / c.name, c.text);
    expect_input_error([&] { seabem::read_mesh(d / c.name); }, d / c.name, c.line, c.fragment);
  }
  // The column is reported too: 'one' starts in column 3 of line 7.
  try {
    seabem::read_mesh(d / "text.gdf");
  } catch (const InputError& e) {
    EXPECT_EQ(e.column(), 3);
    EXPECT_NE(std::string(e.what()).find("text.gdf:7:3:"), std::string::npos) << e.what();
  }
}

TEST(MeshIoBadInput, NemohHamsVtkStl) {
  const fs::path d = temp_dir();
  const std::string nodes = "2 0\n1 0 0 -1\n2 0 1 -1\n3 1 1 -1\n4 1 0 -1\n0 0. 0. 0.\n";
  const std::string pnl_head = "  --- Hull Mesh File ---\n  # Number of Panels, Nodes, X-Symmetry and Y-Symmetry\n";
  struct Case {
    const char* name;
    std::string text;
    int line;
    const char* fragment;
  };
  const Case cases[] = {
      {"header.dat", "3 0\n" + nodes.substr(4), 1, "2 ISYM"},
      {"isym.dat", "2 5\n" + nodes.substr(4), 1, "ISYM"},
      {"no_end.dat", nodes + "1 2 3 4\n", 7, "end of file"},
      {"bad_node.dat", nodes + "1 2 3 9\n0 0 0 0\n", 7, "node 9"},
      {"short_node.dat", "2 0\n1 0 0\n", 2, "4 numbers"},
      {"text.dat", "2 0\n1 0 zero -1\n", 2, "'zero'"},
      {"nan.dat", "2 0\n1 0 0 NaN\n", 2, "NaN"},
      {"few_nodes.pnl", pnl_head + " 1 5 0 0\n 1 0 0 -1\n 2 0 1 -1\n 3 1 1 -1\n 4 1 0 -1\n 1 4 1 2 3 4\n", 8,
       "node 5 of 5"},
      {"few_panels.pnl", pnl_head + " 2 4 0 0\n 1 0 0 -1\n 2 0 1 -1\n 3 1 1 -1\n 4 1 0 -1\n 1 4 1 2 3 4\n", 8,
       "panel 2 of 2"},
      {"nv.pnl", pnl_head + " 1 4 0 0\n 1 0 0 -1\n 2 0 1 -1\n 3 1 1 -1\n 4 1 0 -1\n 1 5 1 2 3 4\n", 8, "3 or 4"},
      {"more.pnl", pnl_head + " 1 4 0 0\n 1 0 0 -1\n 2 0 1 -1\n 3 1 1 -1\n 4 1 0 -1\n 1 4 1 2 3 4\n 2 4 1 2 3 4\n", 9,
       "panel count"},
      {"index.vtk",
       "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0\n1 0 0\n0 1 0\n"
       "POLYGONS 1 4\n3 0 1 7\n",
       10, "out of range"},
      {"binary.vtk", "# vtk DataFile Version 3.0\nt\nBINARY\n", 3, "ASCII"},
      {"trunc.stl", "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0\n", 5, "end of file"},
      {"word.stl", "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertx 1 0 0\n", 5, "'vertex'"},
  };
  for (const Case& c : cases) {
    write_file(d / c.name, c.text);
    expect_input_error([&] { seabem::read_mesh(d / c.name); }, d / c.name, c.line, c.fragment);
  }
  write_file(
      d / "ascii.vtp",
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\">\n<PolyData>\n<Piece NumberOfPoints=\"3\" "
      "NumberOfPolys=\"1\">\n"
      "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">AAAA</DataArray>\n</Points>\n"
      "</Piece></PolyData></VTKFile>\n");
  expect_input_error([&] { seabem::read_mesh(d / "ascii.vtp"); }, d / "ascii.vtp", 6, "ascii");
}

// Header counts larger than the file can hold are errors at the count, before any allocation (the
// regression seeds of the mesh fuzzers, tests/fuzz/corpus; 2e9 items would take tens of GB).
TEST(MeshIoBadInput, HeaderCountsBeyondTheFileSizeAreErrorsAtTheCount) {
  const fs::path corpus = fs::path(SEABEM_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
  const fs::path d = temp_dir();
  struct Case {
    const char* seed;
    const char* name;
    int line;
    const char* fragment;
  };
  const Case cases[] = {
      {"mesh_gdf/npan_2e9.gdf", "npan.gdf", 4, "declares 2000000000 panels"},
      {"mesh_vtk/points_2e9.vtk", "points.vtk", 5, "declares 2000000000 points"},
      {"mesh_vtp/number_of_points_2e9.vtp", "points.vtp", 4, "declares 2000000000 points"},
      {"mesh_vtp/number_of_polys_2e9.vtp", "polys.vtp", 60, "declares 2000000000 values"},
  };
  for (const Case& c : cases) {
    fs::copy_file(corpus / c.seed, d / c.name, fs::copy_options::overwrite_existing);
    expect_input_error([&] { seabem::read_mesh(d / c.name); }, d / c.name, c.line, c.fragment);
  }
}

TEST(MeshIoWrite, FailedWriteLeavesNoFile) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/hemisphere_n512.gdf");
  const Mesh m = shared_mesh("meshes/hemisphere_n512.gdf");
  const fs::path d = temp_dir();
  // Target folder does not exist.
  EXPECT_THROW(seabem::write_mesh(m, d / "no" / "such" / "dir.gdf"), seabem::Error);
  // Target is a folder: the rename fails, the temporary file is removed.
  fs::create_directories(d / "folder.gdf" / "x");
  EXPECT_THROW(seabem::write_mesh(m, d / "folder.gdf"), seabem::Error);
  for (const auto& e : fs::directory_iterator(d))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  // Unknown output format.
  EXPECT_THROW(seabem::write_mesh(m, d / "m.xyz"), seabem::Error);
  EXPECT_FALSE(fs::exists(d / "m.xyz"));
}

// Header counts are checked against what the rest of the file can hold before anything is allocated
// from them: each case must fail at the header's line within a second (the unguarded readers took
// 11 s and 1.2 GB for NPAN 1e7, minutes for the PLY), naming the file.
TEST(MeshIoBadInput, HeaderCountsCheckedAgainstTheFileSizeFast) {
  const fs::path d = temp_dir();
  const std::string panel = "0 0 -1  0 1 -1  1 1 -1  1 0 -1\n";
  const std::string vtk_head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n";
  const std::string ply_xyz = "property float x\nproperty float y\nproperty float z\n";
  struct Case {
    const char* name;
    std::string text;
    int line;
    const char* fragment;
  };
  const Case cases[] = {
      {"npan2e9.gdf", std::string(kGdfHeader) + " 2000000000\n" + panel, 4, "declares 2000000000 panels"},
      {"npan1e7.gdf", std::string(kGdfHeader) + " 10000000\n" + panel, 4, "declares 10000000 panels"},
      {"points.vtk", vtk_head + "POINTS 100000000 double\n0 0 0\n", 5, "declares 100000000 points"},
      {"polygons.vtk",
       vtk_head + "POINTS 3 double\n0 0 0\n1 0 0\n0 1 0\nPOLYGONS 2 400000000\nOFFSETS vtktypeint64\n0 3\n"
                  "CONNECTIVITY vtktypeint64\n0 1 2\n",
       13, "declares 400000000 values"},
      {"v.ply", "ply\nformat ascii 1.0\nelement vertex 100000000\n" + ply_xyz + "end_header\n0 0 0\n", 7,
       "100000000 vertex elements"},
      {"b.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + ply_xyz +
           "element face 1000000\nproperty list uchar int vertex_indices\nend_header\n" + std::string(36, '\0'),
       9, "1000000 face elements"},
      {"h.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + ply_xyz, 6, "end_header"},
      {"c.off", "OFF\n100000000 1 0\n0 0 0\n", 2, "100000001 vertices and faces"},
      {"garbage.off", "\x7f\x45\x4c\x46 binary garbage \x01\x02\x03 and more text", 1, "expected 'OFF'"},
      {"text.off", "OFF\nmany 1 0\n", 2, "OFF vertex count"},
      // Face lines assimp does not check (found by fuzzing: both crashed its importer): a negative
      // vertex index in an ASCII PLY, a face whose indices run short in an OFF file.
      {"negative_index.ply",
       "ply\nformat ascii 1.0\nelement vertex 4\n" + ply_xyz +
           "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 "
           "-1\n3 0 1 2\n3 -1 -2 3\n",
       15, "vertex indices from 0 to 3"},
      {"binary_index.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + ply_xyz +
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + std::string(36, '\0') +
           std::string("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x07\x00\x00\x00", 13),
       0, "vertex index 7 is outside 0 to 2"},
      // OFF is read by us (io_off.cpp): fuzzing crashed assimp's importer with these.
      {"short_face.off", "OFF\n3 1 0\n0 0 -1\n1 0 -1\n0 1 -1\n3 0 -q 2\n", 6, "a vertex index"},
      {"few_counts.off", "OFF\n1 1\n0 0-6.   0 1\n0 0-6.   0\r\r\r\r#\r\n", 2, "at least 3 vertices"},
      {"joined.off", "OFF\n3 1\n0 0-6. 0\n1 0 -1\n0 1 -1\n3 0 1 2\n", 3, "a vertex coordinate"},
      {"index.off", "OFF\n3 1 0\n0 0 -1\n1 0 -1\n0 1 -1\n3 0 1 3\n", 6, "from 0 to 2"},
      {"pentagon.off", "OFF 5 1 0\n0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n0 .5 -1\n5 0 1 2 3 4\n", 7, "triangles or"},
      {"trailing.off", "OFF\n3 1 0\n0 0 -1\n1 0 -1\n0 1 -1\n3 0 1 2\n3 0 1 2\n", 7, "end of the file"},
      {"short.off", "OFF\n3 2 0\n0 0 -1\n1 0 -1\n0 1 -1\n3 0 1 2\n", 6, "face 2 of 2"},
      {"joined.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\n" + ply_xyz +
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0-6. 0\n1 0 -1\n0 1 -1\n3 0 1 2\n",
       10, "found '0-6.'"},
  };
  for (const Case& c : cases) {
    write_file(d / c.name, c.text);
    const auto start = std::chrono::steady_clock::now();
    expect_input_error([&] { seabem::read_mesh(d / c.name); }, d / c.name, c.line, c.fragment);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0) << c.name;
  }
}

// A format given explicitly is read whatever the extension; Auto goes by the extension.
TEST(MeshIoFormats, ExplicitFormatWinsOverTheExtension) {
  const fs::path d = temp_dir();
  const std::string gdf = std::string(kGdfHeader) + " 1\n0 0 -1  0 1 -1  1 1 -1  1 0 -1\n";
  write_file(d / "hull.hull", gdf);
  seabem::ReadOptions o;
  o.format = seabem::MeshFormat::Gdf;
  EXPECT_EQ(seabem::read_mesh(d / "hull.hull", o).panel_count(), 1);
  expect_input_error([&] { seabem::read_mesh(d / "hull.hull"); }, d / "hull.hull", 0, "format word");
  write_file(d / "quad.txt", "OFF\n4 1 0\n0 0 -1\n0 1 -1\n1 1 -1\n1 0 -1\n4 0 1 2 3\n");
  o.format = seabem::MeshFormat::Off;
  EXPECT_EQ(seabem::read_mesh(d / "quad.txt", o).panel_count(), 1);
  EXPECT_EQ(seabem::format_from_name("GDF"), seabem::MeshFormat::Gdf);
  EXPECT_EQ(seabem::format_from_name("dat"), seabem::MeshFormat::NemohDat);
  EXPECT_EQ(seabem::format_from_name("auto"), seabem::MeshFormat::Auto);
  EXPECT_EQ(seabem::format_from_name("ply"), seabem::MeshFormat::Ply);
  EXPECT_EQ(seabem::format_from_extension("x.OFF"), seabem::MeshFormat::Off);
}
