// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// NetCDF-4 hydrodynamic database with Capytaine's variable and coordinate names, so that
/// `capytaine.io.xarray.merge_complex_values(xr.open_dataset(path))` gives the same dataset as
/// Capytaine's own `assemble_dataset` + `separate_complex_values` + `to_netcdf` (Capytaine 2.x,
/// capytaine/io/xarray.py). Layout (docs/output_formats.md):
///   dimensions  omega (ascending; the limits 0 and inf included when given), wave_direction,
///               radiating_dof, influenced_dof, complex (= 2: "re", "im")
///   coordinates omega (rad/s), period(omega) (s), wavenumber(omega) (rad/m), wavelength(omega) (m),
///               wave_direction (rad), radiating_dof / influenced_dof (strings "Surge".."Yaw", or
///               "<body>__Surge" for several bodies), complex, and scalars rho, g, water_depth,
///               forward_speed, body_name
///   variables   added_mass, radiation_damping (omega, radiating_dof, influenced_dof):
///                 added_mass[w][j][i] = A_ij (force on influenced DOF i from motion of DOF j);
///               Froude_Krylov_force, diffraction_force, excitation_force
///                 (complex, omega, wave_direction, influenced_dof), per metre of wave amplitude;
///               RAO (complex, omega, wave_direction, radiating_dof), m/m and rad/m;
///               hydrostatic_stiffness, inertia_matrix (influenced_dof, radiating_dof).
///   at speed    (db.speed_pairs non-empty) added_mass, radiation_damping over (omega,
///               wave_direction, radiating_dof, influenced_dof), [w][h][j][i] = A_ij of that pair;
///               coordinates encounter_omega (signed, rad/s) and encounter_wave_direction over
///               (omega, wave_direction); no added-mass limits.
/// Time dependence exp(-i omega t) (Capytaine's; at speed exp(-i omega_e t) per pair), phases
/// relative to the incident wave at the origin; missing values (failed frequencies, forces at the
/// limits, pairs left out) are NaN.
#include <filesystem>
#include <string>

#include "seabem/io/hydro_database.hpp"

namespace seabem::io {

/// Writes the database to path: built in memory, then written by atomic_write (path.tmp.<pid> and
/// a rename). Throws seabem::Error on a NetCDF failure, inconsistent sizes or a failed write (e.g. a
/// full disk: no file is left).
void write_netcdf(const HydroDatabase& db, const std::filesystem::path& path);

/// The bytes write_netcdf writes (the same file, in memory; name is the in-memory file's name).
std::string netcdf_bytes(const HydroDatabase& db, const std::string& name);

}  // namespace seabem::io
