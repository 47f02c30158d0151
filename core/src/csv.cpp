// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/core/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "seabem/error.hpp"

namespace seabem {

bool CsvData::has_column(const std::string& name) const {
  for (const auto& c : columns)
    if (c == name) return true;
  return false;
}

std::size_t CsvData::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw InputError(file.string(), "no column '" + name + "' in the header line");
}

const std::string& CsvData::text(std::size_t row, const std::string& name) const {
  if (row >= rows.size()) throw Error("seabem: CSV row index out of range in " + file.string());
  return rows[row][column(name)];
}

double CsvData::number(std::size_t row, const std::string& name) const {
  const std::string& s = text(row, name);
  if (s == "inf" || s == "+inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan" || s == "NaN") return std::numeric_limits<double>::quiet_NaN();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw InputError(file.string(), lines[row], 0, "column '" + name + "': expected a number, found '" + s + "'");
  return v;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

CsvData parse_csv(const std::string& text, const std::filesystem::path& file) {
  CsvData csv;
  csv.file = file;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      csv.comments.push_back(line.size() > 1 && line[1] == ' ' ? line.substr(2) : line.substr(1));
      continue;
    }
    auto cells = split_csv_line(line);
    if (csv.columns.empty()) {
      csv.columns = std::move(cells);
      continue;
    }
    if (cells.size() != csv.columns.size())
      throw InputError(
          file.string(), n, 0,
          "expected " + std::to_string(csv.columns.size()) + " cells, found " + std::to_string(cells.size()));
    csv.rows.push_back(std::move(cells));
    csv.lines.push_back(n);
  }
  if (csv.columns.empty()) throw InputError(file.string(), "no column header line");
  return csv;
}

CsvData read_csv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_csv(s.str(), file);
}

}  // namespace seabem
