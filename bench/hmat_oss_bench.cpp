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
#include <hmat/hmat.h>

#include <algorithm>
#include <chrono>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "bench_support.hpp"
#include "seabem/green/green.hpp"
#include "seabem/mesh/geometry.hpp"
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

// ---- hmat-oss: its own cluster tree and block callbacks on the mesh permuted to its order -----

struct HmatContext {
  const green::GreenFunction* green = nullptr;
  const Mesh* permuted = nullptr;  ///< panels in hmat-oss's order
};

struct HmatBlock {
  const HmatContext* context = nullptr;
  int row_start = 0, col_start = 0;  ///< hmat-oss order
};

void hmat_prepare(int row_start, int, int col_start, int, int*, int*, int*, int*, void* context,
                  hmat_block_info_t* info) {
  info->user_data = new HmatBlock{static_cast<const HmatContext*>(context), row_start, col_start};
  info->release_user_data = [](void* data) { delete static_cast<HmatBlock*>(data); };
}

/// A sub-block (whole block, one row or one column) relative to the prepared block, column-major.
void hmat_compute(void* data, int row, int rows, int col, int cols, void* out) {
  const auto* b = static_cast<const HmatBlock*>(data);
  const int r0 = b->row_start + row, c0 = b->col_start + col;
  Eigen::Map<Eigen::MatrixXcd> M(static_cast<cplx*>(out), rows, cols);
  system_block(*b->context->green, *b->context->permuted, r0, r0 + rows, c0, c0 + cols, M);
}

/// Cluster tree over the panels, each a span of its vertices (boxes cover the panels).
hmat_cluster_tree_t* hmat_panel_tree(const Mesh& mesh) {
  std::vector<unsigned> offsets, spans;
  for (int i = 0; i < mesh.panel_count(); ++i) {
    for (int k = 0; k < mesh.vertex_count(i); ++k) spans.push_back(static_cast<unsigned>(mesh.faces(i, k)));
    offsets.push_back(static_cast<unsigned>(spans.size()));
  }
  Points vertices = mesh.vertices;
  hmat_clustering_algorithm_t* median = hmat_create_clustering_median();
  hmat_clustering_algorithm_t* algo = hmat_create_clustering_max_dof(median, kLeafSize);
  hmat_cluster_tree_builder_t* builder = hmat_create_cluster_tree_builder(algo);
  hmat_cluster_tree_create_context_t c{};
  c.dimension = 3;
  c.number_of_points = static_cast<unsigned>(mesh.vertex_count());
  c.coordinates = vertices.data();
  c.number_of_dof = static_cast<unsigned>(mesh.panel_count());
  c.span_offsets = offsets.data();
  c.spans = spans.data();
  c.builder = builder;
  hmat_cluster_tree_t* tree = hmat_create_cluster_tree_generic(&c);
  hmat_delete_cluster_tree_builder(builder);
  hmat_delete_clustering(algo);
  hmat_delete_clustering(median);
  return tree;
}

/// Owns the library's objects; the matrix's vectors are in original panel order.
struct Hmat {
  hmat_interface_t api{};
  hmat_cluster_tree_t* tree = nullptr;
  hmat_matrix_t* matrix = nullptr;
  Mesh permuted;
  HmatContext context;
  Hmat() {
    hmat_init_default_interface(&api, HMAT_DOUBLE_COMPLEX);
    api.init();
  }
  Hmat(const Hmat&) = delete;
  Hmat& operator=(const Hmat&) = delete;
  ~Hmat() {
    if (matrix) api.destroy(matrix);
    if (tree) hmat_delete_cluster_tree(tree);
    api.finalize();
  }
  double bytes() {
    hmat_info_t info{};
    api.get_info(matrix, &info);
    return 16.0 * static_cast<double>(info.compressed_size);
  }
};

void build_hmat(Hmat& h, const green::GreenFunction& g, const Mesh& mesh) {
  h.tree = hmat_panel_tree(mesh);
  const int* order = hmat_cluster_get_indices(h.tree);
  h.permuted = subset(mesh, std::vector<int>(order, order + mesh.panel_count()));
  h.context = {&g, &h.permuted};
  hmat_admissibility_t* admissibility = hmat_create_admissibility_standard(kEta);
  h.matrix = h.api.create_empty_hmatrix_admissibility(h.tree, h.tree, 0, admissibility);
  hmat_delete_admissibility(admissibility);
  h.api.set_low_rank_epsilon(h.matrix, kTolerance);
  hmat_assemble_context_t a;
  hmat_assemble_context_init(&a);
  a.compression = hmat_create_compression_aca_plus(kTolerance);
  a.prepare = hmat_prepare;
  a.block_compute = hmat_compute;
  a.user_context = &h.context;
  a.progress = nullptr;  // the default prints a progress bar
  const int failed = h.api.assemble_generic(h.matrix, &a);
  hmat_delete_compression(a.compression);
  if (failed) throw std::runtime_error("hmat-oss: assembly failed");
}

/// y = A x; gemv permutes its vectors in place (and back), hence the copy.
Eigen::VectorXcd hmat_multiply(Hmat& h, const Eigen::VectorXcd& x) {
  Eigen::VectorXcd in = x, y(x.size());
  cplx one = 1, zero = 0;
  if (h.api.gemv('N', &one, h.matrix, in.data(), &zero, y.data(), 1)) throw std::runtime_error("hmat-oss: gemv");
  return y;
}

/// Build, products, then the H-LU in place (it overwrites the matrix) and the solve.
Outcome run_hmat(const green::GreenFunction& g, const Mesh& mesh, const Eigen::VectorXcd& x,
                 const Eigen::VectorXcd& b) {
  Outcome o;
  Hmat h;
  auto t0 = Clock::now();
  build_hmat(h, g, mesh);
  o.build_s = seconds_since(t0);
  o.bytes = h.bytes();
  time_multiply(
      o, [&](const Eigen::VectorXcd& v) { return hmat_multiply(h, v); }, x);
  hmat_factorization_context_t f;
  hmat_factorization_context_init(&f);
  f.factorization = hmat_factorization_lu;
  f.progress = nullptr;
  t0 = Clock::now();
  if (h.api.factorize_generic(h.matrix, &f)) throw std::runtime_error("hmat-oss: factorisation failed");
  o.setup_s = seconds_since(t0);
  o.setup_bytes = h.bytes();
  o.z = b;
  t0 = Clock::now();
  if (h.api.solve_systems(h.matrix, o.z.data(), 1)) throw std::runtime_error("hmat-oss: solve failed");
  o.solve_s = seconds_since(t0);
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
