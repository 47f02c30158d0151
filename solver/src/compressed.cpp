// SPDX-License-Identifier: GPL-3.0-or-later
// The compressed solve of every parity class (docs/solver.md, "Compressed operators"): the system
// matrix A_p = diag(c) - D_p / (4 pi) and -S_p / (4 pi) as H-matrices on one cluster tree of the
// solved panels, A_p's near field (panel pairs within a few radii) factorised by UMFPACK as the
// preconditioner of a block GMRES over the class's right-hand sides, phi = -S_p sigma / (4 pi).
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <numbers>

#include "seabem/error.hpp"
#include "seabem/solver/hmatrix.hpp"
#include "seabem/solver/iterative.hpp"
#include "solver_detail.hpp"

namespace seabem::solver::detail {
namespace {

constexpr double pi = std::numbers::pi;
/// Memory estimate: a typical rank of the admissible blocks at tolerance 1e-6 and the UMFPACK
/// factors' size over the near-field matrix's (bench/compressed_bench: measured on the catamaran).
constexpr double kEstimatedRank = 12;
constexpr double kEstimatedFill = 6;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Block [r0, r1) x [c0, c1) (tree order) of A_p and of -S_p / (4 pi) for class p: the images'
/// influences summed with the class characters, the lid rows as solve_classes makes them.
void class_block(const CompressedLayout& L, const Geometry& g, const green::GreenFunction& green, green::Kind kind,
                 double K, int p, int r0, int r1, int c0, int c1, std::vector<Eigen::MatrixXcd>& out) {
  const int rows = r1 - r0, cols = c1 - c0;
  green::MatrixXcdR S(rows, cols), D(rows, cols);
  Eigen::MatrixXcd& A = out[0];
  Eigen::MatrixXcd& Sp = out[1];
  A.setZero(rows, cols);
  Sp.setZero(rows, cols);
  const green::Targets targets{&L.centroids, &L.normals};
  for (int k = 0; k < g.classes(); ++k) {
    green.influence(targets, L.images[static_cast<std::size_t>(k)], {r0, r1, c0, c1}, S, D);
    const double c = character(g.images[static_cast<std::size_t>(p)], g.images[static_cast<std::size_t>(k)]);
    A += c * D;
    Sp += c * S;
  }
  for (int i = 0; i < rows; ++i) {
    const int gi = L.tree.order[static_cast<std::size_t>(r0 + i)];
    if (kind == green::Kind::Wave && L.surface_lid[static_cast<std::size_t>(r0 + i)]) A.row(i) = (-K) * Sp.row(i);
    if (kind != green::Kind::Wave && gi >= g.solved_hull) A.row(i).setZero();
  }
  if (kind != green::Kind::Wave)
    for (int j = 0; j < cols; ++j)
      if (L.tree.order[static_cast<std::size_t>(c0 + j)] >= g.solved_hull) A.col(j).setZero();
  A *= -1.0 / (4.0 * pi);
  Sp *= -1.0 / (4.0 * pi);
  for (int i = std::max(r0, c0); i < std::min(r1, c1); ++i)
    A(i - r0, i - c0) += g.jump(L.tree.order[static_cast<std::size_t>(i)]);
}

}  // namespace

double compressed_bytes_estimate(const CompressedLayout& L, const CompressionSettings& s) {
  double dense = 0, low = 0, near = 0;
  const Points& x = L.centroids;
  for (const auto& leaf : L.partition.leaves) {
    const auto& a = L.tree.nodes[static_cast<std::size_t>(leaf.row)];
    const auto& b = L.tree.nodes[static_cast<std::size_t>(leaf.col)];
    const double m = a.end - a.begin, n = b.end - b.begin;
    if (leaf.admissible) {
      low += (m + n) * kEstimatedRank;
      continue;
    }
    dense += m * n;
    for (int j = b.begin; j < b.end; ++j)
      for (int i = a.begin; i < a.end; ++i) {
        const double reach = s.near_radius * (L.radii(i) + L.radii(j));
        near += (i == j || (x.row(i) - x.row(j)).squaredNorm() <= reach * reach) ? 1 : 0;
      }
  }
  // Two H-matrices (A and S) of complex doubles, the near-field matrix and its LU factors.
  return 2 * 16 * (dense + low) + 16 * near * (1 + kEstimatedFill);
}

CompressedLayout make_compressed_layout(const Geometry& g, const CompressionSettings& s) {
  CompressedLayout L;
  const Mesh& solved = g.solved;
  L.tree = build_cluster_tree(solved.centroids, solved.radii, s.leaf_size);
  std::vector<MirrorImage> mirrors;
  for (const Image& im : g.images) mirrors.push_back({im.flip_y, im.flip_x});
  L.partition = partition_blocks(L.tree, mirrors, s.eta);
  const int n = solved.panel_count();
  L.centroids.resize(n, 3);
  L.normals.resize(n, 3);
  L.radii.resize(n);
  std::vector<char> on_surface(static_cast<std::size_t>(n), 0);
  for (int i : g.surface_lid) on_surface[static_cast<std::size_t>(i)] = 1;
  L.surface_lid.resize(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    const int i = L.tree.order[static_cast<std::size_t>(t)];
    L.centroids.row(t) = solved.centroids.row(i);
    L.normals.row(t) = solved.normals.row(i);
    L.radii(t) = solved.radii(i);
    L.surface_lid[static_cast<std::size_t>(t)] = on_surface[static_cast<std::size_t>(i)];
  }
  for (const Mesh& m : g.image_meshes) L.images.push_back(subset(m, L.tree.order));
  return L;
}

Solution solve_classes_compressed(const Geometry& g, const SolverSettings& s, const CompressedLayout& L,
                                  const green::GreenFunction& green, green::Kind kind, double omega,
                                  const Eigen::MatrixXcd& V, FrequencyResult& r) {
  const int m = g.classes(), nh = g.solved_hull, ns = g.solved.panel_count();
  const double K = omega * omega / s.g;
  const CompressionSettings& cs = s.compression;
  HMatrixSettings hs{cs.tolerance, cs.eta, cs.leaf_size};
  GmresSettings gs{cs.gmres_tolerance, cs.gmres_restart, cs.gmres_max_iterations};
  const auto cancelled = [&s] { return cancel_requested(s); };
  Solution sol;
  sol.columns.resize(static_cast<std::size_t>(m));
  sol.sigma.resize(static_cast<std::size_t>(m));
  std::vector<Eigen::MatrixXcd> phi(static_cast<std::size_t>(m));
  r.method = "H-matrix (ACA, tolerance " + std::to_string(cs.tolerance) + ") + GMRES with UMFPACK near-field LU";
  for (int p = 0; p < m; ++p) {
    const auto q = static_cast<std::size_t>(p);
    Eigen::MatrixXcd B = class_rhs(g, p, V, sol.columns[q]);
    if (B.cols() == 0) continue;
    auto t0 = Clock::now();
    if (s.progress) s.progress("assembly", p, m);
    const std::vector<HMatrix> H = build_hmatrices(
        L.tree, L.partition,
        [&](int r0, int r1, int c0, int c1, std::vector<Eigen::MatrixXcd>& out) {
          class_block(L, g, green, kind, K, p, r0, r1, c0, c1, out);
        },
        2, hs, cancelled);
    check_cancel(s);
    r.assembly_seconds += seconds_since(t0);
    r.operator_bytes += H[0].bytes() + H[1].bytes();
    t0 = Clock::now();
    if (s.progress) s.progress("factorisation", p, m);
    SparseLu lu;
    lu.factorise(near_field(H[0], L.centroids, L.radii, cs.near_radius));
    r.operator_bytes += lu.bytes();
    r.factorisation_seconds += seconds_since(t0);
    t0 = Clock::now();
    if (s.progress) s.progress("solve", p, m);
    Eigen::MatrixXcd Bt(ns, B.cols()), X;
    for (int t = 0; t < ns; ++t) Bt.row(t) = B.row(L.tree.order[static_cast<std::size_t>(t)]);
    const GmresReport rep = gmres([&](const Eigen::MatrixXcd& x, Eigen::MatrixXcd& y) { H[0].multiply(x, y); },
                                  [&](Eigen::MatrixXcd& x) { lu.solve(x); }, Bt, X, gs, cancelled);
    check_cancel(s);
    r.iterations = std::max(r.iterations, rep.iterations);
    r.residual = std::max(r.residual, rep.residual);
    if (!rep.converged)
      throw Error("GMRES did not converge: relative residual " + std::to_string(rep.residual) + " after " +
                  std::to_string(rep.iterations) + " iterations (tolerance " + std::to_string(gs.tolerance) + ")");
    Eigen::MatrixXcd Pt;
    H[1].multiply(X, Pt);
    phi[q].resize(nh, B.cols());
    for (int t = 0; t < ns; ++t) {
      const int i = L.tree.order[static_cast<std::size_t>(t)];
      B.row(i) = X.row(t);
      if (i < nh) phi[q].row(i) = Pt.row(t);
    }
    sol.sigma[q] = std::move(B);
    r.solve_seconds += seconds_since(t0);
  }
  sol.phi = to_full_hull(g, sol.columns, phi, static_cast<int>(V.cols()));
  return sol;
}

}  // namespace seabem::solver::detail
