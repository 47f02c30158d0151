// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The 2-D free-surface Green function of deep water (docs/strip.md), in a transverse section:
/// y horizontal (to port), z up, z = 0 the mean free surface, time dependence exp(-i omega t),
/// K = omega^2 / g. For a field point p = (y, z) and a source q = (eta, zeta), both z, zeta <= 0,
///   G = ln r - ln r1 - 2 Re F(w) - 2 pi i exp(K w),   F(w) = exp(K w) E1(K w),
///   r = |p - q|, r1 = |p - q'| (q' = (eta, -zeta)), w = (z + zeta) + i |y - eta|,
/// that is ln r - ln r1 + 2 PV int_0^inf exp(k (z + zeta)) cos(k (y - eta)) / (K - k) dk
/// - 2 pi i exp(K (z + zeta)) cos(K (y - eta)): harmonic, G_z = K G on z = 0, outgoing waves
/// -2 pi i exp(K w) far away. It is split as G = ln r + ln r1 + smooth(p, q): the two logarithms
/// are integrated over segments in closed form, the rest (continuous where r1 -> 0) by quadrature.
#include <Eigen/Core>
#include <complex>
#include <limits>
#include <vector>

namespace seabem::strip {

using Vec2 = Eigen::Vector2d;
using Vec2c = Eigen::Vector2cd;
using cplx = std::complex<double>;

class DeepGreen2d {
 public:
  /// K = omega^2 / g > 0, 1/m.
  explicit DeepGreen2d(double wavenumber);
  double wavenumber() const { return k_; }
  /// G(p, q).
  cplx value(const Vec2& p, const Vec2& q) const;
  /// grad_p G(p, q).
  Vec2c gradient(const Vec2& p, const Vec2& q) const;
  /// G - ln r - ln r1 and its gradient in p (the part integrated by quadrature), from one E1.
  struct Smooth {
    cplx value;
    Vec2c gradient;
  };
  Smooth smooth(const Vec2& p, const Vec2& q) const;
  /// The far field: G -> -2 pi i exp(K (z + zeta)) exp(i K |y - eta|) as |y| -> inf.
  cplx far_field(const Vec2& p, const Vec2& q) const;

 private:
  double k_;
};

/// The 2-D free-surface Green function of deep water or of water of depth h (flat bottom z = -h),
/// in the axes and conventions of DeepGreen2d:
///   G_h = ln(r / h) + ln(r2 / h)
///         + PV int_0^inf [-2 (k + K) e^{-kh} cosh k(z+h) cosh k(zeta+h) cos(k (y - eta)) / (k D(k))
///                         - 2 e^{-kh} / k] dk + pi i Res_{k0},   D(k) = k sinh kh - K cosh kh,
/// r2 = |p - q2|, q2 = (eta, -2h - zeta) the image in the bottom, k0 the root of D (k0 tanh k0h = K),
/// Res_{k0} the residue of the integrand at k0 (Wehausen and Laitone 1960, sec. 13; derived and
/// checked in docs/strip.md: harmonic, G_z = K G on z = 0, G_z = 0 on z = -h, outgoing waves).
/// It is evaluated as the deep-water G plus Delta = G_h - G_deep = ln(r2 / h) + int_0^inf J(k) dk,
/// whose integrand decays like exp(-k (2h - |z - zeta|)): the deep part and ln(r2 / h) pointwise
/// (`local`), the integral, smooth on the scale of the depth, by a Gauss rule in k on whole sets of
/// points at once (`regular`, a product of matrices: the integrand separates in p and q).
/// As h -> inf it tends to the deep-water G, the waves exponentially and the local part like
/// 1 / (K h)^2 (the bottom's reflection of the source's near field, a dipole with its image).
class Green2d {
 public:
  /// K = omega^2 / g > 0 (1/m); depth h > 0 (m), inf = deep water.
  Green2d(double wavenumber, double depth = std::numeric_limits<double>::infinity());
  double wavenumber() const { return deep_.wavenumber(); }
  double depth() const { return depth_; }
  bool deep() const { return !finite_; }
  /// The radiated waves' wavenumber k0 (K in deep water).
  double wave_number() const { return k0_; }
  /// G - ln r - ln r1 where pointwise (the deep part and ln(r2 / h)), value and gradient in p.
  DeepGreen2d::Smooth local(const Vec2& p, const Vec2& q) const;
  /// The remaining smooth part int J dk (zero in deep water) between every field point and every
  /// source point: values and the gradient's y and z components (field x source matrices).
  struct Regular {
    Eigen::MatrixXcd value, dy, dz;
  };
  Regular regular(const std::vector<Vec2>& field, const std::vector<Vec2>& sources) const;
  /// G(p, q) and grad_p G(p, q), from the parts above (for one pair: tests and far points).
  cplx value(const Vec2& p, const Vec2& q) const;
  Vec2c gradient(const Vec2& p, const Vec2& q) const;
  /// The outgoing wave far from the source: G -> i pi r0 Z(z) Z(zeta) exp(i k0 |y - eta|), where
  /// Z = cosh k0(z+h) e^{-k0 h} (deep: exp(K z), r0 = -2), and its surface factor towards
  /// dir = +1 (+y) or -1: G at z = 0 -> weight(q, dir) exp(i k0 dir y).
  cplx far_field(const Vec2& p, const Vec2& q) const;
  cplx far_weight(const Vec2& q, double direction) const;

 private:
  DeepGreen2d deep_;
  double depth_, k0_ = 0, r0_ = -2;  // r0: the residue factor of the propagating mode
  bool finite_ = false;
  double profile(double z) const;  // Z(z) of far_field
};

}  // namespace seabem::strip
