// SPDX-License-Identifier: GPL-3.0-or-later
// seabem: 3D panel-method wave diffraction-radiation code. See docs/ and `seabem --help`.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "cluster.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "seabem/error.hpp"
#include "seabem/version.hpp"

namespace {

/// The message without the "seabem: " that SEABEM_REQUIRE puts in front (main prints its own).
std::string message(const std::exception& e) {
  std::string s = e.what();
  const std::string prefix = "seabem: ";
  while (s.rfind(prefix, 0) == 0) s.erase(0, prefix.size());
  return s;
}

std::string usage_error(const CLI::App*, const CLI::Error& e) {
  return std::string("seabem: error: ") + e.what() + "\nRun with --help for more information.\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace seabem::app;
  const ClusterSession cluster(argc, argv);  // MPI under mpirun only (cluster.hpp)
  CLI::App app{"seabem " + std::string(seabem::kVersion) +
               " — 3D panel-method wave diffraction-radiation code (GPL-3.0-or-later)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", seabem::build_id());
  app.footer(kExitCodesHelp);
  app.failure_message(usage_error);
  Runner runner;
  register_run_command(app, runner);
  register_strip_command(app, runner);
  register_sweep_command(app, runner);
  register_mesh_commands(app, runner);
  register_green_commands(app, runner);
  register_report_command(app, runner);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help / version (code 0) or the error
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    return runner ? runner() : kExitOk;
  } catch (const seabem::InputError& e) {
    std::cerr << "seabem: error: " << message(e) << "\n";
    cluster_abort(kExitInputError);
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "seabem: error: " << message(e) << "\n";
    cluster_abort(kExitError);
    return kExitError;
  }
}
