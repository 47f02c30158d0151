// SPDX-License-Identifier: GPL-3.0-or-later
#include "seabem/strip/nonlinear.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "seabem/core/gauss_legendre.hpp"
#include "seabem/error.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/mesh/sections.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::strip {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// The hull's extent, for the tolerances.
double extent(const HullSlice& s) {
  double e = 0;
  for (const auto& l : s.lines)
    for (const Vec2& p : l) e = std::max(e, p.cwiseAbs().maxCoeff());
  return e;
}

/// The runs of a polyline (open: it starts and ends above the level) below the level: each from the
/// crossing where it goes under to the one where it comes up.
std::vector<std::vector<Vec2>> runs_below(const std::vector<Vec2>& line, double level) {
  std::vector<std::vector<Vec2>> out;
  std::vector<Vec2> run;
  const auto crossing = [&](const Vec2& p, const Vec2& q) {
    const double f = (level - p.y()) / (q.y() - p.y());
    return Vec2(p.x() + f * (q.x() - p.x()), level);
  };
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 &p = line[k], &q = line[k + 1];
    const bool p_below = p.y() <= level, q_below = q.y() <= level;
    if (!p_below && q_below) run = {crossing(p, q), q};
    if (p_below && q_below) run.push_back(q);
    if (p_below && !q_below) {
      run.push_back(crossing(p, q));
      out.push_back(std::move(run));
      run.clear();
    }
  }
  return out;
}

}  // namespace

HullSlice slice_of(const Mesh& hull, double x) { return HullSlice{x, cut_hull_at_x(hull, x)}; }

Section immersed(const HullSlice& slice, double level, double min_depth) {
  const double tol = 1e-9 * std::max(extent(slice), std::abs(level));
  Section out;
  for (const auto& line : slice.lines) {
    if (line.size() < 2) continue;
    std::vector<Vec2> open;  // the line as an open polyline from above the level to above it
    if ((line.front() - line.back()).norm() <= tol) {
      // A closed loop: started at its highest point (above the level unless the deck is under).
      const std::size_t n = line.size() - 1;
      std::size_t top = 0;
      for (std::size_t k = 0; k < n; ++k)
        if (line[k].y() > line[top].y()) top = k;
      SEABEM_REQUIRE(line[top].y() > level,
                     "pseudo-nonlinear strip theory: the hull's deck is under the water at x = " +
                         std::to_string(slice.x) + " m (the wave and the motions too large for its freeboard)");
      for (std::size_t k = 0; k <= n; ++k) open.push_back(line[(top + k) % n]);
    } else {
      // A wetted surface's contour: continued vertically above its ends (wall-sided).
      const double top = std::max({level, line.front().y(), line.back().y()}) + 1.0;
      open.emplace_back(line.front().x(), top);
      open.insert(open.end(), line.begin(), line.end());
      open.emplace_back(line.back().x(), top);
    }
    for (std::vector<Vec2>& run : runs_below(open, level)) {
      std::vector<Vec2> kept;
      double depth = 0;
      for (Vec2 p : run) {
        p.y() -= level;
        depth = std::max(depth, -p.y());
        if (kept.empty() || (p - kept.back()).norm() > tol) kept.push_back(p);
      }
      if (kept.size() < 2 || depth <= min_depth) continue;
      kept.front().y() = kept.back().y() = 0;
      if (kept.front().x() < kept.back().x()) std::reverse(kept.begin(), kept.end());
      out.contours.push_back(std::move(kept));
    }
  }
  return out;
}

PseudoNonlinearStrip::PseudoNonlinearStrip(const StripModel& linear, const Mesh& hull,
                                           const PseudoNonlinearOptions& options)
    : linear_(linear), options_(options) {
  SEABEM_REQUIRE(options.phase_steps >= 4 && options.max_outer >= 1 && options.max_inner >= 1 &&
                     options.tolerance > 0 && options.outer_tolerance > 0 && options.relaxation > 0 &&
                     options.relaxation <= 1,
                 "pseudo-nonlinear strip theory: 4 phase steps or more, an iteration, a tolerance > 0 and a "
                 "relaxation in (0, 1]");
  for (const double x : linear.section_x()) radiation_slices_.push_back(slice_of(hull, x));
  // The pressure's rule: 2-point Gauss between the x of the hull's vertices (every zone but the lid:
  // a flare or rake above the waterline comes into the water with the wave).
  const std::vector<double> stations = hull_section_stations(hull);
  length_ = stations.back() - stations.front();
  SEABEM_REQUIRE(length_ > 0, "pseudo-nonlinear strip theory: the hull has no length");
  double draft = 0;
  for (int v = 0; v < hull.vertices.rows(); ++v) draft = std::max(draft, -hull.vertices(v, 2));
  min_depth_ = 1e-3 * draft;
  const double rg = linear.options().rho * linear.options().g;
  for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
    const GaussRule rule = gauss_legendre(2, stations[k], stations[k + 1]);
    for (std::size_t q = 0; q < rule.x.size(); ++q) {
      const double x = rule.x[q], w = rule.w[q];
      pressure_slices_.push_back(slice_of(hull, x));
      x_.push_back(x), w_.push_back(w);
      const SectionProperties p = properties(immersed(pressure_slices_.back(), 0.0));
      c_sections_ += w * rg * p.breadth * Eigen::Vector2d(1, -x) * Eigen::RowVector2d(1, -x);
    }
  }
  calm_ = wave_force(0, 0, 0, 0, 0, 0);  // the buoyancy at rest (calm_ is zero until here)
}

namespace {

/// The heave and pitch block of a 6x6.
Eigen::Matrix2d vertical(const Eigen::Matrix<double, 6, 6>& m) {
  return Eigen::Matrix2d{{m(2, 2), m(2, 4)}, {m(4, 2), m(4, 4)}};
}

/// The equations of motion in the vertical plane about the origin: surge, heave and pitch. The
/// strips give no surge force or coefficient, but the mass about the origin couples surge with
/// pitch (m z_G): surge stays free, as in the 6-DOF equations of motion (a plane without surge
/// mass, heave and pitch alone).
struct Plane {
  Eigen::Matrix3d mass, stiffness, damping;
  bool surge = false;
  explicit Plane(const Eigen::Matrix<double, 6, 6>& m, const Eigen::Matrix<double, 6, 6>& c,
                 const Eigen::Matrix<double, 6, 6>& b) {
    const int dof[3] = {0, 2, 4};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        mass(i, j) = m(dof[i], dof[j]), stiffness(i, j) = c(dof[i], dof[j]), damping(i, j) = b(dof[i], dof[j]);
    surge = mass(0, 0) > 0;
  }
  /// Surge, heave and pitch of [-we^2 (M + A) - i we (B + B_ext) + C] x = f, A, B and f heave and
  /// pitch only.
  Eigen::Vector3cd solve(double we, const Eigen::Matrix2d& a, const Eigen::Matrix2d& b,
                         const Eigen::Vector2cd& f) const {
    if (!surge) {
      const Eigen::RowVectorXcd x =
          solver::motion_response(we, a, b + damping.bottomRightCorner<2, 2>(), f.transpose(),
                                  mass.bottomRightCorner<2, 2>(), stiffness.bottomRightCorner<2, 2>());
      return {0, x(0), x(1)};
    }
    Eigen::Matrix3d a3 = Eigen::Matrix3d::Zero(), b3 = damping;
    a3.bottomRightCorner<2, 2>() = a, b3.bottomRightCorner<2, 2>() += b;
    const Eigen::RowVector3cd f3(0, f(0), f(1));
    return solver::motion_response(we, a3, b3, f3, mass, stiffness).transpose();
  }
};

/// Heave and pitch at phase theta: mean + Re(x e^{-i theta}).
Eigen::Vector2d motion_at(const Eigen::Vector2d& mean, const Eigen::Vector2cd& x, double theta) {
  return mean + (x * std::exp(cplx(0, -theta))).real();
}

}  // namespace

double PseudoNonlinearStrip::level(double x, double k, double heading, double theta, double amplitude,
                                   const Eigen::Vector2d& mean, const Eigen::Vector2cd& motion) const {
  const Eigen::Vector2d u = motion_at(mean, motion, theta);
  return amplitude * std::cos(k * x * std::cos(heading) - theta) - u(0) + x * u(1);
}

Eigen::Vector2d PseudoNonlinearStrip::wave_force(double k, double heading, double theta, double amplitude, double heave,
                                                 double pitch) const {
  const StripOptions& o = linear_.options();
  const double rg = o.rho * o.g, h = o.depth;
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (std::size_t q = 0; q < x_.size(); ++q) {
    const double x = x_[q], eta = amplitude * std::cos(k * x * std::cos(heading) - theta);
    const Section s = immersed(pressure_slices_[q], eta - heave + x * pitch);
    // On the immersed section z' = z - eta (the relative waterline at z' = 0).
    const auto pressure = [&](const Vec2& p) {
      const double zs = std::isfinite(h) ? h * p.y() / (h + eta) : p.y();
      double Z = 1, Zp = 0;
      if (k > 0) wave_profile(k, zs, h, Z, Zp);
      return rg * (eta * Z - p.y() - eta);
    };
    const double fz = pressure_force(s, pressure)(1);
    f += w_[q] * fz * Eigen::Vector2d(1, -x);
  }
  return f - calm_;
}

PseudoNonlinearStrip::Coefficients PseudoNonlinearStrip::mean_coefficients(double omega, double heading, double speed,
                                                                           double k, double amplitude,
                                                                           const Eigen::Vector2d& mean,
                                                                           const Eigen::Vector2cd& x) const {
  const std::vector<double> xs = linear_.section_x();
  const int steps = options_.phase_steps;
  Coefficients c{Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Zero(), Eigen::Vector2cd::Zero()};
  for (int m = 0; m < steps; ++m) {
    const double theta = kTwoPi * m / steps;
    std::vector<Section> cut;
    for (std::size_t s = 0; s < xs.size(); ++s)
      cut.push_back(immersed(radiation_slices_[s], level(xs[s], k, heading, theta, amplitude, mean, x), min_depth_));
    const StripResponse r = linear_.with_sections(cut).forces(omega, heading, speed);
    c.added_mass += vertical(r.coefficients.added_mass) / steps;
    c.damping += vertical(r.coefficients.damping) / steps;
    c.diffraction += Eigen::Vector2cd(r.diffraction(2), r.diffraction(4)) / double(steps);
  }
  return c;
}

PseudoNonlinearStrip::Harmonics PseudoNonlinearStrip::pressure_harmonics(double k, double heading, double amplitude,
                                                                         const Eigen::Vector2d& mean,
                                                                         const Eigen::Vector2cd& x) const {
  // Harmonic balance: the pressure force's mean and first harmonic over the period.
  const int steps = options_.phase_steps;
  Harmonics h{Eigen::Vector2d::Zero(), Eigen::Vector2cd::Zero()};
  for (int m = 0; m < steps; ++m) {
    const double theta = kTwoPi * m / steps;
    const Eigen::Vector2d u = motion_at(mean, x, theta);
    const Eigen::Vector2d f = wave_force(k, heading, theta, amplitude, u(0), u(1));
    h.first += (2.0 / steps) * std::exp(cplx(0, theta)) * f.cast<cplx>(), h.mean += f / steps;
  }
  return h;
}

PseudoNonlinearResponse PseudoNonlinearStrip::response(double omega, double heading, double speed, double amplitude,
                                                       const Eigen::Matrix<double, 6, 6>& mass,
                                                       const Eigen::Matrix<double, 6, 6>& stiffness,
                                                       const Eigen::Matrix<double, 6, 6>& external_damping) const {
  SEABEM_REQUIRE(std::abs(std::sin(heading)) < 1e-9,
                 "pseudo-nonlinear strip theory: head or following seas (heading 180 or 0 deg)");
  SEABEM_REQUIRE(amplitude > 0, "pseudo-nonlinear strip theory: the wave amplitude must be > 0");
  PseudoNonlinearResponse out;
  const Plane plane(mass, stiffness, external_damping);
  const Eigen::LDLT<Eigen::Matrix2d> c2 = vertical(stiffness).ldlt();  // the mean's equation
  // The linear strip theory (the limit of a vanishing amplitude): the start of the iteration.
  const StripResponse lin = linear_.forces(omega, heading, speed);
  const double k = lin.wavenumber, we = lin.omega_e;
  const Eigen::Vector2cd f_lin(lin.froude_krylov(2) + lin.diffraction(2), lin.froude_krylov(4) + lin.diffraction(4));
  const Eigen::Vector3cd x_lin =
      plane.solve(we, vertical(lin.coefficients.added_mass), vertical(lin.coefficients.damping), f_lin);
  out.omega = omega, out.omega_e = we, out.heading = heading, out.speed = speed, out.amplitude = amplitude;
  out.linear_rao(0) = x_lin(0), out.linear_rao(2) = x_lin(1), out.linear_rao(4) = x_lin(2);
  Eigen::Vector2cd x = amplitude * x_lin.tail<2>();
  cplx surge = amplitude * x_lin(0);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  const Eigen::Vector2d scale(1, 0.5 * length_);  // pitch as the heave of the ends
  const auto measure = [&](const Eigen::Vector2cd& dx, const Eigen::Vector2d& dm) {
    return std::max(dx.cwiseAbs().cwiseProduct(scale).maxCoeff(), dm.cwiseAbs().cwiseProduct(scale).maxCoeff()) /
           amplitude;
  };
  for (int outer = 0; outer < options_.max_outer && !out.converged; ++outer) {
    const Coefficients c = mean_coefficients(omega, heading, speed, k, amplitude, mean, x);
    const Eigen::Vector2cd x0 = x;
    const Eigen::Vector2d mean0 = mean;
    ++out.outer_iterations;
    for (int inner = 0; inner < options_.max_inner; ++inner) {
      const Harmonics f = pressure_harmonics(k, heading, amplitude, mean, x);
      // [-we^2 (M + A) - i we B + C] x = F1 + C_s x + A F_D: the sections' restoring, in F1, moved
      // to the left with C; C - C_s (C55's rho g V z_B - m g z_G) stays linear.
      const Eigen::Vector3cd x3 =
          plane.solve(we, c.added_mass, c.damping, f.first + c_sections_ * x + amplitude * c.diffraction);
      const Eigen::Vector2cd next = x3.tail<2>();
      surge = x3(0);
      const Eigen::Vector2d next_mean = c2.solve(f.mean + c_sections_ * mean);
      const double change = measure(next - x, next_mean - mean);
      x += options_.relaxation * (next - x), mean += options_.relaxation * (next_mean - mean);
      ++out.inner_iterations;
      if (change < options_.tolerance) break;
    }
    out.change = measure(x - x0, mean - mean0);
    out.converged = out.change < options_.outer_tolerance;
  }
  out.rao(0) = surge / amplitude, out.rao(2) = x(0) / amplitude, out.rao(4) = x(1) / amplitude;
  out.sinkage = mean(0), out.trim = mean(1);
  return out;
}

}  // namespace seabem::strip
