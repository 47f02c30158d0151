// SPDX-License-Identifier: GPL-3.0-or-later
// Deep-water wave term: ns per evaluation (value + R and z derivatives), single core, with the
// kernel make_deep_wave_term picks on this CPU (AVX2 + FMA batch kernel when available; its
// settings() string names it) unless the benchmark name says scalar.
// Points: random pairs of panel centroids of usvcat_n3840.gdf (shared/meshes) at K = omega^2/g,
// omega = 0.5, 1, 2, 3 rad/s, g = 9.81 (falls back to a synthetic catamaran-sized box when the
// shared folder is absent), plus synthetic points per region of the evaluator.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "seabem/green/green.hpp"
#include "seabem/mesh/io.hpp"

namespace {

using seabem::green::WavePoint;
using seabem::green::WaveValue;

/// Panel centroids (x, y, z) of a mesh file (the mesh module's reader); empty if the file is absent.
std::vector<std::array<double, 3>> centroids(const std::filesystem::path& path) {
  std::vector<std::array<double, 3>> c;
  if (!std::filesystem::exists(path)) return c;
  const seabem::Mesh m = seabem::read_mesh(path);
  for (int i = 0; i < m.panel_count(); ++i) c.push_back({m.centroids(i, 0), m.centroids(i, 1), m.centroids(i, 2)});
  return c;
}

/// 2^16 (R, z, zeta) pairs of centroids (random, fixed seed).
std::vector<WavePoint> mesh_pairs() {
  auto c = centroids(std::filesystem::path(SEABEM_SHARED_DIR) / "meshes/usvcat_n3840.gdf");
  std::mt19937_64 rng(12345);
  if (c.empty()) {  // synthetic: two demihulls 12 m x 1.5 m x 0.65 m, 4.5 m apart
    std::uniform_real_distribution<double> ux(-6, 6), uy(-0.75, 0.75), uz(-0.65, 0);
    for (int i = 0; i < 3840; ++i) c.push_back({ux(rng), uy(rng) + (i % 2 ? 2.25 : -2.25), uz(rng)});
  }
  std::uniform_int_distribution<std::size_t> pick(0, c.size() - 1);
  std::vector<WavePoint> pts(1 << 16);
  for (auto& p : pts) {
    const auto& a = c[pick(rng)];
    const auto& b = c[pick(rng)];
    p = {std::hypot(a[0] - b[0], a[1] - b[1]), a[2], b[2]};
  }
  return pts;
}

/// First-use cost: building the tables (registered first, so it runs before any other benchmark has built them).
void BM_deep_first_use(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(seabem::green::make_deep_wave_term(1.0));
}
BENCHMARK(BM_deep_first_use)->Iterations(1)->Unit(benchmark::kMillisecond);

/// Times w.evaluate on the whole batch per iteration; counter ns_per_eval.
void run_batch(benchmark::State& state, const seabem::green::WaveTerm& w, const std::vector<WavePoint>& pts) {
  std::vector<WaveValue> out(pts.size());
  for (auto _ : state) {
    w.evaluate(pts, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(pts.size()));
  state.counters["ns_per_eval"] = benchmark::Counter(static_cast<double>(state.iterations() * pts.size()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// Batch evaluation over the mesh mix at omega = state.range(0) / 10 rad/s with one kernel.
void mesh_batch(benchmark::State& state, seabem::green::DeepKernel kernel) {
  const double omega = state.range(0) / 10.0, K = omega * omega / 9.81;
  const auto w = seabem::green::make_deep_wave_term(K, kernel);
  static const std::vector<WavePoint> pts = mesh_pairs();
  run_batch(state, *w, pts);
}
/// The machine is shared: report the minimum over repetitions as well (--benchmark_repetitions=N).
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

/// The kernel make_deep_wave_term picks here (AVX2 + FMA when the CPU has it).
void BM_deep_mesh_batch(benchmark::State& state) { mesh_batch(state, seabem::green::DeepKernel::Auto); }
BENCHMARK(BM_deep_mesh_batch)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(30)
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);

/// The portable scalar kernel (the fallback on CPUs without AVX2 + FMA).
void BM_deep_mesh_batch_scalar(benchmark::State& state) { mesh_batch(state, seabem::green::DeepKernel::Scalar); }
BENCHMARK(BM_deep_mesh_batch_scalar)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

/// One point per virtual call (the cost of not batching), omega = 2 rad/s.
void BM_deep_mesh_single(benchmark::State& state) {
  const double K = 4.0 / 9.81;
  const auto w = seabem::green::make_deep_wave_term(K);
  static const std::vector<WavePoint> pts = mesh_pairs();
  WaveValue v;
  std::size_t i = 0;
  for (auto _ : state) {
    w->evaluate(std::span<const WavePoint>(&pts[i], 1), std::span<WaveValue>(&v, 1));
    benchmark::DoNotOptimize(v);
    i = (i + 1) & (pts.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_deep_mesh_single)->ComputeStatistics("min", min_of);

/// Synthetic points (K = 1, so X = R, Y = -z) in one region: 0 = near origin (rho < 1),
/// 1 = tables (X < 20, Y < 28), 2 = far field X in [20, 200], 3 = far field Y in [28, 50].
void BM_deep_region(benchmark::State& state) {
  const auto w = seabem::green::make_deep_wave_term(1.0);
  std::mt19937_64 rng(7);
  const int region = static_cast<int>(state.range(0));
  const double xlo[4] = {0, 0, 20, 0}, xhi[4] = {0.7, 20, 200, 20}, ylo[4] = {0, 0, 0, 28}, yhi[4] = {0.7, 28, 28, 50};
  std::uniform_real_distribution<double> ux(xlo[region], xhi[region]), uy(ylo[region], yhi[region]);
  std::vector<WavePoint> pts(4096);
  for (auto& p : pts) p = {ux(rng), -uy(rng), 0.0};
  run_batch(state, *w, pts);
}
BENCHMARK(BM_deep_region)->DenseRange(0, 3)->ComputeStatistics("min", min_of);

}  // namespace

BENCHMARK_MAIN();
