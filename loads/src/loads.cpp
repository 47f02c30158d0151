// SPDX-License-Identifier: GPL-3.0-or-later
// Sectional loads at cuts: exact split of the panels at the cutting plane, the panel integrals of
// the first-order pressure on one side, the part's weight and inertia. Theory: docs/loads.md.
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "loads_detail.hpp"
#include "seabem/error.hpp"
#include "seabem/loads/loads.hpp"

namespace seabem::loads {
namespace {

const cplx I(0.0, 1.0);

Eigen::Matrix3d skew(const Vec3& r) {
  Eigen::Matrix3d s;
  s << 0, -r(2), r(1), r(2), 0, -r(0), -r(1), r(0), 0;
  return s;
}

/// The kept half-space of a cut and side.
detail::Clip clip_of(const Cut& cut, Side side) {
  return {cut.kind == Cut::Kind::Transverse ? 0 : 1, cut.position, side == Side::Negative};
}

/// x-extent (m) of the vertices on z = 0 of the panels (all vertices if none lies there).
std::pair<double, double> waterline_extent(const Mesh& hull, const std::vector<int>& panels) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, alo = lo, ahi = -lo, zlo = lo, zhi = -lo;
  for (int f : panels)
    for (int k = 0; k < hull.vertex_count(f); ++k) {
      const Vec3 v = hull.vertex(f, k);
      zlo = std::min(zlo, v.z());
      zhi = std::max(zhi, v.z());
    }
  const double tol = 1e-9 * std::max(1.0, zhi - zlo);
  for (int f : panels)
    for (int k = 0; k < hull.vertex_count(f); ++k) {
      const Vec3 v = hull.vertex(f, k);
      alo = std::min(alo, v.x());
      ahi = std::max(ahi, v.x());
      if (std::abs(v.z()) <= tol) lo = std::min(lo, v.x()), hi = std::max(hi, v.x());
    }
  if (!(hi > lo)) return {alo, ahi};
  return {lo, hi};
}

/// (F, M) first-order moment r x F of a force at r about c, as a 6-vector.
Vector6 wrench(const Vec3& force, const Vec3& arm) {
  Vector6 w;
  w << force, arm.cross(force);
  return w;
}

/// Adds one piece's first-order hydrostatic load per unit motion to H (6 x 6, columns heave, roll,
/// pitch; moments about c). The pressure -rho g dz with dz = X3 + theta_x (y - y0) - theta_y (x - x0)
/// is linear in position, so its load rho g int dz (n, (r - c) x n) dA is exact from the piece's
/// area moments about c: with d = c - r0, int (y - y0) dA = first_y + d_y area and
/// int (y - y0) (r - c) dA = second e_y + d_y first (x alike).
void add_hydrostatic_piece(Matrix6& H, const detail::PieceMoments& pm, const Vec3& n, const Vec3& d, double rg) {
  const auto add = [&](int col, double sign, double moment0, const Vec3& moment1) {
    H.col(col).head<3>() += sign * rg * moment0 * n;
    H.col(col).tail<3>() += sign * rg * moment1.cross(n);
  };
  add(2, 1.0, pm.area, pm.first);
  add(3, 1.0, pm.first.y() + d.y() * pm.area, pm.second.col(1) + d.y() * pm.first);
  add(4, -1.0, pm.first.x() + d.x() * pm.area, pm.second.col(0) + d.x() * pm.first);
}

}  // namespace

void clip_polygon(const Polygon& poly, int axis, double value, Polygon& below, Polygon& above) {
  below.clear();
  above.clear();
  const std::size_t n = poly.size();
  bool all_on = true;
  for (const Vec3& p : poly) all_on = all_on && p[axis] == value;
  if (all_on) {
    below = poly;
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = poly[i];
    const Vec3& q = poly[(i + 1) % n];
    const double dp = p[axis] - value, dq = q[axis] - value;
    if (dp <= 0) below.push_back(p);
    if (dp >= 0) above.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
      // Interpolate from the lower endpoint so that an edge shared by two panels gives the same
      // point whichever way it is traversed; put the point exactly on the plane.
      const Vec3& lo = dp < 0 ? p : q;
      const Vec3& hi = dp < 0 ? q : p;
      const double t = (value - lo[axis]) / (hi[axis] - lo[axis]);
      Vec3 x = lo + t * (hi - lo);
      x[axis] = value;
      below.push_back(x);
      above.push_back(x);
    }
  }
  if (below.size() < 3) below.clear();
  if (above.size() < 3) above.clear();
}

double polygon_area(const Polygon& poly) {
  Vec3 s = Vec3::Zero();
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) s += (poly[i] - poly[0]).cross(poly[i + 1] - poly[0]);
  return 0.5 * s.norm();
}

const std::array<std::string, 6>& component_names(Cut::Kind kind) {
  static const std::array<std::string, 6> transverse{"longitudinal force",      "horizontal shear force",
                                                     "vertical shear force",    "torsion moment",
                                                     "vertical bending moment", "horizontal bending moment"};
  static const std::array<std::string, 6> longitudinal{"longitudinal force",      "transverse (split) force",
                                                       "vertical shear force",    "transverse bending moment",
                                                       "pitch-connecting moment", "yaw-splitting moment"};
  return kind == Cut::Kind::Transverse ? transverse : longitudinal;
}

Cut transverse_cut_at_fraction(const Mesh& hull, double fraction, const std::vector<int>& panels) {
  const auto [lo, hi] = waterline_extent(hull, detail::panel_list(hull, panels));
  Cut c;
  c.kind = Cut::Kind::Transverse;
  c.position = lo + fraction * (hi - lo);
  std::ostringstream s;
  s << "x/L=" << fraction;
  c.name = s.str();
  return c;
}

std::vector<Cut> evenly_spaced_cuts(const Mesh& hull, int count, const std::vector<int>& panels) {
  SEABEM_REQUIRE(count >= 1, "evenly_spaced_cuts: need at least one cut");
  std::vector<Cut> cuts;
  for (int i = 0; i < count; ++i) cuts.push_back(transverse_cut_at_fraction(hull, (i + 0.5) / count, panels));
  return cuts;
}

std::vector<Cut> load_distribution_cuts(const Mesh& hull, int count, const std::vector<int>& panels) {
  return evenly_spaced_cuts(hull, count, panels);
}

// ---- LoadModel ---------------------------------------------------------------------------------

LoadModel::LoadModel(const solver::Solver& solver, int body, const Vec3& reference_point, MassDistribution mass,
                     std::vector<Cut> cuts, LoadSettings settings)
    : LoadModel(solver.hull_mesh(), solver.hull_body(), body, reference_point, std::move(mass), std::move(cuts), [&] {
        settings.rho = solver.settings().rho;
        settings.g = solver.settings().g;
        return settings;
      }()) {
  m_terms_ = solver.m_terms().middleCols(6 * body, 6);
}

LoadModel::LoadModel(const Mesh& hull, const Eigen::VectorXi& hull_body, int body, const Vec3& reference_point,
                     MassDistribution mass, std::vector<Cut> cuts, LoadSettings settings)
    : hull_(hull),
      body_(body),
      reference_point_(reference_point),
      mass_(std::move(mass)),
      cuts_(std::move(cuts)),
      settings_(settings) {
  SEABEM_REQUIRE(hull_body.size() == hull.panel_count(), "LoadModel: hull_body needs one label per hull panel");
  SEABEM_REQUIRE(body >= 0, "LoadModel: negative body index");
  dof_count_ = 6 * (hull_body.size() > 0 ? hull_body.maxCoeff() + 1 : 1);
  for (int f = 0; f < hull.panel_count(); ++f)
    if (hull_body(f) == body && hull.areas(f) > 0) body_panels_.push_back(f);
  SEABEM_REQUIRE(!body_panels_.empty(), "LoadModel: body " + std::to_string(body) + " has no panels");

  // Default moment points. Transverse: y of the wetted section's centroid, from the divergence
  // theorem on the aft part (closed by the section): int_sec f(y, z) dA = -int_{x<c} f n_x dS.
  // Longitudinal: x of the centre of buoyancy, V x_B = int x z n_z dS (closed by z = 0).
  double vol = 0, xvol = 0;
  for (int f : body_panels_)
    detail::for_each_piece(hull_, f, {}, [&](const Vec3& n, const Polygon& poly) {
      const detail::PieceMoments pm = detail::moments(poly, n, Vec3::Zero());
      vol += n.z() * pm.first.z();
      xvol += n.z() * pm.second(0, 2);
    });
  const double x_b = vol > 0 ? xvol / vol : reference_point.x();
  for (Cut& c : cuts_) {
    if (c.moment_point) continue;
    if (c.kind == Cut::Kind::Transverse) {
      double area = 0, ya = 0;
      const detail::Clip aft{0, c.position, true};
      for (int f : body_panels_)
        detail::for_each_piece(hull_, f, std::span(&aft, 1), [&](const Vec3& n, const Polygon& poly) {
          const detail::PieceMoments pm = detail::moments(poly, n, Vec3::Zero());
          area -= n.x() * pm.area;
          ya -= n.x() * pm.first.y();
        });
      const double y = std::abs(area) > 1e-12 ? ya / area : reference_point.y();
      c.moment_point = Vec3(c.position, y, settings_.neutral_axis_z);
    } else {
      c.moment_point = Vec3(x_b, c.position, settings_.neutral_axis_z);
    }
  }
  for (const Cut& c : cuts_) sections_.push_back(make_section(c, settings_.side, false));
  Cut all;
  all.moment_point = reference_point_;
  whole_ = make_section(all, Side::Negative, true);
  if (whole_.part_mass.mass > 0) mass_inverse_ = mass_matrix().ldlt().solve(Matrix6::Identity());
}

LoadModel::Section LoadModel::make_section(const Cut& cut, Side side, bool whole_body) const {
  Section s;
  const Vec3 c = *cut.moment_point;
  const detail::Clip clip = clip_of(cut, side);
  const std::span<const detail::Clip> clips =
      whole_body ? std::span<const detail::Clip>() : std::span<const detail::Clip>(&clip, 1);
  const double rg = settings_.rho * settings_.g;
  std::vector<double> weights;
  std::vector<Vec3> firsts;
  for (int f : body_panels_) {
    const bool whole = whole_body || detail::panel_inside(hull_, f, clips);
    double area = 0;  // of the pieces (sum of the triangle pieces' areas)
    Vec3 first = Vec3::Zero();
    double tri_area = 0;  // of the panel's two triangles
    detail::for_each_piece(hull_, f, clips, [&](const Vec3& n, const Polygon& poly) {
      const detail::PieceMoments pm = detail::moments(poly, n, c);
      area += pm.area;
      first += pm.first;
      // Still-water pressure -rho g z, z = c_z + (r - c)_z: F = rho g n int z dA, M = rho g int z (r - c) dA x n.
      const double iz = c.z() * pm.area + pm.first.z();
      const Vec3 izr = c.z() * pm.first + pm.second.col(2);
      s.still_water_pressure.head<3>() += rg * iz * n;
      s.still_water_pressure.tail<3>() += rg * izr.cross(n);
      // First-order hydrostatic pressure -rho g dz, integrated exactly over the piece (dz linear in
      // position). Over the whole body these are the integrals of compute_hydrostatics on the same
      // triangles, so restoring_matrix() is its stiffness to rounding (docs/loads.md).
      add_hydrostatic_piece(s.hydrostatic, pm, n, c - reference_point_, rg);
    });
    if (!whole && area <= 0) continue;
    // Dynamic pressure is constant on a panel: the piece weights are the piece areas scaled so that
    // the whole panel has its stored area and centroid (update_geometry: triangles (v0 v1 v2), (v0 v2 v3)).
    double w;
    Vec3 m;
    if (whole) {
      w = hull_.areas(f);
      m = w * (hull_.centroid(f) - c);
    } else {
      const int nt = hull_.is_triangle(f) ? 1 : 2;
      for (int t = 0; t < nt; ++t)
        tri_area +=
            0.5 *
            (hull_.vertex(f, t + 1) - hull_.vertex(f, 0)).cross(hull_.vertex(f, t + 2) - hull_.vertex(f, 0)).norm();
      if (!(tri_area > 0)) continue;
      const double scale = hull_.areas(f) / tri_area;
      w = scale * area;
      m = scale * first;
    }
    s.panels.push_back(f);
    weights.push_back(w);
    firsts.push_back(m);
  }
  const int k = static_cast<int>(s.panels.size());
  s.weights = Eigen::Map<const Eigen::VectorXd>(weights.data(), k);
  s.weighted_normals.resize(k, 6);
  for (int i = 0; i < k; ++i) {
    const Vec3 n = hull_.normal(s.panels[static_cast<std::size_t>(i)]);
    s.weighted_normals.row(i).head<3>() = (weights[static_cast<std::size_t>(i)] * n).transpose();
    s.weighted_normals.row(i).tail<3>() = firsts[static_cast<std::size_t>(i)].cross(n).transpose();
  }
  s.part_mass = whole_body ? mass_properties(mass_) : mass_properties(mass_, cut, side);
  return s;
}

namespace {

/// Load per unit motion (about r0) of the part's weight in body axes: -theta x W, moment about c.
Matrix6 gravity_matrix(const MassProperties& p, const Vec3& c, double g) {
  Matrix6 G = Matrix6::Zero();
  if (p.mass == 0) return G;
  const double w = p.mass * g;
  G.col(3) = wrench(Vec3(0, -w, 0), p.cog - c);  // roll theta_x
  G.col(4) = wrench(Vec3(w, 0, 0), p.cog - c);   // pitch theta_y
  return G;
}

/// Appends the (single) row of `one` to every load matrix of `all`.
void append_row(CutLoads& all, const CutLoads& one) {
  for (auto [a, b] : {std::pair{&all.load, &one.load},
                      {&all.froude_krylov, &one.froude_krylov},
                      {&all.diffraction, &one.diffraction},
                      {&all.radiation, &one.radiation},
                      {&all.hydrostatic, &one.hydrostatic},
                      {&all.gravity, &one.gravity},
                      {&all.inertia, &one.inertia},
                      {&all.frame_rotation, &one.frame_rotation},
                      {&all.external, &one.external}}) {
    a->conservativeResize(a->rows() + 1, Eigen::NoChange);
    a->bottomRows(1) = *b;
  }
}

/// Motion of the point c from the motion about r0: X_t(c) = X_t + theta x (c - r0).
Matrix6 transport(const Vec3& c, const Vec3& r0) {
  Matrix6 T = Matrix6::Identity();
  T.topRightCorner<3, 3>() = -skew(c - r0);
  return T;
}

}  // namespace

Matrix6 LoadModel::restoring_matrix() const {
  return -(whole_.hydrostatic + gravity_matrix(whole_.part_mass, reference_point_, settings_.g));
}

Matrix6 LoadModel::mass_matrix() const { return loads::mass_matrix(mass_, reference_point_); }

CutLoads LoadModel::cut_loads(std::size_t ci, const solver::WavePressures& p, const Eigen::RowVectorXcd& rao,
                              const Eigen::RowVectorXcd& external) const {
  const Section& s = sections_[ci];
  const Vec3 c = *cuts_[ci].moment_point;
  const double w = p.omega_e;
  CutLoads L;
  L.cut = cuts_[ci];
  L.side = settings_.side;
  L.part_mass = s.part_mass;
  const int k = static_cast<int>(s.panels.size());
  // Panel pressures of the part: incident, diffraction, radiation sum_j P_j X_j (P per unit displacement).
  Eigen::VectorXcd pi(k), pd(k), pr(k);
  for (int i = 0; i < k; ++i) {
    const int f = s.panels[static_cast<std::size_t>(i)];
    pi(i) = p.incident(f);
    pd(i) = p.diffraction(f);
    pr(i) = p.radiation.row(f).cwiseProduct(rao).sum();
  }
  const Eigen::MatrixXcd Nt = s.weighted_normals.transpose().cast<cplx>();  // 6 x K
  L.froude_krylov = -(Nt * pi).transpose();
  L.diffraction = -(Nt * pd).transpose();
  L.radiation = -(Nt * pr).transpose();
  if (p.radiation_m.size()) {  // Tuck form: the m-term part of each panel's force
    SEABEM_REQUIRE(m_terms_.rows() == hull_.panel_count(), "loads: Tuck-form pressures need the solver's m-terms");
    for (int i = 0; i < k; ++i) {
      const int f = s.panels[static_cast<std::size_t>(i)];
      const Eigen::RowVectorXcd m = (s.weights(i) * m_terms_.row(f)).cast<cplx>();
      L.diffraction.row(0) -= p.diffraction_m(f) * m;
      L.radiation.row(0) -= p.radiation_m.row(f).cwiseProduct(rao).sum() * m;
    }
  }
  const Eigen::RowVectorXcd x = rao.segment(6 * body_, 6);  // this body's motions
  L.hydrostatic = x * s.hydrostatic.transpose().cast<cplx>();
  L.gravity = x * gravity_matrix(s.part_mass, c, settings_.g).transpose().cast<cplx>();
  const MassProperties& pm = s.part_mass;
  const Matrix6 Mc = pm.mass > 0 ? solver::rigid_body_mass_matrix(pm.mass, pm.cog, pm.inertia, c) : Matrix6::Zero();
  L.inertia = (w * w) * (x * (Mc * transport(c, reference_point_)).transpose().cast<cplx>());
  L.still_water = s.still_water_pressure + wrench(Vec3(0, 0, -pm.mass * settings_.g), pm.cog - c);
  L.frame_rotation = Eigen::MatrixXcd::Zero(1, 6);
  if (settings_.frame == Frame::Inertial) {
    // Earth axes: R L_body with R = I + skew(theta): adds theta x (still-water force, moment). The
    // products are written with the real skew matrices (Eigen's cross conjugates complex vectors).
    const Eigen::Vector3cd th = x.tail<3>().transpose();
    L.frame_rotation.leftCols<3>() = (-skew(L.still_water.head<3>()).cast<cplx>() * th).transpose();
    L.frame_rotation.rightCols<3>() = (-skew(L.still_water.tail<3>()).cast<cplx>() * th).transpose();
  }
  // External damping and stiffness act on the whole body: the part carries the share its mass
  // would need to be accelerated by them, so that the parts balance and the whole body has none left.
  L.external = Eigen::MatrixXcd::Zero(1, 6);
  if (external.size() == 6)
    L.external = external * (Mc * transport(c, reference_point_) * mass_inverse_).transpose().cast<cplx>();
  L.load = L.froude_krylov + L.diffraction + L.radiation + L.hydrostatic + L.gravity + L.inertia + L.frame_rotation +
           L.external;
  return L;
}

FrequencyLoads LoadModel::evaluate(const solver::WavePressures& p, const Eigen::RowVectorXcd& rao,
                                   const Eigen::RowVectorXcd& external) const {
  const int n = hull_.panel_count();
  SEABEM_REQUIRE(rao.size() == dof_count_, "loads: the RAOs need " + std::to_string(dof_count_) + " columns");
  SEABEM_REQUIRE(p.radiation.rows() == n && p.radiation.cols() == dof_count_ && p.incident.size() == n &&
                     p.diffraction.size() == n,
                 "loads: the pressures do not match the hull (SolverSettings::keep_panel_values)");
  FrequencyLoads out;
  out.omega = p.omega_e;
  SEABEM_REQUIRE(external.size() == 0 || external.size() == 6, "loads: the external force has 6 components");
  for (std::size_t ci = 0; ci < cuts_.size(); ++ci) out.cuts.push_back(cut_loads(ci, p, rao, external));
  return out;
}

FrequencyLoads LoadModel::evaluate(const solver::FrequencyResult& r, const Eigen::MatrixXcd& rao) const {
  SEABEM_REQUIRE(r.ok, "loads: the frequency failed: " + r.error);
  const int rows = static_cast<int>(rao.rows());
  SEABEM_REQUIRE(rows == static_cast<int>(r.encounter_omega.size()),
                 "loads: one RAO row per excitation row of the result is needed");
  std::vector<FrequencyLoads> each;
  for (int h = 0; h < rows; ++h) each.push_back(evaluate(solver::wave_pressures(r, h), rao.row(h)));
  return stack_rows(r.omega, each);
}

FrequencyLoads LoadModel::stack_rows(double omega, std::span<const FrequencyLoads> rows) {
  FrequencyLoads out;
  out.omega = omega;
  for (std::size_t h = 0; h < rows.size(); ++h) {
    if (h == 0) out.cuts = rows[0].cuts;
    for (std::size_t c = 0; h > 0 && c < rows[h].cuts.size(); ++c) append_row(out.cuts[c], rows[h].cuts[c]);
  }
  return out;
}

std::vector<FrequencyLoads> LoadModel::evaluate(std::span<const solver::FrequencyResult> results,
                                                std::span<const Eigen::MatrixXcd> raos) const {
  SEABEM_REQUIRE(results.size() == raos.size(), "loads: one RAO array per frequency result is needed");
  std::vector<FrequencyLoads> out;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].ok) out.push_back(evaluate(results[i], raos[i]));
  return out;
}

Eigen::MatrixXcd nondimensional(const Eigen::MatrixXcd& load, double rho, double g, double volume, double length) {
  SEABEM_REQUIRE(load.cols() == 6, "nondimensional: loads need 6 columns");
  SEABEM_REQUIRE(volume > 0 && length > 0, "nondimensional: volume and length must be positive");
  Eigen::MatrixXcd out = load / (rho * g * volume);
  out.leftCols(3) *= length;
  return out;
}

std::string loads_csv(std::span<const FrequencyLoads> loads, std::span<const double> headings) {
  std::ostringstream s;
  s << "# seabem sectional loads: exp(-i omega t), phase (lag, deg) relative to the incident wave at the origin,\n"
       "# per metre of wave amplitude (N/m, N m/m), heading = direction of propagation (deg)\n";
  s << "omega,heading_deg,cut,kind,position,component,re,im,abs,phase_deg\n";
  s << std::setprecision(10);
  for (const FrequencyLoads& fl : loads)
    for (const CutLoads& c : fl.cuts)
      for (int h = 0; h < c.load.rows(); ++h)
        for (int j = 0; j < 6; ++j) {
          const cplx v = c.load(h, j);
          const double hd = h < static_cast<int>(headings.size())
                                ? headings[static_cast<std::size_t>(h)] * 180.0 / std::numbers::pi
                                : 0.0;
          s << fl.omega << ',' << hd << ",\"" << c.cut.name << "\","
            << (c.cut.kind == Cut::Kind::Transverse ? "transverse" : "longitudinal") << ',' << c.cut.position << ",\""
            << component_names(c.cut.kind)[static_cast<std::size_t>(j)] << "\"," << v.real() << ',' << v.imag() << ','
            << std::abs(v) << ',' << std::arg(v) * 180.0 / std::numbers::pi << '\n';
        }
  return s.str();
}

}  // namespace seabem::loads
