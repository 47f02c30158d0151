// SPDX-License-Identifier: GPL-3.0-or-later
// The cost of the mesh convergence study (deck card MCNV, docs/meshing.md) against the single run
// it extends: a hemisphere R = 1 given finely (16384 quads) remeshed at RMSH 0.085 (about 2450
// triangles, no symmetry left), 12 frequencies K = 0.1..3, one heading, motions; without MCNV, and
// with MCNV 3 (levels of about 590 and 1200 triangles added) and MCNV 4 (and about 300).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "deck.hpp"
#include "run.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/io.hpp"

namespace {

namespace fs = std::filesystem;

fs::path folder() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("seabem_run_bench_" + std::to_string(::getpid()));
    fs::create_directories(p);
    seabem::HullSpec s;
    s.kind = seabem::HullKind::Hemisphere;
    s.radius = 1.0;
    s.resolution = 64;
    seabem::write_mesh(seabem::generate_hull(s), p / "hemisphere.gdf");
    return p;
  }();
  return d;
}

seabem::app::RunConfig config(int levels) {
  seabem::app::RunConfig c;
  c.deck = folder() / "bench.deck";
  c.job = "bench";
  seabem::app::BodySpec b;
  seabem::app::MeshSpec m;
  m.file = folder() / "hemisphere.gdf";
  m.remesh_size = 0.085;
  b.meshes.push_back(m);
  b.cog = Eigen::Vector3d(0, 0, -0.2);
  b.radii_of_gyration = Eigen::Vector3d(0.5, 0.5, 0.5);
  c.bodies.push_back(b);
  for (double K : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.2, 1.6, 2.0, 3.0})
    c.frequency_values.push_back(std::sqrt(K * 9.81));
  c.headings_deg = {180.0};
  c.lid = seabem::app::RunConfig::LidMode::Off;
  c.mesh_convergence.levels = levels;
  c.output_dir = folder() / ("out_" + std::to_string(levels));
  return c;
}

void BM_RunWithMeshConvergence(benchmark::State& state) {
  const seabem::app::RunConfig c = config(static_cast<int>(state.range(0)));
  seabem::app::RunOptions o;
  o.quiet = true;
  o.no_report = true;
  for (auto _ : state) {
    fs::remove_all(c.output_dir);  // no --resume cache: every level solved
    seabem::app::run_config(c, o);
  }
  state.counters["levels"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_RunWithMeshConvergence)->Arg(0)->Arg(3)->Arg(4)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
