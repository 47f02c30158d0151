// SPDX-License-Identifier: GPL-3.0-or-later
#include "checks.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "seabem/core/dofs.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"

namespace seabem::app {
namespace {

/// Largest extent of the mesh's bounding box (m).
double largest_extent(const Mesh& m) {
  if (m.vertex_count() == 0) return 0;
  return (m.vertices.colwise().maxCoeff() - m.vertices.colwise().minCoeff()).maxCoeff();
}

/// Diagonal of the mesh's bounding box (m).
double diagonal(const Mesh& m) {
  if (m.vertex_count() == 0) return 0;
  return (m.vertices.colwise().maxCoeff() - m.vertices.colwise().minCoeff()).norm();
}

InputError inertia_error(const RunConfig& cfg, const PreparedBody& b, const std::string& message) {
  const std::string card = b.spec.inertia ? "INER" : b.spec.radii_of_gyration ? "GYRA" : "";
  const std::string text = fmt::format("body '{}': {}", b.spec.name, message);
  if (b.spec.inertia_line > 0) return InputError(cfg.deck.string(), b.spec.inertia_line, 1, card + ": " + text);
  return InputError(cfg.deck.string(), text);
}

/// The smallest panel size of the diffracting panels that a wave of this frequency resolves with six
/// panels a wavelength: the frequency at which lambda = 6 s (rad/s).
double resolved_up_to(double size, double g, double depth) { return omega_from_wavelength(6 * size, g, depth); }

}  // namespace

std::string hull_size_warning(const MeshSpec& spec, const Mesh& all_zones) {
  const double across = largest_extent(all_zones);
  const std::string where = fmt::format("MESH {} (line {})", spec.file.filename().string(), spec.line);
  const std::string scaled =
      spec.length_scale == 1.0 ? "" : fmt::format(" after the unit word's scale {:g}", spec.length_scale);
  if (across > 1000)
    return fmt::format(
        "{}: the hull is {:.4g} m across{}, larger than 1 km: is the file in millimetres? (the unit word mm reads it "
        "as {:.4g} m)",
        where, across, scaled, across * 1e-3);
  if (across < 0.01)
    return fmt::format("{}: the hull is {:.4g} m across{}, smaller than 1 cm: {}", where, across, scaled,
                       spec.length_scale < 1.0 ? "is the file in metres already (drop the unit word)?"
                                               : "is the file in kilometres, or was it exported scaled down?");
  return {};
}

void check_cog(const RunConfig& cfg, const PreparedBody& b) {
  if (!b.spec.cog || b.all_zones.vertex_count() == 0) return;
  const Vec3 lo = b.all_zones.vertices.colwise().minCoeff(), hi = b.all_zones.vertices.colwise().maxCoeff();
  const Vec3 c = *b.spec.cog;
  const double outside = (c - c.cwiseMax(lo).cwiseMin(hi)).norm(), size = diagonal(b.all_zones);
  if (outside <= 10 * size) return;
  const std::string text = fmt::format(
      "body '{}': the CoG ({:.4g}, {:.4g}, {:.4g}) m is {:.4g} m outside the body's bounding box, more than 10 times "
      "its "
      "size ({:.4g} m): check the values and their units",
      b.spec.name, c.x(), c.y(), c.z(), outside, size);
  if (b.spec.cog_line > 0) throw InputError(cfg.deck.string(), b.spec.cog_line, 1, "COG: " + text);
  throw InputError(cfg.deck.string(), text);
}

void check_inertia(const RunConfig& cfg, const PreparedBody& b, std::vector<std::string>& warnings) {
  if (!b.inertia.allFinite()) throw inertia_error(cfg, b, "the inertia tensor is not finite (overflow)");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(b.inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d I = eig.eigenvalues();  // ascending
  // Positive semi-definite, at most one principal moment zero (a line of point masses, e.g. a
  // dumbbell, has none about its axis; a point mass, GYRA 0 0 0, none about any).
  const double tol = 1e-9 * std::abs(I(2));
  if (!(I(0) >= -tol) || !(I(1) > tol))
    throw inertia_error(cfg, b,
                        fmt::format("the inertia tensor about the CoG is not positive definite (principal moments "
                                    "{:.6g}, {:.6g}, {:.6g} kg m^2): a rigid body has three positive principal moments",
                                    I(0), I(1), I(2)));
  if (I(0) <= tol)
    warnings.push_back(fmt::format(
        "body '{}': a principal moment of inertia is zero (principal moments {:.6g}, {:.6g}, {:.6g} kg m^2: the mass "
        "lies on a line): its rotation about that axis rests on the added inertia alone (check GYRA/INER)",
        b.spec.name, I(0), I(1), I(2)));
  const double k = std::sqrt(I(2) / b.mass), size = diagonal(b.all_zones);
  if (k > 10 * size)
    throw inertia_error(cfg, b,
                        fmt::format("the radius of gyration sqrt(I/m) = {:.4g} m is more than 10 times the body's "
                                    "size ({:.4g} m, its bounding-box diagonal): check the values, their units and "
                                    "MASS",
                                    k, size));
  if (I(0) + I(1) < I(2) * (1 - 1e-6))
    warnings.push_back(fmt::format(
        "body '{}': the principal moments of inertia {:.6g}, {:.6g}, {:.6g} kg m^2 violate I1 + I2 >= I3, which "
        "every real mass distribution satisfies (check GYRA/INER)",
        b.spec.name, I(0), I(1), I(2)));
}

void check_waterplane(const PreparedBody& b, std::vector<std::string>& warnings) {
  if (b.hydro.waterplane_area > 1e-9 * std::max(b.hydro.wetted_area, 1e-300)) return;
  warnings.push_back(fmt::format(
      "body '{}' is fully submerged (no waterplane: C33 = 0): it has no hydrostatic restoring in heave, and its "
      "free motions grow without bound as omega -> 0 (a mooring or support goes in FISK)",
      b.spec.name));
}

void check_intersections(const RunConfig& cfg, const PreparedBodies& bodies) {
  Mesh all;
  std::vector<int> labels;
  for (std::size_t i = 0; i < bodies.bodies.size(); ++i) {
    const Mesh& m = bodies.bodies[i].all_zones;
    all = i == 0 ? m : concatenate(all, m);
    labels.insert(labels.end(), static_cast<std::size_t>(m.panel_count()), static_cast<int>(i));
  }
  const IntersectionReport r = find_intersections(
      all, Eigen::Map<const Eigen::VectorXi>(labels.data(), static_cast<Eigen::Index>(labels.size())));
  const auto at = [&](int panel) { return Vec3(all.centroids.row(panel)); };
  const auto name = [&](int panel) { return bodies.bodies[static_cast<std::size_t>(labels[panel])].spec.name; };
  if (r.crossing_pairs > 0) {
    const Vec3 p = at(r.first_crossing[0]);
    throw InputError(cfg.deck.string(),
                     fmt::format("body '{}': {} pairs of its panels cross each other (e.g. near ({:.4g}, {:.4g}, "
                                 "{:.4g}) m): the hull intersects itself or its meshes interpenetrate",
                                 name(r.first_crossing[0]), r.crossing_pairs, p.x(), p.y(), p.z()));
  }
  if (r.overlapping_pairs > 0) {
    const Vec3 p = at(r.first_overlap[0]);
    throw InputError(
        cfg.deck.string(),
        fmt::format("bodies '{}' and '{}' overlap: {} pairs of their panels cross (e.g. near ({:.4g}, "
                    "{:.4g}, {:.4g}) m); two bodies cannot be in the same space (MOVE one of them)",
                    name(r.first_overlap[0]), name(r.first_overlap[1]), r.overlapping_pairs, p.x(), p.y(), p.z()));
  }
}

std::vector<std::string> resolution_warnings(const RunConfig& cfg, const PreparedBodies& bodies,
                                             const std::vector<double>& omegas) {
  std::vector<std::string> out;
  if (omegas.empty()) return out;
  const double highest = *std::max_element(omegas.begin(), omegas.end());
  const double lambda = 2 * std::numbers::pi / wave_number(highest, cfg.g, cfg.depth);
  for (const auto& b : bodies.bodies) {
    double largest = 0;
    int too_large = 0;
    for (int i = 0; i < b.wetted.panel_count(); ++i) {
      if (b.wetted.zones[static_cast<std::size_t>(i)] != Zone::Diffracting) continue;
      largest = std::max(largest, b.wetted.sizes(i));
      too_large += b.wetted.sizes(i) > lambda / 6 ? 1 : 0;
    }
    if (too_large == 0) continue;
    const double limit = resolved_up_to(largest, cfg.g, cfg.depth);
    out.push_back(fmt::format(
        "body '{}': {} panels are larger than lambda/6 = {:.4g} m at the highest frequency omega = {:.4g} rad/s "
        "(largest panel {:.4g} m): results above omega = {:.4g} rad/s (period {:.4g} s) are unreliable; refine the "
        "mesh or leave those frequencies out",
        b.spec.name, too_large, lambda / 6, highest, largest, limit, 2 * std::numbers::pi / limit));
  }
  return out;
}

void check_frequency_range(const RunConfig& cfg, const PreparedBodies& bodies, const std::vector<double>& omegas) {
  if (omegas.empty()) return;
  double size = 0, smallest = std::numeric_limits<double>::infinity();
  for (const auto& b : bodies.bodies) {
    size = std::max(size, diagonal(b.all_zones));
    for (int i = 0; i < b.wetted.panel_count(); ++i)
      if (b.wetted.zones[static_cast<std::size_t>(i)] == Zone::Diffracting)
        smallest = std::min(smallest, b.wetted.sizes(i));
  }
  const std::string card = frequency_keyword(cfg.frequency_unit);
  const auto lambda = [&](double w) { return 2 * std::numbers::pi / wave_number(w, cfg.g, cfg.depth); };
  const double low = omegas.front(), high = omegas.back();  // frequencies_rad_s sorts them
  if (!(low > 0) || !std::isfinite(high) || !(lambda(low) <= 1e7 * size))
    throw deck_error(cfg, card,
                     fmt::format("omega = {:.6g} rad/s gives a wavelength of {:.4g} m, more than 1e7 times the "
                                 "body's size ({:.4g} m): no wave problem is posed at such a frequency (the "
                                 "omega -> 0 limit is computed by LIMS)",
                                 low, lambda(low), size));
  if (std::isfinite(smallest) && !(lambda(high) >= smallest))
    throw deck_error(cfg, card,
                     fmt::format("omega = {:.6g} rad/s gives a wavelength of {:.4g} m, shorter than the smallest "
                                 "panel ({:.4g} m): no panel resolves it (results are reliable below omega = {:.4g} "
                                 "rad/s; the omega -> infinity limit is computed by LIMS)",
                                 high, lambda(high), smallest, resolved_up_to(smallest, cfg.g, cfg.depth)));
}

void check_post_processing(const RunConfig& cfg, const std::vector<double>& omegas) {
  if (!cfg.sea_states.empty() && !cfg.hydrodynamics_only && omegas.size() < 2)
    throw deck_error(cfg, "SEAS",
                     fmt::format("the sea-state statistics integrate over the wave frequencies and need at least 2, "
                                 "but the deck gives {} (add frequencies, or leave SEAS out)",
                                 omegas.size()));
}

void reject_non_finite(const PreparedBodies& bodies, FrequencyDatabase& db) {
  const auto names = dof_names(bodies.names());
  for (auto& r : db.results) {
    if (!r.ok) continue;
    const auto find = [&](const auto& m, const char* what, bool per_heading) {
      for (Eigen::Index i = 0; i < m.rows() && r.ok; ++i)
        for (Eigen::Index j = 0; j < m.cols() && r.ok; ++j) {
          if (std::isfinite(std::abs(m(i, j)))) continue;
          r.ok = false;
          const double heading = i < static_cast<Eigen::Index>(r.waves.size())
                                     ? r.waves[static_cast<std::size_t>(i)].beta * 180 / std::numbers::pi
                                     : 0;
          r.error = per_heading ? fmt::format("non-finite {} at heading {:g} deg, DOF {} (not written)", what, heading,
                                              names[static_cast<std::size_t>(j)])
                                : fmt::format("non-finite {} ({}, {}) (not written)", what,
                                              names[static_cast<std::size_t>(i)], names[static_cast<std::size_t>(j)]);
        }
    };
    find(r.added_mass, "added mass", false);
    find(r.damping, "damping", false);
    find(r.froude_krylov, "Froude-Krylov force", true);
    find(r.diffraction, "diffraction force", true);
  }
}

void require_finite_motions(const PreparedBodies& bodies, const WavePairs& pairs, const Motions& motions) {
  const auto names = dof_names(bodies.names());
  for (std::size_t p = 0; p < pairs.pairs.size() && p < motions.pair_rao.size(); ++p) {
    const WavePair& pair = pairs.pairs[p];
    if (pair.left_out) continue;
    for (Eigen::Index j = 0; j < motions.pair_rao[p].size(); ++j)
      if (!std::isfinite(std::abs(motions.pair_rao[p](j))))
        throw Error(fmt::format(
            "the {} RAO at omega = {:.6g} rad/s, heading {:g} deg is not finite: the equation of motion of this "
            "frequency is singular or overflows (check MASS, GYRA/INER, FISK and FIDP); no RAO is written",
            names[static_cast<std::size_t>(j)], pair.omega, pair.heading_deg));
  }
}

}  // namespace seabem::app
