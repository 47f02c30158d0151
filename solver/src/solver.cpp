// SPDX-License-Identifier: GPL-3.0-or-later
// The frequency-domain solver: geometry prepared once (symmetry images, generalised normals,
// lids), then per frequency one assembly of S and D per parity class, one LU each, all
// right-hand sides (6 Nb radiation + one per wave) solved together. See docs/solver.md; forward
// speed (encounter frequency, steady-flow terms): docs/motions.md.
#include "seabem/solver/solver.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>

#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "seabem/solver/distributed.hpp"
#include "solver_detail.hpp"

extern "C" void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
                       const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
                       const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
                       std::complex<double>* c, const int* ldc, std::size_t la, std::size_t lb);

namespace seabem::solver {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double pi = std::numbers::pi;
using detail::character;
using detail::Geometry;

/// out = alpha * A.topRows(rows) * B through BLAS zgemm (OpenBLAS threads; Eigen's own complex
/// GEMM is single-threaded here and several times slower on the large systems).
void multiply(const Eigen::MatrixXcd& A, int rows, const Eigen::MatrixXcd& B, cplx alpha, Eigen::MatrixXcd& out) {
  const int m = rows, n = static_cast<int>(B.cols()), k = static_cast<int>(A.cols());
  const int lda = static_cast<int>(A.rows()), ldb = static_cast<int>(B.rows()), ldc = static_cast<int>(out.rows());
  if (m == 0 || n == 0) return;
  const cplx beta(0.0);
  const char t = 'N';
  zgemm_(&t, &t, &m, &n, &k, &alpha, A.data(), &lda, B.data(), &ldb, &beta, out.data(), &ldc, 1, 1);
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Lid rows. On z = 0 every source's G obeys the free-surface condition G_z = K G (deep water;
/// finite depth: K = omega^2/g as well), so for a lid panel there (normal -z) D(i, j) = -K S(i, j)
/// exactly, the jump being carried by c = 1: this avoids the normal derivative of the wave term's
/// logarithmic singularity at Y = 0. The limits have no irregular frequencies: the lid is switched
/// off (sigma = 0 on it).
void apply_lid_rows(const Geometry& g, const SolverSettings& s, green::Kind kind, double omega,
                    const Eigen::MatrixXcd& S, Eigen::MatrixXcd& D) {
  const int ns = g.solved.panel_count();
  if (ns == g.solved_hull) return;
  if (kind != green::Kind::Wave) {
    for (int i = g.solved_hull; i < ns; ++i) {
      D.row(i).setZero();
      D.col(i).setZero();
    }
    return;
  }
  const double K = omega * omega / s.g;
  for (int i : g.surface_lid) D.row(i) = (-K) * S.row(i);
}

}  // namespace

Eigen::MatrixXcd detail::class_rhs(const Geometry& g, int p, const Eigen::MatrixXcd& V, std::vector<int>& cols) {
  const int m = g.classes(), nh = g.solved_hull, ns = g.solved.panel_count();
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(ns, V.cols());
  for (int k = 0; k < m; ++k)
    rhs.topRows(nh) += (character(g.images[static_cast<std::size_t>(p)], g.images[static_cast<std::size_t>(k)]) / m) *
                       V.middleRows(k * nh, nh);
  const double vmax = std::max(V.cwiseAbs().maxCoeff(), 1e-300);
  cols.clear();
  for (int c = 0; c < V.cols(); ++c)
    if (rhs.col(c).cwiseAbs().maxCoeff() > 1e-13 * vmax) cols.push_back(c);
  Eigen::MatrixXcd B(ns, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c) B.col(static_cast<Eigen::Index>(c)) = rhs.col(cols[c]);
  return B;
}

namespace {

/// Every parity class: A = diag(c) - D / (4 pi) (dphi/dn on the fluid side of a source sheet,
/// Hess & Smith 1964), LU, source strengths, phi = -(1/(4 pi)) S sigma on the hull.
detail::Solution solve_classes(const Geometry& g, const SolverSettings& s, green::Kind kind, double omega,
                               const Eigen::MatrixXcd& V, detail::Workspace& w, FrequencyResult& r) {
  const int m = g.classes(), nh = g.solved_hull;
  detail::Solution sol;
  sol.columns.resize(static_cast<std::size_t>(m));
  sol.sigma.resize(static_cast<std::size_t>(m));
  std::vector<Eigen::MatrixXcd> phi(static_cast<std::size_t>(m));
  for (int p = 0; p < m; ++p) {
    const auto q = static_cast<std::size_t>(p);
    Eigen::MatrixXcd B = detail::class_rhs(g, p, V, sol.columns[q]);
    if (B.cols() == 0) continue;
    auto t0 = Clock::now();
    Eigen::MatrixXcd& A = w.D[q];
    apply_lid_rows(g, s, kind, omega, w.S[q], A);
    A *= -1.0 / (4.0 * pi);
    A.diagonal() += g.jump.cast<cplx>();
    detail::check_cancel(s);
    if (s.progress) s.progress("factorisation", p, m);
    w.lu[q]->factorise(std::move(A));
    detail::check_cancel(s);
    r.factorisation_seconds += seconds_since(t0);
    t0 = Clock::now();
    if (s.progress) s.progress("solve", p, m);
    w.lu[q]->solve(B);
    w.D[q] = w.lu[q]->release();
    phi[q].resize(nh, B.cols());
    multiply(w.S[q], nh, B, cplx(-1.0 / (4.0 * pi)), phi[q]);
    sol.sigma[q] = std::move(B);
    r.solve_seconds += seconds_since(t0);
    detail::check_cancel(s);
  }
  sol.phi = detail::to_full_hull(g, sol.columns, phi, static_cast<int>(V.cols()));
  return sol;
}

/// Gives the workspace back to the assembler however the frequency ends.
struct WorkspaceLease {
  const detail::Assembler& assembler;
  std::unique_ptr<detail::Workspace> w;
  ~WorkspaceLease() { assembler.release(std::move(w)); }
};

}  // namespace

namespace detail {

Eigen::MatrixXcd to_full_hull(const Geometry& g, const std::vector<std::vector<int>>& columns,
                              const std::vector<Eigen::MatrixXcd>& per_class, int total_columns, Image odd) {
  const int m = g.classes(), nh = g.solved_hull;
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(m * nh, total_columns);
  for (int p = 0; p < m; ++p) {
    const auto& cols = columns[static_cast<std::size_t>(p)];
    const auto& v = per_class[static_cast<std::size_t>(p)];
    for (int k = 0; k < m; ++k) {
      const Image& im = g.images[static_cast<std::size_t>(k)];
      const double c = character(g.images[static_cast<std::size_t>(p)], im) * character(odd, im);
      for (std::size_t q = 0; q < cols.size(); ++q)
        out.col(cols[q]).segment(k * nh, nh) += c * v.col(static_cast<Eigen::Index>(q)).head(nh);
    }
  }
  return out;
}

}  // namespace detail

struct Solver::Impl {
  std::vector<RigidBody> bodies;
  SolverSettings settings;
  Geometry geometry;
  std::unique_ptr<detail::Assembler> assembler;
  std::unique_ptr<detail::CompressedLayout> layout;  ///< set when the compressed operators are used
  mutable std::mutex flow_mutex;
  mutable std::optional<detail::SteadyFlowField> flow;

  const detail::SteadyFlowField& steady_flow() const;
  detail::SteadyFlowField double_body_flow() const;
  std::unique_ptr<green::GreenFunction> green_function(green::Kind kind, double omega) const;
  Points flow_gradient(const green::GreenFunction& green, const detail::Solution& sol, double offset) const;
  /// collective: the frequency problems of OperatorKind::Distributed, solved by all the ranks together.
  FrequencyResult run(green::Kind kind, double omega, double speed, const std::vector<WaveCase>& waves,
                      bool collective = false) const;
  /// run for an encounter problem, checked.
  FrequencyResult encounter(const EncounterProblem& problem, bool collective) const;
  /// Source strengths and hull potentials for the right-hand sides V, dense or compressed.
  detail::Solution solve_system(const green::GreenFunction& green, green::Kind kind, double omega,
                                const Eigen::MatrixXcd& V, FrequencyResult& r, bool collective) const;
  void solve_into(green::Kind kind, const std::vector<WaveCase>& waves, FrequencyResult& r, bool collective) const;
};

const detail::SteadyFlowField& Solver::Impl::steady_flow() const {
  std::lock_guard<std::mutex> lock(flow_mutex);
  if (!flow)
    flow =
        settings.steady_flow == SteadyFlow::DoubleBody ? double_body_flow() : detail::uniform_stream(geometry, bodies);
  return *flow;
}

std::unique_ptr<green::GreenFunction> Solver::Impl::green_function(green::Kind kind, double omega) const {
  green::GreenSettings gs;
  gs.kind = kind;
  gs.omega = kind == green::Kind::Wave ? omega : 1.0;
  gs.g = settings.g;
  gs.depth = settings.depth;
  gs.far_field_ratio = settings.far_field_ratio;
  auto green_fn = settings.green_factory ? settings.green_factory(gs) : green::make_green_function(gs);
  SEABEM_REQUIRE(green_fn != nullptr, "solver: no Green function");
  return green_fn;
}

/// grad phi of the solution's first column on the full hull (hull x 3, real part), at the centroids
/// (offset 0) or at points `offset` panel sizes out along each normal.
Points Solver::Impl::flow_gradient(const green::GreenFunction& green, const detail::Solution& sol,
                                   double offset) const {
  const Geometry& g = geometry;
  const int ns = g.solved.panel_count(), nf = g.hull.panel_count();
  Points points = g.solved.centroids;
  for (int i = 0; i < ns; ++i) points.row(i) += offset * g.solved.sizes(i) * g.solved.normals.row(i);
  Points grad(nf, 3);
  for (int a = 0; a < 3; ++a) {
    Points dir = Points::Zero(ns, 3);
    dir.col(a).setOnes();
    const auto per_class =
        assembler->directional_derivative(green, {&dir, offset == 0 ? nullptr : &points, ""}, sol.sigma);
    grad.col(a) = detail::to_full_hull(g, sol.columns, per_class, 1, {a == 1, a == 0}).col(0).real();
  }
  return grad;
}

/// The double-body flow per unit U (docs/motions.md): Phi = -x + phi_s with dphi_s/dn = n_x on the hull
/// and a rigid free surface (the omega -> 0 Green function: 1/r + 1/r1, with the bed's images in finite
/// depth); W = grad Phi on the hull and (n . grad) W by a one-sided third-order difference along the
/// normal, at 1, 2 and 3 panel sizes from the centroid (nearer, the constant-strength panels' own
/// near field spoils the difference: on a sphere the m-terms are then 20-30 % off, not converging).
detail::SteadyFlowField Solver::Impl::double_body_flow() const {
  const auto green_fn = green_function(green::Kind::ZeroFrequency, 0.0);
  const Eigen::MatrixXcd V = geometry.hull.normals.col(0).cast<cplx>();
  FrequencyResult timing;
  // On each rank alone (collective = false): the flow is also asked for outside the solves.
  const detail::Solution sol = solve_system(*green_fn, green::Kind::ZeroFrequency, 0.0, V, timing, false);
  std::array<Points, 4> w;
  for (int o = 0; o < 4; ++o) {
    w[static_cast<std::size_t>(o)] = flow_gradient(*green_fn, sol, o);
    w[static_cast<std::size_t>(o)].col(0).array() -= 1.0;
  }
  const Eigen::VectorXd& h = geometry.hull.sizes;
  Points dw = -11.0 * w[0] + 18.0 * w[1] - 9.0 * w[2] + 2.0 * w[3];  // third-order one-sided difference
  dw.array().colwise() /= (6.0 * h.array());
  return detail::flow_with_m_terms(geometry, bodies, std::move(w[0]), dw);
}

FrequencyResult Solver::Impl::run(green::Kind kind, double omega, double speed, const std::vector<WaveCase>& waves,
                                  bool collective) const {
  FrequencyResult r;
  r.kind = kind;
  r.omega = omega;
  r.speed = speed;
  r.waves = waves;
  const bool wave = kind == green::Kind::Wave;
  r.wavenumber = wave ? wave_number(omega, settings.g, settings.depth)
                      : (kind == green::Kind::InfiniteFrequency ? std::numeric_limits<double>::infinity() : 0.0);
  for (const WaveCase& c : waves)
    r.encounter_omega.push_back(
        encounter_frequency(c.omega, wave_number(c.omega, settings.g, settings.depth), speed, c.beta));
  r.unknowns = geometry.solved.panel_count();
  r.systems = geometry.classes();
  try {
    solve_into(kind, waves, r, collective);
    r.ok = true;
  } catch (const Cancelled&) {
    throw;  // abandoned, not failed: no result
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
  }
  return r;
}

void Solver::Impl::solve_into(green::Kind kind, const std::vector<WaveCase>& waves, FrequencyResult& r,
                              bool collective) const {
  const bool wave = kind == green::Kind::Wave;
  const auto green_fn = green_function(kind, r.omega);
  const detail::SteadyFlowField* flow_field = r.speed != 0 ? &steady_flow() : nullptr;
  const detail::Problems p = detail::make_problems(geometry, settings, r.omega, r.speed, waves, flow_field);

  const detail::Solution sol = solve_system(*green_fn, kind, r.omega, p.V, r, collective);
  auto t0 = Clock::now();
  Eigen::MatrixXcd grad_w;  // W/U . grad phi on the hull (direct form only)
  if (flow_field && settings.speed_pressure == SpeedPressure::Direct) {
    t0 = Clock::now();
    const int nh = geometry.solved_hull;
    Points directions = Points::Zero(geometry.solved.panel_count(), 3);
    directions.topRows(nh) = flow_field->velocity.topRows(nh);  // image 0 of the hull = the solved hull panels
    const auto per_class =
        layout ? detail::directional_derivative_compressed(geometry, settings, *layout, *green_fn, directions,
                                                           sol.sigma, collective)
               : assembler->directional_derivative(*green_fn, {&directions, nullptr, "steady flow"}, sol.sigma);
    grad_w = detail::to_full_hull(geometry, sol.columns, per_class, static_cast<int>(p.V.cols()), {false, true});
    r.assembly_seconds += seconds_since(t0);
  }
  detail::compute_forces(geometry, settings, p, sol, flow_field, grad_w, r);
  detail::check_cancel(settings);
  if (wave && settings.kochin && r.speed == 0)
    r.kochin_damping =
        detail::kochin_damping(geometry, settings, r.omega, r.wavenumber, sol.phi.leftCols(geometry.dofs));
  if (settings.keep_panel_values) {
    const int nd = geometry.dofs, nw = static_cast<int>(waves.size());
    r.radiation_potential = sol.phi.leftCols(nd);
    r.diffraction_potential = sol.phi.rightCols(nw);
    r.incident_potential = p.phi0;
  }
}

detail::Solution Solver::Impl::solve_system(const green::GreenFunction& green, green::Kind kind, double omega,
                                            const Eigen::MatrixXcd& V, FrequencyResult& r, bool collective) const {
  if (layout)
    return detail::solve_classes_compressed(geometry, settings, *layout, green, kind, omega, V, r, collective);
  WorkspaceLease lease{*assembler, assembler->acquire()};
  const auto t0 = Clock::now();
  if (settings.progress) settings.progress("assembly", 0, 1);
  r.static_part_reused = assembler->assemble(green, kind == green::Kind::Wave, *lease.w);
  r.assembly_seconds += seconds_since(t0);
  r.method = lease.w->lu.front()->name();
  return solve_classes(geometry, settings, kind, omega, V, *lease.w, r);
}

bool uses_compressed_operators(const SolverSettings& s, int unknowns) {
  return s.operator_kind == OperatorKind::Compressed || s.operator_kind == OperatorKind::Distributed ||
         s.operator_kind == OperatorKind::HierarchicalLu ||
         (s.operator_kind == OperatorKind::Automatic && unknowns >= s.compression.automatic_from);
}

Solver::Solver(std::vector<RigidBody> bodies, SolverSettings settings) : impl_(std::make_unique<Impl>()) {
  impl_->bodies = std::move(bodies);
  impl_->settings = std::move(settings);
  impl_->geometry = detail::prepare_geometry(impl_->bodies, impl_->settings);
  impl_->assembler = std::make_unique<detail::Assembler>(impl_->geometry, impl_->settings);
  if (uses_compressed_operators(impl_->settings, impl_->geometry.solved.panel_count()))
    impl_->layout = std::make_unique<detail::CompressedLayout>(
        detail::make_compressed_layout(impl_->geometry, impl_->settings.compression));
  if (impl_->settings.operator_kind == OperatorKind::Distributed) {
    start_distributed();
    impl_->layout->owner = leaf_owners(impl_->layout->tree, impl_->layout->partition, distributed_size());
  }
}

bool Solver::compressed() const { return impl_->layout != nullptr; }
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

FrequencyResult Solver::solve(double omega) const {
  SEABEM_REQUIRE(omega > 0 && std::isfinite(omega), "solver: omega must be positive and finite");
  std::vector<WaveCase> waves;
  for (double b : impl_->settings.headings) waves.push_back({omega, b});
  return impl_->run(green::Kind::Wave, omega, 0.0, waves, impl_->settings.operator_kind == OperatorKind::Distributed);
}

FrequencyResult Solver::Impl::encounter(const EncounterProblem& problem, bool collective) const {
  SEABEM_REQUIRE(problem.omega_e > 0 && std::isfinite(problem.omega_e),
                 "solver: the encounter frequency must be positive and finite");
  SEABEM_REQUIRE(std::isfinite(problem.speed), "solver: the speed must be finite");
  return run(green::Kind::Wave, problem.omega_e, problem.speed, problem.waves, collective);
}

FrequencyResult Solver::solve(const EncounterProblem& problem) const {
  return impl_->encounter(problem, impl_->settings.operator_kind == OperatorKind::Distributed);
}

FrequencyResult Solver::solve_alone(const EncounterProblem& problem) const { return impl_->encounter(problem, false); }

std::vector<FrequencyResult> Solver::solve(std::span<const double> omegas) const {
  std::vector<FrequencyResult> out;
  out.reserve(omegas.size());
  const int n = static_cast<int>(omegas.size());
  for (int i = 0; i < n; ++i) {
    const double w = omegas[static_cast<std::size_t>(i)];
    if (!(w > 0) || !std::isfinite(w)) {
      FrequencyResult r;
      r.omega = w;
      r.error = "omega must be positive and finite";
      out.push_back(std::move(r));
    } else {
      out.push_back(solve(w));
    }
    if (impl_->settings.progress) impl_->settings.progress("frequency done", i, n);
  }
  return out;
}

FrequencyResult Solver::solve_limit(green::Kind kind) const {
  SEABEM_REQUIRE(kind != green::Kind::Wave, "solve_limit: use solve(omega) for finite frequencies");
  const double w = kind == green::Kind::InfiniteFrequency ? std::numeric_limits<double>::infinity() : 0.0;
  return impl_->run(kind, w, 0.0, {});
}

WavePressures wave_pressures(const FrequencyResult& r, int row) {
  SEABEM_REQUIRE(row >= 0 && row < static_cast<int>(r.encounter_omega.size()), "wave_pressures: row out of range");
  SEABEM_REQUIRE(r.radiation_pressure.size() > 0 && r.diffraction_pressure.cols() > row,
                 "wave_pressures: the result has no panel pressures (SolverSettings::keep_panel_values)");
  WavePressures p;
  p.omega_e = r.encounter_omega[static_cast<std::size_t>(row)];
  p.radiation = p.omega_e < 0 ? Eigen::MatrixXcd(r.radiation_pressure.conjugate()) : r.radiation_pressure;
  p.incident = r.incident_pressure.col(row);
  p.diffraction = r.diffraction_pressure.col(row);
  if (r.radiation_m_pressure.size()) {
    p.radiation_m = p.omega_e < 0 ? Eigen::MatrixXcd(r.radiation_m_pressure.conjugate()) : r.radiation_m_pressure;
    p.diffraction_m = r.diffraction_m_pressure.col(row);
  }
  return p;
}

MemoryEstimate Solver::memory_estimate(int problems, int waves, int threads, bool speed) const {
  const Geometry& g = impl_->geometry;
  const SolverSettings& s = impl_->settings;
  const double m = g.classes(), n = g.solved.panel_count(), nh = g.solved_hull, full = g.hull.panel_count();
  const double n2m = n * n * m, cols = g.dofs + waves;
  MemoryEstimate e;
  e.influence = 32 * n2m;
  e.factor = s.linear_solver == LinearSolverKind::MixedLu   ? 8 * n2m
             : s.linear_solver == LinearSolverKind::EigenLu ? 16 * n2m
                                                            : 0.0;
  e.factor_fallback = s.linear_solver == LinearSolverKind::MixedLu ? 8 * n2m : 0.0;
  const double gib = 1024.0 * 1024.0 * 1024.0;
  if (problems > 1 && s.static_cache_gib > 0 && 16 * n2m / gib <= s.static_cache_gib) e.static_part = 16 * n2m;
  if (speed && s.speed_pressure == SpeedPressure::Direct && s.static_cache_gib > 0 && !impl_->layout &&
      8 * m * nh * n / gib <= s.static_cache_gib)
    e.gradient_static = 8 * m * nh * n;
  // Per problem: V, the class right-hand sides and solutions, phi and the pressures (complex, N x
  // cols a few times over), and each thread's tile scratch (complex and real block_size^2 tiles).
  const double bs = std::max(8, s.block_size);
  e.scratch = 16 * cols * (full * 6 + n * m * 3) + threads * (2 * 16 + 2 * 8 + 2 * 8 * m) * bs * bs;
  e.per_result = s.keep_panel_values ? 16 * full * (2 * g.dofs + 4 * waves) : 0.0;
  if (impl_->layout) {
    e.influence = e.factor = e.factor_fallback = e.static_part = 0;
    e.compressed = detail::compressed_bytes_estimate(*impl_->layout, s.compression, g.classes(),
                                                     s.operator_kind == OperatorKind::HierarchicalLu);
    if (s.operator_kind == OperatorKind::Distributed) e.compressed /= distributed_size();      // one rank's share
    e.scratch += 16 * n * cols * (s.compression.gmres_restart + 4) + 16 * n * cols * threads;  // Krylov bases
  }
  return e;
}

int Solver::dof_count() const { return impl_->geometry.dofs; }
const Mesh& Solver::hull_mesh() const { return impl_->geometry.hull; }
const Eigen::VectorXi& Solver::hull_body() const { return impl_->geometry.hull_body; }
const Mesh& Solver::solved_mesh() const { return impl_->geometry.solved; }
Symmetry Solver::symmetry() const { return impl_->geometry.symmetry; }
const SolverSettings& Solver::settings() const { return impl_->settings; }
const Eigen::MatrixXd& Solver::generalised_normals() const { return impl_->geometry.normals6; }
const Eigen::MatrixXd& Solver::m_terms() const { return impl_->steady_flow().m; }
const Points& Solver::steady_velocity() const { return impl_->steady_flow().velocity; }

}  // namespace seabem::solver
