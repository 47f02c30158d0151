// SPDX-License-Identifier: GPL-3.0-or-later
// The compressed solve of every parity class (docs/solver.md, "Compressed operators"): each mirror
// image's influence (-D_k / (4 pi), with the jump on image 0's diagonal, and -S_k / (4 pi)) as an
// H-matrix on one cluster tree of the solved panels, so that every Green function evaluation serves
// all classes; per class the system matrix A_p = sum_k chi_p(k) (...)_k combined block by block,
// its near field (panel pairs within a few radii) factorised by UMFPACK as the preconditioner of a
// block GMRES over the class's right-hand sides, and phi = sum_k chi_p(k) (-S_k / (4 pi)) sigma_p.
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <numbers>

#include "seabem/error.hpp"
#include "seabem/solver/distributed.hpp"
#include "seabem/solver/hierarchical_lu.hpp"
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
constexpr double kEstimatedHluCopies = 1.5;
/// The H-LU's solution is accepted when its residual with the in-house operator is below this.
constexpr double kDirectResidual = 1e-4;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Block b (tree order) of image k's influence into out[2k] = -D_k / (4 pi) (the lid rows as
/// solve_classes makes them, the jump c on image 0's diagonal) and out[2k + 1] = -S_k / (4 pi), for
/// every image or (only >= 0) the image of matrix `only`.
void image_blocks(const CompressedLayout& L, const Geometry& g, const green::GreenFunction& green, green::Kind kind,
                  double K, const green::Block& b, int only, std::vector<Eigen::MatrixXcd>& out) {
  const int rows = b.row_end - b.row_begin, cols = b.col_end - b.col_begin;
  green::MatrixXcdR S(rows, cols), D(rows, cols);
  for (int k = 0; k < g.classes(); ++k) {
    if (only >= 0 && only / 2 != k) continue;
    green.influence({&L.centroids, &L.normals}, L.images[static_cast<std::size_t>(k)], b, S, D);
    for (int i = 0; i < rows; ++i) {
      const int t = b.row_begin + i;
      if (kind == green::Kind::Wave && L.surface_lid[static_cast<std::size_t>(t)]) D.row(i) = (-K) * S.row(i);
      if (kind != green::Kind::Wave && L.tree.order[static_cast<std::size_t>(t)] >= g.solved_hull) D.row(i).setZero();
    }
    if (kind != green::Kind::Wave)
      for (int j = 0; j < cols; ++j)
        if (L.tree.order[static_cast<std::size_t>(b.col_begin + j)] >= g.solved_hull) D.col(j).setZero();
    Eigen::MatrixXcd& A = out[static_cast<std::size_t>(2 * k)];
    A = (-1.0 / (4.0 * pi)) * D;
    out[static_cast<std::size_t>(2 * k + 1)] = (-1.0 / (4.0 * pi)) * S;
    if (k != 0) continue;
    for (int t = std::max(b.row_begin, b.col_begin); t < std::min(b.row_end, b.col_end); ++t)
      A(t - b.row_begin, t - b.col_begin) += g.jump(L.tree.order[static_cast<std::size_t>(t)]);
  }
}

/// sum_k chi_p(k) H[2k + part] x (part 0: the system matrix, 1: the single layer), tree order;
/// collective: H holds this rank's leaves, the partial products are summed over the ranks.
Eigen::MatrixXcd class_product(const Geometry& g, const std::vector<HMatrix>& H, int p, int part,
                               const Eigen::MatrixXcd& x, bool collective) {
  Eigen::MatrixXcd y = Eigen::MatrixXcd::Zero(x.rows(), x.cols()), t;
  for (int k = 0; k < g.classes(); ++k) {
    H[static_cast<std::size_t>(2 * k + part)].multiply(x, t);
    y += character(g.images[static_cast<std::size_t>(p)], g.images[static_cast<std::size_t>(k)]) * t;
  }
  if (collective) sum_over_ranks(y);
  return y;
}

/// The owned-leaf flags of this rank (empty: every leaf, not collective).
std::vector<char> owned_leaves(const CompressedLayout& L, bool collective) {
  if (!collective) return {};
  std::vector<char> mine(L.owner.size());
  const int rank = distributed_rank();
  for (std::size_t l = 0; l < mine.size(); ++l) mine[l] = L.owner[l] == rank ? 1 : 0;
  return mine;
}

/// Collective: throws Cancelled on every rank when any rank was interrupted.
void check_cancel_everywhere(const SolverSettings& s, bool collective) {
  if (!collective) return check_cancel(s);
  if (any_rank(cancel_requested(s))) throw Cancelled();
}

/// Rows of a per-panel array into tree order, and back (hull rows only).
Eigen::MatrixXcd to_tree(const CompressedLayout& L, const Eigen::MatrixXcd& a) {
  Eigen::MatrixXcd t(a.rows(), a.cols());
  for (Eigen::Index k = 0; k < a.rows(); ++k) t.row(k) = a.row(L.tree.order[static_cast<std::size_t>(k)]);
  return t;
}
Eigen::MatrixXcd hull_rows(const CompressedLayout& L, const Eigen::MatrixXcd& t, int nh) {
  Eigen::MatrixXcd a(nh, t.cols());
  for (Eigen::Index k = 0; k < t.rows(); ++k)
    if (const int i = L.tree.order[static_cast<std::size_t>(k)]; i < nh) a.row(i) = t.row(k);
  return a;
}

/// The panels' rows back from tree order.
Eigen::MatrixXcd from_tree(const CompressedLayout& L, const Eigen::MatrixXcd& t) {
  Eigen::MatrixXcd a(t.rows(), t.cols());
  for (Eigen::Index k = 0; k < t.rows(); ++k) a.row(L.tree.order[static_cast<std::size_t>(k)]) = t.row(k);
  return a;
}

/// Entries of class p's system matrix, positions in `order`'s panel order, into out (sized).
using ClassBlock =
    std::function<void(const CompressedLayout& order, int p, const green::Block& b, Eigen::MatrixXcd& out)>;

/// What the class solves of one frequency share.
struct FrequencyOperators {
  const Geometry& g;
  const SolverSettings& s;
  const CompressedLayout& L;
  const std::vector<HMatrix>& H;  ///< per image k: H[2k] system part, H[2k + 1] single layer
  ClassBlock class_block;         ///< for the H-LU, which assembles its own matrix
  bool collective = false;        ///< over the MPI ranks, H holding this rank's leaves
};

/// GMRES on this process alone, preconditioned by the UMFPACK LU of A's near field.
GmresReport solve_local(const FrequencyOperators& f, const HMatrix& A, const HMatrix& combined,
                        const Eigen::MatrixXcd& B, Eigen::MatrixXcd& X, const GmresSettings& gs, FrequencyResult& r) {
  const SolverSettings& s = f.s;
  auto t0 = Clock::now();
  SparseLu lu;
  lu.factorise(near_field(A, f.L.centroids, f.L.radii, s.compression.near_radius));
  r.operator_bytes = std::max(r.operator_bytes, combined.bytes() + lu.bytes());
  r.factorisation_seconds += seconds_since(t0);
  t0 = Clock::now();
  const GmresReport rep =
      gmres([&](const Eigen::MatrixXcd& x, Eigen::MatrixXcd& y) { A.multiply(x, y); },
            [&](Eigen::MatrixXcd& x) { lu.solve(x); }, B, X, gs, [&s] { return cancel_requested(s); });
  r.solve_seconds += seconds_since(t0);
  return rep;
}

/// The same over the MPI ranks: PETSc's GMRES on the ranks' leaves, MUMPS's LU of the near field.
GmresReport solve_collective(const FrequencyOperators& f, const HMatrix& A, const HMatrix& combined,
                             const Eigen::MatrixXcd& B, Eigen::MatrixXcd& X, const GmresSettings& gs,
                             FrequencyResult& r) {
  const SolverSettings& s = f.s;
  const auto t0 = Clock::now();
  const DistributedReport d = distributed_gmres(A, near_field(A, f.L.centroids, f.L.radii, s.compression.near_radius),
                                                B, X, gs, [&s] { return cancel_requested(s); });
  r.operator_bytes = std::max(r.operator_bytes, max_over_ranks(combined.bytes() + d.preconditioner_bytes));
  r.solve_seconds += seconds_since(t0);  // MUMPS factorises inside the solve (KSPSetUp)
  return d;
}

/// The H-LU of class p's matrix (hmat-oss, its own cluster tree and assembly), then the true
/// residual with the in-house operator A; iterations 0.
GmresReport solve_direct(const FrequencyOperators& f, int p, const HMatrix& A, const HMatrix& combined,
                         const Eigen::MatrixXcd& B, Eigen::MatrixXcd& X, FrequencyResult& r) {
  const CompressionSettings& cs = f.s.compression;
  auto t0 = Clock::now();
  HierarchicalLu lu(f.g.solved, cs.tolerance, cs.eta, cs.leaf_size);
  const CompressedLayout order = permuted_layout(f.g, lu.order());
  lu.factorise([&](int r0, int r1, int c0, int c1, Eigen::MatrixXcd& out) {
    f.class_block(order, p, {r0, r1, c0, c1}, out);
  });
  check_cancel(f.s);
  r.operator_bytes = std::max(r.operator_bytes, combined.bytes() + lu.bytes());
  r.factorisation_seconds += seconds_since(t0);
  t0 = Clock::now();
  Eigen::MatrixXcd panels = from_tree(f.L, B);
  lu.solve(panels);
  X = to_tree(f.L, panels);
  Eigen::MatrixXcd AX;
  A.multiply(X, AX);
  GmresReport rep;
  for (Eigen::Index c = 0; c < B.cols(); ++c)
    if (const double bn = B.col(c).norm(); bn > 0)
      rep.residual = std::max(rep.residual, (B.col(c) - AX.col(c)).norm() / bn);
  rep.converged = rep.residual <= kDirectResidual;
  r.solve_seconds += seconds_since(t0);
  return rep;
}

/// Source strengths of class p (tree order) from its right-hand sides B (tree order): GMRES on the
/// combined system matrix preconditioned by the LU of its near field (on this process or over the
/// MPI ranks), or the H-LU (OperatorKind::HierarchicalLu).
Eigen::MatrixXcd solve_class(const FrequencyOperators& f, int p, const Eigen::MatrixXcd& B, FrequencyResult& r) {
  const Geometry& g = f.g;
  const CompressionSettings& cs = f.s.compression;
  if (f.s.progress) f.s.progress("solve", p, g.classes());
  std::vector<const HMatrix*> parts;
  std::vector<double> weights;
  for (int k = 0; k < g.classes(); ++k) {
    parts.push_back(&f.H[static_cast<std::size_t>(2 * k)]);
    weights.push_back(character(g.images[static_cast<std::size_t>(p)], g.images[static_cast<std::size_t>(k)]));
  }
  const HMatrix combined =
      g.classes() > 1 ? combine(parts, weights, static_cast<int>(f.L.partition.leaves.size()), 0.0) : HMatrix{};
  const HMatrix& A = g.classes() > 1 ? combined : f.H[0];
  const GmresSettings gs{cs.gmres_tolerance, cs.gmres_restart, cs.gmres_max_iterations};
  Eigen::MatrixXcd X;
  const bool direct = f.s.operator_kind == OperatorKind::HierarchicalLu && !f.collective;
  const GmresReport rep = direct         ? solve_direct(f, p, A, combined, B, X, r)
                          : f.collective ? solve_collective(f, A, combined, B, X, gs, r)
                                         : solve_local(f, A, combined, B, X, gs, r);
  check_cancel_everywhere(f.s, f.collective);
  r.iterations = std::max(r.iterations, rep.iterations);
  r.residual = std::max(r.residual, rep.residual);
  if (direct && !rep.converged)
    throw Error("H-LU (hmat-oss): relative residual " + std::to_string(rep.residual) + " above " +
                std::to_string(kDirectResidual) + "; try a smaller tolerance (SOLV HLU 1e-8) or SOLV DENSE");
  if (!rep.converged)
    throw Error("GMRES did not converge: relative residual " + std::to_string(rep.residual) + " after " +
                std::to_string(rep.iterations) + " iterations (tolerance " + std::to_string(gs.tolerance) +
                "); near an irregular frequency the lid helps (ILID ON), or solve this mesh directly (SOLV HLU, "
                "or SOLV DENSE)");
  return X;
}

std::string method_name(const SolverSettings& s, bool collective) {
  const std::string h = "H-matrix (ACA, tolerance " + std::to_string(s.compression.tolerance) + ") + ";
  if (collective)
    return h + "PETSc GMRES with MUMPS near-field LU over " + std::to_string(distributed_size()) + " MPI ranks";
  if (s.operator_kind == OperatorKind::HierarchicalLu) return h + "H-LU (hmat-oss)";
  return h + "GMRES with UMFPACK near-field LU";
}

}  // namespace

double compressed_bytes_estimate(const CompressedLayout& L, const CompressionSettings& s, int classes, bool direct) {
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
  // Two H-matrices (-D / (4 pi) and -S / (4 pi)) per image, a class's combined system matrix (with
  // symmetry), the near-field matrix and its LU factors; complex doubles. The H-LU instead: the
  // library's copy of the class matrix with its LU fill, about 1.5 more (measured on the hemisphere).
  const double matrices = 2.0 * classes + (classes > 1 ? 1 : 0);
  if (direct) return (matrices + kEstimatedHluCopies) * 16 * (dense + low);
  return matrices * 16 * (dense + low) + 16 * near * (1 + kEstimatedFill);
}

CompressedLayout permuted_layout(const Geometry& g, const std::vector<int>& order) {
  CompressedLayout L;
  L.tree.order = order;
  const Mesh& solved = g.solved;
  const int n = solved.panel_count();
  L.centroids.resize(n, 3);
  L.normals.resize(n, 3);
  L.radii.resize(n);
  std::vector<char> on_surface(static_cast<std::size_t>(n), 0);
  for (int i : g.surface_lid) on_surface[static_cast<std::size_t>(i)] = 1;
  L.surface_lid.resize(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    const int i = order[static_cast<std::size_t>(t)];
    L.centroids.row(t) = solved.centroids.row(i);
    L.normals.row(t) = solved.normals.row(i);
    L.radii(t) = solved.radii(i);
    L.surface_lid[static_cast<std::size_t>(t)] = on_surface[static_cast<std::size_t>(i)];
  }
  for (const Mesh& m : g.image_meshes) L.images.push_back(subset(m, order));
  return L;
}

CompressedLayout make_compressed_layout(const Geometry& g, const CompressionSettings& s) {
  ClusterTree tree = build_cluster_tree(g.solved.centroids, g.solved.radii, s.leaf_size);
  CompressedLayout L = permuted_layout(g, tree.order);
  L.tree = std::move(tree);
  std::vector<MirrorImage> mirrors;
  for (const Image& im : g.images) mirrors.push_back({im.flip_y, im.flip_x});
  L.partition = partition_blocks(L.tree, mirrors, s.eta);
  return L;
}

Solution solve_classes_compressed(const Geometry& g, const SolverSettings& s, const CompressedLayout& L,
                                  const green::GreenFunction& green, green::Kind kind, double omega,
                                  const Eigen::MatrixXcd& V, FrequencyResult& r, bool collective) {
  const int m = g.classes(), nh = g.solved_hull;
  const double K = omega * omega / s.g;
  const CompressionSettings& cs = s.compression;
  r.method = method_name(s, collective);
  auto t0 = Clock::now();
  if (s.progress) s.progress("assembly", 0, 1);
  const std::vector<HMatrix> H = build_hmatrices(
      L.tree, L.partition,
      [&](int r0, int r1, int c0, int c1, int only, std::vector<Eigen::MatrixXcd>& out) {
        image_blocks(L, g, green, kind, K, {r0, r1, c0, c1}, only, out);
      },
      2 * m, {cs.tolerance, cs.eta, cs.leaf_size}, [&s] { return cancel_requested(s); }, owned_leaves(L, collective));
  check_cancel_everywhere(s, collective);
  r.assembly_seconds += seconds_since(t0);
  double images = 0;
  for (const HMatrix& h : H) images += h.bytes();
  if (collective) images = max_over_ranks(images);
  const FrequencyOperators operators{
      g,
      s,
      L,
      H,
      [&](const CompressedLayout& order, int p, const green::Block& b, Eigen::MatrixXcd& out) {
        std::vector<Eigen::MatrixXcd> parts(static_cast<std::size_t>(2 * m), Eigen::MatrixXcd(out.rows(), out.cols()));
        image_blocks(order, g, green, kind, K, b, -1, parts);
        out.setZero();
        for (int k = 0; k < m; ++k)
          out += character(g.images[static_cast<std::size_t>(p)], g.images[static_cast<std::size_t>(k)]) *
                 parts[static_cast<std::size_t>(2 * k)];
      },
      collective};
  Solution sol;
  sol.columns.resize(static_cast<std::size_t>(m));
  sol.sigma.resize(static_cast<std::size_t>(m));
  std::vector<Eigen::MatrixXcd> phi(static_cast<std::size_t>(m));
  for (int p = 0; p < m; ++p) {
    const auto q = static_cast<std::size_t>(p);
    const Eigen::MatrixXcd B = class_rhs(g, p, V, sol.columns[q]);
    if (B.cols() == 0) continue;
    const Eigen::MatrixXcd X = solve_class(operators, p, to_tree(L, B), r);
    t0 = Clock::now();
    phi[q] = hull_rows(L, class_product(g, H, p, 1, X, collective), nh);
    sol.sigma[q] = from_tree(L, X);
    r.solve_seconds += seconds_since(t0);
  }
  r.operator_bytes += images;
  sol.phi = to_full_hull(g, sol.columns, phi, static_cast<int>(V.cols()));
  return sol;
}

std::vector<Eigen::MatrixXcd> directional_derivative_compressed(
    const Geometry& g, const SolverSettings& s, const CompressedLayout& L, const green::GreenFunction& green,
    const Points& directions, const std::vector<Eigen::MatrixXcd>& sigma, bool collective) {
  const int m = g.classes(), ns = g.solved.panel_count(), nh = g.solved_hull;
  Points d(ns, 3);  // tree order
  Eigen::VectorXd jump(ns);
  for (int t = 0; t < ns; ++t) {
    const int i = L.tree.order[static_cast<std::size_t>(t)];
    d.row(t) = directions.row(i);
    jump(t) = i < nh ? 0.5 * directions.row(i).dot(g.solved.normals.row(i)) : 0.0;
  }
  // Per image: -(1/(4 pi)) d_i . grad int G (and the jump on image 0's diagonal); S unused.
  const std::vector<HMatrix> H = build_hmatrices(
      L.tree, L.partition,
      [&](int r0, int r1, int c0, int c1, int only, std::vector<Eigen::MatrixXcd>& out) {
        const green::Block b{r0, r1, c0, c1};
        green::MatrixXcdR S(r1 - r0, c1 - c0), D(r1 - r0, c1 - c0);
        for (int k = 0; k < m; ++k) {
          if (only >= 0 && only / 2 != k) continue;
          green.influence({&L.centroids, &d}, L.images[static_cast<std::size_t>(k)], b, S, D);
          out[static_cast<std::size_t>(2 * k)] = (-1.0 / (4.0 * pi)) * D;
          out[static_cast<std::size_t>(2 * k + 1)].setZero();
          if (k != 0) continue;
          for (int t = std::max(r0, c0); t < std::min(r1, c1); ++t) out[0](t - r0, t - c0) += jump(t);
        }
      },
      2 * m, {s.compression.tolerance, s.compression.eta, s.compression.leaf_size},
      [&s] { return cancel_requested(s); }, owned_leaves(L, collective));
  check_cancel_everywhere(s, collective);
  std::vector<Eigen::MatrixXcd> out(static_cast<std::size_t>(m));
  for (int p = 0; p < m; ++p)
    if (sigma[static_cast<std::size_t>(p)].cols() > 0)
      out[static_cast<std::size_t>(p)] =
          hull_rows(L, class_product(g, H, p, 0, to_tree(L, sigma[static_cast<std::size_t>(p)]), collective), nh);
  return out;
}

}  // namespace seabem::solver::detail
