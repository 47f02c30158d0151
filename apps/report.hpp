// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The self-contained HTML report of a run (docs/report.md): OUTD/report.html with matplotlib
/// plots embedded as base64 PNG, made by the Python script apps/report/seabem_report.py, which is
/// embedded into the binary at build time and run as a separate process with an explicit
/// interpreter (default_python(): Debian python3 with python3-matplotlib). The script reads one JSON data
/// document (report_document) that the run builds from its results in memory and `seabem report
/// OUTD` from the run folder's files (io::read_run_folder); it reads no other file.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "seabem/io/csv_table.hpp"
#include "seabem/io/run_folder.hpp"

namespace seabem::app {

/// The environment's SEABEM_PYTHON when set, else the Python 3 with numpy and matplotlib found when
/// seabem was configured (CMake cache SEABEM_PYTHON).
std::filesystem::path default_python();

struct ReportOptions {
  std::filesystem::path python = default_python();  ///< interpreter with numpy and matplotlib
};

/// What the report shows: the run's tables by name (rao, coefficients, excitation, loads, statistics,
/// spectra, ...), hydrostatics.json's and summary.json's documents (the summary holds what was run,
/// the natural periods and every warning of the run; null when absent).
struct ReportData {
  std::filesystem::path outd;  ///< where report.html goes
  std::map<std::string, io::Table> tables;
  nlohmann::json hydrostatics;
  nlohmann::json summary;
};

/// The report data of a run folder's files.
ReportData report_data(const io::RunFolder& folder);

/// The JSON document the script reads: {"seabem_version", "output_dir", "hydrostatics", "summary",
/// "tables": {name: {"header": [...], "columns": [...], "rows": [[cell, ...], ...]}}}.
nlohmann::json report_document(const ReportData& data);

struct ReportResult {
  std::filesystem::path html;         ///< OUTD/report.html
  std::vector<std::string> warnings;  ///< what the report could not show (missing tables, ...)
};

/// Writes OUTD/report.html (atomically: the script writes a temporary file and renames it). Needs
/// at least the rao or the coefficients table. Throws seabem::Error with the script's last error
/// lines when Python or matplotlib is missing or the script fails.
ReportResult write_report(const ReportData& data, const ReportOptions& options = {});

}  // namespace seabem::app
