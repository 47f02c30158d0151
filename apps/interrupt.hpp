// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Ctrl-C (SIGINT) and SIGTERM during `seabem run` (docs/conventions.md, exit codes). Both are
/// handled alike: the first signal asks the run to stop after the frequency in progress (the
/// finished ones are kept for --resume); the second abandons that frequency (the solver checks the
/// flag between the tiles of the assembly and around each LU: SolverSettings::cancel); the third
/// ends the process at once, after removing the folder's lock file. The run exits with 128 + the
/// first signal's number (130 for SIGINT, 143 for SIGTERM).
#include <atomic>
#include <filesystem>

namespace seabem::app {

class InterruptGuard {
 public:
  /// Installs the handlers of SIGINT and SIGTERM and clears the counts of an earlier run.
  InterruptGuard();
  /// Restores the handlers found at construction.
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The lock file the third signal removes before the process exits (empty: none).
  void set_lock_file(const std::filesystem::path& lock);

  /// A signal came: stop after the frequency in progress.
  static bool stop_requested();
  /// Set by the second signal: abandon the frequency in progress (SolverSettings::cancel).
  static const std::atomic<bool>* abandon_flag();
  /// The first signal's number (SIGINT or SIGTERM); 0 when none came.
  static int signal_number();
  /// "SIGINT" or "SIGTERM" for signal_number().
  static const char* signal_name();
  /// 128 + signal_number() (kExitInterrupted, kExitTerminated).
  static int exit_code();

 private:
  struct Saved;
  Saved* saved_;
};

}  // namespace seabem::app
