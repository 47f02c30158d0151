// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Helpers for the test suite: where the shared reference folder is, scratch folders, and its CSV
/// files read through seabem::read_csv.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "seabem/core/csv.hpp"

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

/// A CSV table as seabem::read_csv reads it (the project's one CSV reader: '#' comments, a header
/// line, rows of as many cells; InputError with file:line otherwise). number() also takes an empty
/// cell, as NaN: reference tables leave a cell empty where the source gives no value.
struct Table : CsvData {
  double number(std::size_t row, const std::string& name) const {
    return text(row, name).empty() ? std::numeric_limits<double>::quiet_NaN() : CsvData::number(row, name);
  }
};

/// Reads a CSV file (seabem::read_csv); throws InputError when it cannot be read or is malformed.
inline Table read_csv(const std::filesystem::path& path) { return Table{seabem::read_csv(path)}; }

}  // namespace seabem::test

/// Skips the current test, loudly, when a file of the shared reference folder is absent.
#define SEABEM_REQUIRE_SHARED_FILE(rel)                                                                            \
  do {                                                                                                             \
    if (!std::filesystem::exists(::seabem::test::shared_dir() / (rel)))                                            \
      GTEST_SKIP() << "SKIPPED: shared reference file absent: " << (::seabem::test::shared_dir() / (rel)).string() \
                   << " (configure with -DSEABEM_SHARED_DIR=/path/to/shared)";                                     \
  } while (0)
