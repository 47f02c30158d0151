// SPDX-License-Identifier: GPL-3.0-or-later
// The in-house H-matrix (seabem/solver/hmatrix.hpp) against the hmat-oss library (Debian
// libhmat-oss-dev, C interface) on one matrix: the deep-water system matrix A = I/2 - D/(4 pi)
// (omega = 1.5 rad/s) of the USV catamaran generated at a given resolution (36.7 r^2 panels), no
// symmetry. Both at tolerance 1e-6, eta = 2, leaves of 48 panels, cluster boxes that cover the
// panels (not only their centroids). Arguments: resolution, library (0 in-house, 1 hmat-oss).
//
// Counters: panels, build_s (cluster tree, partition and compression), MiB (compressed matrix),
// ratio (stored entries / N^2), matvec_s (one y = A x, best of 5), matvec_err (||y - A x|| / ||A x||
// against the exact A: the dense matrix up to 4000 panels, else 256 exact rows), then the direct or
// iterative solve of A z = b: setup_s (hmat-oss: H-LU; in-house: UMFPACK LU of the near field, the
// solver's GMRES preconditioner), setup_MiB (H-LU factors; near-field LU), solve_s, iterations
// (GMRES, 0 for H-LU), residual (||A z - b|| / ||b|| with the exact A, on the same rows), peak_GiB.
// hmat-oss runs its assembly, factorisation and products on one thread (it sets OpenMP to one
// thread inside its calls); the in-house code uses OMP_NUM_THREADS. One case per process:
//   OMP_NUM_THREADS=2 build/bench/hmat_oss_bench --benchmark_filter='BM_Compressed/20/1/'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

#include "bench_support.hpp"
#include "seabem/green/green.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/solver/hierarchical_lu.hpp"
#include "seabem/solver/hmatrix.hpp"
#include "seabem/solver/iterative.hpp"
#include "seabem/solver/solver.hpp"

namespace {

using namespace seabem;
using cplx = std::complex<double>;
using Clock = std::chrono::steady_clock;

constexpr double kTolerance = 1e-6;
constexpr double kEta = 2.0;
constexpr int kLeafSize = 48;
constexpr int kDenseLimit = 4000;  // panels up to which the exact reference is the dense matrix
constexpr int kExactRows = 256;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::unique_ptr<green::GreenFunction> deep_water_green() {
  green::GreenSettings s;
  s.kind = green::Kind::Wave;
  s.omega = 1.5;
  s.g = 9.81;
  return green::make_green_function(s);
}

/// out = block [r0, r1) x [c0, c1) of A = I/2 - D/(4 pi), panels in mesh order.
void system_block(const green::GreenFunction& g, const Mesh& mesh, int r0, int r1, int c0, int c1,
                  Eigen::Ref<Eigen::MatrixXcd> out) {
  green::MatrixXcdR S(r1 - r0, c1 - c0), D(r1 - r0, c1 - c0);
  g.influence({&mesh.centroids, &mesh.normals}, mesh, {r0, r1, c0, c1}, S, D);
  out = D * (-1.0 / (4.0 * std::numbers::pi));
  for (int i = std::max(r0, c0); i < std::min(r1, c1); ++i) out(i - r0, i - c0) += 0.5;
}

/// Rows of the exact A (original panel order): all of them (dense fill) or a random sample.
struct ExactRows {
  std::vector<int> rows;
  Eigen::MatrixXcd A;  ///< rows.size() x N
};

ExactRows exact_rows(const green::GreenFunction& g, const Mesh& mesh) {
  const int n = mesh.panel_count();
  ExactRows e;
  if (n <= kDenseLimit) {
    green::MatrixXcdR S, D;
    green::assemble_dense(g, {&mesh.centroids, &mesh.normals}, mesh, S, D);
    e.A = D * (-1.0 / (4.0 * std::numbers::pi));
    e.A.diagonal().array() += 0.5;
    e.rows.resize(static_cast<std::size_t>(n));
    std::iota(e.rows.begin(), e.rows.end(), 0);
    return e;
  }
  std::vector<int> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), std::mt19937(7));
  e.rows.assign(all.begin(), all.begin() + kExactRows);
  e.A.resize(kExactRows, n);
  Eigen::MatrixXcd row(1, n);
  for (int k = 0; k < kExactRows; ++k) {
    system_block(g, mesh, e.rows[static_cast<std::size_t>(k)], e.rows[static_cast<std::size_t>(k)] + 1, 0, n, row);
    e.A.row(k) = row;
  }
  return e;
}

/// ||y - A x|| / ||A x|| over the exact rows (also the residual of a solve: x = z, y = b).
double relative_error(const ExactRows& e, const Eigen::VectorXcd& x, const Eigen::VectorXcd& y) {
  const Eigen::VectorXcd exact = e.A * x;
  Eigen::VectorXcd diff = -exact;
  for (std::size_t k = 0; k < e.rows.size(); ++k) diff(static_cast<Eigen::Index>(k)) += y(e.rows[k]);
  return diff.norm() / exact.norm();
}

/// What one library reports; vectors in original panel order.
struct Outcome {
  double build_s = 0, bytes = 0, matvec_s = 0, setup_s = 0, setup_bytes = 0, solve_s = 0;
  int iterations = 0;
  Eigen::VectorXcd y;  ///< A x
  Eigen::VectorXcd z;  ///< the solution of A z = b
};

/// Best of five products y = multiply(x); o.y from the last.
template <typename Multiply>
void time_multiply(Outcome& o, const Multiply& multiply, const Eigen::VectorXcd& x) {
  o.matvec_s = 1e300;
  for (int k = 0; k < 5; ++k) {
    const auto t0 = Clock::now();
    o.y = multiply(x);
    o.matvec_s = std::min(o.matvec_s, seconds_since(t0));
  }
}

// ---- in-house: tree-order H-matrix, GMRES preconditioned by the near-field LU ----------------

struct InHouse {
  solver::ClusterTree tree;
  Mesh permuted;  ///< panels in tree order
  solver::HMatrix A;
};

InHouse build_in_house(const green::GreenFunction& g, const Mesh& mesh) {
  InHouse h;
  h.tree = solver::build_cluster_tree(mesh.centroids, mesh.radii, kLeafSize);
  const solver::BlockPartition partition = solver::partition_blocks(h.tree, {}, kEta);
  h.permuted = subset(mesh, h.tree.order);
  const solver::BlockGenerator generator = [&](int r0, int r1, int c0, int c1, int,
                                               std::vector<Eigen::MatrixXcd>& out) {
    system_block(g, h.permuted, r0, r1, c0, c1, out[0]);
  };
  h.A = std::move(solver::build_hmatrices(h.tree, partition, generator, 1, {kTolerance, kEta, kLeafSize}).front());
  return h;
}

/// y = A X, X and y in tree order.
Eigen::VectorXcd tree_multiply(const InHouse& h, const Eigen::VectorXcd& x) {
  Eigen::MatrixXcd y;
  h.A.multiply(x, y);
  return y.col(0);
}

Eigen::VectorXcd to_tree(const InHouse& h, const Eigen::VectorXcd& v) {
  Eigen::VectorXcd t(v.size());
  for (Eigen::Index k = 0; k < v.size(); ++k) t(k) = v(h.tree.order[static_cast<std::size_t>(k)]);
  return t;
}

Eigen::VectorXcd from_tree(const InHouse& h, const Eigen::VectorXcd& t) {
  Eigen::VectorXcd v(t.size());
  for (Eigen::Index k = 0; k < t.size(); ++k) v(h.tree.order[static_cast<std::size_t>(k)]) = t(k);
  return v;
}

Outcome run_in_house(const green::GreenFunction& g, const Mesh& mesh, const Eigen::VectorXcd& x,
                     const Eigen::VectorXcd& b) {
  Outcome o;
  auto t0 = Clock::now();
  const InHouse h = build_in_house(g, mesh);
  o.build_s = seconds_since(t0);
  o.bytes = h.A.bytes();
  time_multiply(
      o, [&](const Eigen::VectorXcd& v) { return from_tree(h, tree_multiply(h, to_tree(h, v))); }, x);
  t0 = Clock::now();
  solver::SparseLu lu;
  lu.factorise(
      solver::near_field(h.A, h.permuted.centroids, h.permuted.radii, solver::CompressionSettings{}.near_radius));
  o.setup_s = seconds_since(t0);
  o.setup_bytes = lu.bytes();
  t0 = Clock::now();
  Eigen::MatrixXcd X;
  const solver::GmresReport rep =
      solver::gmres([&](const Eigen::MatrixXcd& v, Eigen::MatrixXcd& y) { h.A.multiply(v, y); },
                    [&](Eigen::MatrixXcd& v) { lu.solve(v); }, to_tree(h, b), X, solver::GmresSettings{});
  o.solve_s = seconds_since(t0);
  o.iterations = rep.iterations;
  o.z = from_tree(h, X.col(0));
  return o;
}

// ---- hmat-oss (seabem/solver/hierarchical_lu.hpp): its own cluster tree, on the mesh permuted to its order

/// Build, products, then the H-LU in place (it overwrites the matrix) and the solve.
Outcome run_hmat(const green::GreenFunction& g, const Mesh& mesh, const Eigen::VectorXcd& x,
                 const Eigen::VectorXcd& b) {
  Outcome o;
  auto t0 = Clock::now();
  solver::HierarchicalLu h(mesh, kTolerance, kEta, kLeafSize);
  const Mesh permuted = subset(mesh, h.order());
  h.assemble(
      [&](int r0, int r1, int c0, int c1, Eigen::MatrixXcd& out) { system_block(g, permuted, r0, r1, c0, c1, out); });
  o.build_s = seconds_since(t0);
  o.bytes = h.bytes();
  time_multiply(
      o, [&](const Eigen::VectorXcd& v) { return Eigen::VectorXcd(h.multiply(v).col(0)); }, x);
  t0 = Clock::now();
  h.factorise();
  o.setup_s = seconds_since(t0);
  o.setup_bytes = h.bytes();
  Eigen::MatrixXcd z = b;
  t0 = Clock::now();
  h.solve(z);
  o.solve_s = seconds_since(t0);
  o.z = z.col(0);
  return o;
}

void BM_Compressed(benchmark::State& state) {
  const Mesh mesh = bench::usv_catamaran(static_cast<int>(state.range(0)));
  const bool use_hmat = state.range(1) != 0;
  const auto g = deep_water_green();
  const int n = mesh.panel_count();
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  Eigen::VectorXcd x(n), b(n);
  for (int i = 0; i < n; ++i) x(i) = {normal(rng), normal(rng)}, b(i) = {normal(rng), normal(rng)};
  Outcome o;
  for (auto _ : state) o = use_hmat ? run_hmat(*g, mesh, x, b) : run_in_house(*g, mesh, x, b);
  const ExactRows exact = exact_rows(*g, mesh);
  state.counters["panels"] = n;
  state.counters["build_s"] = o.build_s;
  state.counters["MiB"] = o.bytes / (1024.0 * 1024.0);
  state.counters["ratio"] = o.bytes / (16.0 * n * static_cast<double>(n));
  state.counters["matvec_s"] = o.matvec_s;
  state.counters["matvec_err"] = relative_error(exact, x, o.y);
  state.counters["setup_s"] = o.setup_s;
  state.counters["setup_MiB"] = o.setup_bytes / (1024.0 * 1024.0);
  state.counters["solve_s"] = o.solve_s;
  state.counters["iterations"] = o.iterations;
  state.counters["residual"] = relative_error(exact, o.z, b);
  state.counters["peak_GiB"] = bench::peak_rss_gib();
}

}  // namespace

// Resolutions 10, 20 and 28 give 3680, 14640 and 28784 panels.
BENCHMARK(BM_Compressed)->ArgsProduct({{10, 20, 28}, {0, 1}})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
