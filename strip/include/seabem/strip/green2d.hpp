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

}  // namespace seabem::strip
