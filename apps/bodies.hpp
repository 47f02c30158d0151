// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Stage 1 of `seabem run`: the prepared bodies — meshes read and transformed, hydrostatics, mass
/// properties and the physical checks, all before any solve (docs/deck.md, docs/conventions.md).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "deck.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "seabem/mesh/mesh.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::app {

/// Everything known about a body before any solve.
struct PreparedBody {
  BodySpec spec;
  Mesh wetted;     ///< the diffracting panels of all its meshes
  Mesh all_zones;  ///< every zone (for pictures and checks)
  Hydrostatics hydro;
  double mass = 0;                                        ///< kg (MASS, or rho V)
  Vec3 cog = Vec3::Zero();                                ///< m (COG, or the centre of buoyancy's x, y on z = 0)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      ///< kg m^2 about the CoG (INER, GYRA or typical radii)
  solver::Matrix6 mass_matrix = solver::Matrix6::Zero();  ///< about the CoG (the body's reference point)
  std::string mass_source;  ///< the deck cards (or defaults) the mass properties come from
};

struct PreparedBodies {
  std::vector<PreparedBody> bodies;
  std::vector<std::string> warnings;  ///< hydrostatics and equilibrium warnings (the run goes on)
  /// Why the motions cannot be solved (a mass far from the displacement), empty when they can: the
  /// run still writes the hydrodynamic coefficients, then stops with this reason (HYDR ONLY, MCHK OFF).
  std::string motion_blocker;
  double reference_length = 0;  ///< m: LENG, else the first body's waterline length

  int dof_count() const { return 6 * static_cast<int>(bodies.size()); }
  std::vector<std::string> names() const;
  std::vector<Eigen::Vector3d> reference_points() const;  ///< the CoGs
};

/// Reads and prepares every body of the deck and checks that each floats (mass within 10 % of the
/// displacement: the motions are refused otherwise (motion_blocker); depth deeper than the draft:
/// InputError otherwise; CoG over the centre of buoyancy: a warning). A fixed body (FIXD) is held
/// in place: only the depth is checked.
PreparedBodies prepare_bodies(const RunConfig& config);

}  // namespace seabem::app
