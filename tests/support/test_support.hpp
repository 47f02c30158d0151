// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Helpers for the test suite: where the shared reference folder is, and a reader for its CSV
/// files ('#' comment block, then a header line, then rows).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace seabem::test {

inline std::filesystem::path shared_dir() { return std::filesystem::path(SEABEM_SHARED_DIR); }
inline std::filesystem::path source_dir() { return std::filesystem::path(SEABEM_SOURCE_DIR); }
inline std::filesystem::path binary_dir() { return std::filesystem::path(SEABEM_BINARY_DIR); }

/// A scratch folder of the current test: temp/<area>/<suite>.<test>. ctest runs every test in its
/// own process and in parallel, so tests must not share file names.
inline std::filesystem::path test_temp_dir(const std::string& area) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() / area;
  if (info) dir /= std::string(info->test_suite_name()) + "." + info->name();
  std::filesystem::create_directories(dir);
  return dir;
}

/// A CSV table: column names and rows of strings; number(row, "col") parses one cell.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    throw std::runtime_error("no column '" + name + "'");
  }
  const std::string& text(std::size_t row, const std::string& name) const {
    return rows.at(row).at(static_cast<std::size_t>(column(name)));
  }
  double number(std::size_t row, const std::string& name) const {
    const std::string& s = text(row, name);
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s.empty() || s == "nan") return std::numeric_limits<double>::quiet_NaN();
    return std::stod(s);
  }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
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

/// Reads a CSV, skipping leading lines that start with '#'. Throws if the file cannot be read.
inline Table read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (t.columns.empty())
      t.columns = split_csv_line(line);
    else
      t.rows.push_back(split_csv_line(line));
  }
  return t;
}

}  // namespace seabem::test

/// Skips the current test, loudly, when a file of the shared reference folder is absent.
#define SEABEM_REQUIRE_SHARED_FILE(rel)                                                                            \
  do {                                                                                                             \
    if (!std::filesystem::exists(::seabem::test::shared_dir() / (rel)))                                            \
      GTEST_SKIP() << "SKIPPED: shared reference file absent: " << (::seabem::test::shared_dir() / (rel)).string() \
                   << " (configure with -DSEABEM_SHARED_DIR=/path/to/shared)";                                     \
  } while (0)
