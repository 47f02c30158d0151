// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The exit codes of the seabem command (docs/conventions.md, `seabem --help`).
namespace seabem::app {

inline constexpr int kExitOk = 0;                 ///< success
inline constexpr int kExitError = 1;              ///< a numerical failure or an internal error
inline constexpr int kExitInputError = 2;         ///< bad input data (file:line), or refused before any output: OUTD
                                                  ///< locked by another run, not enough memory
inline constexpr int kExitFailedFrequencies = 3;  ///< the run finished, but some frequencies failed
inline constexpr int kExitUsage = 64;             ///< bad command line (unknown option, missing argument)
inline constexpr int kExitInterrupted = 130;      ///< Ctrl-C (SIGINT): the finished frequencies are kept (--resume)
inline constexpr int kExitTerminated = 143;       ///< SIGTERM, handled as Ctrl-C (128 + the signal's number)

/// The list above as printed by `seabem --help`.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success; 1 numerical or internal error (e.g. disk full: the output folder is left without "
    "run.complete); 2 bad input data (deck, mesh, file or an option's value), or refused before any output (the "
    "output folder is locked by another run, or the memory the solve needs is not there: --memory-limit); 3 some "
    "frequencies failed (the others are written); 64 bad command line (unknown option, missing argument); 130 "
    "interrupted by Ctrl-C, 143 by SIGTERM (once: stop after the frequency in progress; twice: abandon it; three "
    "times: exit at once; the finished frequencies are kept: continue with --resume).";

}  // namespace seabem::app
