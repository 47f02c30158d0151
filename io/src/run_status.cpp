// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/io/run_status.hpp"

#include <algorithm>
#include <regex>
#include <set>

#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/run_folder.hpp"

namespace seabem::io {
namespace {

/// The job an earlier run of the folder names (run.complete, else summary.json), or "".
std::string earlier_job(const std::filesystem::path& outd, nlohmann::json& marker) {
  std::error_code ec;
  for (const char* name : {kRunCompleteName, "summary.json"}) {
    if (!std::filesystem::exists(outd / name, ec)) continue;
    try {
      const auto j = nlohmann::json::parse(read_file(outd / name));
      if (name == std::string(kRunCompleteName)) marker = j;
      if (j.is_object() && j.contains("job") && j["job"].is_string()) return j["job"].get<std::string>();
    } catch (const std::exception&) {  // a damaged document names no job: the fixed names still go
    }
  }
  return "";
}

/// A file name seabem writes whatever the deck: pressure_omega<w>_heading<h>.vtk.
bool pressure_file(const std::string& name) {
  static const std::regex re(R"(pressure_omega[0-9.]+_heading[-0-9.e+]+\.vtk)");
  return std::regex_match(name, re);
}

}  // namespace

const std::vector<std::string>& fixed_output_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& t : run_table_names()) n.push_back(t + ".csv");
    for (const char* f : {"hydrostatics.json", "summary.json", "report.html"}) n.push_back(f);
    return n;
  }();
  return names;
}

std::vector<std::string> job_output_names(const std::string& job) {
  std::vector<std::string> n;
  if (job.empty()) return n;
  for (const char* ext : {".1", ".3", ".3fk", ".3sc", ".4", ".hst", ".out", ".nc"}) n.push_back(job + ext);
  return n;
}

std::vector<std::string> seabem_outputs(const std::filesystem::path& outd, const std::string& job) {
  std::set<std::string> known(fixed_output_names().begin(), fixed_output_names().end());
  nlohmann::json marker;
  for (const std::string& j : {job, earlier_job(outd, marker)})
    for (auto& n : job_output_names(j)) known.insert(n);
  if (marker.is_object() && marker.contains("files") && marker["files"].is_array())
    for (const auto& f : marker["files"])
      if (f.is_string() && f.get<std::string>().find('/') == std::string::npos) known.insert(f.get<std::string>());
  static const std::regex temporary(R"((.+)\.tmp\.[0-9]+)");
  std::vector<std::string> present;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(outd, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const std::string name = e.path().filename().string();
    std::smatch m;
    const std::string base = std::regex_match(name, m, temporary) ? m[1].str() : name;
    if (known.count(base) || pressure_file(base)) present.push_back(name);
  }
  std::sort(present.begin(), present.end());
  return present;
}

std::vector<std::string> remove_earlier_outputs(const std::filesystem::path& outd, const std::string& job) {
  std::error_code ec;
  if (!std::filesystem::is_directory(outd, ec)) return {};
  const std::vector<std::string> names = seabem_outputs(outd, job);  // before the marker goes: it lists them
  std::filesystem::remove(outd / kRunCompleteName, ec);
  if (ec) throw Error("cannot remove " + (outd / kRunCompleteName).string() + ": " + ec.message());
  for (const auto& n : names) {
    std::filesystem::remove(outd / n, ec);
    if (ec) throw Error("cannot remove the earlier run's " + (outd / n).string() + ": " + ec.message());
  }
  return names;
}

void write_run_complete(const std::filesystem::path& outd, const std::string& job, nlohmann::json record) {
  record["job"] = job;
  record["files"] = seabem_outputs(outd, job);
  atomic_write(outd / kRunCompleteName, record.dump(2) + "\n");
}

nlohmann::json read_run_complete(const std::filesystem::path& outd) {
  std::error_code ec;
  if (!std::filesystem::exists(outd / kRunCompleteName, ec)) return nullptr;
  return read_json(outd / kRunCompleteName);
}

}  // namespace seabem::io
