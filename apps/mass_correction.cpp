// SPDX-License-Identifier: GPL-3.0-or-later
#include "mass_correction.hpp"

#include <fmt/format.h>

#include <cmath>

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
  c.summary = fmt::format(
      "masses x {:.6g}, shifted by ({:.4g}, {:.4g}, {:.4g}) m, distances from the CoG scaled by ({:.4g}, {:.4g}, "
      "{:.4g}) along x, y, z{}",
      c.mass_scale, c.shift.x(), c.shift.y(), c.shift.z(), c.axis_scale.x(), c.axis_scale.y(), c.axis_scale.z(), notes);
  return c;
}

}  // namespace seabem::app
