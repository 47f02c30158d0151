// SPDX-License-Identifier: GPL-3.0-or-later
// Compressed operators (docs/solver.md): the H-matrix against the dense matrix of a
// known kernel, GMRES and the UMFPACK LU against dense LU, and the solver's compressed path against
// its dense path (added mass, damping, excitation) on a hemisphere (with lid, symmetric and not,
// deep and finite depth) and on the 3840-panel catamaran, the agreement following the tolerance;
// hmat-oss's H-LU against dense LU on a kernel and as the solver's direct alternative.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <random>

#include "seabem/mesh/io.hpp"
#include "seabem/solver/hierarchical_lu.hpp"
#include "seabem/solver/hmatrix.hpp"
#include "seabem/solver/iterative.hpp"
#include "seabem/solver/solver.hpp"
#include "solver_test_support.hpp"
#include "support/test_support.hpp"

namespace {

using namespace seabem;
using namespace seabem::solver;
constexpr double pi = std::numbers::pi;

/// Points on a unit sphere (Fibonacci lattice) and the kernel 1/|x_i - x_j| (2 on the diagonal).
struct SphereKernel {
  Points x;
  explicit SphereKernel(int n) : x(n, 3) {
    for (int i = 0; i < n; ++i) {
      const double z = 1 - (2.0 * i + 1) / n, r = std::sqrt(1 - z * z), t = i * pi * (3 - std::sqrt(5.0));
      x.row(i) << r * std::cos(t), r * std::sin(t), z;
    }
  }
  cplx operator()(int i, int j) const {
    if (i == j) return 2.0 * std::sqrt(static_cast<double>(x.rows()));
    const double d = (x.row(i) - x.row(j)).norm();
    return cplx(1.0 / d, 0.3 * std::cos(4 * d) / d);  // complex, mildly oscillatory
  }
};

Eigen::MatrixXcd dense_of(const SphereKernel& k, const std::vector<int>& order) {
  const auto n = static_cast<Eigen::Index>(order.size());
  Eigen::MatrixXcd A(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      A(i, j) = k(order[static_cast<std::size_t>(i)], order[static_cast<std::size_t>(j)]);
  return A;
}

std::vector<HMatrix> compress(const SphereKernel& k, const ClusterTree& tree, double tol) {
  const BlockPartition part = partition_blocks(tree, {}, 2.0);
  return build_hmatrices(tree, part,
                         [&](int r0, int r1, int c0, int c1, int, std::vector<Eigen::MatrixXcd>& out) {
                           for (int i = r0; i < r1; ++i)
                             for (int j = c0; j < c1; ++j)
                               out[0](i - r0, j - c0) =
                                   k(tree.order[static_cast<std::size_t>(i)], tree.order[static_cast<std::size_t>(j)]);
                         },
                         1, {tol, 2.0, 32});
}

TEST(HMatrix, ApproximatesAKernelToItsToleranceAndCompresses) {
  const SphereKernel k(3000);
  const ClusterTree tree = build_cluster_tree(k.x, Eigen::VectorXd::Zero(3000), 32);
  const Eigen::MatrixXcd A = dense_of(k, tree.order);
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  Eigen::MatrixXcd x(3000, 3);
  for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = cplx(nd(rng), nd(rng));
  const Eigen::MatrixXcd y = A * x;
  double previous = 1, memory = 0;
  for (double tol : {1e-3, 1e-5, 1e-7, 1e-9}) {
    const HMatrix H = compress(k, tree, tol).front();
    Eigen::MatrixXcd yh;
    H.multiply(x, yh);
    const double err = (yh - y).norm() / y.norm();
    std::printf("tolerance %.0e: product error %.2e, memory %.3f of dense, max rank %d\n", tol, err, H.compression(),
                H.max_rank());
    EXPECT_LT(err, 3 * tol) << tol;
    EXPECT_LT(err, previous) << tol;
    EXPECT_LT(H.compression(), tol > 1e-6 ? 0.4 : 0.75) << tol;  // the near field is a fixed share
    EXPECT_GT(H.compression(), memory) << tol;
    previous = err;
    memory = H.compression();
  }
}

TEST(HMatrix, PartitionCoversTheMatrixOnceAndRespectsMirrorImages) {
  const SphereKernel k(1000);
  Points half = k.x;
  for (Eigen::Index i = 0; i < half.rows(); ++i) half(i, 1) = std::abs(half(i, 1)) + 0.01;
  const ClusterTree tree = build_cluster_tree(half, Eigen::VectorXd::Zero(1000), 24);
  const std::vector<MirrorImage> images{{false, false}, {true, false}};
  const BlockPartition part = partition_blocks(tree, images, 2.0);
  Eigen::MatrixXi covered = Eigen::MatrixXi::Zero(1000, 1000);
  for (const auto& l : part.leaves) {
    const auto& a = tree.nodes[static_cast<std::size_t>(l.row)];
    const auto& b = tree.nodes[static_cast<std::size_t>(l.col)];
    covered.block(a.begin, b.begin, a.end - a.begin, b.end - b.begin).array() += 1;
    if (!l.admissible) continue;
    // Admissible against the mirror image too: no point of b's image is near a.
    double dmin = 1e300;
    for (int i = a.begin; i < a.end; ++i)
      for (int j = b.begin; j < b.end; ++j) {
        Vec3 y = half.row(tree.order[static_cast<std::size_t>(j)]).transpose();
        y.y() = -y.y();
        dmin = std::min(dmin, (half.row(tree.order[static_cast<std::size_t>(i)]).transpose() - y).norm());
      }
    EXPECT_GT(dmin, 0.5 * std::min(a.diameter(), b.diameter()) - 1e-12);
  }
  EXPECT_EQ(covered.minCoeff(), 1);
  EXPECT_EQ(covered.maxCoeff(), 1);
}

TEST(Iterative, GmresWithTheSparseLuMatchesDenseLu) {
  const SphereKernel k(1500);
  const ClusterTree tree = build_cluster_tree(k.x, Eigen::VectorXd::Zero(1500), 32);
  const Eigen::MatrixXcd A = dense_of(k, tree.order) / 80.0;
  const HMatrix H = compress(k, tree, 1e-10).front();
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  Eigen::MatrixXcd B(1500, 4);
  for (Eigen::Index i = 0; i < B.size(); ++i) B(i) = cplx(nd(rng), nd(rng));
  const Eigen::MatrixXcd exact = A.partialPivLu().solve(B);
  // Preconditioner: entries between points closer than 0.15 (a sparse near field), by UMFPACK.
  std::vector<Eigen::Triplet<cplx, int>> near;
  for (int i = 0; i < 1500; ++i)
    for (int j = 0; j < 1500; ++j)
      if (i == j ||
          (k.x.row(tree.order[static_cast<std::size_t>(i)]) - k.x.row(tree.order[static_cast<std::size_t>(j)])).norm() <
              0.15)
        near.emplace_back(i, j, A(i, j));
  Eigen::SparseMatrix<cplx, Eigen::ColMajor, int> M(1500, 1500);
  M.setFromTriplets(near.begin(), near.end());
  SparseLu lu;
  lu.factorise(M);
  // The sparse LU solves its own matrix to round-off.
  Eigen::MatrixXcd y = B;
  lu.solve(y);
  EXPECT_LT((Eigen::MatrixXcd(M) * y - B).norm() / B.norm(), 1e-12);
  const auto op = [&](const Eigen::MatrixXcd& x, Eigen::MatrixXcd& out) { H.multiply(x, out); };
  GmresSettings gs;
  gs.tolerance = 1e-10;
  gs.restart = 20;  // forces restarts
  Eigen::MatrixXcd X0, X1;
  const GmresReport plain = gmres(op, {}, B, X0, gs);  // H = 80 A
  const GmresReport pre = gmres(
      op, [&](Eigen::MatrixXcd& x) { lu.solve(x); }, B, X1, gs);
  std::printf("GMRES: %d iterations unpreconditioned, %d with the near-field LU\n", plain.iterations, pre.iterations);
  ASSERT_TRUE(plain.converged);
  ASSERT_TRUE(pre.converged);
  EXPECT_LT((X0 * 80.0 - exact).norm() / exact.norm(), 1e-8);
  EXPECT_LT((X1 * 80.0 - exact).norm() / exact.norm(), 1e-8);
  EXPECT_LT(pre.iterations, plain.iterations);
  EXPECT_LE(pre.residual, 1e-10);
}

/// Largest difference over the largest magnitude, for each of A, B and the excitation.
struct Differences {
  double A = 0, B = 0, X = 0;
};
Differences compare(const FrequencyResult& d, const FrequencyResult& c) {
  EXPECT_TRUE(d.ok) << d.error;
  EXPECT_TRUE(c.ok) << c.error;
  if (!d.ok || !c.ok) return {1, 1, 1};
  return {(c.added_mass - d.added_mass).cwiseAbs().maxCoeff() / d.added_mass.cwiseAbs().maxCoeff(),
          (c.damping - d.damping).cwiseAbs().maxCoeff() / d.damping.cwiseAbs().maxCoeff(),
          (c.excitation - d.excitation).cwiseAbs().maxCoeff() / d.excitation.cwiseAbs().maxCoeff()};
}

Differences dense_vs_compressed(const std::vector<RigidBody>& bodies, SolverSettings s, double omega,
                                double tolerance = 1e-6) {
  s.operator_kind = OperatorKind::Dense;
  const FrequencyResult d = Solver(bodies, s).solve(omega);
  s.operator_kind = OperatorKind::Compressed;
  s.compression.tolerance = tolerance;
  const Solver cs(bodies, s);
  EXPECT_TRUE(cs.compressed());
  const auto t0 = std::chrono::steady_clock::now();
  const FrequencyResult c = cs.solve(omega);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Differences e = compare(d, c);
  // The memory estimate before the solve brackets what the operators took.
  const double estimate = cs.memory_estimate(1, static_cast<int>(s.headings.size()), 2, false).compressed;
  EXPECT_GT(estimate, 0.9 * c.operator_bytes);
  EXPECT_LT(estimate, 2.0 * c.operator_bytes);
  std::printf(
      "N %d x %d, omega %.2f, tolerance %.0e: A %.2e  B %.2e  X %.2e; %d GMRES iterations, residual %.1e, "
      "%.0f MB, %.2f s (dense %.2f s)\n",
      c.unknowns, c.systems, omega, tolerance, e.A, e.B, e.X, c.iterations, c.residual, c.operator_bytes / 1e6, sec,
      d.assembly_seconds + d.factorisation_seconds + d.solve_seconds);
  return e;
}

std::vector<RigidBody> hemisphere() {
  return {RigidBody{"hemisphere", test::make_sphere(1.0, Vec3::Zero(), 64, 24, true), Vec3::Zero()}};
}

TEST(SolverCompressed, HemisphereMatchesDenseWithAndWithoutSymmetry) {
  SolverSettings s;
  s.headings = {pi, pi / 2, pi / 4};
  s.lid = true;
  for (bool symmetry : {false, true}) {
    s.use_symmetry = symmetry;
    for (double omega : {1.0, 3.0}) {
      const Differences e = dense_vs_compressed(hemisphere(), s, omega);
      EXPECT_LT(e.A, 1e-4) << symmetry << " " << omega;
      EXPECT_LT(e.B, 1e-4) << symmetry << " " << omega;
      EXPECT_LT(e.X, 1e-4) << symmetry << " " << omega;
    }
  }
}

// The H-LU (hmat-oss) of a kernel on the panels of a hemisphere in the library's own order
// solves as dense LU does, to its tolerance.
TEST(HierarchicalLu, SolvesAKernelAsDenseLu) {
  const Mesh m = test::make_sphere(1.0, Vec3::Zero(), 64, 24, true);
  const int n = m.panel_count();
  const auto kernel = [&](int i, int j) {
    if (i == j) return cplx(2.0 * std::sqrt(static_cast<double>(n)), 0.0);
    const double d = (m.centroids.row(i) - m.centroids.row(j)).norm();
    return cplx(1.0 / d, 0.3 * std::cos(4 * d) / d);
  };
  HierarchicalLu lu(m, 1e-8, 2.0, 32);
  ASSERT_EQ(static_cast<int>(lu.order().size()), n);
  lu.factorise([&](int r0, int r1, int c0, int c1, Eigen::MatrixXcd& out) {
    for (int j = c0; j < c1; ++j)
      for (int i = r0; i < r1; ++i)
        out(i - r0, j - c0) = kernel(lu.order()[static_cast<std::size_t>(i)], lu.order()[static_cast<std::size_t>(j)]);
  });
  Eigen::MatrixXcd A(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = kernel(i, j);
  std::mt19937 rng(5);
  std::normal_distribution<double> nd;
  Eigen::MatrixXcd B(n, 3);
  for (Eigen::Index i = 0; i < B.size(); ++i) B(i) = cplx(nd(rng), nd(rng));
  Eigen::MatrixXcd X = B;
  lu.solve(X);
  const Eigen::MatrixXcd exact = A.partialPivLu().solve(B);
  const double err = (X - exact).norm() / exact.norm();
  std::printf("H-LU of %d panels: relative error %.1e, %.0f%% of the dense storage\n", n, err,
              100 * lu.bytes() / (16.0 * n * n));
  EXPECT_LT(err, 1e-6);
  EXPECT_LT(lu.bytes(), 16.0 * n * n);
}

// SOLV HLU: the direct alternative to GMRES agrees with the dense solve (hemisphere with its lid,
// with and without symmetry) where GMRES is given too few iterations, its residual reported.
TEST(SolverCompressed, HierarchicalLuMatchesDense) {
  SolverSettings s;
  s.headings = {pi, pi / 2};
  s.lid = true;
  for (bool symmetry : {false, true}) {
    s.use_symmetry = symmetry;
    s.operator_kind = OperatorKind::Dense;
    const FrequencyResult d = Solver(hemisphere(), s).solve(2.0);
    s.operator_kind = OperatorKind::HierarchicalLu;
    s.compression.gmres_max_iterations = 2;  // GMRES would fail (it needs 6-10): the H-LU does not iterate
    const Solver hs(hemisphere(), s);
    EXPECT_TRUE(hs.compressed());
    const FrequencyResult h = hs.solve(2.0);
    const Differences e = compare(d, h);
    std::printf("H-LU, symmetry %d: A %.2e  B %.2e  X %.2e, residual %.1e, %.0f MB (estimate %.0f MB)\n", symmetry,
                e.A, e.B, e.X, h.residual, h.operator_bytes / 1e6,
                hs.memory_estimate(1, 2, 2, false).compressed / 1e6);
    EXPECT_NE(h.method.find("H-LU (hmat-oss)"), std::string::npos) << h.method;
    EXPECT_EQ(h.iterations, 0);
    EXPECT_LT(h.residual, 1e-4);
    EXPECT_LT(std::max({e.A, e.B, e.X}), 1e-4) << symmetry;
  }
}

TEST(SolverCompressed, AutomaticChoiceFollowsTheUnknownsPerClass) {
  SolverSettings s;
  const std::vector<RigidBody> big{RigidBody{"sphere", test::make_sphere(1.0, Vec3::Zero(), 104, 50, true), Vec3::Zero()}};
  s.use_symmetry = false;  // 5200 unknowns
  EXPECT_TRUE(Solver(big, s).compressed());
  EXPECT_GT(Solver(big, s).memory_estimate(1, 1, 2, false).compressed, 0);
  EXPECT_EQ(Solver(big, s).memory_estimate(1, 1, 2, false).influence, 0);
  s.use_symmetry = true;  // 1300 per class
  EXPECT_FALSE(Solver(big, s).compressed());
  s.use_symmetry = false;
  s.operator_kind = OperatorKind::Dense;
  EXPECT_FALSE(Solver(big, s).compressed());
  EXPECT_FALSE(Solver(hemisphere(), s).compressed());
  s.operator_kind = OperatorKind::Compressed;
  EXPECT_TRUE(Solver(hemisphere(), s).compressed());
  EXPECT_TRUE(uses_compressed_operators(SolverSettings{}, 5000));
  EXPECT_FALSE(uses_compressed_operators(SolverSettings{}, 4999));
}

TEST(SolverCompressed, GmresThatDoesNotConvergeFailsTheFrequencyWithTheReason) {
  SolverSettings s;
  s.headings = {pi};
  s.operator_kind = OperatorKind::Compressed;
  s.compression.gmres_max_iterations = 2;  // far fewer than the 6-10 this hemisphere needs
  const FrequencyResult r = Solver(hemisphere(), s).solve(2.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("GMRES did not converge"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("ILID ON"), std::string::npos) << r.error;
}

TEST(SolverCompressed, HemisphereFiniteDepthMatchesDense) {
  SolverSettings s;
  s.headings = {pi, pi / 3};
  s.depth = 3.0;
  s.use_symmetry = false;
  const Differences e = dense_vs_compressed(hemisphere(), s, 1.5);
  EXPECT_LT(e.A, 1e-4);
  EXPECT_LT(e.B, 1e-4);
  EXPECT_LT(e.X, 1e-4);
}

TEST(SolverCompressed, AgreementFollowsTheCompressionTolerance) {
  SolverSettings s;
  s.headings = {pi};
  s.use_symmetry = false;
  const Differences loose = dense_vs_compressed(hemisphere(), s, 2.0, 1e-2);
  const Differences tight = dense_vs_compressed(hemisphere(), s, 2.0, 1e-6);
  const double lmax = std::max({loose.A, loose.B, loose.X}), tmax = std::max({tight.A, tight.B, tight.X});
  EXPECT_LT(tmax, lmax / 30);
  EXPECT_LT(lmax, 3e-2);
}

// Forward speed, direct pressure: the convective term's derivative along the steady flow is a
// compressed operator too; the uniform stream and the double-body flow (whose setup solve goes
// through the compressed path as well).
TEST(SolverCompressed, ForwardSpeedMatchesDense) {
  for (SteadyFlow flow : {SteadyFlow::UniformStream, SteadyFlow::DoubleBody}) {
    SolverSettings s;
    s.use_symmetry = false;
    s.steady_flow = flow;
    const double U = 0.6, beta = 2 * pi / 3, omega = 2.0;
    const double k = omega * omega / s.g;
    const EncounterProblem problem{omega - k * U * std::cos(beta), U, {{omega, beta}}};
    s.operator_kind = OperatorKind::Dense;
    const FrequencyResult d = Solver(hemisphere(), s).solve(problem);
    s.operator_kind = OperatorKind::Compressed;
    const FrequencyResult c = Solver(hemisphere(), s).solve(problem);
    const Differences e = compare(d, c);
    std::printf("speed %.1f m/s, %s flow: A %.2e  B %.2e  X %.2e\n", U,
                flow == SteadyFlow::UniformStream ? "uniform" : "double-body", e.A, e.B, e.X);
    EXPECT_LT(e.A, 1e-4);
    EXPECT_LT(e.B, 1e-4);
    EXPECT_LT(e.X, 1e-4);
    // The speed terms are really there: the zero-speed answer is far from both.
    s.operator_kind = OperatorKind::Dense;
    const FrequencyResult z = Solver(hemisphere(), s).solve(EncounterProblem{problem.omega_e, 0.0, {{omega, beta}}});
    EXPECT_GT(compare(d, z).A, 1e-3);
  }
}

TEST(SolverCompressed, CatamaranWithoutSymmetryMatchesDense) {
  SEABEM_REQUIRE_SHARED_FILE("meshes/usvcat_n3840.gdf");
  const Mesh mesh = read_mesh(test::shared_dir() / "meshes" / "usvcat_n3840.gdf");
  SolverSettings s;
  s.headings = {pi, 2 * pi / 3, pi / 2};
  s.use_symmetry = false;
  s.keep_panel_values = false;
  const std::vector<RigidBody> bodies{RigidBody{"usv", mesh, Vec3(0, 0, 0.45)}};
  for (double omega : {1.5, 4.0}) {
    const Differences e = dense_vs_compressed(bodies, s, omega);
    EXPECT_LT(e.A, 1e-4) << omega;
    EXPECT_LT(e.B, 1e-4) << omega;
    EXPECT_LT(e.X, 1e-4) << omega;
  }
}

}  // namespace
