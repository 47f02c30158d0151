// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The self-contained HTML report of a run (docs/report.md): OUTD/report.html with matplotlib
/// plots embedded as base64 PNG, made by the Python script apps/report/seabem_report.py, which is
/// embedded into the binary at build time and run with /usr/bin/python3 (Debian python3-matplotlib).
#include <filesystem>
#include <string>
#include <vector>

namespace seabem::app {

struct ReportOptions {
  std::filesystem::path python = "/usr/bin/python3";  ///< interpreter with numpy and matplotlib
};

struct ReportResult {
  std::filesystem::path html;         ///< OUTD/report.html
  std::vector<std::string> warnings;  ///< what the report could not show (missing files, ...)
};

/// Writes OUTD/report.html (atomically: the script writes a temporary file and renames it) from
/// the CSV/JSON outputs of a run in OUTD. Needs at least OUTD/rao.csv or OUTD/coefficients.csv.
/// Throws seabem::Error with the script's last error lines when Python or matplotlib is missing
/// or the script fails.
ReportResult write_report(const std::filesystem::path& outd, const ReportOptions& options = {});

}  // namespace seabem::app
