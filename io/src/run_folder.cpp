// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/run_folder.hpp"

#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/run_status.hpp"

namespace seabem::io {

const std::vector<std::string>& run_table_names() {
  static const std::vector<std::string> names{
      "rao",     "rao_nondimensional", "coefficients",    "excitation", "loads", "statistics",
      "spectra", "mesh_convergence",   "pseudo_nonlinear"};
  return names;
}

const CsvData& RunFolder::table(const std::string& name) const {
  const auto it = tables.find(name);
  if (it == tables.end()) throw InputError((dir / (name + ".csv")).string(), "no such file (run the deck first)");
  return it->second;
}

nlohmann::json read_json(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(file.string(), std::string("malformed JSON: ") + e.what());
  }
}

RunFolder read_run_folder(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string(), "not a folder");
  RunFolder f;
  f.dir = dir;
  for (const auto& name : run_table_names()) {
    const auto path = dir / (name + ".csv");
    if (std::filesystem::exists(path)) f.tables.emplace(name, read_csv(path));
  }
  if (std::filesystem::exists(dir / "hydrostatics.json")) f.hydrostatics = read_json(dir / "hydrostatics.json");
  if (std::filesystem::exists(dir / "summary.json")) f.summary = read_json(dir / "summary.json");
  f.status = read_run_complete(dir);
  return f;
}

}  // namespace seabem::io
