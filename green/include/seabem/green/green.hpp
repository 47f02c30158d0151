// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Free-surface Green functions and their panel influence integrals.
///
/// Normalisation (docs/conventions.md): G(x, xi) = 1/r + (images) + (wave term), no 1/(4 pi);
/// the potential of a source density sigma is phi(x) = -(1/(4 pi)) int sigma G dS.
/// Time dependence exp(-i omega t): outgoing waves behave as H0^(1)(k R), Im G > 0 near R = 0.
/// Deep water: G = 1/r + 1/r1 + K F(X, Y) + 2 pi i K exp(-Y) J0(X), K = omega^2/g, r1 the distance
/// to the image of the source above z = 0, X = K R, Y = -K (z + zeta) >= 0.
///
/// Composition (CONTRIBUTING.md): a shared Rankine part (analytic panel integrals of 1/r and of each
/// image 1/r') plus a wave-term strategy (WaveTerm) integrated by quadrature. The solver sees only
/// GreenFunction and calls it per block of targets x sources, so dispatch is per block.
#include <Eigen/Core>
#include <complex>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "seabem/mesh/mesh.hpp"

namespace seabem::green {

using cplx = std::complex<double>;
using MatrixXcdR = Eigen::Matrix<cplx, Eigen::Dynamic, Eigen::Dynamic>;

/// A Rankine image of the source: the image point is (xi, eta, z_scale * zeta + z_shift) and it
/// contributes coefficient / |x - image| to G. Deep water: {-1, 0, +1} (the free-surface image).
struct Image {
  double z_scale = -1.0;
  double z_shift = 0.0;
  double coefficient = 1.0;
};

/// A field/source pair for the wave term: horizontal distance R >= 0 (m), field z and source zeta
/// (m, both <= 0 in the fluid).
struct WavePoint {
  double R = 0, z = 0, zeta = 0;
};

/// Wave term value (1/m) and derivatives with respect to R and to the FIELD point's z (1/m^2).
struct WaveValue {
  cplx g{}, g_R{}, g_z{};
};

/// The part of G beyond 1/r and the images it declares. Implementations are immutable once built,
/// const and thread-safe. One object per (wave number, depth).
class WaveTerm {
 public:
  virtual ~WaveTerm() = default;
  /// Settings and method, for output headers and logs (e.g. "deep water, Delhommeau tables ...").
  virtual std::string settings() const = 0;
  /// Images that the Rankine part integrates analytically for this wave term.
  virtual std::vector<Image> images() const = 0;
  /// Evaluates the wave term at every point; out.size() == points.size().
  virtual void evaluate(std::span<const WavePoint> points, std::span<WaveValue> out) const = 0;
};

/// Evaluation kernel of the deep-water wave term. Auto: the AVX2 + FMA batch kernel (near-field
/// points four at a time) when the CPU has those extensions, else the portable scalar kernel.
/// Both use the same tables and formulas and agree to rounding (tests/green_deep_test.cpp).
enum class DeepKernel { Auto, Scalar, Avx2 };
/// Whether this machine can run the kernel (Auto and Scalar: always).
bool deep_kernel_supported(DeepKernel kernel);

/// Infinite depth, wave number K = omega^2/g (1/m), K > 0. Images: {-1, 0, +1}.
/// Throws seabem::Error when the requested kernel is not supported here.
std::unique_ptr<WaveTerm> make_deep_wave_term(double K, DeepKernel kernel = DeepKernel::Auto);
/// Depth h (m), K = omega^2/g; k0 tanh(k0 h) = K is solved inside (seabem::dispersion_wavenumber,
/// seabem/core/waves.hpp). Images: its own choice, declared.
std::unique_ptr<WaveTerm> make_finite_depth_wave_term(double K, double h);

/// Point-source Green function split into its parts (for `seabem green eval` and tests):
/// value and gradient with respect to the FIELD point x, 1/m and 1/m^2.
struct PointGreen {
  cplx rankine{}, image{}, wave{}, total{};
  Eigen::Vector3cd grad_rankine = Eigen::Vector3cd::Zero(), grad_image = Eigen::Vector3cd::Zero(),
                   grad_wave = Eigen::Vector3cd::Zero(), grad_total = Eigen::Vector3cd::Zero();
};

/// Which free-surface problem.
enum class Kind {
  Rankine,            ///< 1/r only (unbounded fluid) — for tests
  ZeroFrequency,      ///< omega -> 0: phi_z = 0 on z = 0 (1/r + 1/r1; finite depth: with bottom images)
  InfiniteFrequency,  ///< omega -> inf: phi = 0 on z = 0 (1/r - 1/r1; finite depth: the image series of
                      ///< both planes, docs/green_rankine.md)
  Wave,               ///< 0 < omega < inf, deep or finite depth
};

/// How the wave term is integrated over a source panel (tiers by the distance d = min(r, r1) from
/// the field point, or its free-surface image, to the panel centroid, in panel radii).
struct WaveQuadrature {
  double one_point_ratio = 6.0;  ///< d > this: centroid rule (Capytaine's default everywhere)
  double gauss_ratio = 2.5;      ///< d > this: 2 x 2 Gauss (quad), 3-point rule (triangle)
  int near_order = 4;            ///< closer: fan of triangles from the foot point of the (image)
                                 ///< field point, Duffy-collapsed, near_order^2 Gauss points each
};

struct GreenSettings {
  Kind kind = Kind::Wave;
  double omega = 1.0;                                      ///< rad/s
  double g = 9.81;                                         ///< m/s^2
  double depth = std::numeric_limits<double>::infinity();  ///< m; inf = deep water
  /// Switch distance (panel radii) of the Rankine quadrature tiers (rankine.hpp): closed form
  /// within a quarter of it, degree-5 rule up to it, degree-3 rule beyond.
  double far_field_ratio = 0;        ///< 0 = the implementation's tested default
  WaveQuadrature wave_quadrature{};  ///< panel quadrature of the wave term
  /// Use the AVX2 + FMA kernels (deep wave term, Rankine quadrature tiers) where the CPU has
  /// them; false forces the portable scalar code (same results to ~1e-13; tests compare them).
  bool simd = true;
};

/// Targets of an influence block: points and unit normals (N x 3), usually panel centroids.
struct Targets {
  const Points* points = nullptr;
  const Points* normals = nullptr;
};

/// Half-open ranges [begin, end) of target rows and source panels.
struct Block {
  int row_begin = 0, row_end = 0, col_begin = 0, col_end = 0;
};

class GreenFunction {
 public:
  virtual ~GreenFunction() = default;
  /// Settings and method of every part, for output headers.
  virtual std::string settings() const = 0;
  /// Fills S and D for the block (S and D are (row_end-row_begin) x (col_end-col_begin)):
  ///   S(i, j) = int_{panel j} G(x_i, xi) dS_xi                      (metres)
  ///   D(i, j) = n_i . grad_x int_{panel j} G(x_i, xi) dS_xi          (dimensionless)
  /// For x_i inside panel j's own plane (the self term) D excludes the jump: the 1/r part gives
  /// its in-plane limit 0 and the solver adds the +-2 pi sigma jump itself. Images likewise: a
  /// source panel lying in z = 0 (a lid) is its own free-surface image, so for x_i on that panel
  /// the image part also gives its in-plane limit (the caller adds coefficient x the same jump).
  /// The wave term is evaluated with z, zeta clamped to <= 0 (points above z = 0 are treated as
  /// on it).
  /// Const and thread-safe; the caller parallelises over blocks.
  virtual void influence(const Targets& targets, const Mesh& sources, const Block& block, Eigen::Ref<MatrixXcdR> S,
                         Eigen::Ref<MatrixXcdR> D) const = 0;
  /// The point-source function at field x for a source at xi.
  virtual PointGreen point(const Vec3& x, const Vec3& xi) const = 0;

  /// The split of influence() for callers that keep its frequency-independent part between
  /// frequencies (solver/ does, docs/solver.md): influence = influence_static + influence_wave.
  /// The static part (1/r and the images, real) depends only on the geometry and on what
  /// static_key() names: two Green functions with the same non-empty key give the same
  /// influence_static. Empty key (the default) = not split; the two methods then throw.
  virtual std::string static_key() const { return {}; }
  /// The 1/r + images part of influence(), real; same block layout and jump convention.
  virtual void influence_static(const Targets& targets, const Mesh& sources, const Block& block,
                                Eigen::Ref<Eigen::MatrixXd> S, Eigen::Ref<Eigen::MatrixXd> D) const;
  /// The wave-term part of influence() alone (zero without a wave term).
  virtual void influence_wave(const Targets& targets, const Mesh& sources, const Block& block, Eigen::Ref<MatrixXcdR> S,
                              Eigen::Ref<MatrixXcdR> D) const;
  /// Both parts in one pass over the panel pairs (default: the two calls above).
  virtual void influence_parts(const Targets& targets, const Mesh& sources, const Block& block,
                               Eigen::Ref<Eigen::MatrixXd> S_static, Eigen::Ref<Eigen::MatrixXd> D_static,
                               Eigen::Ref<MatrixXcdR> S_wave, Eigen::Ref<MatrixXcdR> D_wave) const;
};

std::unique_ptr<GreenFunction> make_green_function(const GreenSettings& settings);

/// The composite with a given wave term (any WaveTerm; for tests and alternative wave terms).
/// Kind::Wave needs wave != nullptr and uses wave->images(); the other kinds ignore wave.
/// Throws seabem::Error for finite-depth ZeroFrequency (not implemented); finite-depth
/// InfiniteFrequency is the image series of docs/green_rankine.md.
std::unique_ptr<GreenFunction> make_composite_green_function(const GreenSettings& settings,
                                                             std::shared_ptr<const WaveTerm> wave);

/// Fills the whole S and D (targets x source panels, resized here) by calling green.influence on
/// tiles of 128 x 128 in parallel (OpenMP, dynamic schedule). Same definitions as influence().
void assemble_dense(const GreenFunction& green, const Targets& targets, const Mesh& sources, MatrixXcdR& S,
                    MatrixXcdR& D);

}  // namespace seabem::green
