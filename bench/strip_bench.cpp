// SPDX-License-Identifier: GPL-3.0-or-later
// Strip theory against the 3-D panel method (docs/strip.md): one 2-D section (a semicircle, 32-128
// segments); the USV catamaran form (usv_catamaran_spec(6) and (10): 1324 and 3670 panels) at one
// wave frequency and heading, by strip theory (30 sections, 40 segments per demihull contour,
// radiation and excitation, heave-pitch RAOs) and by the 3-D panel method (radiation and
// diffraction, one heading, symmetry used).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <numbers>

#include "seabem/mesh/geometry.hpp"
#include "seabem/solver/solver.hpp"
#include "seabem/strip/hull.hpp"

namespace {

/// The catamaran with `resolution` panels along the draft (6: 1324 panels, 10: 3670).
const seabem::Mesh& catamaran(int resolution) {
  static std::map<int, seabem::Mesh> meshes;
  auto it = meshes.find(resolution);
  if (it == meshes.end())
    it = meshes.emplace(resolution, seabem::generate_hull(seabem::usv_catamaran_spec(resolution))).first;
  return it->second;
}

void BM_SemicircleSection(benchmark::State& state) {
  const seabem::strip::Section s = seabem::strip::semicircle(1.0, static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(seabem::strip::radiate(s, 2.0));
}
BENCHMARK(BM_SemicircleSection)->Arg(32)->Arg(64)->Arg(128)->Unit(benchmark::kMillisecond);

void BM_StripCatamaran(benchmark::State& state) {
  const seabem::Mesh& hull = catamaran(static_cast<int>(state.range(0)));
  const Eigen::Vector3d cog(0, 0, 0.45);
  const auto h = seabem::strip::strip_hydrostatics(hull, cog);
  const double m = 1025.0 * h.volume;
  const Eigen::Matrix3d inertia = (Eigen::Vector3d(1.68, 2.98, 2.98).array().square() * m).matrix().asDiagonal();
  const auto mass = seabem::solver::rigid_body_mass_matrix(m, cog, inertia, Eigen::Vector3d::Zero());
  for (auto _ : state)
    benchmark::DoNotOptimize(
        seabem::strip::StripModel(hull).response(2.0, std::numbers::pi, 1.54, mass, h.stiffness, {2, 4}));
  state.counters["panels"] = hull.panel_count();
}
BENCHMARK(BM_StripCatamaran)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_PanelCatamaran(benchmark::State& state) {
  seabem::solver::SolverSettings st;
  st.headings = {std::numbers::pi};
  const seabem::Mesh& hull = catamaran(static_cast<int>(state.range(0)));
  const seabem::solver::Solver s({seabem::solver::RigidBody{"cat", hull, {0, 0, 0.45}}}, st);
  for (auto _ : state) benchmark::DoNotOptimize(s.solve(2.0));
  state.counters["panels"] = hull.panel_count();
}
BENCHMARK(BM_PanelCatamaran)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
