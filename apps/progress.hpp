// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The progress bar of `seabem run` on stderr (only on a terminal).
#include <chrono>
#include <functional>
#include <string>

namespace seabem::app {

/// Told of every update of the bar (done, total, omega in rad/s, stage), terminal or not: e.g. the
/// Python module's progress callback.
using ProgressListener = std::function<void(int done, int total, double omega, const std::string& stage)>;

class ProgressBar {
 public:
  ProgressBar(int total, bool enabled, ProgressListener listener = {});
  /// done of total frequencies finished; omega the current one (rad/s); stage e.g. "solving".
  void update(int done, double omega, const std::string& stage);
  /// Ends the bar's line.
  void finish();

 private:
  using clock = std::chrono::steady_clock;
  int total_;
  bool enabled_;
  ProgressListener listener_;
  clock::time_point start_;
};

}  // namespace seabem::app
