// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Short-term sea-state statistics of a finished run (docs/report.md): reads OUTD/rao.csv,
/// OUTD/hydrostatics.json and (if present) OUTD/loads.csv back, combines them with the deck's sea
/// states (SEAS), points (POIN), duration (DURA) and spreading (SPRD), and writes
/// OUTD/statistics.csv and OUTD/spectra.csv. Moments are integrated by seabem::spectra
/// (response.hpp) over the WAVE frequency with the deep-water encounter frequency.
#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

#include "deck.hpp"
#include "seabem/spectra/spectra.hpp"

namespace seabem::app {

/// A complex transfer-function table read back from a CSV of a run.
struct TransferTable {
  std::vector<double> omega;         ///< n_omega wave frequencies, rad/s, strictly increasing
  std::vector<double> headings_deg;  ///< n_headings, propagation direction, deg, as in the file
  std::vector<std::string> names;    ///< n_series (DOF names "Surge".."Yaw", or "cut|component")
  std::vector<std::string> units;    ///< n_series, per metre of wave amplitude
  /// values[h] is n_omega x n_series, complex, per metre of wave amplitude.
  std::vector<Eigen::MatrixXcd> values;
  double speed = 0.0;  ///< m/s (rao.csv only)
};

/// Reads OUTD/rao.csv (columns omega, heading_deg, speed, dof, re, im). Throws seabem::Error
/// (file:line) on a missing file, column or an incomplete omega x heading x dof grid.
TransferTable read_rao_csv(const std::filesystem::path& file);
/// Reads loads.csv (columns omega, heading_deg, cut, component, re, im); series "cut|component".
TransferTable read_loads_csv(const std::filesystem::path& file);

/// The wave spectrum of a SEAS card: ITTC (Hs, T1), BRET (Hs, Tp), JONS (Hs, Tp, gamma),
/// PM (Hs, with g), SS n (Bretschneider with the sea-state table's most probable Hs and Tp).
spectra::WaveSpectrum spectrum_of(const SeaStateSpec& sea, double g);

/// What write_statistics did.
struct StatisticsSummary {
  int rows = 0;                       ///< data rows of statistics.csv (0: no SEAS card, nothing written)
  bool mirrored = false;              ///< port/starboard mirror headings added for short-crested seas
  std::vector<std::string> warnings;  ///< grouped, human-readable (also in the file's header)
};

/// Computes the statistics of every response of the run in OUTD for every sea state and heading
/// (long-crested, and short-crested cos^2s when config.spreading_s > 0) and writes
/// OUTD/statistics.csv and OUTD/spectra.csv atomically. Uses of config: sea_states, points,
/// duration_hours, spreading_s, g, job, title, deck. Without sea states it writes nothing (rows = 0)
/// and removes a stale statistics.csv / spectra.csv of an earlier run in OUTD.
/// Throws seabem::Error when rao.csv or hydrostatics.json is missing or malformed.
StatisticsSummary write_statistics(const RunConfig& config, const std::filesystem::path& outd);

}  // namespace seabem::app
