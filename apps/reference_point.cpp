// SPDX-License-Identifier: GPL-3.0-or-later
#include "reference_point.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace seabem::app {
namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& d) {
  Eigen::Matrix3d m;
  m << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  return m;
}

/// The fields the tables and writers read, without the panel values.
solver::FrequencyResult coefficients_only(const solver::FrequencyResult& r) {
  solver::FrequencyResult c;
  c.omega = r.omega;
  c.wavenumber = r.wavenumber;
  c.speed = r.speed;
  c.waves = r.waves;
  c.encounter_omega = r.encounter_omega;
  c.kind = r.kind;
  c.ok = r.ok;
  c.error = r.error;
  c.added_mass = r.added_mass;
  c.damping = r.damping;
  c.froude_krylov = r.froude_krylov;
  c.diffraction = r.diffraction;
  c.excitation = r.excitation;
  c.unknowns = r.unknowns;
  c.systems = r.systems;
  c.method = r.method;
  c.iterations = r.iterations;
  c.residual = r.residual;
  return c;
}

void map_result(solver::FrequencyResult& r, const Eigen::MatrixXd& T) {
  if (!r.ok) return;
  const auto square = [&](Eigen::MatrixXd& m) {
    if (m.rows() == T.rows()) m = T.transpose() * m * T;
  };
  const auto rows = [&](Eigen::MatrixXcd& f) {
    if (f.cols() == T.rows()) f = f * T;
  };
  square(r.added_mass);
  square(r.damping);
  rows(r.froude_krylov);
  rows(r.diffraction);
  rows(r.excitation);
}

}  // namespace

std::string reference_description(const RunConfig& cfg) {
  const bool any = std::any_of(cfg.bodies.begin(), cfg.bodies.end(),
                               [](const BodySpec& b) { return b.reference_point.has_value(); });
  if (!any) return "about each body's CoG";
  std::string s;
  for (std::size_t b = 0; b < cfg.bodies.size(); ++b) {
    const BodySpec& spec = cfg.bodies[b];
    const std::string where =
        spec.reference_point ? fmt::format("({:.6g}, {:.6g}, {:.6g}) m{}", spec.reference_point->x(),
                                           spec.reference_point->y(), spec.reference_point->z(),
                                           spec.reference_yaw_deg != 0
                                               ? fmt::format(", axes turned {:g} deg about z", spec.reference_yaw_deg)
                                               : std::string())
                             : std::string("its CoG");
    s += (b ? "; " : "") + (cfg.bodies.size() > 1 ? "body '" + spec.name + "' about " : "about ") + where;
  }
  return s + " (REFP)";
}

Eigen::Matrix<double, 6, 6> rigid_body_map(const Eigen::Vector3d& d, double yaw_deg) {
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  T.block<3, 3>(0, 0) = Q;
  T.block<3, 3>(0, 3) = -cross_matrix(d) * Q;
  T.block<3, 3>(3, 3) = Q;
  return T;
}

ReportFrames report_frames(const RunConfig& cfg, const PreparedBodies& bodies) {
  ReportFrames f;
  const auto n = static_cast<Eigen::Index>(bodies.dof_count());
  f.map = f.map_inverse = Eigen::MatrixXd::Identity(n, n);
  f.stiffness = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t b = 0; b < bodies.bodies.size(); ++b) {
    const PreparedBody& pb = bodies.bodies[b];
    const BodySpec& spec = cfg.bodies[b];
    const auto o = static_cast<Eigen::Index>(6 * b);
    const Eigen::Vector3d R = spec.reference_point.value_or(pb.cog);
    f.points.push_back(R);
    f.yaw_deg.push_back(spec.reference_yaw_deg);
    if (!spec.reference_point) {
      f.stiffness.block<6, 6>(o, o) = pb.hydro.stiffness;
      continue;
    }
    f.identity = false;
    const Eigen::Matrix<double, 6, 6> T = rigid_body_map(pb.cog - R, spec.reference_yaw_deg);
    f.map.block<6, 6>(o, o) = T;
    f.map_inverse.block<6, 6>(o, o) = T.inverse();
    HydroInput hi;
    hi.rho = cfg.rho;
    hi.g = cfg.g;
    hi.mass = pb.mass;
    hi.cog = pb.cog;
    hi.reference_point = R;
    Eigen::Matrix<double, 6, 6> Q6 = Eigen::Matrix<double, 6, 6>::Zero();
    Q6.block<3, 3>(0, 0) = Q6.block<3, 3>(3, 3) = T.block<3, 3>(0, 0);
    f.stiffness.block<6, 6>(o, o) = Q6.transpose() * compute_hydrostatics(pb.wetted, hi).stiffness * Q6;
  }
  f.description = reference_description(cfg);
  return f;
}

FrequencyDatabase reported_database(const FrequencyDatabase& db, const ReportFrames& frames) {
  FrequencyDatabase out;
  out.plan = db.plan;
  out.problems = db.problems;
  out.reused = db.reused;
  out.interrupted = db.interrupted;
  for (const auto& r : db.results) {
    out.results.push_back(coefficients_only(r));
    if (!frames.identity) map_result(out.results.back(), frames.map);
  }
  for (auto [from, to] :
       {std::pair{&db.zero_frequency, &out.zero_frequency}, std::pair{&db.infinite_frequency, &out.infinite_frequency}})
    if (*from) {
      *to = coefficients_only(**from);
      if (!frames.identity) map_result(**to, frames.map);
    }
  return out;
}

Eigen::MatrixXd reported_matrix(const Eigen::MatrixXd& a, const ReportFrames& frames) {
  return frames.identity ? a : Eigen::MatrixXd(frames.map.transpose() * a * frames.map);
}

WavePairs reported_pairs(const WavePairs& pairs, const ReportFrames& frames) {
  if (frames.identity) return pairs;
  WavePairs out = pairs;
  for (auto& p : out.pairs) {
    p.added_mass = reported_matrix(p.added_mass, frames);
    p.damping = reported_matrix(p.damping, frames);
    p.excitation = p.excitation * frames.map;
  }
  return out;
}

Motions reported_motions(const Motions& m, const WavePairs& pairs, const ReportFrames& frames) {
  if (frames.identity) return m;
  const Eigen::MatrixXd Tt = frames.map_inverse.transpose();  // row form: x_ref^T = x_cog^T T^-T
  Motions out = m;
  for (auto& x : out.pair_rao) x = x * Tt;
  for (auto& x : out.frequency_rao) x = x * Tt;
  for (auto& p : out.peaks) p = {};
  for (std::size_t k = 0; k < pairs.pairs.size() && k < out.pair_rao.size(); ++k) {
    if (pairs.pairs[k].left_out) continue;
    for (Eigen::Index i = 0; i < out.pair_rao[k].size(); ++i) {
      auto& peak = out.peaks[static_cast<std::size_t>(i)];
      const double a = std::abs(out.pair_rao[k](i));
      if (a > peak.amplitude) peak = {a, pairs.pairs[k].omega, pairs.pairs[k].heading_deg};
    }
  }
  return out;
}

namespace {

io::HydroDatabase::BodySummary body_summary(const PreparedBody& b, const Eigen::Vector3d& R, double yaw_deg) {
  io::HydroDatabase::BodySummary s;
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.origin = R;
  s.yaw_deg = yaw_deg;
  s.lid_panels = static_cast<int>(b.wetted.panels_in(Zone::Lid).size());
  s.panels = b.wetted.panel_count() - s.lid_panels;
  const double tol = 1e-6 * std::max(1.0, b.hydro.waterline_length);
  for (int i = 0; i < b.wetted.panel_count(); ++i) {
    if (b.wetted.zones[static_cast<std::size_t>(i)] == Zone::Lid) continue;
    int on = 0;
    for (int k = 0; k < b.wetted.faces.cols(); ++k) on += std::abs(b.wetted.vertex(i, k).z()) < tol ? 1 : 0;
    s.waterline_panels += on >= 2 ? 1 : 0;
  }
  s.volume = b.hydro.volume;
  s.centre_of_buoyancy = Q.transpose() * (b.hydro.centre_of_buoyancy - R);
  s.cog = Q.transpose() * (b.cog - R);
  return s;
}

}  // namespace

void report_about(io::HydroDatabase& db, const ReportFrames& f, const PreparedBodies& bodies) {
  db.reference_points = f.points;
  db.reference_description = f.description;
  db.hydrostatic_stiffness = f.stiffness;
  db.body_summaries.clear();
  for (std::size_t b = 0; b < bodies.bodies.size(); ++b)
    db.body_summaries.push_back(body_summary(bodies.bodies[b], f.points[b], f.yaw_deg[b]));
  if (f.identity) return;
  const Eigen::MatrixXd& T = f.map;
  for (auto& r : db.results) map_result(r, T);
  for (auto* lim : {&db.zero_frequency, &db.infinite_frequency})
    if (*lim) map_result(**lim, T);
  for (auto& q : db.speed_pairs)
    if (q.ok) q.added_mass = reported_matrix(q.added_mass, f), q.damping = reported_matrix(q.damping, f);
  const Eigen::MatrixXd Tt = f.map_inverse.transpose();
  for (auto& x : db.raos) x = x * Tt;
  if (db.mass_matrix.rows() == T.rows()) db.mass_matrix = reported_matrix(db.mass_matrix, f);
  if (db.external_stiffness.rows() == T.rows()) db.external_stiffness = reported_matrix(db.external_stiffness, f);
}

}  // namespace seabem::app
