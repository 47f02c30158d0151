// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/transfer_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "seabem/error.hpp"

namespace seabem::io {

std::size_t TransferTable::find(const std::string& location, const std::string& component) const {
  for (std::size_t s = 0; s < components.size(); ++s)
    if (locations[s] == location && components[s] == component) return s;
  return components.size();
}

std::size_t find_value(const std::vector<double>& values, double v) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::abs(values[i] - v) <= 1e-9 * std::max(1.0, std::abs(v))) return i;
  return values.size();
}

TransferTable empty_transfer_table(std::vector<double> omega, std::vector<double> headings_deg,
                                   std::vector<std::string> locations, std::vector<std::string> components,
                                   std::vector<std::string> units) {
  TransferTable t;
  std::sort(omega.begin(), omega.end());
  t.omega = std::move(omega);
  t.headings_deg = std::move(headings_deg);
  t.locations = std::move(locations);
  t.components = std::move(components);
  t.units = std::move(units);
  const std::complex<double> unset(std::numeric_limits<double>::quiet_NaN(), 0.0);
  t.values.assign(t.headings_deg.size(), Eigen::MatrixXcd::Constant(static_cast<Eigen::Index>(t.omega.size()),
                                                                    static_cast<Eigen::Index>(t.series()), unset));
  return t;
}

void set_value(TransferTable& t, double omega, double heading_deg, std::size_t series, std::complex<double> value) {
  const std::size_t w = find_value(t.omega, omega), h = find_value(t.headings_deg, heading_deg);
  SEABEM_REQUIRE(w < t.omega.size() && h < t.headings_deg.size() && series < t.series(),
                 "transfer table: value outside the grid");
  t.values[h](static_cast<Eigen::Index>(w), static_cast<Eigen::Index>(series)) = value;
}

void require_complete(const TransferTable& t, const std::string& what, const std::string& file) {
  for (std::size_t h = 0; h < t.headings_deg.size(); ++h)
    for (Eigen::Index w = 0; w < t.values[h].rows(); ++w)
      for (Eigen::Index s = 0; s < t.values[h].cols(); ++s)
        if (std::isnan(t.values[h](w, s).real()))
          throw Error(fmt::format(
              "{}: incomplete {} table: no value for omega {:.6g}, heading {:g}, '{}{}'", file, what,
              t.omega[static_cast<std::size_t>(w)], t.headings_deg[h],
              t.locations[static_cast<std::size_t>(s)].empty() ? "" : t.locations[static_cast<std::size_t>(s)] + " ",
              t.components[static_cast<std::size_t>(s)]));
}

TransferTable transfer_table(const CsvData& csv, const std::string& location_column,
                             const std::string& component_column, const std::string& unit_column,
                             const std::string& what) {
  std::vector<double> omega, heading;
  std::vector<std::string> locations, components, units;
  const bool has_unit = !unit_column.empty() && csv.has_column(unit_column);
  const auto location = [&](std::size_t r) -> std::string {
    return location_column.empty() ? std::string() : csv.text(r, location_column);
  };
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    if (find_value(omega, csv.number(r, "omega")) == omega.size()) omega.push_back(csv.number(r, "omega"));
    if (find_value(heading, csv.number(r, "heading_deg")) == heading.size())
      heading.push_back(csv.number(r, "heading_deg"));
    const std::string loc = location(r), comp = csv.text(r, component_column);
    bool known = false;
    for (std::size_t s = 0; s < components.size() && !known; ++s) known = locations[s] == loc && components[s] == comp;
    if (known) continue;
    locations.push_back(loc);
    components.push_back(comp);
    units.push_back(has_unit ? csv.text(r, unit_column) : "");
  }
  if (omega.size() < 2)
    throw Error(fmt::format("{}: {} needs at least 2 frequencies, found {}", csv.file.string(), what, omega.size()));
  TransferTable t = empty_transfer_table(std::move(omega), std::move(heading), std::move(locations),
                                         std::move(components), std::move(units));
  for (std::size_t r = 0; r < csv.rows.size(); ++r)
    set_value(t, csv.number(r, "omega"), csv.number(r, "heading_deg"),
              t.find(location(r), csv.text(r, component_column)), {csv.number(r, "re"), csv.number(r, "im")});
  require_complete(t, what, csv.file.string());
  return t;
}

}  // namespace seabem::io
