// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The seabem CLI subcommands. Each registers its options on the CLI11 app and returns the
/// function that runs it (returning the process exit code).
#include <CLI/CLI.hpp>
#include <functional>

namespace seabem::app {

using Runner = std::function<int()>;

/// `seabem mesh info|convert|split|generate`
void register_mesh_commands(CLI::App& app, Runner& runner);
/// `seabem run DECK`
void register_run_command(CLI::App& app, Runner& runner);
/// `seabem strip DECK`: the deck by strip theory (docs/strip.md).
void register_strip_command(CLI::App& app, Runner& runner);
/// `seabem sweep DECK`: the catamaran varied at constant displacement (sweep.hpp).
void register_sweep_command(CLI::App& app, Runner& runner);
/// `seabem green eval`
void register_green_commands(CLI::App& app, Runner& runner);
/// `seabem report OUTD`
void register_report_command(CLI::App& app, Runner& runner);

}  // namespace seabem::app
