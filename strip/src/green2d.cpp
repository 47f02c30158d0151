// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/strip/green2d.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/core/waves.hpp"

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

namespace seabem::strip {
namespace {

/// The k-rule of Delta's integral: Gauss-Legendre pieces (16 points) with breaks at 0, the poles
/// K and k0 (or their midpoint when they nearly coincide: k0 - K < 1e-5 K, deep-ish water, where
/// nodes farther than their separation keep the two opposite residues from cancelling badly), 2 k0,
/// then up to k0 + 40 / rate (the integrand decays like exp(-rate k)); no piece wider than
/// 8 / max(span, rate) (span: the largest |y - eta|, so at most 8 radians of cos k (y - eta) per piece).
struct KRule {
  std::vector<double> k, w;
  double upper = 0;
};

KRule k_rule(double K, double k0, double span, double rate) {
  std::vector<double> breaks{0};
  if (k0 - K < 1e-5 * K) {
    breaks.push_back(0.5 * (K + k0));
  } else {
    breaks.push_back(K), breaks.push_back(k0);
  }
  breaks.push_back(2 * k0);
  breaks.push_back(2 * k0 + 40 / rate);
  const double width = 8 / std::max(span, rate);
  KRule r;
  r.upper = breaks.back();
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((breaks[b + 1] - breaks[b]) / width)));
    for (int p = 0; p < pieces; ++p) {
      const double lo = breaks[b] + (breaks[b + 1] - breaks[b]) * p / pieces;
      const double hi = breaks[b] + (breaks[b + 1] - breaks[b]) * (p + 1) / pieces;
      const GaussRule g = gauss_legendre(16, lo, hi);
      r.k.insert(r.k.end(), g.x.begin(), g.x.end());
      r.w.insert(r.w.end(), g.w.begin(), g.w.end());
    }
  }
  return r;
}

/// cosh k(z+h) e^{-kh} and sinh k(z+h) e^{-kh}, overflow-free.
double scaled_cosh(double k, double z, double h) { return 0.5 * (std::exp(k * z) + std::exp(-k * (z + 2 * h))); }
double scaled_sinh(double k, double z, double h) { return 0.5 * (std::exp(k * z) - std::exp(-k * (z + 2 * h))); }

}  // namespace

Green2d::Green2d(double wavenumber, double depth) : deep_(wavenumber), depth_(depth), k0_(wavenumber) {
  SEABEM_REQUIRE(depth > 0, "2-D Green function: the depth must be positive");
  finite_ = std::isfinite(depth);
  if (!finite_) return;
  k0_ = dispersion_wavenumber(wavenumber, depth);
  // r0 = -2 (k0 + K) / (k0 D'(k0) e^{-k0 h}), D'(k0) = sinh k0h + k0h / cosh k0h.
  const double x = k0_ * depth, e = std::exp(-2 * x);
  r0_ = -2 * (k0_ + wavenumber) / (k0_ * (0.5 * (1 - e) + 2 * x * e / (1 + e)));
}

double Green2d::profile(double z) const { return finite_ ? scaled_cosh(k0_, z, depth_) : std::exp(k0_ * z); }

DeepGreen2d::Smooth Green2d::local(const Vec2& p, const Vec2& q) const {
  DeepGreen2d::Smooth s = deep_.smooth(p, q);
  if (!finite_) return s;
  const Vec2 d = p - Vec2(q.x(), -2 * depth_ - q.y());  // from the image in the bottom
  s.value += std::log(d.norm() / depth_);
  s.gradient += (d / d.squaredNorm()).cast<cplx>();
  return s;
}

Green2d::Regular Green2d::regular(const std::vector<Vec2>& field, const std::vector<Vec2>& sources) const {
  const auto nf = static_cast<Eigen::Index>(field.size()), ns = static_cast<Eigen::Index>(sources.size());
  Regular out{Eigen::MatrixXcd::Zero(nf, ns), Eigen::MatrixXcd::Zero(nf, ns), Eigen::MatrixXcd::Zero(nf, ns)};
  if (!finite_ || nf == 0 || ns == 0) return out;
  const double K = wavenumber(), h = depth_;
  double ymin = 1e300, ymax = -1e300, zmin = 0;
  for (const auto* set : {&field, &sources})
    for (const Vec2& p : *set) {
      SEABEM_REQUIRE(p.y() >= -h, "2-D Green function: a point lies below the bottom z = -h");
      ymin = std::min(ymin, p.x()), ymax = std::max(ymax, p.x()), zmin = std::min(zmin, p.y());
    }
  const double rate = 2 * h + zmin;  // 2h - max |z - zeta|, at least h
  const KRule rule = k_rule(K, k0_, ymax - ymin, rate);
  // Per node: the columns of the separated integrand cos k(y - eta) (a C_p C_q + b E_p E_q), with
  // C = cosh k(z+h) e^{-kh}, E = e^{kz}, cos k(y - eta) = c_p c_q + s_p s_q, and the pole columns.
  const auto m = static_cast<Eigen::Index>(rule.k.size());
  Eigen::MatrixXd q(ns, 4 * m), v(nf, 4 * m), vy(nf, 4 * m), vz(nf, 4 * m);
  double constant = 0;
  std::array<double, 2> poles{K, k0_}, residues{2, r0_}, tau{};
  for (std::size_t j = 0; j < 2; ++j) tau[j] = std::log((rule.upper - poles[j]) / poles[j]);
  for (Eigen::Index n = 0; n < m; ++n) {
    const double k = rule.k[static_cast<std::size_t>(n)], w = rule.w[static_cast<std::size_t>(n)];
    const double a = -4 * (k + K) / (k * ((k - K) - (k + K) * std::exp(-2 * k * h)));  // -2(k+K)e^{kh}/(k D)
    const double b = 2 / (k - K) - 1 / k;
    constant -= w * std::exp(-k * h) / k;
    for (std::size_t j = 0; j < 2; ++j) tau[j] -= w / (k - poles[j]);
    for (Eigen::Index s = 0; s < ns; ++s) {
      const Vec2& p = sources[static_cast<std::size_t>(s)];
      const double c = std::cos(k * p.x()), sn = std::sin(k * p.x());
      const double C = scaled_cosh(k, p.y(), h), E = std::exp(k * p.y());
      q.block<1, 4>(s, 4 * n) << c * C, sn * C, c * E, sn * E;
    }
    for (Eigen::Index f = 0; f < nf; ++f) {
      const Vec2& p = field[static_cast<std::size_t>(f)];
      const double c = std::cos(k * p.x()), sn = std::sin(k * p.x());
      const double C = w * a * scaled_cosh(k, p.y(), h), S = w * a * scaled_sinh(k, p.y(), h),
                   E = w * b * std::exp(k * p.y());
      v.block<1, 4>(f, 4 * n) << c * C, sn * C, c * E, sn * E;
      vy.block<1, 4>(f, 4 * n) << -k * sn * C, k * c * C, -k * sn * E, k * c * E;
      vz.block<1, 4>(f, 4 * n) << k * c * S, k * sn * S, k * c * E, k * sn * E;
    }
  }
  out.value = (v * q.transpose()).cast<cplx>();
  out.dy = (vy * q.transpose()).cast<cplx>();
  out.dz = (vz * q.transpose()).cast<cplx>();
  // -int_upper^inf e^{-kh} / k dk = -E1(upper h), and the poles: their principal values' rest
  // (tau) and the outgoing waves' i pi, each residue R_p cos p(y - eta) P_p(z) P_p(zeta).
  out.value.array() += constant - exponential_integral_e1(cplx(rule.upper * h, 0)).real();
  for (std::size_t j = 0; j < 2; ++j) {
    const double k = poles[j];
    const auto P = [&](double z) { return j == 0 ? std::exp(k * z) : scaled_cosh(k, z, h); };
    const auto dP = [&](double z) { return j == 0 ? k * std::exp(k * z) : k * scaled_sinh(k, z, h); };
    const cplx weight = residues[j] * cplx(tau[j], kPi);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const Vec2& p = field[static_cast<std::size_t>(f)];
      for (Eigen::Index s = 0; s < ns; ++s) {
        const Vec2& r = sources[static_cast<std::size_t>(s)];
        const double x = k * (p.x() - r.x()), pq = P(r.y());
        out.value(f, s) += weight * std::cos(x) * P(p.y()) * pq;
        out.dy(f, s) -= weight * k * std::sin(x) * P(p.y()) * pq;
        out.dz(f, s) += weight * std::cos(x) * dP(p.y()) * pq;
      }
    }
  }
  return out;
}

cplx Green2d::value(const Vec2& p, const Vec2& q) const {
  const Vec2 image(q.x(), -q.y());
  cplx g = std::log((p - q).norm()) + std::log((p - image).norm()) + local(p, q).value;
  if (finite_) g += regular({p}, {q}).value(0, 0);
  return g;
}

Vec2c Green2d::gradient(const Vec2& p, const Vec2& q) const {
  const Vec2 image(q.x(), -q.y());
  const Vec2 d = p - q, d1 = p - image;
  Vec2c g = local(p, q).gradient + (d / d.squaredNorm() + d1 / d1.squaredNorm()).cast<cplx>();
  if (finite_) {
    const Regular r = regular({p}, {q});
    g += Vec2c(r.dy(0, 0), r.dz(0, 0));
  }
  return g;
}

cplx Green2d::far_field(const Vec2& p, const Vec2& q) const {
  return cplx(0, kPi * r0_) * profile(p.y()) * profile(q.y()) * std::exp(cplx(0, k0_ * std::abs(p.x() - q.x())));
}

cplx Green2d::far_weight(const Vec2& q, double direction) const {
  return cplx(0, kPi * r0_) * profile(0) * profile(q.y()) * std::exp(cplx(0, -direction * k0_ * q.x()));
}

}  // namespace seabem::strip
