// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Rigid-body degrees of freedom: the one home of their names (docs/conventions.md). DOF k of a
/// run with Nb bodies belongs to body k / 6 and is motion k % 6 of surge, sway, heave, roll,
/// pitch, yaw (rotations about the body's reference point). One body: "Heave"; several bodies:
/// "<body>__Heave" (Capytaine's multi-body names), in every output (CSV, NetCDF, JSON, report).
#include <array>
#include <string>
#include <vector>

namespace seabem {

inline constexpr std::array<const char*, 6> kDofNames{"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
/// Separator between a body's name and the motion in multi-body DOF names.
inline constexpr const char* kDofSeparator = "__";

/// True for roll, pitch and yaw (units rad, N m) of any body.
inline bool is_rotation(int dof) { return dof % 6 >= 3; }
/// Name of DOF k for the given bodies (one body: the motion's name alone).
std::string dof_name(int dof, const std::vector<std::string>& body_names);
/// All 6 Nb names in DOF order.
std::vector<std::string> dof_names(const std::vector<std::string>& body_names);

}  // namespace seabem
