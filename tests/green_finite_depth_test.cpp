// SPDX-License-Identifier: GPL-3.0-or-later
// Finite-depth wave term (green/src/wave_finite_depth.cpp) against slow, independent references
// written here: John's (1950) eigenfunction series with many modes (Newman 1985 eq. 4, Linton 1999)
// and adaptive Gauss-Kronrod quadrature of the wavenumber integral (Wehausen & Laitone 1960
// eq. 13.18), both with libstdc++ special functions (the fast code uses glibc's j0/y0 and tables).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include "seabem/green/green.hpp"
#include "test_support.hpp"

namespace {

using seabem::green::cplx;
using seabem::green::WavePoint;
using seabem::green::WaveValue;
constexpr double pi = std::numbers::pi;

// ------------------------------------------------------------------ adaptive Gauss-Kronrod 7-15
double gk15(const std::function<double(double)>& f, double a, double b, double tol, int depth = 0) {
  static const double xk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                               0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                               0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                               0.207784955007898467600689403773245, 0.0};
  static const double wk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                               0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                               0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                               0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  static const double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                               0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
  const double m = 0.5 * (a + b), hw = 0.5 * (b - a);
  const double fc = f(m);
  double K = wk[7] * fc, G = wg[3] * fc, A = wk[7] * std::abs(fc);
  for (int i = 0; i < 7; ++i) {
    const double f1 = f(m - hw * xk[i]), f2 = f(m + hw * xk[i]);
    K += wk[i] * (f1 + f2);
    A += wk[i] * (std::abs(f1) + std::abs(f2));
    if (i % 2 == 1) G += wg[i / 2] * (f1 + f2);
  }
  K *= hw;
  G *= hw;
  A *= hw;
  // Converged, or at the rounding level of this interval (no chasing of noise), or too deep.
  if (std::abs(K - G) <= std::max(tol, 1e-14 * A) || depth > 30) return K;
  return gk15(f, a, m, 0.5 * tol, depth + 1) + gk15(f, m, b, 0.5 * tol, depth + 1);
}

/// PV int_0^inf g(k) dk for g with one simple pole at p: int_0^p pair(t) dt with
/// pair(t) = g(p - t) + g(p + t) (the pole terms cancel; the caller writes pair in terms of t to
/// avoid forming k - p), then int_{2p}^kmax g in panels.
double pv_integral(const std::function<double(double)>& pair, const std::function<double(double)>& g, double p,
                   double kmax, double panel, double tol) {
  double s = gk15(pair, 0.0, p, tol);
  for (double a = 2 * p; a < kmax; a += panel) s += gk15(g, a, std::min(a + panel, kmax), tol);
  return s;
}

// ------------------------------------------------------------------ John's series reference
struct Reference {
  double K, h, k0;
  std::vector<double> kn, Cn;

  Reference(double K_, double h_) : K(K_), h(h_) {
    // k0 h = x: x tanh x = K h by bisection (long double).
    const long double y = K * h;
    long double lo = 0, hi = std::max<long double>(y, std::sqrt(y)) + 1;
    for (int i = 0; i < 200; ++i) {
      const long double m = 0.5L * (lo + hi);
      ((m * std::tanh(m) - y) > 0 ? hi : lo) = m;
    }
    k0 = static_cast<double>(0.5L * (lo + hi) / h);
  }
  void ensure_modes(std::size_t n) {
    while (kn.size() < n) {
      // x tan x = -K h on ((m - 1/2) pi, m pi): x sin x + K h cos x = 0, bisection.
      const int m = static_cast<int>(kn.size()) + 1;
      double lo = (m - 0.5) * pi, hi = m * pi;
      auto f = [&](double x) { return x * std::sin(x) + K * h * std::cos(x); };
      const double flo = f(lo);
      for (int i = 0; i < 80; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((f(mid) > 0) == (flo > 0) ? lo : hi) = mid;
      }
      const double k = 0.5 * (lo + hi) / h;
      kn.push_back(k);
      Cn.push_back((k * k + K * K) / (h * (k * k + K * K) - K));
    }
  }
  /// C0 = (k0^2 - K^2)/(h (k0^2 - K^2) + K) written as k0 / (sinh k0h cosh k0h + k0 h) (same thing
  /// with K = k0 tanh k0h; checked in C0FormsAgree) to avoid the cancellation in k0^2 - K^2.
  double C0() const { return k0 / (std::sinh(k0 * h) * std::cosh(k0 * h) + k0 * h); }

  /// Full G and dG/dR, dG/dz (field z) from John's series: modes until k_n R > 50.
  void john(double R, double z, double zeta, cplx& G, cplx& GR, cplx& Gz) {
    const double c0 = C0();
    const double kr = k0 * R;
    const double J0 = std::cyl_bessel_j(0.0, kr), J1 = std::cyl_bessel_j(1.0, kr);
    const double Y0 = std::cyl_neumann(0.0, kr), Y1 = std::cyl_neumann(1.0, kr);
    const std::size_t n = static_cast<std::size_t>(50.0 * h / (pi * R)) + 4;
    ensure_modes(n);
    G = GR = Gz = 0;
    for (double v : {z + zeta + 2 * h, z - zeta}) {
      const double ch = std::cosh(k0 * v), sh = std::sinh(k0 * v);
      G += pi * c0 * ch * cplx(-Y0, J0);
      GR += pi * c0 * ch * k0 * cplx(Y1, -J1);
      Gz += pi * c0 * k0 * sh * cplx(-Y0, J0);
      double s = 0, sR = 0, sz = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = kn[i] * R;
        if (x > 50) break;
        const double k0v = std::cyl_bessel_k(0.0, x), k1v = std::cyl_bessel_k(1.0, x);
        s += Cn[i] * std::cos(kn[i] * v) * k0v;
        sR -= Cn[i] * std::cos(kn[i] * v) * kn[i] * k1v;
        sz -= Cn[i] * kn[i] * std::sin(kn[i] * v) * k0v;
      }
      G += 2 * s;
      GR += 2 * sR;
      Gz += 2 * sz;
    }
  }
  /// Rankine part 1/r + 1/r1 + 1/r2 and its R, z derivatives.
  void rankine(double R, double z, double zeta, double& g, double& gR, double& gz) const {
    g = gR = gz = 0;
    for (double zi : {zeta, -zeta, -2 * h - zeta}) {
      const double d = std::hypot(R, z - zi);
      g += 1 / d;
      gR -= R / (d * d * d);
      gz -= (z - zi) / (d * d * d);
    }
  }
  /// Wave term W = G - Rankine from John's series.
  void john_wave(double R, double z, double zeta, WaveValue& w) {
    john(R, z, zeta, w.g, w.g_R, w.g_z);
    double g, gR, gz;
    rankine(R, z, zeta, g, gR, gz);
    w.g -= g;
    w.g_R -= gR;
    w.g_z -= gz;
  }
  /// Wave term from the wavenumber integral (needs z + zeta < 0): W = P(v1) - 1/r1 + P(v2) + i Im.
  cplx integral_wave(double R, double z, double zeta) {
    // (k+K) e^-kh cosh(kv) / (k sinh kh - K cosh kh), numerator and denominator divided by e^{kh}/2.
    auto kern = [&](double k, double v) {
      return (k + K) * (std::exp(-k * (2 * h - v)) + std::exp(-k * (2 * h + v))) /
             ((k - K) - (k + K) * std::exp(-2 * k * h));
    };
    // Near the pole, k = k0 + s: k sinh kh - K cosh kh = cosh kh [s tanh kh + k0 sinh(sh)/(cosh kh cosh k0h)]
    // (K = k0 tanh k0h), free of the cancellation in k - k0.
    auto kern_s = [&](double s, double v) {
      const double k = k0 + s;
      return (k + K) * std::exp(-k * h) * std::cosh(k * v) /
             (std::cosh(k * h) * s * std::tanh(k * h) + k0 * std::sinh(s * h) / std::cosh(k0 * h));
    };
    double re = 0;
    for (double v : {z + zeta + 2 * h, std::abs(z - zeta)}) {
      const double Y = 2 * h - v;
      // glibc j0 here (libstdc++'s cyl_bessel_j is slow at large arguments); John's series uses libstdc++.
      re +=
          pv_integral([&](double t) { return kern_s(-t, v) * ::j0((k0 - t) * R) + kern_s(t, v) * ::j0((k0 + t) * R); },
                      [&](double k) { return kern(k, v) * ::j0(k * R); }, k0, 2 * k0 + 45.0 / Y,
                      std::min(4.0 / h, 2.0 * k0), 1e-13);
    }
    re -= 1 / std::hypot(R, z + zeta);
    const double im =
        pi * C0() * (std::cosh(k0 * (z + zeta + 2 * h)) + std::cosh(k0 * (z - zeta))) * std::cyl_bessel_j(0.0, k0 * R);
    return {re, im};
  }
};

/// Deep-water wave term 2K PV int e^-kY J0(kR)/(k-K) dk + 2 pi i K e^-KY J0(KR), Y = -(z+zeta) > 0.
cplx deep_wave_reference(double K, double R, double Y) {
  auto f = [&](double k) { return 2 * K * std::exp(-k * Y) * ::j0(k * R); };
  const double re =
      pv_integral([&](double t) { return (f(K + t) - f(K - t)) / t; }, [&](double k) { return f(k) / (k - K); }, K,
                  2 * K + 45.0 / Y, std::min(2.0 / Y, 2.0 * K), 1e-13);
  return {re, 2 * pi * K * std::exp(-K * Y) * std::cyl_bessel_j(0.0, K * R)};
}

WaveValue fast(const seabem::green::WaveTerm& w, double R, double z, double zeta) {
  WavePoint p{R, z, zeta};
  WaveValue o;
  w.evaluate(std::span<const WavePoint>(&p, 1), std::span<WaveValue>(&o, 1));
  return o;
}

}  // namespace

// ----------------------------------------------------------------------------------------------
TEST(GreenFiniteDepthReference, C0FormsAgree) {
  // (k0^2 - K^2)/(h(k0^2 - K^2) + K) == k0/(sinh cosh + k0 h) given K = k0 tanh k0 h (1e-12).
  for (double Kh : {0.01, 0.1, 1.0, 3.0}) {
    Reference ref(Kh, 1.0);
    const double d = ref.k0 * ref.k0 - Kh * Kh;
    EXPECT_NEAR(d / (d + Kh), ref.C0(), 1e-12 * ref.C0());
  }
}

TEST(GreenFiniteDepthReference, JohnSeriesEqualsWavenumberIntegral1em9) {
  // The two slow references (series and PV integral) agree, R/h 0.02..3, K h 0.1..20.
  for (double Kh : {0.1, 1.0, 5.0, 20.0}) {
    Reference ref(Kh, 1.0);
    for (double R : {0.02, 0.3, 1.0, 3.0})
      for (auto zz : {std::pair{-0.1, -0.2}, std::pair{-0.6, -0.9}, std::pair{-1.0, -0.05}}) {
        WaveValue j;
        ref.john_wave(R, zz.first, zz.second, j);
        const cplx w = ref.integral_wave(R, zz.first, zz.second);
        EXPECT_LT(std::abs(w - j.g), 1e-9 * (1 + std::abs(j.g)))
            << "Kh " << Kh << " R " << R << " z " << zz.first << " integral " << w << " john " << j.g;
      }
  }
}

TEST(GreenFiniteDepth, FastMatchesJohnSeries1em6RelOr1em8AbsOnGrid) {
  // Reference: John's series (enough modes for e^{-k_n R} < e^-50). Tolerance 1e-6 |G| + 1e-8 on
  // the value and 1e-6 |grad G| + 1e-8 on dG/dR, dG/dz (h = 1).
  const std::vector<double> Rs = {1e-3,  3e-3, 0.01, 0.03, 0.07, 0.15, 0.3, 0.5, 0.8, 0.999,
                                  1.001, 1.3,  2,    3.5,  6,    10,   20,  45,  100};
  const std::vector<std::pair<double, double>> zs = {
      {0, 0}, {-0.01, 0}, {-0.02, -0.05}, {-0.1, -0.3}, {-0.5, -0.5}, {-1, -1}, {-0.99, -0.2}, {0, -1}, {-0.7, -0.0}};
  for (double Kh : {0.01, 0.1, 1.0, 3.0, 20.0}) {
    Reference ref(Kh, 1.0);
    auto w = seabem::green::make_finite_depth_wave_term(Kh, 1.0);
    double worst = 0, worst_grad = 0;
    for (double R : Rs)
      for (auto [z, zeta] : zs) {
        WaveValue j;
        ref.john_wave(R, z, zeta, j);
        double g, gR, gz;
        ref.rankine(R, z, zeta, g, gR, gz);
        const WaveValue f = fast(*w, R, z, zeta);
        const double scale = std::abs(j.g + g), gscale = std::hypot(std::abs(j.g_R + gR), std::abs(j.g_z + gz));
        const double e = std::abs(f.g - j.g), eR = std::abs(f.g_R - j.g_R), ez = std::abs(f.g_z - j.g_z);
        worst = std::max(worst, e / (scale + 1e-2));
        worst_grad = std::max(worst_grad, std::max(eR, ez) / (gscale + 1e-2));
        EXPECT_LT(e, 1e-6 * scale + 1e-8)
            << "Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta << " fast " << f.g << " john " << j.g;
        EXPECT_LT(eR, 1e-6 * gscale + 1e-8) << "dR Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta;
        EXPECT_LT(ez, 1e-6 * gscale + 1e-8) << "dz Kh " << Kh << " R " << R << " z " << z << " zeta " << zeta;
      }
    std::printf("[ info ] K h = %g: max |dW|/(|G| + 0.01) = %.2e, gradient %.2e\n", Kh, worst, worst_grad);
  }
}

TEST(GreenFiniteDepth, FastMatchesWavenumberIntegralNearField1em6) {
  // Reference: the PV wavenumber integral (z + zeta < 0), small R where John's series is slowest.
  for (double Kh : {0.05, 2.0, 12.0}) {
    Reference ref(Kh, 1.0);
    auto w = seabem::green::make_finite_depth_wave_term(Kh, 1.0);
    for (double R : {0.0, 1e-3, 0.02, 0.2})
      for (auto [z, zeta] : {std::pair{-0.03, -0.04}, std::pair{-0.4, -0.2}, std::pair{-0.95, -1.0}}) {
        const cplx ri = ref.integral_wave(R, z, zeta);
        const WaveValue f = fast(*w, R, z, zeta);
        double g, gR, gz;
        ref.rankine(R, z, zeta, g, gR, gz);
        EXPECT_LT(std::abs(f.g - ri), 1e-6 * std::abs(ri + g) + 1e-8) << "Kh " << Kh << " R " << R << " z " << z;
      }
  }
}

TEST(GreenFiniteDepth, FinGreen3DNewman1985Within1em5) {
  // shared/reference/analytic/green_finite_depth_fingreen3d_newman1985.csv: full G, dG/dR, dG/dz
  // at z = zeta = 0, h = 1 (Newman 1985 values, ~1e-7 rounding): 1e-5 relative to |G| (|grad G|);
  // its john_* columns (more digits): 1e-6.
  const char* rel = "reference/analytic/green_finite_depth_fingreen3d_newman1985.csv";
  SEABEM_REQUIRE_SHARED_FILE(rel);
  const auto t = seabem::test::read_csv(seabem::test::shared_dir() / rel);
  ASSERT_GT(t.rows.size(), 100u);
  double last_nu = -1;
  std::unique_ptr<seabem::green::WaveTerm> w;
  double worst = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double nu = t.number(i, "nu"), h = t.number(i, "h"), R = t.number(i, "R");
    const double z = t.number(i, "z"), zeta = t.number(i, "zeta");
    if (nu != last_nu) w = seabem::green::make_finite_depth_wave_term(nu, h), last_nu = nu;
    const WaveValue f = fast(*w, R, z, zeta);
    Reference ref(nu, h);
    double g, gR, gz;
    ref.rankine(R, z, zeta, g, gR, gz);
    const cplx G = f.g + g, GR = f.g_R + gR, Gz = f.g_z + gz;
    const cplx Gn(t.number(i, "ReG"), t.number(i, "ImG")), GRn(t.number(i, "ReG_R"), t.number(i, "ImG_R"));
    const cplx Gzn(t.number(i, "ReG_z"), t.number(i, "ImG_z"));
    const cplx Gj(t.number(i, "john_ReG"), t.number(i, "john_ImG"));
    const cplx GRj(t.number(i, "john_ReG_R"), t.number(i, "john_ImG_R"));
    EXPECT_LT(std::abs(G - Gn), 1e-5 * std::abs(Gn)) << "row " << i << " nu " << nu << " R " << R;
    EXPECT_LT(std::abs(GR - GRn), 1e-5 * std::abs(GRn)) << "row " << i;
    // Newman's dG/dz of Test02 differs from John's series by up to 1.2e-5 (the file's CHECK note), so
    // 2e-5 there; the exact identity dG/dz = nu G on z = zeta = 0 is checked against john_* at 1e-6.
    EXPECT_LT(std::abs(Gz - Gzn), 2e-5 * std::abs(Gzn)) << "row " << i;
    EXPECT_LT(std::abs(Gz - nu * Gj), 1e-6 * std::abs(nu * Gj)) << "row " << i;
    EXPECT_LT(std::abs(G - Gj), 1e-6 * std::abs(Gj)) << "row " << i;
    EXPECT_LT(std::abs(GR - GRj), 1e-6 * std::abs(GRj)) << "row " << i;
    worst = std::max(worst, std::abs(G - Gj) / std::abs(Gj));
  }
  std::printf("[ info ] FinGreen3D/Newman file: max |G - G_john| / |G_john| = %.2e\n", worst);
}

TEST(GreenFiniteDepth, BottomAndFreeSurfaceConditions1em6) {
  // dG/dz = 0 at z = -h and dG/dz = K G at z = 0 (source below), Wehausen & Laitone 13.18 BCs.
  for (double Kh : {0.01, 0.5, 3.0, 20.0}) {
    Reference ref(Kh, 1.0);
    auto w = seabem::green::make_finite_depth_wave_term(Kh, 1.0);
    for (double R : {0.0, 0.05, 0.4, 0.9, 1.5, 4.0})
      for (double zeta : {-0.3, -0.7}) {
        double g, gR, gz;
        WaveValue b = fast(*w, R, -1.0, zeta);
        ref.rankine(R, -1.0, zeta, g, gR, gz);
        EXPECT_LT(std::abs(b.g_z + gz), 1e-6 * std::hypot(std::abs(b.g_R + gR), 1.0)) << "bed Kh " << Kh << " R " << R;
        WaveValue s = fast(*w, R, 0.0, zeta);
        ref.rankine(R, 0.0, zeta, g, gR, gz);
        const cplx G = s.g + g, Gz = s.g_z + gz;
        EXPECT_LT(std::abs(Gz - Kh * G), 1e-6 * (std::abs(Gz) + Kh * std::abs(G)) + 1e-8)
            << "surface Kh " << Kh << " R " << R;
      }
  }
}

TEST(GreenFiniteDepth, SymmetricInFieldAndSourceDepth) {
  // G(x, xi) = G(xi, x): swapping z and zeta leaves the value unchanged (exact, 1e-13).
  auto w = seabem::green::make_finite_depth_wave_term(1.7, 2.0);
  for (double R : {0.0, 0.03, 0.7, 3.0})
    for (auto [z, zeta] : {std::pair{-0.1, -1.5}, std::pair{-0.01, -0.4}, std::pair{-2.0, -0.6}}) {
      const WaveValue a = fast(*w, R, z, zeta), b = fast(*w, R, zeta, z);
      EXPECT_LT(std::abs(a.g - b.g), 1e-13 * (1 + std::abs(a.g)));
    }
}

TEST(GreenFiniteDepth, GradientMatchesCentralDifferences1em6) {
  // dW/dR, dW/dz against central differences of W, step 1e-4 h, reduced near the image point (the
  // log singularity of W) to 1e-3 x its distance, so the truncation error stays below ~1e-7.
  for (double Kh : {0.2, 4.0, 20.0}) {
    auto w = seabem::green::make_finite_depth_wave_term(Kh, 1.0);
    for (double R : {0.004, 0.06, 0.5, 0.99, 1.4, 7.0})
      for (auto [z, zeta] : {std::pair{-0.02, -0.01}, std::pair{-0.3, -0.6}, std::pair{-0.9, -0.95}}) {
        const double d = 1e-4 * std::min(1.0, 10 * std::hypot(R, z + zeta));
        const WaveValue f = fast(*w, R, z, zeta);
        const cplx dR = (fast(*w, R + d, z, zeta).g - fast(*w, R - d, z, zeta).g) / (2 * d);
        const cplx dz = (fast(*w, R, z + d, zeta).g - fast(*w, R, z - d, zeta).g) / (2 * d);
        const double s = std::abs(f.g_R) + std::abs(f.g_z) + 1;
        EXPECT_LT(std::abs(dR - f.g_R), 1e-6 * s) << "Kh " << Kh << " R " << R << " z " << z;
        EXPECT_LT(std::abs(dz - f.g_z), 1e-6 * s) << "Kh " << Kh << " R " << R << " z " << z;
      }
  }
}

TEST(GreenFiniteDepth, PropagatingModeDominatesFarField1em10) {
  // R/h >= 20: G = pi C0 [cosh k0 v1 + cosh k0 v2] H0^(1)(k0 R) up to e^{-k1 R} < 1e-13 (John 1950).
  for (double Kh : {0.05, 1.0, 10.0}) {
    Reference ref(Kh, 1.0);
    auto w = seabem::green::make_finite_depth_wave_term(Kh, 1.0);
    for (double R : {20.0, 35.0, 80.0})
      for (auto [z, zeta] : {std::pair{0.0, -0.2}, std::pair{-0.8, -0.5}}) {
        const WaveValue f = fast(*w, R, z, zeta);
        double g, gR, gz;
        ref.rankine(R, z, zeta, g, gR, gz);
        const double kr = ref.k0 * R;
        const cplx H(std::cyl_bessel_j(0.0, kr), std::cyl_neumann(0.0, kr));
        // -Y0 + i J0 = i (J0 + i Y0) = i H0^(1)(k0 R).
        const cplx Gprop =
            pi * ref.C0() * (std::cosh(ref.k0 * (z + zeta + 2)) + std::cosh(ref.k0 * (z - zeta))) * cplx(0, 1) * H;
        EXPECT_LT(std::abs(f.g + g - Gprop), 1e-10 * std::abs(Gprop) + 1e-12) << "Kh " << Kh << " R " << R;
      }
  }
}

TEST(GreenFiniteDepth, DeepWaterLimitKh20To50) {
  // K = 1, h = 20..50: G_fd -> G_deep (slow deep reference integral above); the difference falls
  // with depth. Bound: the bed reflects the source/free-surface dipole (strength ~ |zeta| + 1/K) back
  // to the field point's dipole, O((|z| + 1/K)(|zeta| + 1/K) / h^3); 2/(K h^3) for these points
  // (docs/green_finite_depth.md).
  const double K = 1.0;
  double prev = 1e300;
  for (double h : {20.0, 30.0, 50.0}) {
    auto w = seabem::green::make_finite_depth_wave_term(K, h);
    double worst = 0;
    for (double R : {0.05, 0.5, 2.0, 6.0})
      for (auto [z, zeta] : {std::pair{-0.1, -0.2}, std::pair{-0.5, -1.5}}) {
        const WaveValue f = fast(*w, R, z, zeta);
        const double r2 = std::hypot(R, z + zeta + 2 * h);
        const cplx fd = f.g + 1 / r2;
        const cplx deep = deep_wave_reference(K, R, -(z + zeta));
        worst = std::max(worst, std::abs(fd - deep));
      }
    std::printf("[ info ] deep limit K h = %g: max |G_fd - G_deep| = %.3e\n", K * h, worst);
    EXPECT_LT(worst, 2.0 / (K * h * h * h));
    EXPECT_LT(worst, prev);
    prev = worst;
  }
}

// Batched evaluation (near-field points in fours through the AVX2 kernel when the CPU has it)
// equals one-point evaluation (the scalar branch, which the tests above check against John's
// series and the wavenumber integral): 3001 random points over R in [0, 1.5 h] (near and far
// field, the corner z = zeta = 0 included) at K h = 0.1, 1, 20, 1e-13 of |W| + |K| (derivatives:
// |grad W| + K^2). The point order must be kept.
TEST(GreenFiniteDepth, BatchEqualsPointByPoint) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double Kh : {0.1, 1.0, 20.0}) {
    const double h = 1.0, K = Kh / h;
    const auto w = seabem::green::make_finite_depth_wave_term(K, h);
    std::vector<WavePoint> pts;
    for (int i = 0; i < 3001; ++i) {
      const int kind = i % 5;
      const double R = kind == 0 ? 0.02 * u(rng) : 1.5 * h * u(rng);
      const double z = kind == 1 ? 0.0 : -h * u(rng), zeta = kind == 1 ? -0.01 * h * u(rng) : -h * u(rng);
      pts.push_back({R, z, zeta});
    }
    std::vector<WaveValue> batch(pts.size());
    w->evaluate(pts, batch);
    double worst = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      WaveValue one;
      w->evaluate(std::span<const WavePoint>(&pts[i], 1), std::span<WaveValue>(&one, 1));
      const double e = std::abs(batch[i].g - one.g) / (std::abs(one.g) + K);
      const double eg = (std::abs(batch[i].g_R - one.g_R) + std::abs(batch[i].g_z - one.g_z)) /
                        (std::abs(one.g_R) + std::abs(one.g_z) + K * K);
      worst = std::max({worst, e, eg});
      ASSERT_LE(std::max(e, eg), 1e-13) << "Kh " << Kh << " point " << i << " R " << pts[i].R << " z " << pts[i].z
                                        << " zeta " << pts[i].zeta << " batch " << batch[i].g << " one " << one.g;
    }
    std::printf("[ info ] K h = %g: batch vs one-by-one worst scaled difference %.2e\n", Kh, worst);
  }
}
