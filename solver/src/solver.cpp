// SPDX-License-Identifier: GPL-3.0-or-later
// The frequency-domain solver: geometry prepared once (symmetry images, generalised normals,
// lids), then per frequency one assembly of S and D per parity class, one LU each, all
// right-hand sides (6 Nb radiation + n_headings diffraction) solved together. See docs/solver.md.
#include "seabem/solver/solver.hpp"

#include <omp.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <cmath>
#include <numbers>

#include "seabem/error.hpp"

extern "C" void zgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
                       const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
                       const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
                       std::complex<double>* c, const int* ldc, std::size_t la, std::size_t lb);

namespace seabem::solver {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double pi = std::numbers::pi;
const cplx I(0.0, 1.0);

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

/// A mirror image of the solved panels: flips of y (xz plane) and of x (yz plane).
struct Image {
  bool flip_y = false, flip_x = false;
};

/// Character of parity class p at image k: the sign that a function of class p picks up under
/// the image's reflections (the irreducible representations of Z2 or Z2 x Z2).
double character(const Image& parity, const Image& image) {
  double c = 1.0;
  if (parity.flip_y && image.flip_y) c = -c;
  if (parity.flip_x && image.flip_x) c = -c;
  return c;
}

}  // namespace

double wave_number(double omega, double g, double depth) {
  const double K = omega * omega / g;
  if (!std::isfinite(depth)) return K;
  SEABEM_REQUIRE(depth > 0, "water depth must be positive");
  if (K <= 0) return 0.0;
  // Newton on f(k) = k tanh(k h) - K from the deep or shallow estimate, whichever is larger.
  double k = std::max(K, std::sqrt(K / depth));
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * depth);
    const double f = k * t - K;
    const double df = t + k * depth * (1.0 - t * t);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) <= 1e-15 * k) break;
  }
  return k;
}

double omega_from_wavelength(double lambda, double g, double depth) {
  SEABEM_REQUIRE(lambda > 0, "wave length must be positive");
  const double k = 2.0 * pi / lambda;
  const double t = std::isfinite(depth) ? std::tanh(k * depth) : 1.0;
  return std::sqrt(g * k * t);
}

struct Solver::Impl {
  std::vector<RigidBody> bodies;
  SolverSettings settings;
  Symmetry symmetry;
  std::vector<Image> images;    // k = 0 is the identity
  std::vector<Image> parities;  // parity classes (same labels as images)
  Mesh solved;                  // half/quarter mesh: hull panels of every body, then lid panels
  int solved_hull = 0;          // number of hull panels in `solved` (rows [0, solved_hull))
  Eigen::VectorXi solved_body;  // body of each solved panel
  std::vector<Mesh> image_meshes;
  Eigen::VectorXd jump;  // diagonal coefficient c of each solved panel
  Mesh hull;             // full hull: image k of solved hull panel i at k * solved_hull + i
  Eigen::VectorXi hull_body;
  Eigen::MatrixXd normals6;  // hull panels x 6 Nb

  std::vector<int> surface_lid;  // solved lid panels lying on z = 0

  /// The frequency-independent part (1/r + images) of S_p and D_p for every parity class p, kept
  /// between frequencies (SolverSettings::static_cache_gib); built by the first frequency that
  /// needs it, shared read-only afterwards.
  struct StaticPart {
    std::string key;
    std::vector<Eigen::MatrixXd> S, D;
  };
  mutable std::mutex static_mutex;
  mutable std::shared_ptr<const StaticPart> static_part;
  mutable int static_misses = 0;  // frequencies that could have used a kept part and found none

  int dofs() const { return 6 * static_cast<int>(bodies.size()); }
  int images_count() const { return static_cast<int>(images.size()); }

  /// Lid rows and columns. On z = 0 every source's G obeys the free-surface condition
  /// G_z = K G (deep water; finite depth: K = omega^2/g as well), so for a lid panel there (normal
  /// -z) D(i, j) = -K S(i, j) exactly, the jump being carried by c = 1: this avoids the normal
  /// derivative of the wave term's logarithmic singularity at Y = 0. The limits have no irregular
  /// frequencies: the lid is switched off (sigma = 0 on it).
  void apply_lid_rows(green::Kind kind, double omega, const Eigen::MatrixXcd& S, Eigen::MatrixXcd& D) const {
    const int ns = solved.panel_count();
    if (ns == solved_hull) return;
    if (kind != green::Kind::Wave) {
      for (int i = solved_hull; i < ns; ++i) {
        D.row(i).setZero();
        D.col(i).setZero();
      }
      return;
    }
    const double K = omega * omega / settings.g;
    for (int i : surface_lid) D.row(i) = (-K) * S.row(i);
  }

  void prepare();
  FrequencyResult run(green::Kind kind, double omega) const;
};

namespace {

/// The panels of a mesh in one zone, as a mesh (empty mesh if none).
Mesh zone_panels(const Mesh& m, Zone z) {
  std::vector<int> idx = m.panels_in(z);
  return subset(m, idx);
}

Mesh concat_keep(const Mesh& a, const Mesh& b) {
  if (a.panel_count() == 0) return b;
  if (b.panel_count() == 0) return a;
  Mesh out = concatenate(a, b);
  out.bodies << a.bodies, b.bodies;
  return out;
}

}  // namespace

void Solver::Impl::prepare() {
  SEABEM_REQUIRE(!bodies.empty(), "solver: no body");
  // 1. Symmetry: declared (every body's mesh must declare the same), else detected on every body.
  Symmetry declared = bodies.front().mesh.symmetry;
  for (const auto& b : bodies)
    SEABEM_REQUIRE(b.mesh.symmetry == declared, "solver: bodies declare different symmetries");
  std::vector<Mesh> full_bodies;  // the full body meshes (hull + lid), symmetry expanded
  for (const auto& b : bodies) {
    Mesh m = b.mesh;
    std::vector<int> keep;
    for (int i = 0; i < m.panel_count(); ++i)
      if (m.zones[static_cast<std::size_t>(i)] != Zone::NonDiffracting && m.areas(i) > 0) keep.push_back(i);
    m = subset(m, keep);
    m.symmetry = declared;
    Mesh full = (declared.xz || declared.yz) ? expand_symmetry(m) : m;
    if (settings.lid && full.panels_in(Zone::Lid).empty()) {
      Mesh lid =
          make_lid(zone_panels(full, Zone::Diffracting), settings.lid_z, settings.lid_panel_size, settings.lid_inset);
      if (lid.panel_count() > 0) full = concat_keep(full, lid);
    }
    full.bodies.setZero();
    full_bodies.push_back(std::move(full));
  }
  // Declared planes are kept only if every full body (with its lid) really maps onto itself: a
  // generated lid panel straddling a plane, for instance, switches that plane off.
  symmetry = {};
  if (settings.use_symmetry) {
    if (declared.xz || declared.yz)
      symmetry = declared;
    else if (settings.detect_symmetry)
      symmetry = {true, true};
    for (const auto& f : full_bodies) {
      if (!symmetry.xz && !symmetry.yz) break;
      const Symmetry s = detect_symmetry(f, settings.symmetry_tolerance);
      symmetry.xz = symmetry.xz && s.xz;
      symmetry.yz = symmetry.yz && s.yz;
    }
    symmetry.xz = symmetry.xz && settings.allowed_planes.xz;
    symmetry.yz = symmetry.yz && settings.allowed_planes.yz;
  }
  images = {Image{}};
  if (symmetry.xz) images.push_back({true, false});
  if (symmetry.yz) images.push_back({false, true});
  if (symmetry.xz && symmetry.yz) images.push_back({true, true});
  parities = images;

  // 2. Solved panels: hull halves of every body, then lid halves.
  Mesh hull_part, lid_part;
  std::vector<int> hull_b, lid_b;
  for (std::size_t b = 0; b < full_bodies.size(); ++b) {
    Mesh h = symmetry.xz || symmetry.yz ? half_mesh(full_bodies[b], symmetry) : full_bodies[b];
    Mesh hh = zone_panels(h, Zone::Diffracting), hl = zone_panels(h, Zone::Lid);
    hull_part = concat_keep(hull_part, hh);
    lid_part = concat_keep(lid_part, hl);
    hull_b.insert(hull_b.end(), static_cast<std::size_t>(hh.panel_count()), static_cast<int>(b));
    lid_b.insert(lid_b.end(), static_cast<std::size_t>(hl.panel_count()), static_cast<int>(b));
  }
  SEABEM_REQUIRE(hull_part.panel_count() > 0, "solver: no wetted (diffracting) panel");
  solved = concat_keep(hull_part, lid_part);
  solved.symmetry = {};
  solved_hull = hull_part.panel_count();
  solved_body.resize(solved.panel_count());
  for (int i = 0; i < solved_hull; ++i) solved_body(i) = hull_b[static_cast<std::size_t>(i)];
  for (int i = solved_hull; i < solved.panel_count(); ++i)
    solved_body(i) = lid_b[static_cast<std::size_t>(i - solved_hull)];
  solved.bodies = solved_body;

  image_meshes.clear();
  for (const auto& im : images)
    image_meshes.push_back(im.flip_y || im.flip_x ? reflected(solved, im.flip_y, im.flip_x) : solved);

  // Jump coefficient: 1/2, or 1 for a lid panel on z = 0 (its free-surface image coincides with
  // it and doubles the jump; as Capytaine's libDelhommeau add_diagonal_term).
  const int ns = solved.panel_count();
  jump = Eigen::VectorXd::Constant(ns, 0.5);
  surface_lid.clear();
  for (int i = solved_hull; i < ns; ++i)
    if (std::abs(solved.centroids(i, 2)) < 1e-8) {
      jump(i) = 1.0;
      surface_lid.push_back(i);
    }

  // 3. The full hull (every image of the solved hull panels) and its generalised normals.
  const int m = images_count();
  const int nf = m * solved_hull;
  std::vector<int> hull_idx(static_cast<std::size_t>(solved_hull));
  for (int i = 0; i < solved_hull; ++i) hull_idx[static_cast<std::size_t>(i)] = i;
  hull = Mesh{};
  for (int k = 0; k < m; ++k) hull = concat_keep(hull, subset(image_meshes[static_cast<std::size_t>(k)], hull_idx));
  hull_body.resize(nf);
  for (int k = 0; k < m; ++k) hull_body.segment(k * solved_hull, solved_hull) = solved_body.head(solved_hull);
  hull.bodies = hull_body;
  hull.name = bodies.size() == 1 ? bodies.front().mesh.name : std::string("bodies");
  normals6 = Eigen::MatrixXd::Zero(nf, dofs());
  for (int f = 0; f < nf; ++f) {
    const int b = hull_body(f);
    const Vec3 n = hull.normal(f);
    const Vec3 r = hull.centroid(f) - bodies[static_cast<std::size_t>(b)].reference_point;
    const Vec3 rn = r.cross(n);
    for (int c = 0; c < 3; ++c) {
      normals6(f, 6 * b + c) = n(c);
      normals6(f, 6 * b + 3 + c) = rn(c);
    }
  }
}

FrequencyResult Solver::Impl::run(green::Kind kind, double omega) const {
  FrequencyResult r;
  r.kind = kind;
  r.omega = omega;
  const bool waves = kind == green::Kind::Wave;
  const double depth = settings.depth;
  const double g = settings.g, rho = settings.rho;
  r.wavenumber = waves ? wave_number(omega, g, depth)
                       : (kind == green::Kind::InfiniteFrequency ? std::numeric_limits<double>::infinity() : 0.0);
  const int nd = dofs();
  const int nh = waves ? static_cast<int>(settings.headings.size()) : 0;
  const int nrhs = nd + nh;
  const int ns = solved.panel_count();
  const int m = images_count();
  const int nf = hull.panel_count();
  r.unknowns = ns;
  r.systems = m;
  try {
    green::GreenSettings gs;
    gs.kind = kind;
    gs.omega = waves ? omega : 1.0;
    gs.g = g;
    gs.depth = depth;
    gs.far_field_ratio = settings.far_field_ratio;
    const auto green_fn = settings.green_factory ? settings.green_factory(gs) : green::make_green_function(gs);
    SEABEM_REQUIRE(green_fn != nullptr, "solver: no Green function");

    // ---- right-hand sides on the full hull: radiation n_j, diffraction -dphi0/dn -------------
    Eigen::MatrixXcd V(nf, nrhs);
    V.leftCols(nd) = normals6.cast<cplx>();
    Eigen::MatrixXcd phi0(nf, nh), dphi0(nf, nh);
    const double k = r.wavenumber;
    for (int h = 0; h < nh; ++h) {
      const double beta = settings.headings[static_cast<std::size_t>(h)];
      const double cb = std::cos(beta), sb = std::sin(beta);
      for (int f = 0; f < nf; ++f) {
        const double x = hull.centroids(f, 0), y = hull.centroids(f, 1), z = std::min(hull.centroids(f, 2), 0.0);
        double Z, Zp;  // cosh k(z+h)/cosh kh and sinh k(z+h)/cosh kh, overflow-free
        if (std::isfinite(depth)) {
          const double e1 = std::exp(k * z), e2 = std::exp(-k * (z + 2.0 * depth)),
                       d = 1.0 + std::exp(-2.0 * k * depth);
          Z = (e1 + e2) / d;
          Zp = (e1 - e2) / d;
        } else {
          Z = Zp = std::exp(k * z);
        }
        const cplx E = std::exp(I * (k * (x * cb + y * sb)));
        const cplx amp = -I * g / omega * E;  // phi0 = amp Z (docs/conventions.md, unit amplitude)
        const Vec3 n = hull.normal(f);
        phi0(f, h) = amp * Z;
        dphi0(f, h) = amp * (I * k * cb * Z * n(0) + I * k * sb * Z * n(1) + k * Zp * n(2));
      }
    }
    if (nh > 0) V.rightCols(nh) = -dphi0;

    Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(nf, nrhs);
    const double vmax = std::max(V.cwiseAbs().maxCoeff(), 1e-300);

    // ---- assembly, once per frequency: S_p = sum_k chi_p(k) S(solved, image k), same for D,
    // for every parity class p at once (each image's influence is evaluated once). --------------
    auto t0 = Clock::now();
    if (settings.progress) settings.progress("assembly", 0, 1);
    std::vector<Eigen::MatrixXcd> Sp(static_cast<std::size_t>(m)), Ap(static_cast<std::size_t>(m));
    for (int p = 0; p < m; ++p) {
      Sp[static_cast<std::size_t>(p)].resize(ns, ns);
      Ap[static_cast<std::size_t>(p)].resize(ns, ns);
    }
    // The 1/r + images part does not depend on omega: reuse it when the Green function splits
    // and the memory budget allows (16 N^2 / m bytes for S and D of all classes).
    const double static_gib = 16.0 * m * static_cast<double>(ns) * ns / (1024.0 * 1024.0 * 1024.0);
    const std::string key = waves ? green_fn->static_key() : "";
    const bool may_keep = settings.static_cache_gib > 0 && static_gib <= settings.static_cache_gib;
    std::shared_ptr<const StaticPart> cached;
    std::shared_ptr<StaticPart> fresh;
    bool build = false;
    if (!key.empty()) {
      {
        // The part is kept from the second frequency on: a one-frequency run needs no extra
        // memory, a sweep computes the static part twice instead of once.
        std::lock_guard<std::mutex> lock(static_mutex);
        if (static_part && static_part->key == key)
          cached = static_part;
        else if (may_keep)
          build = static_misses++ > 0;
      }
      if (build) {
        fresh = std::make_shared<StaticPart>();
        fresh->key = key;
        fresh->S.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(ns, ns));
        fresh->D.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(ns, ns));
      }
    }
    r.static_part_reused = cached != nullptr;
    {
      green::Targets targets{&solved.centroids, &solved.normals};
      const int bs = std::max(8, settings.block_size);
      const int nb = (ns + bs - 1) / bs;
      const long tiles = static_cast<long>(nb) * nb;
      std::string failure;
#pragma omp parallel
      {
        green::MatrixXcdR Sk, Dk;
        Eigen::MatrixXd Rk, RDk;
        std::vector<Eigen::MatrixXd> tS(static_cast<std::size_t>(m)), tD(static_cast<std::size_t>(m));
#pragma omp for schedule(dynamic, 1)
        for (long t = 0; t < tiles; ++t) {
          const int bi = static_cast<int>(t / nb), bj = static_cast<int>(t % nb);
          green::Block blk{bi * bs, std::min(ns, (bi + 1) * bs), bj * bs, std::min(ns, (bj + 1) * bs)};
          const int rows = blk.row_end - blk.row_begin, ncol = blk.col_end - blk.col_begin;
          // dst_p (+)= chi_p(k) src for every class p: the influence of image k of the sources,
          // into the tile at (r0, c0) of the destination matrices.
          auto accumulate = [&](auto& dS, auto& dD, int r0, int c0, int kk, const auto& srcS, const auto& srcD) {
            for (int p = 0; p < m; ++p) {
              auto Sb = dS[static_cast<std::size_t>(p)].block(r0, c0, rows, ncol);
              auto Ab = dD[static_cast<std::size_t>(p)].block(r0, c0, rows, ncol);
              if (kk == 0) {
                Sb = srcS;
                Ab = srcD;
              } else {
                const double c = character(parities[static_cast<std::size_t>(p)], images[static_cast<std::size_t>(kk)]);
                Sb += c * srcS;
                Ab += c * srcD;
              }
            }
          };
          try {
            if (key.empty() && m == 1) {
              green_fn->influence(targets, solved, blk, Sp[0].block(blk.row_begin, blk.col_begin, rows, ncol),
                                  Ap[0].block(blk.row_begin, blk.col_begin, rows, ncol));
            } else if (key.empty()) {
              Sk.resize(rows, ncol);
              Dk.resize(rows, ncol);
              for (int kk = 0; kk < m; ++kk) {
                green_fn->influence(targets, image_meshes[static_cast<std::size_t>(kk)], blk, Sk, Dk);
                accumulate(Sp, Ap, blk.row_begin, blk.col_begin, kk, Sk, Dk);
              }
            } else {
              // Split: wave sums and static sums apart, then added, with the same arithmetic
              // whether the static part is kept, being kept, or not kept (tile-local): results do
              // not depend on which frequencies were solved before.
              Sk.resize(rows, ncol);
              Dk.resize(rows, ncol);
              const bool local = !cached && !fresh;
              if (local)
                for (int p = 0; p < m; ++p) {
                  tS[static_cast<std::size_t>(p)].resize(rows, ncol);
                  tD[static_cast<std::size_t>(p)].resize(rows, ncol);
                }
              for (int kk = 0; kk < m; ++kk) {
                const Mesh& src = image_meshes[static_cast<std::size_t>(kk)];
                if (cached) {
                  green_fn->influence_wave(targets, src, blk, Sk, Dk);
                } else {
                  Rk.resize(rows, ncol);
                  RDk.resize(rows, ncol);
                  green_fn->influence_parts(targets, src, blk, Rk, RDk, Sk, Dk);
                  if (fresh)
                    accumulate(fresh->S, fresh->D, blk.row_begin, blk.col_begin, kk, Rk, RDk);
                  else
                    accumulate(tS, tD, 0, 0, kk, Rk, RDk);
                }
                accumulate(Sp, Ap, blk.row_begin, blk.col_begin, kk, Sk, Dk);
              }
              for (int p = 0; p < m; ++p) {
                const auto q = static_cast<std::size_t>(p);
                const int r0 = local ? 0 : blk.row_begin, c0 = local ? 0 : blk.col_begin;
                const Eigen::MatrixXd& Ps = local ? tS[q] : (cached ? cached->S[q] : fresh->S[q]);
                const Eigen::MatrixXd& Pd = local ? tD[q] : (cached ? cached->D[q] : fresh->D[q]);
                Sp[q].block(blk.row_begin, blk.col_begin, rows, ncol) += Ps.block(r0, c0, rows, ncol).cast<cplx>();
                Ap[q].block(blk.row_begin, blk.col_begin, rows, ncol) += Pd.block(r0, c0, rows, ncol).cast<cplx>();
              }
            }
          } catch (const std::exception& e) {
#pragma omp critical(seabem_solver_failure)
            failure = e.what();
          }
        }
      }
      if (!failure.empty()) throw Error(failure);
    }
    if (fresh) {
      std::lock_guard<std::mutex> lock(static_mutex);
      static_part = std::move(fresh);
    }
    r.assembly_seconds += seconds_since(t0);

    for (int p = 0; p < m; ++p) {
      const Image& parity = parities[static_cast<std::size_t>(p)];
      Eigen::MatrixXcd S = std::move(Sp[static_cast<std::size_t>(p)]);
      Eigen::MatrixXcd A = std::move(Ap[static_cast<std::size_t>(p)]);
      // Right-hand side of this parity class: (1/m) sum_k chi_p(k) V(image k of panel i).
      Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(ns, nrhs);
      for (int kk = 0; kk < m; ++kk)
        rhs.topRows(solved_hull) +=
            (character(parity, images[static_cast<std::size_t>(kk)]) / m) * V.middleRows(kk * solved_hull, solved_hull);
      std::vector<int> cols;
      for (int c = 0; c < nrhs; ++c)
        if (rhs.col(c).cwiseAbs().maxCoeff() > 1e-13 * vmax) cols.push_back(c);
      if (cols.empty()) continue;

      // A = diag(c) - D / (4 pi): dphi/dn on the fluid side of a source sheet (Hess & Smith 1964).
      t0 = Clock::now();
      apply_lid_rows(kind, omega, S, A);
      A *= -1.0 / (4.0 * pi);
      A.diagonal() += jump.cast<cplx>();
      if (settings.progress) settings.progress("factorisation", p, m);
      auto lu = make_linear_solver(settings.linear_solver);
      lu->factorise(std::move(A));
      r.factorisation_seconds += seconds_since(t0);

      t0 = Clock::now();
      if (settings.progress) settings.progress("solve", p, m);
      Eigen::MatrixXcd B(ns, static_cast<Eigen::Index>(cols.size()));
      for (std::size_t c = 0; c < cols.size(); ++c) B.col(static_cast<Eigen::Index>(c)) = rhs.col(cols[c]);
      lu->solve(B);
      // phi_p = -(1/(4 pi)) S_p sigma_p on the hull rows (BLAS zgemm: multi-threaded).
      Eigen::MatrixXcd phip(solved_hull, B.cols());
      multiply(S, solved_hull, B, cplx(-1.0 / (4.0 * pi)), phip);
      // Back to the full body: v(image k of i) = sum_p chi_p(k) v_p(i).
      for (int kk = 0; kk < m; ++kk) {
        const double c = character(parity, images[static_cast<std::size_t>(kk)]);
        for (std::size_t q = 0; q < cols.size(); ++q)
          phi.col(cols[q]).segment(kk * solved_hull, solved_hull) += c * phip.col(static_cast<Eigen::Index>(q));
      }
      r.solve_seconds += seconds_since(t0);
    }

    // ---- forces -----------------------------------------------------------------------------
    const Eigen::MatrixXd Nw = normals6.transpose() * hull.areas.asDiagonal();  // 6Nb x nf
    const Eigen::MatrixXcd Irad = Nw.cast<cplx>() * phi.leftCols(nd);           // int phi_j n_i dS
    r.added_mass = -rho * Irad.real();
    r.damping = waves ? Eigen::MatrixXd(-omega * rho * Irad.imag()) : Eigen::MatrixXd::Zero(nd, nd);
    if (nh > 0) {
      const cplx pf = -I * omega * rho;  // F = -int p n dS, p = i omega rho phi
      r.froude_krylov = (pf * (Nw.cast<cplx>() * phi0)).transpose();
      r.diffraction = (pf * (Nw.cast<cplx>() * phi.rightCols(nh))).transpose();
      r.excitation = r.froude_krylov + r.diffraction;
      if (settings.haskind) {
        // Haskind (Newman 1962): X_i = -i omega rho int (phi0 dphi_i/dn - phi_i dphi0/dn) dS.
        const Eigen::VectorXcd ar = hull.areas.cast<cplx>();
        const Eigen::MatrixXcd W = ar.asDiagonal() * phi0;
        const Eigen::MatrixXcd Wd = ar.asDiagonal() * dphi0;
        r.haskind = (pf * (normals6.cast<cplx>().transpose() * W - phi.leftCols(nd).transpose() * Wd)).transpose();
      }
    }
    if (waves && settings.kochin) {
      // Far-field damping. Kochin function from Green's representation of the computed potential
      // on the hull (the equivalent source density dphi/dn - phi d/dn_xi) and the propagating
      // mode of G, G ~ 2 pi i C Z(z) Z(zeta) H0(k R) (John 1950; Z = cosh k(z+h)/cosh kh,
      // C = k^2 / (h k^2 sech^2 kh + K); deep water Z = e^{kz}, C = K):
      //   H_j(theta) = int (n_j Z - phi_j k (Z' n_z - i Z (n_x cos + n_y sin))) e^{-i k (x cos + y sin)} dS,
      // and the energy flux through a far cylinder gives
      //   B_ij = rho omega C^2 N / (2 pi) int_0^{2 pi} Re(H_i conj(H_j)) dtheta,  N = int_{-h}^0 Z^2 dz
      // (deep: rho omega K / (4 pi) int ...; cf. Newman 1977, sec. 6.17; docs/solver.md).
      const bool deep = !std::isfinite(depth);
      const double th_kh = deep ? 1.0 : std::tanh(k * depth);
      const double sech2 = 1.0 - th_kh * th_kh;
      const double K = omega * omega / g;
      const double C = deep ? K : k * k / (depth * k * k * sech2 + K);
      const double N = deep ? 1.0 / (2.0 * K) : th_kh / (2.0 * k) + 0.5 * depth * sech2;
      const int na = std::max(8, settings.kochin_angles);
      Eigen::MatrixXcd H(na, nd);
      Eigen::VectorXcd e(nf), dn(nf);
      Eigen::VectorXd Zf(nf), Zpf(nf);
      for (int f = 0; f < nf; ++f) {
        const double z = std::min(hull.centroids(f, 2), 0.0);
        if (deep) {
          Zf(f) = Zpf(f) = std::exp(k * z);
        } else {
          const double e1 = std::exp(k * z), e2 = std::exp(-k * (z + 2.0 * depth)),
                       d = 1.0 + std::exp(-2.0 * k * depth);
          Zf(f) = (e1 + e2) / d;
          Zpf(f) = (e1 - e2) / d;
        }
      }
      for (int a = 0; a < na; ++a) {
        const double th = 2.0 * pi * a / na, c = std::cos(th), sn = std::sin(th);
        for (int f = 0; f < nf; ++f) {
          const double x = hull.centroids(f, 0), y = hull.centroids(f, 1);
          const cplx ph = hull.areas(f) * std::exp(-I * (k * (x * c + y * sn)));
          e(f) = ph * Zf(f);
          dn(f) =
              ph * k * (Zpf(f) * hull.normals(f, 2) - I * Zf(f) * (hull.normals(f, 0) * c + hull.normals(f, 1) * sn));
        }
        H.row(a) = (e.transpose() * normals6.cast<cplx>()) - dn.transpose() * phi.leftCols(nd);
      }
      r.kochin_damping =
          (rho * omega * C * C * N / (2.0 * pi) * (2.0 * pi / na)) * (H.adjoint() * H).real().transpose();
    }
    if (settings.keep_panel_values) {
      r.radiation_potential = phi.leftCols(nd);
      r.diffraction_potential = phi.rightCols(nh);
      r.incident_potential = phi0;
    }
    r.ok = true;
  } catch (const std::exception& e) {
    r.ok = false;
    r.error = e.what();
  }
  return r;
}

Solver::Solver(std::vector<RigidBody> bodies, SolverSettings settings) : impl_(std::make_unique<Impl>()) {
  impl_->bodies = std::move(bodies);
  impl_->settings = std::move(settings);
  impl_->prepare();
}
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

FrequencyResult Solver::solve(double omega) const {
  SEABEM_REQUIRE(omega > 0 && std::isfinite(omega), "solver: omega must be positive and finite");
  return impl_->run(green::Kind::Wave, omega);
}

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
      out.push_back(impl_->run(green::Kind::Wave, w));
    }
    if (impl_->settings.progress) impl_->settings.progress("frequency done", i, n);
  }
  return out;
}

FrequencyResult Solver::solve_limit(green::Kind kind) const {
  SEABEM_REQUIRE(kind != green::Kind::Wave, "solve_limit: use solve(omega) for finite frequencies");
  const double w = kind == green::Kind::InfiniteFrequency ? std::numeric_limits<double>::infinity() : 0.0;
  return impl_->run(kind, w);
}

int Solver::dof_count() const { return impl_->dofs(); }
const Mesh& Solver::hull_mesh() const { return impl_->hull; }
const Eigen::VectorXi& Solver::hull_body() const { return impl_->hull_body; }
const Mesh& Solver::solved_mesh() const { return impl_->solved; }
Symmetry Solver::symmetry() const { return impl_->symmetry; }
const SolverSettings& Solver::settings() const { return impl_->settings; }
const Eigen::MatrixXd& Solver::generalised_normals() const { return impl_->normals6; }

}  // namespace seabem::solver
