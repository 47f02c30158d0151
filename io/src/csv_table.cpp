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

namespace {
/// The row's key cells ("omega = 1, heading_deg = 180, dof = Surge") for a message.
std::string row_keys(const Table& t, const std::vector<std::string>& row) {
  static const char* const kKeys[] = {"omega",     "heading_deg", "dof",       "dof_i", "dof_j",
                                      "sea_state", "location",    "component", "cut"};
  std::string s;
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    for (const char* k : kKeys)
      if (t.columns[c] == k) s += (s.empty() ? "" : ", ") + t.columns[c] + " = " + row[c];
  return s;
}
}  // namespace

void CsvTable::require_finite(const std::filesystem::path& path) const {
  for (const auto& r : table_.rows)
    for (std::size_t c = 0; c < r.size(); ++c)
      if (r[c] == "nan" || r[c] == "inf" || r[c] == "-inf")
        throw Error(fmt::format("{}: the result '{}' is not finite ({}) at {}: a non-finite result is never written",
                                path.filename().string(), table_.columns[c], r[c], row_keys(table_, r)));
}

void CsvTable::write(const std::filesystem::path& path) const { atomic_write(path, text()); }

}  // namespace seabem::io
