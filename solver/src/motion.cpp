// SPDX-License-Identifier: GPL-3.0-or-later
// Rigid-body mass matrix and the motion (RAO) solve of docs/conventions.md.
#include <Eigen/LU>

#include "seabem/error.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::solver {
namespace {
Eigen::Matrix3d skew(const Vec3& r) {
  Eigen::Matrix3d s;
  s << 0, -r(2), r(1), r(2), 0, -r(0), -r(1), r(0), 0;
  return s;
}
}  // namespace

Matrix6 rigid_body_mass_matrix(double mass, const Vec3& cog, const Eigen::Matrix3d& inertia_cog,
                               const Vec3& reference_point) {
  // Momentum m (v + w x r_G) and angular momentum about the reference point (parallel axes).
  const Vec3 r = cog - reference_point;
  Matrix6 M = Matrix6::Zero();
  M.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -mass * skew(r);
  M.bottomLeftCorner<3, 3>() = mass * skew(r);
  M.bottomRightCorner<3, 3>() =
      inertia_cog + mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return M;
}

Eigen::RowVectorXcd motion_response(double omega_e, const Eigen::MatrixXd& added_mass, const Eigen::MatrixXd& damping,
                                    const Eigen::RowVectorXcd& force, const Eigen::MatrixXd& mass,
                                    const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& external_damping,
                                    const Eigen::MatrixXd& external_stiffness) {
  const Eigen::Index n = added_mass.rows();
  SEABEM_REQUIRE(added_mass.cols() == n && damping.rows() == n && damping.cols() == n && force.size() == n,
                 "motion_response: A, B and the force must have 6Nb rows and columns");
  auto or_zero = [n](const Eigen::MatrixXd& a) {
    if (a.size() == 0) return Eigen::MatrixXd(Eigen::MatrixXd::Zero(n, n));
    SEABEM_REQUIRE(a.rows() == n && a.cols() == n, "motion_response: matrix of the wrong size");
    return a;
  };
  const double w = omega_e;
  const Eigen::MatrixXcd Z = (-w * w * (or_zero(mass) + added_mass)).cast<cplx>() -
                             cplx(0, w) * (damping + or_zero(external_damping)).cast<cplx>() +
                             (or_zero(stiffness) + or_zero(external_stiffness)).cast<cplx>();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Z);
  return lu.solve(force.transpose()).transpose();
}

Eigen::MatrixXcd motion_rao(const FrequencyResult& result, const Eigen::MatrixXd& mass,
                            const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& external_damping,
                            const Eigen::MatrixXd& external_stiffness) {
  SEABEM_REQUIRE(result.ok, "motion_rao: the frequency failed: " + result.error);
  const Eigen::Index rows = result.excitation.rows();
  SEABEM_REQUIRE(result.encounter_omega.empty() || static_cast<Eigen::Index>(result.encounter_omega.size()) == rows,
                 "motion_rao: one encounter frequency per excitation row is needed");
  Eigen::MatrixXcd X(rows, result.added_mass.rows());
  for (Eigen::Index h = 0; h < rows; ++h) {
    const double w =
        result.encounter_omega.empty() ? result.omega : result.encounter_omega[static_cast<std::size_t>(h)];
    X.row(h) = motion_response(w, result.added_mass, result.damping, result.excitation.row(h), mass, stiffness,
                               external_damping, external_stiffness);
  }
  return X;
}

}  // namespace seabem::solver
