// SPDX-License-Identifier: GPL-3.0-or-later
#include "memory.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "seabem/error.hpp"

namespace seabem::app {
namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

/// The value of "key: value kB" in a /proc file, bytes; NaN when absent.
double proc_kib(const char* file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ":", 0) == 0) {
      std::istringstream s(line.substr(key.size() + 1));
      double kib = 0;
      if (s >> kib) return kib * 1024.0;
    }
  return std::numeric_limits<double>::quiet_NaN();
}

/// A number in a cgroup file ("max" and unreadable files: NaN).
double cgroup_number(const std::string& file) {
  std::ifstream in(file);
  std::string word;
  if (!(in >> word) || word == "max") return std::numeric_limits<double>::quiet_NaN();
  try {
    return std::stod(word);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

/// "key value" of a cgroup memory.stat file, bytes; 0 when absent.
double cgroup_stat(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string k;
  double v = 0;
  while (in >> k >> v)
    if (k == key) return v;
  return 0;
}

/// The free room of this process's cgroup and its ancestors (v2), or of the v1 memory controller.
double cgroup_room() {
  double room = std::numeric_limits<double>::infinity();
  std::ifstream in("/proc/self/cgroup");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("0::", 0) != 0) continue;  // cgroup v2
    for (std::string path = line.substr(3); !path.empty(); path = path.substr(0, path.rfind('/'))) {
      const std::string dir = "/sys/fs/cgroup" + (path == "/" ? std::string() : path);
      const double max = cgroup_number(dir + "/memory.max"), now = cgroup_number(dir + "/memory.current");
      if (std::isfinite(max) && std::isfinite(now))
        room = std::min(room, max - now + cgroup_stat(dir + "/memory.stat", "inactive_file"));
      if (path == "/") break;
    }
  }
  const double v1 = cgroup_number("/sys/fs/cgroup/memory/memory.limit_in_bytes");
  const double v1_now = cgroup_number("/sys/fs/cgroup/memory/memory.usage_in_bytes");
  if (std::isfinite(v1) && std::isfinite(v1_now) && v1 < 1e18)  // v1 reports "no limit" as ~2^63
    room = std::min(room, v1 - v1_now + cgroup_stat("/sys/fs/cgroup/memory/memory.stat", "total_inactive_file"));
  return room;
}

std::string gib(double bytes) {
  return bytes < 0.5 * kGiB ? fmt::format("{:.3g} MiB", bytes / (1024.0 * 1024.0))
                            : fmt::format("{:.3g} GiB", bytes / kGiB);
}

}  // namespace

AvailableMemory available_memory() {
  AvailableMemory a{proc_kib("/proc/meminfo", "MemAvailable"), "MemAvailable in /proc/meminfo"};
  if (!std::isfinite(a.bytes)) a = {std::numeric_limits<double>::infinity(), "no /proc/meminfo"};
  if (const double c = cgroup_room(); c < a.bytes) a = {std::max(0.0, c), "the cgroup's memory limit"};
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    const double room = static_cast<double>(as.rlim_cur) - proc_kib("/proc/self/status", "VmSize");
    if (room < a.bytes) a = {std::max(0.0, room), "the address-space limit (ulimit -v)"};
  }
  return a;
}

double resident_bytes() {
  const double v = proc_kib("/proc/self/status", "VmRSS");
  return std::isfinite(v) ? v : 0.0;
}

double peak_resident_bytes() {
  const double v = proc_kib("/proc/self/status", "VmHWM");
  return std::isfinite(v) ? v : 0.0;
}

std::string memory_text(const MemoryPlan& p) {
  const solver::MemoryEstimate& e = p.solver;
  std::string parts = e.compressed > 0 ? fmt::format("compressed operators and near-field LU {}", gib(e.compressed))
                                       : fmt::format("S and D {}", gib(e.influence));
  if (e.factor > 0) parts += fmt::format(", LU factor {}", gib(e.factor));
  if (e.static_part > 0) parts += fmt::format(", kept 1/r + images part {}", gib(e.static_part));
  if (e.gradient_static > 0) parts += fmt::format(", kept gradient part {}", gib(e.gradient_static));
  if (e.per_result > 0)
    parts += fmt::format(", panel values of {} problems {}", p.problems, gib(e.per_result * p.problems));
  parts += fmt::format(", scratch {}", gib(e.scratch));
  return fmt::format("about {} at the peak ({}; {} before the solve{})", gib(p.peak()), parts, gib(p.before),
                     e.factor_fallback > 0
                         ? fmt::format("; {} more while an LU falls back to double precision", gib(e.factor_fallback))
                         : "");
}

void check_memory(const MemoryPlan& plan, double limit_gib, const std::string& deck) {
  if (limit_gib == 0) return;
  const std::string hint =
      "use a coarser mesh or the symmetry planes (SYMM), or give --memory-limit GIB (the memory there is; 0: no "
      "check) if the figure is wrong";
  if (limit_gib > 0) {
    if (plan.peak() > limit_gib * kGiB)
      throw InputError(deck, fmt::format("the run needs {} but --memory-limit allows {}: {}", memory_text(plan),
                                         gib(limit_gib * kGiB), hint));
    return;
  }
  const AvailableMemory a = available_memory();
  if (plan.extra() > a.bytes)
    throw InputError(deck, fmt::format("not enough memory: the solve needs {} more ({}), {} has {}; {}",
                                       gib(plan.extra()), memory_text(plan), a.source, gib(a.bytes), hint));
}

}  // namespace seabem::app
