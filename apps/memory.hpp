// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Memory of `seabem run`: what the machine still has for the run, what the process holds, and the
/// check before the solve (docs/performance.md). Linux: /proc and the cgroup (v2 or v1) files.
#include <string>

#include "seabem/solver/solver.hpp"

namespace seabem::app {

/// The memory the process may still allocate, in bytes, and where that figure comes from: the
/// smallest of MemAvailable (/proc/meminfo), the cgroup's limit less its usage (reclaimable file
/// cache counted as free), and the address-space limit (ulimit -v) less the process's size.
struct AvailableMemory {
  double bytes = 0;
  std::string source;  ///< e.g. "MemAvailable in /proc/meminfo"
};
AvailableMemory available_memory();

/// The process's resident size now (VmRSS) and at its peak so far (VmHWM), bytes; 0 when unknown.
double resident_bytes();
double peak_resident_bytes();

/// The run's memory: the solver's parts and the process's size before the solve.
struct MemoryPlan {
  solver::MemoryEstimate solver;
  int problems = 0;
  double before = 0;  ///< resident bytes when the estimate was made
  /// The solver's memory for every problem, without the process's size before.
  double extra() const { return solver.total(problems); }
  double peak() const { return before + extra(); }
};

/// "about 1.2 GiB at the peak (S and D 0.9 GiB, ...)" for the run's log.
std::string memory_text(const MemoryPlan& plan);

/// Throws InputError naming the deck when the plan does not fit: limit_gib > 0 is a budget for the
/// peak given by the user (--memory-limit), limit_gib == 0 switches the check off, limit_gib < 0
/// (the default) compares the solver's extra memory with available_memory(). The message says what
/// is needed, what is there, and how to lower it or override the check.
void check_memory(const MemoryPlan& plan, double limit_gib, const std::string& deck);

}  // namespace seabem::app
