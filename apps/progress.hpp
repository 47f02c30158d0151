// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The progress bar of `seabem run` on stderr (only on a terminal).
#include <chrono>
#include <string>

namespace seabem::app {

class ProgressBar {
 public:
  ProgressBar(int total, bool enabled);
  /// done of total frequencies finished; omega the current one (rad/s); stage e.g. "solving".
  void update(int done, double omega, const std::string& stage);
  /// Ends the bar's line.
  void finish();

 private:
  using clock = std::chrono::steady_clock;
  int total_;
  bool enabled_;
  clock::time_point start_;
};

}  // namespace seabem::app
