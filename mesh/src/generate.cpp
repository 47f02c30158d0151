// SPDX-License-Identifier: GPL-3.0-or-later
// Analytical hull generators: hemisphere, truncated cylinder, box barge, Wigley hull, catamaran.
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"

namespace seabem {
namespace {

using std::numbers::pi;

/// Collects panels; coincident vertices (to 1e-10 x scale) are shared, so patches join up.
class Builder {
 public:
  explicit Builder(double scale) : quantum_(1e-10 * scale) {}

  int vertex(const Vec3& p) {
    const std::array<long long, 3> key{std::llround(p.x() / quantum_), std::llround(p.y() / quantum_),
                                       std::llround(p.z() / quantum_)};
    auto [it, inserted] = index_.emplace(key, static_cast<int>(points_.size()));
    if (inserted) points_.push_back(p);
    return it->second;
  }

  /// One patch: a grid of points P(i, j), i = 0..ni, j = 0..nj, panels (i,j) (i+1,j) (i+1,j+1)
  /// (i,j+1); the patch is flipped if its panels face the interior point (body must be star-shaped
  /// about it for the patch, which holds for every patch used here).
  void patch(int ni, int nj, const std::function<Vec3(int, int)>& point, const Vec3& interior, int body) {
    std::vector<std::array<int, 4>> local;
    double facing = 0.0;
    for (int i = 0; i < ni; ++i)
      for (int j = 0; j < nj; ++j) {
        const Vec3 p[4] = {point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)};
        std::array<int, 4> idx{vertex(p[0]), vertex(p[1]), vertex(p[2]), vertex(p[3])};
        // Remove repeated vertices (poles, stems, keel): a quad with one repeat becomes a triangle.
        std::vector<int> unique;
        for (int k = 0; k < 4; ++k) {
          const int v = idx[static_cast<std::size_t>(k)];
          if (unique.empty() || (v != unique.back() && v != unique.front())) unique.push_back(v);
        }
        if (unique.size() < 3) continue;
        std::array<int, 4> f{unique[0], unique[1], unique[2], unique.size() == 4 ? unique[3] : -1};
        const Vec3 c = 0.25 * (p[0] + p[1] + p[2] + p[3]);
        facing += (p[2] - p[0]).cross(p[3] - p[1]).dot(c - interior);
        local.push_back(f);
      }
    for (auto f : local) {
      if (facing < 0) {
        if (f[3] < 0)
          std::swap(f[1], f[2]);
        else
          std::swap(f[1], f[3]);
      }
      faces_.push_back(f);
      bodies_.push_back(body);
    }
  }

  Mesh finish(const std::string& name) const {
    Points v(static_cast<Eigen::Index>(points_.size()), 3);
    for (std::size_t k = 0; k < points_.size(); ++k) v.row(static_cast<Eigen::Index>(k)) = points_[k].transpose();
    Faces f(static_cast<Eigen::Index>(faces_.size()), 4);
    Eigen::VectorXi b(static_cast<Eigen::Index>(faces_.size()));
    for (std::size_t k = 0; k < faces_.size(); ++k) {
      for (int c = 0; c < 4; ++c) f(static_cast<Eigen::Index>(k), c) = faces_[k][static_cast<std::size_t>(c)];
      b(static_cast<Eigen::Index>(k)) = bodies_[k];
    }
    Mesh m = make_mesh(std::move(v), std::move(f), {}, std::move(b));
    m.name = name;
    return m;
  }

 private:
  double quantum_;
  std::map<std::array<long long, 3>, int> index_;
  std::vector<Vec3> points_;
  std::vector<std::array<int, 4>> faces_;
  std::vector<int> bodies_;
};

int at_least(int n, int lo) { return n < lo ? lo : n; }

/// Vertical node positions from -draft to the top: the wetted surface uses nz panels from -T to 0;
/// a closed hull spans -T..freeboard uniformly with the spacing of nz panels over the draft plus one
/// panel fewer than an exact fit, so that z = 0 generally falls inside a panel row.
std::vector<double> vertical_nodes(double draft, int nz, bool closed, double freeboard) {
  std::vector<double> z;
  if (!closed) {
    for (int j = 0; j <= nz; ++j) z.push_back(-draft + draft * j / nz);
    z.back() = 0.0;
    return z;
  }
  const double h = draft / nz;
  const int n = at_least(static_cast<int>(std::ceil((draft + freeboard) / h - 0.5)), 2);
  for (int j = 0; j <= n; ++j) z.push_back(-draft + (draft + freeboard) * j / n);
  z.back() = freeboard;
  return z;
}

/// Disk (or annulus from r = 0) at height z with nt sectors and nr rings, radius R.
void disk(Builder& b, double radius, double z, int nt, int nr, const Vec3& interior, int body) {
  b.patch(
      nr, nt,
      [&](int i, int j) {
        const double r = radius * i / nr;
        const double t = 2 * pi * (j % nt) / nt;
        return Vec3(r * std::cos(t), r * std::sin(t), z);
      },
      interior, body);
}

Mesh hemisphere(const HullSpec& s) {
  const double r = s.radius;
  const int np = s.resolution, nt = 4 * s.resolution;
  Builder b(r);
  const Vec3 interior(0, 0, -0.3 * r);
  b.patch(
      np, nt,
      [&](int i, int j) {
        const double phi = 0.5 * pi * i / np;  // from the bottom pole
        const double t = 2 * pi * (j % nt) / nt;
        const double rho = i == np ? r : r * std::sin(phi);
        const double z = i == np ? 0.0 : -r * std::cos(phi);
        return Vec3(rho * std::cos(t), rho * std::sin(t), z);
      },
      interior, 0);
  if (s.closed) {
    const int nw = at_least(static_cast<int>(std::lround(s.freeboard / (0.5 * pi * r / np))), 1);
    b.patch(
        nw, nt,
        [&](int i, int j) {
          const double t = 2 * pi * (j % nt) / nt;
          return Vec3(r * std::cos(t), r * std::sin(t), s.freeboard * i / nw);
        },
        interior, 0);
    disk(b, r, s.freeboard, nt, at_least(np / 2, 1), interior, 0);
  }
  return b.finish("hemisphere");
}

Mesh cylinder(const HullSpec& s) {
  const double r = s.radius, t = s.draft;
  const int nt = 4 * s.resolution;
  const double h = 0.5 * pi * r / s.resolution;  // arc length of one sector
  const int nz = at_least(static_cast<int>(std::lround(t / h)), 1);
  const int nr = at_least(static_cast<int>(std::lround(r / h)), 1);
  const std::vector<double> z = vertical_nodes(t, nz, s.closed, s.freeboard);
  Builder b(r + t);
  const Vec3 interior(0, 0, -0.5 * t);
  b.patch(
      static_cast<int>(z.size()) - 1, nt,
      [&](int i, int j) {
        const double a = 2 * pi * (j % nt) / nt;
        return Vec3(r * std::cos(a), r * std::sin(a), z[static_cast<std::size_t>(i)]);
      },
      interior, 0);
  disk(b, r, -t, nt, nr, interior, 0);
  if (s.closed) disk(b, r, s.freeboard, nt, nr, interior, 0);
  return b.finish("cylinder");
}

Mesh box(const HullSpec& s) {
  const double l = s.length, w = s.breadth, t = s.draft;
  const int nzw = s.resolution;
  const double h = t / nzw;
  const int nx = at_least(static_cast<int>(std::lround(l / h)), 1);
  const int ny = at_least(static_cast<int>(std::lround(w / h)), 1);
  const std::vector<double> z = vertical_nodes(t, nzw, s.closed, s.freeboard);
  const int nz = static_cast<int>(z.size()) - 1;
  auto zz = [&](int j) { return z[static_cast<std::size_t>(j)]; };
  auto xx = [&](int i) { return -0.5 * l + l * i / nx; };
  auto yy = [&](int i) { return -0.5 * w + w * i / ny; };
  Builder b(l + w + t);
  const Vec3 interior(0, 0, 0.5 * (z.back() - t));
  b.patch(
      nx, nz, [&](int i, int j) { return Vec3(xx(i), -0.5 * w, zz(j)); }, interior, 0);
  b.patch(
      nx, nz, [&](int i, int j) { return Vec3(xx(i), 0.5 * w, zz(j)); }, interior, 0);
  b.patch(
      ny, nz, [&](int i, int j) { return Vec3(-0.5 * l, yy(i), zz(j)); }, interior, 0);
  b.patch(
      ny, nz, [&](int i, int j) { return Vec3(0.5 * l, yy(i), zz(j)); }, interior, 0);
  b.patch(
      nx, ny, [&](int i, int j) { return Vec3(xx(i), yy(j), -t); }, interior, 0);
  if (s.closed)
    b.patch(
        nx, ny, [&](int i, int j) { return Vec3(xx(i), yy(j), s.freeboard); }, interior, 0);
  return b.finish("box");
}

/// Panels across a ship hull's deck (and its transom).
int deck_columns(const HullSpec& s) {
  return at_least(static_cast<int>(std::lround(s.resolution * s.breadth / (2.0 * s.draft))), 1);
}

/// A ship-like hull symmetric about its centreline y = yc with half-breadth half_breadth(x, z)
/// (zero at the ends and at the keel): port and starboard sides, and a deck when closed.
void ship_sides(Builder& b, const HullSpec& s, double yc, int body,
                const std::function<double(double, double)>& half_breadth) {
  const double l = s.length, t = s.draft;
  const int nzw = s.resolution;
  const int nx = at_least(static_cast<int>(std::lround(l / (2.0 * t / nzw))), 2);
  const std::vector<double> z = vertical_nodes(t, nzw, s.closed, s.freeboard);
  const int nz = static_cast<int>(z.size()) - 1;
  auto xx = [&](int i) { return i == nx ? 0.5 * l : -0.5 * l + l * i / nx; };
  const Vec3 interior(0, yc, -0.5 * t);
  for (const double side : {1.0, -1.0})
    b.patch(
        nx, nz,
        [&](int i, int j) {
          const double x = xx(i), zj = z[static_cast<std::size_t>(j)];
          return Vec3(x, yc + side * half_breadth(x, zj), zj);
        },
        interior, body);
  if (s.closed) {
    const int ny = deck_columns(s);
    b.patch(
        nx, ny,
        [&](int i, int k) {
          const double x = xx(i);
          const double y = half_breadth(x, s.freeboard) * (2.0 * k / ny - 1.0);
          return Vec3(x, yc + y, s.freeboard);
        },
        interior, body);
  }
}

Mesh wigley(const HullSpec& s) {
  SEABEM_REQUIRE(!s.closed || s.freeboard < s.draft, "generate_hull: Wigley freeboard must be below the draft");
  Builder b(s.length + s.breadth + s.draft);
  ship_sides(b, s, 0.0, 0, [&](double x, double z) {
    const double xi = 2 * x / s.length, zeta = z / s.draft;
    return 0.5 * s.breadth * (1 - xi * xi) * (1 - zeta * zeta);
  });
  return b.finish("wigley");
}

constexpr double kMinExponent = 1.0, kMaxExponent = 50.0;

/// Newton's method on residual(p) = 0 for the two exponents p, with a forward-difference Jacobian
/// and steps kept inside [kMinExponent, kMaxExponent]; stops when each |residual| is below
/// 1e-13 x scale. Throws when it does not get there in 40 steps.
Eigen::Vector2d newton_2d(const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& residual, Eigen::Vector2d p,
                          const Eigen::Vector2d& scale) {
  for (int iter = 0; iter < 40; ++iter) {
    const Eigen::Vector2d r = residual(p);
    if ((r.array().abs() <= 1e-13 * scale.array()).all()) return p;
    Eigen::Matrix2d jac;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d q = p;
      q[k] += 1e-6 * p[k];
      jac.col(k) = (residual(q) - r) / (q[k] - p[k]);
    }
    const Eigen::Vector2d next = p - jac.fullPivLu().solve(r);
    SEABEM_REQUIRE(next.allFinite(), "generate_hull: the catamaran targets give a singular shape fit");
    p = next.cwiseMax(kMinExponent).cwiseMin(kMaxExponent);
  }
  throw Error(
      "seabem: generate_hull: the catamaran's volume and LCB targets cannot be met (the waterline exponents leave "
      "[1, 50] or do not converge); change the volume, the LCB or the transom");
}

/// The flat transom closing a ship hull's stern at x = -L/2 (its half-breadth there is nonzero).
void transom(Builder& b, const HullSpec& s, double yc, int body,
             const std::function<double(double, double)>& half_breadth) {
  const int nzw = s.resolution;
  const std::vector<double> z = vertical_nodes(s.draft, nzw, s.closed, s.freeboard);
  const int nz = static_cast<int>(z.size()) - 1;
  const int ny = deck_columns(s);  // as the deck, whose aft edge it meets
  const double x = -0.5 * s.length;
  b.patch(
      ny, nz,
      [&](int k, int j) {
        const double zj = z[static_cast<std::size_t>(j)];
        return Vec3(x, yc + half_breadth(x, zj) * (2.0 * k / ny - 1.0), zj);
      },
      Vec3(0, yc, -0.5 * s.draft), body);
}

Mesh catamaran_with(const HullSpec& s) {
  Builder b(s.length + s.separation + s.draft);
  auto half_breadth = [&](double x, double z) {
    const double xi = 2 * x / s.length;
    const double zeta = z < 0 ? -z / s.draft : 0.0;  // wall-sided above the waterline
    const double w = xi >= 0 ? 1 - std::pow(xi, s.bow_exponent) : 1 - (1 - s.transom) * std::pow(-xi, s.stern_exponent);
    return 0.5 * s.breadth * w * (1 - std::pow(zeta, 5.5));
  };
  for (int body = 0; body < 2; ++body) {
    const double yc = (body == 0 ? -0.5 : 0.5) * s.separation;
    ship_sides(b, s, yc, body, half_breadth);
    if (s.transom > 0) transom(b, s, yc, body, half_breadth);
  }
  return b.finish("catamaran");
}

/// Displaced volume and x of the centre of buoyancy of the panelled wetted part.
Eigen::Vector2d wetted_volume_and_lcb(const HullSpec& s) {
  const Mesh m = catamaran_with(s);
  const Hydrostatics h = compute_hydrostatics(s.closed ? split_at_waterline(m).mesh : m);
  return {h.volume, h.centre_of_buoyancy.x()};
}

/// Continuous-form exponents for the targets (the starting point of the panelled fit): with the
/// separable form, volume / (L b T (5.5/6.5)) = A_f + A_a (both demihulls) and LCB / (L/2) = (M_f + M_a) / (A_f + A_a),
/// A_f = p/(p+1), M_f = 1/2 - 1/(p+2) forward, A_a = 1 - (1-t)/(q+1), M_a = (1-t)/(q+2) - 1/2 aft.
Eigen::Vector2d analytic_exponents(const HullSpec& s) {
  const double t = s.transom;
  const double area = s.target_volume / (s.length * s.breadth * s.draft * (5.5 / 6.5));  // A_f + A_a
  const double moment = area * s.target_lcb / (0.5 * s.length);                          // M_f + M_a
  auto residual = [&](const Eigen::Vector2d& p) {
    const double af = p[0] / (p[0] + 1), aa = 1 - (1 - t) / (p[1] + 1);
    const double mf = 0.5 - 1 / (p[0] + 2), ma = (1 - t) / (p[1] + 2) - 0.5;
    return Eigen::Vector2d(af + aa - area, mf + ma - moment);
  };
  return newton_2d(residual, {4.0, 4.0}, Eigen::Vector2d(1, 1));
}
}  // namespace

HullSpec solve_catamaran_shape(const HullSpec& spec) {
  HullSpec s = spec;
  if (s.kind != HullKind::Catamaran || s.target_volume <= 0) return s;
  SEABEM_REQUIRE(s.transom >= 0 && s.transom < 1, "generate_hull: the transom fraction must be in [0, 1)");
  const Eigen::Vector2d target(s.target_volume, s.target_lcb);
  const Eigen::Vector2d scale(s.target_volume, s.length);
  auto residual = [&](const Eigen::Vector2d& p) {
    HullSpec trial = s;
    trial.bow_exponent = p[0];
    trial.stern_exponent = p[1];
    return Eigen::Vector2d(wetted_volume_and_lcb(trial) - target);
  };
  const Eigen::Vector2d p = newton_2d(residual, analytic_exponents(s), scale);
  s.bow_exponent = p[0];
  s.stern_exponent = p[1];
  s.target_volume = 0;
  return s;
}

HullSpec usv_catamaran_spec(int resolution) {
  HullSpec s;
  s.kind = HullKind::Catamaran;
  s.length = 11.91;
  s.breadth = 1.5;
  s.draft = 0.65;
  s.separation = 4.5;
  s.resolution = resolution;
  return s;
}

Mesh generate_hull(const HullSpec& s) {
  SEABEM_REQUIRE(s.resolution >= 1, "generate_hull: resolution must be >= 1");
  SEABEM_REQUIRE(s.radius > 0 && s.length > 0 && s.breadth > 0 && s.draft > 0,
                 "generate_hull: dimensions must be positive");
  SEABEM_REQUIRE(!s.closed || s.freeboard > 0, "generate_hull: a closed hull needs a positive freeboard");
  switch (s.kind) {
    case HullKind::Hemisphere:
      return hemisphere(s);
    case HullKind::Cylinder:
      return cylinder(s);
    case HullKind::Box:
      return box(s);
    case HullKind::Wigley:
      return wigley(s);
    case HullKind::Catamaran:
      SEABEM_REQUIRE(s.separation > s.breadth, "generate_hull: catamaran demihulls overlap");
      SEABEM_REQUIRE(s.transom >= 0 && s.transom < 1, "generate_hull: the transom fraction must be in [0, 1)");
      SEABEM_REQUIRE(s.bow_exponent >= kMinExponent && s.stern_exponent >= kMinExponent,
                     "generate_hull: the catamaran's waterline exponents must be >= 1");
      return catamaran_with(solve_catamaran_shape(s));
  }
  throw Error("seabem: generate_hull: unknown hull kind");
}

}  // namespace seabem
