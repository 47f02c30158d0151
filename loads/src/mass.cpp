// SPDX-License-Identifier: GPL-3.0-or-later
// Mass distributions for sectional loads: lumped items, strips along x, the default spread in
// proportion to the sectional area, their split at a cut, and the check against the rigid body.
// Model and formulas: docs/loads.md, "Mass distributions".
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "loads_detail.hpp"
#include "seabem/error.hpp"
#include "seabem/loads/loads.hpp"

namespace seabem::loads {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

/// Sums of mass, first moment and inertia tensor about the origin (parallel-axis form).
struct MassSum {
  double m = 0;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();
  void add(double mass, const Vec3& r, const Eigen::Matrix3d& own) {
    if (mass == 0) return;
    m += mass;
    first += mass * r;
    inertia_origin += own + mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  MassProperties properties() const {
    MassProperties p;
    p.mass = m;
    if (m == 0) return p;
    p.cog = first / m;
    const Vec3& g = p.cog;
    p.inertia = inertia_origin - m * (g.squaredNorm() * Eigen::Matrix3d::Identity() - g * g.transpose());
    return p;
  }
};

/// Adds the part [a, b] of a strip (uniform along x).
void add_strip_piece(MassSum& s, const MassStrip& st, double a, double b, double fraction = 1.0) {
  if (!(b > a)) return;
  const double l = b - a, m = fraction * st.mass_per_metre * l;
  Eigen::Matrix3d own = Eigen::Matrix3d::Zero();
  own(0, 0) = m * (st.k_y * st.k_y + st.k_z * st.k_z);
  own(1, 1) = m * (l * l / 12.0 + st.k_z * st.k_z);
  own(2, 2) = m * (l * l / 12.0 + st.k_y * st.k_y);
  s.add(m, Vec3(0.5 * (a + b), st.y, st.z), own);
}

/// Fraction of an item at coordinate c that lies on `side` of the plane at p (half on the plane).
double side_fraction(double c, double p, Side side) {
  if (c == p) return 0.5;
  const bool below = c < p;
  return (below == (side == Side::Negative)) ? 1.0 : 0.0;
}

}  // namespace

MassProperties mass_properties(const MassDistribution& mass) {
  MassSum s;
  for (const auto& l : mass.lumped) s.add(l.mass, l.position, l.inertia);
  for (const auto& st : mass.strips) add_strip_piece(s, st, st.x_begin, st.x_end);
  return s.properties();
}

MassProperties mass_properties(const MassDistribution& mass, const Cut& cut, Side side) {
  MassSum s;
  const double p = cut.position;
  if (cut.kind == Cut::Kind::Transverse) {
    for (const auto& l : mass.lumped) {
      const double f = side_fraction(l.position.x(), p, side);
      s.add(f * l.mass, l.position, f * l.inertia);
    }
    for (const auto& st : mass.strips) {
      if (side == Side::Negative)
        add_strip_piece(s, st, st.x_begin, std::min(st.x_end, p));
      else
        add_strip_piece(s, st, std::max(st.x_begin, p), st.x_end);
    }
  } else {
    for (const auto& l : mass.lumped) {
      const double f = side_fraction(l.position.y(), p, side);
      s.add(f * l.mass, l.position, f * l.inertia);
    }
    for (const auto& st : mass.strips) add_strip_piece(s, st, st.x_begin, st.x_end, side_fraction(st.y, p, side));
  }
  return s.properties();
}

Matrix6 mass_matrix(const MassDistribution& mass, const Vec3& reference_point) {
  const MassProperties p = mass_properties(mass);
  return solver::rigid_body_mass_matrix(p.mass, p.cog, p.inertia, reference_point);
}

MassDistribution mass_from_table(std::span<const double> stations, std::span<const double> mass_per_metre,
                                 std::span<const double> y, std::span<const double> z, std::span<const double> k_y,
                                 std::span<const double> k_z) {
  const std::size_t n = mass_per_metre.size();
  SEABEM_REQUIRE(n >= 1 && stations.size() == n + 1, "mass_from_table: need n + 1 stations for n intervals");
  SEABEM_REQUIRE(y.size() == n && z.size() == n, "mass_from_table: y and z need one value per interval");
  SEABEM_REQUIRE(k_y.empty() || k_y.size() == n, "mass_from_table: k_y needs one value per interval");
  SEABEM_REQUIRE(k_z.empty() || k_z.size() == n, "mass_from_table: k_z needs one value per interval");
  MassDistribution d;
  for (std::size_t i = 0; i < n; ++i) {
    SEABEM_REQUIRE(stations[i + 1] > stations[i], "mass_from_table: stations must increase");
    MassStrip s;
    s.x_begin = stations[i];
    s.x_end = stations[i + 1];
    s.mass_per_metre = mass_per_metre[i];
    s.y = y[i];
    s.z = z[i];
    s.k_y = k_y.empty() ? 0.0 : k_y[i];
    s.k_z = k_z.empty() ? 0.0 : k_z[i];
    d.strips.push_back(s);
  }
  return d;
}

MassDistribution mass_from_sectional_area(const Mesh& hull, const MassProperties& body, int strips,
                                          const std::vector<int>& panels_in) {
  SEABEM_REQUIRE(strips >= 1, "mass_from_sectional_area: need at least one strip");
  SEABEM_REQUIRE(body.mass > 0, "mass_from_sectional_area: the body mass must be positive");
  const std::vector<int> panels = detail::panel_list(hull, panels_in);
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo;
  for (int f : panels)
    for (int k = 0; k < hull.vertex_count(f); ++k) {
      xlo = std::min(xlo, hull.vertex(f, k).x());
      xhi = std::max(xhi, hull.vertex(f, k).x());
    }
  SEABEM_REQUIRE(xhi > xlo, "mass_from_sectional_area: the hull has no length");

  // Does the hull cross the centreplane? Its longitudinal section area at y = 0 is
  // -int_{y<0} n_y dS (divergence theorem on the starboard part, closed by the plane y = 0).
  double centre_area = 0, lateral = 0;
  const detail::Clip starboard{1, 0.0, true};
  for (int f : panels) {
    detail::for_each_piece(hull, f, std::span(&starboard, 1), [&](const Vec3& n, const Polygon& poly) {
      centre_area -= n.y() * detail::moments(poly, n, Vec3::Zero()).area;
    });
    lateral += std::abs(hull.normals(f, 1)) * hull.areas(f);
  }
  const bool split_sides = std::abs(centre_area) <= 1e-9 * std::max(lateral, 1e-300);

  // Slice volumes V = int z n_z dS and y moments int y dV = int (y^2/2) n_y dS over the hull pieces
  // (the slice planes, the waterplane and the centreplane add nothing to either: docs/loads.md).
  struct Slice {
    double a, b, volume = 0, ymom = 0;
  };
  std::vector<Slice> slices;
  const double dx = (xhi - xlo) / strips;
  for (int i = 0; i < strips; ++i)
    for (int side = 0; side < (split_sides ? 2 : 1); ++side) {
      Slice s{xlo + i * dx, i + 1 == strips ? xhi : xlo + (i + 1) * dx};
      std::vector<detail::Clip> clips{{0, s.a, false}, {0, s.b, true}};
      if (split_sides) clips.push_back({1, 0.0, side == 0});
      for (int f : panels) {
        detail::for_each_piece(hull, f, clips, [&](const Vec3& n, const Polygon& poly) {
          const detail::PieceMoments pm = detail::moments(poly, n, Vec3::Zero());
          s.volume += n.z() * pm.first.z();
          s.ymom += 0.5 * n.y() * pm.second(1, 1);
        });
      }
      slices.push_back(s);
    }
  double volume = 0;
  for (const auto& s : slices) volume += std::max(s.volume, 0.0);
  SEABEM_REQUIRE(volume > 0, "mass_from_sectional_area: the hull displaces no volume (normals into the fluid?)");

  // Weights in proportion to the slice volume, tilted linearly along x, w = V_s (1 + alpha (x_s - x_m)),
  // so that the distribution's CoG x equals the body's: the volume centroid x_m plus alpha times the
  // volume-weighted variance of x (the total is unchanged since sum V_s (x_s - x_m) = 0). The tilt is
  // limited so that every weight stays >= 5 % of its slice volume (a warning says so).
  double xm = 0, var = 0;
  for (const auto& s : slices)
    if (s.volume > 0) xm += s.volume * 0.5 * (s.a + s.b) / volume;
  for (const auto& s : slices)
    if (s.volume > 0) var += s.volume * std::pow(0.5 * (s.a + s.b) - xm, 2) / volume;
  double alpha = var > 0 ? (body.cog.x() - xm) / var : 0.0;
  double alpha_max = std::numeric_limits<double>::infinity();
  for (const auto& s : slices) {
    const double dxs = 0.5 * (s.a + s.b) - xm;
    if (s.volume > 0 && std::abs(dxs) > 0) alpha_max = std::min(alpha_max, 0.95 / std::abs(dxs));
  }
  MassDistribution d;
  if (std::abs(alpha) > alpha_max) {
    d.warnings.push_back("mass_from_sectional_area: the CoG x " + num(body.cog.x()) +
                         " m is too far from the centre of volume " + num(xm) +
                         " m for a sectional-area spread; the distribution's CoG is moved only part of the way");
    alpha = std::copysign(alpha_max, alpha);
  }
  for (const auto& s : slices) {
    if (!(s.volume > 1e-12 * volume)) continue;
    MassStrip st;
    st.x_begin = s.a;
    st.x_end = s.b;
    const double w = s.volume * (1.0 + alpha * (0.5 * (s.a + s.b) - xm));
    st.mass_per_metre = body.mass * w / volume / (s.b - s.a);
    st.y = s.ymom / s.volume;
    st.z = body.cog.z();
    d.strips.push_back(st);
  }
  // Radii of gyration matching Iyy (k_z) and Ixx (k_y), about the distribution's own CoG.
  const MassProperties p0 = mass_properties(d);
  const double m = p0.mass;
  double kz2 = (body.inertia(1, 1) - p0.inertia(1, 1)) / m;
  if (kz2 < 0) {
    d.warnings.push_back("mass_from_sectional_area: the sectional-area spread alone gives a pitch inertia " +
                         num(p0.inertia(1, 1)) + " kg m^2 above the body's " + num(body.inertia(1, 1)) +
                         " kg m^2; k_z set to 0");
    kz2 = 0;
  }
  double ky2 = (body.inertia(0, 0) - p0.inertia(0, 0)) / m - kz2;
  if (ky2 < 0 && split_sides) {
    // Two hulls apart (a catamaran): the strips at the demihulls' y alone give more roll inertia
    // than the body has, because part of the real mass (cross-deck, equipment) lies between the
    // hulls. Move the fraction f of every slice's mass to a strip on y = 0 (same x, same z), with f
    // chosen so that the roll inertia about the CoG matches: (1 - f) sum m_i (y_i - y_G)^2 + m k_z^2
    // = Ixx. Each slice keeps its mass (so the x distribution, Iyy and the CoG x are unchanged).
    double yy = 0;
    for (const auto& st : d.strips)
      yy += st.mass_per_metre * (st.x_end - st.x_begin) * (st.y - p0.cog.y()) * (st.y - p0.cog.y());
    const double target = body.inertia(0, 0) - m * kz2;
    const double f = yy > 0 ? std::clamp(1.0 - target / yy, 0.0, 1.0) : 0.0;
    std::vector<MassStrip> centre;
    for (auto& st : d.strips) {
      MassStrip c = st;
      c.mass_per_metre = f * st.mass_per_metre;
      c.y = 0.0;
      st.mass_per_metre *= 1.0 - f;
      centre.push_back(c);
    }
    d.strips.insert(d.strips.end(), centre.begin(), centre.end());
    d.warnings.push_back(
        "mass_from_sectional_area: " + num(100 * f) +
        " % of the mass placed on the centreplane y = 0 (between the hulls) to match the roll inertia " +
        num(body.inertia(0, 0)) + " kg m^2; give PMAS/MDIS items for the real distribution");
    ky2 = f < 1.0 ? 0.0 : (body.inertia(0, 0) - mass_properties(d).inertia(0, 0)) / m - kz2;
  }
  if (ky2 < 0) {
    d.warnings.push_back("mass_from_sectional_area: the roll inertia " + num(body.inertia(0, 0)) +
                         " kg m^2 is below what the strip positions and k_z give; k_y set to 0");
    ky2 = 0;
  }
  for (auto& st : d.strips) {
    st.k_z = std::sqrt(kz2);
    st.k_y = std::sqrt(ky2);
  }
  return d;
}

MassCheck check_mass(const MassDistribution& mass, const MassProperties& body, double tolerance, double length) {
  SEABEM_REQUIRE(body.mass > 0, "check_mass: the body mass must be positive");
  const MassProperties d = mass_properties(mass);
  MassCheck c;
  if (length <= 0) length = std::sqrt(std::max(body.inertia.trace() / (2 * body.mass), 1e-300));
  c.mass_error = std::abs(d.mass - body.mass) / body.mass;
  c.cog_error = (d.cog - body.cog).norm() / length;
  const double in = body.inertia.norm();
  c.inertia_error = in > 0 ? (d.inertia - body.inertia).norm() / in : (d.inertia.norm() > 0 ? 1.0 : 0.0);
  if (c.mass_error > tolerance)
    c.warnings.push_back("mass distribution: total mass " + num(d.mass) + " kg differs from the body's " +
                         num(body.mass) + " kg by " + num(100 * c.mass_error) + " %");
  if (c.cog_error > tolerance)
    c.warnings.push_back("mass distribution: CoG (" + num(d.cog.x()) + ", " + num(d.cog.y()) + ", " + num(d.cog.z()) +
                         ") m differs from the body's (" + num(body.cog.x()) + ", " + num(body.cog.y()) + ", " +
                         num(body.cog.z()) + ") m by " + num(100 * c.cog_error) + " % of " + num(length) + " m");
  if (c.inertia_error > tolerance)
    c.warnings.push_back("mass distribution: inertia tensor differs from the body's by " + num(100 * c.inertia_error) +
                         " % (Frobenius norm; diagonal " + num(d.inertia(0, 0)) + ", " + num(d.inertia(1, 1)) + ", " +
                         num(d.inertia(2, 2)) + " vs " + num(body.inertia(0, 0)) + ", " + num(body.inertia(1, 1)) +
                         ", " + num(body.inertia(2, 2)) + " kg m^2)");
  return c;
}

}  // namespace seabem::loads
