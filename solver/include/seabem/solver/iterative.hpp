// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Iterative solution of the boundary-integral system with a compressed operator (docs/solver.md):
/// a sparse LU (UMFPACK, SuiteSparse) of the near-field part as the preconditioner, and restarted
/// GMRES (Saad & Schultz 1986) over all the right-hand sides of a class at once (independent Krylov
/// spaces, each matrix-vector product taken for the whole block).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <complex>
#include <functional>

namespace seabem::solver {

using cplx = std::complex<double>;

/// LU of a sparse complex matrix by UMFPACK (fill-reducing ordering, threshold pivoting). Solves
/// are thread-safe and run over the columns of a block in parallel (OpenMP).
class SparseLu {
 public:
  SparseLu() = default;
  ~SparseLu();
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;
  /// Throws seabem::Error when UMFPACK fails or the matrix is singular.
  void factorise(const Eigen::SparseMatrix<cplx, Eigen::ColMajor, int>& matrix);
  /// x = A^-1 b for every column, in place.
  void solve(Eigen::MatrixXcd& b) const;
  /// Memory of the factors (UMFPACK's Numeric object), bytes.
  double bytes() const { return bytes_; }

 private:
  Eigen::SparseMatrix<cplx, Eigen::ColMajor, int> matrix_;
  void* numeric_ = nullptr;
  double bytes_ = 0;
};

struct GmresSettings {
  double tolerance = 1e-8;  ///< relative residual ||b - A x|| / ||b|| of every column
  int restart = 60;
  int max_iterations = 600;  ///< per column, over all restarts
};

struct GmresReport {
  int iterations = 0;   ///< the largest over the columns
  double residual = 0;  ///< the largest true relative residual at the end
  bool converged = false;
};

/// y = Op x for a block of columns.
using BlockOperator = std::function<void(const Eigen::MatrixXcd& x, Eigen::MatrixXcd& y)>;

/// Solves A X = B with right preconditioning, A M^-1 (M X) = B (M^-1 applied in place by
/// `preconditioner`, which may be empty); X is the solution on exit. `cancelled` (may be empty) is
/// asked once per iteration; when true the solve stops and returns converged = false.
GmresReport gmres(const BlockOperator& A, const std::function<void(Eigen::MatrixXcd&)>& preconditioner,
                  const Eigen::MatrixXcd& B, Eigen::MatrixXcd& X, const GmresSettings& settings,
                  const std::function<bool()>& cancelled = {});

}  // namespace seabem::solver
