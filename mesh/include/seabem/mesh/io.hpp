// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Mesh readers and writers: WAMIT low-order .gdf, NEMOH .dat, HAMS .pnl, VTK (legacy .vtk and XML
/// .vtp), and through assimp STL / OBJ / PLY / OFF and the other formats assimp reads.
///
/// Every reader returns panels in seabem's convention (docs/conventions.md): vertices
/// counter-clockwise seen from the fluid, so that the normal points out of the body into the
/// fluid. Duplicate vertices are merged (tolerance relative to the bounding-box diagonal) so that
/// panel connectivity is available; quads with a repeated vertex become triangles.
///
/// Bad input throws seabem::InputError naming the file, the line (and column where sensible) and
/// what was expected versus what was found. Writers write to a temporary file in the target folder
/// and rename it, so a failed write never leaves a half-written file behind.
#include <complex>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem {

/// File formats. Auto = from the extension: .gdf .dat .pnl .vtk .vtp .stl .obj .ply .off, anything
/// else via assimp. Reading: ASCII STL has its own double-precision reader, binary STL, OBJ, PLY, OFF
/// and the rest go through assimp (single precision, ~1e-7 relative). PLY and OFF headers are
/// checked first: counts that the file is too short to hold fail at once, before assimp allocates.
/// A format given explicitly is read whatever the file's extension.
enum class MeshFormat { Auto, Gdf, NemohDat, HamsPnl, Vtk, Vtp, Stl, Obj, Ply, Off, Assimp };

struct ReadOptions {
  MeshFormat format = MeshFormat::Auto;
  double length_scale = 1.0;      ///< Multiplies every coordinate (1e-3 for a file in millimetres).
  bool expand_symmetry = true;    ///< false: keep the listed half with mesh.symmetry set.
  double merge_tolerance = 1e-7;  ///< Vertex merge distance relative to the bounding-box diagonal (0: exact only).
};

/// What the file said besides the panels (where the format has it).
struct MeshFileInfo {
  MeshFormat format = MeshFormat::Auto;                       ///< The format actually read.
  std::string header;                                         ///< First (title) line of GDF / HAMS files, else empty.
  double ulen = 1.0;                                          ///< GDF ULEN (the coordinates are dimensional already).
  double gravity = std::numeric_limits<double>::quiet_NaN();  ///< GDF GRAV, m/s^2 (NaN if absent).
  Symmetry symmetry;                                          ///< Symmetry flags as written in the file.
  int panels_in_file = 0;    ///< Panels listed in the file (before symmetry expansion).
  int vertices_in_file = 0;  ///< Vertices listed in the file (before merging).
};

struct MeshWithInfo {
  Mesh mesh;
  MeshFileInfo info;
};

/// Format implied by the file name's extension (case-insensitive); Assimp for anything unknown.
MeshFormat format_from_extension(const std::filesystem::path& path);

/// The format of a name as the deck writes it (auto gdf dat pnl vtk vtp stl obj ply off, any case);
/// Assimp for any other name.
MeshFormat format_from_name(std::string_view name);

/// Reads a mesh; name = file stem. Throws InputError on a missing, unreadable or malformed file.
Mesh read_mesh(const std::filesystem::path& path, const ReadOptions& options = {});

/// As read_mesh, plus the file's metadata (GDF ULEN, GRAV, symmetry flags, counts).
MeshWithInfo read_mesh_with_info(const std::filesystem::path& path, const ReadOptions& options = {});

struct WriteOptions {
  MeshFormat format = MeshFormat::Auto;
  std::string header;        ///< GDF / VTK title line; empty = the mesh name.
  double ulen = 1.0;         ///< GDF ULEN.
  double gravity = 9.80665;  ///< GDF GRAV, m/s^2.
};

/// Writes the panels as listed (GDF ISX/ISY and NEMOH isym from mesh.symmetry). Formats without
/// symmetry flags (VTK, STL, OBJ) throw seabem::Error for a mesh with symmetry set: expand first.
/// STL splits quads into two triangles (v0 v1 v2), (v0 v2 v3); OBJ keeps quads.
void write_mesh(const Mesh& mesh, const std::filesystem::path& path, MeshFormat format = MeshFormat::Auto);
void write_mesh(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options);

/// A per-panel (cell) field for ParaView: N reals, N complex numbers (written as name_re, name_im,
/// name_abs) or an N x 3 vector.
struct PanelField {
  std::string name;
  std::variant<Eigen::VectorXd, Eigen::VectorXcd, Points> values;
};

/// Writes a VTK file for ParaView: legacy ASCII for .vtk, XML PolyData (ASCII) for .vtp. Cell data
/// always holds "zone" and "body" and then the given fields (each of length N = panel count,
/// else seabem::Error). The listed panels are written as they are (symmetry flags ignored).
void write_vtk(const std::filesystem::path& path, const Mesh& mesh, const std::vector<PanelField>& fields = {});

}  // namespace seabem
