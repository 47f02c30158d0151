// SPDX-License-Identifier: GPL-3.0-or-later
// Rankine panel integrals (ns per value + gradient, near / far) and the dense S, D fill of the
// catamaran mesh usvcat_n3840 (Rankine + image; Rankine + image + deep wave term) on 1 and 2
// threads. Figures go to bench/RESULTS.md.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <filesystem>

#include "seabem/green/green.hpp"
#include "seabem/green/rankine.hpp"
#include "seabem/mesh/io.hpp"

using namespace seabem;
using namespace seabem::green;

namespace {

// The catamaran through the mesh module's reader; an empty mesh when the shared folder lacks it.
const Mesh& catamaran() {
  static const Mesh m = [] {
    const auto path = std::filesystem::path(SEABEM_SHARED_DIR) / "meshes/usvcat_n3840.gdf";
    return std::filesystem::exists(path) ? read_mesh(path) : Mesh{};
  }();
  return m;
}

const std::array<Vec3, 4> kQuad{Vec3(0, 0, -0.1), Vec3(0.1, 0, -0.11), Vec3(0.11, 0.08, -0.1),
                                Vec3(-0.01, 0.09, -0.12)};

void BM_RankinePanelIntegralNear(benchmark::State& st) {
  const PanelGeometry g = make_panel_geometry(kQuad, 4);
  Vec3 x = g.centroid + Vec3(0.05, 0.03, 0.02);
  for (auto _ : st) {
    x.x() += 1e-12;
    benchmark::DoNotOptimize(rankine_integral(g, x));
  }
  st.SetLabel("exact closed form, prepared panel");
}
BENCHMARK(BM_RankinePanelIntegralNear);

void BM_RankinePanelIntegralNearUnprepared(benchmark::State& st) {
  Vec3 x(0.05, 0.03, 0.02);
  for (auto _ : st) {
    x.x() += 1e-12;
    benchmark::DoNotOptimize(rankine_panel_integral(x, kQuad, 4));
  }
  st.SetLabel("exact closed form incl. make_panel_geometry");
}
BENCHMARK(BM_RankinePanelIntegralNearUnprepared);

void BM_RankinePanelIntegralMid(benchmark::State& st) {
  const PanelGeometry g = make_panel_geometry(kQuad, 4);
  Vec3 x = g.centroid + Vec3(1.0, 0.5, -0.25);  // ~ 16 panel radii (between the switches at 8 and 32)
  for (auto _ : st) {
    x.x() += 1e-12;
    benchmark::DoNotOptimize(rankine_integral(g, x));
  }
  st.SetLabel("degree-5 rule (3x3 Gauss), scalar");
}
BENCHMARK(BM_RankinePanelIntegralMid);

void BM_RankinePanelIntegralFar(benchmark::State& st) {
  const PanelGeometry g = make_panel_geometry(kQuad, 4);
  Vec3 x = g.centroid + Vec3(4.0, 2.0, -1.0);  // ~ 50 panel radii (beyond the switch at 32)
  for (auto _ : st) {
    x.x() += 1e-12;
    benchmark::DoNotOptimize(rankine_integral(g, x));
  }
  st.SetLabel("degree-3 rule (2x2 Gauss), scalar");
}
BENCHMARK(BM_RankinePanelIntegralFar);

void fill(benchmark::State& st, const GreenFunction& g) {
  const Mesh& m = catamaran();
  if (m.panel_count() == 0) {
    st.SkipWithError("usvcat_n3840.gdf not found under SEABEM_SHARED_DIR");
    return;
  }
  omp_set_num_threads(static_cast<int>(st.range(0)));
  MatrixXcdR S, D;
  for (auto _ : st) {
    assemble_dense(g, {&m.centroids, &m.normals}, m, S, D);
    benchmark::DoNotOptimize(S.data());
  }
  st.counters["panels"] = m.panel_count();
  st.counters["threads"] = static_cast<double>(st.range(0));
  st.counters["ns_per_entry"] =
      benchmark::Counter(static_cast<double>(m.panel_count()) * m.panel_count(),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FillRankineImage_usvcat3840(benchmark::State& st) {
  GreenSettings s;
  s.kind = Kind::ZeroFrequency;  // 1/r + 1/r1: the Rankine part of the deep-water function
  const auto g = make_composite_green_function(s, nullptr);
  fill(st, *g);
}
BENCHMARK(BM_FillRankineImage_usvcat3840)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void BM_FillDeepWave_usvcat3840(benchmark::State& st) {
  GreenSettings s;
  s.kind = Kind::Wave;
  s.omega = 1.5;
  const double K = s.omega * s.omega / s.g;
  const auto g = make_composite_green_function(s, make_deep_wave_term(K));
  fill(st, *g);
}
BENCHMARK(BM_FillDeepWave_usvcat3840)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

/// The same in 20 m depth (the bundled example's depth; K h = 4.6): finite-depth wave term and the
/// bed image; includes the term's table construction (~10 ms).
void BM_FillFiniteDepth20m_usvcat3840(benchmark::State& st) {
  GreenSettings s;
  s.kind = Kind::Wave;
  s.omega = 1.5;
  s.depth = 20.0;
  const auto g = make_green_function(s);
  fill(st, *g);
}
BENCHMARK(BM_FillFiniteDepth20m_usvcat3840)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
