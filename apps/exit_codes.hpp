// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The exit codes of the seabem command (docs/conventions.md, `seabem --help`).
namespace seabem::app {

inline constexpr int kExitOk = 0;                 ///< success
inline constexpr int kExitError = 1;              ///< a numerical failure or an internal error
inline constexpr int kExitInputError = 2;         ///< bad input data: deck, mesh, file, option value (file:line)
inline constexpr int kExitFailedFrequencies = 3;  ///< the run finished, but some frequencies failed
inline constexpr int kExitUsage = 64;             ///< bad command line (unknown option, missing argument)
inline constexpr int kExitInterrupted = 130;      ///< Ctrl-C: the finished frequencies are kept (--resume)

/// The list above as printed by `seabem --help`.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success; 1 numerical or internal error; 2 bad input data (deck, mesh, file or an option's value); 3 "
    "some frequencies failed (the others are written); 64 bad command line (unknown option, missing argument); 130 "
    "interrupted (Ctrl-C; continue with --resume).";

}  // namespace seabem::app
