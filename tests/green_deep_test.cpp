// SPDX-License-Identifier: GPL-3.0-or-later
// Verification of the deep-water wave term (green/src/wave_deep.cpp, docs/green_deep.md).
// Acceptance: the fast evaluator agrees with a slow reference to 1e-6 relative OR 1e-8
// absolute, value and both derivatives, on R/|z+zeta| in [0, 1e4], K|z+zeta| in [0, 50],
// including z + zeta = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>
#include <array>
#include <string>
#include <thread>
#include <vector>

#include "green_deep_reference.hpp"
#include "seabem/green/green.hpp"
#include "test_support.hpp"

namespace {

using seabem::green::WavePoint;
using seabem::green::WaveValue;
using seabem::test::deep::RefF;
constexpr double pi = std::numbers::pi;

/// |a - b| measured against the acceptance: <= 1 means within 1e-6 relative or 1e-8 absolute.
double score(double a, double ref) { return std::fabs(a - ref) / std::max(1e-6 * std::fabs(ref), 1e-8); }

std::vector<double> logspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = a * std::pow(b / a, i / (n - 1.0));
  return v;
}

/// Per-region error statistics for the error map (docs/green_deep.md).
struct Stats {
  std::string name;
  int n = 0;
  double worst[5] = {0, 0, 0, 0, 0};    // worst score per quantity
  double abs_err[5] = {0, 0, 0, 0, 0};  // max absolute error
  double rel_err[5] = {0, 0, 0, 0, 0};  // max relative error where |ref| > 1e-3
  void add(const RefF& f, const RefF& r) {
    const double a[5] = {f.F, f.F_X, f.F_Y, f.I, f.I_X};
    const double b[5] = {r.F, r.F_X, r.F_Y, r.I, r.I_X};
    ++n;
    for (int q = 0; q < 5; ++q) {
      worst[q] = std::max(worst[q], score(a[q], b[q]));
      abs_err[q] = std::max(abs_err[q], std::fabs(a[q] - b[q]));
      if (std::fabs(b[q]) > 1e-3) rel_err[q] = std::max(rel_err[q], std::fabs(a[q] - b[q]) / std::fabs(b[q]));
    }
  }
  void print() const {
    std::printf(
        "[error map] %-34s n=%5d | max abs err F %.1e F_X %.1e F_Y %.1e ImF %.1e ImF_X %.1e"
        " | max rel err (|ref|>1e-3) F %.1e F_X %.1e F_Y %.1e | worst score %.2f\n",
        name.c_str(), n, abs_err[0], abs_err[1], abs_err[2], abs_err[3], abs_err[4], rel_err[0], rel_err[1], rel_err[2],
        *std::max_element(worst, worst + 5));
  }
};

void expect_close(const RefF& f, const RefF& r, double X, double Y) {
  EXPECT_LE(score(f.F, r.F), 1.0) << "F at X=" << X << " Y=" << Y << " fast " << f.F << " ref " << r.F;
  EXPECT_LE(score(f.F_X, r.F_X), 1.0) << "F_X at X=" << X << " Y=" << Y << " fast " << f.F_X << " ref " << r.F_X;
  EXPECT_LE(score(f.F_Y, r.F_Y), 1.0) << "F_Y at X=" << X << " Y=" << Y << " fast " << f.F_Y << " ref " << r.F_Y;
  EXPECT_LE(score(f.I, r.I), 1.0) << "ImF at X=" << X << " Y=" << Y;
  EXPECT_LE(score(f.I_X, r.I_X), 1.0) << "ImF_X at X=" << X << " Y=" << Y;
}

// ---- the reference checks itself against closed forms ----------------------------------------

// F(0, Y) = -2 e^-Y Ei(Y) (W&L 1960): quadrature form at X = 1e-7 (O(X^2 ln X) away), 1e-9 rel.
TEST(GreenDeepReference, AxisClosedFormEi) {
  for (double Y : {0.01, 0.1, 0.5, 1.0, 3.0, 10.0, 25.0, 50.0}) {
    const double exact = -2.0 * std::exp(-Y) * std::expint(Y);
    const RefF q = seabem::test::deep::reference_quadrature(1e-7, Y);
    EXPECT_NEAR(q.F, exact, 1e-9 * std::fabs(exact)) << "Y=" << Y;
  }
}

// The axis expansion and the quadrature agree where both are accurate (X = 0.005 Y .. 0.05 Y): 1e-9.
TEST(GreenDeepReference, AxisExpansionMatchesQuadrature) {
  for (double Y : {0.02, 0.3, 2.0, 12.0, 45.0})
    for (double a : {0.005, 0.02, 0.05}) {
      const RefF e = seabem::test::deep::reference_axis(a * Y, Y);
      const RefF q = seabem::test::deep::reference_quadrature(a * Y, Y);
      EXPECT_NEAR(e.F, q.F, 1e-9 * std::max(1.0, std::fabs(q.F))) << "Y=" << Y << " a=" << a;
      EXPECT_NEAR(e.F_X, q.F_X, 1e-7 * std::max(1e-2, std::fabs(q.F_X))) << "Y=" << Y << " a=" << a;
    }
}

// F(X, 0) = -pi [H0(X) + Y0(X)], H0 by its power series / asymptotic series (A&S 12.1.3, 12.1.31):
// 1e-10 relative or 1e-12 absolute.
TEST(GreenDeepReference, SurfaceClosedFormStruve) {
  for (double X : logspace(1e-3, 1e3, 61)) {
    const double exact = -pi * (seabem::test::deep::struve_h0(X) + std::cyl_neumann(0.0, X));
    const RefF q = seabem::test::deep::reference_quadrature(X, 0.0);
    EXPECT_NEAR(q.F, exact, std::max(1e-10 * std::fabs(exact), 1e-12)) << "X=" << X;
  }
}

// Struve H0 series vs known values: H0(1) = 0.5686566270 (A&S table 12.1), H0(5) = -0.1852168.
TEST(GreenDeepReference, StruveTableValues) {
  EXPECT_NEAR(seabem::test::deep::struve_h0(1.0), 0.5686566270, 1e-9);
  EXPECT_NEAR(seabem::test::deep::struve_h0(5.0), -0.1852168, 1e-6);
}

// ---- fast evaluator vs the reference, for each kernel ----------------------------------------

using seabem::green::DeepKernel;

/// Runs for the scalar and the AVX2 kernel; the AVX2 one is skipped, with a message, on a CPU
/// without AVX2 + FMA. Points go through evaluate() as one batch (so the AVX2 kernel takes them
/// four at a time, with regions mixed inside a group of four).
class GreenDeepKernel : public testing::TestWithParam<DeepKernel> {
 protected:
  void SetUp() override {
    if (!seabem::green::deep_kernel_supported(GetParam()))
      GTEST_SKIP() << "this CPU lacks AVX2 or FMA: the AVX2 kernel is not tested here (the scalar one is)";
  }
  std::unique_ptr<seabem::green::WaveTerm> term(double K) const {
    return seabem::green::make_deep_wave_term(K, GetParam());
  }
  /// Fast F, F_X, F_Y, e^-Y J0, -e^-Y J1 at (X, Y) pairs, K = 1, one batch.
  std::vector<RefF> batch(const std::vector<std::array<double, 2>>& xy) const {
    const auto w = term(1.0);
    std::vector<WavePoint> p;
    for (const auto& q : xy) p.push_back({q[0], -q[1], 0.0});
    std::vector<WaveValue> v(p.size());
    w->evaluate(p, v);
    std::vector<RefF> r(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      r[i].F = v[i].g.real();
      r[i].F_X = v[i].g_R.real();
      r[i].F_Y = -v[i].g_z.real();
      r[i].I = v[i].g.imag() / (2 * pi);
      r[i].I_X = v[i].g_R.imag() / (2 * pi);
    }
    return r;
  }
};

std::string kernel_name(const testing::TestParamInfo<DeepKernel>& info) {
  return info.param == DeepKernel::Scalar ? "Scalar" : "Avx2";
}

INSTANTIATE_TEST_SUITE_P(Kernels, GreenDeepKernel, testing::Values(DeepKernel::Scalar, DeepKernel::Avx2), kernel_name);

// Log grid: R/|z+zeta| in {0} U [1e-4, 1e4], K|z+zeta| in [1e-4, 50], plus z + zeta = 0 with KR in
// [1e-4, 5e5]. Acceptance 1e-6 relative or 1e-8 absolute for F, F_X, F_Y, Im F, d Im F / dX.
TEST_P(GreenDeepKernel, MatchesReferenceOnLogGrid) {
  Stats s_surface{"Y = 0 (z+zeta = 0), X in [1e-4,5e5]"}, s_axis{"X = 0 (R = 0)"}, s_origin{"rho < 1"},
      s_table{"1 <= rho, X < 20, Y < 28 (tables)"}, s_far{"X >= 20 or Y >= 28 (far field)"};
  std::vector<std::array<double, 2>> xy;
  for (double X : logspace(1e-4, 5e5, 121)) xy.push_back({X, 0.0});
  const std::size_t n_surface = xy.size();
  std::vector<double> ratios = logspace(1e-4, 1e4, 57);
  ratios.insert(ratios.begin(), 0.0);
  for (double Y : logspace(1e-4, 50.0, 57))
    for (double a : ratios) xy.push_back({a * Y, Y});
  const std::vector<RefF> f = batch(xy);
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const double X = xy[i][0], Y = xy[i][1];
    const RefF r = seabem::test::deep::reference(X, Y);
    expect_close(f[i], r, X, Y);
    const double rho = std::hypot(X, Y);
    Stats& s = i < n_surface ? s_surface : X == 0 ? s_axis : rho < 1 ? s_origin : (X < 20 && Y < 28) ? s_table : s_far;
    s.add(f[i], r);
  }
  for (const Stats* s : {&s_surface, &s_axis, &s_origin, &s_table, &s_far}) s->print();
}

// Dense uniform grid over the tabulated region and across its edges (off the patch lattice):
// same acceptance.
TEST_P(GreenDeepKernel, MatchesReferenceAcrossTables) {
  Stats s{"uniform grid X in [0,24], Y in [0,32]"};
  std::vector<std::array<double, 2>> xy;
  for (int i = 0; i <= 70; ++i)
    for (int j = 0; j <= 64; ++j)
      if (i > 0 || j > 0) xy.push_back({0.3437 * i, 0.5011 * j});
  const std::vector<RefF> f = batch(xy);
  for (std::size_t i = 0; i < xy.size(); ++i) {
    const RefF r = seabem::test::deep::reference(xy[i][0], xy[i][1]);
    expect_close(f[i], r, xy[i][0], xy[i][1]);
    s.add(f[i], r);
  }
  s.print();
}

// shared/reference/analytic/green_deep_water_wave_term.csv (Struve/1-D integral values, its
// header): F, dF/dX, dF/dY, Im F, d Im F/dX to 1e-6 relative or 1e-8 absolute.
TEST_P(GreenDeepKernel, MatchesSharedReferenceCsv) {
  const std::string rel = "reference/analytic/green_deep_water_wave_term.csv";
  SEABEM_REQUIRE_SHARED_FILE(rel);
  const auto t = seabem::test::read_csv(seabem::test::shared_dir() / rel);
  ASSERT_GT(t.rows.size(), 50u);
  std::vector<std::array<double, 2>> xy;
  for (std::size_t i = 0; i < t.rows.size(); ++i) xy.push_back({t.number(i, "X"), t.number(i, "Y")});
  const std::vector<RefF> f = batch(xy);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    RefF r;
    r.F = t.number(i, "F");
    r.F_X = t.number(i, "dF_dX");
    r.F_Y = t.number(i, "dF_dY");
    r.I = t.number(i, "ImF");
    r.I_X = t.number(i, "dImF_dX");
    expect_close(f[i], r, xy[i][0], xy[i][1]);
  }
}

// The evaluator switches method at X = 20 and at Y = 28 (tables / far-field series): F, F_X, F_Y
// on both sides of each switch (1e-12 apart) agree to 1e-8 absolute (the acceptance), i.e. no
// visible step for the panel quadrature.
TEST_P(GreenDeepKernel, ContinuousAcrossMethodSwitches) {
  const double below20 = std::nextafter(20.0, 0.0), below28 = std::nextafter(28.0, 0.0);
  std::vector<std::array<double, 2>> xy;
  for (double Y : {0.0, 0.3, 4.0, 15.0, 27.0}) {
    xy.push_back({below20, Y});
    xy.push_back({20.0, Y});
  }
  for (double X : {0.0, 0.5, 1.0, 7.0, 19.0}) {
    xy.push_back({X, below28});
    xy.push_back({X, 28.0});
  }
  const std::vector<RefF> f = batch(xy);
  for (std::size_t i = 0; i < xy.size(); i += 2) {
    EXPECT_NEAR(f[i].F, f[i + 1].F, 1e-8) << "X=" << xy[i + 1][0] << " Y=" << xy[i + 1][1];
    EXPECT_NEAR(f[i].F_X, f[i + 1].F_X, 1e-8) << "X=" << xy[i + 1][0] << " Y=" << xy[i + 1][1];
    EXPECT_NEAR(f[i].F_Y, f[i + 1].F_Y, 1e-8) << "X=" << xy[i + 1][0] << " Y=" << xy[i + 1][1];
  }
}

// The two kernels give the same W, dW/dR, dW/dz to rounding: 4001 random points at four wave
// numbers (mesh-like R, z, zeta with near-field, far-field, surface and R = 0 points mixed and an
// odd count, so groups of four, the remainder and the scalar fallbacks all occur), compared
// component by component: |a - b| <= 1e-13 (|b| + K scale), the scale K (value) or K^2
// (derivatives). Also checks the AVX2 kernel keeps the order of the points (each compared with
// the same point evaluated alone) and that requesting it on a CPU without AVX2 throws.
TEST(GreenDeepKernels, ScalarAndAvx2Agree) {
  if (!seabem::green::deep_kernel_supported(DeepKernel::Avx2)) {
    EXPECT_THROW(seabem::green::make_deep_wave_term(1.0, DeepKernel::Avx2), std::exception);
    GTEST_SKIP() << "this CPU lacks AVX2 or FMA: only the scalar kernel exists here";
  }
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<WavePoint> pts;
  for (int i = 0; i < 4001; ++i) {
    const int kind = i % 7;
    const double R = kind == 0 ? 0.0 : kind == 1 ? 60.0 * u(rng) : 14.0 * u(rng) * u(rng);
    const double z = kind == 2 ? 0.0 : -3.0 * u(rng) * u(rng), zeta = kind == 3 ? -40.0 * u(rng) : -1.5 * u(rng);
    pts.push_back({R, z, zeta});
  }
  double worst = 0;
  for (double K : {0.0255, 0.4, 1.6, 3.7}) {
    const auto ws = seabem::green::make_deep_wave_term(K, DeepKernel::Scalar);
    const auto wv = seabem::green::make_deep_wave_term(K, DeepKernel::Avx2);
    EXPECT_NE(wv->settings().find("AVX2"), std::string::npos);
    EXPECT_NE(ws->settings().find("scalar"), std::string::npos);
    std::vector<WaveValue> a(pts.size()), b(pts.size());
    ws->evaluate(pts, a);
    wv->evaluate(pts, b);
    auto check = [&](std::complex<double> x, std::complex<double> y, double scale, std::size_t i, const char* what) {
      const double err = std::abs(x - y) / (std::abs(y) + scale);
      worst = std::max(worst, err);
      EXPECT_LE(err, 1e-13) << what << " K=" << K << " point " << i << " R=" << pts[i].R << " z=" << pts[i].z
                            << " zeta=" << pts[i].zeta << " scalar " << y << " avx2 " << x;
    };
    for (std::size_t i = 0; i < pts.size(); ++i) {
      check(b[i].g, a[i].g, K, i, "g");
      check(b[i].g_R, a[i].g_R, K * K, i, "g_R");
      check(b[i].g_z, a[i].g_z, K * K, i, "g_z");
    }
    for (std::size_t i = 0; i < pts.size(); i += 97) {
      WaveValue one;
      wv->evaluate(std::span<const WavePoint>(&pts[i], 1), std::span<WaveValue>(&one, 1));
      check(b[i].g, one.g, K, i, "g (alone)");
    }
  }
  std::printf("[kernels] worst scaled difference scalar vs AVX2: %.2e\n", worst);
}

// Thread safety of the one-time table construction and of evaluate(): two threads that create
// their own terms at once and evaluate the same points get bit-identical results (const, no
// shared mutable state). ctest runs each test in its own process, so there the two threads race
// for the first construction; inside one gtest process it checks concurrent evaluate().
TEST(GreenDeepUnit, ConcurrentFirstUseAndEvaluation) {
  std::vector<WavePoint> pts;
  for (int i = 1; i <= 2000; ++i) pts.push_back({0.013 * i, -0.001 * (i % 97), -0.002 * (i % 13)});
  std::vector<WaveValue> a(pts.size()), b(pts.size());
  std::thread ta([&] { seabem::green::make_deep_wave_term(1.3)->evaluate(pts, a); });
  std::thread tb([&] { seabem::green::make_deep_wave_term(1.3)->evaluate(pts, b); });
  ta.join();
  tb.join();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    ASSERT_EQ(a[i].g, b[i].g) << i;
    ASSERT_EQ(a[i].g_R, b[i].g_R) << i;
    ASSERT_EQ(a[i].g_z, b[i].g_z) << i;
  }
}

// ---- physics ---------------------------------------------------------------------------------

/// Full G = 1/r + 1/r1 + W for field (R, z), source depth zeta (horizontal offset R along x).
std::complex<double> full_g(const seabem::green::WaveTerm& w, double R, double z, double zeta) {
  const WavePoint p{R, z, zeta};
  WaveValue v;
  w.evaluate(std::span<const WavePoint>(&p, 1), std::span<WaveValue>(&v, 1));
  const double r = std::hypot(R, z - zeta), r1 = std::hypot(R, z + zeta);
  return 1.0 / r + 1.0 / r1 + v.g;
}

// Linear free-surface condition dG/dz = K G on z = 0 away from the source (Wehausen & Laitone
// 1960 eq. 13.13), dG/dz by a central difference of the full G across z = 0 (h = 1e-5 m):
// |dG/dz - K G| <= 1e-6 |K G| + 1e-8.
TEST(GreenDeepPhysics, FreeSurfaceCondition) {
  for (double K : {0.0255, 0.4, 2.1}) {
    const auto w = seabem::green::make_deep_wave_term(K);
    for (double zeta : {-0.05, -0.7, -3.0})
      for (double R : {0.0, 0.01, 0.3, 2.0, 9.0, 40.0}) {
        const double h = 1e-5;
        const auto dgdz = (full_g(*w, R, h, zeta) - full_g(*w, R, -h, zeta)) / (2 * h);
        const auto kg = K * full_g(*w, R, 0.0, zeta);
        EXPECT_LE(std::abs(dgdz - kg), 1e-6 * std::abs(kg) + 1e-8) << "K=" << K << " R=" << R << " zeta=" << zeta;
      }
  }
}

// G depends on z + zeta only: swapping field and source depths gives the same value and g_z
// (the derivative with respect to zeta equals that with respect to z) — exact.
TEST(GreenDeepPhysics, SymmetricInFieldAndSourceDepth) {
  const auto w = seabem::green::make_deep_wave_term(0.8);
  const std::vector<WavePoint> a = {{1.3, -0.2, -1.1}, {0.0, -2.0, -0.01}, {30.0, -0.5, 0.0}};
  std::vector<WavePoint> b;
  for (const auto& p : a) b.push_back({p.R, p.zeta, p.z});
  std::vector<WaveValue> va(a.size()), vb(b.size());
  w->evaluate(a, va);
  w->evaluate(b, vb);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(va[i].g, vb[i].g);
    EXPECT_EQ(va[i].g_R, vb[i].g_R);
    EXPECT_EQ(va[i].g_z, vb[i].g_z);
  }
}

// g_R and g_z against central differences of g (step 1e-4 of the smaller of the distance to the
// image point and 1/K, and below |z+zeta|/4 in z; truncation error ~1e-9): 1e-6 relative to the
// derivative's size (or 1e-6 absolute, 1/m^2).
TEST(GreenDeepPhysics, DerivativesMatchCentralDifferences) {
  const double K = 1.7;
  const auto w = seabem::green::make_deep_wave_term(K);
  auto g = [&](double R, double z, double zeta) {
    const WavePoint p{R, z, zeta};
    WaveValue v;
    w->evaluate(std::span<const WavePoint>(&p, 1), std::span<WaveValue>(&v, 1));
    return v;
  };
  for (double zs : {-1e-3, -0.05, -0.6, -3.0, -12.0, -20.0})
    for (double R : {1e-3, 0.07, 0.8, 3.3, 7.9, 11.6, 15.0, 40.0}) {
      const double z = 0.5 * zs, zeta = 0.5 * zs;
      const double h = 1e-4 * std::min(std::hypot(R, zs), 1.0 / K);
      const double hz = std::min(h, 0.25 * std::fabs(zs));
      const WaveValue v = g(R, z, zeta);
      const auto dR = (g(R + h, z, zeta).g - g(R - h, z, zeta).g) / (2 * h);
      const auto dz = (g(R, z + hz, zeta).g - g(R, z - hz, zeta).g) / (2 * hz);
      EXPECT_LE(std::abs(dR - v.g_R), 1e-6 * std::abs(v.g_R) + 1e-6) << "R=" << R << " z+zeta=" << zs;
      EXPECT_LE(std::abs(dz - v.g_z), 1e-6 * std::abs(v.g_z) + 1e-6) << "R=" << R << " z+zeta=" << zs;
    }
}

// Far field: G - 2 pi i K e^{K(z+zeta)} H0^(1)(KR) -> 1/r - 1/r1 + O(1/(K r1^2)) as KR -> inf
// (outgoing waves for exp(-i omega t); Wehausen & Laitone 1960 eq. 13.19), H0^(1) from
// std::cyl_bessel_j / cyl_neumann. Each term is O(R^-1/2); the residual must fall as 1/R^2:
// |residual| <= 3 / (K r1^2) at KR = 50 .. 5e4.
TEST(GreenDeepPhysics, FarFieldIsOutgoingHankelWave) {
  const double K = 0.6;
  const auto w = seabem::green::make_deep_wave_term(K);
  for (double zs : {0.0, -0.5, -2.0})
    for (double KR : {50.0, 300.0, 5e3, 5e4}) {
      const double R = KR / K, z = 0.5 * zs, zeta = 0.5 * zs;
      const std::complex<double> h0(std::cyl_bessel_j(0.0, KR), std::cyl_neumann(0.0, KR));
      const auto wave = 2.0 * pi * std::complex<double>(0, 1) * K * std::exp(K * zs) * h0;
      const double r = std::hypot(R, z - zeta), r1 = std::hypot(R, zs);
      const auto resid = full_g(*w, R, z, zeta) - wave - (1.0 / r - 1.0 / r1);
      EXPECT_LE(std::abs(resid), 3.0 / (K * r1 * r1)) << "KR=" << KR << " z+zeta=" << zs;
      EXPECT_GT(std::abs(wave), 10.0 * std::abs(resid));
    }
}

// Interface: images {-1, 0, +1}, settings name the method, K <= 0 rejected.
TEST(GreenDeepUnit, ImagesSettingsAndErrors) {
  const auto w = seabem::green::make_deep_wave_term(0.5);
  const auto im = w->images();
  ASSERT_EQ(im.size(), 1u);
  EXPECT_EQ(im[0].z_scale, -1.0);
  EXPECT_EQ(im[0].z_shift, 0.0);
  EXPECT_EQ(im[0].coefficient, 1.0);
  EXPECT_NE(w->settings().find("deep water"), std::string::npos);
  EXPECT_THROW(seabem::green::make_deep_wave_term(0.0), std::exception);
  EXPECT_THROW(seabem::green::make_deep_wave_term(-1.0), std::exception);
}

}  // namespace
