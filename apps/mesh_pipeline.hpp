// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The mesh preparation every command shares: read, transform, orient, split at the waterline,
/// label hulls, check quality and compute hydrostatics.
#include <filesystem>
#include <string>
#include <vector>

#include "deck.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/io.hpp"

namespace seabem::app {

struct PrepareOptions {
  double length_scale = 1.0;
  MeshFormat format = MeshFormat::Auto;  ///< the file's format (Auto: by its extension)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  bool split = true;       ///< cut at z = 0 (false: every panel diffracts as given)
  double remesh_size = 0;  ///< > 0: seabem::remesh to this panel size (m) after the transforms
  double remesh_feature_deg = 30;
  double remesh_max_turn_deg = 0;
  double omega_max = 0.0;  ///< > 0: panels-per-wavelength check
  double g = 9.81;
  bool expand_symmetry = true;
  /// > 0: after the transform, shift vertically so that the lowest point is at z = -draft (m).
  double draft = 0.0;
  /// The file was written by seabem from this user's file: errors name its file and the lines of the
  /// panels' cards instead of `file`.
  const MeshOrigin* origin = nullptr;
  /// The panels given in memory (MeshSpec::panels): used instead of reading the file, which then
  /// only names them in messages.
  const Mesh* panels = nullptr;
};

struct PreparedMesh {
  Mesh mesh;    ///< All zones (diffracting + non-diffracting), hulls labelled.
  Mesh wetted;  ///< The diffracting zone and any interior free-surface (lid) panels.
  int hulls = 0;
  bool was_closed = false;       ///< The input had panels above z = 0 (a closed hull with deck).
  QualityReport input_quality;   ///< Of the mesh as read (orientation, holes).
  QualityReport wetted_quality;  ///< Of the diffracting zone.
  SplitResult split_info;
  FreeSurfaceInfo free_surface;  ///< vertices snapped onto z = 0, panels found in it (interior lid)
  std::vector<std::string> warnings;
};

/// Reads and prepares a mesh. Throws InputError for unreadable files, bad geometry (mixed
/// orientation, holes, non-manifold edges: naming the panels' lines when options.origin is set) and
/// an empty wetted surface.
PreparedMesh prepare_mesh(const std::filesystem::path& file, const PrepareOptions& options);

}  // namespace seabem::app
