// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/solver/linear_solver.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cstddef>
#include <climits>
#include <limits>
#include <memory>
#include <vector>

#include "seabem/error.hpp"

extern "C" {
// LAPACK (Fortran ABI, 32-bit integers as in Debian's OpenBLAS).
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv, int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a, const int* lda,
             const int* ipiv, std::complex<double>* b, const int* ldb, int* info, std::size_t trans_len);
void cgetrf_(const int* m, const int* n, std::complex<float>* a, const int* lda, int* ipiv, int* info);
void cgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<float>* a, const int* lda,
             const int* ipiv, std::complex<float>* b, const int* ldb, int* info, std::size_t trans_len);
void zlaswp_(const int* n, std::complex<double>* a, const int* lda, const int* k1, const int* k2, const int* ipiv,
             const int* incx);
void claswp_(const int* n, std::complex<float>* a, const int* lda, const int* k1, const int* k2, const int* ipiv,
             const int* incx);
void ztrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda, std::complex<double>* b,
            const int* ldb, std::size_t, std::size_t, std::size_t, std::size_t);
void ctrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m, const int* n,
            const std::complex<float>* alpha, const std::complex<float>* a, const int* lda, std::complex<float>* b,
            const int* ldb, std::size_t, std::size_t, std::size_t, std::size_t);
void cgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<float>* alpha, const std::complex<float>* a, const int* lda,
            const std::complex<float>* b, const int* ldb, const std::complex<float>* beta, std::complex<float>* c,
            const int* ldc, std::size_t la, std::size_t lb);
void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta, std::complex<double>* c,
            const int* ldc, std::size_t la, std::size_t lb);
}

namespace seabem::solver {
namespace {

/// LAPACK's routines for one scalar type.
template <class T>
struct Lapack;
template <>
struct Lapack<std::complex<double>> {
  using T = std::complex<double>;
  static void getrf(int m, int n, T* a, int lda, int* ipiv, int* info) { zgetrf_(&m, &n, a, &lda, ipiv, info); }
  static void laswp(int n, T* a, int lda, int k1, int k2, const int* ipiv) {
    const int one = 1;
    zlaswp_(&n, a, &lda, &k1, &k2, ipiv, &one);
  }
  static void trsm_lower_unit(int m, int n, const T* a, int lda, T* b, int ldb) {
    const T one(1);
    ztrsm_("L", "L", "N", "U", &m, &n, &one, a, &lda, b, &ldb, 1, 1, 1, 1);
  }
  static void gemm_minus(int m, int n, int k, const T* a, int lda, const T* b, int ldb, T* c, int ldc) {
    const T one(1), minus_one(-1);
    zgemm_("N", "N", &m, &n, &k, &minus_one, a, &lda, b, &ldb, &one, c, &ldc, 1, 1);
  }
};
template <>
struct Lapack<std::complex<float>> {
  using T = std::complex<float>;
  static void getrf(int m, int n, T* a, int lda, int* ipiv, int* info) { cgetrf_(&m, &n, a, &lda, ipiv, info); }
  static void laswp(int n, T* a, int lda, int k1, int k2, const int* ipiv) {
    const int one = 1;
    claswp_(&n, a, &lda, &k1, &k2, ipiv, &one);
  }
  static void trsm_lower_unit(int m, int n, const T* a, int lda, T* b, int ldb) {
    const T one(1);
    ctrsm_("L", "L", "N", "U", &m, &n, &one, a, &lda, b, &ldb, 1, 1, 1, 1);
  }
  static void gemm_minus(int m, int n, int k, const T* a, int lda, const T* b, int ldb, T* c, int ldc) {
    const T one(1), minus_one(-1);
    cgemm_("N", "N", &m, &n, &k, &minus_one, a, &lda, b, &ldb, &one, c, &ldc, 1, 1);
  }
};

/// Below this order the whole matrix is one getrf call (a fraction of a second).
constexpr int kBlockedFrom = 1024;
/// Panel width, and the work of one chunk of the trailing update (real flops, about 8 n kPanel
/// columns): one cancellation check after each chunk, about 0.5-1 s apart on two cores at any n
/// (chunks of at least 1024 columns keep gemm efficient; at n = 3840 the LU is 5 % slower than one
/// getrf call, bench/RESULTS.md).
constexpr int kPanel = 768;
constexpr double kChunkFlops = 6e10;

/// LU with partial pivoting of the n x n column-major a, as getrf (the same pivots, 1-based, and
/// info), factorised right-looking in column panels: panel getrf, row interchanges on the other
/// columns, U12 by trsm, the trailing update by gemm in column chunks (Golub & Van Loan,
/// algorithm 3.4.2). After each chunk `stop()` is asked; when true it returns -1 (incomplete).
template <class T, class Stop>
int blocked_getrf(int n, T* a, int* ipiv, const Stop& stop) {
  using L = Lapack<T>;
  int info = 0;
  if (n < kBlockedFrom) {
    L::getrf(n, n, a, n, ipiv, &info);
    return info;
  }
  auto at = [&](int row, int col) { return a + row + static_cast<std::ptrdiff_t>(col) * n; };
  const int chunk = static_cast<int>(std::clamp(kChunkFlops / (8.0 * n * kPanel), 1024.0, double(n)));
  for (int j = 0; j < n; j += kPanel) {
    const int jb = std::min(kPanel, n - j), rest = n - j - jb;
    int panel_info = 0;
    L::getrf(n - j, jb, at(j, j), n, ipiv + j, &panel_info);
    if (panel_info > 0 && info == 0) info = panel_info + j;
    for (int i = j; i < j + jb; ++i) ipiv[i] += j;
    if (j > 0) L::laswp(j, a, n, j + 1, j + jb, ipiv);
    if (rest == 0) break;
    L::laswp(rest, at(0, j + jb), n, j + 1, j + jb, ipiv);
    L::trsm_lower_unit(jb, rest, at(j, j), n, at(j, j + jb), n);
    for (int c = j + jb; c < n; c += chunk) {
      L::gemm_minus(rest, std::min(chunk, n - c), jb, at(j + jb, j), n, at(j, c), n, at(j + jb, c), n);
      if (stop()) return -1;
    }
  }
  return info;
}

class LapackLu final : public LinearSolver {
 public:
  void factorise(Eigen::MatrixXcd&& matrix) override {
    SEABEM_REQUIRE(matrix.rows() == matrix.cols(), "LU of a non-square matrix");
    SEABEM_REQUIRE(matrix.rows() < INT_MAX, "matrix too large for 32-bit LAPACK");
    lu_ = std::move(matrix);
    const int n = static_cast<int>(lu_.rows());
    pivots_.assign(static_cast<std::size_t>(n), 0);
    int info = 0;
    if (n > 0) info = blocked_getrf(n, lu_.data(), pivots_.data(), [this] { return cancelled(); });
    if (info < 0) return;  // cancelled: the caller abandons the problem
    if (info != 0)
      throw Error("seabem: zgetrf failed (info = " + std::to_string(info) + "): singular influence matrix");
  }
  void solve(Eigen::MatrixXcd& rhs) const override {
    const int n = static_cast<int>(lu_.rows());
    SEABEM_REQUIRE(rhs.rows() == n, "right-hand side has the wrong number of rows");
    const int m = static_cast<int>(rhs.cols());
    if (n == 0 || m == 0) return;
    int info = 0;
    const char trans = 'N';
    zgetrs_(&trans, &n, &m, lu_.data(), &n, pivots_.data(), rhs.data(), &n, &info, 1);
    if (info != 0) throw Error("seabem: zgetrs failed (info = " + std::to_string(info) + ")");
  }
  Eigen::MatrixXcd release() override {
    pivots_.clear();
    return std::move(lu_);
  }
  std::string name() const override { return "dense LU, LAPACK zgetrf/zgetrs"; }

 private:
  Eigen::MatrixXcd lu_;
  std::vector<int> pivots_;
};

/// Mixed-precision dense LU: the matrix is factorised in single precision (cgetrf, about twice the
/// speed of zgetrf and half its memory traffic) and every solve is refined in double precision
/// against the kept double matrix (residual by zgemm) until the residual is below 1e-12 of the
/// right-hand side (Wilkinson / Moler iterative refinement; Langou et al. 2006). A system too
/// ill-conditioned for single precision to converge (e.g. at an irregular frequency without the
/// lid) falls back to a double-precision factorisation, so the result is always double accurate.
class MixedLu final : public LinearSolver {
 public:
  void factorise(Eigen::MatrixXcd&& matrix) override {
    SEABEM_REQUIRE(matrix.rows() == matrix.cols(), "LU of a non-square matrix");
    SEABEM_REQUIRE(matrix.rows() < INT_MAX, "matrix too large for 32-bit LAPACK");
    a_ = std::move(matrix);
    const int n = static_cast<int>(a_.rows());
    lu_ = a_.cast<std::complex<float>>();
    pivots_.assign(static_cast<std::size_t>(n), 0);
    int info = 0;
    if (n > 0) info = blocked_getrf(n, lu_.data(), pivots_.data(), [this] { return cancelled(); });
    if (info < 0) return;  // cancelled: the caller abandons the problem
    single_ok_ = info == 0;
    if (!single_ok_) fall_back();
  }
  void solve(Eigen::MatrixXcd& rhs) const override {
    const int n = static_cast<int>(a_.rows());
    SEABEM_REQUIRE(rhs.rows() == n, "right-hand side has the wrong number of rows");
    const int m = static_cast<int>(rhs.cols());
    if (n == 0 || m == 0) return;
    if (double_) return double_->solve(rhs);
    const double bnorm = rhs.norm();
    Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(n, m), r = rhs;
    const char trans = 'N';
    const std::complex<double> one(1.0), minus_one(-1.0);
    double previous = std::numeric_limits<double>::infinity();
    for (int it = 0; it < kMaxIterations; ++it) {
      Eigen::MatrixXcf rf = r.cast<std::complex<float>>();
      int info = 0;
      cgetrs_(&trans, &n, &m, lu_.data(), &n, pivots_.data(), rf.data(), &n, &info, 1);
      if (info != 0) break;
      x += rf.cast<std::complex<double>>();
      r = rhs;
      zgemm_("N", "N", &n, &m, &n, &minus_one, a_.data(), &n, x.data(), &n, &one, r.data(), &n, 1, 1);
      const double rel = bnorm > 0 ? r.norm() / bnorm : 0.0;
      if (!(rel == rel)) break;  // NaN
      if (rel < kTolerance) {
        rhs = std::move(x);
        return;
      }
      if (rel > 0.5 * previous) break;  // not converging: single precision is not enough here
      previous = rel;
    }
    // Refinement did not converge: factorise in double precision once and use it from now on.
    fall_back();
    double_->solve(rhs);
  }
  Eigen::MatrixXcd release() override {
    double_.reset();
    return std::move(a_);
  }
  std::string name() const override {
    return double_
               ? "dense LU, LAPACK zgetrf/zgetrs (mixed precision fell back to double)"
               : "dense LU, mixed precision: LAPACK cgetrf + double-precision iterative refinement (zgemm) to 1e-12";
  }

 private:
  static constexpr int kMaxIterations = 8;
  static constexpr double kTolerance = 1e-12;
  void fall_back() const {  // const: the fallback is a cache of the same operator
    lu_.resize(0, 0);
    auto d = std::make_unique<LapackLu>();
    d->factorise(Eigen::MatrixXcd(a_));
    double_ = std::move(d);
  }
  Eigen::MatrixXcd a_;
  mutable Eigen::MatrixXcf lu_;
  std::vector<int> pivots_;
  bool single_ok_ = false;
  mutable std::unique_ptr<LapackLu> double_;
};

class EigenLu final : public LinearSolver {
 public:
  void factorise(Eigen::MatrixXcd&& matrix) override {
    SEABEM_REQUIRE(matrix.rows() == matrix.cols(), "LU of a non-square matrix");
    lu_.compute(matrix);
    matrix.resize(0, 0);
    if (lu_.rows() > 0 && !(std::abs(lu_.determinant()) >= 0))
      throw Error("seabem: Eigen LU produced a non-finite factorisation");
  }
  void solve(Eigen::MatrixXcd& rhs) const override {
    SEABEM_REQUIRE(rhs.rows() == lu_.rows(), "right-hand side has the wrong number of rows");
    if (rhs.size() == 0) return;
    rhs = lu_.solve(rhs).eval();
  }
  std::string name() const override { return "dense LU, Eigen PartialPivLU"; }

 private:
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind) {
  switch (kind) {
    case LinearSolverKind::LapackLu:
      return std::make_unique<LapackLu>();
    case LinearSolverKind::EigenLu:
      return std::make_unique<EigenLu>();
    case LinearSolverKind::MixedLu:
      return std::make_unique<MixedLu>();
  }
  throw Error("seabem: unknown linear solver kind");
}

}  // namespace seabem::solver
