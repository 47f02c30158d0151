// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The seabem input deck (docs/deck.md): plain text, one card per line, four-letter keywords,
/// '#' comments, SI units unless a unit is given. Parsed in two steps (CONTRIBUTING.md): raw
/// cards that remember file/line/column, then a typed, validated RunConfig (SI, radians).
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <iosfwd>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "seabem/error.hpp"

namespace seabem {
struct Mesh;
}

namespace seabem::app {

/// One card as written: keyword, its words, and where each stands.
struct RawCard {
  std::string keyword;             ///< upper-cased
  std::vector<std::string> words;  ///< the words after the keyword
  std::vector<int> columns;        ///< 1-based column of each word
  std::filesystem::path file;
  int line = 0;
  int keyword_column = 1;
};

/// Reads and tokenises a deck; throws InputError for unreadable files and unknown keywords
/// (with a "did you mean" hint).
std::vector<RawCard> read_deck_cards(const std::filesystem::path& deck);

/// kNoWordLimit as CardHelp::max_words: a card that takes any number of words.
inline constexpr int kNoWordLimit = -1;

/// One card as the card table describes it. The same table parses the card, so this is what
/// `seabem run --list-cards` prints and what docs/deck.md (and docs/aqwa_decks.md) must list.
struct CardHelp {
  std::string_view keyword;
  int min_words = 0;         ///< words after the keyword (native deck; 0 for AQWA cards)
  int max_words = 0;         ///< kNoWordLimit: no upper bound
  std::string_view values;   ///< the words it takes (AQWA: the fields and their columns)
  std::string_view meaning;  ///< what it does, its values, defaults
  std::string_view example;  ///< one or more examples, separated by ", "
};

/// Every card of the seabem deck, in the table's order.
std::vector<CardHelp> deck_cards();

/// Writes cards as blocks "KEYWORD  values", the meaning wrapped below, then "e.g. example" or,
/// with examples_verbatim (fixed-column cards), each example on a line of its own from column 1.
void print_cards(std::ostream& out, const std::vector<CardHelp>& cards, bool examples_verbatim = false);

enum class FrequencyUnit { RadPerSecond, Period, Hertz, WavelengthOverLength };

/// Where the panels of a mesh file that seabem wrote itself (an AQWA deck's ELMn panels, as .gdf)
/// come from in the user's file, so that every error about them names that file and line, never the
/// intermediate file.
struct MeshOrigin {
  std::filesystem::path file;    ///< the user's file (the AQWA deck)
  int line = 0;                  ///< the card that opens the panels (the ELMn deck header)
  std::string what;              ///< e.g. "structure 2 (deck ELM2)"
  std::vector<int> panel_lines;  ///< per panel of the written file, in its order: the line of its element card
};

struct MeshSpec {
  std::filesystem::path file;                               ///< absolute (resolved relative to the deck)
  std::string format = "auto";                              ///< auto, gdf, dat, pnl, stl, obj, ...
  double length_scale = 1.0;                                ///< 1e-3 for a file in millimetres
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();    ///< MOVE dx dy dz (m)
  double heel_deg = 0, trim_deg = 0;                        ///< ROTA heel trim (deg)
  double yaw_deg = 0;                                       ///< ROTA third word: yaw about z after heel, trim (deg)
  double draft = std::numeric_limits<double>::quiet_NaN();  ///< DRFT: shift so the keel is at z = -draft
  bool split_at_waterline = true;                           ///< ZONE CUT (default) or ZONE ALL (every panel diffracts)
  double remesh_size = 0;                                   ///< RMSH h (m): isotropic remeshing to h first; 0: none
  double remesh_feature_deg = 30;                           ///< RMSH h angle: dihedral angle of a sharp edge (deg)
  double remesh_max_turn_deg =
      0;  ///< RMSH h angle turn: curvature-adapted sizes (RemeshOptions::max_turn_deg); 0: uniform
  int line = 0;
  std::optional<MeshOrigin> origin;  ///< a file written by seabem from the user's file (errors name the latter)
  /// The panels themselves, in metres, given in memory (the Python module) instead of read from
  /// `file` (which then only names them in messages; length_scale does not apply).
  std::shared_ptr<const Mesh> panels;
};

struct BodySpec {
  std::string name = "body";
  std::vector<MeshSpec> meshes;
  double mass = std::numeric_limits<double>::quiet_NaN();  ///< kg (NaN: rho * displaced volume)
  std::optional<Eigen::Vector3d> cog;                      ///< m
  std::optional<Eigen::Vector3d> radii_of_gyration;        ///< kxx, kyy, kzz about the CoG (m)
  std::optional<Eigen::Matrix3d> inertia;                  ///< about the CoG, kg m^2
  int inertia_line = 0;                                    ///< the deck line of its GYRA or INER card
  int cog_line = 0;                                        ///< the deck line of its COG card
  std::optional<Eigen::Matrix3d> gyration_tensor;          ///< inertia about the CoG / mass, m^2 (WAMIT XPRDCT)
  Eigen::Matrix<double, 6, 6> extra_damping = Eigen::Matrix<double, 6, 6>::Zero();  ///< FIDP
  double roll_damping_fraction = 0;                                                 ///< FIDP ROLL fraction of critical
  /// FIDP QROLL: quadratic roll damping b2 (N m s^2/rad^2, moment b2 |roll rate| roll rate),
  /// linearised per sea state, heading and crest for the statistics (roll_linearisation.hpp).
  double quadratic_roll_damping = 0;
  Eigen::Matrix<double, 6, 6> extra_stiffness = Eigen::Matrix<double, 6, 6>::Zero();  ///< FISK
  /// REFP: the point (m) about which coefficients, excitation and RAO rotations are reported, and the
  /// yaw (deg) of the reported DOFs' axes from the global x axis (WAMIT's PHIBODY body axes); unset =
  /// the CoG in the global axes. The solve and the motions stay about the CoG (docs/conventions.md).
  std::optional<Eigen::Vector3d> reference_point;
  double reference_yaw_deg = 0;
  /// FIXD: held fixed (no motion DOFs; it still diffracts and radiates in the coupled solve)
  bool fixed = false;
};

/// A load cut (CUTS card): transverse at a fraction of L from the aft end of the waterline, at x in
/// metres (mesh frame after the deck's transform), or the catamaran centreplane y = 0.
struct CutSpec {
  enum class Kind { Fraction, Metres, Centreplane };
  Kind kind = Kind::Fraction;
  double value = 0.0;
  int line = 0;
};

/// A lumped mass item (PMAS card) of a body's mass distribution for loads.
struct LumpedMassSpec {
  double mass = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  ///< Ixx Iyy Izz about its own CoG, kg m^2
};

/// A strip of distributed mass (MDIS card): x0..x1 (m), mass per metre, section CoG y, z.
struct MassStripSpec {
  double x0 = 0, x1 = 0, mass_per_metre = 0, y = 0, z = 0, k_y = 0, k_z = 0;
};

/// A sea state (SEAS card). kind: ITTC (Hs, T1), BRET (Hs, Tp), JONS (Hs, Tp, gamma), PM (Hs),
/// SS (sea-state number, with the table's Hs and Tp), OCHI (Ochi-Hubble: (Hs, Tp, lambda) per
/// component, one or more).
struct SeaStateSpec {
  std::string kind;
  double hs = 0, period = 0, gamma = 3.3;
  std::vector<std::array<double, 3>> ochi;  ///< OCHI: Hs (m), Tp (s), lambda per component
  int number = 0;
  int line = 0;
};

/// A point of the ship (POIN card) where motions, velocities and accelerations are reported.
/// REFN: resonance refinement (refinement.hpp) on or off (default, for now), the largest number of
/// wave frequencies it adds (MAX, default 24) and the relative change of the significant amplitudes
/// and peaks between rounds that ends it (TOL, default 0.005).
struct RefinementSpec {
  bool on = false;
  int max_added = 24;
  double tolerance = 0.005;
  bool active() const { return on && max_added > 0; }  ///< any frequency may be added
};

/// MCNV: a mesh convergence study (mesh_convergence.hpp, docs/meshing.md): the run's meshes (RMSH h)
/// are the finest of `levels` levels, the others remeshed from the same input at h ratio^k; the
/// coefficients, excitation and RAOs are extrapolated to h -> 0 and a quantity whose estimated
/// error exceeds `tolerance` of its largest value over the frequencies gets a warning.
struct MeshConvergenceSpec {
  int levels = 0;  ///< 0: no study
  double ratio = 1.4142135623730951;
  double tolerance = 0.01;
  bool active() const { return levels >= 2; }
};

struct PointSpec {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct RunConfig {
  std::filesystem::path deck;
  std::string job = "seabem";
  std::string title;
  std::vector<BodySpec> bodies;
  double rho = 1025.0;
  double g = 9.81;
  double depth = std::numeric_limits<double>::infinity();
  double waterline_z = 0.0;              ///< ZLWL
  std::vector<double> frequency_values;  ///< as written
  FrequencyUnit frequency_unit = FrequencyUnit::RadPerSecond;
  double reference_length = std::numeric_limits<double>::quiet_NaN();  ///< LENG (for WLEN); NaN = waterline length
  std::vector<double> headings_deg;                                    ///< direction of propagation, 180 = head seas
  double speed = 0.0;                                                  ///< FWDS, m/s along +x
  /// FSCO: how forward speed enters (docs/motions.md). Panel (default): solved at the encounter
  /// frequencies with the speed terms in the body condition and the pressure. Stf: zero-speed
  /// coefficients at |omega_e| plus the Salvesen-Tuck-Faltinsen (1970) corrections. None: zero-speed
  /// coefficients at |omega_e| without corrections.
  enum class SpeedMethod { Panel, Stf, None };
  SpeedMethod speed_method = SpeedMethod::Panel;
  /// FSCO PANEL DIRECT | TUCK: how the convective pressure term enters the forces
  /// (solver::SpeedPressure): integrated panel by panel, or on the m-terms (Ogilvie-Tuck theorem).
  enum class SpeedPressure { Direct, Tuck };
  SpeedPressure speed_pressure = SpeedPressure::Direct;
  /// FSFL: steady flow of the m-terms and the pressure (FSCO PANEL): the uniform stream -U e_x
  /// (default) or the double-body flow about the hull.
  enum class SteadyFlow { UniformStream, DoubleBody };
  SteadyFlow steady_flow = SteadyFlow::UniformStream;
  /// ENCF: distinct |omega_e| within this relative tolerance are merged into one solve (TOL, default
  /// 1e-6), and at most this many encounter frequencies are solved (MAX, 0 = no bound; with a bound
  /// the tolerance is widened until the count fits).
  double encounter_tolerance = 1e-6;
  int encounter_max = 0;
  /// ILID: irregular-frequency lid. Auto (default): on when the highest (encounter) frequency reaches
  /// the first irregular frequency estimated from the waterplane, else off.
  enum class LidMode { Off, On, Auto };
  LidMode lid = LidMode::Auto;
  std::string symmetry = "auto";  ///< SYMM auto|none|xz|yz|xz+yz
  /// SOLV: dense LU, compressed operators (H-matrices + GMRES) or the automatic choice from the
  /// unknowns per symmetry class (docs/solver.md); the compression tolerance (relative).
  enum class OperatorMode { Auto, Dense, Compressed, Distributed, HierarchicalLu };
  OperatorMode operator_mode = OperatorMode::Auto;
  double compression_tolerance = 1e-6;
  /// HYDR ONLY: hydrodynamic coefficients and excitation only (no motions, loads, statistics);
  /// MCHK OFF: the motions are solved even for a mass far from the displacement (an intended mass).
  bool hydrodynamics_only = false;
  bool mass_check = true;
  /// METH: the 3-D panel method (default) or strip theory (docs/strip.md; strip_run.hpp).
  enum class Method { Panel, Strip };
  Method method = Method::Panel;
  bool strip_lewis = false;  ///< METH STRIP LEWIS: the sections replaced by their Lewis forms
  /// PNLA: wave amplitudes (m) of the pseudo-nonlinear strip theory (heave and pitch in head and
  /// following seas on the instantaneous waterline; OUTD/strip/pseudo_nonlinear.csv), and its
  /// phase steps per encounter period.
  std::vector<double> pseudo_nonlinear_amplitudes;
  int pseudo_nonlinear_steps = 12;
  /// LIMS: which added-mass limits (omega -> 0, omega -> inf) the run computes (default BOTH).
  bool zero_frequency_limit = true;
  bool infinite_frequency_limit = true;
  std::filesystem::path output_dir;           ///< OUTD (absolute)
  std::vector<CutSpec> cuts;                  ///< CUTS
  int distribution_cuts = 0;                  ///< CUTS DIST n: evenly spaced transverse cuts
  double neutral_axis_z = 0.0;                ///< NAXZ, m
  bool load_frame_inertial = false;           ///< LFRM EARTH
  std::vector<LumpedMassSpec> lumped_masses;  ///< PMAS (first body)
  std::vector<MassStripSpec> mass_strips;     ///< MDIS (first body)
  RefinementSpec refinement;                  ///< REFN
  MeshConvergenceSpec mesh_convergence;       ///< MCNV
  std::vector<SeaStateSpec> sea_states;       ///< SEAS
  std::vector<PointSpec> points;              ///< POIN
  double duration_hours = 3.0;                ///< DURA, for the most probable maximum
  double spreading_s = 0.0;                   ///< SPRD s: cos^2s spreading (0 = long-crested)
  std::vector<double> pressure_vtk_omegas;    ///< PVTK: frequencies (rad/s) whose panel pressures go to VTK
  int max_frequencies = 1000;                 ///< NFRQ: the most distinct wave frequencies a deck may give
  std::map<std::string, int> card_lines;      ///< keyword -> line of its first card (for later stages' messages)
  double wamit_ulen = 1.0;                    ///< ULEN: the length scale L of the WAMIT files (m)
  /// External damping / stiffness coupling different bodies (6Nb x 6Nb about the CoGs, zero diagonal
  /// blocks; empty = none): from a WAMIT .frc's EXDAMP / EXSTIF. Added to B_ext, C_ext.
  Eigen::MatrixXd coupling_damping, coupling_stiffness;
  std::vector<std::string> warnings;
};

/// Parses and validates a deck into a RunConfig (SI units). Throws InputError (file:line:column).
RunConfig parse_deck(const std::filesystem::path& deck);
/// The same for a deck's text given in memory: `deck` names it in messages and is the folder that
/// relative paths (MESH, OUTD) start from.
RunConfig parse_deck_text(const std::string& text, const std::filesystem::path& deck);

/// The deck word of a mode (SOLV, ILID, FSFL, FSCO's pressure form), from the parser's own tables.
std::string_view deck_word(RunConfig::OperatorMode mode);
std::string_view deck_word(RunConfig::LidMode mode);
std::string_view deck_word(RunConfig::SteadyFlow flow);
std::string_view deck_word(RunConfig::SpeedPressure pressure);

/// The lines of a text file's contents: LF, CRLF and CR-only line ends, a leading UTF-8 byte-order
/// mark dropped (the seabem deck and the AQWA deck readers).
std::vector<std::string> text_lines(std::string text);

/// Whether a name can be the stem of output files inside OUTD (JOB): not empty, not "." or "..", no
/// folder separators ('/', '\\', ':') and no control characters.
bool is_file_stem(const std::string& name);

/// The card that gives frequencies in this unit: FREQ, PERD, HRTZ or WLEN.
std::string frequency_keyword(FrequencyUnit unit);

/// An InputError at the deck's first card `keyword` (file:line:column, "KEYWORD: message"), or at the
/// deck alone when it has no such card (a default, or a deck read from another format).
InputError deck_error(const RunConfig& config, const std::string& keyword, const std::string& message);

/// The whole-deck checks and defaults parse_deck ends with (also for a config built elsewhere, e.g.
/// a WAMIT run): at least one body with a mesh, frequencies (repeated ones merged with a warning, at
/// most NFRQ distinct), no mesh twice at the same place in a body, headings (default 180) merged modulo
/// 360 with a warning for each duplicate. Errors name config.deck.
void finish_config(RunConfig& config, bool have_frequencies);

/// Headings (deg) with duplicates modulo 360 (within 1e-9 deg) removed, the first kept; each
/// duplicate gets a warning.
std::vector<double> distinct_headings(const std::vector<double>& headings_deg, std::vector<std::string>& warnings);

/// Wave frequencies in rad/s from the deck's values and unit (L for WLEN, depth for dispersion).
std::vector<double> frequencies_rad_s(const RunConfig& config, double length);

/// Levenshtein distance (for "did you mean").
int edit_distance(const std::string& a, const std::string& b);

}  // namespace seabem::app
