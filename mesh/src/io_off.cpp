// SPDX-License-Identifier: GPL-3.0-or-later
// Geomview OFF, read by us in double precision with file:line errors (assimp 5.2's OFF importer
// crashed on malformed files that fuzzing found, and reads single precision):
//   [ST][C][N]OFF [nv nf [ne]]        keyword; the counts may follow on the same line or the next
//   nv nf ne                           edge count optional, ignored
//   x y z [normal, colour, texture]    nv vertex lines: the first three numbers are the position
//   k i1 .. ik [colour]                nf face lines: k = 3 or 4 panel vertices, 0-based indices
// '#' starts a comment to the end of the line; blank lines are skipped. 4OFF (4D) and nOFF
// (n-dimensional) are refused. Faces of one or two vertices (points, lines) are not panels and are
// skipped, as assimp did.
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io_detail.hpp"

namespace seabem::detail {

namespace {

/// The text with every '#' comment blanked to the end of its line and a lone CR (old Mac line end)
/// made a newline; lines and columns are as an editor shows them.
std::string blank_comments(std::string text) {
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char& c = text[i];
    if (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) c = '\n';
    if (c == '\n')
      comment = false;
    else if (c == '#')
      comment = true;
    if (comment) c = ' ';
  }
  return text;
}

/// Every token of a vertex or face line after the ones read must be a number (colours, normals):
/// anything else is a malformed line, not data to skip.
void require_numbers(TextScanner& s, const std::vector<Token>& t, std::size_t from, std::string_view what) {
  for (std::size_t i = from; i < t.size(); ++i) s.to_double(t[i], what);
}

/// The vertex and face counts: the tokens after the keyword on its line, or the next line's.
std::pair<int, int> read_counts(TextScanner& s, std::vector<Token> t, const Token& keyword) {
  if (t.empty()) t = next_line_tokens(s);
  if (t.size() < 2 || t.size() > 3)
    s.fail(t.empty() ? keyword : t[0], "expected the OFF counts 'vertices faces [edges]' (two or three whole numbers)");
  const int nv = s.to_int(t[0], "the OFF vertex count"), nf = s.to_int(t[1], "the OFF face count");
  if (t.size() == 3) s.to_int(t[2], "the OFF edge count");
  if (nv < 3 || nf < 1) s.fail(t[0], fmt::format("expected at least 3 vertices and 1 face, found {} and {}", nv, nf));
  s.require_room(t[0], static_cast<std::size_t>(nv) + static_cast<std::size_t>(nf), 3, "vertices and faces");
  return {nv, nf};
}

/// One face line into `raw` (skipped when it has fewer than three vertices).
void read_face(TextScanner& s, const std::vector<Token>& t, int nv, RawMesh& raw) {
  const int k = s.to_int(t[0], "the face's vertex count");
  if (k < 1) s.fail(t[0], fmt::format("expected a face's vertex count (3 or 4), found {}", k));
  if (k > 4)
    s.fail(t[0], fmt::format("a face of {} vertices: panels must be triangles or quadrilaterals (split it first)", k));
  if (t.size() < static_cast<std::size_t>(k) + 1)
    s.fail(t.back(), fmt::format("expected {} vertex indices on this face line, found {}", k, t.size() - 1));
  std::array<int, 4> q{-1, -1, -1, -1};
  for (int i = 0; i < k; ++i) {
    const Token& w = t[static_cast<std::size_t>(i) + 1];
    q[static_cast<std::size_t>(i)] = s.to_int(w, "a vertex index");
    if (q[static_cast<std::size_t>(i)] < 0 || q[static_cast<std::size_t>(i)] >= nv)
      s.fail(w, fmt::format("expected a vertex index from 0 to {}, {}", nv - 1, found(w)));
  }
  require_numbers(s, t, static_cast<std::size_t>(k) + 1, "a face colour value");
  if (k < 3) return;
  raw.faces.push_back(q);
  raw.face_lines.push_back(t[0].line);
}

}  // namespace

MeshWithInfo read_off(const std::filesystem::path& path, const ReadOptions& options) {
  std::string text = blank_comments(read_text(path));
  TextScanner s(path.string(), std::move(text));
  std::vector<Token> head = next_line_tokens(s);
  if (head.empty()) throw InputError(path.string(), 1, 0, "empty file (or comments only), expected 'OFF'");
  const Token keyword = head[0];
  const std::string_view k = keyword.text;
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF")
    s.fail(keyword, "expected 'OFF' at the start of an OFF file, " + found(keyword));
  if (k.find_first_not_of("STCN") < k.size() - 3)
    s.fail(keyword, "only 3D OFF files ([ST][C][N]OFF) are read, " + found(keyword));
  head.erase(head.begin());
  const auto [nv, nf] = read_counts(s, std::move(head), keyword);
  RawMesh raw;
  raw.xyz.reserve(3 * static_cast<std::size_t>(nv));
  for (int v = 0; v < nv; ++v) {
    const std::vector<Token> t = next_line_tokens(s);
    if (t.empty()) s.fail_here(fmt::format("expected vertex {} of {} (x y z)", v + 1, nv));
    if (t.size() < 3) s.fail(t.back(), fmt::format("expected x y z on this vertex line, found {} values", t.size()));
    for (int c = 0; c < 3; ++c) raw.xyz.push_back(s.to_double(t[static_cast<std::size_t>(c)], "a vertex coordinate"));
    require_numbers(s, t, 3, "a vertex normal, colour or texture value");
  }
  for (int f = 0; f < nf; ++f) {
    const std::vector<Token> t = next_line_tokens(s);
    if (t.empty()) s.fail_here(fmt::format("expected face {} of {} (k i1 .. ik)", f + 1, nf));
    read_face(s, t, nv, raw);
  }
  if (!s.at_end())
    s.fail(s.peek(), fmt::format("expected the end of the file after {} faces, {}", nf, found(s.peek())));
  if (raw.faces.empty()) throw InputError(path.string(), "the file has no triangles or quadrilaterals");
  MeshFileInfo info;
  info.format = MeshFormat::Off;
  return finish(std::move(raw), std::move(info), options, path);
}

}  // namespace seabem::detail
