// SPDX-License-Identifier: GPL-3.0-or-later
// UMFPACK sparse LU and block restarted GMRES (seabem/solver/iterative.hpp).
#include "seabem/solver/iterative.hpp"

#include <suitesparse/umfpack.h>

#include <cmath>
#include <string>
#include <vector>

#include "seabem/error.hpp"

namespace seabem::solver {

SparseLu::~SparseLu() {
  if (numeric_) umfpack_zi_free_numeric(&numeric_);
}

void SparseLu::factorise(const Eigen::SparseMatrix<cplx, Eigen::ColMajor, int>& matrix) {
  if (numeric_) umfpack_zi_free_numeric(&numeric_);
  matrix_ = matrix;
  matrix_.makeCompressed();
  const int n = static_cast<int>(matrix_.rows());
  SEABEM_REQUIRE(n == matrix_.cols(), "sparse LU: the matrix is not square");
  double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
  umfpack_zi_defaults(control);
  const int* Ap = matrix_.outerIndexPtr();
  const int* Ai = matrix_.innerIndexPtr();
  const auto* Ax = reinterpret_cast<const double*>(matrix_.valuePtr());  // packed complex (Az = null)
  void* symbolic = nullptr;
  int status = umfpack_zi_symbolic(n, n, Ap, Ai, Ax, nullptr, &symbolic, control, info);
  if (status != UMFPACK_OK)
    throw Error("sparse LU (UMFPACK): symbolic analysis failed, status " + std::to_string(status));
  status = umfpack_zi_numeric(Ap, Ai, Ax, nullptr, symbolic, &numeric_, control, info);
  umfpack_zi_free_symbolic(&symbolic);
  if (status != UMFPACK_OK) {
    if (numeric_) umfpack_zi_free_numeric(&numeric_);
    throw Error("sparse LU (UMFPACK): factorisation failed, status " + std::to_string(status) +
                (status == UMFPACK_WARNING_singular_matrix ? " (singular near-field matrix)" : ""));
  }
  bytes_ = info[UMFPACK_NUMERIC_SIZE] * info[UMFPACK_SIZE_OF_UNIT];
}

void SparseLu::solve(Eigen::MatrixXcd& b) const {
  SEABEM_REQUIRE(numeric_ != nullptr, "sparse LU: solve before factorise");
  SEABEM_REQUIRE(b.rows() == matrix_.rows(), "sparse LU: the right-hand side has the wrong size");
  const int* Ap = matrix_.outerIndexPtr();
  const int* Ai = matrix_.innerIndexPtr();
  const auto* Ax = reinterpret_cast<const double*>(matrix_.valuePtr());
  int failed = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : failed)
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    umfpack_zi_defaults(control);
    control[UMFPACK_IRSTEP] = 0;  // a preconditioner: no iterative refinement
    Eigen::VectorXcd x(b.rows());
    const int status =
        umfpack_zi_solve(UMFPACK_A, Ap, Ai, Ax, nullptr, reinterpret_cast<double*>(x.data()), nullptr,
                         reinterpret_cast<const double*>(b.col(c).data()), nullptr, numeric_, control, info);
    if (status != UMFPACK_OK) ++failed;
    b.col(c) = x;
  }
  if (failed) throw Error("sparse LU (UMFPACK): solve failed");
}

namespace {

/// Complex Givens rotation [c s; -conj(s) c] zeroing b below a.
void givens(cplx a, cplx b, double& c, cplx& s) {
  const double aa = std::abs(a), r = std::hypot(aa, std::abs(b));
  if (r == 0) {
    c = 1;
    s = 0;
  } else if (aa == 0) {
    c = 0;
    s = std::conj(b) / r;
  } else {
    c = aa / r;
    s = (a / aa) * std::conj(b) / r;
  }
}

/// One restart cycle for the columns of B (residual R on entry); adds the correction to X. Returns
/// the iterations taken (the most over the columns).
int gmres_cycle(const BlockOperator& A, const std::function<void(Eigen::MatrixXcd&)>& M, const Eigen::MatrixXcd& R,
                const Eigen::VectorXd& target, Eigen::MatrixXcd& X, int restart,
                const std::function<bool()>& cancelled) {
  const Eigen::Index n = R.rows(), nc = R.cols();
  std::vector<Eigen::MatrixXcd> V{R};
  Eigen::VectorXd beta = R.colwise().norm().transpose();
  for (Eigen::Index c = 0; c < nc; ++c) V[0].col(c) /= beta(c) > 0 ? beta(c) : 1.0;
  std::vector<Eigen::MatrixXcd> H(static_cast<std::size_t>(nc), Eigen::MatrixXcd::Zero(restart + 1, restart));
  Eigen::MatrixXcd g = Eigen::MatrixXcd::Zero(restart + 1, nc), sn = Eigen::MatrixXcd::Zero(restart, nc);
  Eigen::MatrixXd cs = Eigen::MatrixXd::Zero(restart, nc);
  g.row(0) = beta.transpose().cast<cplx>();
  std::vector<int> steps(static_cast<std::size_t>(nc), 0);
  std::vector<char> done(static_cast<std::size_t>(nc), 0);
  for (Eigen::Index c = 0; c < nc; ++c) done[static_cast<std::size_t>(c)] = beta(c) <= target(c);
  int j = 0;
  for (; j < restart; ++j) {
    if (std::all_of(done.begin(), done.end(), [](char d) { return d; })) break;
    if (cancelled && cancelled()) break;
    Eigen::MatrixXcd Z = V[static_cast<std::size_t>(j)];
    if (M) M(Z);
    Eigen::MatrixXcd W(n, nc);
    A(Z, W);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const auto uc = static_cast<std::size_t>(c);
      if (done[uc]) {
        W.col(c).setZero();
        continue;
      }
      auto& h = H[uc];
      for (int pass = 0; pass < 2; ++pass)  // classical Gram-Schmidt, twice
        for (int i = 0; i <= j; ++i) {
          const cplx hij = V[static_cast<std::size_t>(i)].col(c).dot(W.col(c));
          h(i, j) += hij;
          W.col(c) -= hij * V[static_cast<std::size_t>(i)].col(c);
        }
      const double hn = W.col(c).norm();
      h(j + 1, j) = hn;
      if (hn > 0) W.col(c) /= hn;
      for (int i = 0; i < j; ++i) {
        const cplx t = cs(i, c) * h(i, j) + sn(i, c) * h(i + 1, j);
        h(i + 1, j) = -std::conj(sn(i, c)) * h(i, j) + cs(i, c) * h(i + 1, j);
        h(i, j) = t;
      }
      givens(h(j, j), h(j + 1, j), cs(j, c), sn(j, c));
      h(j, j) = cs(j, c) * h(j, j) + sn(j, c) * h(j + 1, j);
      h(j + 1, j) = 0;
      g(j + 1, c) = -std::conj(sn(j, c)) * g(j, c);
      g(j, c) = cs(j, c) * g(j, c);
      steps[uc] = j + 1;
      if (std::abs(g(j + 1, c)) <= target(c) || hn == 0) done[uc] = 1;
    }
    V.push_back(std::move(W));
  }
  Eigen::MatrixXcd update = Eigen::MatrixXcd::Zero(n, nc);
  for (Eigen::Index c = 0; c < nc; ++c) {
    const int k = steps[static_cast<std::size_t>(c)];
    if (k == 0) continue;
    const auto& h = H[static_cast<std::size_t>(c)];
    const Eigen::VectorXcd y = h.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.col(c).head(k));
    for (int i = 0; i < k; ++i) update.col(c) += y(i) * V[static_cast<std::size_t>(i)].col(c);
  }
  if (M) M(update);
  X += update;
  return j;
}

}  // namespace

GmresReport gmres(const BlockOperator& A, const std::function<void(Eigen::MatrixXcd&)>& preconditioner,
                  const Eigen::MatrixXcd& B, Eigen::MatrixXcd& X, const GmresSettings& settings,
                  const std::function<bool()>& cancelled) {
  GmresReport report;
  X = Eigen::MatrixXcd::Zero(B.rows(), B.cols());
  const Eigen::VectorXd bnorm = B.colwise().norm().transpose();
  Eigen::MatrixXcd R = B;
  std::vector<Eigen::Index> active;
  for (Eigen::Index c = 0; c < B.cols(); ++c)
    if (bnorm(c) > 0) active.push_back(c);
  while (!active.empty() && report.iterations < settings.max_iterations) {
    if (cancelled && cancelled()) return report;
    const auto na = static_cast<Eigen::Index>(active.size());
    Eigen::MatrixXcd Ra(B.rows(), na), Xa = Eigen::MatrixXcd::Zero(B.rows(), na);
    Eigen::VectorXd target(na);
    for (Eigen::Index a = 0; a < na; ++a) {
      Ra.col(a) = R.col(active[static_cast<std::size_t>(a)]);
      target(a) = settings.tolerance * bnorm(active[static_cast<std::size_t>(a)]);
    }
    const int restart = std::min(settings.restart, settings.max_iterations - report.iterations);
    report.iterations += gmres_cycle(A, preconditioner, Ra, target, Xa, restart, cancelled);
    for (Eigen::Index a = 0; a < na; ++a) X.col(active[static_cast<std::size_t>(a)]) += Xa.col(a);
    // True residuals of every column.
    Eigen::MatrixXcd AX(B.rows(), B.cols());
    A(X, AX);
    R = B - AX;
    active.clear();
    report.residual = 0;
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      if (bnorm(c) == 0) continue;
      const double rel = R.col(c).norm() / bnorm(c);
      report.residual = std::max(report.residual, rel);
      if (rel > settings.tolerance) active.push_back(c);
    }
  }
  report.converged = active.empty();
  return report;
}

}  // namespace seabem::solver
