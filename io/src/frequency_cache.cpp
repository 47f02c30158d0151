// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/frequency_cache.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "seabem/io/files.hpp"
#include "seabem/io/json_matrix.hpp"

namespace seabem::io {
namespace {

/// The panel arrays of a result, by name (empty ones are not written).
std::vector<std::pair<const char*, Eigen::MatrixXcd solver::FrequencyResult::*>> panel_arrays() {
  using R = solver::FrequencyResult;
  return {{"radiation_potential", &R::radiation_potential},   {"diffraction_potential", &R::diffraction_potential},
          {"incident_potential", &R::incident_potential},     {"radiation_pressure", &R::radiation_pressure},
          {"incident_pressure", &R::incident_pressure},       {"diffraction_pressure", &R::diffraction_pressure},
          {"radiation_m_pressure", &R::radiation_m_pressure}, {"diffraction_m_pressure", &R::diffraction_m_pressure}};
}

nlohmann::json waves_json(const std::vector<solver::WaveCase>& waves) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& w : waves) j.push_back({w.omega, w.beta});
  return j;
}

bool same_waves(const nlohmann::json& j, const std::vector<solver::WaveCase>& waves) {
  if (j.size() != waves.size()) return false;
  for (std::size_t i = 0; i < waves.size(); ++i)
    if (j[i][0].get<double>() != waves[i].omega || j[i][1].get<double>() != waves[i].beta) return false;
  return true;
}

solver::FrequencyResult result_from_json(const nlohmann::json& j, const solver::EncounterProblem& problem) {
  solver::FrequencyResult r;
  r.omega = j.at("omega").get<double>();
  r.wavenumber = j.at("wavenumber").get<double>();
  r.speed = j.value("speed", 0.0);
  r.waves = problem.waves;
  r.encounter_omega = j.at("encounter_omega").get<std::vector<double>>();
  r.ok = j.value("ok", true);
  r.error = j.value("error", "");
  if (!r.ok) return r;
  r.added_mass = matrix_from_json(j.at("added_mass"));
  r.damping = matrix_from_json(j.at("damping"));
  r.froude_krylov = cmatrix_from_json(j.at("froude_krylov"));
  r.diffraction = cmatrix_from_json(j.at("diffraction"));
  r.excitation = r.froude_krylov + r.diffraction;
  if (j.contains("haskind")) r.haskind = cmatrix_from_json(j.at("haskind"));
  if (j.contains("kochin_damping")) r.kochin_damping = matrix_from_json(j.at("kochin_damping"));
  for (const auto& [name, member] : panel_arrays())
    if (j.contains(name)) r.*member = cmatrix_from_json(j.at(name));
  r.unknowns = j.value("unknowns", 0);
  r.systems = j.value("systems", 0);
  r.method = j.value("method", "");
  r.iterations = j.value("iterations", 0);
  r.residual = j.value("residual", 0.0);
  return r;
}

/// The result's fields as the cache and the MPI messages hold them.
nlohmann::json result_json(const solver::FrequencyResult& r) {
  nlohmann::json j;
  j["omega"] = r.omega;
  j["wavenumber"] = r.wavenumber;
  j["speed"] = r.speed;
  j["waves"] = waves_json(r.waves);
  j["encounter_omega"] = r.encounter_omega;
  j["ok"] = r.ok;
  j["error"] = r.error;
  if (r.ok) {
    j["added_mass"] = matrix_json(r.added_mass);
    j["damping"] = matrix_json(r.damping);
    j["froude_krylov"] = cmatrix_json(r.froude_krylov);
    j["diffraction"] = cmatrix_json(r.diffraction);
    if (r.haskind.size()) j["haskind"] = cmatrix_json(r.haskind);
    if (r.kochin_damping.size()) j["kochin_damping"] = matrix_json(r.kochin_damping);
    for (const auto& [name, member] : panel_arrays())
      if ((r.*member).size()) j[name] = cmatrix_json(r.*member);
    j["unknowns"] = r.unknowns;
    j["systems"] = r.systems;
    j["method"] = r.method;
    j["iterations"] = r.iterations;
    j["residual"] = r.residual;
  }
  return j;
}

}  // namespace

std::filesystem::path frequency_cache_file(const std::filesystem::path& outd, double omega, double speed) {
  if (speed == 0) return outd / "frequencies" / fmt::format("omega_{:.9f}.json", omega);
  return outd / "frequencies" / fmt::format("encounter_{:.9f}_U{:.9g}.json", omega, speed);
}

void save_frequency(const std::filesystem::path& outd, const std::string& fp, const solver::FrequencyResult& r) {
  nlohmann::json j = result_json(r);
  j["fingerprint"] = fp;
  j["checksum"] = content_hash(j.dump());
  atomic_write(frequency_cache_file(outd, r.omega, r.speed), j.dump());
}

std::string result_message(const solver::FrequencyResult& r) { return result_json(r).dump(); }

solver::FrequencyResult result_from_message(const std::string& text, const solver::EncounterProblem& problem) {
  return result_from_json(nlohmann::json::parse(text), problem);
}

std::optional<solver::FrequencyResult> load_frequency(const std::filesystem::path& outd, const std::string& fp,
                                                      const solver::EncounterProblem& problem, bool need_panels,
                                                      std::string* damaged) {
  const auto path = frequency_cache_file(outd, problem.omega_e, problem.speed);
  if (!std::filesystem::exists(path)) return std::nullopt;
  const auto reject = [&](const std::string& why) -> std::optional<solver::FrequencyResult> {
    if (damaged) *damaged = path.string() + ": " + why;
    return std::nullopt;
  };
  try {
    auto j = nlohmann::json::parse(read_file(path));
    if (!j.is_object() || !j.contains("checksum") || !j["checksum"].is_string())
      return reject("no checksum (written by an older seabem, or edited)");
    const std::string checksum = j["checksum"].get<std::string>();
    j.erase("checksum");
    if (content_hash(j.dump()) != checksum)
      return reject("the content does not match its checksum (edited or damaged)");
    if (j.at("fingerprint").get<std::string>() != fp || !j.at("ok").get<bool>()) return std::nullopt;
    if (j.value("speed", 0.0) != problem.speed || !same_waves(j.at("waves"), problem.waves)) return std::nullopt;
    if (need_panels && !(j.contains("radiation_pressure") && j.contains("diffraction_pressure"))) return std::nullopt;
    return result_from_json(j, problem);
  } catch (const std::exception& e) {
    return reject(std::string("unreadable (") + e.what() + ")");  // a damaged cache entry is recomputed
  }
}

}  // namespace seabem::io
