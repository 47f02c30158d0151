// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to solver/: the pieces of one frequency's solve (docs/solver.md, docs/motions.md).
//   geometry.cpp  symmetry images, solved panels (hull + lid), full hull, generalised normals
//   assembly.cpp  influence matrices per parity class (kept static part, storage reused per run)
//                 and directional derivatives of the single-layer potentials on the hull
//   problems.cpp  right-hand sides: radiation (with the steady flow's m-terms), incident waves
//   forces.cpp    coefficients, forces, pressures, Haskind, far-field damping
//   compressed.cpp  the same solve with H-matrices and GMRES (SolverSettings::operator_kind)
//   solver.cpp    the Solver: one frequency from these pieces
#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "seabem/green/green.hpp"
#include "seabem/solver/hmatrix.hpp"
#include "seabem/solver/linear_solver.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::solver::detail {

/// A mirror image of the solved panels: flips of y (xz plane) and of x (yz plane). The parity
/// classes carry the same labels (the irreducible representations of Z2 or Z2 x Z2).
struct Image {
  bool flip_y = false, flip_x = false;
};

/// Character of parity class p at image k: the sign a function of class p picks up under the
/// image's reflections.
inline double character(const Image& parity, const Image& image) {
  double c = 1.0;
  if (parity.flip_y && image.flip_y) c = -c;
  if (parity.flip_x && image.flip_x) c = -c;
  return c;
}

/// The problem geometry, prepared once.
struct Geometry {
  Symmetry symmetry;
  std::vector<Image> images;  ///< k = 0 is the identity; parity classes have the same labels
  Mesh solved;                ///< half/quarter mesh: hull panels of every body, then lid panels
  int solved_hull = 0;        ///< hull panels in `solved` (rows [0, solved_hull))
  Eigen::VectorXi solved_body;
  std::vector<Mesh> image_meshes;  ///< image k of `solved`
  Eigen::VectorXd jump;            ///< diagonal coefficient c of each solved panel (1/2; 1 on a z = 0 lid)
  std::vector<int> surface_lid;    ///< solved lid panels lying on z = 0
  Mesh hull;                       ///< full hull: image k of solved hull panel i at k * solved_hull + i
  Eigen::VectorXi hull_body;
  Eigen::MatrixXd normals6;  ///< hull panels x 6 Nb generalised normals
  int dofs = 0;

  int classes() const { return static_cast<int>(images.size()); }
};

Geometry prepare_geometry(const std::vector<RigidBody>& bodies, const SolverSettings& settings);

/// Whether SolverSettings::cancel asks to abandon the problem in progress (one relaxed load).
inline bool cancel_requested(const SolverSettings& s) {
  return s.cancel != nullptr && s.cancel->load(std::memory_order_relaxed);
}
/// Throws Cancelled when cancel_requested.
inline void check_cancel(const SolverSettings& s) {
  if (cancel_requested(s)) throw Cancelled();
}

/// The influence matrices of one frequency: S_p and D_p (solved x solved) of every parity class p,
/// with the linear solvers that take D_p's storage over; reused from frequency to frequency.
struct Workspace {
  std::vector<Eigen::MatrixXcd> S, D;
  std::vector<std::unique_ptr<LinearSolver>> lu;
};

/// Assembles S_p and D_p, keeping the frequency-independent 1/r + images part between frequencies
/// (SolverSettings::static_cache_gib) and the matrices' storage for the whole run.
class Assembler {
 public:
  Assembler(const Geometry& geometry, const SolverSettings& settings) : geometry_(geometry), settings_(settings) {}
  /// Takes a workspace (allocated on the first call, reused afterwards) and gives it back.
  std::unique_ptr<Workspace> acquire() const;
  void release(std::unique_ptr<Workspace> workspace) const;
  /// Fills w.S and w.D for the Green function; returns whether a kept static part was used.
  bool assemble(const green::GreenFunction& green, bool split_static, Workspace& w) const;
  /// Where and along what the derivative of the single-layer potentials is taken.
  struct DerivativePoints {
    const Points* directions = nullptr;  ///< solved x 3: d_i at each (hull) row
    const Points* points = nullptr;      ///< solved x 3: field points; null = the panel centroids (on the body)
    std::string cache_key;               ///< non-empty: keep the 1/r + images part under this name for the run
  };
  /// d_i . grad phi_p at the solved hull rows for the source strengths sigma[p] of every class
  /// (ns x m_p each; empty = class not solved): on the body (sigma_i / 2) d_i . n_i - (1/(4 pi))
  /// sum_j d_i . grad int_j G sigma_j (the principal value; fluid side), off it the integral alone.
  std::vector<Eigen::MatrixXcd> directional_derivative(const green::GreenFunction& green, const DerivativePoints& at,
                                                       const std::vector<Eigen::MatrixXcd>& sigma) const;

 private:
  struct StaticPart {
    std::string key;
    std::vector<Eigen::MatrixXd> S, D;
  };
  std::shared_ptr<StaticPart> static_part_for(const std::string& key, bool& build) const;
  /// The 1/r + images part of the directional derivative's influence on the hull rows, per image
  /// (hull x solved, real), kept for the run (the directions are the steady flow's, fixed).
  struct GradientStatic {
    std::string key;
    std::vector<Eigen::MatrixXd> D;
  };
  std::shared_ptr<GradientStatic> gradient_static_for(const std::string& key, bool& build) const;
  void add_directional_tile(const green::GreenFunction& green, bool split, const green::Targets& targets,
                            const green::Block& blk, const GradientStatic* cached, GradientStatic* fresh,
                            const std::vector<Eigen::MatrixXcd>& sigma, std::vector<Eigen::MatrixXcd>& out) const;

  const Geometry& geometry_;
  const SolverSettings& settings_;
  mutable std::mutex mutex_;
  mutable std::shared_ptr<const StaticPart> static_part_;
  mutable std::shared_ptr<GradientStatic> gradient_static_;
  mutable int static_misses_ = 0;
  mutable std::vector<std::unique_ptr<Workspace>> pool_;
};

/// The steady flow on the full hull, per unit speed (body axes): W / U at each hull centroid and
/// the m-terms (hull panels x 6 Nb) of dphi_j/dn = -i omega_e n_j + U m_j.
struct SteadyFlowField {
  Points velocity;
  Eigen::MatrixXd m;
};
SteadyFlowField uniform_stream(const Geometry& geometry, const std::vector<RigidBody>& bodies);
/// The m-terms of a steady flow from W on the hull and its normal derivative (n . grad) W (both per
/// unit U, hull x 3): m_1..3 = -(n . grad) W, m_4..6 = W x n - (x - x_ref) x (n . grad) W.
SteadyFlowField flow_with_m_terms(const Geometry& geometry, const std::vector<RigidBody>& bodies, Points velocity,
                                  const Points& normal_derivative);

/// Right-hand sides and incident waves of one problem on the full hull.
struct Problems {
  int radiation = 0;             ///< radiation columns (6 Nb, or 0 for limits without waves)
  std::vector<double> sign;      ///< per wave: +1, or -1 when its omega_e < 0 (conjugated problem)
  Eigen::MatrixXcd V;            ///< hull x (radiation + waves): dphi/dn, radiation per unit velocity
  Eigen::MatrixXcd phi0, dphi0;  ///< hull x waves: incident potential and its normal derivative
};
/// omega_e > 0 the frequency solved; speed U; flow the steady flow (U > 0 only).
Problems make_problems(const Geometry& geometry, const SolverSettings& settings, double omega_e, double speed,
                       const std::vector<WaveCase>& waves, const SteadyFlowField* flow);

/// Source strengths per parity class and the potential on the full hull.
struct Solution {
  std::vector<std::vector<int>> columns;  ///< right-hand-side columns solved in each class
  std::vector<Eigen::MatrixXcd> sigma;    ///< ns x columns[p].size() per class
  Eigen::MatrixXcd phi;                   ///< hull x columns of V
};

/// From a per-class quantity on the solved hull rows to the full hull: v(image k of i) =
/// sum_p chi_p(k) s_k v_p(i), s_k = -1 for each reflection of image k that `odd` flips (a derivative
/// along x is odd under x -> -x, along y under y -> -y; one along the steady flow, antisymmetric in x,
/// is odd under x -> -x).
Eigen::MatrixXcd to_full_hull(const Geometry& geometry, const std::vector<std::vector<int>>& columns,
                              const std::vector<Eigen::MatrixXcd>& per_class, int total_columns, Image odd = {});

/// Right-hand side of parity class p: (1/m) sum_k chi_p(k) V(image k of panel i) over the solved
/// panels (zero on the lid), keeping the columns with a non-negligible projection (listed in cols).
Eigen::MatrixXcd class_rhs(const Geometry& g, int p, const Eigen::MatrixXcd& V, std::vector<int>& cols);

/// What the compressed solve keeps for the run: the cluster tree of the solved panels, its block
/// partition (admissible against every symmetry image) and the panels in tree order.
struct CompressedLayout {
  ClusterTree tree;
  BlockPartition partition;
  Points centroids, normals;  ///< solved panels in tree order
  Eigen::VectorXd radii;
  std::vector<char> surface_lid;  ///< tree position is a lid panel on z = 0
  std::vector<Mesh> images;       ///< image k of the solved panels, in tree order
  std::vector<int> owner;         ///< each leaf's MPI rank (OperatorKind::Distributed; else empty)
};
CompressedLayout make_compressed_layout(const Geometry& g, const CompressionSettings& settings);
/// The solved panels in another order (order[position] = panel), without tree or partition.
CompressedLayout permuted_layout(const Geometry& g, const std::vector<int>& order);
/// The memory of the compressed operators of every image and one class's preconditioner (bytes):
/// the dense blocks exactly, the low-rank blocks and the LU factors from typical ranks and fill.
/// direct: OperatorKind::HierarchicalLu (hmat-oss's copy of a class's matrix and its LU fill, no
/// near-field LU).
double compressed_bytes_estimate(const CompressedLayout& layout, const CompressionSettings& settings, int classes,
                                 bool direct = false);
/// Source strengths and hull potentials of every class by the compressed operators (as the dense
/// solve, to the compression and GMRES tolerances); fills r's method, iterations, residual, memory
/// and timings. collective: every MPI rank calls it for the same problem and builds only its share
/// of the leaves (CompressedLayout::owner; seabem/solver/distributed.hpp).
Solution solve_classes_compressed(const Geometry& g, const SolverSettings& s, const CompressedLayout& layout,
                                  const green::GreenFunction& green, green::Kind kind, double omega,
                                  const Eigen::MatrixXcd& V, FrequencyResult& r, bool collective = false);

/// Assembler::directional_derivative on the body (field points at the centroids) with compressed
/// operators: an H-matrix of d_i . grad int G per class (the jump on its diagonal) times sigma.
std::vector<Eigen::MatrixXcd> directional_derivative_compressed(const Geometry& g, const SolverSettings& s,
                                                                const CompressedLayout& layout,
                                                                const green::GreenFunction& green,
                                                                const Points& directions,
                                                                const std::vector<Eigen::MatrixXcd>& sigma,
                                                                bool collective = false);

/// Coefficients, forces and pressures into r from the potentials (and, at speed, the steady flow
/// and the derivative along it, grad_w = W/U . grad phi on the hull; empty without speed or in the
/// Tuck form, which needs only the m-terms).
void compute_forces(const Geometry& geometry, const SolverSettings& settings, const Problems& problems,
                    const Solution& solution, const SteadyFlowField* flow, const Eigen::MatrixXcd& grad_w,
                    FrequencyResult& r);
/// Far-field (Kochin) damping of the radiation potentials (zero speed).
Eigen::MatrixXd kochin_damping(const Geometry& geometry, const SolverSettings& settings, double omega, double k,
                               const Eigen::MatrixXcd& phi_radiation);

}  // namespace seabem::solver::detail
