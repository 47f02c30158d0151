// SPDX-License-Identifier: GPL-3.0-or-later
// One frequency over MPI ranks (OperatorKind::Distributed, seabem/solver/distributed.hpp), here on
// one rank (PETSc starts MPI in this process): PETSc's GMRES with the MUMPS near-field LU against
// the dense solve (added mass, damping, excitation) on the hemisphere with its lid, symmetric and
// not, deep and finite depth, and at forward speed; the leaves' share-out balanced. Several ranks:
// ctest cli_mpi (tests/cli_mpi.sh) against a serial run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "seabem/solver/distributed.hpp"
#include "seabem/solver/hmatrix.hpp"
#include "seabem/solver/solver.hpp"
#include "solver_test_support.hpp"
#include "support/test_support.hpp"

namespace {

using namespace seabem;
using namespace seabem::solver;
constexpr double pi = std::numbers::pi;

std::vector<RigidBody> hemisphere() {
  return {RigidBody{"hemisphere", test::make_sphere(1.0, Vec3::Zero(), 64, 24, true), Vec3::Zero()}};
}

/// Largest difference over the largest magnitude of A, B and the excitation.
double difference(const FrequencyResult& d, const FrequencyResult& c) {
  EXPECT_TRUE(d.ok) << d.error;
  EXPECT_TRUE(c.ok) << c.error;
  if (!d.ok || !c.ok) return 1;
  return std::max({(c.added_mass - d.added_mass).cwiseAbs().maxCoeff() / d.added_mass.cwiseAbs().maxCoeff(),
                   (c.damping - d.damping).cwiseAbs().maxCoeff() / d.damping.cwiseAbs().maxCoeff(),
                   (c.excitation - d.excitation).cwiseAbs().maxCoeff() / d.excitation.cwiseAbs().maxCoeff()});
}

double dense_vs_distributed(SolverSettings s, const EncounterProblem& problem) {
  s.operator_kind = OperatorKind::Dense;
  const FrequencyResult d = Solver(hemisphere(), s).solve(problem);
  s.operator_kind = OperatorKind::Distributed;
  const Solver ds(hemisphere(), s);
  EXPECT_TRUE(ds.compressed());
  const FrequencyResult c = ds.solve(problem);
  EXPECT_NE(c.method.find("PETSc GMRES with MUMPS"), std::string::npos) << c.method;
  EXPECT_GT(c.iterations, 0);
  EXPECT_LT(c.residual, s.compression.gmres_tolerance);
  const double e = difference(d, c);
  std::printf("N %d x %d, omega_e %.2f, U %.1f: %.2e; %d iterations, residual %.1e\n", c.unknowns, c.systems,
              problem.omega_e, problem.speed, e, c.iterations, c.residual);
  return e;
}

TEST(SolverDistributed, OneRankMatchesDenseWithAndWithoutSymmetry) {
  ASSERT_EQ(distributed_size(), 1);
  SolverSettings s;
  s.headings = {pi, pi / 2};
  s.lid = true;
  for (bool symmetry : {false, true}) {
    s.use_symmetry = symmetry;
    for (double omega : {1.0, 3.0})
      EXPECT_LT(dense_vs_distributed(s, {omega, 0.0, {{omega, pi}, {omega, pi / 2}}}), 1e-5)
          << symmetry << " " << omega;
  }
}

TEST(SolverDistributed, FiniteDepthAndForwardSpeedMatchDense) {
  SolverSettings s;
  s.use_symmetry = false;
  s.depth = 3.0;
  EXPECT_LT(dense_vs_distributed(s, {1.5, 0.0, {{1.5, pi / 3}}}), 1e-5);
  s.depth = std::numeric_limits<double>::infinity();
  const double U = 0.6, beta = 2 * pi / 3, omega = 2.0, k = omega * omega / s.g;
  EXPECT_LT(dense_vs_distributed(s, {omega - k * U * std::cos(beta), U, {{omega, beta}}}), 1e-5);
}

TEST(SolverDistributed, GmresThatDoesNotConvergeFailsTheFrequency) {
  SolverSettings s;
  s.headings = {pi};
  s.operator_kind = OperatorKind::Distributed;
  s.compression.gmres_max_iterations = 2;
  const FrequencyResult r = Solver(hemisphere(), s).solve(2.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("GMRES did not converge"), std::string::npos) << r.error;
}

TEST(SolverDistributed, SolveAloneAndLimitsDoNotNeedTheOtherRanks) {
  SolverSettings s;
  s.headings = {pi};
  s.operator_kind = OperatorKind::Distributed;
  const Solver ds(hemisphere(), s);
  const FrequencyResult alone = ds.solve_alone({2.0, 0.0, {{2.0, pi}}});
  EXPECT_NE(alone.method.find("UMFPACK"), std::string::npos) << alone.method;
  const FrequencyResult together = ds.solve(2.0);
  EXPECT_LT(difference(alone, together), 1e-6);
  EXPECT_TRUE(ds.solve_limit(green::Kind::InfiniteFrequency).ok);
}

TEST(HMatrix, LeafOwnersShareTheWorkEvenly) {
  const Mesh m = test::make_sphere(1.0, Vec3::Zero(), 96, 40, true);
  const ClusterTree tree = build_cluster_tree(m.centroids, m.radii, 48);
  const BlockPartition part = partition_blocks(tree, {{}}, 2.0);
  for (int ranks : {1, 2, 3, 4}) {
    const std::vector<int> owner = leaf_owners(tree, part, ranks);
    ASSERT_EQ(owner.size(), part.leaves.size());
    std::vector<double> load(static_cast<std::size_t>(ranks), 0.0);
    for (std::size_t l = 0; l < owner.size(); ++l) {
      ASSERT_GE(owner[l], 0);
      ASSERT_LT(owner[l], ranks);
      const auto& leaf = part.leaves[l];
      const double rows =
          tree.nodes[static_cast<std::size_t>(leaf.row)].end - tree.nodes[static_cast<std::size_t>(leaf.row)].begin;
      const double cols =
          tree.nodes[static_cast<std::size_t>(leaf.col)].end - tree.nodes[static_cast<std::size_t>(leaf.col)].begin;
      load[static_cast<std::size_t>(owner[l])] += leaf.admissible ? (rows + cols) * 12 : rows * cols;
    }
    const double mean = std::accumulate(load.begin(), load.end(), 0.0) / ranks;
    EXPECT_LT(*std::max_element(load.begin(), load.end()), 1.05 * mean) << ranks;
    EXPECT_EQ(owner, leaf_owners(tree, part, ranks));  // the same on every rank
  }
}

}  // namespace
