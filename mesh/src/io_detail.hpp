// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Shared machinery of the mesh readers/writers (private to seabem_mesh_io): a text scanner that
/// knows line and column, the raw panel soup every reader produces, and the atomic file writer.
#include <array>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "seabem/error.hpp"
#include "seabem/mesh/io.hpp"

namespace seabem::detail {

/// One whitespace-separated token with its 1-based line and column.
struct Token {
  std::string_view text;
  int line = 0;
  int column = 0;
};

/// Walks a text buffer token by token or line by line, remembering line and column, and turns
/// tokens into numbers with errors that say where and what was expected.
class TextScanner {
 public:
  /// first_line: line number of text's first line in the file (for pieces of a file).
  TextScanner(std::string file, std::string text, int first_line = 1);

  const std::string& file() const { return file_; }
  /// True when only whitespace remains.
  bool at_end();
  /// Next token; throws InputError("expected <what>, found end of file") at the end.
  Token next(std::string_view what);
  /// The next token without consuming it (empty text at the end of the file).
  Token peek();
  /// Next token of the current line, or an empty token (line = current) if the line has no more.
  Token next_on_line();
  /// Skips to the start of the next line.
  void skip_line();
  /// Rest of the current line (without the newline), advancing to the next line.
  std::string_view rest_of_line();
  /// Current line number (1-based) and column.
  int line() const { return line_; }
  int column() const { return static_cast<int>(pos_ - line_start_) + 1; }

  /// Throws at `at` when `count` items of `per_item` numbers each cannot fit in what is left of the
  /// text: a header count is checked against the file's size before anything is allocated from it.
  void require_room(const Token& at, std::size_t count, std::size_t per_item, std::string_view what) const;

  double to_double(const Token& t, std::string_view what) const;
  int to_int(const Token& t, std::string_view what) const;
  double next_double(std::string_view what) { return to_double(next(what), what); }
  int next_int(std::string_view what) { return to_int(next(what), what); }

  [[noreturn]] void fail(const Token& t, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;

 private:
  void skip_blanks();       // spaces, tabs, CR and newlines
  Token eof_token() const;  // end of file, located after the last non-blank character
  std::string file_;
  std::string text_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

/// Tokens of the next non-blank line (empty at the end of the file); the scanner moves past it.
std::vector<Token> next_line_tokens(TextScanner& s);

/// "found 'abc'" / "found end of file" for messages.
std::string found(const Token& t);

/// Panels as a reader found them, before merging, scaling and symmetry expansion.
struct RawMesh {
  std::vector<double> xyz;                ///< 3 per vertex.
  std::vector<std::array<int, 4>> faces;  ///< 0-based; [3] = -1 for a triangle.
  std::vector<int> face_lines;            ///< Source line of each face (for messages), may be empty.
  std::vector<Zone> zones;                ///< Optional, one per face.
  std::vector<int> bodies;                ///< Optional, one per face.
  Symmetry symmetry;
};

/// Validates and finishes a raw mesh: finite coordinates, indices in range, scaling, vertex
/// merging, quads with a repeated vertex -> triangles, then symmetry expansion if asked.
MeshWithInfo finish(RawMesh raw, MeshFileInfo info, const ReadOptions& options, const std::filesystem::path& path);

/// Reads a whole file into a string; InputError when missing or unreadable.
std::string read_text(const std::filesystem::path& path);

/// Writes through a temporary file in the target folder and renames it over path; on any
/// exception the temporary file is removed and the exception rethrown.
void write_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

/// Writes numbers so that they read back exactly (17 significant digits).
std::string exact(double v);

/// Throws seabem::Error when the mesh has symmetry flags that the format cannot store.
void require_no_symmetry(const Mesh& mesh, std::string_view format);

// Per-format readers (text already loaded) and writers.
MeshWithInfo read_gdf(const std::filesystem::path& path, const ReadOptions& options);
MeshWithInfo read_nemoh(const std::filesystem::path& path, const ReadOptions& options);
MeshWithInfo read_hams(const std::filesystem::path& path, const ReadOptions& options);
MeshWithInfo read_vtk_legacy(const std::filesystem::path& path, const ReadOptions& options);
MeshWithInfo read_vtp(const std::filesystem::path& path, const ReadOptions& options);
MeshWithInfo read_off(const std::filesystem::path& path, const ReadOptions& options);
MeshWithInfo read_assimp(const std::filesystem::path& path, const ReadOptions& options);

void write_gdf(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options);
void write_nemoh(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options);
void write_hams(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options);
void write_stl(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options);
void write_obj(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options);
/// VTK writer behind write_vtk and write_mesh: xml = true for .vtp PolyData, else legacy ASCII.
void write_vtk_file(const std::filesystem::path& path, const Mesh& mesh, const std::vector<PanelField>& fields,
                    bool xml);

}  // namespace seabem::detail
