// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// A direct solve of a compressed matrix: the H-LU of hmat-oss (Debian libhmat-oss-dev;
/// OperatorKind::HierarchicalLu, docs/solver.md). The library clusters the panels itself (median
/// bisection, leaves of leaf_size, boxes covering the panels' vertices), assembles the matrix from
/// a block generator by ACA+ to the tolerance, factorises it in place (LU with H-arithmetic
/// truncated to the tolerance) and solves any number of right-hand sides. Its free edition runs on
/// one thread (it turns OpenMP off inside its calls, the generator's included).
#include <Eigen/Core>
#include <complex>
#include <functional>
#include <memory>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem::solver {

class HierarchicalLu {
 public:
  /// out = rows [r0, r1) x columns [c0, c1) of the matrix, positions in order() (out sized).
  using Generator = std::function<void(int r0, int r1, int c0, int c1, Eigen::MatrixXcd& out)>;

  /// The cluster tree over `panels` (their vertices bound the clusters).
  HierarchicalLu(const Mesh& panels, double tolerance, double eta, int leaf_size);
  ~HierarchicalLu();
  HierarchicalLu(const HierarchicalLu&) = delete;
  HierarchicalLu& operator=(const HierarchicalLu&) = delete;

  /// order()[position] = panel: the library's order, in which the generator is asked for blocks.
  const std::vector<int>& order() const { return order_; }
  /// Assembles the matrix; throws seabem::Error when the library or the generator fails.
  void assemble(const Generator& generator);
  /// y = A x (panels in their own order), between assemble and factorise.
  Eigen::MatrixXcd multiply(const Eigen::MatrixXcd& x) const;
  /// The LU in place of the matrix.
  void factorise();
  /// assemble, then factorise.
  void factorise(const Generator& generator) {
    assemble(generator);
    factorise();
  }
  /// x = A^-1 b for every column of b (panels in their own order), in place.
  void solve(Eigen::MatrixXcd& b) const;
  /// The matrix's, then the factors' memory (bytes).
  double bytes() const;

 private:
  struct Library;
  std::unique_ptr<Library> lib_;
  std::vector<int> order_;
  double tolerance_, eta_;
  bool factorised_ = false;
};

}  // namespace seabem::solver
