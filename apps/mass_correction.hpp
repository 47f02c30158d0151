// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The mass distribution of the loads made consistent with the deck's mass properties (the ones the
/// motions use): a distribution (PMAS/MDIS items or the sectional-area default) whose mass, CoG or
/// inertia differ from MASS/COG/GYRA/INER is corrected, never the motions (docs/loads.md):
///   1. every mass (and lumped own inertia) scaled by m_deck / m_dist;
///   2. every item shifted by g_deck - g_dist;
///   3. distances from the CoG scaled along each axis, x -> g + s (x - g) with s_a = sqrt(S_a^deck /
///      S_a^dist), S_a the second moment of the mass about the CoG along axis a (S_x = (Iyy + Izz -
///      Ixx)/2, ...): strip ends, positions, section radii and lumped own inertias alike, so that
///      Ixx, Iyy, Izz match exactly. An axis with no spread in the distribution gets it as strip
///      section radii (y, z) or lumped own inertia.
///   4. products of inertia matched by shears of the item positions, x += c (y - g_y), x += c (z - g_z),
///      y += c (z - g_z) (strips stay along x), alternating with step 3 until the whole tensor agrees
///      to 1e-14 of its trace; own inertias of the items are kept as they are.
#include <string>
#include <vector>

#include "seabem/loads/loads.hpp"

namespace seabem::app {

struct CorrectedMass {
  loads::MassDistribution distribution;
  Eigen::Vector3d axis_scale = Eigen::Vector3d::Ones();  ///< s_x, s_y, s_z
  double mass_scale = 1.0;
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  ///< m
  std::string summary;                              ///< one line: what was changed
};

/// The distribution corrected to the target mass properties. Throws seabem::Error for a
/// distribution without mass.
CorrectedMass correct_mass_distribution(const loads::MassDistribution& distribution,
                                        const loads::MassProperties& target);

}  // namespace seabem::app
