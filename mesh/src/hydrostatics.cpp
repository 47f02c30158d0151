// SPDX-License-Identifier: GPL-3.0-or-later
// Hydrostatics of the wetted surface: volume (three divergence forms), centre of buoyancy,
// waterplane properties, metacentric radii and heights, the 6x6 restoring matrix (WAMIT form).
// References: Newman (1977) "Marine Hydrodynamics" sec. 6.16; WAMIT User Manual (v7) sec. 3.1,
// hydrostatic coefficients C(3,3)..C(5,6).
#include "seabem/mesh/hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "geometry_detail.hpp"
#include "seabem/error.hpp"

namespace seabem {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

/// Surface integrals over the triangulated panels, each exact for the polyhedral surface
/// (linear and quadratic integrands by the three-edge-midpoint rule, exact for quadratics).
struct Moments {
  double area = 0;
  Vec3 volume = Vec3::Zero();       // int x n_x, int y n_y, int z n_z
  Vec3 half_square = Vec3::Zero();  // int x^2/2 n_x, int y^2/2 n_y, int z^2/2 n_z  (= V x_B, V y_B, V z_B)
  // Waterplane integrals -int f n_z dS for f = 1, x, y, x^2, y^2, x y.
  double aw = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
};

void add_triangle(Moments& s, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 sv = 0.5 * (b - a).cross(c - a);  // vector area, along the outward normal
  s.area += sv.norm();
  const Vec3 g = (a + b + c) / 3.0;
  const Vec3 mid[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
  for (int d = 0; d < 3; ++d) {
    s.volume[d] += g[d] * sv[d];
    double q = 0;
    for (const Vec3& m : mid) q += m[d] * m[d];
    s.half_square[d] += 0.5 * q / 3.0 * sv[d];
  }
  double qxx = 0, qyy = 0, qxy = 0;
  for (const Vec3& m : mid) qxx += m.x() * m.x(), qyy += m.y() * m.y(), qxy += m.x() * m.y();
  const double nz = sv.z();
  s.aw -= nz;
  s.sx -= g.x() * nz;
  s.sy -= g.y() * nz;
  s.sxx -= qxx / 3.0 * nz;
  s.syy -= qyy / 3.0 * nz;
  s.sxy -= qxy / 3.0 * nz;
}

}  // namespace

Hydrostatics compute_hydrostatics(const Mesh& input_mesh, const HydroInput& in) {
  const bool half = input_mesh.symmetry.xz || input_mesh.symmetry.yz;
  const Mesh mesh = half ? expand_symmetry(input_mesh) : input_mesh;
  Hydrostatics h;
  const double tol = 1e-9 * detail::bounding_diagonal(mesh.vertices);

  Moments s;
  int wetted = 0, above = 0;
  double zmin = std::numeric_limits<double>::infinity();
  double xlo = zmin, xhi = -zmin, ylo = zmin, yhi = -zmin;
  for (int i = 0; i < mesh.panel_count(); ++i) {
    if (mesh.zones[static_cast<std::size_t>(i)] != Zone::Diffracting) continue;
    ++wetted;
    bool is_above = false;
    for (int k = 0; k < mesh.vertex_count(i); ++k) {
      const Vec3 p = mesh.vertex(i, k);
      zmin = std::min(zmin, p.z());
      is_above |= p.z() > tol;
      if (std::abs(p.z()) <= tol) {
        xlo = std::min(xlo, p.x()), xhi = std::max(xhi, p.x());
        ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y());
      }
    }
    above += is_above;
    detail::for_each_triangle(mesh, i, [&](const Vec3& a, const Vec3& b, const Vec3& c) { add_triangle(s, a, b, c); });
  }
  SEABEM_REQUIRE(wetted > 0, "compute_hydrostatics: the mesh has no diffracting (wetted) panels");
  const double v = s.volume.mean();
  SEABEM_REQUIRE(v > 0, "compute_hydrostatics: displaced volume " + num(v) +
                            " m^3 is not positive (normals must point out of the body into the fluid)");
  h.volumes = s.volume;
  h.volume = v;
  h.volume_spread = (s.volume.maxCoeff() - s.volume.minCoeff()) / v;
  h.centre_of_buoyancy = s.half_square / v;
  h.wetted_area = s.area;
  h.waterplane_area = s.aw;
  h.draft = -zmin;
  if (xhi >= xlo) h.waterline_length = xhi - xlo, h.waterline_breadth = yhi - ylo;
  if (s.aw > 0) {
    h.centre_of_flotation = Vec3(s.sx / s.aw, s.sy / s.aw, 0.0);
    h.i_longitudinal = s.sxx - s.aw * h.centre_of_flotation.x() * h.centre_of_flotation.x();
    h.i_transverse = s.syy - s.aw * h.centre_of_flotation.y() * h.centre_of_flotation.y();
  }
  h.bm_transverse = h.i_transverse / v;
  h.bm_longitudinal = h.i_longitudinal / v;
  h.mass = in.mass > 0 ? in.mass : in.rho * v;
  const Vec3& b = h.centre_of_buoyancy;
  const Vec3& g = in.cog;
  h.gm_transverse = b.z() + h.bm_transverse - g.z();
  h.gm_longitudinal = b.z() + h.bm_longitudinal - g.z();

  // Restoring matrix about the reference point r: waterplane integrals and centres measured from r.
  const Vec3& r = in.reference_point;
  const double rg = in.rho * in.g, mg = h.mass * in.g;
  const double ax = s.sx - r.x() * s.aw, ay = s.sy - r.y() * s.aw;                // int x' dA, int y' dA
  const double axx = s.sxx - 2 * r.x() * s.sx + r.x() * r.x() * s.aw;             // int x'^2 dA
  const double ayy = s.syy - 2 * r.y() * s.sy + r.y() * r.y() * s.aw;             // int y'^2 dA
  const double axy = s.sxy - r.x() * s.sy - r.y() * s.sx + r.x() * r.y() * s.aw;  // int x'y' dA
  auto& c = h.stiffness;
  c(2, 2) = rg * s.aw;
  c(2, 3) = c(3, 2) = rg * ay;
  c(2, 4) = c(4, 2) = -rg * ax;
  c(3, 3) = rg * (ayy + v * (b.z() - r.z())) - mg * (g.z() - r.z());
  c(4, 4) = rg * (axx + v * (b.z() - r.z())) - mg * (g.z() - r.z());
  c(3, 4) = c(4, 3) = -rg * axy;
  c(3, 5) = -rg * v * (b.x() - r.x()) + mg * (g.x() - r.x());
  c(4, 5) = -rg * v * (b.y() - r.y()) + mg * (g.y() - r.y());

  if (above > 0)
    h.warnings.push_back(std::to_string(above) + " diffracting panels reach above z = 0 (split the mesh first)");
  if (h.volume_spread > 1e-6)
    h.warnings.push_back(
        "the three volume forms differ by " + num(100 * h.volume_spread) +
        " %: the wetted surface is not closed by the waterplane z = 0 (holes, or waterline off z = 0)");
  const double buoyancy = in.rho * v;
  if (std::abs(h.mass - buoyancy) > in.tolerance * buoyancy)
    h.warnings.push_back("mass " + num(h.mass) + " kg and displaced mass rho V = " + num(buoyancy) + " kg differ by " +
                         num(100 * (h.mass - buoyancy) / buoyancy) + " %");
  const double lscale = h.waterline_length > 0 ? h.waterline_length : std::cbrt(v);
  if (std::abs(g.x() - b.x()) > in.tolerance * lscale)
    h.warnings.push_back("LCG " + num(g.x()) + " m and LCB " + num(b.x()) + " m differ by more than " +
                         num(100 * in.tolerance) + " % of the waterline length " + num(lscale) + " m");
  return h;
}

}  // namespace seabem
