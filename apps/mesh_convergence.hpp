// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The mesh convergence study of `seabem run` (deck card MCNV, docs/meshing.md): the run's meshes
/// (RMSH h) are the finest level; each coarser level is remeshed from the same input at h ratio^k
/// and solved on the deck's wave frequencies and headings (without REFN, loads or pressures); every
/// relevant added mass, damping, excitation and RAO amplitude is extrapolated to h -> 0
/// (solver::richardson) frequency by frequency, with the finest level's estimated error and the
/// uncertainty, in mesh_convergence.csv, and a warning names the quantities whose estimated error
/// exceeds the tolerance share of their largest value over the frequencies.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bodies.hpp"
#include "deck.hpp"
#include "motions.hpp"
#include "reference_point.hpp"
#include "run.hpp"
#include "seabem/io/csv_table.hpp"
#include "wave_pairs.hpp"

namespace seabem::app {

/// A quantity takes part when it matters to the motions: a coefficient when its largest |A_ij| (or
/// |B_ij| / omega) over the frequencies reaches this share of sqrt(M_ii M_jj) (the body's mass and
/// inertia), an amplitude when its largest reaches this share of the largest of the same body's
/// translations (or rotations) over every heading. A component zero by symmetry (the yaw of a
/// hemisphere, sway in head seas) is noise, not a result.
inline constexpr double kRelevantShare = 0.01;

/// One level's responses on the deck's wave frequencies.
struct MeshLevel {
  int panels = 0;         ///< wetted panels of every body
  double panel_size = 0;  ///< sqrt(wetted area / panels) over every body (m): the h of the extrapolation
  double seconds = 0;     ///< wall time of the level's meshing and solve
  WavePairs pairs;
  Motions motions;  ///< empty: no motions (HYDR ONLY or a refused mass)
  bool interrupted = false;
};

/// MCNV's demands on the deck, as errors at the MCNV card: every mesh has RMSH.
void check_mesh_convergence(const RunConfig& config);

/// The deck of the coarser level k (1, 2, ...; RMSH sizes times ratio^k) without what a level does not
/// use (REFN, LIMS, CUTS, PVTK) and with its --resume cache in OUTD/frequencies/mesh_level_k.
RunConfig level_config(const RunConfig& config, int k);

/// Prepares and solves one level (its panel counts, pairs and motions).
MeshLevel solve_level(const RunConfig& level_config, const std::vector<double>& omegas, const RunOptions& options);

/// The level record of prepared and solved bodies (the run's own is the finest level).
MeshLevel level_record(const PreparedBodies& bodies, const WavePairs& pairs, const Motions& motions, double seconds);

struct MeshConvergence {
  io::CsvTable table;
  std::vector<std::string> warnings;
  nlohmann::json summary;
};

/// The study of `levels`, coarse to fine, the last the run's own: its pairs at the deck's wave
/// frequencies `omegas` are compared (REFN's added ones are not solved on the coarser levels). In
/// the frames of the other tables (REFP); mass: the run's M about each CoG (kRelevantShare).
MeshConvergence mesh_convergence(const RunConfig& config, const PreparedBodies& bodies,
                                 const std::vector<MeshLevel>& levels, const std::vector<double>& omegas,
                                 const ReportFrames& frames, const Eigen::MatrixXd& mass);

}  // namespace seabem::app
