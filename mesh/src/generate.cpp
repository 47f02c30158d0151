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
    const int ny = at_least(static_cast<int>(std::lround(nzw * s.breadth / (2.0 * t))), 1);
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

Mesh catamaran(const HullSpec& s) {
  Builder b(s.length + s.separation + s.draft);
  auto half_breadth = [&](double x, double z) {
    const double xi = 2 * x / s.length;
    const double zeta = z < 0 ? -z / s.draft : 0.0;  // wall-sided above the waterline
    return 0.5 * s.breadth * (1 - std::pow(xi, 4)) * (1 - std::pow(zeta, 5.5));
  };
  ship_sides(b, s, -0.5 * s.separation, 0, half_breadth);
  ship_sides(b, s, 0.5 * s.separation, 1, half_breadth);
  return b.finish("catamaran");
}

}  // namespace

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
      return catamaran(s);
  }
  throw Error("seabem: generate_hull: unknown hull kind");
}

}  // namespace seabem
