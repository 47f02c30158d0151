// SPDX-License-Identifier: GPL-3.0-or-later
// Solver benchmarks: one frequency (6 radiation + 4 diffraction problems, deep water,
// omega = 1.5 rad/s) on the catamaran meshes, without symmetry, with the xz plane and with both
// planes; a six-frequency sweep with and without reuse of the frequency-independent part; and
// the dense LU backends. Counters: assembly / factorisation / solve seconds of the
// last run and the process's peak resident memory (GiB). Run with OMP_NUM_THREADS=2.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <Eigen/Core>
#include <chrono>
#include <filesystem>
#include <memory>
#include <vector>
#include <numbers>
#include <random>

#include "seabem/mesh/io.hpp"
#include "seabem/solver/solver.hpp"

namespace {

using namespace seabem;
using namespace seabem::solver;

double peak_rss_gib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / (1024.0 * 1024.0);  // ru_maxrss in KiB on Linux
}

/// The catamaran problem by mesh stem from the shared folder; symmetry 0 = full, 1 = xz half,
/// 2 = xz + yz quarter. False (and the benchmark skipped) when the mesh is absent.
bool catamaran(benchmark::State& state, const std::string& stem, int mode, Mesh& mesh, SolverSettings& s) {
  const std::filesystem::path path = std::filesystem::path(SEABEM_SHARED_DIR) / "meshes" / (stem + ".gdf");
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("shared mesh absent: " + path.string()).c_str());
    return false;
  }
  mesh = read_mesh(path);
  s.headings = {std::numbers::pi, 5 * std::numbers::pi / 6, 2 * std::numbers::pi / 3, std::numbers::pi / 2};
  s.use_symmetry = mode > 0;
  if (mode == 1) {
    mesh = half_mesh(mesh, {true, false});
    s.detect_symmetry = false;
  }
  s.keep_panel_values = false;
  return true;
}

/// One cold frequency: a new Solver per iteration (its construction not timed), so the
/// frequency-independent part is computed (and stored for later frequencies) every time, as in a
/// one-frequency run.
void frequency(benchmark::State& state, const std::string& stem) {
  Mesh mesh;
  SolverSettings s;
  if (!catamaran(state, stem, static_cast<int>(state.range(0)), mesh, s)) return;
  FrequencyResult r;
  for (auto _ : state) {
    state.PauseTiming();
    auto solver = std::make_unique<Solver>(std::vector<RigidBody>{RigidBody{stem, mesh, Vec3(0, 0, 0.45)}}, s);
    state.ResumeTiming();
    r = solver->solve(1.5);
    if (!r.ok) state.SkipWithError(r.error.c_str());
    benchmark::DoNotOptimize(r.added_mass.data());
    state.PauseTiming();
    solver.reset();
    state.ResumeTiming();
  }
  state.counters["unknowns"] = r.unknowns;
  state.counters["systems"] = r.systems;
  state.counters["assembly_s"] = r.assembly_seconds;
  state.counters["lu_s"] = r.factorisation_seconds;
  state.counters["solve_s"] = r.solve_seconds;
  state.counters["peak_GiB"] = peak_rss_gib();
}

void BM_Frequency_usvcat_n960(benchmark::State& st) { frequency(st, "usvcat_n960"); }
void BM_Frequency_usvcat_n3840(benchmark::State& st) { frequency(st, "usvcat_n3840"); }
void BM_Frequency_usvcat_n14400(benchmark::State& st) { frequency(st, "usvcat_n14400"); }
BENCHMARK(BM_Frequency_usvcat_n960)->DenseRange(0, 2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_Frequency_usvcat_n3840)->DenseRange(0, 2)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
// n14400: about 1.5 minutes (quarter + half) and 3 more for the full system (2 x 3.3 GB of
// matrices, 7 GB peak); filter them out with --benchmark_filter=-n14400 for a quick run.
BENCHMARK(BM_Frequency_usvcat_n14400)->Arg(2)->Arg(1)->Arg(0)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

/// A sweep of 6 frequencies (0.5 .. 3 rad/s) with one Solver, as a deck run does: range(0) =
/// symmetry mode, range(1) = 1 to keep the 1/r + images part between frequencies (the default),
/// 0 to recompute it. Counters: mean seconds per frequency, the first frequency's, and the mean
/// assembly time of the later ones.
void sweep(benchmark::State& state, const std::string& stem) {
  Mesh mesh;
  SolverSettings s;
  if (!catamaran(state, stem, static_cast<int>(state.range(0)), mesh, s)) return;
  if (state.range(1) == 0) s.static_cache_gib = 0;
  const std::vector<double> omegas = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  double first = 0, later_assembly = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto solver = std::make_unique<Solver>(std::vector<RigidBody>{RigidBody{stem, mesh, Vec3(0, 0, 0.45)}}, s);
    state.ResumeTiming();
    later_assembly = 0;
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const FrequencyResult r = solver->solve(omegas[i]);
      if (!r.ok) state.SkipWithError(r.error.c_str());
      if (i == 0)
        first = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      else
        later_assembly += r.assembly_seconds / static_cast<double>(omegas.size() - 1);
    }
    state.PauseTiming();
    solver.reset();
    state.ResumeTiming();
  }
  state.counters["per_frequency_s"] = benchmark::Counter(static_cast<double>(state.iterations() * omegas.size()),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["first_s"] = first;
  state.counters["later_assembly_s"] = later_assembly;
  state.counters["peak_GiB"] = peak_rss_gib();
}
void BM_Sweep_usvcat_n960(benchmark::State& st) { sweep(st, "usvcat_n960"); }
void BM_Sweep_usvcat_n3840(benchmark::State& st) { sweep(st, "usvcat_n3840"); }
BENCHMARK(BM_Sweep_usvcat_n960)
    ->ArgsProduct({{0, 1, 2}, {1, 0}})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Sweep_usvcat_n3840)
    ->ArgsProduct({{0, 1, 2}, {1, 0}})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

/// Forward speed: six encounter frequencies of head waves (omega 0.5 .. 3 rad/s at U = 3 m/s, one
/// wave each, omega_e 0.58 .. 5.8 rad/s) with one Solver, as a run at speed does; range(0) = symmetry
/// mode, range(1) = 0 zero speed at the same omega_e (the reference cost), 1 the direct form (the
/// extra pass for dphi/dx on the hull), 2 the Tuck form (no extra pass). Counter: seconds per
/// encounter frequency, and the time of the dphi/dx pass (counted in assembly_s).
void speed_sweep(benchmark::State& state, const std::string& stem) {
  Mesh mesh;
  SolverSettings s;
  if (!catamaran(state, stem, static_cast<int>(state.range(0)), mesh, s)) return;
  const int form = static_cast<int>(state.range(1));
  s.speed_pressure = form == 2 ? SpeedPressure::Tuck : SpeedPressure::Direct;
  const double U = form == 0 ? 0.0 : 3.0;
  const std::vector<double> omegas = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
  double assembly = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto solver = std::make_unique<Solver>(std::vector<RigidBody>{RigidBody{stem, mesh, Vec3(0, 0, 0.45)}}, s);
    state.ResumeTiming();
    assembly = 0;
    for (double w : omegas) {
      const double we = w + w * w / 9.81 * 3.0;
      const FrequencyResult r = solver->solve(EncounterProblem{we, U, {{w, std::numbers::pi}}});
      if (!r.ok) state.SkipWithError(r.error.c_str());
      assembly += r.assembly_seconds / static_cast<double>(omegas.size());
    }
    state.PauseTiming();
    solver.reset();
    state.ResumeTiming();
  }
  state.counters["per_encounter_s"] = benchmark::Counter(static_cast<double>(state.iterations() * omegas.size()),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["assembly_s"] = assembly;
  state.counters["peak_GiB"] = peak_rss_gib();
}
void BM_SpeedSweep_usvcat_n960(benchmark::State& st) { speed_sweep(st, "usvcat_n960"); }
void BM_SpeedSweep_usvcat_n3840(benchmark::State& st) { speed_sweep(st, "usvcat_n3840"); }
BENCHMARK(BM_SpeedSweep_usvcat_n960)
    ->ArgsProduct({{0, 2}, {0, 1, 2}})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_SpeedSweep_usvcat_n3840)
    ->ArgsProduct({{0, 2}, {0, 1, 2}})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

/// Dense complex LU + solve of 10 right-hand sides: LAPACK (OpenBLAS) vs Eigen PartialPivLU.
void linear_solver(benchmark::State& state, LinearSolverKind kind) {
  const int n = static_cast<int>(state.range(0));
  std::mt19937 gen(1);
  std::normal_distribution<double> d;
  Eigen::MatrixXcd A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = {d(gen), d(gen)};
  A.diagonal().array() += cplx(2.0 * n, 0.0);
  const Eigen::MatrixXcd B = Eigen::MatrixXcd::Random(n, 10);
  for (auto _ : state) {
    state.PauseTiming();
    Eigen::MatrixXcd M = A, X = B;
    state.ResumeTiming();
    auto lu = make_linear_solver(kind);
    lu->factorise(std::move(M));
    lu->solve(X);
    benchmark::DoNotOptimize(X.data());
  }
  state.counters["GFlops"] =
      benchmark::Counter(8.0 / 3.0 * n * double(n) * n * 1e-9 * state.iterations(), benchmark::Counter::kIsRate);
}
void BM_LU_Lapack(benchmark::State& st) { linear_solver(st, LinearSolverKind::LapackLu); }
void BM_LU_Eigen(benchmark::State& st) { linear_solver(st, LinearSolverKind::EigenLu); }
void BM_LU_Mixed(benchmark::State& st) { linear_solver(st, LinearSolverKind::MixedLu); }
BENCHMARK(BM_LU_Mixed)->Arg(960)->Arg(1920)->Arg(3840)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LU_Lapack)->Arg(960)->Arg(1920)->Arg(3840)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LU_Eigen)->Arg(960)->Arg(1920)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
