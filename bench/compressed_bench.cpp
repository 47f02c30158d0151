// SPDX-License-Identifier: GPL-3.0-or-later
// Dense vs compressed operators against N (bench/RESULTS.md): one frequency (6 radiation
// + 4 diffraction problems, deep water, omega = 1.5 rad/s) on the USV catamaran form generated at
// a given resolution (panels along the draft). Arguments: resolution, operator (0 dense, 1
// compressed with GMRES, 2 compressed with hmat-oss's H-LU), symmetry (0 none, 1 the xz plane: two classes of N/2). Counters: panels, assembly / factorisation /
// solve seconds, GMRES iterations, the compressed operators' memory and the process's peak resident memory (run one
// case per process for a clean peak: --benchmark_filter='BM_Operator/20/1/0/'). OMP_NUM_THREADS=2.
#include <benchmark/benchmark.h>

#include <numbers>

#include "bench_support.hpp"
#include "seabem/solver/solver.hpp"

namespace {

using namespace seabem;
using namespace seabem::solver;

void BM_Operator(benchmark::State& state) {
  const Mesh mesh = bench::usv_catamaran(static_cast<int>(state.range(0)));
  SolverSettings s;
  s.headings = {std::numbers::pi, 5 * std::numbers::pi / 6, 2 * std::numbers::pi / 3, std::numbers::pi / 2};
  s.use_symmetry = state.range(2) == 1;
  s.allowed_planes = {true, false};
  s.keep_panel_values = false;
  const OperatorKind kinds[] = {OperatorKind::Dense, OperatorKind::Compressed, OperatorKind::HierarchicalLu};
  s.operator_kind = kinds[state.range(1)];
  FrequencyResult r;
  for (auto _ : state) {
    const Solver solver({RigidBody{"usv", mesh, Vec3(0, 0, 0.45)}}, s);
    state.counters["estimate_GiB"] = solver.memory_estimate(1, 4, 2, false).total(1) / (1024.0 * 1024.0 * 1024.0);
    r = solver.solve(1.5);
    if (!r.ok) state.SkipWithError(r.error.c_str());
    benchmark::DoNotOptimize(r.added_mass.data());
  }
  state.counters["panels"] = r.unknowns;
  state.counters["assembly_s"] = r.assembly_seconds;
  state.counters["lu_s"] = r.factorisation_seconds;
  state.counters["solve_s"] = r.solve_seconds;
  state.counters["iterations"] = r.iterations;
  state.counters["operator_GiB"] = r.operator_bytes / (1024.0 * 1024.0 * 1024.0);
  state.counters["peak_GiB"] = bench::peak_rss_gib();
}

}  // namespace

// Resolutions 10, 20, 28 and 40 give 3667, 14667, 28747 and 58667 panels (36.7 r^2).
BENCHMARK(BM_Operator)
    ->ArgsProduct({{10, 20}, {0, 1}, {0, 1}})
    ->Args({28, 1, 0})
    ->Args({40, 1, 0})
    ->ArgsProduct({{10, 20}, {2}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

BENCHMARK_MAIN();
