// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/csv_table.hpp"

#include <fmt/format.h>

#include <cmath>

#include "seabem/error.hpp"
#include "seabem/io/files.hpp"

namespace seabem::io {

CsvTable::CsvTable(std::vector<std::string> header_lines, std::vector<std::string> columns)
    : table_{std::move(header_lines), std::move(columns), {}} {}

CsvTable& CsvTable::row(std::vector<std::string> cells) {
  SEABEM_REQUIRE(cells.size() == table_.columns.size(), "CSV row has the wrong number of cells");
  table_.rows.push_back(std::move(cells));
  return *this;
}

std::string CsvTable::num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.10g}", v);
}

namespace {
void append_line(std::string& s, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) s += ',';
    s += cells[i];
  }
  s += '\n';
}
}  // namespace

std::string CsvTable::text() const {
  std::string s;
  for (const auto& h : table_.header) s += "# " + h + "\n";
  append_line(s, table_.columns);
  for (const auto& r : table_.rows) append_line(s, r);
  return s;
}

void CsvTable::write(const std::filesystem::path& path) const { atomic_write(path, text()); }

}  // namespace seabem::io
