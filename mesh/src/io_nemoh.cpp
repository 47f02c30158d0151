// SPDX-License-Identifier: GPL-3.0-or-later
// NEMOH (v2) mesh file, the "Mesh.dat"/"<body>.dat" layout (Babarit & Delhommeau 2015, NEMOH
// user manual):
//   2 ISYM                       ISYM = 1: y = 0 (the xz plane) is a plane of symmetry
//   id x y z                     one line per node ...
//   0 0. 0. 0.                   ... ended by a zero id
//   n1 n2 n3 n4                  one line per panel (node ids; a triangle repeats a node) ...
//   0 0 0 0                      ... ended by zeros
// Vertex order: compared panel by panel, shared/meshes/usvcat_n960.dat lists every panel in
// the same order as usvcat_n960.gdf (same normals, out of the body), so no reversal is applied:
// NEMOH's order is read as seabem's (counter-clockwise seen from the fluid).
#include <unordered_map>

#include "io_detail.hpp"

namespace seabem::detail {

MeshWithInfo read_nemoh(const std::filesystem::path& path, const ReadOptions& options) {
  std::string text = read_text(path);
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string::npos)
    throw InputError(path.string(), 1, 0, "empty file, expected the NEMOH mesh header '2 ISYM'");
  TextScanner s(path.string(), std::move(text));
  MeshFileInfo info;
  info.format = MeshFormat::NemohDat;
  RawMesh raw;

  std::vector<Token> t = next_line_tokens(s);
  if (t.size() < 2) s.fail(t[0], "expected the NEMOH mesh header '2 ISYM' (two integers)");
  const int two = s.to_int(t[0], "2 (first number of a NEMOH mesh header '2 ISYM')");
  if (two != 2) s.fail(t[0], "expected 2 (first number of a NEMOH mesh header '2 ISYM'), " + found(t[0]));
  const int isym = s.to_int(t[1], "ISYM (0 or 1)");
  if (isym != 0 && isym != 1) s.fail(t[1], "expected ISYM = 0 or 1, " + found(t[1]));
  raw.symmetry.xz = isym == 1;

  std::unordered_map<int, int> index_of;  // node id -> 0-based row
  for (;;) {
    t = next_line_tokens(s);
    if (t.empty()) s.fail_here("expected a node line 'id x y z' or the end marker '0 0. 0. 0.', found end of file");
    const int id = s.to_int(t[0], "node id");
    if (id == 0) break;
    if (t.size() != 4)
      s.fail(t.size() > 4 ? t[4] : t.back(),
             "expected a node line 'id x y z' (4 numbers), found " + std::to_string(t.size()) + " numbers");
    if (id < 0) s.fail(t[0], "expected a positive node id, " + found(t[0]));
    const auto [it, inserted] = index_of.emplace(id, static_cast<int>(raw.xyz.size() / 3));
    if (!inserted) s.fail(t[0], "node id " + std::to_string(id) + " is defined twice");
    static const char* const axis[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c)
      raw.xyz.push_back(
          s.to_double(t[static_cast<std::size_t>(c) + 1], std::string(axis[c]) + " of node " + std::to_string(id)));
  }
  for (;;) {
    t = next_line_tokens(s);
    if (t.empty()) s.fail_here("expected a panel line 'n1 n2 n3 n4' or the end marker '0 0 0 0', found end of file");
    if (t.size() != 4 && t.size() != 3)
      s.fail(t.size() > 4 ? t[4] : t.back(),
             "expected a panel line 'n1 n2 n3 n4' (4 node ids), found " + std::to_string(t.size()) + " numbers");
    std::array<int, 4> f{-1, -1, -1, -1};
    bool all_zero = true;
    for (std::size_t c = 0; c < t.size(); ++c) {
      const int id = s.to_int(t[c], "node id of panel " + std::to_string(raw.faces.size() + 1));
      all_zero = all_zero && id == 0;
      f[c] = id;
    }
    if (all_zero) break;
    for (std::size_t c = 0; c < t.size(); ++c) {
      const auto it = index_of.find(f[c]);
      if (it == index_of.end())
        s.fail(t[c], "panel " + std::to_string(raw.faces.size() + 1) + " refers to node " + std::to_string(f[c]) +
                         ", which is not defined (" + std::to_string(index_of.size()) + " nodes)");
      f[c] = it->second;
    }
    raw.faces.push_back(f);
    raw.face_lines.push_back(t[0].line);
  }
  // Anything after the panel end marker is not part of the mesh (NEMOH stops reading there).
  return finish(std::move(raw), std::move(info), options, path);
}

void write_nemoh(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions&) {
  if (mesh.symmetry.yz)
    throw Error("seabem: NEMOH mesh files store only the y = 0 symmetry; expand the x = 0 symmetry before writing " +
                path.string());
  write_atomically(path, [&](std::ostream& out) {
    out << "2 " << (mesh.symmetry.xz ? 1 : 0) << '\n';
    for (int v = 0; v < mesh.vertex_count(); ++v)
      out << v + 1 << ' ' << exact(mesh.vertices(v, 0)) << ' ' << exact(mesh.vertices(v, 1)) << ' '
          << exact(mesh.vertices(v, 2)) << '\n';
    out << "0 0. 0. 0.\n";
    for (int i = 0; i < mesh.panel_count(); ++i) {
      // NEMOH panels always have four ids: a triangle repeats its last node.
      for (int k = 0; k < 4; ++k) out << (k ? " " : "") << mesh.faces(i, mesh.is_triangle(i) && k == 3 ? 2 : k) + 1;
      out << '\n';
    }
    out << "0 0 0 0\n";
  });
}

}  // namespace seabem::detail
