// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The per-frequency cache that makes runs resumable (`seabem run --resume`): one JSON file per
/// solved frequency, OUTD/frequencies/omega_<omega>.json, holding the solver::FrequencyResult
/// (matrices as seabem/io/json_matrix.hpp), the fingerprint of the inputs it was solved for and a
/// checksum of the rest (io::content_hash of the document without its "checksum"), so that an
/// entry edited or damaged into another valid JSON document is recognised and solved again.
#include <filesystem>
#include <optional>
#include <string>

#include "seabem/solver/solver.hpp"

namespace seabem::io {

/// OUTD/frequencies/omega_<omega, 9 decimals>.json at zero speed, and
/// OUTD/frequencies/encounter_<omega_e, 9 decimals>_U<speed>.json at forward speed.
std::filesystem::path frequency_cache_file(const std::filesystem::path& outd, double omega, double speed = 0.0);

/// Writes the result (atomically) with the fingerprint: coefficients, forces, the waves of its rows
/// with their encounter frequencies, and the panel potentials and pressures when it has them.
void save_frequency(const std::filesystem::path& outd, const std::string& fingerprint,
                    const solver::FrequencyResult& result);

/// The result as one JSON text (the cache's fields without fingerprint and checksum; failed results
/// with their error), and back for the problem it solves: how the MPI ranks send their results to
/// rank 0 (docs/cluster.md). Doubles round-trip exactly.
std::string result_message(const solver::FrequencyResult& result);
solver::FrequencyResult result_from_message(const std::string& text, const solver::EncounterProblem& problem);

/// The cached solution of the problem, when the file exists, is readable, matches its checksum,
/// holds a successful result of the same fingerprint, speed and waves (same order) and, if
/// need_panels, the panel potentials and pressures; otherwise nothing (the problem is solved
/// again). When the file exists but is malformed or fails its checksum, *damaged (if given) says
/// why, naming the file.
std::optional<solver::FrequencyResult> load_frequency(const std::filesystem::path& outd, const std::string& fingerprint,
                                                      const solver::EncounterProblem& problem, bool need_panels,
                                                      std::string* damaged = nullptr);

}  // namespace seabem::io
