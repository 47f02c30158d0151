// SPDX-License-Identifier: GPL-3.0-or-later
// H-matrices: cluster tree, block partition, ACA with SVD recompression, matrix-vector products
// (seabem/solver/hmatrix.hpp, docs/solver.md).
#include "seabem/solver/hmatrix.hpp"

#include <omp.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "seabem/error.hpp"

namespace seabem::solver {
namespace {

Eigen::AlignedBox3d panel_box(const Points& c, const Eigen::VectorXd& radii, const std::vector<int>& idx, int b,
                              int e) {
  Eigen::AlignedBox3d box;
  for (int k = b; k < e; ++k) {
    const int i = idx[static_cast<std::size_t>(k)];
    const Eigen::Vector3d p = c.row(i).transpose();
    box.extend(p - Eigen::Vector3d::Constant(radii(i)));
    box.extend(p + Eigen::Vector3d::Constant(radii(i)));
  }
  return box;
}

int build_node(ClusterTree& t, const Points& c, const Eigen::VectorXd& radii, int b, int e, int leaf_size) {
  const int id = static_cast<int>(t.nodes.size());
  t.nodes.push_back({b, e, panel_box(c, radii, t.order, b, e), -1, -1});
  if (e - b <= leaf_size) return id;
  Eigen::AlignedBox3d centres;
  for (int k = b; k < e; ++k) centres.extend(Eigen::Vector3d(c.row(t.order[static_cast<std::size_t>(k)]).transpose()));
  int axis = 0;
  centres.diagonal().maxCoeff(&axis);
  const int mid = b + (e - b) / 2;
  auto first = t.order.begin() + b;
  std::nth_element(first, t.order.begin() + mid, t.order.begin() + e,
                   [&](int i, int j) { return c(i, axis) < c(j, axis) || (c(i, axis) == c(j, axis) && i < j); });
  const int left = build_node(t, c, radii, b, mid, leaf_size);
  const int right = build_node(t, c, radii, mid, e, leaf_size);
  t.nodes[static_cast<std::size_t>(id)].left = left;
  t.nodes[static_cast<std::size_t>(id)].right = right;
  return id;
}

Eigen::AlignedBox3d mirrored(const Eigen::AlignedBox3d& b, const MirrorImage& m) {
  Eigen::AlignedBox3d out = b;
  if (m.flip_y) {
    out.min().y() = -b.max().y();
    out.max().y() = -b.min().y();
  }
  if (m.flip_x) {
    out.min().x() = -b.max().x();
    out.max().x() = -b.min().x();
  }
  return out;
}

void partition(const ClusterTree& t, const std::vector<MirrorImage>& images, double eta, int r, int s,
               BlockPartition& out) {
  const auto& a = t.nodes[static_cast<std::size_t>(r)];
  const auto& b = t.nodes[static_cast<std::size_t>(s)];
  double dist = std::numeric_limits<double>::infinity();
  for (const MirrorImage& m : images) dist = std::min(dist, a.box.exteriorDistance(mirrored(b.box, m)));
  if (dist > 0 && std::min(a.diameter(), b.diameter()) <= eta * dist) {
    out.leaves.push_back({r, s, true});
  } else if (a.leaf() && b.leaf()) {
    out.leaves.push_back({r, s, false});
  } else if (a.leaf()) {
    partition(t, images, eta, r, b.left, out);
    partition(t, images, eta, r, b.right, out);
  } else if (b.leaf()) {
    partition(t, images, eta, a.left, s, out);
    partition(t, images, eta, a.right, s, out);
  } else {
    for (int x : {a.left, a.right})
      for (int y : {b.left, b.right}) partition(t, images, eta, x, y, out);
  }
}

/// U V^T truncated to the relative Frobenius tolerance (thin QR of both factors, SVD of the core).
void recompress(Eigen::MatrixXcd& U, Eigen::MatrixXcd& V, double tol) {
  const Eigen::Index k = U.cols();
  if (k <= 1) return;
  Eigen::HouseholderQR<Eigen::MatrixXcd> qu(U), qv(V);
  const Eigen::MatrixXcd Ru = qu.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  const Eigen::MatrixXcd Rv = qv.matrixQR().topRows(k).triangularView<Eigen::Upper>();
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(Ru * Rv.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double total = sv.squaredNorm();
  Eigen::Index r = k;
  double tail = 0;
  while (r > 1 && tail + sv(r - 1) * sv(r - 1) <= tol * tol * total) {
    --r;
    tail += sv(r) * sv(r);
  }
  const Eigen::MatrixXcd Qu = qu.householderQ() * Eigen::MatrixXcd::Identity(U.rows(), k);
  const Eigen::MatrixXcd Qv = qv.householderQ() * Eigen::MatrixXcd::Identity(V.rows(), k);
  U = Qu * (svd.matrixU().leftCols(r) * sv.head(r).asDiagonal());
  V = Qv * svd.matrixV().leftCols(r).conjugate();
}

/// Cross approximation of matrix k of block [r0, r0 + m) x [c0, c0 + n) with partial pivoting;
/// false when the rank would reach max_rank (the caller stores the block dense).
bool aca(const BlockGenerator& gen, int count, int k, int r0, int m, int c0, int n, double tol, int max_rank,
         Eigen::MatrixXcd& U, Eigen::MatrixXcd& V) {
  std::vector<Eigen::MatrixXcd> row(static_cast<std::size_t>(count)), col(static_cast<std::size_t>(count));
  for (auto& x : row) x.resize(1, n);
  for (auto& x : col) x.resize(m, 1);
  std::vector<Eigen::VectorXcd> us, vs;
  std::vector<char> used(static_cast<std::size_t>(m), 0);
  double norm2 = 0;
  int i = 0, zero_rows = 0;
  while (static_cast<int>(us.size()) < max_rank) {
    used[static_cast<std::size_t>(i)] = 1;
    gen(r0 + i, r0 + i + 1, c0, c0 + n, k, row);
    Eigen::VectorXcd v = row[static_cast<std::size_t>(k)].row(0).transpose();
    for (std::size_t l = 0; l < us.size(); ++l) v -= us[l](i) * vs[l];
    Eigen::Index j = 0;
    const double pivot = v.cwiseAbs().maxCoeff(&j);
    if (!(pivot > 1e-14 * std::sqrt(norm2 / (static_cast<double>(m) * n)) && pivot > 1e-300)) {
      // A zero residual row: try another unused row (a few times) before taking the block as done.
      if (++zero_rows > 3) break;
      auto next = std::find(used.begin(), used.end(), 0);
      if (next == used.end()) break;
      i = static_cast<int>(next - used.begin());
      continue;
    }
    v /= v(j);
    gen(r0, r0 + m, c0 + static_cast<int>(j), c0 + static_cast<int>(j) + 1, k, col);
    Eigen::VectorXcd u = col[static_cast<std::size_t>(k)].col(0);
    for (std::size_t l = 0; l < us.size(); ++l) u -= vs[l](j) * us[l];
    double cross = 0;
    for (std::size_t l = 0; l < us.size(); ++l) cross += (us[l].dot(u) * vs[l].dot(v)).real();
    const double step = u.norm() * v.norm();
    norm2 += 2 * cross + step * step;
    us.push_back(std::move(u));
    vs.push_back(std::move(v));
    if (step <= tol * std::sqrt(norm2)) break;
    double best = -1;
    for (int a = 0; a < m; ++a)
      if (!used[static_cast<std::size_t>(a)] && std::abs(us.back()(a)) > best) best = std::abs(us.back()(a)), i = a;
    if (best < 0) break;
  }
  if (static_cast<int>(us.size()) >= max_rank) return false;
  const auto rank = static_cast<Eigen::Index>(us.size());
  U.resize(m, rank);
  V.resize(n, rank);
  for (Eigen::Index l = 0; l < rank; ++l) {
    U.col(l) = us[static_cast<std::size_t>(l)];
    V.col(l) = vs[static_cast<std::size_t>(l)];
  }
  return true;
}

}  // namespace

ClusterTree build_cluster_tree(const Points& centroids, const Eigen::VectorXd& radii, int leaf_size) {
  SEABEM_REQUIRE(centroids.rows() > 0 && radii.size() == centroids.rows(), "cluster tree: no points");
  ClusterTree t;
  t.order.resize(static_cast<std::size_t>(centroids.rows()));
  std::iota(t.order.begin(), t.order.end(), 0);
  build_node(t, centroids, radii, 0, static_cast<int>(centroids.rows()), std::max(2, leaf_size));
  return t;
}

BlockPartition partition_blocks(const ClusterTree& tree, const std::vector<MirrorImage>& images, double eta) {
  BlockPartition out;
  const std::vector<MirrorImage> identity{MirrorImage{}};
  partition(tree, images.empty() ? identity : images, eta, 0, 0, out);
  return out;
}

std::vector<HMatrix> build_hmatrices(const ClusterTree& tree, const BlockPartition& partition,
                                     const BlockGenerator& generator, int count, const HMatrixSettings& settings,
                                     const std::function<bool()>& cancelled, const std::vector<char>& owned) {
  const auto nl = static_cast<long>(partition.leaves.size());
  SEABEM_REQUIRE(owned.empty() || owned.size() == partition.leaves.size(), "build_hmatrices: one owner flag per leaf");
  const auto uc = static_cast<std::size_t>(count);
  // Per leaf and matrix: a dense block, or a low-rank one (U non-empty).
  std::vector<std::vector<HMatrix::Dense>> dense(uc, std::vector<HMatrix::Dense>(static_cast<std::size_t>(nl)));
  std::vector<std::vector<HMatrix::LowRank>> low(uc, std::vector<HMatrix::LowRank>(static_cast<std::size_t>(nl)));
  std::string failure;
  bool stop = false;
#pragma omp parallel for schedule(dynamic, 1)
  for (long l = 0; l < nl; ++l) {
    if (stop || (!owned.empty() && !owned[static_cast<std::size_t>(l)])) continue;
    try {
      if (cancelled && cancelled()) {
        stop = true;
        continue;
      }
      const auto& leaf = partition.leaves[static_cast<std::size_t>(l)];
      const auto& a = tree.nodes[static_cast<std::size_t>(leaf.row)];
      const auto& b = tree.nodes[static_cast<std::size_t>(leaf.col)];
      const int m = a.end - a.begin, n = b.end - b.begin;
      std::vector<int> fallback;
      for (int k = 0; k < count; ++k) {
        auto& lr = low[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)];
        if (!leaf.admissible || !aca(generator, count, k, a.begin, m, b.begin, n, settings.tolerance,
                                     std::max(1, std::min(m, n) / 2), lr.U, lr.V)) {
          fallback.push_back(k);
          continue;
        }
        recompress(lr.U, lr.V, settings.tolerance);
        lr.r0 = a.begin;
        lr.c0 = b.begin;
        lr.leaf = static_cast<int>(l);
      }
      if (fallback.empty()) continue;
      std::vector<Eigen::MatrixXcd> out(uc, Eigen::MatrixXcd(m, n));
      generator(a.begin, a.end, b.begin, b.end, fallback.size() == 1 ? fallback.front() : -1, out);
      for (int k : fallback) {
        low[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)] = {};
        dense[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)] = {
            a.begin, b.begin, std::move(out[static_cast<std::size_t>(k)]), static_cast<int>(l)};
      }
    } catch (const std::exception& e) {
#pragma omp critical(seabem_hmatrix_failure)
      failure = e.what();
      stop = true;
    }
  }
  if (!failure.empty()) throw Error(failure);
  std::vector<HMatrix> out(uc);
  for (std::size_t k = 0; k < uc; ++k) {
    out[k].size = tree.nodes[0].end;
    for (long l = 0; l < nl; ++l) {
      auto& d = dense[k][static_cast<std::size_t>(l)];
      auto& lr = low[k][static_cast<std::size_t>(l)];
      if (d.M.size()) out[k].dense.push_back(std::move(d));
      if (lr.U.size()) out[k].low_rank.push_back(std::move(lr));
    }
  }
  return out;
}

std::vector<int> leaf_owners(const ClusterTree& tree, const BlockPartition& partition, int ranks) {
  constexpr double kTypicalRank = 12;
  const std::size_t nl = partition.leaves.size();
  std::vector<double> cost(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    const auto& leaf = partition.leaves[l];
    const double m =
        tree.nodes[static_cast<std::size_t>(leaf.row)].end - tree.nodes[static_cast<std::size_t>(leaf.row)].begin;
    const double n =
        tree.nodes[static_cast<std::size_t>(leaf.col)].end - tree.nodes[static_cast<std::size_t>(leaf.col)].begin;
    cost[l] = leaf.admissible ? (m + n) * kTypicalRank : m * n;
  }
  std::vector<std::size_t> by_cost(nl);
  std::iota(by_cost.begin(), by_cost.end(), std::size_t{0});
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  std::vector<double> load(static_cast<std::size_t>(std::max(1, ranks)), 0.0);
  std::vector<int> owner(nl, 0);
  for (std::size_t l : by_cost) {
    const auto least = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    owner[l] = static_cast<int>(least);
    load[least] += cost[l];
  }
  return owner;
}

void HMatrix::multiply(const Eigen::MatrixXcd& x, Eigen::MatrixXcd& y) const {
  SEABEM_REQUIRE(x.rows() == size, "HMatrix::multiply: x has the wrong number of rows");
  const int threads = omp_get_max_threads();
  std::vector<Eigen::MatrixXcd> part(static_cast<std::size_t>(threads));
  const long nd = static_cast<long>(dense.size()), total = nd + static_cast<long>(low_rank.size());
#pragma omp parallel num_threads(threads)
  {
    auto& yp = part[static_cast<std::size_t>(omp_get_thread_num())];
    yp = Eigen::MatrixXcd::Zero(size, x.cols());
#pragma omp for schedule(static, 1)
    for (long b = 0; b < total; ++b) {
      if (b < nd) {
        const Dense& d = dense[static_cast<std::size_t>(b)];
        yp.middleRows(d.r0, d.M.rows()).noalias() += d.M * x.middleRows(d.c0, d.M.cols());
      } else {
        const LowRank& l = low_rank[static_cast<std::size_t>(b - nd)];
        const Eigen::MatrixXcd t = l.V.transpose() * x.middleRows(l.c0, l.V.rows());
        yp.middleRows(l.r0, l.U.rows()).noalias() += l.U * t;
      }
    }
  }
  y = part[0];
  for (std::size_t t = 1; t < part.size(); ++t) y += part[t];
}

double HMatrix::bytes() const {
  double entries = 0;
  for (const Dense& d : dense) entries += static_cast<double>(d.M.size());
  for (const LowRank& l : low_rank) entries += static_cast<double>(l.U.size() + l.V.size());
  return 16.0 * entries;
}

int HMatrix::max_rank() const {
  int r = 0;
  for (const LowRank& l : low_rank) r = std::max(r, static_cast<int>(l.U.cols()));
  return r;
}

}  // namespace seabem::solver

namespace seabem::solver {

HMatrix combine(const std::vector<const HMatrix*>& parts, const std::vector<double>& weights, int leaves,
                double tolerance) {
  SEABEM_REQUIRE(!parts.empty() && parts.size() == weights.size(), "combine: one weight per part");
  const auto nl = static_cast<std::size_t>(leaves);
  // Per leaf: the dense blocks and the low-rank blocks of every part.
  std::vector<std::vector<std::pair<const HMatrix::Dense*, double>>> dense(nl);
  std::vector<std::vector<std::pair<const HMatrix::LowRank*, double>>> low(nl);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (const auto& d : parts[i]->dense) dense[static_cast<std::size_t>(d.leaf)].emplace_back(&d, weights[i]);
    for (const auto& l : parts[i]->low_rank) low[static_cast<std::size_t>(l.leaf)].emplace_back(&l, weights[i]);
  }
  std::vector<HMatrix::Dense> d_out(nl);
  std::vector<HMatrix::LowRank> l_out(nl);
#pragma omp parallel for schedule(dynamic, 4)
  for (long l = 0; l < leaves; ++l) {
    const auto& ds = dense[static_cast<std::size_t>(l)];
    const auto& ls = low[static_cast<std::size_t>(l)];
    if (!ds.empty()) {
      HMatrix::Dense& d = d_out[static_cast<std::size_t>(l)];
      d = {ds.front().first->r0, ds.front().first->c0, ds.front().second * ds.front().first->M, static_cast<int>(l)};
      for (std::size_t i = 1; i < ds.size(); ++i) d.M += ds[i].second * ds[i].first->M;
      for (const auto& [b, w] : ls) d.M.noalias() += (w * b->U) * b->V.transpose();
    } else if (!ls.empty()) {
      Eigen::Index rank = 0;
      for (const auto& [b, w] : ls) rank += b->U.cols();
      HMatrix::LowRank& r = l_out[static_cast<std::size_t>(l)];
      r = {ls.front().first->r0, ls.front().first->c0, Eigen::MatrixXcd(ls.front().first->U.rows(), rank),
           Eigen::MatrixXcd(ls.front().first->V.rows(), rank), static_cast<int>(l)};
      Eigen::Index at = 0;
      for (const auto& [b, w] : ls) {
        r.U.middleCols(at, b->U.cols()) = w * b->U;
        r.V.middleCols(at, b->V.cols()) = b->V;
        at += b->U.cols();
      }
      if (tolerance > 0) recompress(r.U, r.V, tolerance);
    }
  }
  HMatrix out;
  out.size = parts.front()->size;
  for (auto& d : d_out)
    if (d.M.size()) out.dense.push_back(std::move(d));
  for (auto& r : l_out)
    if (r.U.size()) out.low_rank.push_back(std::move(r));
  return out;
}

Eigen::SparseMatrix<cplx, Eigen::ColMajor, int> near_field(const HMatrix& H, const Points& x,
                                                           const Eigen::VectorXd& radii, double near_radius) {
  std::vector<Eigen::Triplet<cplx, int>> entries;
  for (const HMatrix::Dense& d : H.dense)
    for (Eigen::Index j = 0; j < d.M.cols(); ++j) {
      const int cj = d.c0 + static_cast<int>(j);
      for (Eigen::Index i = 0; i < d.M.rows(); ++i) {
        const int ri = d.r0 + static_cast<int>(i);
        const double reach = near_radius * (radii(ri) + radii(cj));
        if (ri == cj || (x.row(ri) - x.row(cj)).squaredNorm() <= reach * reach) entries.emplace_back(ri, cj, d.M(i, j));
      }
    }
  Eigen::SparseMatrix<cplx, Eigen::ColMajor, int> M(H.size, H.size);
  M.setFromTriplets(entries.begin(), entries.end());
  return M;
}

}  // namespace seabem::solver
