// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Pseudo-nonlinear strip theory (docs/strip.md): heave and pitch in a regular head or following
/// wave of finite amplitude, with the sections on the instantaneous waterline. Over one encounter
/// period, at each phase step the hull (cut at each x, the part above the waterline too) is
/// immersed to its relative waterline z_w(x) = eta(x) - heave + x pitch (the wave, the motions and
/// the mean sinkage and trim they cause); there the sections' added mass, damping and Haskind
/// diffraction force are solved (StripModel, with the speed terms), and the Froude-Krylov and
/// hydrostatic pressure is integrated over the wetted contour. The motions are the first harmonic of
/// the equations of motion with the period-mean coefficients and the first harmonic of the
/// pressure force (harmonic balance), their mean the zeroth (the sinkage and trim), iterated to
/// convergence: RAOs as a function of wave amplitude, the linear strip RAO as it tends to zero.
#include <Eigen/Core>
#include <vector>

#include "seabem/mesh/mesh.hpp"
#include "seabem/strip/hull.hpp"
#include "seabem/strip/section.hpp"

namespace seabem::strip {

/// A hull's cut at x with its part above the waterline (seabem::cut_hull_at_x): the closed loops
/// of a closed hull, or the contours of a wetted surface (taken wall-sided above their ends).
struct HullSlice {
  double x = 0;
  std::vector<std::vector<Vec2>> lines;
};
HullSlice slice_of(const Mesh& hull, double x);

/// The slice's part below z = level, moved by -level (the level becomes z = 0): contours from
/// waterline to waterline as Section has them, starting at the larger y; a line ending below the
/// level is continued vertically up to it (wall-sided). Pieces reaching less than min_depth (m)
/// below the level are dropped. Throws seabem::Error when a closed loop is wholly below the level
/// (the deck under water).
Section immersed(const HullSlice& slice, double level, double min_depth = 0.0);

struct PseudoNonlinearOptions {
  int phase_steps = 12;  ///< phase steps over the encounter period
  /// Iterations: outer (the sections' radiation on the waterlines of the last motions) and, in each,
  /// inner (the motions with those coefficients and the pressure force on the moving waterline).
  int max_outer = 12, max_inner = 60;
  /// On the change of the motions and their mean between iterations, relative to the wave amplitude
  /// (pitch times half the hull's length): inner, and outer (each outer iteration solves every
  /// section at every phase step; it converges about linearly, by a factor 0.1-0.3 an iteration).
  double tolerance = 1e-6, outer_tolerance = 1e-4;
  double relaxation = 1.0;  ///< of the inner fixed point, (0, 1]
};

struct PseudoNonlinearResponse {
  double omega = 0, omega_e = 0, heading = 0, speed = 0, amplitude = 0;
  /// The motions' first harmonic per metre of wave amplitude, about the origin: heave (m/m), pitch
  /// (rad/m), complex for exp(-i omega_e t), phases relative to the wave crest at the origin; surge
  /// (m/m) the motion the mass couples with pitch about the origin (m z_G: surge is free, the strips
  /// give it no force); sway, roll and yaw 0. linear_rao: the linear strip theory's (the limit of a
  /// vanishing amplitude; StripModel::response's over surge, heave and pitch).
  Eigen::Matrix<cplx, 6, 1> rao = Eigen::Matrix<cplx, 6, 1>::Zero(), linear_rao = Eigen::Matrix<cplx, 6, 1>::Zero();
  double sinkage = 0;  ///< the waves' mean heave, m (> 0 up)
  double trim = 0;     ///< the waves' mean pitch, rad (> 0 bow down)
  int outer_iterations = 0, inner_iterations = 0;
  bool converged = false;
  double change = 0;  ///< of the last outer iteration (PseudoNonlinearOptions::outer_tolerance's measure)
};

class PseudoNonlinearStrip {
 public:
  /// linear: the strip model of the hull's wetted part; hull: the hull with its part above the
  /// waterline (the Diffracting and NonDiffracting zones), or the wetted surface alone (wall-sided
  /// above it). The pressure force is integrated along x by a 2-point Gauss rule between the x of
  /// the hull's vertices, the radiation on the linear model's stations. `linear` is held by
  /// reference (it must outlive this) and its cache used: not thread-safe, as StripModel.
  PseudoNonlinearStrip(const StripModel& linear, const Mesh& hull, const PseudoNonlinearOptions& options = {});

  /// Heave and pitch in the regular wave of amplitude `amplitude` (m), frequency omega (rad/s),
  /// heading 0 or pi (following or head seas), ship speed U (m/s); mass and stiffness about the
  /// origin (StripModel::response; stiffness with any external stiffness), an external (viscous)
  /// damping added to the sections'; the equations in surge, heave and pitch (surge without
  /// hydrodynamics; heave and pitch alone when mass(0, 0) is 0). Throws seabem::Error for other headings, when the deck
  /// goes under water.
  PseudoNonlinearResponse response(
      double omega, double heading, double speed, double amplitude, const Eigen::Matrix<double, 6, 6>& mass,
      const Eigen::Matrix<double, 6, 6>& stiffness,
      const Eigen::Matrix<double, 6, 6>& external_damping = Eigen::Matrix<double, 6, 6>::Zero()) const;

  /// The Froude-Krylov and hydrostatic force on the hull at heave (m, up) and pitch (rad, bow down)
  /// in the wave eta(x) = amplitude cos(k x cos(heading) - theta), minus the calm-water force at
  /// rest: heave (N) and pitch moment about the origin (N m), -int x f_z. The pressure
  /// rho g (eta Z(z_s) - z) with Wheeler's stretching z_s = h (z - eta) / (h + eta) (deep water
  /// z - eta), zero on the wave's surface, on each section below its relative waterline.
  Eigen::Vector2d wave_force(double wavenumber, double heading, double theta, double amplitude, double heave,
                             double pitch) const;
  /// d wave_force / d (heave, pitch) at rest in calm water: the restoring the sections give (C33,
  /// C35, C55 from the waterline breadths; without C55's rho g V z_B - m g z_G).
  const Eigen::Matrix2d& section_stiffness() const { return c_sections_; }

 private:
  const StripModel& linear_;
  PseudoNonlinearOptions options_;
  std::vector<HullSlice> radiation_slices_;  ///< at linear_.section_x()
  std::vector<HullSlice> pressure_slices_;   ///< at the Gauss points x_ (weights w_)
  std::vector<double> x_, w_;
  double length_ = 0, min_depth_ = 0;
  Eigen::Vector2d calm_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d c_sections_ = Eigen::Matrix2d::Zero();
  /// The period-mean coefficients (heave, pitch) and diffraction force per metre of amplitude of
  /// the sections on the waterlines of the motions (mean, x).
  struct Coefficients {
    Eigen::Matrix2d added_mass, damping;
    Eigen::Vector2cd diffraction;
  };
  Coefficients mean_coefficients(double omega, double heading, double speed, double k, double amplitude,
                                 const Eigen::Vector2d& mean, const Eigen::Vector2cd& x) const;
  /// The pressure force's mean and first harmonic (per wave_force, over the phase steps) for the
  /// motions mean + Re(x e^{-i theta}).
  struct Harmonics {
    Eigen::Vector2d mean;
    Eigen::Vector2cd first;
  };
  Harmonics pressure_harmonics(double k, double heading, double amplitude, const Eigen::Vector2d& mean,
                               const Eigen::Vector2cd& x) const;
  double level(double x, double k, double heading, double theta, double amplitude, const Eigen::Vector2d& mean,
               const Eigen::Vector2cd& motion) const;
};

}  // namespace seabem::strip
