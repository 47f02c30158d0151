// SPDX-License-Identifier: GPL-3.0-or-later
// Finite-depth wave term of the free-surface Green function (docs/green_finite_depth.md).
//
// Depth h, K = omega^2/g, k0 tanh(k0 h) = K, k_n tan(k_n h) = -K (n >= 1). With
//   v1 = z + zeta + 2h in [0, 2h],  v2 = z - zeta in [-h, h],  2 cosh a cosh b = cosh(a+b) + cosh(a-b),
// the wavenumber integral (Wehausen & Laitone 1960 eq. 13.18; John 1950)
//   G = 1/r + 1/r2 + P(R, v1) + P(R, v2) + i pi C0 [cosh k0 v1 + cosh k0 v2] J0(k0 R),
//   P(R, v) = PV int_0^inf (k + K) e^-kh cosh(kv) / (k sinh kh - K cosh kh) J0(kR) dk,
// and John's (1950) eigenfunction series (Newman 1985 eq. 4; Linton 1999)
//   G = sum_{v = v1, v2} { pi C0 cosh(k0 v) [-Y0 + i J0](k0 R) + 2 sum_n C_n cos(k_n v) K0(k_n R) },
//   C0 = (k0^2 - K^2) / (h (k0^2 - K^2) + K),  C_n = (k_n^2 + K^2) / (h (k_n^2 + K^2) - K),
// both split G into two functions of (R, v) only. Images declared: 1/r1 (zeta -> -zeta) and
// 1/r2 (zeta -> -2h - zeta). The returned wave term is
//   W = G - 1/r - 1/r1 - 1/r2 = F(R, v1) + F(R, |v2|) + 1/sqrt(R^2 + (2h - |v2|)^2) + i Im,
//   F(R, v) = P(R, v) - 1/sqrt(R^2 + (2h - v)^2),   Im W = pi C0 [cosh k0 v1 + cosh k0 v2] J0(k0 R),
// F real, analytic on [0, h] x [0, 2h] except at the corner (R, v) = (0, 2h) (z = zeta = 0), where it
// has the deep-water logarithm. There F - T is tabulated, T = 2K I(KR, K(2h - v)) the deep-water PV
// integral I(X, Y) = PV int_0^inf e^-tY J0(tX)/(t - 1) dt = F_deep(X, Y)/2, evaluated by the deep-water
// wave term's fast kernels (wave_deep.cpp; I = -e^-Y [(pi/2)(H0(X) + Y0(X)) + int_0^Y e^t
// (X^2+t^2)^-1/2 dt], Newman 1985).
// Near field R < h: piecewise 2-D Chebyshev tables of F (F - T in the corner R < c, 2h - v < c,
// c = min(h/4, 2/K)), built per object from exact node values (the wavenumber integral on R < c,
// John's series on R >= c), with 1-D companions J0(k0 R) and C0 cosh(k0 v) on the same tiles for
// Im W. Far field R >= h:
// the propagating mode in closed form (glibc J0, Y0, J1, Y1) plus a 2-D Chebyshev table of the
// evanescent sum E(R, v) = 2 sum C_n cos(k_n v) K0(k_n R), zero beyond R_max (E < 1e-14).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"
#include "cpu_features.hpp"
#include "wave_deep_tables.hpp"
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif
#include "seabem/green/green.hpp"

namespace seabem::green {

namespace {

constexpr double pi = std::numbers::pi;
constexpr int kN = 12;  // Chebyshev degree + 1 per direction and tile (even)
using V4 = double __attribute__((vector_size(32)));
static_assert(kN % 2 == 0);

// ---------------------------------------------------------------------------------------------
// One tile's sums s = {sum_ab c_ab Tx_a Ty_b, sum c_ab Tx'_a Ty_b, sum c_ab Tx_a Ty'_b} (kN x kN
// coefficients c[a * kN + b]): w_b = sum_a Tx_a c_ab and wd_b = sum_a Tx'_a c_ab in 4-wide vectors
// (GCC/Clang vector extension). Two clones chosen at load time (ifunc): x86-64-v3 (AVX2 + FMA,
// one ymm per four coefficients) and the baseline (SSE2 pairs); same formulas.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SEABEM_FD_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SEABEM_FD_CLONES
#endif
static_assert(kN % 4 == 0, "tile_sums works on rows of four coefficients");
SEABEM_FD_CLONES void tile_sums(const double* c, const double* Tx, const double* dTx, const double* Ty,
                                const double* dTy, double s[3]) {
  constexpr int nb = kN / 4;
  V4 w[nb] = {}, wd[nb] = {};
  for (int a = 0; a < kN; ++a) {
    const double ta = Tx[a], da = dTx[a];
    for (int k = 0; k < nb; ++k) {
      V4 row;
      std::memcpy(&row, c + a * kN + 4 * k, sizeof row);
      w[k] += ta * row;
      wd[k] += da * row;
    }
  }
  V4 s4 = {}, sR4 = {}, sv4 = {};
  for (int k = 0; k < nb; ++k) {
    V4 ty, dty;
    std::memcpy(&ty, Ty + 4 * k, sizeof ty);
    std::memcpy(&dty, dTy + 4 * k, sizeof dty);
    s4 += w[k] * ty;
    sR4 += wd[k] * ty;
    sv4 += w[k] * dty;
  }
  s[0] = (s4[0] + s4[1]) + (s4[2] + s4[3]);
  s[1] = (sR4[0] + sR4[1]) + (sR4[2] + sR4[3]);
  s[2] = (sv4[0] + sv4[1]) + (sv4[2] + sv4[3]);
}

// ---------------------------------------------------------------------------------------------
// Piecewise tensor Chebyshev table of a real function f(R, v) on a grid of tiles.
struct ChebTable {
  std::vector<double> rb, vb;  // tile breaks, ascending
  std::vector<double> coef;    // per tile (ir * nvt + iv): kN x kN, c[a * kN + b], a along R
  // Optional 1-D companions on the same breaks (near table: J0(k0 R) and C0 cosh(k0 v)), per tile kN.
  std::vector<double> rfun, vfun;

  /// 1-D Chebyshev coefficients per tile from values at nodes(b): (#tiles * kN).
  static std::vector<double> fit1d(const std::vector<double>& vals) {
    std::vector<double> c(vals.size(), 0.0);
    const std::size_t nt = vals.size() / kN;
    for (std::size_t t = 0; t < nt; ++t)
      for (int a = 0; a < kN; ++a) {
        double s = 0;
        for (int m = 0; m < kN; ++m) s += std::cos(pi * a * (m + 0.5) / kN) * vals[t * kN + m];
        c[t * kN + a] = s * (a == 0 ? 1.0 : 2.0) / kN;
      }
    return c;
  }

  int nrt() const { return static_cast<int>(rb.size()) - 1; }
  int nvt() const { return static_cast<int>(vb.size()) - 1; }

  static int locate(const std::vector<double>& b, double x) {
    const int n = static_cast<int>(b.size()) - 1;
    int i = static_cast<int>(std::upper_bound(b.begin(), b.end(), x) - b.begin()) - 1;
    return std::clamp(i, 0, n - 1);
  }
  /// locate() by a uniform lookup (cells no wider than the narrowest tile, then at most one step
  /// up): no unpredictable branches. index() builds it after rb and vb are set.
  struct Lookup {
    std::vector<int> cell;
    double b0 = 0, inv = 0;
    void build(const std::vector<double>& b) {
      double w = b.back() - b.front();
      for (std::size_t t = 0; t + 1 < b.size(); ++t) w = std::min(w, b[t + 1] - b[t]);
      const double span = b.back() - b.front();
      const int n = static_cast<int>(std::min(65536.0, std::ceil(span / w))) + 1;
      b0 = b.front();
      inv = n / span;
      cell.resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) cell[static_cast<std::size_t>(i)] = locate(b, b0 + i / inv);
    }
    int find(const std::vector<double>& b, double x) const {
      const int n = static_cast<int>(b.size()) - 1;
      const double c = std::clamp((x - b0) * inv, 0.0, static_cast<double>(cell.size() - 1));
      int t = cell[static_cast<std::size_t>(c)];
      t += (t + 1 < n) & (x >= b[static_cast<std::size_t>(t + 1)]);
      return t;
    }
  };
  Lookup rl, vl;
  void index() {
    rl.build(rb);
    vl.build(vb);
  }
  int locate_r(double x) const { return rl.find(rb, x); }
  int locate_v(double x) const { return vl.find(vb, x); }
  /// Node coordinates of every tile along one direction: (#tiles * kN), tile-major.
  static std::vector<double> nodes(const std::vector<double>& b) {
    std::vector<double> out;
    for (std::size_t t = 0; t + 1 < b.size(); ++t) {
      const double m = 0.5 * (b[t] + b[t + 1]), hw = 0.5 * (b[t + 1] - b[t]);
      for (int i = 0; i < kN; ++i) out.push_back(m + hw * std::cos(pi * (i + 0.5) / kN));
    }
    return out;
  }
  /// Fits every tile from node values f[iR * nv_nodes + iv] on the node grid of nodes(rb) x nodes(vb).
  void fit(const std::vector<double>& f) {
    const int nvn = nvt() * kN;
    coef.assign(static_cast<std::size_t>(nrt()) * nvt() * kN * kN, 0.0);
    double cs[kN][kN];
    for (int a = 0; a < kN; ++a)
      for (int m = 0; m < kN; ++m) cs[a][m] = std::cos(pi * a * (m + 0.5) / kN) * (a == 0 ? 1.0 : 2.0) / kN;
    double g[kN][kN];
    for (int ir = 0; ir < nrt(); ++ir)
      for (int iv = 0; iv < nvt(); ++iv) {
        // g[a][l] = sum_m cs[a][m] f(m, l)
        for (int a = 0; a < kN; ++a)
          for (int l = 0; l < kN; ++l) {
            double s = 0;
            for (int m = 0; m < kN; ++m) s += cs[a][m] * f[static_cast<std::size_t>(ir * kN + m) * nvn + iv * kN + l];
            g[a][l] = s;
          }
        double* c = &coef[(static_cast<std::size_t>(ir) * nvt() + iv) * kN * kN];
        for (int a = 0; a < kN; ++a)
          for (int b = 0; b < kN; ++b) {
            double s = 0;
            for (int l = 0; l < kN; ++l) s += g[a][l] * cs[b][l];
            c[a * kN + b] = s;
          }
      }
  }
  static void basis(double x, double* T, double* dT) {
    T[0] = 1, T[1] = x, dT[0] = 0, dT[1] = 1;
    for (int k = 1; k + 1 < kN; ++k) {
      T[k + 1] = 2 * x * T[k] - T[k - 1];
      dT[k + 1] = 2 * T[k] + 2 * x * dT[k] - dT[k - 1];
    }
  }
  /// Value and derivatives at (R, v1) and (R, v2) (one R basis for both); tile indices of v1 in ir, iv1.
  /// f1, f2 = {f, df/dR, df/dv, g, dg/dv} (g = the v companion if present); r = {h, dh/dR} (R companion).
  void eval2(double R, double v1, double v2, double f1[5], double f2[5], double r[2], int& ir, int& iv1) const {
    ir = locate_r(R);
    const double ra = rb[ir], rbb = rb[ir + 1];
    const double sx = 2 / (rbb - ra);
    double Tx[kN], dTx[kN];
    basis((2 * R - ra - rbb) / (rbb - ra), Tx, dTx);
    if (!rfun.empty()) {
      const double* cr = &rfun[static_cast<std::size_t>(ir) * kN];
      double a = 0, b = 0;
      for (int k = 0; k < kN; ++k) a += cr[k] * Tx[k], b += cr[k] * dTx[k];
      r[0] = a, r[1] = b * sx;
    }
    iv1 = locate_v(v1);
    along_v(ir, iv1, Tx, dTx, sx, v1, f1);
    along_v(ir, locate_v(v2), Tx, dTx, sx, v2, f2);
  }
  /// Value and derivatives at (R, v); returns the tile index pair via ir, iv.
  void eval(double R, double v, double& f, double& fR, double& fv, int& ir, int& iv) const {
    ir = locate_r(R);
    iv = locate_v(v);
    const double ra = rb[ir], rbb = rb[ir + 1];
    double Tx[kN], dTx[kN], out[5];
    basis((2 * R - ra - rbb) / (rbb - ra), Tx, dTx);
    along_v(ir, iv, Tx, dTx, 2 / (rbb - ra), v, out);
    f = out[0], fR = out[1], fv = out[2];
  }
  /// The tile sums given the R basis: out = {f, df/dR, df/dv, g, dg/dv}.
  void along_v(int ir, int iv, const double* Tx, const double* dTx, double sx, double v, double out[5]) const {
    const double va = vb[iv], vbb = vb[iv + 1];
    const double sy = 2 / (vbb - va);
    double Ty[kN], dTy[kN];
    basis((2 * v - va - vbb) / (vbb - va), Ty, dTy);
    if (!vfun.empty()) {
      const double* cv = &vfun[static_cast<std::size_t>(iv) * kN];
      double a = 0, b = 0;
      for (int k = 0; k < kN; ++k) a += cv[k] * Ty[k], b += cv[k] * dTy[k];
      out[3] = a, out[4] = b * sy;
    }
    const double* c = &coef[(static_cast<std::size_t>(ir) * nvt() + iv) * kN * kN];
    double s[3];
    tile_sums(c, Tx, dTx, Ty, dTy, s);
    out[0] = s[0];
    out[1] = s[1] * sx;
    out[2] = s[2] * sy;
  }
};

// ---------------------------------------------------------------------------------------------
class FiniteDepthWaveTerm final : public WaveTerm {
 public:
  FiniteDepthWaveTerm(double K, double h);
  std::string settings() const override;
  std::vector<Image> images() const override { return {Image{-1.0, 0.0, 1.0}, Image{-1.0, -2.0 * h_, 1.0}}; }
  void evaluate(std::span<const WavePoint> points, std::span<WaveValue> out) const override;

 private:
  /// C0 cosh(k0 v) and C0 sinh(k0 v) for 0 <= v <= 2h, overflow-free for any k0 h.
  void c0_cosh_sinh(double v, double& ch, double& sh) const {
    const double e = std::exp(k0_ * (v - 2 * h_)), e2 = std::exp(-2 * k0_ * v);
    ch = c0_scale_ * e * (1 + e2);
    sh = c0_scale_ * e * (1 - e2);
  }
  void build_modes(int n);
  void build_near();
  /// Tile breaks of the near table in R (0 .. Rs) and v (0 .. 2h).
  void near_breaks(std::vector<double>& rb, std::vector<double>& vb) const;
  /// Node values f (nr x nv, row-major) of F on the strip R < c by the wavenumber integral (F - T
  /// in the corner 2h - v < c).
  void near_strip_values(const std::vector<double>& Rn, const std::vector<double>& vn, std::vector<double>& f) const;
  /// Node values of F on R >= c by John's series.
  void near_series_values(const std::vector<double>& Rn, const std::vector<double>& vn, std::vector<double>& f) const;
  void build_far();
  /// Finite-depth kernel over J0: (k+K) e^-kh cosh(kv) / (k sinh kh - K cosh kh), Y = 2h - v.
  double kernel(double k, double Y) const {
    const double e2 = std::exp(-2 * k * h_);
    const double dn = (k - K_) - (k + K_) * e2;
    return (k + K_) * (std::exp(-k * Y) + std::exp(-k * (4 * h_ - Y))) / dn;
  }
  /// Kernel minus its deep-water asymptote (k+K) e^-kY / (k-K) (poles at K and k0).
  double kernel_minus_deep(double k, double Y) const {
    const double e2 = std::exp(-2 * k * h_);
    const double dn = (k - K_) - (k + K_) * e2;
    const double num = (k + K_) * ((k + K_) * std::exp(-k * (2 * h_ + Y)) + (k - K_) * std::exp(-k * (4 * h_ - Y)));
    return num / ((k - K_) * dn);
  }

  /// Near-field values for four points (R < Rs_ each) at once: Chebyshev bases across the four
  /// lanes (AVX2 + FMA), the tile sums per point; same formulas as the scalar branch of evaluate.
  void near4(const WavePoint* const* p, WaveValue* const* out) const;
  /// Depths clamped to [-h, 0] and the two vertical arguments of the split: v1 = z + zeta + 2h,
  /// |v2| = |z - zeta| with the sign s2 of v2.
  struct Vertical {
    double z, zeta, v1, a2, s2;
  };
  Vertical vertical(const WavePoint& p) const {
    const double z = std::clamp(p.z, -h_, 0.0), zeta = std::clamp(p.zeta, -h_, 0.0), v2 = z - zeta;
    return {z, zeta, z + zeta + 2 * h_, std::abs(v2), v2 >= 0 ? 1.0 : -1.0};
  }
  /// The scalar near-field branch for one point.
  void near1(const WavePoint& p, WaveValue& o) const;
  /// The deep-water PV integral I(X, Y) = PV int_0^inf e^-tY J0(tX)/(t - 1) dt and its X, Y
  /// derivatives, i.e. F/2 of the deep-water wave term (wave_deep.cpp and its fast kernels).
  void deep_pv(double X, double Y, double& I, double& IX, double& IY) const {
    const WavePoint q{X, -Y, 0.0};
    WaveValue d;
    deep1_->evaluate(std::span<const WavePoint>(&q, 1), std::span<WaveValue>(&d, 1));
    I = 0.5 * d.g.real();
    IX = 0.5 * d.g_R.real();
    IY = -0.5 * d.g_z.real();
  }
  std::unique_ptr<WaveTerm> deep1_ = make_deep_wave_term(1.0);  // K = 1: X = R, Y = -z

  double K_, h_, k0_, c0_scale_;
  bool avx2_ = false;
  double c_;     // corner size: T is subtracted on R < c, 2h - v < c
  double Rs_;    // near/far switch
  double Rmax_;  // E negligible beyond
  std::vector<double> kn_, Cn_;
  ChebTable near_, far_;
  int ncorner_r_ = 2, ncorner_v_ = 2;
};

double mode_root(int n, double y) {
  // (n pi - d) tan d = y, d in (0, pi/2): g(d) = (n pi - d) sin d - y cos d, safeguarded Newton.
  const double np = n * pi;
  double lo = 0, hi = 0.5 * pi, d = std::atan(y / np);
  for (int it = 0; it < 200; ++it) {
    const double s = std::sin(d), c = std::cos(d);
    const double g = (np - d) * s - y * c;
    if (g > 0)
      hi = d;
    else
      lo = d;
    const double gp = -s + (np - d) * c + y * s;
    double dn = d - g / gp;
    if (!(dn > lo && dn < hi)) dn = 0.5 * (lo + hi);
    if (std::abs(dn - d) < 1e-16 * (1 + d)) {
      d = dn;
      break;
    }
    d = dn;
  }
  return np - d;
}

FiniteDepthWaveTerm::FiniteDepthWaveTerm(double K, double h) : K_(K), h_(h) {
  SEABEM_REQUIRE(K > 0 && std::isfinite(K), "finite-depth wave term: K must be positive and finite");
  SEABEM_REQUIRE(h > 0 && std::isfinite(h), "finite-depth wave term: depth must be positive and finite");
  k0_ = dispersion_wavenumber(K, h);
  const double x = k0_ * h;
  // C0 = k0 / (sinh x cosh x + x) = 4 k0 e^-2x / ((1 - e^-4x) + 4 x e^-2x); C0 cosh k0 v = scale e^{k0(v-2h)} (1 +
  // e^-2k0v).
  c0_scale_ = 2 * k0_ / (-std::expm1(-4 * x) + 4 * x * std::exp(-2 * x));
  c_ = std::min(0.25 * h, 2.0 / K);
  Rs_ = h;
  build_modes(static_cast<int>(40.0 * h / (pi * 0.5 * c_)) + 8);
  Rmax_ = Rs_ + 34.0 / kn_[0];
  build_near();
  build_far();
  avx2_ = detail::cpu_has_avx2_fma();
}

std::string FiniteDepthWaveTerm::settings() const {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "finite depth h = %.6g m, K = %.6g 1/m, k0 = %.10g 1/m; John (1950) series + "
                "wavenumber integral tabulated as 2-D Chebyshev (%d near tiles, %d far tiles, degree %d); "
                "images 1/r1, 1/r2",
                h_, K_, k0_, near_.nrt() * near_.nvt(), far_.nrt() * far_.nvt(), kN - 1);
  return buf;
}

void FiniteDepthWaveTerm::build_modes(int n) {
  kn_.resize(n);
  Cn_.resize(n);
  const double y = K_ * h_;
  for (int i = 0; i < n; ++i) {
    const double k = mode_root(i + 1, y) / h_;
    kn_[i] = k;
    Cn_[i] = (k * k + K_ * K_) / (h_ * (k * k + K_ * K_) - K_);
  }
}

void FiniteDepthWaveTerm::near_breaks(std::vector<double>& rb, std::vector<double>& vb) const {
  const double h = h_, c = c_;
  // R breaks: 0, c/2, c, then steps min(max(c/2, R/2), 3/k0, h/2) up to Rs.
  rb = {0.0, 0.5 * c, c};
  {
    double R = c;
    while (R < Rs_ - 1e-12 * h) {
      double d = std::min({std::max(0.5 * c, 0.5 * R), 3.0 / k0_, 0.5 * h});
      if (R + 1.3 * d >= Rs_) d = Rs_ - R;
      R += d;
      rb.push_back(R);
    }
    rb.back() = Rs_;
  }
  // v breaks from the surface down, in Y = 2h - v: 0, c/2, c, then steps.
  std::vector<double> yb = {0.0, 0.5 * c, c};
  {
    double Y = c;
    while (Y < 2 * h - 1e-12 * h) {
      double d = std::min(0.5 * h, std::max(0.5 * c, 0.5 * Y));
      if (k0_ * Y < 30) d = std::min(d, 3.0 / k0_);
      if (Y + 1.3 * d >= 2 * h) d = 2 * h - Y;
      Y += d;
      yb.push_back(Y);
    }
    yb.back() = 2 * h;
  }
  vb.clear();
  for (auto it = yb.rbegin(); it != yb.rend(); ++it) vb.push_back(2 * h - *it);
  vb.front() = 0.0;
  vb.back() = 2 * h;
}

void FiniteDepthWaveTerm::build_near() {
  std::vector<double> rb, vb;
  near_breaks(rb, vb);
  near_.rb = rb;
  near_.vb = vb;
  near_.index();
  const std::vector<double> Rn = ChebTable::nodes(rb), vn = ChebTable::nodes(vb);
  const int nr = static_cast<int>(Rn.size()), nv = static_cast<int>(vn.size());
  std::vector<double> f(static_cast<std::size_t>(nr) * nv, 0.0);
  near_strip_values(Rn, vn, f);
  near_series_values(Rn, vn, f);
  near_.fit(f);
  {
    std::vector<double> jv(nr), cvv(nv);
    for (int i = 0; i < nr; ++i) jv[i] = ::j0(k0_ * Rn[i]);
    for (int j = 0; j < nv; ++j) {
      double ch, sh;
      c0_cosh_sinh(vn[j], ch, sh);
      cvv[j] = ch;
    }
    near_.rfun = ChebTable::fit1d(jv);
    near_.vfun = ChebTable::fit1d(cvv);
  }
}

void FiniteDepthWaveTerm::near_strip_values(const std::vector<double>& Rn, const std::vector<double>& vn,
                                            std::vector<double>& f) const {
  const double h = h_, c = c_;
  const int nv = static_cast<int>(vn.size());
  const int nr_strip = ncorner_r_ * kN;         // R nodes with R < c
  const int nv_corner0 = nv - ncorner_v_ * kN;  // v nodes with 2h - v < c start here
  // The wavenumber integral. Rule: [0, 2k0] in 2M mirrored Gauss panels
  // (symmetric about the pole, so PV int 1/(k-k0) is exactly zero), then a tail.
  const GaussRule g = gauss_legendre(16);
  auto make_rule = [&](int M, double kend, double tail_len, std::vector<double>& kq, std::vector<double>& wq) {
    kq.clear();
    wq.clear();
    const double L = k0_ / M;
    for (int p = 0; p < M; ++p)
      for (int s = -1; s <= 1; s += 2) {
        const double a = k0_ + s * p * L, b = k0_ + s * (p + 1) * L;
        for (int i = 0; i < 16; ++i) {
          kq.push_back(0.5 * (a + b) + 0.5 * (b - a) * g.x[i]);
          wq.push_back(0.5 * std::abs(b - a) * g.w[i]);
        }
      }
    // Tail panels grow geometrically from 2k0 (the kernel varies on the scale k0 when k0 h << 1)
    // up to tail_len.
    for (double a = 2 * k0_; a < kend;) {
      const double L = std::min(tail_len, a);
      for (int i = 0; i < 16; ++i) {
        kq.push_back(a + 0.5 * L * (1 + g.x[i]));
        wq.push_back(0.5 * L * g.w[i]);
      }
      a += L;
    }
  };
  int M = std::max(1, static_cast<int>(std::ceil(k0_ * h)));
  std::vector<double> kq, wq;
  // (a) Y >= c: kernel e^-kY, Y >= c: tail to 2k0 + 42/c.
  make_rule(M, 2 * k0_ + 42.0 / c, 2.0 / h, kq, wq);
  {
    const int nq = static_cast<int>(kq.size());
    std::vector<double> J(static_cast<std::size_t>(nq) * nr_strip);
    for (int q = 0; q < nq; ++q)
      for (int i = 0; i < nr_strip; ++i) J[static_cast<std::size_t>(q) * nr_strip + i] = ::j0(kq[q] * Rn[i]);
    for (int j = 0; j < nv_corner0; ++j) {
      const double Y = 2 * h - vn[j];
      const double kcut = 2 * k0_ + 42.0 / Y;
      double acc[2 * kN] = {};
      for (int q = 0; q < nq; ++q) {
        if (kq[q] > kcut) break;
        const double wk = wq[q] * kernel(kq[q], Y);
        const double* Jq = &J[static_cast<std::size_t>(q) * nr_strip];
        for (int i = 0; i < nr_strip; ++i) acc[i] += wk * Jq[i];
      }
      for (int i = 0; i < nr_strip; ++i) f[static_cast<std::size_t>(i) * nv + j] = acc[i] - 1.0 / std::hypot(Rn[i], Y);
    }
  }
  // (b) Corner: F - T = PV int [kernel - (k+K) e^-kY/(k-K)] J0 dk, decaying like e^-2kh; the pole at
  // K is removed explicitly: residue -2K e^-KY J0(KR), PV int_0^2k0 dk/(k-K) = ln((2k0-K)/K).
  {
    for (int tries = 0; tries < 8; ++tries) {
      make_rule(M, std::max(2 * k0_, 2 * k0_ + 21.0 / h), 2.0 / h, kq, wq);
      double dmin = 1e300;
      for (double k : kq) dmin = std::min(dmin, std::abs(k - K_));
      if (dmin > 1e-5 * k0_) break;
      ++M;
    }
    const int nq = static_cast<int>(kq.size());
    const int npole = 32 * M;  // nodes of [0, 2k0]
    double S = 0;              // sum_q w_q / (k_q - K) over [0, 2k0]
    for (int q = 0; q < npole; ++q) S += wq[q] / (kq[q] - K_);
    const double Lpv = std::log((2 * k0_ - K_) / K_);
    std::vector<double> J(static_cast<std::size_t>(nq) * nr_strip);
    for (int q = 0; q < nq; ++q)
      for (int i = 0; i < nr_strip; ++i) J[static_cast<std::size_t>(q) * nr_strip + i] = ::j0(kq[q] * Rn[i]);
    for (int j = nv_corner0; j < nv; ++j) {
      const double Y = 2 * h - vn[j];
      double acc[2 * kN] = {};
      for (int q = 0; q < nq; ++q) {
        const double wk = wq[q] * kernel_minus_deep(kq[q], Y);
        const double* Jq = &J[static_cast<std::size_t>(q) * nr_strip];
        for (int i = 0; i < nr_strip; ++i) acc[i] += wk * Jq[i];
      }
      const double res0 = -2 * K_ * std::exp(-K_ * Y);
      for (int i = 0; i < nr_strip; ++i) {
        const double res = res0 * ::j0(K_ * Rn[i]);
        f[static_cast<std::size_t>(i) * nv + j] = acc[i] - res * S + res * Lpv;
      }
    }
  }
}

void FiniteDepthWaveTerm::near_series_values(const std::vector<double>& Rn, const std::vector<double>& vn,
                                             std::vector<double>& f) const {
  const double h = h_;
  const int nr = static_cast<int>(Rn.size()), nv = static_cast<int>(vn.size());
  const int nr_strip = ncorner_r_ * kN;  // R nodes with R < c
  {
    std::vector<double> cc(nv);
    for (int j = 0; j < nv; ++j) {
      double ch, sh;
      c0_cosh_sinh(vn[j], ch, sh);
      cc[j] = ch;
    }
    // cos(k_n v_j) once for every mode the smallest R node needs (shared by all R nodes).
    int nmodes = 0;
    while (nmodes < static_cast<int>(kn_.size()) && kn_[nmodes] * Rn[nr_strip] < 42.0) ++nmodes;
    std::vector<double> cosm(static_cast<std::size_t>(nmodes) * nv);
    for (int n = 0; n < nmodes; ++n)
      for (int j = 0; j < nv; ++j) cosm[static_cast<std::size_t>(n) * nv + j] = std::cos(kn_[n] * vn[j]);
    for (int i = nr_strip; i < nr; ++i) {
      const double R = Rn[i];
      double* fi = &f[static_cast<std::size_t>(i) * nv];
      const double y0 = ::y0(k0_ * R);
      for (int j = 0; j < nv; ++j)
        fi[j] = -pi * cc[j] * y0 - 1.0 / std::hypot(R, vn[j]) - 1.0 / std::hypot(R, 2 * h - vn[j]);
      for (int n = 0; n < nmodes && kn_[n] * R < 42.0; ++n) {
        const double a = 2 * Cn_[n] * std::cyl_bessel_k(0.0, kn_[n] * R);
        const double* cn = &cosm[static_cast<std::size_t>(n) * nv];
        for (int j = 0; j < nv; ++j) fi[j] += a * cn[j];
      }
    }
  }
}

void FiniteDepthWaveTerm::build_far() {
  std::vector<double> rb, vb;
  // Shorter tiles next to R = h, where the higher evanescent modes (e^{-n pi R/h}) still matter.
  for (double R : {Rs_, Rs_ + 0.25 * h_, Rs_ + 0.5 * h_})
    if (R < Rmax_) rb.push_back(R);
  for (double R = Rs_ + h_; R < Rmax_; R += h_) rb.push_back(R);
  rb.push_back(std::max(Rmax_, rb.back() + 0.5 * h_));
  for (int i = 0; i <= 8; ++i) vb.push_back(0.25 * h_ * i);
  far_.rb = rb;
  far_.vb = vb;
  far_.index();
  const std::vector<double> Rn = ChebTable::nodes(rb), vn = ChebTable::nodes(vb);
  const int nr = static_cast<int>(Rn.size()), nv = static_cast<int>(vn.size());
  std::vector<double> f(static_cast<std::size_t>(nr) * nv, 0.0);
  const int nmodes = static_cast<int>(kn_.size());
  for (int n = 0; n < nmodes && kn_[n] * Rs_ < 42.0; ++n) {
    std::vector<double> cs(nv);
    for (int j = 0; j < nv; ++j) cs[j] = std::cos(kn_[n] * vn[j]);
    for (int i = 0; i < nr; ++i) {
      if (kn_[n] * Rn[i] > 42.0) continue;
      const double a = 2 * Cn_[n] * std::cyl_bessel_k(0.0, kn_[n] * Rn[i]);
      for (int j = 0; j < nv; ++j) f[static_cast<std::size_t>(i) * nv + j] += a * cs[j];
    }
  }
  far_.fit(f);
}

void FiniteDepthWaveTerm::near1(const WavePoint& pt, WaveValue& o) const {
  const double h = h_;
  const double R = std::max(pt.R, 0.0);
  const auto [z, zeta, v1, a2, s2] = vertical(pt);
  // Near field: F from the table (plus T in the corner); Im W = pi (C(v1) + C(v2)) J0(k0 R)
  // from the 1-D companions on the same tiles (C = C0 cosh(k0 v), dC/dv = k0 C0 sinh(k0 v)).
  double a1[5] = {}, a2v[5] = {}, jr[2] = {};
  int ir, iv;
  near_.eval2(R, v1, a2, a1, a2v, jr, ir, iv);
  double f1 = a1[0], f1R = a1[1], f1v = a1[2];
  const double f2 = a2v[0], f2R = a2v[1], f2v = a2v[2];
  if (ir < ncorner_r_ && iv >= near_.nvt() - ncorner_v_) {
    double I, IX, IY;
    deep_pv(K_ * R, K_ * (2 * h - v1), I, IX, IY);
    f1 += 2 * K_ * I;
    f1R += 2 * K_ * K_ * IX;
    f1v -= 2 * K_ * K_ * IY;
  }
  const double u = 2 * h - a2, rho = std::sqrt(R * R + u * u), r3 = 1 / (rho * rho * rho);
  const double csum = a1[3] + a2v[3], ssum = a1[4] + a2v[4] * s2;
  o.g = cplx(f1 + f2 + 1 / rho, pi * csum * jr[0]);
  o.g_R = cplx(f1R + f2R - R * r3, pi * csum * jr[1]);
  o.g_z = cplx(f1v + f2v * s2 + u * s2 * r3, pi * ssum * jr[0]);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
/// Chebyshev T_k and T_k' (k < kN) of four local coordinates at once: out[k][lane].
__attribute__((target("avx2,fma"))) static void basis4(__m256d x, double (*T)[4], double (*dT)[4]) {
  __m256d t0 = _mm256_set1_pd(1.0), t1 = x, d0 = _mm256_setzero_pd(), d1 = _mm256_set1_pd(1.0);
  const __m256d x2 = _mm256_add_pd(x, x), two = _mm256_set1_pd(2.0);
  _mm256_store_pd(T[0], t0);
  _mm256_store_pd(T[1], t1);
  _mm256_store_pd(dT[0], d0);
  _mm256_store_pd(dT[1], d1);
  for (int k = 1; k + 1 < kN; ++k) {
    const __m256d t2 = _mm256_fmsub_pd(x2, t1, t0);                            // 2 x T_k - T_k-1
    const __m256d d2 = _mm256_fmadd_pd(two, t1, _mm256_fmsub_pd(x2, d1, d0));  // 2 T_k + 2 x T_k' - T_k-1'
    _mm256_store_pd(T[k + 1], t2);
    _mm256_store_pd(dT[k + 1], d2);
    t0 = t1, t1 = t2, d0 = d1, d1 = d2;
  }
}

/// sum_k c_l[k] B[k][l] for the four lanes' coefficient rows c[l] (kN each).
__attribute__((target("avx2,fma"))) static __m256d dot4(const double* const* c, const double (*B)[4]) {
  __m256d acc = _mm256_setzero_pd();
  for (int k = 0; k < kN; ++k)
    acc = _mm256_fmadd_pd(_mm256_set_pd(c[3][k], c[2][k], c[1][k], c[0][k]), _mm256_load_pd(B[k]), acc);
  return acc;
}

/// One lane's tile sums {f, df/dR, df/dv} (unscaled) from the lane-interleaved bases.
__attribute__((target("avx2,fma"))) static void tile_sums4(const double* c, int l, const double (*Tx)[4],
                                                           const double (*dTx)[4], const double (*Ty)[4],
                                                           const double (*dTy)[4], double s[3]) {
  constexpr int nb = kN / 4;
  __m256d w[nb], wd[nb];
  for (int k = 0; k < nb; ++k) w[k] = wd[k] = _mm256_setzero_pd();
  for (int a = 0; a < kN; ++a) {
    const __m256d ta = _mm256_broadcast_sd(&Tx[a][l]), da = _mm256_broadcast_sd(&dTx[a][l]);
    for (int k = 0; k < nb; ++k) {
      const __m256d row = _mm256_loadu_pd(c + a * kN + 4 * k);
      w[k] = _mm256_fmadd_pd(ta, row, w[k]);
      wd[k] = _mm256_fmadd_pd(da, row, wd[k]);
    }
  }
  __m256d s0 = _mm256_setzero_pd(), s1 = _mm256_setzero_pd(), s2 = _mm256_setzero_pd();
  for (int k = 0; k < nb; ++k) {
    const __m256d ty = _mm256_set_pd(Ty[4 * k + 3][l], Ty[4 * k + 2][l], Ty[4 * k + 1][l], Ty[4 * k][l]);
    const __m256d dty = _mm256_set_pd(dTy[4 * k + 3][l], dTy[4 * k + 2][l], dTy[4 * k + 1][l], dTy[4 * k][l]);
    s0 = _mm256_fmadd_pd(w[k], ty, s0);
    s1 = _mm256_fmadd_pd(wd[k], ty, s1);
    s2 = _mm256_fmadd_pd(w[k], dty, s2);
  }
  alignas(32) double o[3][4];
  _mm256_store_pd(o[0], s0);
  _mm256_store_pd(o[1], s1);
  _mm256_store_pd(o[2], s2);
  for (int q = 0; q < 3; ++q) s[q] = (o[q][0] + o[q][1]) + (o[q][2] + o[q][3]);
}

__attribute__((target("avx2,fma"))) void FiniteDepthWaveTerm::near4(const WavePoint* const* p,
                                                                    WaveValue* const* out) const {
  const double h = h_;
  const ChebTable& t = near_;
  alignas(32) double xr[4], y1[4], y2[4], sx[4], sy1[4], sy2[4];
  double R[4], v1[4], a2[4], s2[4];
  int ir[4], iv1[4], iv2[4];
  const double* cr[4];
  const double* cv1[4];
  const double* cv2[4];
  for (int l = 0; l < 4; ++l) {
    R[l] = std::max(p[l]->R, 0.0);
    const Vertical vt = vertical(*p[l]);
    v1[l] = vt.v1;
    a2[l] = vt.a2;
    s2[l] = vt.s2;
    ir[l] = t.locate_r(R[l]);
    iv1[l] = t.locate_v(v1[l]);
    iv2[l] = t.locate_v(a2[l]);
    const double ra = t.rb[ir[l]], rbb = t.rb[ir[l] + 1];
    xr[l] = (2 * R[l] - ra - rbb) / (rbb - ra);
    sx[l] = 2 / (rbb - ra);
    const double va = t.vb[iv1[l]], vbb = t.vb[iv1[l] + 1];
    y1[l] = (2 * v1[l] - va - vbb) / (vbb - va);
    sy1[l] = 2 / (vbb - va);
    const double wa = t.vb[iv2[l]], wbb = t.vb[iv2[l] + 1];
    y2[l] = (2 * a2[l] - wa - wbb) / (wbb - wa);
    sy2[l] = 2 / (wbb - wa);
    cr[l] = &t.rfun[static_cast<std::size_t>(ir[l]) * kN];
    cv1[l] = &t.vfun[static_cast<std::size_t>(iv1[l]) * kN];
    cv2[l] = &t.vfun[static_cast<std::size_t>(iv2[l]) * kN];
  }
  alignas(32) double Tx[kN][4], dTx[kN][4], Ty1[kN][4], dTy1[kN][4], Ty2[kN][4], dTy2[kN][4];
  basis4(_mm256_load_pd(xr), Tx, dTx);
  basis4(_mm256_load_pd(y1), Ty1, dTy1);
  basis4(_mm256_load_pd(y2), Ty2, dTy2);
  // 1-D companions: J0(k0 R) and its R derivative; C0 cosh(k0 v) and its v derivative at v1, |v2|.
  alignas(32) double j0[4], j0r[4], c1[4], c1v[4], c2[4], c2v[4];
  _mm256_store_pd(j0, dot4(cr, Tx));
  _mm256_store_pd(j0r, _mm256_mul_pd(dot4(cr, dTx), _mm256_load_pd(sx)));
  _mm256_store_pd(c1, dot4(cv1, Ty1));
  _mm256_store_pd(c1v, _mm256_mul_pd(dot4(cv1, dTy1), _mm256_load_pd(sy1)));
  _mm256_store_pd(c2, dot4(cv2, Ty2));
  _mm256_store_pd(c2v, _mm256_mul_pd(dot4(cv2, dTy2), _mm256_load_pd(sy2)));
  // The deep-water PV integral T of the corner tiles, for the corner lanes in one call.
  double I[4] = {}, IX[4] = {}, IY[4] = {};
  {
    WavePoint q[4];
    int lane[4], nc = 0;
    for (int l = 0; l < 4; ++l)
      if (ir[l] < ncorner_r_ && iv1[l] >= t.nvt() - ncorner_v_) {
        q[nc] = {K_ * R[l], -K_ * (2 * h - v1[l]), 0.0};
        lane[nc++] = l;
      }
    if (nc > 0) {
      WaveValue d[4];
      deep1_->evaluate(std::span<const WavePoint>(q, static_cast<std::size_t>(nc)),
                       std::span<WaveValue>(d, static_cast<std::size_t>(nc)));
      for (int c = 0; c < nc; ++c) {
        I[lane[c]] = 0.5 * d[c].g.real();
        IX[lane[c]] = 0.5 * d[c].g_R.real();
        IY[lane[c]] = -0.5 * d[c].g_z.real();
      }
    }
  }
  for (int l = 0; l < 4; ++l) {
    const std::size_t nvt = static_cast<std::size_t>(t.nvt());
    double a[3], b[3];
    tile_sums4(&t.coef[(static_cast<std::size_t>(ir[l]) * nvt + iv1[l]) * kN * kN], l, Tx, dTx, Ty1, dTy1, a);
    tile_sums4(&t.coef[(static_cast<std::size_t>(ir[l]) * nvt + iv2[l]) * kN * kN], l, Tx, dTx, Ty2, dTy2, b);
    double f1 = a[0], f1R = a[1] * sx[l], f1v = a[2] * sy1[l];
    const double f2 = b[0], f2R = b[1] * sx[l], f2v = b[2] * sy2[l];
    if (ir[l] < ncorner_r_ && iv1[l] >= t.nvt() - ncorner_v_) {
      f1 += 2 * K_ * I[l];
      f1R += 2 * K_ * K_ * IX[l];
      f1v -= 2 * K_ * K_ * IY[l];
    }
    const double u = 2 * h - a2[l], rho = std::sqrt(R[l] * R[l] + u * u), r3 = 1 / (rho * rho * rho);
    const double csum = c1[l] + c2[l], ssum = c1v[l] + c2v[l] * s2[l];
    out[l]->g = cplx(f1 + f2 + 1 / rho, pi * csum * j0[l]);
    out[l]->g_R = cplx(f1R + f2R - R[l] * r3, pi * csum * j0r[l]);
    out[l]->g_z = cplx(f1v + f2v * s2[l] + u * s2[l] * r3, pi * ssum * j0[l]);
  }
}
#else
void FiniteDepthWaveTerm::near4(const WavePoint* const* p, WaveValue* const* out) const {
  for (int l = 0; l < 4; ++l) near1(*p[l], *out[l]);
}
#endif

void FiniteDepthWaveTerm::evaluate(std::span<const WavePoint> points, std::span<WaveValue> out) const {
  SEABEM_REQUIRE(out.size() == points.size(), "finite-depth wave term: output size mismatch");
  const double h = h_;
  // Near-field points go in fours to the AVX2 kernel when the CPU has it (order kept).
  const WavePoint* group[4];
  WaveValue* dst[4];
  int m = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double R = std::max(points[p].R, 0.0);
    if (R < Rs_) {
      if (!avx2_) {
        near1(points[p], out[p]);
        continue;
      }
      group[m] = &points[p];
      dst[m] = &out[p];
      if (++m == 4) {
        near4(group, dst);
        m = 0;
      }
      continue;
    }
    const auto [z, zeta, v1, a2, s2] = vertical(points[p]);
    WaveValue& o = out[p];
    double re, re_R, re_z, im, im_R, im_z;
    {
      double ch1, sh1, ch2, sh2;
      c0_cosh_sinh(v1, ch1, sh1);
      c0_cosh_sinh(a2, ch2, sh2);
      sh2 *= s2;
      const double kr = k0_ * R;
      double J0, J1, Y0, Y1;
      deep_detail::bessel_j0_j1_y0_y1(kr, J0, J1, Y0, Y1);
      const double csum = ch1 + ch2, ssum = sh1 + sh2;
      im = pi * csum * J0;
      im_R = -pi * csum * k0_ * J1;
      im_z = pi * k0_ * ssum * J0;
      re = -pi * csum * Y0;
      re_R = pi * csum * k0_ * Y1;
      re_z = -pi * k0_ * ssum * Y0;
      if (R < Rmax_) {
        double e1[5] = {}, e2[5] = {}, unused[2] = {};
        int ir, iv;
        far_.eval2(R, v1, a2, e1, e2, unused, ir, iv);
        re += e1[0] + e2[0];
        re_R += e1[1] + e2[1];
        re_z += e1[2] + e2[2] * s2;
      }
      const double dz0 = z - zeta, dz1 = z + zeta, dz2 = z + zeta + 2 * h;
      const double q0 = 1 / std::sqrt(R * R + dz0 * dz0), q1 = 1 / std::sqrt(R * R + dz1 * dz1),
                   q2 = 1 / std::sqrt(R * R + dz2 * dz2);
      const double c0 = q0 * q0 * q0, c1 = q1 * q1 * q1, c2 = q2 * q2 * q2;
      re -= q0 + q1 + q2;
      re_R += R * (c0 + c1 + c2);
      re_z += dz0 * c0 + dz1 * c1 + dz2 * c2;
    }
    o.g = cplx(re, im);
    o.g_R = cplx(re_R, im_R);
    o.g_z = cplx(re_z, im_z);
  }
  for (int l = 0; l < m; ++l) near1(*group[l], *dst[l]);
}

}  // namespace

std::unique_ptr<WaveTerm> make_finite_depth_wave_term(double K, double h) {
  return std::make_unique<FiniteDepthWaveTerm>(K, h);
}

}  // namespace seabem::green
