// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 3 of `seabem run`: the matrices of the equation of motion (docs/motions.md),
///   [-omega_e^2 (M + A) - i omega_e (B + B_ext) + C + C_ext] X = F,
/// each from one explicit source that the run logs and writes to summary.json (M and C also to
/// hydrostatics.json): M from the deck's mass properties (MASS, COG, GYRA/INER), C from the
/// hydrostatics of the wetted surface, B_ext from FIDP (and FIDP ROLL, a fraction of critical roll
/// damping at the natural roll frequency), C_ext from FISK. Post-processing cards (CUTS, PMAS, MDIS,
/// SEAS, POIN, ...) never change them. A body held fixed (FIXD) has no motion DOFs: MotionSystem::fixed.
#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "bodies.hpp"
#include "database.hpp"
#include "deck.hpp"

namespace seabem::app {

/// The source of C, as stated in hydrostatics.json and summary.json.
inline constexpr const char* kStiffnessSource =
    "the hydrostatics of the wetted surface about the CoG (compute_hydrostatics, WAMIT/AQWA form, "
    "docs/conventions.md)";

struct MotionSystem {
  Eigen::MatrixXd mass;                ///< M, 6Nb x 6Nb, kg, kg m, kg m^2 (about each CoG)
  Eigen::MatrixXd stiffness;           ///< C, N/m, N, N m
  Eigen::MatrixXd external_damping;    ///< B_ext, N s/m, ...
  Eigen::MatrixXd external_stiffness;  ///< C_ext
  /// Where each matrix comes from, one line each (logged and written to summary.json).
  std::string mass_source, stiffness_source, damping_source, external_stiffness_source;
  /// Per DOF (rad/s): the root of C_ii + C_ext_ii - omega^2 (M_ii + A_ii(omega)); NaN without one
  /// (and for a fixed DOF).
  std::vector<double> natural_frequencies;
  /// Per DOF: held fixed (the DOFs of a FIXD body). A fixed DOF has no equation of motion: its
  /// motion is zero, and the equation of the free DOFs is the coupled one restricted to them
  /// (the fixed body still diffracts and its radiation coupling terms are simply not excited).
  std::vector<bool> fixed;
  bool any_fixed() const;
};

/// The response x (1 x 6Nb) of [-w^2 (M + A) - i w (B + B_ext) + C + C_ext] x = f over the free
/// DOFs of the system, x = 0 on its fixed DOFs. omega_e: the (signed) frequency of the equation,
/// rad/s; A, B 6Nb x 6Nb at |omega_e|; f 1 x 6Nb per metre of wave amplitude.
Eigen::RowVectorXcd motion_response(const MotionSystem& system, double omega_e, const Eigen::MatrixXd& added_mass,
                                    const Eigen::MatrixXd& damping, const Eigen::RowVectorXcd& force);

/// The force and moment of the external damping and stiffness on body `body` (1 x 6, about its
/// CoG), (i omega_e B_ext - C_ext) x for the motions x (1 x 6Nb) at omega_e (exp(-i omega t)).
Eigen::RowVectorXcd external_force(const MotionSystem& system, double omega_e, const Eigen::RowVectorXcd& motions,
                                   int body);

/// M, C, C_ext from the prepared bodies and the deck, the natural frequencies from the database,
/// then B_ext (FIDP plus the FIDP ROLL fraction of critical at the natural roll frequency).
MotionSystem motion_system(const RunConfig& config, const PreparedBodies& bodies, const FrequencyDatabase& database);

/// Natural frequencies: roots of f(omega) = C_ii - omega^2 (M_ii + A_ii(omega)) with A linearly
/// interpolated between the solved frequencies. The first sign change over the solved frequencies
/// is bisected; without one, a fixed point with A clamped at the nearest end of the solved range
/// (which may then lie outside it). NaN for C_ii <= 0 or without a solved frequency.
std::vector<double> natural_frequencies(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& restoring,
                                        const FrequencyDatabase& database);

}  // namespace seabem::app
