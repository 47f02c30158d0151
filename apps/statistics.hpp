// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 7 of `seabem run`: short-term sea-state statistics (docs/report.md) of the run's RAOs
/// (and sectional loads) for the deck's sea states (SEAS), points (POIN), duration (DURA) and
/// spreading (SPRD): statistics.csv and spectra.csv. Moments are integrated by seabem::spectra
/// (response.hpp) over the WAVE frequency with the encounter frequency at the run's depth. The run
/// hands its results in memory (statistics_input from the stage records); `seabem report --deck`
/// builds the same input from a run folder's files (statistics_input from io::RunFolder).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "deck.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/io/run_folder.hpp"
#include "seabem/io/transfer_table.hpp"
#include "seabem/spectra/spectra.hpp"

namespace seabem::app {

struct PreparedBodies;
struct WavePairs;
struct Motions;
struct SectionalLoads;

/// What the statistics need to know about a body.
struct StatisticsBody {
  std::string name;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();                 ///< m (motions and points are about it)
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();  ///< m
  double waterline_length = 1.0;                                 ///< m (scales the symmetry test)
  bool fixed = false;  ///< held fixed (FIXD): no motion statistics (its motions are zero by constraint)
};

/// A natural frequency of summary.json (undamped; docs/motions.md), repeated in statistics.csv's header.
struct NaturalPeriod {
  std::string dof;
  double omega_n = 0.0;  ///< rad/s
};

struct StatisticsInput {
  /// Motion RAOs, series k = DOF k of the bodies (6 Nb), m/m and rad/m.
  io::TransferTable rao;
  /// Sectional loads (location = cut, component = load component), N/m and N m/m; absent without cuts.
  std::optional<io::TransferTable> loads;
  std::vector<StatisticsBody> bodies;
  double speed = 0.0;                          ///< m/s along +x
  std::vector<NaturalPeriod> natural_periods;  ///< the DOFs with restoring (none without a summary)
  std::string natural_period_condition;        ///< summary.json's: undamped, zero speed or at speed
};

/// The location name of body b's motions in statistics.csv: "CoG", or "<name> CoG" with several bodies.
std::string motion_location(const StatisticsInput& input, std::size_t body);

/// The natural periods of a summary.json document ("dofs", "natural_period_condition") into the
/// input; nothing when the document is null or has none (an older run folder).
void add_natural_periods(StatisticsInput& input, const nlohmann::json& summary);

/// The input from the run's records in memory.
StatisticsInput statistics_input(const PreparedBodies& bodies, const WavePairs& pairs, const Motions& motions,
                                 const SectionalLoads* loads, const RunConfig& config);
/// The input from a run folder's rao.csv, hydrostatics.json, (if present) loads.csv and summary.json's
/// natural periods. Throws
/// seabem::Error (file:line) when rao.csv or hydrostatics.json is missing or malformed.
StatisticsInput statistics_input(const io::RunFolder& folder);

/// The wave spectrum of a SEAS card: ITTC (Hs, T1), BRET (Hs, Tp), JONS (Hs, Tp, gamma),
/// PM (Hs, with g), SS n (Bretschneider with the sea-state table's most probable Hs and Tp), OCHI.
spectra::WaveSpectrum spectrum_of(const SeaStateSpec& sea, double g);

struct StatisticsTables {
  io::CsvTable statistics;            ///< statistics.csv
  io::CsvTable spectra;               ///< spectra.csv
  bool mirrored = false;              ///< port/starboard mirror headings added for short-crested seas
  std::vector<std::string> warnings;  ///< grouped, human-readable (also in the file's header)
};

/// Which rows compute_statistics computes (default: all): one sea state, heading and crest, and
/// responses by quantity ("motion", "velocity", ...), location and component (empty: any).
struct StatisticsFilter {
  std::optional<std::size_t> sea_state;  ///< index into RunConfig::sea_states
  std::optional<std::size_t> heading;    ///< index into the input's headings
  std::string crest;                     ///< "long", "short" or empty
  std::string quantity, location, component;
};

/// The statistics of every response for every sea state and heading (long-crested, and
/// short-crested cos^2s when config.spreading_s > 0), or of those the filter selects. Uses of config:
/// sea_states, points, duration_hours, spreading_s, g, depth, job, title, deck. Nothing without sea
/// states.
std::optional<StatisticsTables> compute_statistics(const RunConfig& config, const StatisticsInput& input,
                                                   const StatisticsFilter& filter = {});

/// Writes OUTD/statistics.csv and OUTD/spectra.csv atomically; without tables (no SEAS) removes a
/// stale statistics.csv / spectra.csv of an earlier run in OUTD.
void write_statistics(const std::optional<StatisticsTables>& tables, const std::filesystem::path& outd);

}  // namespace seabem::app
