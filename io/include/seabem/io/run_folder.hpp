// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The reader of a finished run's output folder (docs/output_formats.md), for `seabem report OUTD`:
/// its seabem CSV tables (seabem::read_csv) and JSON documents, read once; every consumer (the
/// report document, the statistics of `seabem report --deck`) takes this record.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "seabem/core/csv.hpp"

namespace seabem::io {

/// The tables a run writes, by file stem: rao, rao_nondimensional, coefficients, excitation, loads,
/// statistics, spectra, mesh_convergence.
const std::vector<std::string>& run_table_names();

struct RunFolder {
  std::filesystem::path dir;
  std::map<std::string, CsvData> tables;  ///< the tables present, by file stem
  nlohmann::json hydrostatics;            ///< hydrostatics.json (null when absent)
  nlohmann::json summary;                 ///< summary.json (null when absent)
  /// The record of the run.complete marker (seabem/io/run_status.hpp); null: the run that wrote the
  /// folder did not finish (interrupted, failed, still running), its files may be a mix.
  nlohmann::json status;
  bool complete() const { return !status.is_null(); }
  bool has(const std::string& table) const { return tables.count(table) > 0; }
  /// The table; throws InputError naming the missing file.
  const CsvData& table(const std::string& name) const;
};

/// Reads the folder; absent files are left out, malformed ones throw InputError (file:line).
/// Throws InputError when dir is not a folder. An incomplete folder is read as it is (complete()
/// says so: the caller refuses or warns).
RunFolder read_run_folder(const std::filesystem::path& dir);

/// A JSON file; throws InputError naming the file when it is unreadable or malformed.
nlohmann::json read_json(const std::filesystem::path& file);

}  // namespace seabem::io
