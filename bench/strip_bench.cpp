// SPDX-License-Identifier: GPL-3.0-or-later
// Strip theory against the 3-D panel method (docs/strip.md): one 2-D section (a semicircle, 32-128
// segments); the USV catamaran form (usv_catamaran_spec(6) and (10): 1324 and 3670 panels) at one
// wave frequency and heading, by strip theory (30 sections, 40 segments per demihull contour,
// radiation and excitation, heave-pitch RAOs) and by the 3-D panel method (radiation and
// diffraction, one heading, symmetry used).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "seabem/mesh/geometry.hpp"
#include "seabem/solver/solver.hpp"
#include "seabem/strip/hull.hpp"
#include "seabem/strip/nonlinear.hpp"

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

/// The same semicircle (64 segments) in water 1.5 R and 3 R deep (the finite-depth Green function's
/// wavenumber integral for all pairs at once) against deep water (arg 0).
void BM_SemicircleSectionDepth(benchmark::State& state) {
  const seabem::strip::Section s = seabem::strip::semicircle(1.0, 64);
  const double depth = state.range(0) == 0 ? std::numeric_limits<double>::infinity() : 0.5 * state.range(0);
  for (auto _ : state) benchmark::DoNotOptimize(seabem::strip::radiate(s, 2.0, 1025.0, 9.81, true, depth));
}
BENCHMARK(BM_SemicircleSectionDepth)->Arg(0)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond);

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

/// Zero speed, one frequency, 3 headings and the database's coefficients on one StripModel: the
/// sections' radiation is solved once and reused (the seabem strip run's pattern).
void BM_StripCatamaranThreeHeadingsZeroSpeed(benchmark::State& state) {
  const seabem::Mesh& hull = catamaran(6);
  for (auto _ : state) {
    const seabem::strip::StripModel model(hull);
    benchmark::DoNotOptimize(model.coefficients(2.0));
    for (const double beta : {0.5 * std::numbers::pi, 0.75 * std::numbers::pi, std::numbers::pi})
      benchmark::DoNotOptimize(model.forces(2.0, beta, 0.0));
  }
}
BENCHMARK(BM_StripCatamaranThreeHeadingsZeroSpeed)->Unit(benchmark::kMillisecond);

/// Pseudo-nonlinear strip theory (seabem/strip/nonlinear.hpp): the catamaran as a closed hull (deck
/// 0.5 m above the waterline, 1324 panels below it), heave and pitch at 2 rad/s in head seas at
/// 1.54 m/s (near the pitch resonance), wave amplitude range(0) cm (at 25 cm the deck goes under),
/// 12 phase steps: its outer iterations each solve the 31 sections at every phase step.
void BM_PseudoNonlinearCatamaran(benchmark::State& state) {
  seabem::HullSpec spec = seabem::usv_catamaran_spec(6);
  spec.closed = true;
  const seabem::Mesh hull = seabem::split_at_waterline(seabem::generate_hull(spec)).mesh;
  const Eigen::Vector3d cog(0, 0, 0.45);
  const auto h = seabem::strip::strip_hydrostatics(hull, cog);
  const double m = 1025.0 * h.volume;
  const Eigen::Matrix3d inertia = (Eigen::Vector3d(1.68, 2.98, 2.98).array().square() * m).matrix().asDiagonal();
  const auto mass = seabem::solver::rigid_body_mass_matrix(m, cog, inertia, Eigen::Vector3d::Zero());
  const seabem::strip::StripModel model(hull);
  const seabem::strip::PseudoNonlinearStrip nl(model, hull);
  seabem::strip::PseudoNonlinearResponse r;
  for (auto _ : state) r = nl.response(2.0, std::numbers::pi, 1.54, 0.01 * state.range(0), mass, h.stiffness);
  state.counters["outer"] = r.outer_iterations;
  state.counters["heave_ratio"] = std::abs(r.rao(2)) / std::abs(r.linear_rao(2));
}
BENCHMARK(BM_PseudoNonlinearCatamaran)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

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
