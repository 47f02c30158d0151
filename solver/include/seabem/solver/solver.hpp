// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Radiation-diffraction panel solver (constant panels, collocation at centroids), source
/// distribution ("indirect") formulation as Capytaine's default (docs/solver.md):
///   phi(x) = -(1/(4 pi)) int sigma G dS,    dphi/dn = c sigma - (1/(4 pi)) D sigma  on the body,
/// c = 1/2 (1 for a lid panel lying on z = 0, whose free-surface image doubles the jump).
/// Conventions (docs/conventions.md): normals into the fluid, exp(-i omega t), p = i omega rho phi,
/// F_i = -int p n_i dS; A_ij = -rho Re int phi_j n_i dS, B_ij = -omega rho Im int phi_j n_i dS for
/// phi_j the potential of unit velocity of DOF j; excitation per metre of wave amplitude, phase
/// relative to the incident wave at the origin; headings = direction of propagation (radians).
///
/// DOF order: body 0 surge, sway, heave, roll, pitch, yaw, then body 1 ..., i.e. 6 Nb DOFs;
/// rotations about each body's reference point.
#include <Eigen/Core>
#include <atomic>
#include <complex>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/green/green.hpp"
#include "seabem/mesh/mesh.hpp"
#include "seabem/solver/linear_solver.hpp"

namespace seabem::solver {

using cplx = std::complex<double>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// A rigid body with 6 DOFs: its wetted panels (one or several disjoint hulls, e.g. a catamaran's
/// demihulls) and the reference point for rotations and moments. Panels tagged Zone::Lid are used
/// as its irregular-frequency lid; Zone::NonDiffracting panels are ignored. A mesh with
/// mesh.symmetry set is a half (quarter) mesh standing for the full body.
struct RigidBody {
  std::string name;
  Mesh mesh;
  Vec3 reference_point = Vec3::Zero();  ///< m
};

/// A regular wave seen from the body: wave frequency omega (rad/s) and direction of propagation
/// beta (rad, pi = head seas).
struct WaveCase {
  double omega = 0;
  double beta = 0;
};

/// Steady flow about the body advancing at speed U along +x, seen in the axes moving with it
/// (docs/motions.md): the m-terms of the radiation body condition and the convective term of the
/// pressure come from it.
enum class SteadyFlow {
  UniformStream,  ///< W = -U e_x (Timman-Newman; Capytaine's forward speed): m_5 = n_3, m_6 = -n_2
  DoubleBody,     ///< W = grad(-U x + phi_s), phi_s the double-body flow (rigid free surface)
};

/// How the convective part of the pressure at speed, -rho W . grad phi, enters the forces
/// (docs/motions.md).
enum class SpeedPressure {
  /// Integrated panel by panel with dphi/dx from the source strengths (Capytaine's forward speed):
  /// the exact integral of the linearised pressure over the mean hull.
  Direct,
  /// Moved onto the m-terms by the Ogilvie-Tuck theorem, int n_i (W . grad phi) dS = -int m_i phi dS
  /// with the waterline integrals dropped (as strip theory does): F_i = -rho int (i omega_e phi n_i +
  /// U phi m_i) dS. Satisfies the Timman-Newman relations A_ij(U) = A_ji(-U) to the reciprocity of
  /// the zero-speed solve; closer to Journee's Wigley experiments near the heave-pitch resonance.
  Tuck,
};

/// One forward-speed problem: the radiation and diffraction problems whose encounter frequency
/// has modulus omega_e, solved together with the zero-speed free-surface Green function at
/// omega_e (one factorisation). Every wave must satisfy |omega - k(omega) U cos(beta)| = omega_e
/// (to the caller's merging tolerance: the solver uses each wave's own omega_e in its pressure).
struct EncounterProblem {
  double omega_e = 0;           ///< rad/s, > 0
  double speed = 0;             ///< U, m/s along +x (0 = the zero-speed problem at omega_e)
  std::vector<WaveCase> waves;  ///< diffraction problems (empty: radiation only)
};

/// The encounter-frequency problems of a run at forward speed (docs/motions.md). Every (wave
/// frequency, heading) pair has its signed omega_e = omega - k(omega) U cos(beta); pairs with
/// |omega_e| < min_ratio omega (a wave keeping pace with the ship: no linear response) are left
/// out and listed; the others are sorted by |omega_e| and grouped, a group spanning at most a
/// relative `tolerance` of its smallest member, each group one EncounterProblem at the middle of its
/// range with every pair of the group as a wave. With max_problems > 0 the tolerance is doubled
/// until at most that many groups remain (as AQWA bounds its encounter frequencies). Zero speed:
/// one problem per wave frequency with every heading.
struct EncounterPlan {
  struct Pair {
    std::size_t frequency = 0, heading = 0;  ///< indices into the omegas and headings given
    double omega = 0, beta = 0, wavenumber = 0;
    double omega_e = 0;  ///< signed, exact for this pair
    int problem = -1;    ///< index into problems (-1: left out)
    int row = -1;        ///< the pair's wave row in that problem's result
  };
  std::vector<Pair> pairs;                 ///< frequency-major, headings in order
  std::vector<EncounterProblem> problems;  ///< ascending omega_e
  std::vector<std::size_t> left_out;       ///< pairs with |omega_e| < min_ratio omega
  double tolerance = 0;                    ///< the merging tolerance used
};
EncounterPlan plan_encounter_problems(std::span<const double> omegas, std::span<const double> headings, double speed,
                                      double g, double depth, double tolerance = 1e-6, int max_problems = 0,
                                      double min_ratio = 0.02);

/// Progress report (stage, index, count): ("assembly", 0, 1) once per frequency,
/// ("factorisation" | "solve", parity class, number of classes), and ("frequency done", i, n)
/// from solve(omegas). Called from the calling thread only, never from OpenMP workers.
using ProgressCallback = std::function<void(const std::string& stage, int index, int count)>;

/// Thrown by Solver::solve and solve_limit when SolverSettings::cancel is set: the problem in
/// progress was abandoned (no result).
class Cancelled : public Error {
 public:
  Cancelled() : Error("seabem: the problem in progress was abandoned (interrupt)") {}
};

/// How the influence operators are stored and the systems solved (docs/solver.md).
enum class OperatorKind {
  Dense,       ///< full matrices, LU (SolverSettings::linear_solver): memory 40 N^2/m bytes, time N^3
  Compressed,  ///< H-matrices (ACA) + GMRES preconditioned by a sparse near-field LU (UMFPACK)
  Automatic,   ///< Compressed from CompressionSettings::automatic_from unknowns per class, else Dense
  /// Compressed, each frequency's operators shared out over the MPI ranks (PETSc GMRES, MUMPS LU of
  /// the near field; seabem/solver/distributed.hpp): every rank must call Solver::solve for the same
  /// problems in the same order. The other entry points (solve_limit) solve on the caller alone.
  Distributed,
  /// Compressed, each class's system solved directly by hmat-oss's H-LU (seabem/solver/
  /// hierarchical_lu.hpp) instead of GMRES: for systems GMRES does not converge on; one thread,
  /// about N^2 time.
  HierarchicalLu,
};

/// Settings of the compressed operators and of their iterative solve.
struct CompressionSettings {
  double tolerance = 1e-6;        ///< ACA / SVD truncation, relative, per low-rank block
  double eta = 2.0;               ///< admissibility: min(diam) <= eta * distance
  int leaf_size = 48;             ///< panels per cluster-tree leaf
  double gmres_tolerance = 1e-8;  ///< relative residual of every right-hand side
  int gmres_restart = 60;
  int gmres_max_iterations = 600;
  /// Preconditioner: the entries of the system matrix between panels whose centroids are within
  /// near_radius (r_i + r_j) (r the panel radii), factorised by UMFPACK.
  double near_radius = 3.0;
  /// OperatorKind::Automatic switches to compressed operators from this many unknowns per class
  /// (where they become faster on the catamaran: bench/RESULTS.md).
  int automatic_from = 5000;
};

struct SolverSettings {
  double rho = 1025.0;                                     ///< kg/m^3
  double g = 9.81;                                         ///< m/s^2
  double depth = std::numeric_limits<double>::infinity();  ///< m; inf = deep water
  std::vector<double> headings;                            ///< rad, direction of propagation
  /// Use the symmetry declared by the meshes (half meshes) or, if detect_symmetry, found on full
  /// meshes (xz: y -> -y, yz: x -> -x). Off: solve the full expanded mesh.
  bool use_symmetry = true;
  bool detect_symmetry = true;
  /// The planes the solver may use (deck card SYMM): a plane left out is not used even when a
  /// mesh declares it (a declared half mesh is then solved expanded).
  Symmetry allowed_planes{true, true};
  double symmetry_tolerance = 1e-6;  ///< relative to the mesh size, for detection
  /// Irregular-frequency removal: add an interior free-surface lid to every hull that has none
  /// (generated from the waterline; panels already tagged Zone::Lid are always used).
  bool lid = false;
  double lid_z = 0.0;           ///< m; the generated lid's height (<= 0)
  double lid_panel_size = 0.0;  ///< m; 0 = the mean size of the hull panels at the waterline
  /// Gap between the waterline and the lid rim, in lid panel sizes. With the rim on the waterline
  /// the lid sources sit next to the waterline collocation points and shift the results by up
  /// to 2 % (hemisphere n2048, surge damping); half a panel brings them within 0.4 % of
  /// Capytaine with its lid (whose cells inside the waterline leave a similar gap).
  double lid_inset = 0.5;
  OperatorKind operator_kind = OperatorKind::Automatic;
  CompressionSettings compression;
  LinearSolverKind linear_solver = LinearSolverKind::MixedLu;  // double-accurate, ~1.7x faster LU
  int block_size = 64;                                         ///< rows/columns per influence block (OpenMP unit)
  /// Keep the frequency-independent part of the influence matrices (1/r + images, real), computed
  /// at the second frequency, and reuse it at the later ones when it needs at most this many GiB
  /// (16 N^2/m bytes for N unknowns and m symmetry classes; a one-frequency run keeps nothing);
  /// 0 = recompute it at every frequency.
  double static_cache_gib = 4.0;
  bool haskind = true;                                   ///< also compute the Haskind excitation
  bool kochin = true;                                    ///< far-field (Kochin) damping (deep and finite depth)
  int kochin_angles = 180;                               ///< angles over [0, 2 pi) for the far-field integral
  bool keep_panel_values = true;                         ///< keep panel potentials and pressures (loads/ needs them)
  SteadyFlow steady_flow = SteadyFlow::UniformStream;    ///< for problems with speed > 0
  SpeedPressure speed_pressure = SpeedPressure::Direct;  ///< for problems with speed > 0
  double far_field_ratio = 0;                            ///< passed to GreenSettings
  /// Green function factory (empty = green::make_green_function): swaps the Green function, e.g.
  /// for tests or another wave-term method.
  std::function<std::unique_ptr<green::GreenFunction>(const green::GreenSettings&)> green_factory;
  ProgressCallback progress;
  /// Cooperative cancellation (e.g. a second Ctrl-C): when it points to true, the problem in
  /// progress is abandoned at the next check and solve() throws Cancelled. Checked by every tile of
  /// the influence assembly and of the directional derivatives, before and after each LU and after
  /// the forces: one relaxed atomic load each. An LU itself runs to its end (3840 unknowns:
  /// docs/performance.md).
  const std::atomic<bool>* cancel = nullptr;
};

/// Results at one frequency (a plain record). Matrices are 6Nb x 6Nb (row = force DOF i,
/// column = moving DOF j); force arrays n_waves x 6Nb complex, per metre of wave amplitude.
struct FrequencyResult {
  double omega = 0;       ///< rad/s (0 / inf for the limits); with speed: |omega_e|
  double wavenumber = 0;  ///< k0 at omega, 1/m (deep: K = omega^2/g)
  double speed = 0;       ///< U, m/s (the coefficients and forces include its terms)
  /// The wave of each row of the force arrays and its signed encounter frequency
  /// omega_e = omega - k U cos(beta) (rad/s); the row's complex amplitudes are for
  /// exp(-i omega_e t). solve(omega): one row per heading of the settings, omega_e = omega.
  std::vector<WaveCase> waves;
  std::vector<double> encounter_omega;
  green::Kind kind = green::Kind::Wave;
  bool ok = false;
  std::string error;               ///< why the frequency failed (ok == false)
  Eigen::MatrixXd added_mass;      ///< kg, kg m, kg m^2
  Eigen::MatrixXd damping;         ///< kg/s, ...
  Eigen::MatrixXd kochin_damping;  ///< far-field (energy-flux) damping; empty if settings.kochin off or limits
  Eigen::MatrixXcd froude_krylov;  ///< N/m, N m/m
  Eigen::MatrixXcd diffraction;
  Eigen::MatrixXcd excitation;  ///< froude_krylov + diffraction
  Eigen::MatrixXcd haskind;     ///< excitation from the radiation potentials (Haskind relation)
  /// Panel values on Solver::hull_mesh() (full body, hull panels only), N_hull rows:
  Eigen::MatrixXcd radiation_potential;    ///< N x 6Nb, m^2/s per (m/s or rad/s)
  Eigen::MatrixXcd diffraction_potential;  ///< N x n_headings, scattered part, m^2/s per m
  Eigen::MatrixXcd incident_potential;     ///< N x n_headings, m^2/s per m
  /// Panel pressures (same rows), p = rho (i omega_e phi - W . grad phi), W the steady flow
  /// (uniform stream: rho (i omega_e phi + U dphi/dx)):
  Eigen::MatrixXcd radiation_pressure;    ///< N x 6Nb, Pa per unit displacement (m, rad), at +omega
  Eigen::MatrixXcd incident_pressure;     ///< N x n_waves, Pa per m of wave amplitude, each row's omega_e
  Eigen::MatrixXcd diffraction_pressure;  ///< N x n_waves, Pa per m, each row's omega_e
  /// SpeedPressure::Tuck: the part of each panel's force carried by the m-terms (Pa, same shapes):
  /// F_i = -sum_f a_f (p_f n_i,f + q_f m_i,f), m per unit U (Solver::m_terms()); empty otherwise.
  Eigen::MatrixXcd radiation_m_pressure, diffraction_m_pressure;
  int unknowns = 0;  ///< size of each linear system solved
  int systems = 0;   ///< number of (parity) systems
  double assembly_seconds = 0, factorisation_seconds = 0, solve_seconds = 0;
  bool static_part_reused = false;  ///< the 1/r + images part came from an earlier frequency
  /// Compressed operators: the method, the most GMRES iterations and the largest final relative
  /// residual over the classes, and the operators' and preconditioners' memory (bytes).
  std::string method;
  int iterations = 0;
  double residual = 0;
  double operator_bytes = 0;
};

/// The memory the solver holds at its peak, by part, in bytes (docs/performance.md): n = N/m unknowns
/// per parity class, m classes, N_h hull panels.
struct MemoryEstimate {
  double influence = 0;        ///< S and D of every class: 32 n^2 m (complex double), kept for the run
  double factor = 0;           ///< the linear solver's own storage: mixed LU 8 n^2 m, Eigen LU 16 n^2 m, LAPACK 0
  double factor_fallback = 0;  ///< more when the mixed LU falls back to double precision: 8 n^2 m
  double static_part = 0;      ///< the kept 1/r + images part, 16 n^2 m (more than one problem, static_cache_gib)
  double gradient_static = 0;  ///< forward speed, direct pressure: 8 m N_h n
  double scratch = 0;          ///< right-hand sides, solutions, panel values of one problem, tile scratch per thread
  double per_result = 0;       ///< what each FrequencyResult keeps (panel values with keep_panel_values)
  /// Compressed operators (then influence, factor and static_part are 0): the H-matrices of one
  /// class and the near-field LU, estimated from the block partition (dense blocks exactly); with
  /// OperatorKind::Distributed, one rank's share.
  double compressed = 0;
  /// Everything for `problems` problems whose results are all kept, without the fallback.
  double total(int problems) const {
    return influence + factor + static_part + gradient_static + compressed + scratch + per_result * problems;
  }
};

/// Whether settings choose the compressed operators for this many unknowns per class.
bool uses_compressed_operators(const SolverSettings& settings, int unknowns);

/// The problem geometry, prepared once and then solved at any number of frequencies.
class Solver {
 public:
  Solver(std::vector<RigidBody> bodies, SolverSettings settings);
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  /// One frequency, omega > 0 rad/s, every heading of the settings, zero speed. A numerical
  /// failure is recorded in the result (ok = false).
  FrequencyResult solve(double omega) const;
  /// One encounter frequency at forward speed (speed 0: the same as solve(omega_e) with the
  /// problem's waves). Radiation: body condition dphi_j/dn = -i omega_e n_j + U m_j per unit
  /// displacement; diffraction of each wave with the incident wave at its own omega and k(omega),
  /// time-reversed (complex conjugate) when its omega_e < 0; pressure rho (i omega_e phi - W . grad phi)
  /// with grad phi from the source strengths and the Green function's gradient; A = Re F / omega_e^2,
  /// B = Im F / omega_e (F per unit displacement). No Haskind or far-field damping at speed.
  FrequencyResult solve(const EncounterProblem& problem) const;
  /// The same on this process alone, also with OperatorKind::Distributed (then compressed here).
  FrequencyResult solve_alone(const EncounterProblem& problem) const;
  /// Every frequency in turn (progress reported through settings.progress).
  std::vector<FrequencyResult> solve(std::span<const double> omegas) const;
  /// Added mass limits: kind = ZeroFrequency (omega -> 0) or InfiniteFrequency (omega -> inf);
  /// also Kind::Rankine (unbounded fluid, no free surface) for tests. B = 0, no excitation.
  /// (finite depth: InfiniteFrequency by the image series of docs/green_rankine.md; ZeroFrequency
  /// is not implemented and gives ok = false.)
  FrequencyResult solve_limit(green::Kind kind) const;

  /// The memory of solving `problems` problems with `waves` waves each on `threads` threads
  /// (speed: with forward speed, whose direct pressure keeps a gradient part).
  MemoryEstimate memory_estimate(int problems, int waves, int threads, bool speed) const;

  int dof_count() const;
  /// Whether the compressed operators are used (SolverSettings::operator_kind).
  bool compressed() const;
  /// The full (expanded) hull panels of every body, in the order of the results' panel arrays.
  const Mesh& hull_mesh() const;
  /// Body index of each hull_mesh() panel.
  const Eigen::VectorXi& hull_body() const;
  /// The panels actually solved (half/quarter mesh with symmetry, hull + lid).
  const Mesh& solved_mesh() const;
  /// The symmetry used (after declaration or detection).
  Symmetry symmetry() const;
  const SolverSettings& settings() const;
  /// Generalised normals (n, (x - x_ref) x n) of every hull_mesh() panel, N x 6Nb.
  const Eigen::MatrixXd& generalised_normals() const;
  /// m-terms of the steady flow per unit speed on every hull_mesh() panel, N x 6Nb (uniform stream:
  /// (0, 0, 0, 0, n_3, -n_2) for each body).
  const Eigen::MatrixXd& m_terms() const;
  /// The steady flow W / U at every hull_mesh() panel centroid, N x 3 (body axes; the uniform stream
  /// is (-1, 0, 0); the double-body flow is tangent to the hull).
  const Points& steady_velocity() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// ---- helpers ---------------------------------------------------------------------------------

/// Panel pressures p = i omega rho phi (Pa per unit velocity or wave amplitude) from panel
/// potentials (e.g. FrequencyResult::radiation_potential), same shape.
inline Eigen::MatrixXcd panel_pressure(const Eigen::MatrixXcd& potential, double omega, double rho) {
  return cplx(0.0, omega * rho) * potential;
}

/// The panel pressures of one (wave, encounter) row of a result, in that row's time dependence
/// exp(-i omega_e t): the radiation pressures are complex-conjugated when omega_e < 0 (time
/// reversal of the problem solved at |omega_e|, docs/motions.md).
struct WavePressures {
  double omega_e = 0;                      ///< signed encounter frequency, rad/s
  Eigen::MatrixXcd radiation;              ///< N x 6Nb, Pa per unit displacement (m, rad)
  Eigen::VectorXcd incident, diffraction;  ///< N, Pa per metre of wave amplitude
  /// SpeedPressure::Tuck: the m-term parts (same shapes; empty otherwise), acting on m_terms().
  Eigen::MatrixXcd radiation_m;
  Eigen::VectorXcd diffraction_m;
};
WavePressures wave_pressures(const FrequencyResult& result, int row);

/// Mirror-symmetry detection on a full mesh: which planes map the panel set onto itself
/// (centroids within tol * mesh size, no panel its own image).
Symmetry detect_symmetry(const Mesh& mesh, double tolerance = 1e-6);
/// The half (quarter) of a full mesh that is symmetric about the given planes: the panels with
/// centroid y > 0 (x > 0), with mesh.symmetry set. Throws if a panel straddles a plane.
Mesh half_mesh(const Mesh& mesh, Symmetry symmetry);

/// Interior free-surface lid (Zone::Lid panels at z = z_lid, normal -z as Capytaine's lid) for
/// every closed waterline loop of the mesh: stations along x cut across into cells for a loop twice
/// as long as broad, else a polar quad mesher from the loop's centroid (star-shaped loops).
/// panel_size 0 = the mean size of the hull panels at the waterline; inset pulls the lid's rim back
/// from the waterline by that many panel sizes (0 = up to the waterline).
Mesh make_lid(const Mesh& hull, double z_lid = 0.0, double panel_size = 0.0, double inset = 0.0);

/// The closed waterline loops of a hull (vertices on z = 0 chained edge to edge); open waterlines
/// (half meshes) give none.
std::vector<std::vector<Vec3>> waterline_loops(const Mesh& hull);

/// Estimate of a hull's lowest irregular frequency (rad/s; inf without a closed waterline): for
/// each waterline loop, the first sloshing mode of the interior with phi = 0 on the hull, taken for
/// the rectangle of the loop's length L and breadth B and the draft T below it:
/// k = pi sqrt(1/L^2 + 1/B^2), omega^2 = g k coth(k T) (exact for a box barge; a lower bound for
/// rounder waterplanes, whose eigenvalue is larger: Wigley III 10.4 rad/s against the 11.0 seen).
double first_irregular_frequency(const Mesh& hull, double g);

/// 6 x 6 rigid-body mass matrix about the reference point: mass (kg), CoG (m), inertia tensor
/// about the CoG (kg m^2).
Matrix6 rigid_body_mass_matrix(double mass, const Vec3& cog, const Eigen::Matrix3d& inertia_cog,
                               const Vec3& reference_point);

/// Motion RAOs X (n_rows x 6Nb complex, m/m and rad/m) of the equation of motion
/// [-w^2 (M + A) - i w (B + B_ext) + C + C_ext] X = F (docs/conventions.md), w the signed
/// encounter frequency of each row (result.encounter_omega; result.omega when it is empty).
/// mass, stiffness, external_damping/stiffness: 6Nb x 6Nb (empty = zero).
Eigen::MatrixXcd motion_rao(const FrequencyResult& result, const Eigen::MatrixXd& mass,
                            const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& external_damping = {},
                            const Eigen::MatrixXd& external_stiffness = {});

/// One equation of motion at the signed encounter frequency omega_e (rad/s):
/// [-omega_e^2 (M + A) - i omega_e (B + B_ext) + C + C_ext] x = f; matrices 6Nb x 6Nb (external
/// terms may be empty = zero), f and x 1 x 6Nb.
Eigen::RowVectorXcd motion_response(double omega_e, const Eigen::MatrixXd& added_mass, const Eigen::MatrixXd& damping,
                                    const Eigen::RowVectorXcd& force, const Eigen::MatrixXd& mass,
                                    const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& external_damping = {},
                                    const Eigen::MatrixXd& external_stiffness = {});

}  // namespace seabem::solver
