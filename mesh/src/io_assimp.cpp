// SPDX-License-Identifier: GPL-3.0-or-later
// Formats read through assimp 5.2 (binary STL, OBJ, PLY, ...; OFF is io_off.cpp), and our own small
// STL (ascii) and OBJ writers. assimp is private to this file. Its normals are ignored: our
// normals come from the vertex order. Quads are kept (no aiProcess_Triangulate); polygons with
// more than four vertices are refused, point and line primitives (which are not panels) skipped.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "io_detail.hpp"

namespace seabem::detail {

namespace {

// ASCII STL in double precision with line numbers (assimp reads single precision):
//   solid name / facet normal nx ny nz / outer loop / vertex x y z (3x) / endloop / endfacet / endsolid
MeshWithInfo read_ascii_stl(const std::filesystem::path& path, std::string text, const ReadOptions& options) {
  TextScanner s(path.string(), std::move(text));
  RawMesh raw;
  auto expect = [&](std::string_view word) {
    const Token t = s.next(std::string("'") + std::string(word) + "'");
    if (t.text != word) s.fail(t, "expected '" + std::string(word) + "', " + found(t));
    return t;
  };
  expect("solid");
  s.skip_line();
  for (;;) {
    const Token t = s.next("'facet' or 'endsolid'");
    if (t.text == "endsolid") {
      s.skip_line();
      if (s.at_end()) break;
      expect("solid");  // several solids in one file
      s.skip_line();
      continue;
    }
    if (t.text != "facet") s.fail(t, "expected 'facet' or 'endsolid', " + found(t));
    expect("normal");
    for (int k = 0; k < 3; ++k) s.next_double("a facet normal component");
    expect("outer");
    expect("loop");
    const int base = static_cast<int>(raw.xyz.size() / 3);
    for (int v = 0; v < 3; ++v) {
      expect("vertex");
      for (int k = 0; k < 3; ++k) raw.xyz.push_back(s.next_double("a vertex coordinate"));
    }
    expect("endloop");
    expect("endfacet");
    raw.faces.push_back({base, base + 1, base + 2, -1});
    raw.face_lines.push_back(t.line);
  }
  MeshFileInfo info;
  info.format = MeshFormat::Stl;
  return finish(std::move(raw), std::move(info), options, path);
}

bool is_binary_stl(const std::string& text) {
  if (text.size() < 84) return false;
  std::uint32_t n = 0;
  for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(text[80 + static_cast<std::size_t>(k)]);
  return text.size() == 84 + 50 * static_cast<std::size_t>(n);
}

/// A whole number of a PLY header, or an InputError naming the file and line.
std::uint64_t header_count(const std::string& file, int line, std::string_view word, std::string_view what) {
  std::uint64_t n = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), n);
  if (ec != std::errc() || ptr != word.data() + word.size() || n > (std::uint64_t{1} << 40))
    throw InputError(file, line, 0,
                     "expected " + std::string(what) + " (a whole number) but found '" + std::string(word) + "'");
  return n;
}

/// Throws when `needed` bytes (the least the header's counts take) exceed the `available` ones.
void require_bytes(const std::string& file, int line, std::uint64_t needed, std::size_t available,
                   const std::string& counts) {
  if (needed > available)
    throw InputError(file, line, 0,
                     "the header declares " + counts + ", which take at least " + std::to_string(needed) +
                         " bytes, but the file has only " + std::to_string(available) +
                         " after the header (a wrong count, or a truncated or damaged file)");
}

/// Bytes of a PLY scalar type (0 for an unknown name).
std::size_t ply_type_size(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

/// A text mesh (ASCII PLY) holds printable ASCII, tabs and line ends only from byte `from` on
/// (before it, a PLY header's comments may hold UTF-8): control characters split lines differently
/// for assimp and for us, and assimp's importers hang or crash on some bytes (found by fuzzing).
void require_plain_text(const std::string& file, const std::string& text, std::size_t from) {
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if (u == '\n') ++line;
    const bool control = (u < 0x20 && u != '\n' && u != '\r' && u != '\t') || u == 0x7f;
    if (control || (u >= 0x80 && i >= from))
      throw InputError(file, line, 0, fmt::format("expected plain text but found the byte 0x{:02x}", u));
  }
}

/// The numbers of one line of an ASCII PLY body; a word that is not wholly a number (assimp's parser
/// would read "0-6." as two) is refused at file:line.
std::vector<double> line_numbers(const std::string& file, int lineno, const std::string& line, std::string_view what) {
  std::vector<double> out;
  std::istringstream words(line);
  for (std::string w; words >> w;) {
    double v = 0;
    const char* b = w.data() + (w[0] == '+' ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(b, w.data() + w.size(), v);
    if (ec != std::errc() || ptr != w.data() + w.size() || !std::isfinite(v))
      throw InputError(file, lineno, 0, fmt::format("expected {} (a number) but found '{}'", what, w.substr(0, 40)));
    out.push_back(v);
  }
  return out;
}

/// The face lines of an ASCII PLY body (assimp does not check them: a negative or too large
/// vertex index, or a face whose indices run short, crashes its importer): from the line after
/// `header_lines`, `vertices` vertex lines are skipped, then each of `faces` lines must hold a count
/// k >= 3 and k whole numbers in [0, vertices). A blank line is refused.
void check_ascii_faces(const std::string& file, const std::string& text, int header_lines, std::uint64_t vertices,
                       std::uint64_t faces, std::size_t vertex_values) {
  std::string lines;  // CRLF as one line end, a lone CR as another (as assimp splits lines)
  lines.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] != '\r')
      lines += text[i];
    else if (i + 1 >= text.size() || text[i + 1] != '\n')
      lines += '\n';
  std::istringstream in(lines);
  std::string line;
  int lineno = 0;
  while (lineno < header_lines && std::getline(in, line)) ++lineno;
  auto next = [&]() {
    while (std::getline(in, line)) {
      ++lineno;
      const auto first = line.find_first_not_of(" \t\r");
      if (first != std::string::npos) return true;
      // assimp's PLY importer reads one element a line: a blank one shifts the rest
      throw InputError(file, lineno, 0, "expected a vertex or face line of the PLY body but found a blank line");
    }
    return false;
  };
  for (std::uint64_t v = 0; v < vertices; ++v) {
    if (!next()) return;  // short: assimp reports it
    const std::vector<double> values = line_numbers(file, lineno, line, "a vertex value");
    if (vertex_values > 0 && values.size() != vertex_values)
      throw InputError(file, lineno, 0,
                       fmt::format("expected {} values on this vertex line, found {}", vertex_values, values.size()));
  }
  for (std::uint64_t f = 0; f < faces && next(); ++f) {
    const std::vector<double> w = line_numbers(file, lineno, line, "a face's vertex count or index");
    const double k = w.empty() ? 0.0 : w[0];
    if (k < 3 || k > 1000 || k != std::floor(k) || w.size() != static_cast<std::size_t>(k) + 1)
      throw InputError(file, lineno, 0, "expected a face: a vertex count from 3 to 1000, then as many vertex indices");
    for (std::size_t i = 1; i < w.size(); ++i)
      if (w[i] < 0 || w[i] != std::floor(w[i]) || w[i] >= static_cast<double>(vertices))
        throw InputError(file, lineno, 0,
                         fmt::format("expected {} vertex indices from 0 to {} on this face line", k, vertices - 1));
  }
}

/// A binary PLY's faces (as check_ascii_faces; assimp does not check them either) when its layout is
/// the usual one: element vertex of fixed-size properties, then element face with one list property.
struct PlyBinaryLayout {
  bool big_endian = false;
  std::size_t vertex_bytes = 0, count_bytes = 0, index_bytes = 0;
  bool index_signed = true;
  std::uint64_t vertices = 0, faces = 0;
};

std::uint64_t read_unsigned(const std::string& text, std::size_t pos, std::size_t bytes, bool big_endian) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < bytes; ++k) {
    const auto byte = static_cast<unsigned char>(text[pos + (big_endian ? k : bytes - 1 - k)]);
    v = (v << 8) | byte;
  }
  return v;
}

void check_binary_faces(const std::string& file, const std::string& text, std::size_t body, const PlyBinaryLayout& l) {
  std::size_t pos = body + l.vertices * l.vertex_bytes;
  for (std::uint64_t f = 0; f < l.faces; ++f) {
    if (pos + l.count_bytes > text.size()) return;  // short: assimp reports it
    const std::uint64_t k = read_unsigned(text, pos, l.count_bytes, l.big_endian);
    pos += l.count_bytes;
    if (k < 3 || k > 1000 || pos + k * l.index_bytes > text.size())
      throw InputError(file, 0, 0,
                       fmt::format("binary PLY face {}: expected a vertex count from 3 to 1000 and its "
                                   "indices, found a count of {}",
                                   f + 1, k));
    for (std::uint64_t i = 0; i < k; ++i, pos += l.index_bytes) {
      std::uint64_t u = read_unsigned(text, pos, l.index_bytes, l.big_endian);
      const int shift = static_cast<int>(64 - 8 * l.index_bytes);
      const std::int64_t idx =
          l.index_signed && shift > 0 ? (static_cast<std::int64_t>(u << shift) >> shift) : static_cast<std::int64_t>(u);
      if (idx < 0 || static_cast<std::uint64_t>(idx) >= l.vertices)
        throw InputError(
            file, 0, 0,
            fmt::format("binary PLY face {}: vertex index {} is outside 0 to {}", f + 1, idx, l.vertices - 1));
    }
  }
}

/// A PLY header (Turk 1994): "ply", the format, "element NAME COUNT" and their properties, "end_header".
/// The counts are checked against the bytes after the header (each ASCII number takes at least two
/// characters; a binary list at least its count and three indices), so that a 100-byte file declaring
/// 1e8 vertices fails here and not after assimp has allocated for them.
void check_ply_header(const std::string& file, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    throw InputError(file, 1, 1, "expected 'ply' on the first line of a PLY file");
  bool ascii = true;
  std::uint64_t needed = 0, element_bytes = 0, element_count = 0;
  std::string counts;
  std::vector<std::string> names;  // the elements in order, and their counts
  std::vector<std::uint64_t> element_counts;
  bool first_property = false, face_list_first = false;
  PlyBinaryLayout layout;
  bool usual_layout = true;  // vertex of fixed-size properties, face of one list
  std::size_t vertex_values = 0;
  ++lineno;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string kw, a, b, c, d;
    words >> kw >> a >> b >> c >> d;
    if (kw == "format") {
      if (a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian")
        throw InputError(file, lineno, 0,
                         "expected format ascii, binary_little_endian or binary_big_endian, found '" + a + "'");
      ascii = a == "ascii";
      layout.big_endian = a == "binary_big_endian";
    } else if (kw == "element" || kw == "end_header") {
      needed += element_count * element_bytes;
      if (kw == "end_header") {
        const std::size_t body = in.tellg() < 0 ? text.size() : static_cast<std::size_t>(in.tellg());
        require_bytes(file, lineno, needed, text.size() - std::min(body, text.size()), counts);
        if (ascii) require_plain_text(file, text, body);
        const bool usual = names.size() == 2 && names[0] == "vertex" && names[1] == "face" && face_list_first;
        if (!usual || !usual_layout)  // the only layout checked before assimp (its importer crashes on others)
          throw InputError(file, lineno, 0,
                           "expected a PLY mesh of element vertex (scalar properties) then element face (one list "
                           "property of whole-number vertex indices); found the elements " +
                               (counts.empty() ? std::string("(none)") : counts));
        if (ascii) check_ascii_faces(file, text, lineno, element_counts[0], element_counts[1], vertex_values);
        if (!ascii) {
          layout.vertices = element_counts[0], layout.faces = element_counts[1];
          check_binary_faces(file, text, body, layout);
        }
        return;
      }
      element_count = header_count(file, lineno, b, "the element count of '" + a + "'");
      names.push_back(a);
      element_counts.push_back(element_count);
      first_property = true;
      element_bytes = 0;
      counts += (counts.empty() ? "" : " and ") + b + " " + a + " element" + (element_count == 1 ? "" : "s");
    } else if (kw == "property") {
      // "property TYPE NAME" or "property list COUNT_TYPE INDEX_TYPE NAME" (at least three indices).
      const bool list = a == "list";
      if (first_property && !names.empty() && names.back() == "face") face_list_first = list;
      first_property = false;
      const std::size_t size = list ? ply_type_size(b) + 3 * ply_type_size(c) : ply_type_size(a);
      if (size == 0) throw InputError(file, lineno, 0, "unknown PLY property type in '" + line + "'");
      const std::string element = names.empty() ? "" : names.back();
      if (element == "vertex" && !list) layout.vertex_bytes += size, ++vertex_values;
      if (element == "vertex" && list) usual_layout = false;
      if (element == "face" && (!list || layout.index_bytes != 0)) usual_layout = false;
      if (element == "face" && list && layout.index_bytes == 0) {
        layout.count_bytes = ply_type_size(b), layout.index_bytes = ply_type_size(c);
        layout.index_signed = c.empty() || c[0] != 'u';
        if (c.rfind("float", 0) == 0 || c == "double") usual_layout = false;  // not whole numbers
      }
      element_bytes += ascii ? 2 * (list ? 4 : 1) : size;
    } else if (kw != "comment" && kw != "obj_info" && !kw.empty()) {
      throw InputError(
          file, lineno, 1,
          "expected a PLY header line (format, element, property, end_header), found '" + line.substr(0, 40) + "'");
    }
  }
  throw InputError(file, lineno, 0, "the PLY header has no 'end_header' line");
}

/// The file extension assimp knows a format by (empty: go by the file's own extension).
std::string assimp_hint(MeshFormat f) {
  switch (f) {
    case MeshFormat::Stl:
      return "stl";
    case MeshFormat::Obj:
      return "obj";
    case MeshFormat::Ply:
      return "ply";
    default:
      return "";
  }
}

/// The scene of a file read by assimp: by its extension, or from memory with the format's hint when the
/// format is given and the extension says something else.
const aiScene* import_scene(Assimp::Importer& importer, const std::filesystem::path& path, const std::string& text,
                            MeshFormat format) {
  const std::string file = path.string();
  // PreTransformVertices applies node transforms (formats with a scene graph) and merges meshes.
  const unsigned flags = aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices;
  const std::string hint = assimp_hint(format), ext = path.extension().string();
  if (!hint.empty() && format != format_from_extension(path))
    return importer.ReadFileFromMemory(text.data(), text.size(), flags, hint.c_str());
  if (ext.empty() || !importer.IsExtensionSupported(ext)) {
    std::string list;
    importer.GetExtensionList(list);
    throw InputError(file, "unknown mesh file extension '" + ext +
                               "': expected .gdf (WAMIT), .dat (NEMOH), .pnl (HAMS), .vtk, .vtp or one that assimp "
                               "reads (" +
                               list + "), or give the format (the MESH card's format word)");
  }
  return importer.ReadFile(file, flags);
}

}  // namespace

MeshWithInfo read_assimp(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string file = path.string();
  const MeshFormat format = options.format == MeshFormat::Auto ? format_from_extension(path) : options.format;
  std::string text = read_text(path);
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string::npos) throw InputError(file, 1, 0, "empty file");
  if (format == MeshFormat::Stl && !is_binary_stl(text)) {
    const auto a = text.find_first_not_of(" \t\r\n");
    if (text.compare(a, 5, "solid") != 0)
      throw InputError(file, 1, 0, "neither ASCII STL (starting with 'solid') nor binary STL (84 + 50 n bytes)");
    return read_ascii_stl(path, std::move(text), options);
  }
  if (format == MeshFormat::Ply) check_ply_header(file, text);
  Assimp::Importer importer;
  const aiScene* scene = import_scene(importer, path, text, format);
  if (scene == nullptr)
    throw InputError(file, std::string("cannot read the mesh (assimp: ") + importer.GetErrorString() + ")");
  MeshFileInfo info;
  info.format = format;
  RawMesh raw;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int base = static_cast<int>(raw.xyz.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(file, "vertex " + std::to_string(v + 1) + " of mesh " + std::to_string(m + 1) +
                                   " has a coordinate that is not a finite number");
      raw.xyz.insert(raw.xyz.end(), {static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z)});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) continue;
      if (face.mNumIndices > 4)
        throw InputError(file, "face " + std::to_string(f + 1) + " of mesh " + std::to_string(m + 1) + " has " +
                                   std::to_string(face.mNumIndices) +
                                   " vertices: panels must be triangles or quadrilaterals (split it first)");
      std::array<int, 4> q{-1, -1, -1, -1};
      for (unsigned k = 0; k < face.mNumIndices; ++k) q[k] = base + static_cast<int>(face.mIndices[k]);
      raw.faces.push_back(q);
    }
  }
  if (raw.faces.empty()) throw InputError(file, "the file has no triangles or quadrilaterals");
  // assimp reads single-precision floats (ai_real = float in the Debian build): coordinates of a
  // text file written with more digits are rounded to ~1e-7 relative.
  return finish(std::move(raw), std::move(info), options, path);
}

void write_stl(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions&) {
  require_no_symmetry(mesh, "STL");
  write_atomically(path, [&](std::ostream& out) {
    std::string name = mesh.name.empty() ? std::string("seabem") : mesh.name;
    for (char& c : name)
      if (c == ' ' || c == '\n' || c == '\r') c = '_';
    out << "solid " << name << '\n';
    auto facet = [&](int i, int a, int b, int c) {
      const Vec3 p0 = mesh.vertex(i, a), p1 = mesh.vertex(i, b), p2 = mesh.vertex(i, c);
      Vec3 n = (p1 - p0).cross(p2 - p0);
      if (n.norm() > 0) n.normalize();
      out << " facet normal " << exact(n.x()) << ' ' << exact(n.y()) << ' ' << exact(n.z()) << "\n  outer loop\n";
      for (const Vec3* p : {&p0, &p1, &p2})
        out << "   vertex " << exact(p->x()) << ' ' << exact(p->y()) << ' ' << exact(p->z()) << '\n';
      out << "  endloop\n endfacet\n";
    };
    for (int i = 0; i < mesh.panel_count(); ++i) {
      facet(i, 0, 1, 2);
      if (!mesh.is_triangle(i)) facet(i, 0, 2, 3);
    }
    out << "endsolid " << name << '\n';
  });
}

void write_obj(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions&) {
  require_no_symmetry(mesh, "OBJ");
  write_atomically(path, [&](std::ostream& out) {
    out << "# seabem mesh " << mesh.name << "\n";
    for (int v = 0; v < mesh.vertex_count(); ++v)
      out << "v " << exact(mesh.vertices(v, 0)) << ' ' << exact(mesh.vertices(v, 1)) << ' '
          << exact(mesh.vertices(v, 2)) << '\n';
    for (int i = 0; i < mesh.panel_count(); ++i) {
      out << 'f';
      for (int k = 0; k < mesh.vertex_count(i); ++k) out << ' ' << mesh.faces(i, k) + 1;
      out << '\n';
    }
  });
}

}  // namespace seabem::detail
