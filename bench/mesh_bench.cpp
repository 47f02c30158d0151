// SPDX-License-Identifier: GPL-3.0-or-later
// Repair and remeshing of a large triangulated hull (docs/meshing.md): a closed hemisphere-cylinder
// of about 100,000 triangles (generate_hull, resolution 83, each quad split in two), as a CAD
// export would give it. Remeshing to the size a BEM solve uses (0.05 R: about 14,000 triangles) and
// to a fine one (0.02 R: about 110,000); curvature-adapted from coarse targets; repair of the whole soup.
#include <benchmark/benchmark.h>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/remesh.hpp"
#include "seabem/mesh/repair.hpp"

namespace {

seabem::Mesh large_hull() {
  seabem::HullSpec s;
  s.kind = seabem::HullKind::Hemisphere;
  s.radius = 1.0;
  s.closed = true;
  s.freeboard = 0.5;
  s.resolution = 83;
  const seabem::Mesh q = seabem::generate_hull(s);
  seabem::Faces f(2 * q.panel_count(), 4);
  int n = 0;
  for (int i = 0; i < q.panel_count(); ++i) {
    f.row(n++) << q.faces(i, 0), q.faces(i, 1), q.faces(i, 2), -1;
    if (!q.is_triangle(i)) f.row(n++) << q.faces(i, 0), q.faces(i, 2), q.faces(i, 3), -1;
  }
  return seabem::make_mesh(q.vertices, f.topRows(n));
}

const seabem::Mesh& hull() {
  static const seabem::Mesh m = large_hull();
  return m;
}

void BM_Remesh(benchmark::State& state) {
  seabem::RemeshOptions o;
  o.target_size = static_cast<double>(state.range(0)) / 1000.0;
  seabem::RemeshResult r;
  for (auto _ : state) r = seabem::remesh(hull(), o);
  state.counters["triangles_in"] = hull().panel_count();
  state.counters["triangles_out"] = r.mesh.panel_count();
  state.counters["largest_turn_deg"] = r.largest_turn_deg;
}
BENCHMARK(BM_Remesh)->Arg(500)->Arg(200)->Arg(50)->Arg(20)->Unit(benchmark::kMillisecond)->Iterations(1);

// Curvature-adapted (max_turn_deg 15) from a coarse target: the hemisphere's radius 1 m asks for
// 0.26 m, so h = 0.5 m is refined once (h / 2) over the curved part, the flat deck stays at h.
void BM_RemeshCurvature(benchmark::State& state) {
  seabem::RemeshOptions o;
  o.target_size = static_cast<double>(state.range(0)) / 1000.0;
  o.max_turn_deg = 15;
  seabem::RemeshResult r;
  for (auto _ : state) r = seabem::remesh(hull(), o);
  state.counters["triangles_in"] = hull().panel_count();
  state.counters["triangles_out"] = r.mesh.panel_count();
  state.counters["largest_turn_deg"] = r.largest_turn_deg;
}
BENCHMARK(BM_RemeshCurvature)->Arg(500)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Repair(benchmark::State& state) {
  int out = 0;
  for (auto _ : state) out = seabem::repair_mesh(hull()).mesh.panel_count();
  state.counters["triangles"] = out;
}
BENCHMARK(BM_Repair)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
