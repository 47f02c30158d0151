// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/strip/hull.hpp"

#include <cmath>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/sections.hpp"

namespace seabem::strip {

Section section_of(const Mesh& mesh, double x) { return Section{cut_at_x(mesh, x)}; }

SectionProperties properties(const Section& s) {
  SectionProperties p;
  for (const auto& c : s.contours) {
    // The contour closed along z = 0 (its ends are on the waterline): area and first moments by
    // the shoelace formulas, taken positive for the region below the waterline.
    double area = 0, ym = 0, zm = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec2& a = c[k];
      const Vec2& b = c[(k + 1) % c.size()];
      const double cross = a.x() * b.y() - b.x() * a.y();
      area += cross / 2, ym += cross * (a.x() + b.x()) / 6, zm += cross * (a.y() + b.y()) / 6;
    }
    const double sign = area < 0 ? -1 : 1;
    p.area += sign * area, p.y_moment += sign * ym, p.z_moment += sign * zm;
    const double y0 = std::min(c.front().x(), c.back().x()), y1 = std::max(c.front().x(), c.back().x());
    p.breadth += y1 - y0;
    p.waterline_y += (y1 * y1 - y0 * y0) / 2;
    p.waterline_y2 += (y1 * y1 * y1 - y0 * y0 * y0) / 3;
  }
  return p;
}

StripHydrostatics strip_hydrostatics(const Mesh& mesh, const Eigen::Vector3d& cog, double rho, double g) {
  const std::vector<double> stations = section_stations(mesh);
  SEABEM_REQUIRE(stations.size() >= 2, "strip hydrostatics: the mesh has no length");
  // int over x of: S, S y_c, S z_c, b, x b, x^2 b, int y, x int y, int y^2
  Eigen::Matrix<double, 9, 1> sum = Eigen::Matrix<double, 9, 1>::Zero();
  for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
    const GaussRule rule = gauss_legendre(2, stations[k], stations[k + 1]);
    for (std::size_t q = 0; q < rule.x.size(); ++q) {
      const double x = rule.x[q];
      const SectionProperties p = properties(section_of(mesh, x));
      Eigen::Matrix<double, 9, 1> f;
      f << p.area, p.y_moment, p.z_moment, p.breadth, x * p.breadth, x * x * p.breadth, p.waterline_y,
          x * p.waterline_y, p.waterline_y2;
      sum += rule.w[q] * f;
    }
  }
  // The x moment of the volume, int x S dx: S is quadratic between stations, so x S is cubic.
  double xs = 0;
  for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
    const GaussRule rule = gauss_legendre(2, stations[k], stations[k + 1]);
    for (std::size_t q = 0; q < rule.x.size(); ++q)
      xs += rule.w[q] * rule.x[q] * properties(section_of(mesh, rule.x[q])).area;
  }
  StripHydrostatics h;
  const double v = sum(0);
  h.volume = v;
  h.centre_of_buoyancy = Eigen::Vector3d(xs / v, sum(1) / v, sum(2) / v);
  const double rg = rho * g, mg = rho * v * g;
  const Eigen::Vector3d& b = h.centre_of_buoyancy;
  auto& c = h.stiffness;
  c(2, 2) = rg * sum(3);
  c(2, 3) = c(3, 2) = rg * sum(6);
  c(2, 4) = c(4, 2) = -rg * sum(4);
  c(3, 3) = rg * (sum(8) + v * b.z()) - mg * cog.z();
  c(4, 4) = rg * (sum(5) + v * b.z()) - mg * cog.z();
  c(3, 4) = c(4, 3) = -rg * sum(7);
  c(3, 5) = -rg * v * b.x() + mg * cog.x();
  c(4, 5) = -rg * v * b.y() + mg * cog.y();
  return h;
}

}  // namespace seabem::strip
