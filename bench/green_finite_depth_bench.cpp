// SPDX-License-Identifier: GPL-3.0-or-later
// Finite-depth wave term: construction time per frequency and ns per evaluation (value + dR + dz).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "seabem/green/green.hpp"

namespace {

using seabem::green::WavePoint;
using seabem::green::WaveValue;

// Arg: 100 K h (h = 1 m).
void BM_FiniteDepthConstruct(benchmark::State& state) {
  const double Kh = state.range(0) / 100.0;
  for (auto _ : state) {
    auto w = seabem::green::make_finite_depth_wave_term(Kh, 1.0);
    benchmark::DoNotOptimize(w.get());
  }
  state.SetLabel("K h = " + std::to_string(Kh));
}
BENCHMARK(BM_FiniteDepthConstruct)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Arg(500)
    ->Arg(2000)
    ->Arg(5000)
    ->Unit(benchmark::kMillisecond);

/// Mixed points: R/h log-uniform on [1e-3, 30] (range(1) = 0) or near field [1e-3, 1] (= 1) or far
/// field [1, 30] (= 2); z, zeta uniform on [-h, 0].
void BM_FiniteDepthEvaluate(benchmark::State& state) {
  const double Kh = state.range(0) / 100.0;
  const int mode = static_cast<int>(state.range(1));
  auto w = seabem::green::make_finite_depth_wave_term(Kh, 1.0);
  std::mt19937_64 rng(42);
  const double lo = mode == 2 ? 0.0 : -3.0, hi = mode == 1 ? 0.0 : std::log10(30.0);
  std::uniform_real_distribution<double> lr(lo, hi), uz(-1.0, 0.0);
  std::vector<WavePoint> pts(4096);
  for (auto& p : pts) p = WavePoint{std::pow(10.0, lr(rng)), uz(rng), uz(rng)};
  std::vector<WaveValue> out(pts.size());
  for (auto _ : state) {
    w->evaluate(pts, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(pts.size()));
  state.SetLabel(std::string(mode == 0   ? "mixed"
                             : mode == 1 ? "near R<h"
                                         : "far R>h") +
                 ", K h = " + std::to_string(Kh));
}
BENCHMARK(BM_FiniteDepthEvaluate)
    ->Args({10, 0})
    ->Args({100, 0})
    ->Args({2000, 0})
    ->Args({100, 1})
    ->Args({100, 2})
    ->Args({2000, 1});

}  // namespace

BENCHMARK_MAIN();
