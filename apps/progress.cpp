// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <iostream>

namespace seabem::app {

ProgressBar::ProgressBar(int total, bool enabled, ProgressListener listener)
    : total_(total), enabled_(enabled && ::isatty(2)), listener_(std::move(listener)), start_(clock::now()) {}

void ProgressBar::update(int done, double omega, const std::string& stage) {
  if (listener_) listener_(done, total_, omega, stage);
  if (!enabled_) return;
  const double el = std::chrono::duration<double>(clock::now() - start_).count();
  const double eta = done > 0 ? el / done * (total_ - done) : 0.0;
  const int width = 30, filled = total_ ? width * done / total_ : width;
  std::cerr << fmt::format("\r[{}{}] frequency {}/{} omega {:.3f} rad/s {:<14} elapsed {:.1f} s ETA {:.1f} s  ",
                           std::string(static_cast<std::size_t>(filled), '#'),
                           std::string(static_cast<std::size_t>(width - filled), '.'), done, total_, omega, stage, el,
                           eta)
            << std::flush;
}

void ProgressBar::finish() {
  if (enabled_) std::cerr << "\n";
}

}  // namespace seabem::app
