// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_pipeline.hpp"

#include "seabem/error.hpp"

namespace seabem::app {

PreparedMesh prepare_mesh(const std::filesystem::path& file, const PrepareOptions& o) {
  ReadOptions ro;
  ro.length_scale = o.length_scale;
  ro.format = o.format;
  ro.expand_symmetry = o.expand_symmetry;
  Mesh m = read_mesh(file, ro);
  if (!o.rotation.isIdentity() || !o.translation.isZero()) m = transformed(m, o.rotation, o.translation);
  if (o.draft > 0 && m.vertex_count() > 0) {
    const double zmin = m.vertices.col(2).minCoeff();
    m = transformed(m, Eigen::Matrix3d::Identity(), Vec3(0, 0, -o.draft - zmin));
  }
  PreparedMesh p;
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
  if (!problems.empty()) throw InputError(file.string(), "bad mesh: " + problems);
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
  if (p.wetted.panel_count() == 0)
    throw InputError(file.string(), "no panel lies below the waterline z = 0: check the draft / transform");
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
