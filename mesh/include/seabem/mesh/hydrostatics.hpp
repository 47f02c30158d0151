// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Hydrostatics of the wetted surface (the Diffracting panels, open at z = 0 or closed by panels
/// lying on z = 0).
///
/// Every integral is exact for the polyhedral surface made of the panels, each quad split into the
/// triangles (v0 v1 v2), (v0 v2 v3): volume integrals by the divergence theorem with normals out of
/// the body, V = int x n_x dS = int y n_y dS = int z n_z dS over the surface closed by the waterplane
/// z = 0 (on the waterplane n = (0, 0, 1), so x n_x = y n_y = z n_z = 0 there: all three forms need
/// only the hull panels; their spread is the closure check). Waterplane integrals by the divergence
/// theorem too: int_W f(x, y) dA = -int_S f n_z dS (the Green's-theorem waterline integral, written
/// as a surface integral), exact when the waterline edges lie on z = 0.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem {

struct HydroInput {
  double rho = 1025.0;                  ///< kg/m^3.
  double g = 9.81;                      ///< m/s^2.
  double mass = 0.0;                    ///< kg; <= 0: the displaced mass rho V (free floating).
  Vec3 cog = Vec3::Zero();              ///< m, centre of gravity.
  Vec3 reference_point = Vec3::Zero();  ///< m, point the moments and the 6x6 matrix refer to.
  double tolerance = 0.01;              ///< Relative disagreement (weight/buoyancy, LCG/LCB) that warns.
};

struct Hydrostatics {
  double volume = 0;                                  ///< m^3, mean of the three forms.
  Eigen::Vector3d volumes = Eigen::Vector3d::Zero();  ///< m^3, int x n_x, int y n_y, int z n_z.
  double volume_spread = 0;                           ///< (max - min) / mean of the three forms.
  Vec3 centre_of_buoyancy = Vec3::Zero();             ///< m.
  double wetted_area = 0;                             ///< m^2.
  double waterplane_area = 0;                         ///< m^2.
  Vec3 centre_of_flotation = Vec3::Zero();            ///< m (z = 0).
  double waterline_length = 0;                        ///< m, x-extent of the panels touching z = 0.
  double waterline_breadth = 0;                       ///< m, y-extent of the panels touching z = 0.
  double draft = 0;                                   ///< m, -min z of the wetted panels.
  double i_transverse = 0;                            ///< m^4, int (y - y_F)^2 dA about the centre of flotation.
  double i_longitudinal = 0;                          ///< m^4, int (x - x_F)^2 dA.
  /// m, I / V with I about the centre of flotation (naval-architecture BM; Meshmagick instead
  /// divides the moment about the reference point, int (y - y_r)^2 dA / V).
  double bm_transverse = 0, bm_longitudinal = 0;
  double mass = 0;                                ///< kg used (input or rho V).
  double gm_transverse = 0, gm_longitudinal = 0;  ///< m, z_B + BM - z_G.
  /// 6x6 hydrostatic restoring matrix about the reference point (WAMIT / AQWA form,
  /// docs/conventions.md), N/m, N, N m: with x, y, z (also of B and G) measured from the reference
  /// point, as in WAMIT's body coordinates (the same as absolute z_B, z_G when m = rho V),
  /// C33 = rho g Aw, C34 = C43 = rho g int y dA, C35 = C53 = -rho g int x dA,
  /// C44 = rho g (int y^2 dA + V z_B) - m g z_G, C55 = rho g (int x^2 dA + V z_B) - m g z_G,
  /// C45 = C54 = -rho g int x y dA, C46 = -rho g V x_B + m g x_G, C56 = -rho g V y_B + m g y_G.
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<std::string> warnings;
};

/// Hydrostatics of mesh's Diffracting panels (symmetric half meshes are expanded first).
/// Throws seabem::Error if there are no diffracting panels or the displaced volume is not positive.
Hydrostatics compute_hydrostatics(const Mesh& mesh, const HydroInput& input = {});

}  // namespace seabem
