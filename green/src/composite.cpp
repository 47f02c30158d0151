// SPDX-License-Identifier: GPL-3.0-or-later
// The composite Green function: exact Rankine panel integrals of 1/r and of every image the wave
// term declares (rankine.cpp), plus the wave term integrated over the source panel by a tiered
// quadrature, evaluated in one WaveTerm::evaluate call per tile of the block.
//
// Wave-term quadrature (WaveQuadrature in green.hpp): Capytaine 2.x/3.0 (Delhommeau, default
// "low_freq" singularities 1/r + 1/r1 extracted) integrates the wave part with the panel centroid
// only, except a free-surface panel's self term, where the -2K log(K r1) singularity is integrated
// analytically on a disc of the same area. Here distant panels use the centroid rule too, mid-range
// panels a 2 x 2 / 3-point Gauss rule and near panels a fan of triangles from the point of the
// panel nearest to the field point's free-surface image (where the log singularity sits),
// Duffy-collapsed (Duffy 1982) so that the Jacobian cancels the log / 1/r1 behaviour; the
// convergence of that rule with its order is shown in tests/green_composite_test.cpp.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"
#include "seabem/green/green.hpp"
#include "seabem/green/rankine.hpp"
#include "cpu_features.hpp"
#include "rankine_kernels.hpp"

namespace seabem::green {
namespace {

// Gauss-Legendre nodes and weights mapped to [0, 1] (ascending).
void gauss_legendre01(int n, std::vector<double>& x, std::vector<double>& w) {
  const GaussRule g = gauss_legendre(n);
  x.resize(g.x.size());
  w.resize(g.w.size());
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    x[i] = 0.5 * (1 - g.x[i]);
    w[i] = 0.5 * g.w[i];
  }
}

struct QuadPoint {
  Vec3 xi;
  double w;
};

PanelGeometry panel_of(const Mesh& m, int j) {
  std::array<Vec3, 4> v;
  const int nv = m.vertex_count(j);
  for (int k = 0; k < nv; ++k) v[k] = m.vertex(j, k);
  if (nv == 3) v[3] = v[0];
  return make_panel_geometry(v, nv);
}

// Point of the flat panel nearest to p (p projected on the plane, then clamped to the polygon).
Vec3 nearest_on_panel(const PanelGeometry& g, const Vec3& p) {
  const Vec3 q = p - (p - g.plane_point).dot(g.normal) * g.normal;
  bool inside = true;
  for (int k = 0; k < g.nv; ++k)
    if ((g.v[k] - q).dot(g.m[k]) < 0) inside = false;
  if (inside) return q;
  Vec3 best = g.v[0];
  double bd = std::numeric_limits<double>::infinity();
  for (int k = 0; k < g.nv; ++k) {
    const Vec3& a = g.v[k];
    const Vec3& b = g.v[(k + 1) % g.nv];
    const Vec3 e = b - a;
    const double ee = e.squaredNorm();
    const double t = ee > 0 ? std::clamp((q - a).dot(e) / ee, 0.0, 1.0) : 0.0;
    const Vec3 c = a + t * e;
    const double d = (c - q).squaredNorm();
    if (d < bd) bd = d, best = c;
  }
  return best;
}

/// Reflections each way of the finite-depth infinite-frequency image series (4 N + 1 images).
constexpr int kInfiniteFrequencyReflections = 24;

constexpr double kGrading = 2.0;  // u = t^2: tested in green_composite_test (lid self term)

class CompositeGreen final : public GreenFunction {
 public:
  CompositeGreen(const GreenSettings& s, std::shared_ptr<const WaveTerm> wave) : settings_(s), wave_(std::move(wave)) {
    far_ratio_ = s.far_field_ratio > 0 ? s.far_field_ratio : default_far_field_ratio;
    avx2_ = s.simd && detail::cpu_has_avx2_fma();
    const bool deep = std::isinf(s.depth);
    switch (s.kind) {
      case Kind::Rankine:
        wave_.reset();
        break;
      case Kind::ZeroFrequency:
        SEABEM_REQUIRE(deep, "the finite-depth zero-frequency Green function is not implemented");
        wave_.reset();
        images_.push_back({-1.0, 0.0, 1.0});
        break;
      case Kind::InfiniteFrequency:
        wave_.reset();
        images_.push_back({-1.0, 0.0, -1.0});
        if (!deep) {
          // G = 0 on z = 0 and dG/dz = 0 on z = -h: the images of the source reflected in both
          // planes, zeta + 2nh with coefficient (-1)^n and -zeta + 2nh with (-1)^(n+1), n in Z.
          // Each pair (n, -n) of image pairs adds O(zeta / (n h)^2) with alternating sign; the
          // series is cut at |n| = N with the last terms halved (the mean of two consecutive
          // partial sums), which leaves O(1/N^3) (docs/green_rankine.md).
          const double h = s.depth;
          for (int n = 1; n <= kInfiniteFrequencyReflections; ++n) {
            const double w = n == kInfiniteFrequencyReflections ? 0.5 : 1.0;
            const double sign = n % 2 == 0 ? 1.0 : -1.0;
            for (double side : {1.0, -1.0}) {
              images_.push_back({1.0, side * 2.0 * n * h, sign * w});
              images_.push_back({-1.0, side * 2.0 * n * h, -sign * w});
            }
          }
        }
        break;
      case Kind::Wave:
        SEABEM_REQUIRE(wave_ != nullptr, "Kind::Wave needs a wave term");
        images_ = wave_->images();
        break;
    }
    for (const Image& im : images_)
      SEABEM_REQUIRE(std::abs(std::abs(im.z_scale) - 1.0) < 1e-12, "image z_scale must be +1 or -1");
    const WaveQuadrature& q = s.wave_quadrature;
    SEABEM_REQUIRE(q.near_order >= 1 && q.near_order <= 32, "wave near_order must be 1..32");
    gauss_legendre01(q.near_order, gl_x_, gl_w_);
  }

  std::string settings() const override {
    std::ostringstream o;
    o.precision(10);
    const char* kind = settings_.kind == Kind::Rankine             ? "Rankine (1/r, unbounded fluid)"
                       : settings_.kind == Kind::ZeroFrequency     ? "zero frequency (1/r + 1/r1)"
                       : settings_.kind == Kind::InfiniteFrequency ? "infinite frequency (1/r - 1/r1)"
                                                                   : "wave";
    o << "green: " << kind << ", omega = " << settings_.omega << " rad/s, g = " << settings_.g
      << " m/s^2, depth = " << (std::isinf(settings_.depth) ? std::string("inf") : std::to_string(settings_.depth))
      << " m\n";
    o << "green.rankine: exact flat-panel integrals of 1/r and grad (Newman 1986) within " << far_ratio_ / 4
      << " panel radii, degree-5 rule (3x3 Gauss / 7-point triangle) to " << far_ratio_
      << ", degree-3 rule (2x2 Gauss) beyond" << (avx2_ ? " (AVX2 kernel)" : "")
      << "; self term: in-plane normal-derivative limit (no 2 pi jump)\n";
    o << "green.images:";
    if (images_.empty()) o << " none";
    if (images_.size() > 8) {
      o << " " << images_.size() << " (infinite frequency in depth h: zeta + 2nh with (-1)^n, -zeta + 2nh with "
        << "(-1)^(n+1), |n| <= " << kInfiniteFrequencyReflections << ", last terms halved)";
    } else {
      for (const Image& im : images_)
        o << " {zeta' = " << im.z_scale << " zeta + " << im.z_shift << ", coef " << im.coefficient << "}";
    }
    o << " (integrated exactly like 1/r)\n";
    if (wave_) {
      const WaveQuadrature& q = settings_.wave_quadrature;
      o << "green.wave: " << wave_->settings() << "\n";
      o << "green.wave_quadrature: centroid beyond " << q.one_point_ratio << " radii, 2x2/3-point Gauss beyond "
        << q.gauss_ratio << ", else Duffy fan from the image foot point with " << q.near_order << "^2 points per "
        << "sub-triangle";
    } else {
      o << "green.wave: none";
    }
    return o.str();
  }

  void influence(const Targets& targets, const Mesh& sources, const Block& block, Eigen::Ref<MatrixXcdR> S,
                 Eigen::Ref<MatrixXcdR> D) const override {
    check_block(targets, sources, block, S.rows(), S.cols(), D.rows(), D.cols());
    for_tiles(sources, block, [&](int r0, int r1, int c0, int c1, Scratch& sc) {
      rankine_tile(targets, block, r0, r1, c0, c1, sc, S, D);  // sets the tile; the wave term adds
      if (wave_) wave_tile(targets, block, r0, r1, c0, c1, sc, S, D);
    });
  }

  std::string static_key() const override {
    std::ostringstream o;
    o.precision(17);
    o << "1/r + images, far-field ratio " << far_ratio_ << ";";
    for (const Image& im : images_) o << " {" << im.z_scale << ", " << im.z_shift << ", " << im.coefficient << "}";
    return o.str();
  }

  void influence_static(const Targets& targets, const Mesh& sources, const Block& block, Eigen::Ref<Eigen::MatrixXd> S,
                        Eigen::Ref<Eigen::MatrixXd> D) const override {
    check_block(targets, sources, block, S.rows(), S.cols(), D.rows(), D.cols());
    for_tiles(sources, block, [&](int r0, int r1, int c0, int c1, Scratch& sc) {
      rankine_tile(targets, block, r0, r1, c0, c1, sc, S, D);
    });
  }

  void influence_parts(const Targets& targets, const Mesh& sources, const Block& block, Eigen::Ref<Eigen::MatrixXd> S,
                       Eigen::Ref<Eigen::MatrixXd> D, Eigen::Ref<MatrixXcdR> Sw,
                       Eigen::Ref<MatrixXcdR> Dw) const override {
    check_block(targets, sources, block, S.rows(), S.cols(), D.rows(), D.cols());
    check_block(targets, sources, block, Sw.rows(), Sw.cols(), Dw.rows(), Dw.cols());
    Sw.setZero();
    Dw.setZero();
    for_tiles(sources, block, [&](int r0, int r1, int c0, int c1, Scratch& sc) {
      rankine_tile(targets, block, r0, r1, c0, c1, sc, S, D);
      if (wave_) wave_tile(targets, block, r0, r1, c0, c1, sc, Sw, Dw);
    });
  }

  void influence_wave(const Targets& targets, const Mesh& sources, const Block& block, Eigen::Ref<MatrixXcdR> S,
                      Eigen::Ref<MatrixXcdR> D) const override {
    check_block(targets, sources, block, S.rows(), S.cols(), D.rows(), D.cols());
    S.setZero();
    D.setZero();
    if (!wave_) return;
    for_tiles(sources, block, [&](int r0, int r1, int c0, int c1, Scratch& sc) {
      wave_tile(targets, block, r0, r1, c0, c1, sc, S, D);
    });
  }

  PointGreen point(const Vec3& x, const Vec3& xi) const override {
    PointGreen p;
    const Vec3 d = x - xi;
    const double r = d.norm();
    p.rankine = 1.0 / r;
    p.grad_rankine = (-d / (r * r * r)).cast<cplx>();
    for (const Image& im : images_) {
      const Vec3 xi_i(xi.x(), xi.y(), im.z_scale * xi.z() + im.z_shift);
      const Vec3 di = x - xi_i;
      const double ri = di.norm();
      p.image += im.coefficient / ri;
      p.grad_image += (-im.coefficient * di / (ri * ri * ri)).cast<cplx>();
    }
    if (wave_) {
      const double R = std::hypot(d.x(), d.y());
      const WavePoint wp{R, std::min(x.z(), 0.0), std::min(xi.z(), 0.0)};
      WaveValue wv;
      wave_->evaluate(std::span<const WavePoint>(&wp, 1), std::span<WaveValue>(&wv, 1));
      p.wave = wv.g;
      const double ex = R > 0 ? d.x() / R : 0.0, ey = R > 0 ? d.y() / R : 0.0;
      p.grad_wave = Eigen::Vector3cd(wv.g_R * ex, wv.g_R * ey, wv.g_z);
    }
    p.total = p.rankine + p.image + p.wave;
    p.grad_total = p.grad_rankine + p.grad_image + p.grad_wave;
    return p;
  }

 private:
  // Per-tile scratch (local to one influence() call: no shared mutable state).
  struct Column {
    PanelGeometry geometry;
    std::vector<PanelGeometry> images;
    std::array<QuadPoint, 4> gauss;  // 2x2 (quad) or 3-point (triangle) rule
    int ngauss = 0;
  };
  struct WaveMeta {
    int i, j;  // local row / column in the block
    double w, ex, ey;
  };
  struct Scratch {
    std::vector<Column> cols;
    std::vector<WavePoint> points;
    std::vector<WaveValue> values;
    std::vector<WaveMeta> meta;
  };

  static void check_block(const Targets& targets, const Mesh& sources, const Block& block, Eigen::Index sr,
                          Eigen::Index sc, Eigen::Index dr, Eigen::Index dc) {
    SEABEM_REQUIRE(targets.points && targets.normals, "influence: targets need points and normals");
    const int nr = block.row_end - block.row_begin, nc = block.col_end - block.col_begin;
    SEABEM_REQUIRE(nr >= 0 && nc >= 0 && sr == nr && sc == nc && dr == nr && dc == nc,
                   "influence: S and D must be (row_end-row_begin) x (col_end-col_begin)");
    SEABEM_REQUIRE(block.row_begin >= 0 && block.row_end <= targets.points->rows() && block.col_begin >= 0 &&
                       block.col_end <= sources.panel_count(),
                   "influence: block out of range");
  }

  /// Calls f(r0, r1, c0, c1, scratch) on tiles of 64 x 64 of the block, columns prepared once.
  template <class F>
  void for_tiles(const Mesh& sources, const Block& block, F&& f) const {
    constexpr int tile = 64;
    // One scratch per thread for the whole run: its vectors keep their capacity from block to
    // block (fresh ones per call were a stream of large allocations and page faults).
    thread_local Scratch scratch;
    for (int c0 = block.col_begin; c0 < block.col_end; c0 += tile) {
      const int c1 = std::min(c0 + tile, block.col_end);
      prepare_columns(sources, c0, c1, scratch);
      for (int r0 = block.row_begin; r0 < block.row_end; r0 += tile)
        f(r0, std::min(r0 + tile, block.row_end), c0, c1, scratch);
    }
  }

  void prepare_columns(const Mesh& sources, int c0, int c1, Scratch& sc) const {
    sc.cols.resize(static_cast<std::size_t>(c1 - c0));
    for (int j = c0; j < c1; ++j) {
      Column& c = sc.cols[static_cast<std::size_t>(j - c0)];
      c.geometry = panel_of(sources, j);
      c.images.clear();
      for (const Image& im : images_) c.images.push_back(image_panel_geometry(c.geometry, im.z_scale, im.z_shift));
      const PanelGeometry& g = c.geometry;
      c.ngauss = 0;
      if (g.nv == 4) {
        // The 2 x 2 Gauss rule of the bilinear map (exact for cubics in (s, t)): the panel's own
        // degree-3 Rankine tier rule.
        for (int k = 0; k < g.n3; ++k)
          c.gauss[static_cast<std::size_t>(c.ngauss++)] = {g.rule3[static_cast<std::size_t>(k)].xi,
                                                           g.rule3[static_cast<std::size_t>(k)].w};
      } else if (g.nv == 3) {
        // Strang & Fix 3-point rule (degree 2).
        const double bc[3][3] = {{2. / 3, 1. / 6, 1. / 6}, {1. / 6, 2. / 3, 1. / 6}, {1. / 6, 1. / 6, 2. / 3}};
        for (auto& l : bc)
          c.gauss[static_cast<std::size_t>(c.ngauss++)] = {l[0] * g.v[0] + l[1] * g.v[1] + l[2] * g.v[2], g.area / 3};
      }
    }
  }

  /// Sets S and D on the tile to the 1/r + images part (every entry written, so no zeroing
  /// before it). Rows go in fours: where the four field points fall in the same quadrature tier
  /// of a source (or image) panel, one AVX2 call sums the rule for all four
  /// (rankine_avx2.cpp; scalar rankine_integral otherwise, and on CPUs without AVX2).
  template <class MS, class MD>
  void rankine_tile(const Targets& t, const Block& b, int r0, int r1, int c0, int c1, const Scratch& sc, MS& S,
                    MD& D) const {
    const Points& P = *t.points;
    const Points& N = *t.normals;
    const std::size_t ni = images_.size();
    for (int j = c0; j < c1; ++j) {
      const Column& c = sc.cols[static_cast<std::size_t>(j - c0)];
      const int jl = j - b.col_begin;
      for (int i0 = r0; i0 < r1; i0 += 4) {
        const int nb = std::min(4, r1 - i0);
        double s[4] = {0, 0, 0, 0}, d[4] = {0, 0, 0, 0};
        double xs[4], ys[4], zs[4];
        for (int l = 0; l < nb; ++l) {
          xs[l] = P(i0 + l, 0);
          ys[l] = P(i0 + l, 1);
          zs[l] = P(i0 + l, 2);
        }
        for (std::size_t k = 0; k <= ni; ++k) {
          const PanelGeometry& g = k == 0 ? c.geometry : c.images[k - 1];
          const double coef = k == 0 ? 1.0 : images_[k - 1].coefficient;
          int tier = -1;
          if (avx2_ && nb == 4 && g.nv > 0) {
            tier = rankine_tier(g, P.row(i0).transpose(), far_ratio_);
            for (int l = 1; l < 4 && tier > 0; ++l)
              if (rankine_tier(g, P.row(i0 + l).transpose(), far_ratio_) != tier) tier = -1;
          }
          if (tier > 0) {
            int n = 0;
            const PanelQuadPoint* q = rankine_tier_rule(g, tier, n);
            double v[4], gx[4], gy[4], gz[4];
            detail::rule_sum_x4_avx2(q, n, xs, ys, zs, v, gx, gy, gz);
            for (int l = 0; l < 4; ++l) {
              s[l] += coef * v[l];
              d[l] += coef * (N(i0 + l, 0) * gx[l] + N(i0 + l, 1) * gy[l] + N(i0 + l, 2) * gz[l]);
            }
          } else {
            for (int l = 0; l < nb; ++l) {
              const RankineIntegral ri = rankine_integral(g, P.row(i0 + l).transpose(), far_ratio_);
              s[l] += coef * ri.value;
              d[l] += coef * N.row(i0 + l).dot(ri.gradient.transpose());
            }
          }
        }
        for (int l = 0; l < nb; ++l) {
          const int il = i0 + l - b.row_begin;
          S(il, jl) = s[l];
          D(il, jl) = d[l];
        }
      }
    }
  }

  void push_point(Scratch& sc, int il, int jl, const Vec3& x, const Vec3& xi, double w) const {
    const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
    const double R = std::sqrt(dx * dx + dy * dy);
    sc.points.push_back({R, std::min(x.z(), 0.0), std::min(xi.z(), 0.0)});  // wave terms need z, zeta <= 0
    const double inv = R > 0 ? 1.0 / R : 0.0;
    sc.meta.push_back({il, jl, w, dx * inv, dy * inv});
  }

  void wave_tile(const Targets& t, const Block& b, int r0, int r1, int c0, int c1, Scratch& sc,
                 Eigen::Ref<MatrixXcdR>& S, Eigen::Ref<MatrixXcdR>& D) const {
    const Points& P = *t.points;
    const Points& N = *t.normals;
    const WaveQuadrature& q = settings_.wave_quadrature;
    sc.points.clear();
    sc.meta.clear();
    const std::size_t guess = static_cast<std::size_t>(r1 - r0) * static_cast<std::size_t>(c1 - c0) * 2;
    sc.points.reserve(guess);
    sc.meta.reserve(guess);
    const int n = q.near_order;
    for (int j = c0; j < c1; ++j) {
      const Column& c = sc.cols[static_cast<std::size_t>(j - c0)];
      const PanelGeometry& g = c.geometry;
      if (g.nv == 0) continue;
      const int jl = j - b.col_begin;
      for (int i = r0; i < r1; ++i) {
        const Vec3 x = P.row(i).transpose();
        const Vec3 ximg(x.x(), x.y(), -x.z());  // where the free-surface log singularity sits
        const double d_direct = (x - g.centroid).norm(), d_image = (ximg - g.centroid).norm();
        const double dn = std::min(d_direct, d_image);
        const int il = i - b.row_begin;
        if (dn > q.one_point_ratio * g.radius) {
          push_point(sc, il, jl, x, g.centroid, g.area);
        } else if (dn > q.gauss_ratio * g.radius) {
          for (int k = 0; k < c.ngauss; ++k)
            push_point(sc, il, jl, x, c.gauss[static_cast<std::size_t>(k)].xi, c.gauss[static_cast<std::size_t>(k)].w);
        } else {
          // Fan of triangles (F, v_k, v_k+1) from the foot point F, Duffy map
          // xi = F + u (v_k - F) + u v (v_k+1 - v_k), Jacobian 2 A_k u.
          const Vec3 F = nearest_on_panel(g, d_image <= d_direct ? ximg : x);
          for (int k = 0; k < g.nv; ++k) {
            const Vec3& va = g.v[k];
            const Vec3& vb = g.v[(k + 1) % g.nv];
            const double two_area = (va - F).cross(vb - F).norm();
            if (two_area <= 1e-14 * g.area) continue;
            for (int a = 0; a < n; ++a)
              for (int bq = 0; bq < n; ++bq) {
                // Radial grading u = t^q (Jacobian q t^(q-1)) makes u log u smooth enough for Gauss.
                const double t = gl_x_[static_cast<std::size_t>(a)], v = gl_x_[static_cast<std::size_t>(bq)];
                const double u = std::pow(t, kGrading);
                const double w = gl_w_[static_cast<std::size_t>(a)] * gl_w_[static_cast<std::size_t>(bq)] * two_area *
                                 u * kGrading * std::pow(t, kGrading - 1);
                push_point(sc, il, jl, x, F + u * (va - F) + u * v * (vb - va), w);
              }
          }
        }
      }
    }
    sc.values.resize(sc.points.size());
    wave_->evaluate(std::span<const WavePoint>(sc.points), std::span<WaveValue>(sc.values));
    for (std::size_t p = 0; p < sc.points.size(); ++p) {
      const WaveMeta& m = sc.meta[p];
      const WaveValue& v = sc.values[p];
      const int i = b.row_begin + m.i;
      S(m.i, m.j) += m.w * v.g;
      // At R = 0 the horizontal direction is undefined and g_R = 0 by symmetry: skip it (some
      // wave terms return NaN for g_R there).
      const double nh = N(i, 0) * m.ex + N(i, 1) * m.ey;
      cplx dd = N(i, 2) * v.g_z;
      if (nh != 0) dd += nh * v.g_R;
      D(m.i, m.j) += m.w * dd;
    }
  }

  GreenSettings settings_;
  std::shared_ptr<const WaveTerm> wave_;
  std::vector<Image> images_;
  double far_ratio_ = default_far_field_ratio;
  bool avx2_ = false;
  std::vector<double> gl_x_, gl_w_;
};

}  // namespace

void GreenFunction::influence_static(const Targets&, const Mesh&, const Block&, Eigen::Ref<Eigen::MatrixXd>,
                                     Eigen::Ref<Eigen::MatrixXd>) const {
  throw Error("this Green function does not split its influence (static_key() is empty)");
}

void GreenFunction::influence_wave(const Targets&, const Mesh&, const Block&, Eigen::Ref<MatrixXcdR>,
                                   Eigen::Ref<MatrixXcdR>) const {
  throw Error("this Green function does not split its influence (static_key() is empty)");
}

void GreenFunction::influence_parts(const Targets& targets, const Mesh& sources, const Block& block,
                                    Eigen::Ref<Eigen::MatrixXd> S_static, Eigen::Ref<Eigen::MatrixXd> D_static,
                                    Eigen::Ref<MatrixXcdR> S_wave, Eigen::Ref<MatrixXcdR> D_wave) const {
  influence_static(targets, sources, block, S_static, D_static);
  influence_wave(targets, sources, block, S_wave, D_wave);
}

std::unique_ptr<GreenFunction> make_composite_green_function(const GreenSettings& settings,
                                                             std::shared_ptr<const WaveTerm> wave) {
  return std::make_unique<CompositeGreen>(settings, std::move(wave));
}

void assemble_dense(const GreenFunction& green, const Targets& targets, const Mesh& sources, MatrixXcdR& S,
                    MatrixXcdR& D) {
  SEABEM_REQUIRE(targets.points && targets.normals, "assemble_dense: targets need points and normals");
  const int nr = static_cast<int>(targets.points->rows()), nc = sources.panel_count();
  S.resize(nr, nc);
  D.resize(nr, nc);
  constexpr int tile = 128;
  const int tr = (nr + tile - 1) / tile, tc = (nc + tile - 1) / tile;
  const int ntiles = tr * tc;
  std::exception_ptr error;  // an exception must not leave the parallel region
#pragma omp parallel for schedule(dynamic)
  for (int t = 0; t < ntiles; ++t) {
    const int r0 = (t / tc) * tile, c0 = (t % tc) * tile;
    const Block b{r0, std::min(r0 + tile, nr), c0, std::min(c0 + tile, nc)};
    try {
      green.influence(targets, sources, b,
                      S.block(b.row_begin, b.col_begin, b.row_end - b.row_begin, b.col_end - b.col_begin),
                      D.block(b.row_begin, b.col_begin, b.row_end - b.row_begin, b.col_end - b.col_begin));
    } catch (...) {
#pragma omp critical(seabem_assemble_dense_error)
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace seabem::green
