// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// One frequency solved by all the MPI ranks of a job (OperatorKind::Distributed; docs/cluster.md):
/// every rank builds the same cluster tree and block partition and then only its share of the
/// leaves (leaf_owners), so that the influence operators' memory and Green function evaluations
/// are divided among the ranks; PETSc's GMRES (KSPGMRES, right preconditioning) solves with a
/// matrix-free operator (MATSHELL: the local leaves' product summed over the ranks), preconditioned
/// by the near-field matrix (MATMPIAIJ, each rank adding its leaves' entries) factorised by MUMPS,
/// PETSc's distributed sparse LU. Without mpirun the job is this process alone (PETSc starts MPI).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <vector>

#include "seabem/solver/hmatrix.hpp"
#include "seabem/solver/iterative.hpp"

namespace seabem::solver {

/// This process's rank and the job's number of ranks (0 and 1 when MPI is not initialised).
int distributed_rank();
int distributed_size();

/// Starts PETSc (and MPI when nothing started it: a job of this process alone); idempotent. Every
/// rank calls it before the ranks' shares are decided (Solver's constructor does).
void start_distributed();

/// Ends PETSc (before MPI_Finalize; no-op when it was never started). A job that started MPI
/// itself calls it before finalising MPI; otherwise it runs at exit.
void finalise_distributed();

/// Sums `values` over the ranks, in place, the same on every rank (no-op on one rank).
void sum_over_ranks(Eigen::MatrixXcd& values);
/// The largest of `value` over the ranks.
double max_over_ranks(double value);
/// Whether `flag` is set on any rank (collective).
bool any_rank(bool flag);

struct DistributedReport : GmresReport {
  double preconditioner_bytes = 0;  ///< this rank's share of the MUMPS factors
};

/// Solves A X = B on every rank together: A = the sum over the ranks of `local` (each rank's leaves,
/// tree order), B the same on every rank (N x columns), near_local this rank's entries of the
/// near-field matrix (N x N, tree order; summed over the ranks into the preconditioner). X is the
/// whole solution on every rank. Throws seabem::Error when PETSc or MUMPS fails; returns
/// converged = false when GMRES does not reach the tolerance (the same on every rank) or when
/// `cancelled` (asked on every rank each iteration) turns true on any rank.
DistributedReport distributed_gmres(const HMatrix& local,
                                    const Eigen::SparseMatrix<cplx, Eigen::ColMajor, int>& near_local,
                                    const Eigen::MatrixXcd& B, Eigen::MatrixXcd& X, const GmresSettings& settings,
                                    const std::function<bool()>& cancelled = {});

}  // namespace seabem::solver
