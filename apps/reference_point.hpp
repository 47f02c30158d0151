// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The points and axes the run's results are reported about (REFP, docs/conventions.md). The
/// solve and the motions are about each body's CoG in the global axes; a body with a reference
/// point R and axes turned by yaw psi about z is reported through the rigid-body map
///   X_cog = T X_ref,  T = [Q, -[d]x Q; 0, Q],  d = cog - R,  Q = Rz(psi)
/// (translation of R plus the rotation's lever arm to the CoG). Generalised forces follow from
/// equal virtual work: F_ref = T^T F_cog, so A_ref = T^T A T (B, M alike) and X_ref = T^-1 X_cog.
/// The stiffness C is computed about R directly (WAMIT form, docs/conventions.md) and turned into
/// the body axes; it equals T^T C T when the body floats freely (mass = rho V).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "bodies.hpp"
#include "database.hpp"
#include "deck.hpp"
#include "motions.hpp"
#include "seabem/io/hydro_database.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {

/// T of one body: X_cog (global axes) = T X_ref (axes turned by yaw_deg), d = cog - reference point (m).
Eigen::Matrix<double, 6, 6> rigid_body_map(const Eigen::Vector3d& d, double yaw_deg);

struct ReportFrames {
  bool identity = true;                 ///< every body about its CoG in the global axes (nothing to map)
  Eigen::MatrixXd map, map_inverse;     ///< T, T^-1: 6Nb x 6Nb, block diagonal
  std::vector<Eigen::Vector3d> points;  ///< R per body (m)
  std::vector<double> yaw_deg;          ///< axes yaw per body
  Eigen::MatrixXd stiffness;            ///< C about each R in its axes, 6Nb x 6Nb block diagonal
  std::string description;              ///< for output headers
};

/// "about each body's CoG" or, per body, the point and the axes' yaw (REFP), for output headers.
std::string reference_description(const RunConfig& config);

/// The frames of the bodies (BodySpec::reference_point, reference_yaw_deg; unset = the CoG).
ReportFrames report_frames(const RunConfig& config, const PreparedBodies& bodies);

/// The results as reported: A, B (T^T A T), FK, diffraction and excitation rows (F T) of every
/// result and limit, without panel values (the tables' input). Identity frames: a plain copy of
/// those fields.
FrequencyDatabase reported_database(const FrequencyDatabase& database, const ReportFrames& frames);

/// A 6Nb x 6Nb matrix about the CoGs (added mass, damping, mass, stiffness) as reported: T^T A T.
Eigen::MatrixXd reported_matrix(const Eigen::MatrixXd& matrix, const ReportFrames& frames);

/// The pairs as reported: each pair's A, B (T^T A T) and excitation row (F T).
WavePairs reported_pairs(const WavePairs& pairs, const ReportFrames& frames);

/// The RAOs as reported (X_ref = T^-1 X_cog per pair and per result; peaks of the reported values).
Motions reported_motions(const Motions& motions, const WavePairs& pairs, const ReportFrames& frames);

/// The database files' record about the reference points: A, B, forces, limits, the speed pairs,
/// RAOs, M and C_ext mapped, C from the frames, reference_points, the description and the bodies'
/// summaries (the WAMIT .out) set.
void report_about(io::HydroDatabase& database, const ReportFrames& frames, const PreparedBodies& bodies);

}  // namespace seabem::app
