// SPDX-License-Identifier: GPL-3.0-or-later
// One frequency over the MPI ranks with PETSc (seabem/solver/distributed.hpp): a MATSHELL whose
// product is the local H-matrix leaves' partial product summed over the ranks (MPI_Reduce_scatter
// into each rank's rows), KSPGMRES with right preconditioning (so that the tolerance applies to the
// true residual), and PCLU by MUMPS on the near-field MATMPIAIJ matrix.
#include "seabem/solver/distributed.hpp"

#include <mpi.h>
#include <petscksp.h>

#include <cstdlib>
#include <string>

#include "seabem/error.hpp"

#if !defined(PETSC_USE_COMPLEX)
#error "seabem needs PETSc built with complex scalars (Debian: libpetsc-complex-dev)"
#endif
static_assert(sizeof(PetscScalar) == sizeof(seabem::solver::cplx), "PETSc's complex scalar is not a complex double");

namespace seabem::solver {
namespace {

void check(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw Error(std::string("distributed solve (PETSc): ") + what + " failed: " + (text ? text : "error") + " (code " +
              std::to_string(static_cast<int>(code)) + ")");
}

bool mpi_running() {
  int init = 0, fin = 0;
  MPI_Initialized(&init);
  MPI_Finalized(&fin);
  return init && !fin;
}

}  // namespace

void start_distributed() {
  PetscBool done = PETSC_FALSE;
  PetscInitialized(&done);
  if (done) return;
  // Errors come back as codes turned into seabem::Error; seabem keeps its own signal handling.
  check(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr), "options");
  check(PetscInitializeNoArguments(), "PetscInitialize");
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  std::atexit(finalise_distributed);
}

namespace {

/// [begin, end) of rank r's rows when n rows are split as PETSc does (PETSC_DECIDE).
std::vector<int> row_counts(int n, int ranks) {
  std::vector<int> counts(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r) counts[static_cast<std::size_t>(r)] = n / ranks + (r < n % ranks ? 1 : 0);
  return counts;
}

struct ShellContext {
  const HMatrix* local = nullptr;
  VecScatter to_all = nullptr;
  Vec everywhere = nullptr;  // the whole x on every rank
  std::vector<int> counts;   // rows per rank
  Eigen::MatrixXcd x, y;
};

/// The whole of the distributed vector x on this rank, into out (N x 1).
PetscErrorCode gather(ShellContext& c, Vec x, Eigen::MatrixXcd& out) {
  PetscCall(VecScatterBegin(c.to_all, x, c.everywhere, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(c.to_all, x, c.everywhere, INSERT_VALUES, SCATTER_FORWARD));
  const PetscScalar* xa = nullptr;
  PetscCall(VecGetArrayRead(c.everywhere, &xa));
  out = Eigen::Map<const Eigen::VectorXcd>(reinterpret_cast<const cplx*>(xa), c.local->size);
  PetscCall(VecRestoreArrayRead(c.everywhere, &xa));
  return 0;
}

PetscErrorCode shell_multiply(Mat A, Vec x, Vec y) {
  ShellContext* c = nullptr;
  PetscCall(MatShellGetContext(A, &c));
  PetscCall(gather(*c, x, c->x));
  try {
    c->local->multiply(c->x, c->y);
  } catch (const std::exception&) {
    return PETSC_ERR_LIB;
  }
  PetscScalar* ya = nullptr;
  PetscCall(VecGetArray(y, &ya));
  PetscCallMPI(MPI_Reduce_scatter(c->y.data(), ya, c->counts.data(), MPI_C_DOUBLE_COMPLEX, MPI_SUM, PETSC_COMM_WORLD));
  PetscCall(VecRestoreArray(y, &ya));
  return 0;
}

/// The convergence test's state: PETSc's default test's context (owned) and the cancel query.
struct StopContext {
  void* standard = nullptr;
  const std::function<bool()>* cancelled = nullptr;
  bool stopped = false;
  StopContext() = default;
  StopContext(const StopContext&) = delete;
  StopContext& operator=(const StopContext&) = delete;
  ~StopContext() {
    if (standard) KSPConvergedDefaultDestroy(standard);
  }
};

PetscErrorCode converged_or_cancelled(KSP ksp, PetscInt it, PetscReal rnorm, KSPConvergedReason* reason, void* ctx) {
  auto* c = static_cast<StopContext*>(ctx);
  PetscCall(KSPConvergedDefault(ksp, it, rnorm, reason, c->standard));
  const int mine = (*c->cancelled && (*c->cancelled)()) ? 1 : 0;
  int any = 0;
  PetscCallMPI(MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, PETSC_COMM_WORLD));
  if (any) {
    c->stopped = true;
    *reason = KSP_DIVERGED_ITS;
  }
  return 0;
}

/// The near-field preconditioner matrix: this rank's entries added into the ranks' rows.
Mat near_matrix(const Eigen::SparseMatrix<cplx, Eigen::ColMajor, int>& near, const std::vector<int>& counts, int rank) {
  const int n = static_cast<int>(near.rows());
  std::vector<int> first(counts.size() + 1, 0);
  for (std::size_t r = 0; r < counts.size(); ++r) first[r + 1] = first[r] + counts[r];
  std::vector<int> owner(static_cast<std::size_t>(n));
  for (std::size_t r = 0; r < counts.size(); ++r)
    for (int i = first[r]; i < first[r + 1]; ++i) owner[static_cast<std::size_t>(i)] = static_cast<int>(r);
  // Per row: entries in the owner's diagonal block and outside it, summed over the ranks.
  std::vector<int> diag(static_cast<std::size_t>(n), 0), off(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j)
    for (Eigen::SparseMatrix<cplx, Eigen::ColMajor, int>::InnerIterator it(near, j); it; ++it) {
      const auto i = static_cast<std::size_t>(it.row());
      (owner[i] == owner[static_cast<std::size_t>(j)] ? diag : off)[i] += 1;
    }
  const int mine = counts[static_cast<std::size_t>(rank)];
  std::vector<int> d(static_cast<std::size_t>(mine)), o(static_cast<std::size_t>(mine));
  MPI_Reduce_scatter(diag.data(), d.data(), counts.data(), MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
  MPI_Reduce_scatter(off.data(), o.data(), counts.data(), MPI_INT, MPI_SUM, PETSC_COMM_WORLD);
  for (int i = 0; i < mine; ++i) {
    d[static_cast<std::size_t>(i)] = std::min(d[static_cast<std::size_t>(i)], mine);
    o[static_cast<std::size_t>(i)] = std::min(o[static_cast<std::size_t>(i)], n - mine);
  }
  Mat P = nullptr;
  check(MatCreateAIJ(PETSC_COMM_WORLD, mine, mine, n, n, 0, d.data(), 0, o.data(), &P), "MatCreateAIJ");
  check(MatSetOption(P, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE), "MatSetOption");
  for (int j = 0; j < n; ++j) {
    const int start = near.outerIndexPtr()[j], count = near.outerIndexPtr()[j + 1] - start;
    if (count == 0) continue;
    check(MatSetValues(P, count, near.innerIndexPtr() + start, 1, &j,
                       reinterpret_cast<const PetscScalar*>(near.valuePtr() + start), ADD_VALUES),
          "MatSetValues");
  }
  check(MatAssemblyBegin(P, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(P, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  return P;
}

/// PETSc objects of one solve, destroyed on every path.
struct Objects {
  Mat A = nullptr, P = nullptr;
  Vec b = nullptr, x = nullptr, r = nullptr;
  KSP ksp = nullptr;
  ShellContext shell;
  ~Objects() {
    KSPDestroy(&ksp);
    VecDestroy(&b);
    VecDestroy(&x);
    VecDestroy(&r);
    MatDestroy(&A);
    MatDestroy(&P);
    VecScatterDestroy(&shell.to_all);
    VecDestroy(&shell.everywhere);
  }
};

void configure(KSP ksp, const GmresSettings& s, StopContext& stop) {
  check(KSPSetType(ksp, KSPGMRES), "KSPSetType");
  check(KSPGMRESSetRestart(ksp, s.restart), "KSPGMRESSetRestart");
  check(KSPSetPCSide(ksp, PC_RIGHT), "KSPSetPCSide");
  check(KSPSetTolerances(ksp, s.tolerance, 0.0, PETSC_DEFAULT, s.max_iterations), "KSPSetTolerances");
  check(KSPConvergedDefaultCreate(&stop.standard), "KSPConvergedDefaultCreate");
  check(KSPSetConvergenceTest(ksp, converged_or_cancelled, &stop, nullptr), "KSPSetConvergenceTest");
  PC pc = nullptr;
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, PCLU), "PCSetType");
  check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType (MUMPS)");
}

/// Rows [first, first + count) of column c of B into v.
void set_local(Vec v, const Eigen::MatrixXcd& B, Eigen::Index c, int first, int count) {
  PetscScalar* a = nullptr;
  check(VecGetArray(v, &a), "VecGetArray");
  for (int i = 0; i < count; ++i) a[i] = B(first + i, c);
  check(VecRestoreArray(v, &a), "VecRestoreArray");
}

}  // namespace

int distributed_rank() {
  int r = 0;
  if (mpi_running()) MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int distributed_size() {
  int n = 1;
  if (mpi_running()) MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void finalise_distributed() {
  PetscBool init = PETSC_FALSE, fin = PETSC_FALSE;
  PetscInitialized(&init);
  PetscFinalized(&fin);
  if (init && !fin && mpi_running()) PetscFinalize();
}

void sum_over_ranks(Eigen::MatrixXcd& values) {
  if (distributed_size() == 1) return;
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_C_DOUBLE_COMPLEX, MPI_SUM,
                MPI_COMM_WORLD);
}

double max_over_ranks(double value) {
  if (distributed_size() == 1) return value;
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return value;
}

bool any_rank(bool flag) {
  if (distributed_size() == 1) return flag;
  int mine = flag ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return any != 0;
}

DistributedReport distributed_gmres(const HMatrix& local,
                                    const Eigen::SparseMatrix<cplx, Eigen::ColMajor, int>& near_local,
                                    const Eigen::MatrixXcd& B, Eigen::MatrixXcd& X, const GmresSettings& settings,
                                    const std::function<bool()>& cancelled) {
  start_distributed();
  const int n = local.size, ranks = distributed_size(), rank = distributed_rank();
  SEABEM_REQUIRE(B.rows() == n && near_local.rows() == n, "distributed solve: sizes differ");
  Objects o;
  o.shell.local = &local;
  o.shell.counts = row_counts(n, ranks);
  int first = 0;
  for (int r = 0; r < rank; ++r) first += o.shell.counts[static_cast<std::size_t>(r)];
  const int mine = o.shell.counts[static_cast<std::size_t>(rank)];
  check(VecCreateMPI(PETSC_COMM_WORLD, mine, n, &o.b), "VecCreateMPI");
  check(VecDuplicate(o.b, &o.x), "VecDuplicate");
  check(VecDuplicate(o.b, &o.r), "VecDuplicate");
  check(VecScatterCreateToAll(o.x, &o.shell.to_all, &o.shell.everywhere), "VecScatterCreateToAll");
  check(MatCreateShell(PETSC_COMM_WORLD, mine, mine, n, n, &o.shell, &o.A), "MatCreateShell");
  check(MatShellSetOperation(o.A, MATOP_MULT, reinterpret_cast<void (*)(void)>(shell_multiply)),
        "MatShellSetOperation");
  o.P = near_matrix(near_local, o.shell.counts, rank);
  check(KSPCreate(PETSC_COMM_WORLD, &o.ksp), "KSPCreate");
  check(KSPSetOperators(o.ksp, o.A, o.P), "KSPSetOperators");
  StopContext stop;
  stop.cancelled = &cancelled;
  configure(o.ksp, settings, stop);
  check(KSPSetUp(o.ksp), "the near-field LU (MUMPS)");
  DistributedReport report;
  {
    PC pc = nullptr;
    Mat F = nullptr;
    PetscInt mb = 0;
    if (KSPGetPC(o.ksp, &pc) == 0 && PCFactorGetMatrix(pc, &F) == 0 && MatMumpsGetInfo(F, 16, &mb) == 0)
      report.preconditioner_bytes = 1024.0 * 1024.0 * static_cast<double>(mb);  // INFO(16): MB on this rank
  }
  X = Eigen::MatrixXcd::Zero(n, B.cols());
  report.converged = true;
  for (Eigen::Index c = 0; c < B.cols() && !stop.stopped; ++c) {
    const double bnorm = B.col(c).norm();
    if (bnorm == 0) continue;
    set_local(o.b, B, c, first, mine);
    check(KSPSolve(o.ksp, o.b, o.x), "KSPSolve");
    PetscInt its = 0;
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    check(KSPGetIterationNumber(o.ksp, &its), "KSPGetIterationNumber");
    check(KSPGetConvergedReason(o.ksp, &reason), "KSPGetConvergedReason");
    // The true residual ||b - A x|| / ||b||.
    check(MatMult(o.A, o.x, o.r), "MatMult");
    check(VecAYPX(o.r, -1.0, o.b), "VecAYPX");
    PetscReal rn = 0;
    check(VecNorm(o.r, NORM_2, &rn), "VecNorm");
    report.iterations = std::max(report.iterations, static_cast<int>(its));
    report.residual = std::max(report.residual, static_cast<double>(rn) / bnorm);
    if (reason < 0 || stop.stopped) report.converged = false;
    Eigen::MatrixXcd x;
    check(gather(o.shell, o.x, x), "gathering the solution");
    X.col(c) = x.col(0);
  }
  return report;
}

}  // namespace seabem::solver
