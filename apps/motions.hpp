// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 5 of `seabem run`: the motion RAOs of every (wave frequency, heading) pair from the
/// equation of motion [-w^2 (M + A) - i w (B + B_ext) + C + C_ext] X = F, w = the pair's
/// equation_omega (wave_pairs.hpp), A, B, F the pair's and M, C, B_ext, C_ext the motion system's.
#include <Eigen/Core>
#include <vector>

#include "motion_system.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {

struct Motions {
  std::vector<Eigen::RowVectorXcd> pair_rao;  ///< per pair (same order), 1 x 6Nb, m/m and rad/m
  /// Per database result: n_headings x 6Nb (zeros for a failed frequency), for the database files.
  std::vector<Eigen::MatrixXcd> frequency_rao;
  struct Peak {
    double amplitude = 0, omega = 0, heading_deg = 0;  ///< largest |X_i| and where (rad/s, deg)
  };
  std::vector<Peak> peaks;  ///< per DOF
};

/// RAOs of one pair.
Eigen::RowVectorXcd pair_rao(const WavePair& pair, const MotionSystem& system);

/// RAOs of every pair; results / headings: the database's sizes (for frequency_rao).
Motions solve_motions(const WavePairs& pairs, const MotionSystem& system, std::size_t results, std::size_t headings);

}  // namespace seabem::app
