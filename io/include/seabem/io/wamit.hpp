// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// WAMIT numeric output files (WAMIT User Manual v7, chapter 5 "Output files", section 5.2), as
/// read by BEMIO / WEC-Sim, OpenFAST HydroDyn, OrcaFlex and BEMRosetta (docs/output_formats.md):
///   stem.1    PER I J Abar Bbar              added mass and damping (limits: PER I J Abar)
///   stem.3    PER BETA I |X| Pha Re Im        excitation (diffraction + Froude-Krylov)
///   stem.3fk  stem.3sc                       Froude-Krylov and scattering parts, same columns
///   stem.4    PER BETA I |xi| Pha Re Im       motion RAOs
///   stem.hst  I J Cbar                       hydrostatic stiffness
/// WAMIT's time dependence is exp(+i omega t): every complex value is the CONJUGATE of seabem's
/// (Re kept, Im negated, phase = -arg in degrees). Nondimensionalisation with L = ulen:
///   Abar = A / (rho L^k), Bbar = B / (rho omega L^k), k = 3, 4, 5 for 0, 1, 2 rotational indices;
///   Xbar = X / (rho g A L^m), m = 2 (force) or 3 (moment), per unit wave amplitude A;
///   xibar = xi / (A / L^n), n = 0 (translation) or 1 (rotation, radians);
///   Cbar = C / (rho g L^k), k = 2, 3, 4 for 0, 1, 2 rotational indices.
/// PER = 2 pi / omega (s); PER = -1 is the zero-frequency (infinite-period) limit, PER = 0 the
/// infinite-frequency (zero-period) limit. Modes are numbered 1..6Nb (body b: 6b+1..6b+6).
/// The numeric files have no header line (the readers above expect numbers only); the reference
/// point and axes of the DOFs are stated in stem.out.
#include <filesystem>
#include <string>
#include <vector>

#include "seabem/io/hydro_database.hpp"

namespace seabem::io {

/// Text of the .1 file (added mass / damping), every (I, J) pair, limits first.
std::string wamit_1_text(const HydroDatabase& db);
/// Text of a .3-type file. which = 0: excitation (.3), 1: Froude-Krylov (.3fk), 2: scattering (.3sc).
std::string wamit_3_text(const HydroDatabase& db, int which = 0);
/// Text of the .4 file (motion RAOs); empty when db.raos is empty.
std::string wamit_4_text(const HydroDatabase& db);
/// Text of the .hst file; empty when db.hydrostatic_stiffness is empty.
std::string wamit_hst_text(const HydroDatabase& db);
/// Text of the formatted summary stem.out in WAMIT's layout (WAMIT User Manual v7, section 5.1), as
/// WEC-Sim's BEMIO and BEMRosetta read it: environment and length scale; per body its frame (XBODY,
/// PHIBODY), volume, centres of buoyancy and gravity relative to it, the nondimensional restoring
/// coefficients, the dimensional mass (and external stiffness) matrix; then the limits ("Wave period
/// = infinite" / "= zero"), and per period the nondimensional added mass and damping, diffraction
/// exciting forces and RAOs (modulus and phase in degrees of WAMIT's exp(+i omega t) values) for
/// every heading. Needs db.body_summaries (one per body).
std::string wamit_out_text(const HydroDatabase& db);

/// Writes stem.1, stem.3, stem.3fk, stem.3sc, stem.hst (if C given), stem.4 (if RAOs given) and
/// stem.out (if db.body_summaries is filled), each atomically. Returns the paths written. Throws seabem::Error on
/// inconsistent sizes.
std::vector<std::filesystem::path> write_wamit(const HydroDatabase& db, const std::filesystem::path& stem);

}  // namespace seabem::io
