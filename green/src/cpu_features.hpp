// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to green/: run-time CPU check for the AVX2 + FMA kernels (compiled with function
// target attributes, so the rest of the code stays baseline x86-64).

namespace seabem::green::detail {

/// True on x86-64 CPUs with AVX2 and FMA (checked once).
inline bool cpu_has_avx2_fma() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  static const bool ok = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return ok;
#else
  return false;
#endif
}

}  // namespace seabem::green::detail
