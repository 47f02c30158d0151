// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Complex transfer functions on an (omega, heading) grid: the input of the sea-state statistics,
/// built by the run from its results in memory, or read back from a run's long-format table
/// (rao.csv, loads.csv) by transfer_table().
#include <Eigen/Core>
#include <string>
#include <vector>

#include "seabem/core/csv.hpp"

namespace seabem::io {

struct TransferTable {
  std::vector<double> omega;         ///< n_omega wave frequencies, rad/s, strictly increasing
  std::vector<double> headings_deg;  ///< n_headings, propagation direction, deg
  /// Per series: where (e.g. a cut's name; empty for RAOs), what (DOF name, load component) and the
  /// unit per metre of wave amplitude.
  std::vector<std::string> locations, components, units;
  /// values[h] is n_omega x n_series, complex, per metre of wave amplitude.
  std::vector<Eigen::MatrixXcd> values;

  std::size_t series() const { return components.size(); }
  /// Index of the series, or series() when absent.
  std::size_t find(const std::string& location, const std::string& component) const;
};

/// Index of v in a list of distinct values, matched to a relative 1e-9 (size() when absent).
std::size_t find_value(const std::vector<double>& values, double v);

/// A grid with the given axes (omega sorted here) and series, every value NaN (unset).
TransferTable empty_transfer_table(std::vector<double> omega, std::vector<double> headings_deg,
                                   std::vector<std::string> locations, std::vector<std::string> components,
                                   std::vector<std::string> units);

/// Sets the value of (omega, heading, series), both matched with find_value.
void set_value(TransferTable& t, double omega, double heading_deg, std::size_t series, std::complex<double> value);

/// Throws seabem::Error naming `what` and `file` at the first unset value.
void require_complete(const TransferTable& t, const std::string& what, const std::string& file);

/// Reads a long-format table with columns omega, heading_deg, re, im, the series' component column
/// and (when not empty) its location column, e.g. rao.csv ("", "dof") and loads.csv ("cut",
/// "component"); units from `unit_column` when present. Throws InputError (file:line) on a missing
/// column or a bad number and seabem::Error on fewer than 2 frequencies or an incomplete grid.
TransferTable transfer_table(const CsvData& csv, const std::string& location_column,
                             const std::string& component_column, const std::string& unit_column,
                             const std::string& what);

}  // namespace seabem::io
