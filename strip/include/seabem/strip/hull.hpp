// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// The hull as a row of sections (docs/strip.md): sections cut from a mesh and the hydrostatics
/// integrated from them along x, the strip theory's restoring.
#include <Eigen/Core>
#include <limits>
#include <map>
#include <vector>

#include "seabem/mesh/mesh.hpp"
#include "seabem/strip/section.hpp"

namespace seabem::strip {

/// The section of the mesh's diffracting panels at x (seabem::cut_at_x).
Section section_of(const Mesh& mesh, double x);

/// Integrals over one section (m^n): the area below z = 0 and its first moments (int y dA,
/// int z dA), and over the waterline (the contours' ends on z = 0): breadth, int y dy, int y^2 dy.
struct SectionProperties {
  double area = 0, y_moment = 0, z_moment = 0;
  double breadth = 0, waterline_y = 0, waterline_y2 = 0;
};
SectionProperties properties(const Section& section);

/// Volume (m^3), centre of buoyancy (m) and the 6x6 restoring matrix about the origin of a hull
/// from its sections (mass = rho V, CoG given), in the form of seabem::compute_hydrostatics
/// (hydrostatics.hpp): each property integrated along x by a 2-point Gauss rule between the mesh's
/// vertex stations (exact: between stations the integrands are polynomials of degree <= 3 in x).
struct StripHydrostatics {
  double volume = 0;
  Eigen::Vector3d centre_of_buoyancy = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
};
StripHydrostatics strip_hydrostatics(const Mesh& mesh, const Eigen::Vector3d& cog, double rho = 1025.0,
                                     double g = 9.81);

/// A contour resampled to n segments of equal length along it (the close-fit method's unknowns; the
/// polyline's own points are kept where they fall).
std::vector<Vec2> resampled(const std::vector<Vec2>& contour, int segments);

struct StripOptions {
  int stations = 30;              ///< sections, at the midpoints of equal intervals over the mesh's length
  int segments_per_contour = 40;  ///< close-fit segments of each section contour
  double rho = 1025.0, g = 9.81;
  double depth = std::numeric_limits<double>::infinity();  ///< m (inf: deep water)
  /// Each section contour replaced by its Lewis form (lewis_form: the contour's waterline breadth,
  /// draft and area, centred on its waterline): the cheap option for offsets-like hulls.
  bool lewis = false;
  /// At a transom stern (the section just inside the aft end has 1 % of the largest area or more),
  /// the STF transom terms: the stern's end terms of the convected sectional forces.
  bool transom_terms = true;
};

/// Zero-speed strip coefficients: the 6x6 added mass and damping about the origin (surge left out,
/// zero, as strip theory does).
struct StripCoefficients {
  double omega = 0;
  Eigen::Matrix<double, 6, 6> added_mass = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> damping = Eigen::Matrix<double, 6, 6>::Zero();
};

/// The strip theory's response to one regular wave: wave frequency omega (rad/s), heading beta
/// (rad, direction of propagation, pi = head seas), ship speed U (m/s along +x).
struct StripResponse {
  double omega = 0, omega_e = 0, heading = 0, speed = 0;
  double wavenumber = 0;                                      ///< of the wave (depth's dispersion), 1/m
  StripCoefficients coefficients;                             ///< at omega_e, with the speed terms
  Eigen::Matrix<cplx, 6, 1> froude_krylov, diffraction, rao;  ///< N/m, N m/m; m/m, rad/m (0 outside dofs)
  /// Each station's wave forces (sway, heave, roll per metre; no speed terms of their own).
  std::vector<SectionExcitation> sections;
  /// The sections' damping integrated along x against their radiated waves' energy flux, the
  /// largest |ratio - 1| over sway, heave and roll: about 1 %; more near an irregular frequency.
  double energy_mismatch = 0;
};

/// The loads of the strips on the part aft of a transverse cut x = x_c (the 3-D loads' side and
/// components, docs/loads.md: Fx Fy Fz Mx My Mz about the moment point c, per metre of wave
/// amplitude, complex at the response's encounter frequency): from each station's share of its
/// interval aft of the cut, the sectional forces f = (f_y, f_z, m_x) (m_x about y = z = 0) at x give
/// F_y = int f_y, F_z = int f_z, M_x = int (m_x - c_y f_z + c_z f_y), M_y = int (c_x - x) f_z
/// (> 0 sagging), M_z = int (x - c_x) f_y. The parts: the wave forces, the radiation, and the
/// hydrostatic rho g int dz n dl of the section's heave dz = u_z + y u_roll (body axes). With speed
/// the sectional forces are those whose integrals are the Salvesen-Tuck-Faltinsen coefficients
/// (with the transom terms at a transom): radiation f = i omega_e Z V + U (Z V)', Z = a + i b / omega_e, V the
/// section's convected velocity (-i omega_e v - U yaw, -i omega_e w + U pitch, -i omega_e roll) for
/// the section's motion u = (v, w, roll) = (sway + x yaw, heave - x pitch, roll); diffraction
/// f = h + (U / (i omega_e)) h'. On the aft part a derivative term kappa g' gives the force
/// kappa g(x_c) at the cut (g linear between stations) and the moments kappa int g_z, -kappa int g_y
/// (and at a transom the stern's end force -kappa g(x_A)).
/// Strip theory has no longitudinal force: Fx = 0, and M_y lacks the moment of the buoyancy's
/// longitudinal component in body axes (at the bow cut the residual (rho g V z_B) theta_5 part of C55).
/// Gravity and inertia are the mass distribution's (seabem::loads), added by the caller.
struct StripCutLoads {
  Eigen::Matrix<cplx, 6, 1> froude_krylov, diffraction, radiation, hydrostatic;
};

/// The hull as strip theory sees it: the sections cut from the mesh's diffracting panels once, at
/// the midpoints of options.stations equal intervals over its length, resampled to
/// options.segments_per_contour segments each; their radiation solved once per encounter frequency
/// (OpenMP over the sections) and kept, each section's a and b made symmetric (reciprocity, exact
/// for the continuous problem, holds to the discretisation error). Not thread-safe (the cache).
class StripModel {
 public:
  explicit StripModel(const Mesh& mesh, const StripOptions& options = {});
  const StripOptions& options() const { return options_; }
  const std::vector<double>& stations() const { return x_; }
  double interval() const { return dx_; }
  const std::vector<Section>& sections() const { return sections_; }
  /// With options.lewis: how many contours' area coefficients were outside the range of Lewis forms
  /// and were moved towards pi/4 (a semicircle's) until one exists, or, with no Lewis form for
  /// their breadth-draft ratio at all (very narrow end sections), kept as cut.
  int lewis_adjusted() const { return lewis_adjusted_; }
  /// Whether the hull has a transom (and options.transom_terms): its section at x_transom().
  bool has_transom() const { return transom_; }
  double x_transom() const { return x_transom_; }
  /// The x where sections() were cut: the stations, then (has_transom) just inside the transom.
  std::vector<double> section_x() const;
  /// This model with its sections replaced by `cut` (one for each of sections(), as cut: resampled
  /// or made Lewis forms here; a section with no contour is out of the water, a = b = 0), its
  /// stations, transom and Froude-Krylov rule kept: the sections on an instantaneous waterline.
  StripModel with_sections(const std::vector<Section>& cut) const;

  /// Every station's radiation at omega (rad/s), solved on first use.
  const std::vector<SectionRadiation>& radiation(double omega) const;

  /// Zero-speed strip theory (Salvesen, Tuck and Faltinsen 1970 with U = 0): the sections' sway,
  /// heave and roll coefficients integrated along x (midpoint rule over the stations):
  /// A22 = int a22, A24 = int a24, A26 = int x a22, A33 = int a33, A35 = -int x a33, A44 = int a44,
  /// A46 = int x a24, A55 = int x^2 a33, A66 = int x^2 a22 and their transposes.
  StripCoefficients coefficients(double omega) const;

  /// The sections solved at the encounter frequency omega_e = omega - k U cos(beta), signed: > 0 in
  /// head, bow and beam seas and in following seas overtaking the ship, < 0 when the ship overtakes
  /// the waves (then the sections' a and b are those of |omega_e| and their radiation potentials
  /// are conjugated: the outgoing solution for exp(-i omega_e t)); omega_e = 0 throws. The
  /// coefficients get the Salvesen-Tuck-Faltinsen speed terms (seabem/solver/stf.hpp) and, at a
  /// transom (has_transom), STF's transom terms; the excitation
  /// is the sections' Froude-Krylov and Haskind-form diffraction forces integrated along x
  /// (F2 = int f2, F3 = int f3, F4 = int f4, F5 = -int x f3, F6 = int x f2) with STF's speed term on
  /// the diffraction; the Froude-Krylov force integrated exactly between the mesh's vertex stations
  /// (2-point Gauss), the diffraction on the stations. No RAOs.
  StripResponse forces(double omega, double heading, double speed) const;
  /// forces() and the RAOs of [-omega_e^2 (M + A) - i omega_e B + C] x = F over the DOFs `dofs`
  /// (0-based, e.g. {2, 4}: heave and pitch; surge has no strip coefficients), about the origin, per
  /// metre of wave amplitude, phases relative to the wave crest at the origin.
  StripResponse response(double omega, double heading, double speed, const Eigen::Matrix<double, 6, 6>& mass,
                         const Eigen::Matrix<double, 6, 6>& stiffness, const std::vector<int>& dofs) const;

  /// The strips' loads on the part aft of x = cut with moments about `moment_point` (StripCutLoads)
  /// for the motions rao (about the origin, m/m and rad/m) of the response's wave.
  StripCutLoads cut_loads(const StripResponse& response, const Eigen::Matrix<cplx, 6, 1>& rao, double cut,
                          const Eigen::Vector3d& moment_point) const;

 private:
  StripOptions options_;
  std::vector<double> x_;
  double dx_ = 0;
  int lewis_adjusted_ = 0;
  std::vector<Section> sections_;
  /// A section as cut, resampled (or its contours' Lewis forms) for the close-fit method.
  Section prepared(const Section& cut);
  /// A station quantity at x: linear between the stations, to zero at the hull's ends (to the
  /// transom's value at a transom; g then has the transom's last).
  Eigen::Vector3cd interpolated(const std::vector<Eigen::Vector3cd>& g, double x) const;
  /// The x of section s (the stations, then the transom).
  double station_x(std::size_t s) const { return s < x_.size() ? x_[s] : x_transom_; }
  /// D with V = D x: the section's velocity with the convection at x (cut_loads).
  static Eigen::Matrix<cplx, 3, 6> convected_velocity(double x, double omega_e, double speed);
  void add_transom_terms(StripResponse& out, const SectionRadiation& stern) const;
  bool transom_ = false;
  double x_transom_ = 0;
  /// Where the transom's section is cut: just inside the stern end.
  double transom_cut_x() const { return x_transom_ + 1e-3 * dx_; }
  /// The Froude-Krylov force's rule along x: 2-point Gauss between the mesh's vertex stations (its
  /// static part is then exact, as the 3-D hydrostatics the loads add), the sections as cut there.
  Mesh mesh_;
  std::vector<double> vertex_stations_, fk_x_, fk_w_;
  std::vector<Section> fk_sections_;
  /// The Froude-Krylov force on [from, to] (6 components about c, StripCutLoads' convention).
  Eigen::Matrix<cplx, 6, 1> froude_krylov_between(const StripResponse& r, double from, double to,
                                                  const Eigen::Vector3d& c) const;
  /// The sections' radiation per |omega_e|; a copy of the model starts without it (with_sections).
  struct Cache : std::map<double, std::vector<SectionRadiation>> {
    Cache() = default;
    Cache(const Cache&) : std::map<double, std::vector<SectionRadiation>>() {}
    Cache& operator=(const Cache&) {
      clear();
      return *this;
    }
  };
  mutable Cache cache_;
};

/// The x of the stations strip theory integrates on (the midpoints of options.stations equal
/// intervals over the mesh's length) and their interval.
std::vector<double> strip_stations(const Mesh& mesh, const StripOptions& options, double* interval = nullptr);

}  // namespace seabem::strip
