// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The per-frequency cache that makes runs resumable (`seabem run --resume`): one JSON file per
/// solved frequency, OUTD/frequencies/omega_<omega>.json, holding the solver::FrequencyResult
/// (matrices as seabem/io/json_matrix.hpp) and the fingerprint of the inputs it was solved for.
#include <filesystem>
#include <optional>
#include <string>

#include "seabem/solver/solver.hpp"

namespace seabem::io {

/// OUTD/frequencies/omega_<omega, 9 decimals>.json.
std::filesystem::path frequency_cache_file(const std::filesystem::path& outd, double omega);

/// Writes the result (atomically) with the fingerprint.
void save_frequency(const std::filesystem::path& outd, const std::string& fingerprint,
                    const solver::FrequencyResult& result);

/// The cached result of omega, when the file exists, is readable, holds a successful result of
/// the same fingerprint and, if need_panels, the panel potentials; otherwise nothing (the
/// frequency is solved again).
std::optional<solver::FrequencyResult> load_frequency(const std::filesystem::path& outd, const std::string& fingerprint,
                                                      double omega, bool need_panels);

}  // namespace seabem::io
