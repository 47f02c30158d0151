// SPDX-License-Identifier: GPL-3.0-or-later
// Influence matrices of one frequency for every parity class (docs/solver.md): each image's
// influence is evaluated once and added into every class with its character; the 1/r + images
// part is kept between frequencies when the Green function splits; the matrices' storage is
// allocated once per run and reused. Also the derivative of the single-layer potentials along a
// direction field on the hull (forward speed: the steady flow's convective term).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seabem/error.hpp"
#include "solver_detail.hpp"

namespace seabem::solver::detail {
namespace {

/// Runs body(t) for t in [0, tiles) on OpenMP threads; the first exception is rethrown. Tiles not
/// yet started are skipped once the settings ask to cancel, and Cancelled is thrown.
template <class F>
void parallel_tiles(const SolverSettings& settings, long tiles, F&& body) {
  std::string failure;
#pragma omp parallel for schedule(dynamic, 1)
  for (long t = 0; t < tiles; ++t) {
    if (cancel_requested(settings)) continue;
    try {
      body(t);
    } catch (const std::exception& e) {
#pragma omp critical(seabem_solver_failure)
      failure = e.what();
    }
  }
  check_cancel(settings);
  if (!failure.empty()) throw Error(failure);
}

/// dst_p (+)= chi_p(k) src for every class p, into the rows x cols tile at (r0, c0).
template <class Dst, class Src>
void accumulate(const Geometry& g, std::vector<Dst>& dS, std::vector<Dst>& dD, int r0, int c0, int k, const Src& srcS,
                const Src& srcD) {
  const auto rows = srcS.rows(), cols = srcS.cols();
  for (int p = 0; p < g.classes(); ++p) {
    auto Sb = dS[static_cast<std::size_t>(p)].block(r0, c0, rows, cols);
    auto Db = dD[static_cast<std::size_t>(p)].block(r0, c0, rows, cols);
    if (k == 0) {
      Sb = srcS;
      Db = srcD;
    } else {
      const double c = character(g.images[static_cast<std::size_t>(p)], g.images[static_cast<std::size_t>(k)]);
      Sb += c * srcS;
      Db += c * srcD;
    }
  }
}

/// Per-thread scratch of the tile loop.
struct TileScratch {
  green::MatrixXcdR S, D;
  Eigen::MatrixXd R, RD;
  std::vector<Eigen::MatrixXd> tS, tD;
};

}  // namespace

std::unique_ptr<Workspace> Assembler::acquire() const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pool_.empty()) {
      auto w = std::move(pool_.back());
      pool_.pop_back();
      return w;
    }
  }
  auto w = std::make_unique<Workspace>();
  const int ns = geometry_.solved.panel_count();
  for (int p = 0; p < geometry_.classes(); ++p) {
    w->S.emplace_back(ns, ns);
    w->D.emplace_back(ns, ns);
    w->lu.push_back(make_linear_solver(settings_.linear_solver));
    w->lu.back()->set_cancel(settings_.cancel);  // a second Ctrl-C also stops a large LU between blocks
  }
  return w;
}

void Assembler::release(std::unique_ptr<Workspace> w) const {
  std::lock_guard<std::mutex> lock(mutex_);
  pool_.push_back(std::move(w));
}

std::shared_ptr<Assembler::StaticPart> Assembler::static_part_for(const std::string& key, bool& build) const {
  // Kept from the second frequency on: a one-frequency run needs no extra memory, a sweep
  // computes the static part twice instead of once.
  const int m = geometry_.classes(), ns = geometry_.solved.panel_count();
  const double gib = 16.0 * m * static_cast<double>(ns) * ns / (1024.0 * 1024.0 * 1024.0);
  std::lock_guard<std::mutex> lock(mutex_);
  build = false;
  if (key.empty()) return nullptr;
  if (static_part_ && static_part_->key == key) return std::const_pointer_cast<StaticPart>(static_part_);
  build = settings_.static_cache_gib > 0 && gib <= settings_.static_cache_gib && static_misses_++ > 0;
  if (!build) return nullptr;
  auto fresh = std::make_shared<StaticPart>();
  fresh->key = key;
  fresh->S.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(ns, ns));
  fresh->D.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(ns, ns));
  return fresh;
}

bool Assembler::assemble(const green::GreenFunction& green, bool split_static, Workspace& w) const {
  const Geometry& g = geometry_;
  const int m = g.classes(), ns = g.solved.panel_count();
  for (int p = 0; p < m; ++p) {  // no-op when the storage came back from the last frequency
    w.S[static_cast<std::size_t>(p)].resize(ns, ns);
    w.D[static_cast<std::size_t>(p)].resize(ns, ns);
  }
  const std::string key = split_static ? green.static_key() : "";
  bool build = false;
  std::shared_ptr<StaticPart> part = static_part_for(key, build);
  const StaticPart* cached = build ? nullptr : part.get();
  StaticPart* fresh = build ? part.get() : nullptr;
  const green::Targets targets{&g.solved.centroids, &g.solved.normals};
  const int bs = std::max(8, settings_.block_size);
  const int nb = (ns + bs - 1) / bs;
  std::string failure;
#pragma omp parallel
  {
    TileScratch sc;
#pragma omp for schedule(dynamic, 1)
    for (long t = 0; t < static_cast<long>(nb) * nb; ++t) {
      if (cancel_requested(settings_)) continue;  // abandon: the remaining tiles are skipped
      const int bi = static_cast<int>(t / nb), bj = static_cast<int>(t % nb);
      const green::Block blk{bi * bs, std::min(ns, (bi + 1) * bs), bj * bs, std::min(ns, (bj + 1) * bs)};
      const int rows = blk.row_end - blk.row_begin, cols = blk.col_end - blk.col_begin;
      try {
        if (key.empty() && m == 1) {
          green.influence(targets, g.solved, blk, w.S[0].block(blk.row_begin, blk.col_begin, rows, cols),
                          w.D[0].block(blk.row_begin, blk.col_begin, rows, cols));
          continue;
        }
        sc.S.resize(rows, cols);
        sc.D.resize(rows, cols);
        if (key.empty()) {
          for (int k = 0; k < m; ++k) {
            green.influence(targets, g.image_meshes[static_cast<std::size_t>(k)], blk, sc.S, sc.D);
            accumulate(g, w.S, w.D, blk.row_begin, blk.col_begin, k, sc.S, sc.D);
          }
          continue;
        }
        // Split: wave sums and static sums apart, then added, with the same arithmetic whether the
        // static part is kept, being kept, or not kept (tile-local): results do not depend on
        // which frequencies were solved before.
        const bool local = !cached && !fresh;
        if (local) {
          sc.tS.resize(static_cast<std::size_t>(m));
          sc.tD.resize(static_cast<std::size_t>(m));
          for (int p = 0; p < m; ++p) {
            sc.tS[static_cast<std::size_t>(p)].resize(rows, cols);
            sc.tD[static_cast<std::size_t>(p)].resize(rows, cols);
          }
        }
        for (int k = 0; k < m; ++k) {
          const Mesh& src = g.image_meshes[static_cast<std::size_t>(k)];
          if (cached) {
            green.influence_wave(targets, src, blk, sc.S, sc.D);
          } else {
            sc.R.resize(rows, cols);
            sc.RD.resize(rows, cols);
            green.influence_parts(targets, src, blk, sc.R, sc.RD, sc.S, sc.D);
            if (fresh)
              accumulate(g, fresh->S, fresh->D, blk.row_begin, blk.col_begin, k, sc.R, sc.RD);
            else
              accumulate(g, sc.tS, sc.tD, 0, 0, k, sc.R, sc.RD);
          }
          accumulate(g, w.S, w.D, blk.row_begin, blk.col_begin, k, sc.S, sc.D);
        }
        for (int p = 0; p < m; ++p) {
          const auto q = static_cast<std::size_t>(p);
          const int r0 = local ? 0 : blk.row_begin, c0 = local ? 0 : blk.col_begin;
          const Eigen::MatrixXd& Ps = local ? sc.tS[q] : (cached ? cached->S[q] : fresh->S[q]);
          const Eigen::MatrixXd& Pd = local ? sc.tD[q] : (cached ? cached->D[q] : fresh->D[q]);
          w.S[q].block(blk.row_begin, blk.col_begin, rows, cols) += Ps.block(r0, c0, rows, cols).cast<cplx>();
          w.D[q].block(blk.row_begin, blk.col_begin, rows, cols) += Pd.block(r0, c0, rows, cols).cast<cplx>();
        }
      } catch (const std::exception& e) {
#pragma omp critical(seabem_solver_failure)
        failure = e.what();
      }
    }
  }
  check_cancel(settings_);  // a half-built static part is not kept
  if (!failure.empty()) throw Error(failure);
  if (fresh) {
    std::lock_guard<std::mutex> lock(mutex_);
    static_part_ = part;
  }
  return cached != nullptr;
}

std::shared_ptr<Assembler::GradientStatic> Assembler::gradient_static_for(const std::string& key, bool& build) const {
  const int m = geometry_.classes(), ns = geometry_.solved.panel_count(), nh = geometry_.solved_hull;
  const double gib = 8.0 * m * static_cast<double>(nh) * ns / (1024.0 * 1024.0 * 1024.0);
  std::lock_guard<std::mutex> lock(mutex_);
  build = false;
  if (key.empty()) return nullptr;
  if (gradient_static_ && gradient_static_->key == key) return gradient_static_;
  build = settings_.static_cache_gib > 0 && gib <= settings_.static_cache_gib;
  if (!build) return nullptr;
  auto fresh = std::make_shared<GradientStatic>();
  fresh->key = key;
  fresh->D.assign(static_cast<std::size_t>(m), Eigen::MatrixXd(nh, ns));
  return fresh;
}

/// out_p(rows of blk) += chi_p(k) (-1/(4 pi)) D^(k) sigma_p for every image k: the wave and the static
/// (1/r + images) parts of D formed apart and added, with the same arithmetic whether the static part
/// is kept (cached), being kept (fresh) or not (local), so results do not depend on earlier problems.
void Assembler::add_directional_tile(const green::GreenFunction& green, bool split, const green::Targets& targets,
                                     const green::Block& blk, const GradientStatic* cached, GradientStatic* fresh,
                                     const std::vector<Eigen::MatrixXcd>& sigma,
                                     std::vector<Eigen::MatrixXcd>& out) const {
  const Geometry& g = geometry_;
  const int m = g.classes(), rows = blk.row_end - blk.row_begin, cols = blk.col_end - blk.col_begin;
  const cplx scale(-1.0 / (4.0 * std::numbers::pi));
  green::MatrixXcdR S(rows, cols), D(rows, cols);
  Eigen::MatrixXd R(rows, cols), RD(rows, cols);
  for (int k = 0; k < m; ++k) {
    const Mesh& src = g.image_meshes[static_cast<std::size_t>(k)];
    if (!split) {
      green.influence(targets, src, blk, S, D);
    } else if (cached) {
      green.influence_wave(targets, src, blk, S, D);
      D += cached->D[static_cast<std::size_t>(k)].block(blk.row_begin, blk.col_begin, rows, cols).cast<cplx>();
    } else {
      green.influence_parts(targets, src, blk, R, RD, S, D);
      if (fresh) fresh->D[static_cast<std::size_t>(k)].block(blk.row_begin, blk.col_begin, rows, cols) = RD;
      D += RD.cast<cplx>();
    }
    for (int p = 0; p < m; ++p) {
      const auto& s = sigma[static_cast<std::size_t>(p)];
      if (s.cols() == 0) continue;
      const double c = character(g.images[static_cast<std::size_t>(p)], g.images[static_cast<std::size_t>(k)]);
      out[static_cast<std::size_t>(p)].middleRows(blk.row_begin, rows).noalias() +=
          (c * scale) * (D * s.middleRows(blk.col_begin, cols));
    }
  }
}

std::vector<Eigen::MatrixXcd> Assembler::directional_derivative(const green::GreenFunction& green,
                                                                const DerivativePoints& at,
                                                                const std::vector<Eigen::MatrixXcd>& sigma) const {
  const Geometry& g = geometry_;
  const int m = g.classes(), ns = g.solved.panel_count(), nh = g.solved_hull;
  const Points& directions = *at.directions;
  std::vector<Eigen::MatrixXcd> out(static_cast<std::size_t>(m));
  for (int p = 0; p < m; ++p) {
    const auto& s = sigma[static_cast<std::size_t>(p)];
    if (s.cols() == 0) continue;
    out[static_cast<std::size_t>(p)] = Eigen::MatrixXcd::Zero(nh, s.cols());
    if (at.points) continue;
    // On the body: the jump of the single layer's gradient, (sigma / 2) n on the fluid side.
    const Eigen::VectorXd dn = (directions.topRows(nh).array() * g.solved.normals.topRows(nh).array()).rowwise().sum();
    out[static_cast<std::size_t>(p)] = (0.5 * dn).cast<cplx>().asDiagonal() * s.topRows(nh);
  }
  const green::Targets targets{at.points ? at.points : &g.solved.centroids, &directions};
  const int bs = std::max(8, settings_.block_size);
  const int nrb = (nh + bs - 1) / bs, ncb = (ns + bs - 1) / bs;
  const std::string key = at.cache_key.empty() ? "" : at.cache_key + "|" + green.static_key();
  const bool split = !green.static_key().empty();
  bool build = false;
  const std::shared_ptr<GradientStatic> part = split ? gradient_static_for(key, build) : nullptr;
  const GradientStatic* cached = build ? nullptr : part.get();
  GradientStatic* fresh = build ? part.get() : nullptr;
  // One row block per task, so that each task owns its rows of the result.
  parallel_tiles(settings_, nrb, [&](long bi) {
    const int r0 = static_cast<int>(bi) * bs, r1 = std::min(nh, r0 + bs);
    for (int bj = 0; bj < ncb; ++bj)
      add_directional_tile(green, split, targets, {r0, r1, bj * bs, std::min(ns, (bj + 1) * bs)}, cached, fresh, sigma,
                           out);
  });
  if (fresh) {
    std::lock_guard<std::mutex> lock(mutex_);
    gradient_static_ = part;
  }
  return out;
}

}  // namespace seabem::solver::detail
