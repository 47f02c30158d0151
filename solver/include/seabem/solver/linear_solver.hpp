// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Linear solvers for the boundary-integral system (CONTRIBUTING.md: storage, Green function and linear
/// solver are separate axes). A LinearSolver owns one factorisation of a square complex matrix and
/// solves it against a block of right-hand sides in place. Dense LU through LAPACK zgetrf/zgetrs
/// (OpenBLAS) is the default; Eigen's own PartialPivLU is kept for comparison (bench/).
#include <Eigen/Core>
#include <atomic>
#include <complex>
#include <memory>
#include <string>

namespace seabem::solver {

using cplx = std::complex<double>;

enum class LinearSolverKind {
  LapackLu,  ///< zgetrf/zgetrs (OpenBLAS), in place: the matrix storage is taken over
  EigenLu,   ///< Eigen::PartialPivLU (single-threaded reference)
  /// cgetrf in single precision + iterative refinement in double to a 1e-12 residual (falls back
  /// to zgetrf when refinement does not converge): about 1.6-1.9x faster than LapackLu for large N,
  /// same double-precision result (tests/solver_*: identical coefficients to 1e-10).
  MixedLu,
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Takes the N x N matrix (moved in: no copy) and factorises it. Throws seabem::Error when the
  /// matrix is exactly singular.
  virtual void factorise(Eigen::MatrixXcd&& matrix) = 0;
  /// Solves in place: rhs is N x m on entry, the solution on exit.
  virtual void solve(Eigen::MatrixXcd& rhs) const = 0;
  /// Gives back the storage of the matrix taken by factorise() (contents undefined; empty when the
  /// method keeps none), so that the caller can assemble the next matrix into it without a new
  /// allocation. The solver is empty afterwards.
  virtual Eigen::MatrixXcd release() { return {}; }
  /// Method, for logs and output headers.
  virtual std::string name() const = 0;
  /// Cooperative cancellation of a factorisation in progress (SolverSettings::cancel): the LAPACK
  /// solvers factorise a large matrix in column blocks and stop between them once the flag is
  /// true, leaving the factorisation unusable (the caller then abandons the problem).
  void set_cancel(const std::atomic<bool>* flag) { cancel_ = flag; }

 protected:
  bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }

 private:
  const std::atomic<bool>* cancel_ = nullptr;
};

std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind);

}  // namespace seabem::solver
