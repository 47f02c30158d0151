// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Wave-induced sectional loads at cuts (theory in docs/loads.md).
///
/// A cut divides one rigid body into two parts by a plane: transverse x = const (monohulls,
/// catamaran demihulls) or longitudinal y = const (the centreplane of a catamaran cross-deck).
/// The load reported for a cut is the resultant, on the part on the chosen side, of every
/// first-order external force minus the part's inertia force:
///   L = -int_P p_dyn N_c dS + L_hydrostatic + L_gravity + omega^2 M_P,c xi_c
/// (N_c the generalised normal about the cut's moment point c), i.e. the force and moment that the
/// other part transmits through the cut, with the sign flipped (the load of that side). The two
/// sides give equal and opposite loads; over the whole body L is the residual of the equation of
/// motion. Panels crossing the plane are split exactly at it (each piece keeps its panel's pressure).
///
/// At forward speed the pressures are those of the solver's forward-speed solve (solver::wave_pressures:
/// p = rho (i omega_e phi + U dphi/dx), or with SpeedPressure::Tuck a part on the m-terms) and the
/// inertia is omega_e^2 M_P,c xi_c, omega_e the pair's signed encounter frequency.
/// Conventions (docs/conventions.md): exp(-i omega t), p = i omega rho phi, normals into the fluid,
/// x fwd / y port / z up, loads per metre of wave amplitude, phase relative to the incident wave at
/// the origin. Components (Fx, Fy, Fz, Mx, My, Mz) in body axes about a body-fixed point (default) or
/// in earth axes (Frame::Inertial).
#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "seabem/mesh/mesh.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::loads {

using cplx = std::complex<double>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// ---- cuts ----------------------------------------------------------------------------------

/// A cutting plane. Transverse: x = position (m). Longitudinal: y = position (m, 0 = centreplane).
struct Cut {
  enum class Kind { Transverse, Longitudinal };
  Kind kind = Kind::Transverse;
  double position = 0.0;  ///< m, in the mesh frame.
  /// Point the moments are taken about (body-fixed), m. Empty: on the cut plane at the section's
  /// centroid (transverse: y of the wetted section's area centroid; longitudinal: x of the body's
  /// centre of buoyancy), z = LoadSettings::neutral_axis_z.
  std::optional<Vec3> moment_point;
  std::string name;
};

/// Which part's loads are reported: Negative = the part with coordinate < position (aft part of a
/// transverse cut, starboard part of a longitudinal cut), Positive = the other part.
enum class Side { Negative, Positive };

/// Axes of the reported components. Body: body-fixed axes, moments about the body-fixed moment
/// point (what structural engineers use). Inertial: earth-fixed axes; differs from Body by
/// theta x (the part's still-water load) at first order.
enum class Frame { Body, Inertial };

/// Component names, naval-architecture style, for a transverse cut: longitudinal force, horizontal
/// shear, vertical shear, torsion, vertical bending, horizontal bending; for a longitudinal cut:
/// longitudinal force, transverse (split) force, vertical shear, transverse (roll) bending,
/// pitch-connecting moment, yaw-splitting moment.
const std::array<std::string, 6>& component_names(Cut::Kind kind);

/// Transverse cut at x = x_aft + fraction L of the waterline (x-extent of the panels touching z = 0
/// among `panels`, all panels if empty) of `hull`.
Cut transverse_cut_at_fraction(const Mesh& hull, double fraction, const std::vector<int>& panels = {});
/// count transverse cuts evenly spaced over the waterline length, at fractions (i + 0.5) / count.
std::vector<Cut> evenly_spaced_cuts(const Mesh& hull, int count, const std::vector<int>& panels = {});

// ---- mass distributions -------------------------------------------------------------------

/// Mass, centre of gravity and inertia tensor about the centre of gravity.
struct MassProperties {
  double mass = 0.0;                                  ///< kg
  Vec3 cog = Vec3::Zero();                            ///< m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m^2, about cog
};

/// A lumped mass item (WAMIT/AQWA PMAS style): its own inertia about its own CoG. At a cut it
/// belongs wholly to the side of its CoG (half to each side when the CoG lies on the plane).
struct LumpedMass {
  double mass = 0.0;                                  ///< kg
  Vec3 position = Vec3::Zero();                       ///< m, its CoG
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m^2, about its own CoG
  std::string name;
};

/// A strip of mass spread uniformly along x over [x_begin, x_end] at (y, z), with the cross-section
/// mass radii of gyration k_y, k_z (about the strip's own axis: mean of (y - y_c)^2 and (z - z_c)^2
/// over the section mass). A transverse cut splits it in proportion to length.
/// Own inertia of a piece of length l and mass m: Ixx = m (k_y^2 + k_z^2),
/// Iyy = m (l^2/12 + k_z^2), Izz = m (l^2/12 + k_y^2).
struct MassStrip {
  double x_begin = 0.0, x_end = 0.0;  ///< m, x_begin < x_end
  double mass_per_metre = 0.0;        ///< kg/m
  double y = 0.0, z = 0.0;            ///< m, CoG of the section
  double k_y = 0.0, k_z = 0.0;        ///< m
};

struct MassDistribution {
  std::vector<LumpedMass> lumped;
  std::vector<MassStrip> strips;
  std::vector<std::string> warnings;  ///< from its construction (e.g. an inertia it could not match)
};

/// Total mass properties of a distribution.
MassProperties mass_properties(const MassDistribution& mass);
/// Mass properties of the part of the distribution on one side of a cut.
MassProperties mass_properties(const MassDistribution& mass, const Cut& cut, Side side);
/// 6 x 6 rigid-body mass matrix of the distribution about the reference point (for motion_rao).
Matrix6 mass_matrix(const MassDistribution& mass, const Vec3& reference_point);

/// Default model (c): the body mass spread along x in proportion to the submerged sectional area
/// (`strips` slices of equal length over the hull's x-extent; each slice a MassStrip at the slice's
/// centre of buoyancy y and at the body's CoG height z_G). A body that does not cross y = 0 (a
/// catamaran) gets one strip per slice and side of y = 0. One k_z for all strips is chosen to match
/// the body's pitch inertia Iyy and one k_y to match its roll inertia Ixx (Izz then follows,
/// Izz = Ixx + Iyy - 2 m k_z^2; a mismatch is reported by check_mass). panels: the body's panels in
/// hull (empty = all).
MassDistribution mass_from_sectional_area(const Mesh& hull, const MassProperties& body, int strips = 40,
                                          const std::vector<int>& panels = {});

/// Model (b) from a table: stations x_0 < ... < x_n and, per interval i, mass per metre, y, z and
/// the section radii of gyration (piecewise-constant strips).
MassDistribution mass_from_table(std::span<const double> stations, std::span<const double> mass_per_metre,
                                 std::span<const double> y, std::span<const double> z, std::span<const double> k_y = {},
                                 std::span<const double> k_z = {});

struct MassCheck {
  double mass_error = 0;              ///< |m_d - m| / m
  double cog_error = 0;               ///< |g_d - g| / length
  double inertia_error = 0;           ///< ||I_d - I||_F / ||I||_F (about each one's own CoG)
  std::vector<std::string> warnings;  ///< one line per quantity beyond the tolerance
  bool ok() const { return warnings.empty(); }
};

/// Compares a distribution with the rigid body's mass properties. length (m) scales the CoG error
/// (0: the body's radius of gyration sqrt(trace I / (2 m))).
MassCheck check_mass(const MassDistribution& mass, const MassProperties& body, double tolerance = 0.01,
                     double length = 0.0);

// ---- loads ---------------------------------------------------------------------------------

struct LoadSettings {
  double rho = 1025.0;          ///< kg/m^3 (use the solver's)
  double g = 9.81;              ///< m/s^2
  double neutral_axis_z = 0.0;  ///< m, z of the default moment points
  Side side = Side::Negative;   ///< which part's loads are reported
  Frame frame = Frame::Body;
};

/// One cut's loads at one frequency, n_headings x 6 complex (Fx Fy Fz Mx My Mz), N/m and N m/m,
/// and their parts (same shape): load = pressure terms + hydrostatic + gravity + inertia (+ the
/// inertial-frame rotation term when Frame::Inertial).
struct CutLoads {
  Cut cut;  ///< with moment_point filled in
  Side side = Side::Negative;
  Eigen::MatrixXcd load;            ///< total
  Eigen::MatrixXcd froude_krylov;   ///< -int p_incident N dS
  Eigen::MatrixXcd diffraction;     ///< -int p_diffraction N dS
  Eigen::MatrixXcd radiation;       ///< -int p_radiation N dS (from the RAOs)
  Eigen::MatrixXcd hydrostatic;     ///< -int (-rho g dz) N dS, dz the heave of each point (exact integral)
  Eigen::MatrixXcd gravity;         ///< the part's weight seen in body axes (Body frame)
  Eigen::MatrixXcd inertia;         ///< omega^2 M_P,c xi_c (minus the inertia force)
  Eigen::MatrixXcd frame_rotation;  ///< theta x still-water load (Frame::Inertial only; else zero)
  /// The part's share of the external forces that act on the whole body without a place (FIDP
  /// damping, FISK stiffness): the whole-body force F_ext spread like the inertia, M_P,c T M^-1 F_ext
  /// (docs/loads.md); zero when evaluate() is given none.
  Eigen::MatrixXcd external;
  Vector6 still_water = Vector6::Zero();  ///< still-water load of the part (pressure + weight), N, N m
  MassProperties part_mass;               ///< mass properties of the part
};

struct FrequencyLoads {
  double omega = 0;  ///< rad/s: the result's omega, or the signed encounter frequency of one pair
  std::vector<CutLoads> cuts;
};

/// Geometry prepared once for a body and a set of cuts (panel pieces, hydrostatic integrals, part
/// masses), evaluated at any number of frequencies.
class LoadModel {
 public:
  /// hull: Solver::hull_mesh(); hull_body: Solver::hull_body(); body: which body is cut;
  /// reference_point: that body's reference point (motions are about it).
  LoadModel(const Mesh& hull, const Eigen::VectorXi& hull_body, int body, const Vec3& reference_point,
            MassDistribution mass, std::vector<Cut> cuts, LoadSettings settings = {});
  /// Same from a solver (its hull mesh, body labels and settings' rho and g).
  LoadModel(const solver::Solver& solver, int body, const Vec3& reference_point, MassDistribution mass,
            std::vector<Cut> cuts, LoadSettings settings = {});

  /// Loads of one (wave, encounter) pair: its panel pressures in its own time dependence
  /// exp(-i omega_e t) (solver::wave_pressures) and its RAOs (1 x 6Nb, m/m and rad/m). One row per cut.
  /// external: the force and moment (1 x 6, about the reference point, body axes, per metre of
  /// wave amplitude) of the external damping and stiffness on this body, (i omega_e B_ext - C_ext)
  /// xi, spread over the parts like the inertia; empty: none.
  FrequencyLoads evaluate(const solver::WavePressures& pressures, const Eigen::RowVectorXcd& rao,
                          const Eigen::RowVectorXcd& external = {}) const;
  /// The loads of several pairs (one row each, in order) as one record of as many rows.
  static FrequencyLoads stack_rows(double omega, std::span<const FrequencyLoads> rows);
  /// Every row of a result: rao n_rows x 6Nb (solver::motion_rao), result with panel pressures.
  FrequencyLoads evaluate(const solver::FrequencyResult& result, const Eigen::MatrixXcd& rao) const;
  /// Every frequency in turn: raos[i] belongs to results[i] (failed frequencies are skipped).
  std::vector<FrequencyLoads> evaluate(std::span<const solver::FrequencyResult> results,
                                       std::span<const Eigen::MatrixXcd> raos) const;

  /// Whole-body hydrostatic + gravity restoring matrix about the reference point, 6 x 6, from the
  /// same panel integrals as the loads (body axes; the hydrostatic pressure integrated exactly over
  /// each panel's triangles). For a body in equilibrium (m = rho V, x_G = x_B, y_G = y_B) on a
  /// surface closed by the waterplane it equals compute_hydrostatics' stiffness to rounding, so a
  /// motion solve with either (and mass_matrix) leaves no whole-body load.
  Matrix6 restoring_matrix() const;
  /// mass_matrix(distribution, reference point).
  Matrix6 mass_matrix() const;
  /// The cuts with their moment points filled in.
  const std::vector<Cut>& cuts() const { return cuts_; }
  const MassDistribution& mass() const { return mass_; }
  const LoadSettings& settings() const { return settings_; }

  /// Per cut: the panels (indices into hull) with a piece on the chosen side, their area weights
  /// (m^2, the piece areas scaled so that a whole panel has its stored area) — for tests.
  struct Section {
    std::vector<int> panels;
    Eigen::VectorXd weights;           ///< K: area of each panel's piece on the side (m^2)
    Eigen::MatrixXd weighted_normals;  ///< K x 6: area-weighted generalised normals about the moment point
    /// Load of the first-order hydrostatic pressure -rho g dz per unit motion (heave, roll, pitch
    /// about the reference point; moments about the cut's moment point), body axes: dz is linear in
    /// position, so it is integrated exactly from each piece's area and first and second moments.
    Matrix6 hydrostatic = Matrix6::Zero();
    Vector6 still_water_pressure = Vector6::Zero();
    MassProperties part_mass;
  };
  const std::vector<Section>& sections() const { return sections_; }

 private:
  Section make_section(const Cut& cut, Side side, bool whole_body) const;
  CutLoads cut_loads(std::size_t cut, const solver::WavePressures& p, const Eigen::RowVectorXcd& rao,
                     const Eigen::RowVectorXcd& external) const;
  Mesh hull_;
  std::vector<int> body_panels_;
  int body_ = 0;
  int dof_count_ = 6;
  Vec3 reference_point_ = Vec3::Zero();
  Eigen::MatrixXd m_terms_;  ///< hull x 6: this body's steady-flow m-terms per unit U (solver's), for Tuck pressures
  MassDistribution mass_;
  Matrix6 mass_inverse_ = Matrix6::Zero();  ///< of mass_matrix() (zero without a mass)
  std::vector<Cut> cuts_;
  LoadSettings settings_;
  std::vector<Section> sections_;
  Section whole_;
};

/// Loads along the length: evenly_spaced_cuts(count) evaluated (convenience).
std::vector<Cut> load_distribution_cuts(const Mesh& hull, int count, const std::vector<int>& panels = {});

/// Nondimensional loads of the reference study: forces SF L / (rho g V A), moments BM / (rho g V A)
/// (loads per metre of wave amplitude A; L length, V displaced volume). n x 6 in, n x 6 out.
Eigen::MatrixXcd nondimensional(const Eigen::MatrixXcd& load, double rho, double g, double volume, double length);

/// A loads table as CSV text: one row per frequency, heading, cut and component (omega, heading_deg,
/// cut, x or y position, component, re, im, abs, phase_deg). headings in rad.
std::string loads_csv(std::span<const FrequencyLoads> loads, std::span<const double> headings);

// ---- geometry (exposed for tests) -----------------------------------------------------------

/// A planar convex polygon (the pieces of a triangle clipped by axis-aligned planes), m.
using Polygon = std::vector<Vec3>;
/// Splits a planar convex polygon by the plane x[axis] = value into the parts below and above
/// (exact side tests; crossing points interpolated from the lower endpoint and snapped onto the
/// plane). A polygon lying in the plane goes to `below`.
void clip_polygon(const Polygon& polygon, int axis, double value, Polygon& below, Polygon& above);
/// Area of a planar polygon, m^2.
double polygon_area(const Polygon& polygon);

}  // namespace seabem::loads
