// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The hydrodynamic database that the file writers read (WAMIT numeric files, Capytaine-style
/// NetCDF): a plain record the run fills once all frequencies are solved. Writers never change
/// it and know nothing about decks. Conventions (docs/conventions.md): exp(-i omega t), phases
/// relative to the incident wave at the origin, headings = direction of propagation, SI units,
/// matrices 6Nb x 6Nb with row = force (influenced) DOF i, column = moving (radiating) DOF j.
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "seabem/solver/solver.hpp"

namespace seabem::io {

struct HydroDatabase {
  std::string title;       ///< job name, written into headers/attributes
  std::string provenance;  ///< build, settings and deck hash (one line), written beside the title
  /// Regular frequencies (omega > 0, rad/s), in the order to write. Entries with ok == false are
  /// skipped by the WAMIT writers and written as NaN in NetCDF.
  std::vector<solver::FrequencyResult> results;
  /// Optional added-mass limits (only added_mass is read): omega -> 0 and omega -> infinity.
  std::optional<solver::FrequencyResult> zero_frequency;
  std::optional<solver::FrequencyResult> infinite_frequency;
  std::vector<double> headings_deg;                        ///< direction of propagation, degrees (180 = head seas)
  double rho = 1025.0;                                     ///< kg/m^3
  double g = 9.81;                                         ///< m/s^2
  double depth = std::numeric_limits<double>::infinity();  ///< m (inf = deep water)
  double forward_speed = 0.0;                              ///< m/s
  std::vector<std::string> body_names;                     ///< Nb names (DOF k belongs to body k / 6; seabem::dof_name)
  std::vector<Eigen::Vector3d> reference_points;           ///< Nb rotation centres (m); empty = origin
  Eigen::MatrixXd hydrostatic_stiffness;                   ///< 6Nb x 6Nb, N/m, N, N m (empty = not written)
  Eigen::MatrixXd mass_matrix;                             ///< 6Nb x 6Nb, kg, kg m, kg m^2 (empty = not written)
  /// Motion RAOs, one per entry of `results` (n_headings x 6Nb, m/m and rad/m); empty = none.
  std::vector<Eigen::MatrixXcd> raos;
  /// Forward speed solved in the panel method (FSCO PANEL): the radiation coefficients depend on the
  /// heading through the encounter frequency. When non-empty, `speed_pairs` holds results.size() x
  /// n_headings entries (frequency-major); results[f] then carry the wave frequency, its
  /// wavenumber and the excitation rows per heading, and their added_mass / damping are not used.
  /// The NetCDF writer writes added_mass and radiation_damping over (omega, wave_direction,
  /// radiating_dof, influenced_dof) and encounter_omega(omega, wave_direction), as Capytaine does
  /// with forward_speed; the WAMIT writers refuse (the format has no forward speed).
  struct SpeedPair {
    bool ok = false;                      ///< false: left out (|omega_e| ~ 0) or failed: NaN
    double encounter_omega = 0;           ///< signed, rad/s
    Eigen::MatrixXd added_mass, damping;  ///< 6Nb x 6Nb at |encounter_omega|
  };
  std::vector<SpeedPair> speed_pairs;
  double ulen = 1.0;  ///< WAMIT length scale L (m)
  /// How the DOFs are referred (the reporting point and axes of each body), for headers.
  std::string reference_description;
  /// Per body, for the WAMIT .out summary: the frame of its DOFs (reference point = WAMIT's XBODY,
  /// axes yaw = PHIBODY) and its hydrostatics in that frame (coordinates relative to the point, in
  /// its axes).
  struct BodySummary {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< m
    double yaw_deg = 0;
    int panels = 0, waterline_panels = 0, lid_panels = 0;
    double volume = 0;                                             ///< m^3
    Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();  ///< m, relative to origin, body axes
    Eigen::Vector3d cog = Eigen::Vector3d::Zero();                 ///< m, relative to origin, body axes
  };
  std::vector<BodySummary> body_summaries;
  Eigen::MatrixXd external_stiffness;  ///< 6Nb x 6Nb C_ext (moorings) in the reporting frames (empty = none)

  int dof_count() const { return 6 * static_cast<int>(body_names.size()); }
};

}  // namespace seabem::io
