// SPDX-License-Identifier: GPL-3.0-or-later
// The close-fit source method for a 2-D section (section.hpp).
#include "seabem/strip/section.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/error.hpp"

namespace seabem::strip {
namespace {

constexpr double kPi = std::numbers::pi;

/// A straight segment: ends, midpoint, length, unit tangent and unit normal into the fluid.
struct Segment {
  Vec2 a, b, mid, tangent, normal;
  double length = 0;
};

/// The segments of the contours, normals out of the region each contour closes with the waterline.
std::vector<Segment> segments_of(const Section& s) {
  std::vector<Segment> out;
  for (const auto& c : s.contours) {
    SEABEM_REQUIRE(c.size() >= 2, "section: a contour needs at least two points");
    const double area = contour_area(c);
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      Segment g;
      g.a = c[k], g.b = c[k + 1], g.mid = 0.5 * (g.a + g.b), g.length = (g.b - g.a).norm();
      SEABEM_REQUIRE(g.length > 0, "section: two consecutive points coincide");
      SEABEM_REQUIRE(g.a.y() <= 1e-12 && g.b.y() <= 1e-12, "section: a point lies above the waterline z = 0");
      g.tangent = (g.b - g.a) / g.length;
      // Clockwise (area < 0): outward = the tangent turned anticlockwise; anticlockwise: clockwise.
      g.normal = area < 0 ? Vec2(-g.tangent.y(), g.tangent.x()) : Vec2(g.tangent.y(), -g.tangent.x());
      out.push_back(g);
    }
  }
  return out;
}

/// int over the segment of ln|p - q| ds and its gradient in p, in closed form (the in-plane part of
/// the gradient excluded on the segment itself: the caller adds the jump).
struct LogIntegral {
  double value = 0;
  Vec2 gradient = Vec2::Zero();
};

LogIntegral log_integral(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double length = (b - a).norm();
  const Vec2 e = (b - a) / length, m(-e.y(), e.x());
  const double u = (p - a).dot(e), v = (p - a).dot(m);
  const double t0 = -u, t1 = length - u;
  const bool on_line = std::abs(v) < 1e-13 * length;
  const auto f = [&](double t) {
    const double r2 = t * t + v * v;
    return (r2 > 0 ? 0.5 * t * std::log(r2) : 0.0) - t + (on_line ? 0.0 : v * std::atan(t / v));
  };
  const auto half_log = [&](double t) {
    const double r2 = t * t + v * v;
    return r2 > 0 ? 0.5 * std::log(r2) : 0.0;
  };
  LogIntegral r;
  r.value = f(t1) - f(t0);
  const double du = -(half_log(t1) - half_log(t0));
  const double dv = on_line ? 0.0 : std::atan(t1 / v) - std::atan(t0 / v);
  r.gradient = du * e + dv * m;
  return r;
}

/// The influence of segment j at point p: int G ds and int grad_p G ds (with the image logarithm
/// and the smooth part; the jump of the segment's own ln r excluded).
struct Influence {
  cplx value;
  Vec2c gradient;
};

/// The Gauss rules of the smooth part: 8 points on a segment within 3 of its lengths of the field
/// point (where the part's log-type derivatives near the waterline matter), 2 beyond.
struct Rules {
  GaussRule near = gauss_legendre(8), far = gauss_legendre(2);
};

Influence influence(const Green2d& green, const Vec2& p, const Segment& s, const Rules& rules) {
  const LogIntegral direct = log_integral(p, s.a, s.b);
  const LogIntegral image = log_integral(p, Vec2(s.a.x(), -s.a.y()), Vec2(s.b.x(), -s.b.y()));
  Influence r{direct.value + image.value, (direct.gradient + image.gradient).cast<cplx>()};
  const double distance = std::min((p - s.mid).norm(), (p - Vec2(s.mid.x(), -s.mid.y())).norm());
  const GaussRule& rule = distance < 3 * s.length ? rules.near : rules.far;
  for (std::size_t k = 0; k < rule.x.size(); ++k) {
    const Vec2 q = s.mid + 0.5 * rule.x[k] * s.length * s.tangent;
    const double w = 0.5 * rule.w[k] * s.length;
    const DeepGreen2d::Smooth part = green.local(p, q);
    r.value += w * part.value;
    r.gradient += w * part.gradient;
  }
  return r;
}

/// n_j of the three modes at point p with normal n: sway n_y, heave n_z, roll y n_z - z n_y.
Eigen::Vector3d mode_normals(const Vec2& p, const Vec2& n) { return {n.x(), n.y(), p.x() * n.y() - p.y() * n.x()}; }
Eigen::Vector3d mode_normals(const Segment& s) { return mode_normals(s.mid, s.normal); }

/// The incident wave at p per metre of amplitude: its potential -(i g / omega) Z(z) exp(i phase),
/// phase = k (x cos beta + y sin beta), Z the depth profile (core/waves.hpp), and dphi/dz / phi.
struct Incident {
  cplx phi;
  double dz_ratio;
};
Incident incident_wave(const Vec2& p, double k, double omega, double phase, double g, double depth) {
  double Z, Zp;
  wave_profile(k, p.y(), depth, Z, Zp);
  return {cplx(0, -g / omega) * Z * std::exp(cplx(0, phase)), k * Zp / Z};
}

}  // namespace

double contour_area(const std::vector<Vec2>& c) {
  double twice = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Vec2& p = c[k];
    const Vec2& q = c[(k + 1) % c.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return twice / 2;
}

Section semicircle(double radius, int segments, double centre_y) {
  Section s;
  s.contours.emplace_back();
  for (int k = 0; k <= segments; ++k) {
    const double theta = -kPi * k / segments;  // from (R, 0) through the keel to (-R, 0)
    s.contours.back().emplace_back(centre_y + radius * std::cos(theta),
                                   k == segments || k == 0 ? 0.0 : radius * std::sin(theta));
  }
  return s;
}

namespace {

/// Lid segments on z = 0 between each contour's waterline ends (none for a contour that does not end
/// on the waterline), about twice as long as the contour's own segments, the rim pulled back by half a
/// lid segment from the waterline (as the 3-D lid's lid_inset, docs/solver.md: lid sources next to
/// the waterline collocation points shift the results by up to the discretisation error).
std::vector<Segment> lid_of(const Section& section, const std::vector<Segment>& hull) {
  std::vector<Segment> lid;
  double mean = 0;
  for (const Segment& s : hull) mean += s.length / hull.size();
  for (const auto& c : section.contours) {
    const Vec2 a = c.back(), b = c.front();
    const double width = (b - a).norm();
    if (std::abs(a.y()) > 1e-9 * (1 + width) || std::abs(b.y()) > 1e-9 * (1 + width) || width <= 0) continue;
    const int m = std::max(2, static_cast<int>(std::lround(width / (2 * mean))));
    const double step = width / (m + 1);  // m segments and two half-segment gaps at the rim
    const Vec2 dir = (b - a) / width;
    for (int k = 0; k < m; ++k) {
      Segment g;
      g.a = a + (0.5 + k) * step * dir, g.b = a + (1.5 + k) * step * dir;
      g.a.y() = 0, g.b.y() = 0;
      g.mid = 0.5 * (g.a + g.b), g.length = step, g.tangent = dir;
      g.normal = Vec2(0, -1);
      lid.push_back(g);
    }
  }
  return lid;
}

/// The discrete problem of a section at omega. Sources on the hull segments and, with the lid, on
/// the interior waterline (lid_of); the equations: the body condition at the hull midpoints (the
/// normal-velocity influences with the jump pi) and zero normal velocity (normal -z) at the lid
/// midpoints, as the 3-D solver's lid (docs/solver.md, the extended boundary-integral equation):
/// the fictitious interior flow gets a Neumann condition on the lid and loses its sloshing
/// eigenvalues, the irregular frequencies. A lid segment is its own free-surface image, which
/// doubles its jump (2 pi), and on z = 0 every source's G has G_z = K G, so a lid row is
/// 2 pi sigma_i - K (potential influences) sigma = 0. potential: at the hull midpoints from every source.
struct System {
  std::vector<Segment> hull, sources;
  Green2d green;
  Rules rules;
  Eigen::MatrixXcd potential;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu;
  int hull_count() const { return static_cast<int>(hull.size()); }
  int source_count() const { return static_cast<int>(sources.size()); }
};

System system_of(const Section& section, double omega, double g, bool lid, double depth) {
  SEABEM_REQUIRE(omega > 0, "section: omega must be positive");
  System sys{segments_of(section), {}, Green2d(omega * omega / g, depth), Rules{}, {}, {}};
  sys.sources = sys.hull;
  if (lid)
    for (const Segment& s : lid_of(section, sys.hull)) sys.sources.push_back(s);
  const int nh = sys.hull_count(), n = sys.source_count();
  // Finite depth: the part of G smooth on the scale of the depth, at the segments' midpoints.
  std::vector<Vec2> mids;
  for (const Segment& s : sys.sources) mids.push_back(s.mid);
  const Green2d::Regular regular = sys.green.regular(mids, mids);
  Eigen::MatrixXcd equations(n, n);
  sys.potential.resize(nh, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Influence f = influence(sys.green, sys.sources[i].mid, sys.sources[j], sys.rules);
      if (!sys.green.deep()) {
        const double l = sys.sources[j].length;
        f.value += l * regular.value(i, j);
        f.gradient += l * Vec2c(regular.dy(i, j), regular.dz(i, j));
      }
      if (i < nh) {
        sys.potential(i, j) = f.value;
        equations(i, j) = sys.sources[i].normal.cast<cplx>().dot(f.gradient) + (i == j ? kPi : 0.0);
      } else {
        equations(i, j) = -sys.green.wavenumber() * f.value + (i == j ? 2 * kPi : 0.0);
      }
    }
  sys.lu.compute(equations);
  return sys;
}

/// The far field of sources sigma towards dir = +1 (+y) or -1 on the free surface z = 0:
/// phi(y, 0) -> C exp(i k0 |y|).
cplx far_coefficient(const System& sys, const Eigen::VectorXcd& sigma, double dir) {
  cplx c = 0;
  for (std::size_t m = 0; m < sys.sources.size(); ++m)
    for (std::size_t q = 0; q < sys.rules.near.x.size(); ++q) {
      const Segment& s = sys.sources[m];
      const Vec2 x = s.mid + 0.5 * sys.rules.near.x[q] * s.length * s.tangent;
      c += sigma(static_cast<Eigen::Index>(m)) * 0.5 * sys.rules.near.w[q] * s.length * sys.green.far_weight(x, dir);
    }
  return c;
}

/// -i omega rho int phi n_j ds of potentials at the midpoints (n x columns): forces per mode.
Eigen::Matrix3Xcd pressure_forces(const System& sys, const Eigen::MatrixXcd& phi, double omega, double rho) {
  Eigen::Matrix3Xcd f = Eigen::Matrix3Xcd::Zero(3, phi.cols());
  for (std::size_t k = 0; k < sys.hull.size(); ++k)
    f += (mode_normals(sys.hull[k]) * sys.hull[k].length).cast<cplx>() * phi.row(static_cast<Eigen::Index>(k));
  return cplx(0, -omega * rho) * f;
}

}  // namespace

Section lewis_form(double breadth, double draft, double sigma, int segments, double centre_y) {
  SEABEM_REQUIRE(breadth > 0 && draft > 0 && segments >= 2, "Lewis form: breadth, draft and segments must be positive");
  const double h = breadth / (2 * draft), r = (h - 1) / (h + 1), s = 4 * sigma / kPi;
  const double c1 = (3 + s) + (1 - s) * r * r;
  const double disc = 9 - 2 * c1;
  SEABEM_REQUIRE(disc >= 0 && c1 != 0, "Lewis form: the area coefficient is out of the range of Lewis forms");
  const double a3 = (-c1 + 3 + std::sqrt(disc)) / c1, a1 = r * (1 + a3);
  // No loop: the contour's dy/dt keeps its sign, |a3| below the bound of the mapping.
  SEABEM_REQUIRE(std::abs(a3) < 1.0 / 3 && std::abs(a1) < 1 + a3 + 1e-12,
                 "Lewis form: the area coefficient gives a contour with a loop");
  const double m = 0.5 * breadth / (1 + a1 + a3);
  Section out;
  out.contours.emplace_back();
  for (int k = 0; k <= segments; ++k) {
    const double t = 0.5 * kPi - kPi * k / segments;  // from the port waterline (y > 0) to starboard
    const double y = m * ((1 + a1) * std::sin(t) - a3 * std::sin(3 * t));
    const double z = -m * ((1 - a1) * std::cos(t) + a3 * std::cos(3 * t));
    out.contours.back().emplace_back(centre_y + y, k == 0 || k == segments ? 0.0 : std::min(z, 0.0));
  }
  return out;
}

SectionRadiation radiate(const Section& section, double omega, double rho, double g, bool lid, double depth) {
  const System sys = system_of(section, omega, g, lid, depth);
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(sys.source_count(), 3);
  for (int i = 0; i < sys.hull_count(); ++i) rhs.row(i) = mode_normals(sys.hull[i]).cast<cplx>().transpose();
  // psi_j: d psi_j / dn = n_j (phi_j = -i omega psi_j per unit displacement).
  const Eigen::MatrixXcd sigma = sys.lu.solve(rhs);
  SectionRadiation r;
  r.omega = omega, r.depth = depth, r.wave_number = sys.green.wave_number();
  r.psi = sys.potential * sigma;
  for (const Segment& s : sys.hull)
    r.points.push_back(s.mid), r.normals.push_back(s.normal), r.lengths.push_back(s.length);
  // A_ij + (i / omega) B_ij = -rho int psi_j n_i ds = (forces of phi_j = -i omega psi_j) / omega^2.
  const Eigen::Matrix3cd force = pressure_forces(sys, r.psi, omega, rho) * cplx(0, -omega) / (omega * omega);
  r.added_mass = force.real();
  r.damping = omega * force.imag();
  // Far field: eta = (i omega / g) phi = (omega^2 / g) psi at z = 0; the energy flux
  // rho g |A|^2 c_g / 2 each way balances B omega^2 / 2.
  const double cg = group_velocity(omega, r.wave_number, depth);
  for (int j = 0; j < 3; ++j) {
    for (int side = 0; side < 2; ++side)
      r.wave_amplitude(j, side) = (omega * omega / g) * far_coefficient(sys, sigma.col(j), side == 0 ? 1.0 : -1.0);
    r.damping_from_waves(j) =
        rho * g * cg * (std::norm(r.wave_amplitude(j, 0)) + std::norm(r.wave_amplitude(j, 1))) / (omega * omega);
  }
  return r;
}

SectionExcitation excitation(const SectionRadiation& r, double wavenumber, double wave_omega, double heading, double x,
                             double rho, double g) {
  SectionExcitation e;
  const double kc = wavenumber * std::cos(heading), ks = wavenumber * std::sin(heading);
  for (std::size_t m = 0; m < r.points.size(); ++m) {
    const Vec2& p = r.points[m];
    const Vec2& n = r.normals[m];
    const Incident in = incident_wave(p, wavenumber, wave_omega, kc * x + ks * p.x(), g, r.depth);
    const cplx phi = in.phi, dphi_dn = phi * (cplx(0, ks) * n.x() + in.dz_ratio * n.y());
    e.froude_krylov += cplx(0, -wave_omega * rho) * phi * r.lengths[m] * mode_normals(p, n).cast<cplx>();
    e.diffraction +=
        cplx(0, wave_omega * rho) * dphi_dn * r.lengths[m] * r.psi.row(static_cast<Eigen::Index>(m)).transpose();
  }
  return e;
}

namespace {

/// The sum over the section's segments of an n-point Gauss rule of f(p, normal) dl.
template <class F>
auto along_segments(const Section& section, int points, F f) {
  const GaussRule rule = gauss_legendre(points);
  decltype(f(Vec2(), Vec2())) sum = decltype(sum)::Zero();
  for (const Segment& s : segments_of(section))
    for (std::size_t q = 0; q < rule.x.size(); ++q) {
      const Vec2 p = s.mid + 0.5 * rule.x[q] * s.length * s.tangent;
      sum += 0.5 * rule.w[q] * s.length * f(p, s.normal);
    }
  return sum;
}

}  // namespace

Eigen::Vector3cd froude_krylov(const Section& section, double wavenumber, double wave_omega, double heading, double x,
                               double depth, double rho, double g) {
  const double kc = wavenumber * std::cos(heading), ks = wavenumber * std::sin(heading);
  const Eigen::Vector3cd f = along_segments(section, 2, [&](const Vec2& p, const Vec2& n) -> Eigen::Vector3cd {
    const Incident in = incident_wave(p, wavenumber, wave_omega, kc * x + ks * p.x(), g, depth);
    return in.phi * mode_normals(p, n).cast<cplx>();
  });
  return cplx(0, -wave_omega * rho) * f;
}

Eigen::Vector3d pressure_force(const Section& section, const std::function<double(const Vec2&)>& pressure) {
  return along_segments(
      section, 3, [&](const Vec2& p, const Vec2& n) -> Eigen::Vector3d { return -pressure(p) * mode_normals(p, n); });
}

SectionDiffraction diffract(const Section& section, double omega, double direction, double rho, double g, bool lid,
                            double depth) {
  SEABEM_REQUIRE(direction == 1.0 || direction == -1.0, "section diffraction: direction must be +1 or -1");
  const System sys = system_of(section, omega, g, lid, depth);
  const double k = sys.green.wave_number();
  const int n = sys.hull_count();
  Eigen::VectorXcd incident(n), rhs = Eigen::VectorXcd::Zero(sys.source_count());
  for (int i = 0; i < n; ++i) {
    const Segment& s = sys.hull[i];
    const Incident in = incident_wave(s.mid, k, omega, direction * k * s.mid.x(), g, depth);
    incident(i) = in.phi;
    rhs(i) = -in.phi * (cplx(0, direction * k) * s.normal.x() + in.dz_ratio * s.normal.y());
  }
  const Eigen::VectorXcd sigma = sys.lu.solve(rhs);
  SectionDiffraction d;
  d.force = pressure_forces(sys, sys.potential * sigma + incident, omega, rho).col(0);
  const cplx ahead = cplx(0, omega / g) * far_coefficient(sys, sigma, direction);
  const cplx back = cplx(0, omega / g) * far_coefficient(sys, sigma, -direction);
  d.transmission = 1.0 + ahead;
  d.reflection = back;
  return d;
}

}  // namespace seabem::strip
