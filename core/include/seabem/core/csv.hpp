// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Reading CSV tables: the one home of the reader for seabem's own tables and the reference
/// tables of the tests. Format: any number of lines starting with '#' (kept as comments), one
/// header line of column names, then rows of the same number of cells; cells may be quoted with
/// '"'; empty lines are skipped. Errors are seabem::InputError naming the file and line.
#include <filesystem>
#include <string>
#include <vector>

namespace seabem {

struct CsvData {
  std::filesystem::path file;
  std::vector<std::string> comments;  ///< the '#' lines, without the '#' and one following blank
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  ///< 1-based line of each row in the file

  bool has_column(const std::string& name) const;
  /// Index of a column; throws InputError when the file has no such column.
  std::size_t column(const std::string& name) const;
  const std::string& text(std::size_t row, const std::string& name) const;
  /// A cell as a number ("inf", "-inf" and "nan" accepted); throws InputError with file:line
  /// when the cell is not a number.
  double number(std::size_t row, const std::string& name) const;
};

/// Splits one line at commas outside double quotes (quotes removed, '\r' dropped).
std::vector<std::string> split_csv_line(const std::string& line);
/// Parses CSV text; `file` names it in error messages.
CsvData parse_csv(const std::string& text, const std::filesystem::path& file);
/// Reads a CSV file; throws InputError when it cannot be read or is malformed.
CsvData read_csv(const std::filesystem::path& file);

}  // namespace seabem
