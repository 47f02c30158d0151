// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// seabem's CSV tables: a '#' block stating units and conventions, one line of column names, then
/// the rows; built in memory, written atomically, and kept as a plain record (Table) that the
/// report document carries and that the readers of a run folder fill from the files
/// (docs/output_formats.md).
#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace seabem::io {

/// A table as written: header lines (without "# "), column names, rows of cells (text as written).
struct Table {
  std::vector<std::string> header;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  /// The index of the column called `name`, or columns.size() when there is none.
  std::size_t column(std::string_view name) const {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  }
};

/// A CSV table built in memory and written atomically.
class CsvTable {
 public:
  /// header_lines: each is written as "# <line>"; columns: the column names.
  CsvTable(std::vector<std::string> header_lines, std::vector<std::string> columns);
  /// Adds one row; throws seabem::Error when it has the wrong number of cells.
  CsvTable& row(std::vector<std::string> cells);
  /// Appends a header line (written before the column names).
  void add_header(std::string line) { table_.header.push_back(std::move(line)); }
  /// A number with 10 significant digits ("nan", "inf", "-inf" for the non-finite).
  static std::string num(double v);
  std::string text() const;
  /// Writes the table atomically.
  void write(const std::filesystem::path& path) const;
  /// Throws seabem::Error naming the file, the column and the row's keys (omega, heading, DOF, ...)
  /// for a "nan", "inf" or "-inf" cell: the check of a table of results before it is written (tables
  /// where NaN marks an undefined value, as statistics.csv's periods of a zero response, skip it).
  void require_finite(const std::filesystem::path& path) const;
  const Table& table() const { return table_; }
  std::size_t size() const { return table_.rows.size(); }

 private:
  Table table_;
};

}  // namespace seabem::io
