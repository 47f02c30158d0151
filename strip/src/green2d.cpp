// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/strip/green2d.hpp"

#include <cmath>
#include <numbers>

#include "seabem/core/special.hpp"
#include "seabem/error.hpp"

namespace seabem::strip {
namespace {

constexpr double kPi = std::numbers::pi;

/// w = (z + zeta) + i |y - eta| and the sign of y - eta.
struct Separation {
  cplx w;
  double sign;
};

Separation separation(const Vec2& p, const Vec2& q) {
  const double x = p.x() - q.x();
  return {cplx(std::min(p.y() + q.y(), 0.0), std::abs(x)), x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0)};
}

}  // namespace

DeepGreen2d::DeepGreen2d(double wavenumber) : k_(wavenumber) {
  SEABEM_REQUIRE(wavenumber > 0 && std::isfinite(wavenumber), "2-D Green function: K must be positive and finite");
}

DeepGreen2d::Smooth DeepGreen2d::smooth(const Vec2& p, const Vec2& q) const {
  const Separation s = separation(p, q);
  const cplx kw = k_ * s.w;
  const cplx e = std::exp(kw);
  const cplx f = e * exponential_integral_e1(kw);
  const cplx i(0, 1);
  Smooth out;
  // -2 ln r1 - 2 Re F: F = -gamma - ln(K w) + ... as w -> 0, so the sum is continuous there.
  out.value = -2.0 * std::log(std::abs(s.w)) - 2.0 * f.real() - 2.0 * kPi * i * e;
  // d/dw of -2 Re F - 2 pi i exp(K w) less the logarithm's: F' = K F - 1 / w, whose -1/w part is
  // the gradient of -2 ln r1 with the opposite sign.
  out.gradient =
      Vec2c(s.sign * (2.0 * k_ * f.imag() + 2.0 * kPi * k_ * e), -2.0 * k_ * f.real() - 2.0 * kPi * i * k_ * e);
  return out;
}

cplx DeepGreen2d::value(const Vec2& p, const Vec2& q) const {
  const Vec2 image(q.x(), -q.y());
  return std::log((p - q).norm()) + std::log((p - image).norm()) + smooth(p, q).value;
}

Vec2c DeepGreen2d::gradient(const Vec2& p, const Vec2& q) const {
  const Vec2 image(q.x(), -q.y());
  const Vec2 d = p - q, d1 = p - image;
  const Vec2 logs = d / d.squaredNorm() + d1 / d1.squaredNorm();
  return smooth(p, q).gradient + logs.cast<cplx>();
}

cplx DeepGreen2d::far_field(const Vec2& p, const Vec2& q) const {
  return -2.0 * kPi * cplx(0, 1) * std::exp(cplx(k_ * (p.y() + q.y()), k_ * std::abs(p.x() - q.x())));
}

}  // namespace seabem::strip
