// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// A WAMIT v7 run (its potential control file .pot, force control file .frc, the low-order .gdf
/// geometry of each body and the configuration files config.wam / <pot>.cfg, located as WAMIT does
/// through fnames.wam) read into seabem's RunConfig (docs/wamit_input.md lists what is honoured and
/// what is ignored). Every number is read the way WAMIT's list-directed Fortran reads it: the values
/// a line needs, continued onto the next lines, the rest of its last line ignored (comments).
///
/// The bodies keep WAMIT's frames: each .gdf in body coordinates is turned by PHIBODY about z and
/// moved to XBODY (MeshSpec::yaw_deg, translation), and the coefficients, excitation and RAOs are
/// reported about the body origin in the body axes (BodySpec::reference_point, reference_yaw_deg).
/// Lengths in feet (GRAV about 32.17 in the .gdf) are converted to SI with the masses in slugs.
/// Errors are seabem::InputError naming the .pot, .frc, .cfg or .gdf file, its line and column.
#include <filesystem>

#include "deck.hpp"

namespace seabem::app {

/// Reads the WAMIT run of `pot`. The .frc is the one fnames.wam (beside the .pot) names, else
/// <pot stem>.frc beside it. RunConfig::deck is the .pot, the job the .frc's stem, the output folder
/// <pot stem>_out beside it; frequencies in rad/s, headings in degrees (not yet merged modulo 360:
/// finish_config does that).
RunConfig read_wamit_run(const std::filesystem::path& pot);

/// True for a path ending in .pot (any case).
bool is_wamit_pot(const std::filesystem::path& path);

}  // namespace seabem::app
