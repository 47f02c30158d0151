// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Reading the tables of the Markdown documentation in tests that check a page against the code
/// (e.g. docs/deck.md against the deck's card table).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace seabem::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A cell of a Markdown table as plain text: backticks dropped, "\|" read as "|", blanks trimmed.
inline std::string plain_cell(const std::string& cell) {
  std::string s;
  for (std::size_t i = 0; i < cell.size(); ++i) {
    if (cell[i] == '`') continue;
    if (cell[i] == '\\' && i + 1 < cell.size() && cell[i + 1] == '|') continue;
    s += cell[i];
  }
  const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/// The cells (plain text) of a Markdown table row "| a | b | c |"; an escaped "\|" does not split.
inline std::vector<std::string> table_cells(const std::string& row) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|' && row[i - 1] != '\\') {
      out.push_back(plain_cell(cell));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return out;
}

/// A table row of a Markdown text and its 1-based line.
struct TableRow {
  std::vector<std::string> cells;
  std::string text;
  int line = 0;
};

/// The rows of every table in `markdown` whose line starts with `prefix` (e.g. "| `" for rows whose
/// first cell is code).
inline std::vector<TableRow> table_rows(const std::string& markdown, const std::string& prefix) {
  std::vector<TableRow> out;
  std::istringstream in(markdown);
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.rfind(prefix, 0) == 0) out.push_back({table_cells(line), line, n});
  }
  return out;
}

}  // namespace seabem::test
