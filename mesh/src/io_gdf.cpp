// SPDX-License-Identifier: GPL-3.0-or-later
// WAMIT low-order geometry file (.gdf), as described in the WAMIT User Manual (v7, section 6.1):
//   line 1  header text
//   line 2  ULEN GRAV        (trailing text ignored)
//   line 3  ISX ISY          (1 = x = 0 resp. y = 0 is a plane of symmetry)
//   line 4  NPAN
//   then NPAN x 4 vertices x (X Y Z), free format (a stream of 12 numbers per panel).
// Vertices are counter-clockwise seen from the fluid, which is seabem's order; triangles are
// quads with a repeated vertex. The coordinates are dimensional already; ULEN is metadata.
#include <cstdio>

#include "io_detail.hpp"

namespace seabem::detail {

MeshWithInfo read_gdf(const std::filesystem::path& path, const ReadOptions& options) {
  std::string text = read_text(path);
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string::npos)
    throw InputError(path.string(), 1, 0, "empty file, expected a WAMIT .gdf header line");
  TextScanner s(path.string(), std::move(text));
  MeshFileInfo info;
  info.format = MeshFormat::Gdf;
  info.header = std::string(s.rest_of_line());  // line 1, free text

  if (s.at_end()) s.fail_here("expected ULEN GRAV (line 2 of a .gdf), found end of file");
  info.ulen = s.to_double(s.next_on_line(), "ULEN (line 2 of a .gdf)");
  info.gravity = s.to_double(s.next_on_line(), "GRAV (line 2 of a .gdf)");
  if (!(info.ulen > 0)) s.fail_here("ULEN must be positive, found " + exact(info.ulen));
  s.skip_line();

  if (s.at_end()) s.fail_here("expected ISX ISY (line 3 of a .gdf), found end of file");
  RawMesh raw;
  for (int k = 0; k < 2; ++k) {
    const Token t = s.next_on_line();
    const int flag = s.to_int(t, k == 0 ? "ISX (line 3 of a .gdf)" : "ISY (line 3 of a .gdf)");
    if (flag != 0 && flag != 1)
      s.fail(t, std::string("expected ") + (k == 0 ? "ISX" : "ISY") + " = 0 or 1, " + found(t));
    if (k == 0)
      raw.symmetry.yz = flag == 1;  // ISX = 1: x = 0 is a symmetry plane
    else
      raw.symmetry.xz = flag == 1;  // ISY = 1: y = 0 is a symmetry plane
  }
  s.skip_line();

  if (s.at_end()) s.fail_here("expected NPAN (line 4 of a .gdf), found end of file");
  const Token tn = s.next_on_line();
  const int npan = s.to_int(tn, "NPAN (line 4 of a .gdf)");
  if (npan <= 0) s.fail(tn, "expected NPAN > 0, " + found(tn));
  s.skip_line();
  s.require_room(tn, static_cast<std::size_t>(npan), 12, "panels (NPAN, 12 numbers each)");

  raw.xyz.resize(12 * static_cast<std::size_t>(npan));
  raw.faces.resize(static_cast<std::size_t>(npan));
  raw.face_lines.resize(static_cast<std::size_t>(npan));
  static const char* const axis[3] = {"X", "Y", "Z"};
  std::string what;
  for (int p = 0; p < npan; ++p) {
    for (int v = 0; v < 4; ++v)
      for (int c = 0; c < 3; ++c) {
        what = std::string(axis[c]) + std::to_string(v + 1) + " of panel " + std::to_string(p + 1) +
               " (NPAN = " + std::to_string(npan) + ")";
        const Token t = s.next(what);
        if (v == 0 && c == 0) raw.face_lines[static_cast<std::size_t>(p)] = t.line;
        raw.xyz[12 * static_cast<std::size_t>(p) + 3 * static_cast<std::size_t>(v) + static_cast<std::size_t>(c)] =
            s.to_double(t, what);
      }
    raw.faces[static_cast<std::size_t>(p)] = {4 * p, 4 * p + 1, 4 * p + 2, 4 * p + 3};
  }
  if (!s.at_end()) {
    const Token t = s.next("end of file");
    s.fail(t, "expected end of file after NPAN = " + std::to_string(npan) + " panels, " + found(t) +
                  " (is NPAN too small?)");
  }
  return finish(std::move(raw), std::move(info), options, path);
}

void write_gdf(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options) {
  write_atomically(path, [&](std::ostream& out) {
    std::string header = options.header.empty() ? (mesh.name.empty() ? "seabem mesh" : mesh.name) : options.header;
    for (char& c : header)
      if (c == '\n' || c == '\r') c = ' ';
    out << header << '\n';
    out << ' ' << exact(options.ulen) << ' ' << exact(options.gravity) << "  ULEN GRAV\n";
    out << ' ' << (mesh.symmetry.yz ? 1 : 0) << ' ' << (mesh.symmetry.xz ? 1 : 0) << "  ISX ISY\n";
    out << ' ' << mesh.panel_count() << '\n';
    for (int i = 0; i < mesh.panel_count(); ++i)
      for (int k = 0; k < 4; ++k) {
        // A triangle is written as a quad whose last vertex repeats the third (WAMIT's convention).
        const int v = mesh.faces(i, mesh.is_triangle(i) && k == 3 ? 2 : k);
        out << ' ' << exact(mesh.vertices(v, 0)) << ' ' << exact(mesh.vertices(v, 1)) << ' '
            << exact(mesh.vertices(v, 2)) << '\n';
      }
  });
}

}  // namespace seabem::detail
