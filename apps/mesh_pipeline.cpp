// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_pipeline.hpp"

#include "seabem/mesh/remesh.hpp"

#include <fmt/format.h>
#include <algorithm>

#include "seabem/error.hpp"

namespace seabem::app {
namespace {

/// "lines 12, 14 and 20" (at most ten, then "and N more") of the panels' cards.
std::string lines_of(const MeshOrigin& origin, const std::vector<int>& panels) {
  std::string s;
  const std::size_t shown = std::min<std::size_t>(panels.size(), 10);
  for (std::size_t k = 0; k < shown; ++k) {
    const auto p = static_cast<std::size_t>(panels[k]);
    const int line = p < origin.panel_lines.size() ? origin.panel_lines[p] : 0;
    s += (k == 0 ? "" : k + 1 == shown && shown == panels.size() ? " and " : ", ") + std::to_string(line);
  }
  if (panels.size() > shown) s += fmt::format(" and {} more", panels.size() - shown);
  return (panels.size() == 1 ? "line " : "lines ") + s;
}

/// The error of a mesh with bad geometry: at the mesh file, or (a mesh written from a user's file)
/// at the line of the first panel concerned in that file, naming the lines of every panel concerned.
[[noreturn]] void bad_mesh(const std::filesystem::path& file, const MeshOrigin* origin, const std::string& problems,
                           const QualityReport& q) {
  if (!origin) throw InputError(file.string(), "bad mesh: " + problems);
  struct Group {
    const std::vector<int>* panels;
    const char* what;
  };
  const Group groups[] = {{&q.open_edge_panels, "an edge that no other element shares (a hole)"},
                          {&q.inconsistent_edge_panels,
                           "an edge its neighbour runs the same way (nodes not anticlockwise seen from the "
                           "fluid, or the neighbour's are not)"},
                          {&q.non_manifold_edge_panels, "an edge shared by more than two elements"}};
  std::string where;
  int first = 0;
  for (const auto& g : groups) {
    if (g.panels->empty()) continue;
    where += fmt::format("; elements with {}: {}", g.what, lines_of(*origin, *g.panels));
    const auto p = static_cast<std::size_t>(g.panels->front());
    const int line = p < origin->panel_lines.size() ? origin->panel_lines[p] : 0;
    if (line > 0 && (first == 0 || line < first)) first = line;
  }
  throw InputError(origin->file.string(), first > 0 ? first : origin->line, first > 0 ? 21 : 0,
                   fmt::format("bad panels of {}: {}{}", origin->what, problems, where));
}

/// The error of a mesh without a panel below z = 0, at the mesh file or the user's card.
[[noreturn]] void nothing_wetted(const std::filesystem::path& file, const MeshOrigin* origin) {
  const std::string msg = "no panel lies below the waterline z = 0: check the draft / transform";
  if (!origin) throw InputError(file.string(), msg);
  throw InputError(origin->file.string(), origin->line, 0, origin->what + ": " + msg);
}

}  // namespace

PreparedMesh prepare_mesh(const std::filesystem::path& file, const PrepareOptions& o) {
  ReadOptions ro;
  ro.length_scale = o.length_scale;
  ro.format = o.format;
  ro.expand_symmetry = o.expand_symmetry;
  Mesh m = o.panels ? *o.panels : read_mesh(file, ro);
  if (!o.rotation.isIdentity() || !o.translation.isZero()) m = transformed(m, o.rotation, o.translation);
  if (o.draft > 0 && m.vertex_count() > 0) {
    const double zmin = m.vertices.col(2).minCoeff();
    m = transformed(m, Eigen::Matrix3d::Identity(), Vec3(0, 0, -o.draft - zmin));
  }
  PreparedMesh p;
  if (o.remesh_size > 0) {
    RemeshOptions ro;
    ro.target_size = o.remesh_size;
    ro.feature_angle_deg = o.remesh_feature_deg;
    ro.max_turn_deg = o.remesh_max_turn_deg;
    try {
      const RemeshResult r = remesh(m, ro);
      p.warnings.push_back(fmt::format("remeshed (RMSH {:g}): {} panels in, {} triangles out, edges median {:.3g} m",
                                       o.remesh_size, r.input_panels, r.mesh.panel_count(), r.median_edge));
      for (const auto& w : r.warnings) p.warnings.push_back("remeshing: " + w);
      m = r.mesh;
    } catch (const Error& e) {
      bad_mesh(file, o.origin, e.what(), {});
    }
  }
  p.free_surface = classify_free_surface(m);
  if (p.free_surface.snapped_vertices > 0)
    p.warnings.push_back(std::to_string(p.free_surface.snapped_vertices) +
                         " vertices within 1e-6 of the mesh size of the waterline z = 0 snapped onto it");
  if (p.free_surface.lid_panels > 0)
    p.warnings.push_back(std::to_string(p.free_surface.lid_panels) +
                         " panels lie in the free surface z = 0: taken as interior free-surface (lid) panels, which "
                         "remove the irregular frequencies (as WAMIT's IRR = 1); they are not hull and not in the "
                         "hydrostatics");
  // Is the mesh a closed hull (deck included), or an already-open wetted surface?
  bool above = false;
  for (int i = 0; i < m.vertex_count() && !above; ++i)
    above = m.vertices(i, 2) > 1e-9 * (1 + m.vertices.cwiseAbs().maxCoeff());
  p.was_closed = above;
  QualityOptions qo;
  qo.closed = above;  // a hull with a deck must be watertight
  qo.g = o.g;
  CheckedMesh checked = check_and_orient(m, qo);
  p.input_quality = checked.report;
  // Bad geometry is an error before any physics: mixed normals, holes, non-manifold edges.
  std::string problems;
  for (const auto& e : checked.report.errors) problems += (problems.empty() ? "" : "; ") + e;
  if (!above && checked.report.boundary_edges_off_waterline > 0)
    problems += (problems.empty() ? "" : "; ") + std::to_string(checked.report.boundary_edges_off_waterline) +
                " boundary edges away from the waterline z = 0: the wetted surface has holes";
  if (!problems.empty()) bad_mesh(file, o.origin, problems, checked.report);
  m = checked.mesh;
  for (const auto& w : checked.report.warnings)
    // A closed hull reaches above z = 0 by design: the split below assigns the zones.
    if (!(above && o.split && w.find("above the waterline") != std::string::npos)) p.warnings.push_back(w);
  if (o.split && above) {
    p.split_info = split_at_waterline(m);
    m = p.split_info.mesh;
    for (const auto& w : p.split_info.warnings) p.warnings.push_back(w);
  }
  m = label_bodies(m, &p.hulls);
  p.mesh = m;
  p.wetted = wetted_part(m);
  if (p.wetted.panel_count() == 0) nothing_wetted(file, o.origin);
  QualityOptions wq;
  wq.closed = false;
  wq.omega_max = o.omega_max;
  wq.g = o.g;
  p.wetted_quality = check_quality(p.wetted, wq);
  for (const auto& w : p.wetted_quality.warnings) p.warnings.push_back("wetted surface: " + w);
  for (const auto& e : p.wetted_quality.errors) p.warnings.push_back("wetted surface: " + e);
  return p;
}

}  // namespace seabem::app
