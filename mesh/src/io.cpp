// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh I/O front end: format dispatch, the line/column-aware text scanner, the common finishing
// step (validation, scaling, vertex merging, triangle detection, symmetry) and atomic writes.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <unistd.h>

#include "io_detail.hpp"

namespace seabem {
namespace detail {

// ---------------------------------------------------------------- TextScanner

TextScanner::TextScanner(std::string file, std::string text, int first_line)
    : file_(std::move(file)), text_(std::move(text)), line_(first_line) {}

void TextScanner::skip_blanks() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++pos_;
      ++line_;
      line_start_ = pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else {
      break;
    }
  }
}

bool TextScanner::at_end() {
  skip_blanks();
  return pos_ >= text_.size();
}

static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

Token TextScanner::eof_token() const {
  // Report the end of the file on the last line that has content (not on the empty line after
  // a final newline), one column after its last character.
  std::size_t last = text_.find_last_not_of(" \t\r\n\f\v");
  if (last == std::string::npos) return Token{{}, 1, 1};
  const int line =
      line_ - static_cast<int>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(last), text_.end(), '\n'));
  const std::size_t start = text_.rfind('\n', last);
  const int column = static_cast<int>(last - (start == std::string::npos ? 0 : start + 1)) + 2;
  return Token{{}, line, column};
}

Token TextScanner::next(std::string_view what) {
  skip_blanks();
  if (pos_ >= text_.size()) fail(eof_token(), "expected " + std::string(what) + ", found end of file");
  Token t{{}, line_, column()};
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_blank(text_[pos_])) ++pos_;
  t.text = std::string_view(text_).substr(start, pos_ - start);
  return t;
}

Token TextScanner::peek() {
  if (at_end()) return Token{{}, line_, column()};
  const std::size_t pos = pos_, start = line_start_;
  const int line = line_;
  Token t = next("");
  pos_ = pos;
  line_start_ = start;
  line_ = line;
  return t;
}

Token TextScanner::next_on_line() {
  while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
  if (pos_ >= text_.size() || text_[pos_] == '\n') return Token{{}, line_, column()};
  Token t{{}, line_, column()};
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_blank(text_[pos_])) ++pos_;
  t.text = std::string_view(text_).substr(start, pos_ - start);
  return t;
}

void TextScanner::skip_line() { (void)rest_of_line(); }

std::string_view TextScanner::rest_of_line() {
  const std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::string_view s = std::string_view(text_).substr(start, pos_ - start);
  if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
    line_start_ = pos_;
  }
  return s;
}

std::vector<Token> next_line_tokens(TextScanner& s) {
  std::vector<Token> out;
  if (s.at_end()) return out;
  for (Token t = s.next_on_line(); !t.text.empty(); t = s.next_on_line()) out.push_back(t);
  s.skip_line();
  return out;
}

std::string found(const Token& t) {
  if (t.text.empty()) return "found end of line";
  std::string s(t.text.substr(0, 40));
  return "found '" + s + (t.text.size() > 40 ? "...'" : "'");
}

void TextScanner::require_room(const Token& at, std::size_t count, std::size_t per_item, std::string_view what) const {
  // Each number takes at least two characters (a digit and a separator; the last may lack one). One
  // item more is let through, so that a file cut short in its last item is read up to the spot.
  const std::size_t left = text_.size() - pos_ + 1, can_hold = left / (2 * std::max<std::size_t>(per_item, 1));
  if (count > can_hold + 1)
    fail(at, "the file declares " + std::to_string(count) + " " + std::string(what) + ", but the rest of it (" +
                 std::to_string(left - 1) + " bytes) can hold at most " + std::to_string(can_hold) +
                 " (a wrong count, or a truncated file)");
}

double TextScanner::to_double(const Token& t, std::string_view what) const {
  if (t.text.empty()) fail(t, "expected " + std::string(what) + ", found end of line");
  // Fortran writes exponents as D (1.0D+00) and may write a leading '+': accept both.
  std::string s(t.text);
  for (char& c : s)
    if (c == 'D' || c == 'd') c = 'e';
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;
  double v = 0;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range)
    fail(t, "expected " + std::string(what) + " (a finite number), " + found(t) + " (out of range)");
  if (ec != std::errc() || ptr != e) fail(t, "expected " + std::string(what) + " (a number), " + found(t));
  if (!std::isfinite(v)) fail(t, "expected " + std::string(what) + " (a finite number), " + found(t));
  return v;
}

int TextScanner::to_int(const Token& t, std::string_view what) const {
  if (t.text.empty()) fail(t, "expected " + std::string(what) + ", found end of line");
  const char* b = t.text.data();
  const char* e = t.text.data() + t.text.size();
  if (*b == '+') ++b;
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e || v < INT32_MIN || v > INT32_MAX) {
    // Some writers print integers as 4.0 or 4.: accept an exactly integral real.
    std::string s(t.text);
    char* endp = nullptr;
    const double d = std::strtod(s.c_str(), &endp);
    if (endp == s.c_str() + s.size() && std::isfinite(d) && d == std::floor(d) && std::abs(d) < 2e9)
      return static_cast<int>(d);
    fail(t, "expected " + std::string(what) + " (an integer), " + found(t));
  }
  return static_cast<int>(v);
}

void TextScanner::fail(const Token& t, const std::string& message) const {
  throw InputError(file_, t.line, t.column, message);
}

void TextScanner::fail_here(const std::string& message) const {
  if (text_.find_first_not_of(" \t\r\n\f\v", pos_) == std::string::npos) fail(eof_token(), message);
  throw InputError(file_, line_, column(), message);
}

// ---------------------------------------------------------------- finishing

namespace {

struct CellKey {
  std::int64_t i, j, k;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& c) const {
    std::uint64_t h = static_cast<std::uint64_t>(c.i) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(c.j) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(c.k) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// Merges raw vertices closer than tol, numbering merged vertices in order of first use by the
// faces (so that a mesh written and read back gets the same vertex table). Returns the raw ->
// merged map (-1 = unused) and fills out with the merged coordinates (representative = first seen).
std::vector<int> merge_vertices(const RawMesh& raw, double tol, std::vector<double>& out) {
  const std::size_t nv = raw.xyz.size() / 3;
  std::vector<int> map(nv, -1);
  const double h = tol > 0 ? tol : 1.0;
  std::unordered_map<CellKey, std::vector<int>, CellHash> grid;
  grid.reserve(nv);
  auto key_of = [&](const double* p) {
    return CellKey{static_cast<std::int64_t>(std::floor(p[0] / h)), static_cast<std::int64_t>(std::floor(p[1] / h)),
                   static_cast<std::int64_t>(std::floor(p[2] / h))};
  };
  for (const auto& f : raw.faces) {
    for (int c = 0; c < 4; ++c) {
      const int r = f[static_cast<std::size_t>(c)];
      if (r < 0 || map[static_cast<std::size_t>(r)] >= 0) continue;
      const double* p = &raw.xyz[3 * static_cast<std::size_t>(r)];
      const CellKey k = key_of(p);
      int hit = -1;
      for (int di = -1; di <= 1 && hit < 0; ++di)
        for (int dj = -1; dj <= 1 && hit < 0; ++dj)
          for (int dk = -1; dk <= 1 && hit < 0; ++dk) {
            auto it = grid.find(CellKey{k.i + di, k.j + dj, k.k + dk});
            if (it == grid.end()) continue;
            for (int m : it->second) {
              const double* q = &out[3 * static_cast<std::size_t>(m)];
              const double d2 =
                  (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
              if (d2 <= tol * tol) {
                hit = m;
                break;
              }
            }
          }
      if (hit < 0) {
        hit = static_cast<int>(out.size() / 3);
        out.insert(out.end(), p, p + 3);
        grid[k].push_back(hit);
      }
      map[static_cast<std::size_t>(r)] = hit;
    }
  }
  return map;
}

// A quad with a repeated vertex is a triangle: drop cyclically consecutive repeats (WAMIT's
// convention for triangles in a low-order .gdf is a repeated vertex). A panel that collapses
// further is kept as a zero-area triangle so that the quality check can report it.
std::array<int, 4> canonical_face(std::array<int, 4> f) {
  const int n = f[3] < 0 ? 3 : 4;
  std::array<int, 4> g{-1, -1, -1, -1};
  int k = 0;
  for (int c = 0; c < n; ++c) {
    const int v = f[static_cast<std::size_t>(c)];
    if (k > 0 && g[static_cast<std::size_t>(k - 1)] == v) continue;
    g[static_cast<std::size_t>(k++)] = v;
  }
  if (k > 1 && g[static_cast<std::size_t>(k - 1)] == g[0]) --k;
  if (k == 4) return g;
  if (k == 3) return {g[0], g[1], g[2], -1};
  if (n == 3) return f;           // degenerate triangle: keep as it was
  return {f[0], f[1], f[2], -1};  // collapsed quad: zero-area triangle
}

}  // namespace

MeshWithInfo finish(RawMesh raw, MeshFileInfo info, const ReadOptions& options, const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!(std::isfinite(options.length_scale) && options.length_scale > 0))
    throw InputError(file,
                     "length_scale must be a positive finite number, got " + std::to_string(options.length_scale));
  if (raw.faces.empty()) throw InputError(file, "the file lists no panels");
  const int nv = static_cast<int>(raw.xyz.size() / 3);
  for (std::size_t i = 0; i < raw.faces.size(); ++i) {
    const int line = i < raw.face_lines.size() ? raw.face_lines[i] : 0;
    for (int c = 0; c < 4; ++c) {
      const int v = raw.faces[i][static_cast<std::size_t>(c)];
      if ((c < 3 && v < 0) || v >= nv)
        throw InputError(file, line, 0,
                         "panel " + std::to_string(i + 1) + " refers to vertex " + std::to_string(v + 1) +
                             " but the file has " + std::to_string(nv) + " vertices");
    }
  }
  for (double v : raw.xyz)
    if (!std::isfinite(v)) throw InputError(file, "a vertex coordinate is not finite");
  info.panels_in_file = static_cast<int>(raw.faces.size());
  info.vertices_in_file = nv;
  info.symmetry = raw.symmetry;

  for (double& v : raw.xyz) v *= options.length_scale;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int i = 0; i < nv; ++i)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], raw.xyz[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c)]);
      hi[c] = std::max(hi[c], raw.xyz[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c)]);
    }
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  std::vector<double> merged;
  const std::vector<int> map = merge_vertices(raw, std::max(0.0, options.merge_tolerance) * diag, merged);

  Points vertices(static_cast<Eigen::Index>(merged.size() / 3), 3);
  for (Eigen::Index i = 0; i < vertices.rows(); ++i)
    for (int c = 0; c < 3; ++c) vertices(i, c) = merged[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(c)];
  Faces faces(static_cast<Eigen::Index>(raw.faces.size()), 4);
  for (std::size_t i = 0; i < raw.faces.size(); ++i) {
    std::array<int, 4> f = raw.faces[i];
    for (int& v : f)
      if (v >= 0) v = map[static_cast<std::size_t>(v)];
    f = canonical_face(f);
    for (int c = 0; c < 4; ++c) faces(static_cast<Eigen::Index>(i), c) = f[static_cast<std::size_t>(c)];
  }
  Eigen::VectorXi bodies;
  if (!raw.bodies.empty())
    bodies = Eigen::Map<const Eigen::VectorXi>(raw.bodies.data(), static_cast<Eigen::Index>(raw.bodies.size()));
  MeshWithInfo out;
  out.mesh = make_mesh(std::move(vertices), std::move(faces), std::move(raw.zones), std::move(bodies));
  out.mesh.symmetry = raw.symmetry;
  if (options.expand_symmetry && (raw.symmetry.xz || raw.symmetry.yz)) out.mesh = expand_symmetry(out.mesh);
  out.mesh.name = path.stem().string();
  out.info = std::move(info);
  return out;
}

// ---------------------------------------------------------------- files

std::string read_text(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "file not found");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string(), "is a directory, expected a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "read error");
  return std::move(ss).str();
}

void write_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::filesystem::path tmp =
      dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw Error("seabem: cannot open " + tmp.string() + " for writing (writing " + path.string() + ")");
      out.exceptions(std::ios::badbit | std::ios::failbit);
      write(out);
      out.flush();
      out.close();
    }
    std::filesystem::rename(tmp, path);
  } catch (const std::ios_base::failure&) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Error("seabem: write error on " + path.string());
  } catch (const std::filesystem::filesystem_error& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Error("seabem: cannot write " + path.string() + " (" + e.code().message() + ")");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

std::string exact(double v) {
  char buf[40];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, ptr);
}

void require_no_symmetry(const Mesh& mesh, std::string_view format) {
  if (mesh.symmetry.xz || mesh.symmetry.yz)
    throw Error("seabem: " + std::string(format) +
                " files cannot store symmetry flags; call expand_symmetry(mesh) before writing");
}

}  // namespace detail

// ---------------------------------------------------------------- public API

namespace {
std::string lower_extension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}
}  // namespace

MeshFormat format_from_extension(const std::filesystem::path& path) {
  const std::string e = lower_extension(path);
  if (e == ".gdf") return MeshFormat::Gdf;
  if (e == ".dat") return MeshFormat::NemohDat;
  if (e == ".pnl") return MeshFormat::HamsPnl;
  if (e == ".vtk") return MeshFormat::Vtk;
  if (e == ".vtp") return MeshFormat::Vtp;
  if (e == ".stl") return MeshFormat::Stl;
  if (e == ".obj") return MeshFormat::Obj;
  if (e == ".ply") return MeshFormat::Ply;
  if (e == ".off") return MeshFormat::Off;
  return MeshFormat::Assimp;
}

MeshFormat format_from_name(std::string_view name) {
  std::string n(name);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (n == "auto") return MeshFormat::Auto;
  return n == "dat" ? MeshFormat::NemohDat : format_from_extension("x." + n);
}

MeshWithInfo read_mesh_with_info(const std::filesystem::path& path, const ReadOptions& options) {
  const MeshFormat f = options.format == MeshFormat::Auto ? format_from_extension(path) : options.format;
  switch (f) {
    case MeshFormat::Gdf:
      return detail::read_gdf(path, options);
    case MeshFormat::NemohDat:
      return detail::read_nemoh(path, options);
    case MeshFormat::HamsPnl:
      return detail::read_hams(path, options);
    case MeshFormat::Vtk:
      return detail::read_vtk_legacy(path, options);
    case MeshFormat::Vtp:
      return detail::read_vtp(path, options);
    case MeshFormat::Off:
      return detail::read_off(path, options);
    default:  // STL, OBJ, PLY and the rest
      return detail::read_assimp(path, options);
  }
}

Mesh read_mesh(const std::filesystem::path& path, const ReadOptions& options) {
  return read_mesh_with_info(path, options).mesh;
}

void write_mesh(const Mesh& mesh, const std::filesystem::path& path, MeshFormat format) {
  WriteOptions o;
  o.format = format;
  write_mesh(mesh, path, o);
}

void write_mesh(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options) {
  const MeshFormat f = options.format == MeshFormat::Auto ? format_from_extension(path) : options.format;
  switch (f) {
    case MeshFormat::Gdf:
      return detail::write_gdf(mesh, path, options);
    case MeshFormat::NemohDat:
      return detail::write_nemoh(mesh, path, options);
    case MeshFormat::HamsPnl:
      return detail::write_hams(mesh, path, options);
    case MeshFormat::Vtk:
    case MeshFormat::Vtp:
      detail::require_no_symmetry(mesh, "VTK");
      return detail::write_vtk_file(path, mesh, {}, f == MeshFormat::Vtp);
    case MeshFormat::Stl:
      return detail::write_stl(mesh, path, options);
    case MeshFormat::Obj:
      return detail::write_obj(mesh, path, options);
    default:
      throw Error("seabem: cannot write mesh format of " + path.string() +
                  " (writers: .gdf, .dat, .pnl, .vtk, .vtp, .stl, .obj)");
  }
}

}  // namespace seabem
