// SPDX-License-Identifier: GPL-3.0-or-later
#include "mass_correction.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "seabem/error.hpp"

namespace seabem::app {
namespace {

/// Second moments of mass about the CoG, S = tr(I)/2 1 - I (S_aa = int (x_a - g_a)^2 dm).
Eigen::Matrix3d second_moments(const Eigen::Matrix3d& inertia) {
  return 0.5 * inertia.trace() * Eigen::Matrix3d::Identity() - inertia;
}
Eigen::Matrix3d inertia_of(const Eigen::Matrix3d& s) { return s.trace() * Eigen::Matrix3d::Identity() - s; }

void scale_and_shift(loads::MassDistribution& d, double f, const Eigen::Vector3d& t) {
  for (auto& l : d.lumped) {
    l.mass *= f;
    l.inertia *= f;
    l.position += t;
  }
  for (auto& s : d.strips) {
    s.mass_per_metre *= f;
    s.x_begin += t.x();
    s.x_end += t.x();
    s.y += t.y();
    s.z += t.z();
  }
}

/// x -> g + D (x - g), D = diag(s): the mass density pushed forward by the map.
void stretch(loads::MassDistribution& d, const Eigen::Vector3d& g, const Eigen::Vector3d& s) {
  const Eigen::Matrix3d D = s.asDiagonal();
  for (auto& l : d.lumped) {
    l.position = g + D * (l.position - g);
    l.inertia = inertia_of(D * second_moments(l.inertia) * D);
  }
  for (auto& st : d.strips) {
    st.x_begin = g.x() + s.x() * (st.x_begin - g.x());
    st.x_end = g.x() + s.x() * (st.x_end - g.x());
    st.mass_per_metre /= s.x();
    st.y = g.y() + s.y() * (st.y - g.y());
    st.z = g.z() + s.z() * (st.z - g.z());
    st.k_y *= s.y();
    st.k_z *= s.z();
  }
}

/// Gives axis a (no spread in the distribution) the second moment `target` (kg m^2): as the
/// strips' section radius for y and z, else as the lumped items' own inertia.
void add_spread(loads::MassDistribution& d, int a, double target, double mass) {
  double strip_mass = 0;
  for (const auto& st : d.strips) strip_mass += st.mass_per_metre * (st.x_end - st.x_begin);
  if (a > 0 && strip_mass > 0.5 * mass) {
    for (auto& st : d.strips) (a == 1 ? st.k_y : st.k_z) = std::sqrt(target / strip_mass);
    return;
  }
  for (auto& l : d.lumped) {
    Eigen::Matrix3d s = second_moments(l.inertia);
    s(a, a) += target * l.mass / mass;
    l.inertia = inertia_of(s);
  }
}

/// The coordinate `axis` of an item's CoG (strip: its section CoG; x of a strip is its middle).
double strip_coordinate(const loads::MassStrip& st, int axis) {
  return axis == 0 ? 0.5 * (st.x_begin + st.x_end) : axis == 1 ? st.y : st.z;
}

/// Shear x_to -> x_to + c (x_from - g_from) (to < from: x by y or z, y by z; strips stay along x)
/// with c such that the product second moment S(to, from) of the item positions reaches `want`.
/// Own inertias (lumped items, strip sections) are kept; what they add is in `have`.
double shear_to(loads::MassDistribution& d, const Eigen::Vector3d& g, int to, int from, double want, double have) {
  double spread = 0;  // d S(to, from) / d c = sum m (x_from - g_from)^2 over the item positions
  for (const auto& l : d.lumped) spread += l.mass * std::pow(l.position(from) - g(from), 2);
  for (const auto& st : d.strips)
    spread += st.mass_per_metre * (st.x_end - st.x_begin) * std::pow(strip_coordinate(st, from) - g(from), 2);
  if (!(spread > 0)) return 0.0;
  const double c = (want - have) / spread;
  for (auto& l : d.lumped) l.position(to) += c * (l.position(from) - g(from));
  for (auto& st : d.strips) {
    const double shift = c * (strip_coordinate(st, from) - g(from));
    if (to == 0) {
      st.x_begin += shift;
      st.x_end += shift;
    } else {
      st.y += shift;
    }
  }
  return c;
}

/// Matches the products of the second moments (Sxy, Sxz, Syz) by shears, then the diagonal again by
/// the axis stretch, until the whole tensor agrees to 1e-14 of its trace (each pass changes the other
/// entries by the square of the products, so a few passes do). Returns the largest shear (m/m).
double match_products(loads::MassDistribution& d, const loads::MassProperties& target, Eigen::Vector3d& axis_scale) {
  const Eigen::Matrix3d want = second_moments(target.inertia);
  const double tolerance = 1e-14 * std::max(want.trace(), 1e-300);
  double largest = 0;
  for (int pass = 0; pass < 50; ++pass) {
    Eigen::Matrix3d have = second_moments(loads::mass_properties(d).inertia);
    if ((have - want).cwiseAbs().maxCoeff() <= tolerance) break;
    for (const auto& [to, from] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
      largest = std::max(largest, std::abs(shear_to(d, target.cog, to, from, want(to, from), have(to, from))));
      have = second_moments(loads::mass_properties(d).inertia);
    }
    Eigen::Vector3d s = Eigen::Vector3d::Ones();
    for (int a = 0; a < 3; ++a)
      if (want(a, a) >= 0 && have(a, a) > 0) s(a) = std::sqrt(want(a, a) / have(a, a));
    stretch(d, target.cog, s);
    axis_scale = axis_scale.cwiseProduct(s);
  }
  return largest;
}

}  // namespace

CorrectedMass correct_mass_distribution(const loads::MassDistribution& dist, const loads::MassProperties& target) {
  const loads::MassProperties p = loads::mass_properties(dist);
  SEABEM_REQUIRE(p.mass > 0, "the mass distribution of the loads has no mass");
  CorrectedMass c;
  c.distribution = dist;
  c.mass_scale = target.mass / p.mass;
  c.shift = target.cog - p.cog;
  scale_and_shift(c.distribution, c.mass_scale, c.shift);
  const Eigen::Matrix3d have = second_moments(loads::mass_properties(c.distribution).inertia);
  const Eigen::Matrix3d want = second_moments(target.inertia);
  const double scale = std::max(want.trace(), 1e-300);
  std::string notes;
  for (int a = 0; a < 3; ++a) {
    if (want(a, a) < 0) {
      notes += fmt::format("; the deck's inertia has no real second moment along {} (Iaa > Ibb + Icc)", "xyz"[a]);
    } else if (have(a, a) > 1e-12 * scale) {
      c.axis_scale(a) = std::sqrt(want(a, a) / have(a, a));
    } else {
      add_spread(c.distribution, a, want(a, a), target.mass);
    }
  }
  stretch(c.distribution, target.cog, c.axis_scale);
  const double shear = match_products(c.distribution, target, c.axis_scale);
  if (shear > 0) notes += fmt::format("; products of inertia matched by shears (largest {:.3g} m/m)", shear);
  c.summary = fmt::format(
      "masses x {:.6g}, shifted by ({:.4g}, {:.4g}, {:.4g}) m, distances from the CoG scaled by ({:.4g}, {:.4g}, "
      "{:.4g}) along x, y, z{}",
      c.mass_scale, c.shift.x(), c.shift.y(), c.shift.z(), c.axis_scale.x(), c.axis_scale.y(), c.axis_scale.z(), notes);
  return c;
}

}  // namespace seabem::app
