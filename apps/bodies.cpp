// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "checks.hpp"
#include "mesh_pipeline.hpp"
#include "seabem/error.hpp"

namespace seabem::app {
namespace {

/// The wetted and the all-zones mesh of a body: its MESH cards concatenated.
void read_meshes(const RunConfig& cfg, PreparedBody& b) {
  bool first = true;
  for (const auto& ms : b.spec.meshes) {
    PrepareOptions po;
    po.length_scale = ms.length_scale;
    po.format = format_from_name(ms.format);
    po.rotation = Eigen::AngleAxisd(ms.yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                  heel_trim_rotation(ms.heel_deg, ms.trim_deg);
    po.translation = ms.translation - Vec3(0, 0, cfg.waterline_z);
    po.split = ms.split_at_waterline;
    po.remesh_size = ms.remesh_size;
    po.remesh_feature_deg = ms.remesh_feature_deg;
    po.remesh_max_turn_deg = ms.remesh_max_turn_deg;
    po.g = cfg.g;
    if (!std::isnan(ms.draft)) po.draft = ms.draft;
    if (ms.origin) po.origin = &*ms.origin;
    po.panels = ms.panels.get();
    PreparedMesh p;  // (the panels against the wavelength: resolution_warnings, for every frequency unit)
    try {
      p = prepare_mesh(ms.file, po);
    } catch (const InputError& e) {
      if (ms.origin) throw;  // already at the user's own file and line
      throw InputError(e.file(), e.line(), e.column(),
                       e.message() + fmt::format(" (mesh of the MESH card at {}:{})", cfg.deck.string(), ms.line));
    }
    const std::string where = fmt::format("MESH {} (line {}): ", ms.file.filename().string(), ms.line);
    for (const auto& w : p.warnings) b.mesh_warnings.push_back(where + w);
    if (const std::string w = hull_size_warning(ms, p.mesh); !w.empty()) b.mesh_warnings.push_back(w);
    b.wetted = first ? p.wetted : concatenate(b.wetted, p.wetted);
    b.all_zones = first ? p.mesh : concatenate(b.all_zones, p.mesh);
    first = false;
  }
}

/// Inertia about the CoG from INER, GYRA or, without either, typical ship radii (with a warning).
void set_inertia(PreparedBody& b) {
  const BodySpec& spec = b.spec;
  if (spec.inertia) {
    b.inertia = *spec.inertia;
    b.mass_source += ", INER";
    return;
  }
  if (spec.gyration_tensor) {
    b.inertia = b.mass * *spec.gyration_tensor;
    b.mass_source += ", radii of gyration XPRDCT of the WAMIT .frc";
    return;
  }
  Vec3 k;
  if (spec.radii_of_gyration) {
    k = *spec.radii_of_gyration;
    b.mass_source += ", GYRA";
  } else {
    // Typical ship values (e.g. ITTC): kxx = 0.35 B, kyy = kzz = 0.25 L; a body without a waterplane
    // (fully submerged) takes L and B from the extents of its wetted surface.
    double L = b.hydro.waterline_length, B = b.hydro.waterline_breadth;
    if (!(L > 0 && B > 0) && b.wetted.vertex_count() > 0) {
      const Vec3 extent = b.wetted.vertices.colwise().maxCoeff() - b.wetted.vertices.colwise().minCoeff();
      L = extent.x();
      B = extent.y();
    }
    k = Vec3(0.35 * B, 0.25 * L, 0.25 * L);
    b.hydro.warnings.push_back(
        fmt::format("body '{}': no GYRA/INER card: radii of gyration kxx = 0.35 B = {:.3f} m, kyy = kzz = 0.25 L = "
                    "{:.3f} m assumed",
                    spec.name, k(0), k(1)));
    b.mass_source += ", typical radii of gyration (no GYRA/INER)";
  }
  b.inertia = b.mass * k.cwiseProduct(k).asDiagonal();
}

/// compute_hydrostatics, its failures (e.g. no displaced volume) located at the user's file: the
/// AQWA deck a mesh was written from, or else the deck with the body's mesh files named.
Hydrostatics hydrostatics_of(const RunConfig& cfg, const BodySpec& spec, const Mesh& wetted, const HydroInput& hi) {
  try {
    return compute_hydrostatics(wetted, hi);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    const auto origin =
        std::find_if(spec.meshes.begin(), spec.meshes.end(), [](const MeshSpec& m) { return m.origin; });
    if (origin != spec.meshes.end())
      throw InputError(origin->origin->file.string(), origin->origin->line, 0, origin->origin->what + ": " + e.what());
    std::string files;
    for (const auto& ms : spec.meshes) files += (files.empty() ? "" : ", ") + ms.file.string();
    throw InputError(cfg.deck.string(), fmt::format("body '{}' ({}): {}", spec.name, files, e.what()));
  }
}

PreparedBody prepare_body(const RunConfig& cfg, const BodySpec& spec) {
  PreparedBody b;
  b.spec = spec;
  read_meshes(cfg, b);
  HydroInput hi;
  hi.rho = cfg.rho;
  hi.g = cfg.g;
  hi.mass = std::isnan(spec.mass) ? 0.0 : spec.mass;
  // Without COG: the centre of buoyancy's x, y on the waterline (stated as a warning below).
  Hydrostatics h0 = hydrostatics_of(cfg, spec, b.wetted, hi);
  b.cog = spec.cog ? *spec.cog : Vec3(h0.centre_of_buoyancy(0), h0.centre_of_buoyancy(1), 0.0);
  hi.cog = b.cog;
  hi.reference_point = b.cog;
  b.hydro = hydrostatics_of(cfg, spec, b.wetted, hi);
  b.mass = b.hydro.mass;
  b.mass_source = std::string(std::isnan(spec.mass) ? "rho V (no MASS)" : "MASS") +
                  (spec.cog ? ", COG" : ", CoG over the centre of buoyancy (no COG)");
  set_inertia(b);
  if (!spec.cog)
    b.hydro.warnings.push_back(
        fmt::format("body '{}': no COG card: CoG taken at the centre of buoyancy's x, y on the waterline", spec.name));
  b.mass_matrix = solver::rigid_body_mass_matrix(b.mass, b.cog, b.inertia, b.cog);
  return b;
}

/// Floating checks: errors for a body that cannot float here, warnings for one out of equilibrium.
void check_floating(const RunConfig& cfg, const PreparedBody& b, std::vector<std::string>& warnings,
                    std::string& blocker) {
  if (std::isfinite(cfg.depth) && cfg.depth <= b.hydro.draft)
    throw deck_error(
        cfg, "DPTH",
        fmt::format("{} m is not deeper than the draft {:.4g} m of body '{}'", cfg.depth, b.hydro.draft, b.spec.name));
  if (b.spec.fixed) return;  // FIXD: held in place, it need not float in equilibrium
  const double disp = cfg.rho * b.hydro.volume;
  if (std::abs(b.mass - disp) > 0.10 * disp) {
    const std::string why = fmt::format(
        "body '{}': MASS {:.6g} kg is far from the displacement rho V = {:.6g} kg ({:+.1f} %): "
        "the body would not float at this waterline",
        b.spec.name, b.mass, disp, 100 * (b.mass - disp) / disp);
    warnings.push_back(why + (cfg.mass_check && !cfg.hydrodynamics_only
                                  ? "; the coefficients are written, the motions are not (HYDR ONLY or MCHK OFF)"
                                  : ""));
    if (cfg.mass_check && !cfg.hydrodynamics_only && blocker.empty()) blocker = why;
  }
  const double L = std::max(b.hydro.waterline_length, 1e-9);
  const Vec3& cb = b.hydro.centre_of_buoyancy;
  if (std::abs(b.cog(0) - cb(0)) > 0.01 * L || std::abs(b.cog(1) - cb(1)) > 0.01 * L)
    warnings.push_back(fmt::format(
        "body '{}': CoG ({:.3f}, {:.3f}) is {:.2f} m from the centre of buoyancy ({:.3f}, {:.3f}) horizontally: "
        "the body is not in equilibrium at this waterline (the linear analysis goes on)",
        b.spec.name, b.cog(0), b.cog(1), std::hypot(b.cog(0) - cb(0), b.cog(1) - cb(1)), cb(0), cb(1)));
}

}  // namespace

std::vector<std::string> PreparedBodies::names() const {
  std::vector<std::string> n;
  for (const auto& b : bodies) n.push_back(b.spec.name);
  return n;
}

std::vector<Eigen::Vector3d> PreparedBodies::reference_points() const {
  std::vector<Eigen::Vector3d> p;
  for (const auto& b : bodies) p.push_back(b.cog);
  return p;
}

PreparedBodies prepare_bodies(const RunConfig& cfg) {
  PreparedBodies out;
  for (const auto& spec : cfg.bodies) out.bodies.push_back(prepare_body(cfg, spec));
  for (const auto& b : out.bodies) {
    out.warnings.insert(out.warnings.end(), b.mesh_warnings.begin(), b.mesh_warnings.end());
    out.warnings.insert(out.warnings.end(), b.hydro.warnings.begin(), b.hydro.warnings.end());
    check_cog(cfg, b);
    check_inertia(cfg, b, out.warnings);
    check_waterplane(b, out.warnings);
    check_floating(cfg, b, out.warnings, out.motion_blocker);
  }
  check_intersections(cfg, out);
  out.reference_length =
      std::isnan(cfg.reference_length) ? out.bodies.front().hydro.waterline_length : cfg.reference_length;
  return out;
}

}  // namespace seabem::app
