// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the embedded report script with an explicit interpreter (posix_spawn, no shell).
#include "report.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <fstream>
#include <cerrno>
#include <cstring>
#include <vector>

#include "seabem/io/csv_table.hpp"
#include "seabem/io/files.hpp"
#include "seabem/error.hpp"
#include "seabem_report_script.hpp"

extern char** environ;

namespace seabem::app {
namespace {

using io::atomic_write;
using io::CsvTable;

/// Removes a file when it goes out of scope.
struct TempFile {
  std::filesystem::path path;
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

}  // namespace

ReportResult write_report(const std::filesystem::path& outd, const ReportOptions& options) {
  if (!std::filesystem::is_directory(outd))
    throw Error(fmt::format("seabem report: {} is not a folder", outd.string()));
  if (!std::filesystem::exists(outd / "rao.csv") && !std::filesystem::exists(outd / "coefficients.csv"))
    throw Error(
        fmt::format("seabem report: {} has neither rao.csv nor coefficients.csv (run the deck first)", outd.string()));
  if (::access(options.python.c_str(), X_OK) != 0)
    throw Error(
        fmt::format("seabem report: {} not found or not executable; the report needs Debian's python3 with "
                    "matplotlib (apt-get install python3-matplotlib)",
                    options.python.string()));
  const std::string tag = std::to_string(::getpid());
  const std::filesystem::path tmp = std::filesystem::temp_directory_path();
  TempFile script{tmp / ("seabem_report_" + tag + ".py")};
  TempFile log{tmp / ("seabem_report_" + tag + ".log")};
  atomic_write(script.path, report_script());

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const std::string python = options.python.string(), script_path = script.path.string(), dir = outd.string();
  std::vector<char*> argv{const_cast<char*>(python.c_str()), const_cast<char*>(script_path.c_str()),
                          const_cast<char*>(dir.c_str()), nullptr};
  pid_t pid = 0;
  const int spawn = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn != 0) throw Error(fmt::format("seabem report: cannot start {}: {}", python, std::strerror(spawn)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error("seabem report: waitpid failed");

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
        "seabem report: the report script failed ({} {}){}", python,
        WIFEXITED(status) ? fmt::format("exit code {}", WEXITSTATUS(status)) : std::string("killed by a signal"),
        tail));
  }
  result.html = outd / "report.html";
  if (!std::filesystem::exists(result.html))
    throw Error("seabem report: the script finished but wrote no " + result.html.string());
  return result;
}

}  // namespace seabem::app
