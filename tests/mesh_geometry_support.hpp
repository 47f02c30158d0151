// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared helpers of the mesh geometry tests: hull specs, the analytic hydrostatics table
// (shared/reference/analytic/hydrostatics_analytic.csv) and the Wigley wetted-area quadrature.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "test_support.hpp"

namespace seabem::geometry_test {

using std::numbers::pi;
inline constexpr double rho = 1025.0, grav = 9.81;

inline HullSpec spec(HullKind kind, int resolution, bool closed = false) {
  HullSpec s;
  s.kind = kind;
  s.resolution = resolution;
  s.closed = closed;
  return s;
}

inline HullSpec box_spec(double l, double b, double t, int res, bool closed = false) {
  HullSpec s = spec(HullKind::Box, res, closed);
  s.length = l, s.breadth = b, s.draft = t;
  return s;
}

inline HullSpec cylinder_spec(double r, double t, int res, bool closed = false) {
  HullSpec s = spec(HullKind::Cylinder, res, closed);
  s.radius = r, s.draft = t;
  return s;
}

inline HullSpec wigley_spec(int res, bool closed = false) {
  HullSpec s = spec(HullKind::Wigley, res, closed);
  s.length = 3.0, s.breadth = 0.3, s.draft = 0.1875, s.freeboard = 0.1;
  return s;
}

inline HullSpec catamaran_spec(int res, bool closed = false) {
  HullSpec s = usv_catamaran_spec(res);
  s.closed = closed, s.freeboard = 0.6;
  return s;
}

/// Free floating: m = rho V, CoG at z_g (x_g = y_g = 0), moments about the origin.
inline HydroInput floating(const Mesh& m, double z_g) {
  HydroInput in;
  in.rho = rho, in.g = grav;
  in.cog = Vec3(0, 0, z_g);
  in.mass = 0.0;  // rho V
  return in;
}

struct AnalyticRow {
  double v, aw, z_b, i_t, i_l, z_g, k33, k44, k55;
};

inline AnalyticRow analytic_row(const std::string& body, const std::string& params) {
  const auto t = test::read_csv(test::shared_dir() / "reference/analytic/hydrostatics_analytic.csv");
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.text(r, "body") == body && t.text(r, "params") == params)
      return {t.number(r, "V"),
              t.number(r, "Aw"),
              t.number(r, "z_b"),
              t.number(r, "I_T"),
              t.number(r, "I_L"),
              t.number(r, "z_g"),
              t.number(r, "K33_over_rhog"),
              t.number(r, "K44_over_rhog"),
              t.number(r, "K55_over_rhog")};
  throw std::runtime_error("no row " + body + " " + params);
}

inline constexpr const char* kAnalytic = "reference/analytic/hydrostatics_analytic.csv";

/// Relative errors of V, Aw, z_B of a generated body against the CSV row.
struct Errors {
  double v, aw, zb;
};

inline Errors errors_of(const Mesh& m, const AnalyticRow& a) {
  const Hydrostatics h = compute_hydrostatics(m, floating(m, a.z_g));
  return {std::abs(h.volume / a.v - 1), std::abs(h.waterplane_area / a.aw - 1),
          std::abs(h.centre_of_buoyancy.z() / a.z_b - 1)};
}

/// Wetted area of the Wigley hull y = (B/2)(1 - xi^2)(1 - zeta^2), both sides, by 64 x 64 Gauss-Legendre
/// quadrature of the exact surface element sqrt(1 + y_x^2 + y_z^2) over x in [-L/2, L/2], z in [-T, 0].
inline double wigley_wetted_area(double l, double b, double t) {
  const int n = 64;
  const GaussRule g = gauss_legendre(n);
  const std::vector<double>&x = g.x, &w = g.w;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double xx = 0.5 * l * x[static_cast<std::size_t>(i)], zz = -0.5 * t * (1 + x[static_cast<std::size_t>(j)]);
      const double xi = 2 * xx / l, ze = zz / t;
      const double yx = 0.5 * b * (-2 * xi * 2 / l) * (1 - ze * ze), yz = 0.5 * b * (1 - xi * xi) * (-2 * ze / t);
      sum += w[static_cast<std::size_t>(i)] * w[static_cast<std::size_t>(j)] * std::sqrt(1 + yx * yx + yz * yz);
    }
  return 2 * sum * (0.5 * l) * (0.5 * t);
}

}  // namespace seabem::geometry_test
