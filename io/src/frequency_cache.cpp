// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/frequency_cache.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "seabem/io/files.hpp"
#include "seabem/io/json_matrix.hpp"

namespace seabem::io {

std::filesystem::path frequency_cache_file(const std::filesystem::path& outd, double omega) {
  return outd / "frequencies" / fmt::format("omega_{:.9f}.json", omega);
}

void save_frequency(const std::filesystem::path& outd, const std::string& fp, const solver::FrequencyResult& r) {
  nlohmann::json j;
  j["fingerprint"] = fp;
  j["omega"] = r.omega;
  j["wavenumber"] = r.wavenumber;
  j["ok"] = r.ok;
  j["error"] = r.error;
  if (r.ok) {
    j["added_mass"] = matrix_json(r.added_mass);
    j["damping"] = matrix_json(r.damping);
    j["froude_krylov"] = cmatrix_json(r.froude_krylov);
    j["diffraction"] = cmatrix_json(r.diffraction);
    if (r.haskind.size()) j["haskind"] = cmatrix_json(r.haskind);
    if (r.kochin_damping.size()) j["kochin_damping"] = matrix_json(r.kochin_damping);
    if (r.radiation_potential.size()) {
      j["radiation_potential"] = cmatrix_json(r.radiation_potential);
      j["diffraction_potential"] = cmatrix_json(r.diffraction_potential);
      j["incident_potential"] = cmatrix_json(r.incident_potential);
    }
    j["unknowns"] = r.unknowns;
    j["systems"] = r.systems;
  }
  atomic_write(frequency_cache_file(outd, r.omega), j.dump());
}

std::optional<solver::FrequencyResult> load_frequency(const std::filesystem::path& outd, const std::string& fp,
                                                      double omega, bool need_panels) {
  const auto path = frequency_cache_file(outd, omega);
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(read_file(path));
    if (j.at("fingerprint").get<std::string>() != fp || !j.at("ok").get<bool>()) return std::nullopt;
    solver::FrequencyResult r;
    r.omega = j.at("omega").get<double>();
    r.wavenumber = j.at("wavenumber").get<double>();
    r.ok = true;
    r.added_mass = matrix_from_json(j.at("added_mass"));
    r.damping = matrix_from_json(j.at("damping"));
    r.froude_krylov = cmatrix_from_json(j.at("froude_krylov"));
    r.diffraction = cmatrix_from_json(j.at("diffraction"));
    r.excitation = r.froude_krylov + r.diffraction;
    if (j.contains("haskind")) r.haskind = cmatrix_from_json(j.at("haskind"));
    if (j.contains("kochin_damping")) r.kochin_damping = matrix_from_json(j.at("kochin_damping"));
    if (j.contains("radiation_potential")) {
      r.radiation_potential = cmatrix_from_json(j.at("radiation_potential"));
      r.diffraction_potential = cmatrix_from_json(j.at("diffraction_potential"));
      r.incident_potential = cmatrix_from_json(j.at("incident_potential"));
    } else if (need_panels) {
      return std::nullopt;  // the loads need the panel potentials: solve again
    }
    r.unknowns = j.value("unknowns", 0);
    r.systems = j.value("systems", 0);
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged cache entry is recomputed
  }
}

}  // namespace seabem::io
