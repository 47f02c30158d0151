// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Hierarchical (H-) matrices for the boundary-integral operators (docs/solver.md, "Compressed
/// operators"): a cluster tree of the panels (recursive bisection of their centroids' bounding box),
/// a block partition whose admissible blocks (clusters far apart compared with the smaller one) are
/// stored at low rank by adaptive cross approximation (ACA with partial pivoting, Bebendorf 2000)
/// recompressed by SVD to the tolerance, and whose other blocks are dense. Several matrices with the
/// same partition (S and the system matrix of one parity class) are built from one block generator.
///
/// Indices are in tree order throughout: ClusterTree::order maps a tree position to the caller's
/// index. The caller's generator evaluates contiguous ranges of tree positions.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SparseCore>
#include <complex>
#include <functional>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem::solver {

using cplx = std::complex<double>;

struct ClusterTree {
  struct Node {
    int begin = 0, end = 0;   ///< tree positions [begin, end)
    Eigen::AlignedBox3d box;  ///< bounds of the clusters' panels (centroid +- radius)
    int left = -1, right = -1;
    bool leaf() const { return left < 0; }
    double diameter() const { return box.diagonal().norm(); }
  };
  std::vector<Node> nodes;  ///< nodes[0] is the root
  std::vector<int> order;   ///< order[position] = caller's index
};

/// Recursive bisection at the median along the longest side of the centroids' box until a cluster
/// has at most leaf_size points. radii: each panel's extent about its centroid (m).
ClusterTree build_cluster_tree(const Points& centroids, const Eigen::VectorXd& radii, int leaf_size);

/// A mirror image of the sources (flip y: xz plane; flip x: yz plane), for the admissibility of
/// kernels summed over images.
struct MirrorImage {
  bool flip_y = false, flip_x = false;
};

struct HMatrixSettings {
  double tolerance = 1e-6;  ///< relative Frobenius accuracy of each low-rank block
  double eta = 2.0;         ///< admissible when min(diam) <= eta * distance (to every image)
  int leaf_size = 48;
};

/// Leaf blocks of the partition: row and column tree nodes, and whether the block is stored at low
/// rank.
struct BlockPartition {
  struct Leaf {
    int row = 0, col = 0;  ///< ClusterTree node indices
    bool admissible = false;
  };
  std::vector<Leaf> leaves;
};
BlockPartition partition_blocks(const ClusterTree& tree, const std::vector<MirrorImage>& images, double eta);

/// Fills out[k] (rows x cols, already sized) with block [r0, r1) x [c0, c1) of matrix k, tree order:
/// every k when only < 0 (a dense block), else at least out[only] (a row or a column of that matrix
/// for its cross approximation). Called concurrently from OpenMP threads.
using BlockGenerator =
    std::function<void(int r0, int r1, int c0, int c1, int only, std::vector<Eigen::MatrixXcd>& out)>;

class HMatrix {
 public:
  struct Dense {
    int r0 = 0, c0 = 0;
    Eigen::MatrixXcd M;
    int leaf = -1;  ///< index into the BlockPartition's leaves
  };
  struct LowRank {
    int r0 = 0, c0 = 0;
    Eigen::MatrixXcd U, V;  ///< block = U V^T (rows x k, cols x k)
    int leaf = -1;
  };
  int size = 0;
  std::vector<Dense> dense;
  std::vector<LowRank> low_rank;

  /// y = H x (tree order, several columns), OpenMP over the blocks, deterministic for a given
  /// thread count.
  void multiply(const Eigen::MatrixXcd& x, Eigen::MatrixXcd& y) const;
  double bytes() const;
  /// Entries stored over size^2 (1 = as dense).
  double compression() const { return bytes() / (16.0 * size * static_cast<double>(size)); }
  int max_rank() const;
};

/// Builds `count` H-matrices with the partition from the generator (OpenMP over the leaves):
/// dense leaves in one generator call for all matrices, admissible leaves by ACA on each matrix
/// (rows and columns from the generator), recompressed to settings.tolerance. A block whose ACA
/// rank would reach half its smaller side is stored dense instead. `cancelled` (may be empty) is
/// asked between leaves. owned (empty: every leaf) builds only the leaves l with owned[l] != 0: one
/// process's share of an operator distributed over MPI ranks (its products are partial sums).
std::vector<HMatrix> build_hmatrices(const ClusterTree& tree, const BlockPartition& partition,
                                     const BlockGenerator& generator, int count, const HMatrixSettings& settings,
                                     const std::function<bool()>& cancelled = {}, const std::vector<char>& owned = {});

/// Each leaf's owner among `ranks` processes, balancing the work of building and applying them
/// (dense leaves by their entries, admissible ones by (rows + columns) times a typical rank):
/// largest first, to the least loaded rank. The same on every rank (deterministic).
std::vector<int> leaf_owners(const ClusterTree& tree, const BlockPartition& partition, int ranks);

/// sum_i weights[i] parts[i] for H-matrices of one partition (`leaves` leaves): dense where any
/// part is dense, else the low-rank factors side by side, recompressed to the tolerance (0: not
/// recompressed, the rank is the parts' sum: cheaper to form, a little dearer to multiply).
HMatrix combine(const std::vector<const HMatrix*>& parts, const std::vector<double>& weights, int leaves,
                double tolerance);

/// The entries of H's dense blocks between points within near_radius (r_i + r_j) of each other,
/// and the diagonal, as a sparse matrix (tree order; centres and radii in tree order): the matrix
/// whose LU preconditions GMRES (SolverSettings::compression.near_radius).
Eigen::SparseMatrix<cplx, Eigen::ColMajor, int> near_field(const HMatrix& H, const Points& centres,
                                                           const Eigen::VectorXd& radii, double near_radius);

}  // namespace seabem::solver
