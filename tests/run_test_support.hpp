// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Helpers of the end-to-end run tests (tests/run_*.cpp): a RunConfig built directly (no deck),
/// a coarse generated hull written as GDF into a temporary folder, and readers of the outputs.
#include <unistd.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "deck.hpp"
#include "run.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/io.hpp"
#include "test_support.hpp"

namespace seabem::test {

/// A fresh, empty temporary folder unique to this process and name.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d =
      std::filesystem::temp_directory_path() / ("seabem_run_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// Writes a generated hull as GDF and returns its path.
inline std::filesystem::path write_hull(const HullSpec& spec, const std::filesystem::path& dir,
                                        const std::string& name) {
  const auto p = dir / (name + ".gdf");
  write_mesh(generate_hull(spec), p);
  return p;
}

/// One body, deep water, rho 1025, g 9.81; frequencies in rad/s; the outputs go to dir/out.
inline app::RunConfig make_config(const std::filesystem::path& dir, const std::filesystem::path& mesh,
                                  const Eigen::Vector3d& cog, const Eigen::Vector3d& gyradii,
                                  std::vector<double> omegas, std::vector<double> headings_deg) {
  app::RunConfig cfg;
  cfg.deck = dir / "built_in_test.deck";  // not read (the fingerprint uses the mesh file)
  cfg.job = "test";
  app::BodySpec b;
  app::MeshSpec m;
  m.file = mesh;
  b.meshes.push_back(m);
  b.cog = cog;
  b.radii_of_gyration = gyradii;
  cfg.bodies.push_back(b);
  cfg.frequency_values = std::move(omegas);
  cfg.frequency_unit = app::FrequencyUnit::RadPerSecond;
  cfg.headings_deg = std::move(headings_deg);
  cfg.output_dir = dir / "out";
  return cfg;
}

inline app::RunOptions quiet_options(bool resume = false) {
  app::RunOptions o;
  o.quiet = true;
  o.no_report = true;
  o.resume = resume;
  o.threads = 0;
  return o;
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// The data rows (everything after the '#' header block) of a text file.
inline std::string data_rows(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line, out;
  while (std::getline(in, line))
    if (line.empty() || line[0] != '#') out += line + "\n";
  return out;
}

/// Rows of a seabem RAO table selected by heading and dof: omega -> row index.
inline std::map<double, std::size_t> rows_of(const Table& t, double heading, const std::string& dof) {
  std::map<double, std::size_t> m;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (std::abs(t.number(r, "heading_deg") - heading) < 1e-9 && t.text(r, "dof") == dof) m[t.number(r, "omega")] = r;
  return m;
}

}  // namespace seabem::test
