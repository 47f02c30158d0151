// SPDX-License-Identifier: GPL-3.0-or-later
// VTK writers (legacy ASCII .vtk POLYDATA and XML .vtp PolyData, "VTK File Formats", Kitware,
// VTK User's Guide 11th ed., ch. 19) with per-panel cell data for ParaView, and readers for the
// ASCII forms of both (POLYDATA / UNSTRUCTURED_GRID legacy files, ascii-format .vtp). The
// readers restore the "zone" and "body" cell arrays when present.
#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "io_detail.hpp"

namespace seabem {
namespace detail {

namespace {

// Legacy VTK names cannot contain white space.
std::string legacy_name(std::string s) {
  for (char& c : s)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
  return s.empty() ? std::string("field") : s;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

// Flattened real arrays (name, components, values) of one panel field.
struct Flat {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

std::vector<Flat> flatten(const Mesh& mesh, const std::vector<PanelField>& fields) {
  const Eigen::Index n = mesh.panel_count();
  std::vector<Flat> out;
  for (const PanelField& f : fields) {
    auto check = [&](Eigen::Index rows) {
      if (rows != n)
        throw Error("seabem: write_vtk: field '" + f.name + "' has " + std::to_string(rows) +
                    " values but the mesh has " + std::to_string(n) + " panels");
    };
    if (const auto* r = std::get_if<Eigen::VectorXd>(&f.values)) {
      check(r->size());
      out.push_back({f.name, 1, std::vector<double>(r->data(), r->data() + n)});
    } else if (const auto* c = std::get_if<Eigen::VectorXcd>(&f.values)) {
      check(c->size());
      Flat re{f.name + "_re", 1, {}}, im{f.name + "_im", 1, {}}, ab{f.name + "_abs", 1, {}};
      for (Eigen::Index i = 0; i < n; ++i) {
        re.values.push_back((*c)(i).real());
        im.values.push_back((*c)(i).imag());
        ab.values.push_back(std::abs((*c)(i)));
      }
      out.push_back(std::move(re));
      out.push_back(std::move(im));
      out.push_back(std::move(ab));
    } else {
      const auto& p = std::get<Points>(f.values);
      check(p.rows());
      Flat v{f.name, 3, {}};
      for (Eigen::Index i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k) v.values.push_back(p(i, k));
      out.push_back(std::move(v));
    }
  }
  return out;
}

void write_legacy(std::ostream& out, const Mesh& mesh, const std::vector<Flat>& flat, const std::string& title) {
  const int n = mesh.panel_count();
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
  out << "POINTS " << mesh.vertex_count() << " double\n";
  for (int v = 0; v < mesh.vertex_count(); ++v)
    out << exact(mesh.vertices(v, 0)) << ' ' << exact(mesh.vertices(v, 1)) << ' ' << exact(mesh.vertices(v, 2)) << '\n';
  int size = 0;
  for (int i = 0; i < n; ++i) size += mesh.vertex_count(i) + 1;
  out << "POLYGONS " << n << ' ' << size << '\n';
  for (int i = 0; i < n; ++i) {
    out << mesh.vertex_count(i);
    for (int k = 0; k < mesh.vertex_count(i); ++k) out << ' ' << mesh.faces(i, k);
    out << '\n';
  }
  out << "CELL_DATA " << n << '\n';
  out << "SCALARS zone int 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) out << static_cast<int>(mesh.zones[static_cast<std::size_t>(i)]) << '\n';
  out << "SCALARS body int 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) out << mesh.bodies(i) << '\n';
  for (const Flat& f : flat) {
    if (f.components == 1)
      out << "SCALARS " << legacy_name(f.name) << " double 1\nLOOKUP_TABLE default\n";
    else
      out << "VECTORS " << legacy_name(f.name) << " double\n";
    for (std::size_t k = 0; k < f.values.size(); ++k)
      out << exact(f.values[k]) << ((k + 1) % static_cast<std::size_t>(f.components) == 0 ? '\n' : ' ');
  }
}

void write_xml(std::ostream& out, const Mesh& mesh, const std::vector<Flat>& flat) {
  const int n = mesh.panel_count();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<PolyData>\n";
  out << "<Piece NumberOfPoints=\"" << mesh.vertex_count()
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" << n << "\">\n";
  out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (int v = 0; v < mesh.vertex_count(); ++v)
    out << exact(mesh.vertices(v, 0)) << ' ' << exact(mesh.vertices(v, 1)) << ' ' << exact(mesh.vertices(v, 2)) << '\n';
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < mesh.vertex_count(i); ++k) out << (k ? " " : "") << mesh.faces(i, k);
    out << '\n';
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long long off = 0;
  for (int i = 0; i < n; ++i) {
    off += mesh.vertex_count(i);
    out << off << '\n';
  }
  out << "</DataArray>\n</Polys>\n<CellData Scalars=\"zone\">\n";
  out << "<DataArray type=\"Int32\" Name=\"zone\" format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) out << static_cast<int>(mesh.zones[static_cast<std::size_t>(i)]) << '\n';
  out << "</DataArray>\n<DataArray type=\"Int32\" Name=\"body\" format=\"ascii\">\n";
  for (int i = 0; i < n; ++i) out << mesh.bodies(i) << '\n';
  out << "</DataArray>\n";
  for (const Flat& f : flat) {
    out << "<DataArray type=\"Float64\" Name=\"" << xml_escape(f.name) << "\" NumberOfComponents=\"" << f.components
        << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < f.values.size(); ++k)
      out << exact(f.values[k]) << ((k + 1) % static_cast<std::size_t>(f.components) == 0 ? '\n' : ' ');
    out << "</DataArray>\n";
  }
  out << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

// Zone and body tags from integer cell arrays (validated).
void set_tags(RawMesh& raw, const std::vector<long long>* zones, const std::vector<long long>* bodies,
              const std::string& file, int zone_line) {
  if (zones) {
    for (long long z : *zones)
      if (z < 0 || z > 2)
        throw InputError(
            file, zone_line, 0,
            "expected zone tags 0 (diffracting), 1 (non-diffracting) or 2 (lid), found " + std::to_string(z));
    for (long long z : *zones) raw.zones.push_back(static_cast<Zone>(z));
  }
  if (bodies)
    for (long long b : *bodies) raw.bodies.push_back(static_cast<int>(b));
}

std::vector<long long> read_ints(TextScanner& s, std::size_t count, const std::string& what) {
  s.require_room(s.peek(), count, 1, "values (" + what + ")");
  std::vector<long long> out(count);
  for (auto& v : out) v = s.next_int(what);
  return out;
}

/// Cells of a legacy file as read (unstructured grids may list other cell sizes until CELL_TYPES).
struct LegacyCells {
  std::vector<std::array<int, 4>> faces;
  std::vector<int> nv, lines;  // vertex count and file line of each cell
};

/// The "zone" and "body" cell tags of a legacy file, where present.
struct LegacyTags {
  std::vector<long long> zones, bodies;
  bool have_zones = false, have_bodies = false;
  int zone_line = 0;
};

/// A POLYGONS / CELLS section after its keyword kw: the VTK >= 9 layout (OFFSETS, CONNECTIVITY) or
/// the classic one (a vertex count and the indices per cell).
void read_legacy_cells(TextScanner& s, const Token& kw, const std::string& file, long long npoints, bool ugrid,
                       LegacyCells& out) {
  const int n = s.next_int("the number of cells");
  const int size = s.next_int("the cell list size");
  if (n <= 0) s.fail(kw, "expected a positive number of cells");
  if (s.peek().text == "OFFSETS") {
    // VTK >= 9 legacy layout (file version 5.1): n offsets (cells + 1), then size indices.
    s.next("OFFSETS");
    s.next("the offsets' data type");
    const std::vector<long long> offsets = read_ints(s, static_cast<std::size_t>(n), "a cell offset");
    const Token tc = s.next("CONNECTIVITY");
    if (tc.text != "CONNECTIVITY") s.fail(tc, "expected CONNECTIVITY, " + found(tc));
    s.next("the connectivity data type");
    const int line = s.line();
    const std::vector<long long> conn = read_ints(s, static_cast<std::size_t>(size), "a vertex index");
    if (offsets.front() != 0 || offsets.back() != size)
      s.fail(kw, "expected offsets from 0 to the connectivity size " + std::to_string(size));
    for (int i = 0; i + 1 < n; ++i) {
      const long long nv = offsets[static_cast<std::size_t>(i) + 1] - offsets[static_cast<std::size_t>(i)];
      if (nv < 3 || nv > 4)
        throw InputError(file, line, 0,
                         "cell " + std::to_string(i + 1) + " has " + std::to_string(nv) +
                             " vertices, expected a triangle or quadrilateral");
      std::array<int, 4> f{-1, -1, -1, -1};
      for (long long c = 0; c < nv; ++c) {
        const long long idx = conn[static_cast<std::size_t>(offsets[static_cast<std::size_t>(i)] + c)];
        if (idx < 0 || idx >= npoints)
          throw InputError(
              file, line, 0,
              "vertex index " + std::to_string(idx) + " out of range (" + std::to_string(npoints) + " points)");
        f[static_cast<std::size_t>(c)] = static_cast<int>(idx);
      }
      out.faces.push_back(f);
      out.nv.push_back(static_cast<int>(nv));
      out.lines.push_back(line);
    }
    return;
  }
  int used = 0;
  for (int i = 0; i < n; ++i) {
    const Token tn = s.next("the vertex count of cell " + std::to_string(i + 1) + " of " + std::to_string(n));
    const int nv = s.to_int(tn, "a vertex count");
    std::array<int, 4> f{-1, -1, -1, -1};
    if (nv != 3 && nv != 4 && !ugrid)
      s.fail(tn, "expected a triangle or quadrilateral (3 or 4 vertices), " + found(tn));
    for (int c = 0; c < nv; ++c) {
      const Token tv = s.next("a vertex index");
      const int idx = s.to_int(tv, "a vertex index");
      if (idx < 0 || idx >= npoints)
        s.fail(tv, "vertex index " + std::to_string(idx) + " out of range (" + std::to_string(npoints) + " points)");
      if (c < 4) f[static_cast<std::size_t>(c)] = idx;
    }
    used += nv + 1;
    out.faces.push_back(f);
    out.nv.push_back(nv);
    out.lines.push_back(tn.line);
  }
  if (used != size)
    s.fail(kw, "cell list size " + std::to_string(size) + " does not match the cells (" + std::to_string(used) + ")");
}

/// A SCALARS block of a CELL_DATA / POINT_DATA section: the integer "zone" and "body" cell tags are
/// kept, anything else is skipped.
void read_legacy_scalars(TextScanner& s, const Token& kw, long long section_count, bool in_cell_data, LegacyTags& t) {
  if (section_count < 0) s.fail(kw, "expected CELL_DATA or POINT_DATA before SCALARS");
  const std::string name(s.next("a field name").text);
  s.next("a data type");
  int comps = 1;
  const Token tc = s.next_on_line();
  if (!tc.text.empty()) comps = s.to_int(tc, "the number of components");
  s.skip_line();
  const Token lt = s.next("LOOKUP_TABLE");
  if (lt.text != "LOOKUP_TABLE") s.fail(lt, "expected LOOKUP_TABLE, " + found(lt));
  s.skip_line();
  const std::size_t count = static_cast<std::size_t>(section_count) * static_cast<std::size_t>(comps);
  if (in_cell_data && comps == 1 && (name == "zone" || name == "body")) {
    if (name == "zone") t.zone_line = s.line();
    (name == "zone" ? t.zones : t.bodies) = read_ints(s, count, "an integer '" + name + "' tag");
    (name == "zone" ? t.have_zones : t.have_bodies) = true;
  } else {
    for (std::size_t i = 0; i < count; ++i) s.next_double("a value of field '" + name + "'");
  }
}

}  // namespace

void write_vtk_file(const std::filesystem::path& path, const Mesh& mesh, const std::vector<PanelField>& fields,
                    bool xml) {
  const std::vector<Flat> flat = flatten(mesh, fields);
  write_atomically(path, [&](std::ostream& out) {
    if (xml)
      write_xml(out, mesh, flat);
    else {
      std::string title = mesh.name.empty() ? std::string("seabem mesh") : "seabem mesh " + mesh.name;
      for (char& c : title)
        if (c == '\n' || c == '\r') c = ' ';
      write_legacy(out, mesh, flat, title.substr(0, 255));
    }
  });
}

// ---------------------------------------------------------------- legacy reader

MeshWithInfo read_vtk_legacy(const std::filesystem::path& path, const ReadOptions& options) {
  std::string text = read_text(path);
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string::npos)
    throw InputError(path.string(), 1, 0, "empty file, expected '# vtk DataFile Version ...'");
  TextScanner s(path.string(), std::move(text));
  MeshFileInfo info;
  info.format = MeshFormat::Vtk;
  const std::string l1(s.rest_of_line());
  if (l1.rfind("# vtk DataFile", 0) != 0)
    throw InputError(path.string(), 1, 1, "expected '# vtk DataFile Version ...', found '" + l1.substr(0, 40) + "'");
  info.header = std::string(s.rest_of_line());
  Token t = s.next("ASCII or BINARY");
  if (t.text != "ASCII") s.fail(t, "expected ASCII (binary legacy VTK is not supported), " + found(t));
  t = s.next("DATASET");
  if (t.text != "DATASET") s.fail(t, "expected DATASET, " + found(t));
  t = s.next("POLYDATA or UNSTRUCTURED_GRID");
  const bool ugrid = t.text == "UNSTRUCTURED_GRID";
  if (!ugrid && t.text != "POLYDATA") s.fail(t, "expected POLYDATA or UNSTRUCTURED_GRID, " + found(t));

  RawMesh raw;
  LegacyTags tags;
  long long npoints = -1;
  LegacyCells cells;
  long long section_count = -1;  // size of the current CELL_DATA / POINT_DATA section
  bool in_cell_data = false;
  while (!s.at_end()) {
    const Token kw = s.next("a section keyword");
    const std::string k(kw.text);
    if (k == "POINTS") {
      const Token tn = s.next("the number of points");
      npoints = s.to_int(tn, "the number of points");
      if (npoints <= 0) s.fail(kw, "expected a positive number of points");
      s.skip_line();  // data type
      s.require_room(tn, static_cast<std::size_t>(npoints), 3, "points (POINTS, 3 numbers each)");
      raw.xyz.resize(3 * static_cast<std::size_t>(npoints));
      for (auto& v : raw.xyz) v = s.next_double("a point coordinate (POINTS " + std::to_string(npoints) + ")");
    } else if (k == "POLYGONS" || k == "CELLS") {
      read_legacy_cells(s, kw, path.string(), npoints, ugrid, cells);
    } else if (k == "CELL_TYPES") {
      const int n = s.next_int("the number of cell types");
      if (n != static_cast<int>(cells.faces.size())) s.fail(kw, "CELL_TYPES count differs from CELLS");
      for (int i = 0; i < n; ++i) {
        const Token tt = s.next("a cell type");
        const int type = s.to_int(tt, "a cell type");
        const int nv = cells.nv[static_cast<std::size_t>(i)];
        const bool ok = (type == 5 && nv == 3) || (type == 9 && nv == 4) || (type == 7 && (nv == 3 || nv == 4));
        if (!ok) s.fail(tt, "expected a triangle (5), quad (9) or 3-4 vertex polygon (7) cell, " + found(tt));
      }
    } else if (k == "CELL_DATA" || k == "POINT_DATA") {
      section_count = s.next_int("the number of values");
      in_cell_data = k == "CELL_DATA";
    } else if (k == "SCALARS") {
      read_legacy_scalars(s, kw, section_count, in_cell_data, tags);
    } else if (k == "VECTORS" || k == "NORMALS") {
      if (section_count < 0) s.fail(kw, "expected CELL_DATA or POINT_DATA before " + k);
      s.next("a field name");
      s.next("a data type");
      for (long long i = 0; i < 3 * section_count; ++i) s.next_double("a vector component");
    } else if (k == "FIELD") {
      s.next("a field data name");
      const int arrays = s.next_int("the number of arrays");
      for (int a = 0; a < arrays; ++a) {
        s.next("an array name");
        const int comps = s.next_int("the number of components");
        const int tuples = s.next_int("the number of tuples");
        s.next("a data type");
        for (long long i = 0; i < static_cast<long long>(comps) * tuples; ++i) s.next_double("a field value");
      }
    } else if (k == "METADATA") {
      // VTK >= 9 writes METADATA blocks (INFORMATION, COMPONENT_NAMES) ended by a blank line.
      s.skip_line();
      for (;;) {
        const std::string_view l = s.rest_of_line();
        if (l.find_first_not_of(" \t\r") == std::string_view::npos) break;  // blank line or end of file
      }
    } else if (k == "VERTICES" || k == "LINES" || k == "TRIANGLE_STRIPS") {
      s.fail(kw, "expected POLYGONS (panels), found " + k + " (points, lines and strips are not panels)");
    } else {
      s.fail(kw, "expected a VTK section keyword (POINTS, POLYGONS, CELLS, CELL_DATA, SCALARS, ...), " + found(kw));
    }
  }
  if (npoints < 0) throw InputError(path.string(), s.line(), 0, "no POINTS section");
  if (cells.faces.empty()) throw InputError(path.string(), s.line(), 0, "no POLYGONS (or CELLS) section");
  for (std::size_t i = 0; i < cells.faces.size(); ++i)
    if (cells.nv[i] != 3 && cells.nv[i] != 4)
      throw InputError(path.string(), cells.lines[i], 0,
                       "expected a triangle or quadrilateral cell, found " + std::to_string(cells.nv[i]) + " vertices");
  raw.faces = std::move(cells.faces);
  raw.face_lines = std::move(cells.lines);
  const auto n = raw.faces.size();
  if (tags.have_zones && tags.zones.size() != n)
    throw InputError(path.string(), tags.zone_line, 0, "zone array length differs from the cell count");
  if (tags.have_bodies && tags.bodies.size() != n)
    throw InputError(path.string(), "body array length differs from the cell count");
  set_tags(raw, tags.have_zones ? &tags.zones : nullptr, tags.have_bodies ? &tags.bodies : nullptr, path.string(),
           tags.zone_line);
  return finish(std::move(raw), std::move(info), options, path);
}

// ---------------------------------------------------------------- XML PolyData reader

namespace {

struct XmlArray {
  std::string body;  // text between the tags
  int line = 0;      // line of the first character of body
  std::string format;
  int components = 1;
};

int line_at(const std::string& text, std::size_t pos) {
  return 1 + static_cast<int>(std::count(text.begin(),
                                         text.begin() + static_cast<std::ptrdiff_t>(std::min(pos, text.size())), '\n'));
}

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto a = tag.find(key);
  if (a == std::string::npos) return {};
  const auto b = tag.find('"', a + key.size());
  return tag.substr(a + key.size(), b - a - key.size());
}

// The DataArray inside element `parent` (e.g. "Points") named `name` (empty: the first one).
bool find_array(const std::string& text, const std::string& parent, const std::string& name, XmlArray& out) {
  const auto p0 = text.find("<" + parent);
  if (p0 == std::string::npos) return false;
  const auto p1 = text.find("</" + parent, p0);
  std::size_t pos = p0;
  for (;;) {
    const auto a = text.find("<DataArray", pos);
    if (a == std::string::npos || a > p1) return false;
    const auto e = text.find('>', a);
    if (e == std::string::npos) return false;
    const std::string tag = text.substr(a, e - a);
    pos = e;
    if (!name.empty() && attribute(tag, "Name") != name) continue;
    const auto c = text.find("</DataArray", e);
    if (c == std::string::npos) return false;
    out.body = text.substr(e + 1, c - e - 1);
    out.line = line_at(text, e + 1);
    out.format = attribute(tag, "format");
    const std::string nc = attribute(tag, "NumberOfComponents");
    out.components = nc.empty() ? 1 : std::atoi(nc.c_str());
    return true;
  }
}

}  // namespace

MeshWithInfo read_vtp(const std::filesystem::path& path, const ReadOptions& options) {
  const std::string file = path.string();
  const std::string text = read_text(path);
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string::npos)
    throw InputError(file, 1, 0, "empty file, expected a VTK XML PolyData file");
  if (text.find("<VTKFile") == std::string::npos || text.find("PolyData") == std::string::npos)
    throw InputError(file, 1, 0, "expected a VTK XML file of type PolyData (<VTKFile type=\"PolyData\">)");
  const auto piece = text.find("<Piece");
  if (piece == std::string::npos) throw InputError(file, "expected a <Piece> element");
  const std::string ptag = text.substr(piece, text.find('>', piece) - piece);
  const int piece_line = line_at(text, piece);
  auto count_attr = [&](const char* name) {
    const std::string v = attribute(ptag, name);
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < 0)
      throw InputError(file, piece_line, 0,
                       std::string("expected an integer attribute ") + name + " on <Piece>, found '" + v + "'");
    return n;
  };
  const long npoints = count_attr("NumberOfPoints");
  const long npolys = count_attr("NumberOfPolys");
  if (text.find("<Piece", piece + 1) != std::string::npos)
    throw InputError(file, "several <Piece> elements are not supported");

  auto get = [&](const std::string& parent, const std::string& name, bool required, XmlArray& a) {
    if (!find_array(text, parent, name, a)) {
      if (required)
        throw InputError(file, piece_line, 0,
                         "expected a DataArray " + (name.empty() ? parent : name) + " in <" + parent + ">");
      return false;
    }
    if (a.format != "ascii")
      throw InputError(
          file, a.line, 0,
          "expected format=\"ascii\" data (binary and appended .vtp are not supported), found '" + a.format + "'");
    return true;
  };
  MeshFileInfo info;
  info.format = MeshFormat::Vtp;
  RawMesh raw;
  XmlArray pts, conn, offs;
  get("Points", "", true, pts);
  get("Polys", "connectivity", true, conn);
  get("Polys", "offsets", true, offs);
  {
    TextScanner s(file, pts.body, pts.line);
    s.require_room(Token{{}, piece_line, 0}, static_cast<std::size_t>(npoints), 3,
                   "points (NumberOfPoints, 3 numbers each)");
    raw.xyz.resize(3 * static_cast<std::size_t>(npoints));
    for (auto& v : raw.xyz) v = s.next_double("a point coordinate (NumberOfPoints = " + std::to_string(npoints) + ")");
    if (!s.at_end()) s.fail(s.next(""), "more point coordinates than NumberOfPoints = " + std::to_string(npoints));
  }
  std::vector<long long> offsets, connectivity;
  {
    TextScanner s(file, offs.body, offs.line);
    offsets = read_ints(s, static_cast<std::size_t>(npolys),
                        "a polygon offset (NumberOfPolys = " + std::to_string(npolys) + ")");
  }
  {
    TextScanner s(file, conn.body, conn.line);
    while (!s.at_end()) {
      const Token t = s.next("a vertex index");
      const int idx = s.to_int(t, "a vertex index");
      if (idx < 0 || idx >= npoints)
        s.fail(t, "vertex index " + std::to_string(idx) + " out of range (" + std::to_string(npoints) + " points)");
      connectivity.push_back(idx);
    }
  }
  long long prev = 0;
  for (long i = 0; i < npolys; ++i) {
    const long long nv = offsets[static_cast<std::size_t>(i)] - prev;
    if (nv != 3 && nv != 4)
      throw InputError(file, offs.line, 0,
                       "polygon " + std::to_string(i + 1) + " has " + std::to_string(nv) +
                           " vertices, expected a triangle or quadrilateral");
    if (offsets[static_cast<std::size_t>(i)] > static_cast<long long>(connectivity.size()))
      throw InputError(file, offs.line, 0, "offsets run past the connectivity array");
    std::array<int, 4> f{-1, -1, -1, -1};
    for (long long c = 0; c < nv; ++c)
      f[static_cast<std::size_t>(c)] = static_cast<int>(connectivity[static_cast<std::size_t>(prev + c)]);
    raw.faces.push_back(f);
    raw.face_lines.push_back(conn.line);
    prev = offsets[static_cast<std::size_t>(i)];
  }
  if (prev != static_cast<long long>(connectivity.size()))
    throw InputError(
        file, conn.line, 0,
        "connectivity has " + std::to_string(connectivity.size()) + " entries, offsets use " + std::to_string(prev));
  XmlArray za, ba;
  std::vector<long long> zones, bodies;
  const bool hz = get("CellData", "zone", false, za), hb = get("CellData", "body", false, ba);
  if (hz) {
    TextScanner s(file, za.body, za.line);
    zones = read_ints(s, static_cast<std::size_t>(npolys), "a zone tag");
  }
  if (hb) {
    TextScanner s(file, ba.body, ba.line);
    bodies = read_ints(s, static_cast<std::size_t>(npolys), "a body label");
  }
  set_tags(raw, hz ? &zones : nullptr, hb ? &bodies : nullptr, file, za.line);
  return finish(std::move(raw), std::move(info), options, path);
}

}  // namespace detail

void write_vtk(const std::filesystem::path& path, const Mesh& mesh, const std::vector<PanelField>& fields) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  detail::write_vtk_file(path, mesh, fields, e == ".vtp");
}

}  // namespace seabem
