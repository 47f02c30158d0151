// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the embedded report script with an explicit interpreter (posix_spawn, no shell) on one data
// document written atomically to a temporary file.
#include "report.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <cstdlib>
#include <vector>

#include "seabem/error.hpp"
#include "seabem/io/files.hpp"
#include "seabem/version.hpp"
#include "seabem_python.hpp"
#include "seabem_report_script.hpp"

extern char** environ;

namespace seabem::app {
namespace {

/// Removes a file when it goes out of scope.
struct TempFile {
  std::filesystem::path path;
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

nlohmann::json table_json(const io::Table& t) {
  return {{"header", t.header}, {"columns", t.columns}, {"rows", t.rows}};
}

/// Runs python script document outd with stdout and stderr to log; returns the wait status.
int run_script(const std::string& python, const TempFile& script, const TempFile& document, const TempFile& log,
               const std::filesystem::path& outd) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const std::string script_path = script.path.string(), doc_path = document.path.string(), dir = outd.string();
  std::vector<char*> argv{const_cast<char*>(python.c_str()), const_cast<char*>(script_path.c_str()),
                          const_cast<char*>(doc_path.c_str()), const_cast<char*>(dir.c_str()), nullptr};
  pid_t pid = 0;
  const int spawn = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn != 0) throw Error(fmt::format("report: cannot start {}: {}", python, std::strerror(spawn)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error("report: waitpid failed");
  return status;
}

}  // namespace

ReportData report_data(const io::RunFolder& folder) {
  ReportData d;
  d.outd = folder.dir;
  for (const auto& [name, csv] : folder.tables) d.tables[name] = io::Table{csv.comments, csv.columns, csv.rows};
  // seabem strip's tables (OUTD/strip/), laid beside the panel run's in the report.
  if (std::filesystem::is_directory(folder.dir / "strip"))
    for (const auto& [name, csv] : io::read_run_folder(folder.dir / "strip").tables)
      d.tables["strip_" + name] = io::Table{csv.comments, csv.columns, csv.rows};
  d.hydrostatics = folder.hydrostatics;
  d.summary = folder.summary;
  return d;
}

nlohmann::json report_document(const ReportData& data) {
  nlohmann::json j;
  j["seabem_version"] = kVersion;
  j["seabem_revision"] = revision();
  j["output_dir"] = std::filesystem::absolute(data.outd).string();
  j["hydrostatics"] = data.hydrostatics;
  j["summary"] = data.summary;
  j["tables"] = nlohmann::json::object();
  for (const auto& [name, t] : data.tables) j["tables"][name] = table_json(t);
  return j;
}

std::filesystem::path default_python() {
  const char* chosen = std::getenv("SEABEM_PYTHON");
  return chosen && *chosen ? std::filesystem::path(chosen) : std::filesystem::path(kConfiguredPython);
}

ReportResult write_report(const ReportData& data, const ReportOptions& options) {
  if (!data.tables.count("rao") && !data.tables.count("coefficients"))
    throw Error(
        fmt::format("report: {} has neither rao.csv nor coefficients.csv (run the deck first)", data.outd.string()));
  if (::access(options.python.c_str(), X_OK) != 0)
    throw Error(
        fmt::format("report: {} not found or not executable; the report needs a Python 3 with numpy and "
                    "matplotlib (Debian: apt-get install python3-matplotlib), chosen by SEABEM_PYTHON or --python",
                    options.python.string()));
  const std::string tag = std::to_string(::getpid());
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();
  const TempFile script{tmp / ("seabem_report_" + tag + ".py")};
  const TempFile document{tmp / ("seabem_report_" + tag + ".json")};
  const TempFile log{tmp / ("seabem_report_" + tag + ".log")};
  io::atomic_write(script.path, report_script());
  io::atomic_write(document.path, report_document(data).dump());
  const std::string python = options.python.string();
  const int status = run_script(python, script, document, log, data.outd);

  std::ifstream in(log.path);
  std::vector<std::string> lines;
  ReportResult result;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("warning: ", 0) == 0)
      result.warnings.push_back(line.substr(9));
    else if (!line.empty())
      lines.push_back(line);
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string tail;
    for (std::size_t i = lines.size() > 12 ? lines.size() - 12 : 0; i < lines.size(); ++i) tail += "\n  " + lines[i];
    throw Error(fmt::format(
        "report: the report script failed ({} {}){}", python,
        WIFEXITED(status) ? fmt::format("exit code {}", WEXITSTATUS(status)) : std::string("killed by a signal"),
        tail));
  }
  result.html = data.outd / "report.html";
  if (!std::filesystem::exists(result.html))
    throw Error("report: the script finished but wrote no " + result.html.string());
  return result;
}

}  // namespace seabem::app
