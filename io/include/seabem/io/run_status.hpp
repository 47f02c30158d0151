// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Whether a run folder is complete, and which of its files are seabem's (docs/output_formats.md).
/// A run removes the marker OUTD/run.complete and the outputs of an earlier run when it starts, and
/// writes the marker last, once every file of the run is written: a folder without it is incomplete
/// (the run was interrupted, failed or is still running). Only seabem's own outputs are touched,
/// never other files of the folder; the --resume cache (frequencies/) stays.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace seabem::io {

/// The marker's name in OUTD.
inline constexpr const char* kRunCompleteName = "run.complete";

/// The outputs that keep their name from run to run: the CSV tables, hydrostatics.json,
/// summary.json, report.html.
const std::vector<std::string>& fixed_output_names();

/// The WAMIT and NetCDF files of a job: JOB.1 .3 .3fk .3sc .4 .hst .out .nc.
std::vector<std::string> job_output_names(const std::string& job);

/// seabem's outputs present in outd, sorted: the fixed names, the files of `job` and of the job an
/// earlier run.complete or summary.json names, the files an earlier run.complete lists, the panel
/// pressure files (pressure_omega*_heading*.vtk), and temporaries (NAME.tmp.<pid>) of any of them
/// that a killed run left behind. Never the marker, the lock, the cache or any other file.
std::vector<std::string> seabem_outputs(const std::filesystem::path& outd, const std::string& job);

/// Removes the marker and seabem_outputs(outd, job); returns the names removed (without the marker).
/// Throws seabem::Error naming a file that cannot be removed.
std::vector<std::string> remove_earlier_outputs(const std::filesystem::path& outd, const std::string& job);

/// Writes OUTD/run.complete (atomically): the record given plus "files", the seabem outputs now in
/// the folder.
void write_run_complete(const std::filesystem::path& outd, const std::string& job, nlohmann::json record);

/// The marker's record; null when the folder has none (incomplete). Throws InputError when it is
/// malformed.
nlohmann::json read_run_complete(const std::filesystem::path& outd);

}  // namespace seabem::io
