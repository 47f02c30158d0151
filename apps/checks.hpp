// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The physical-sense checks of `seabem run` before any solve (docs/deck.md, "Checks"), and the
/// final check that every result is a finite number before it is written. Errors are InputErrors
/// at the deck card they concern; warnings go to the run's log, summary.json and the report.
#include <string>
#include <vector>

#include "bodies.hpp"
#include "database.hpp"
#include "deck.hpp"
#include "motions.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {

/// A hull larger than 1 km or smaller than 1 cm across (all zones, after the unit word's scale):
/// a warning that names the likely unit; empty when plausible.
std::string hull_size_warning(const MeshSpec& spec, const Mesh& all_zones);

/// A COG more than 10 times the body's size (its bounding-box diagonal) outside its bounding box:
/// InputError at the COG card (COG 0 0 1e300 made the added mass about it overflow).
void check_cog(const RunConfig& config, const PreparedBody& body);

/// The inertia about the CoG of a prepared body: finite, no negative principal moment and at most one
/// zero one (a line of point masses; a warning), radii of gyration sqrt(I/m) at most 10 times the
/// body's size (InputError at its GYRA/INER card otherwise), and the principal moments satisfying
/// I1 + I2 >= I3 as every real mass distribution does (a warning).
void check_inertia(const RunConfig& config, const PreparedBody& body, std::vector<std::string>& warnings);

/// A body without a waterplane (fully submerged): no hydrostatic restoring in heave (C33 = 0), a
/// warning.
void check_waterplane(const PreparedBody& body, std::vector<std::string>& warnings);

/// Panels crossing each other within a body (a self-intersecting hull, or its meshes interpenetrating)
/// or between bodies (bodies in the same space): InputError (find_intersections).
void check_intersections(const RunConfig& config, const PreparedBodies& bodies);

/// The frequency above which a body's panels are larger than a sixth of the wavelength (at the run's
/// depth), for every way of giving the frequencies: a warning per body when the highest frequency
/// exceeds it.
std::vector<std::string> resolution_warnings(const RunConfig& config, const PreparedBodies& bodies,
                                             const std::vector<double>& omegas);

/// Wave frequencies that pose a wave problem: a wavelength at most 1e7 times the largest body's size
/// (omega 1e-9) and at least the smallest diffracting panel (omega 1e6). InputError at the card that
/// gives the frequencies (FREQ, PERD, HRTZ or WLEN).
void check_frequency_range(const RunConfig& config, const PreparedBodies& bodies, const std::vector<double>& omegas);

/// Post-processing inputs checked before the solve (so that a run never stops after it): the sea
/// states need at least two wave frequencies. InputError at the card.
void check_post_processing(const RunConfig& config, const std::vector<double>& omegas);

/// A solved frequency with a non-finite added mass, damping or excitation becomes a failed frequency
/// whose reason names the quantity, the DOFs and the heading (it is never written as data).
void reject_non_finite(const PreparedBodies& bodies, FrequencyDatabase& database);

/// Throws seabem::Error naming the wave frequency, heading and DOF of the first non-finite RAO.
void require_finite_motions(const PreparedBodies& bodies, const WavePairs& pairs, const Motions& motions);

}  // namespace seabem::app
