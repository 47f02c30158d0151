// SPDX-License-Identifier: GPL-3.0-or-later
// The pseudo-nonlinear strip theory's table (strip_nonlinear.hpp).
#include "strip_nonlinear.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "reference_point.hpp"
#include "run_outputs.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/error.hpp"
#include "seabem/strip/nonlinear.hpp"

namespace seabem::app {
namespace {

using io::CsvTable;
using cplx = std::complex<double>;
constexpr double kDeg = std::numbers::pi / 180;

/// M, C (+ C_ext) and B_ext of the motion system (about the CoG) about the origin, where the strip
/// model's coefficients are: with x_0 = T x_G, K_0 = T^-T K_G T^-1.
struct OriginMatrices {
  Eigen::Matrix<double, 6, 6> mass, stiffness, damping;
};
OriginMatrices about_origin(const MotionSystem& s, const Eigen::Vector3d& cog) {
  const Eigen::Matrix<double, 6, 6> inv = rigid_body_map(cog, 0.0);  // T^-1 (T = rigid_body_map(-cog))
  const auto moved = [&](const Eigen::MatrixXd& k) -> Eigen::Matrix<double, 6, 6> {
    if (k.size() == 0) return Eigen::Matrix<double, 6, 6>::Zero();
    return inv.transpose() * k.topLeftCorner<6, 6>() * inv;
  };
  const Eigen::MatrixXd c_ext = s.external_stiffness.size() ? s.external_stiffness : Eigen::MatrixXd::Zero(6, 6);
  return {moved(s.mass), moved(s.stiffness + c_ext), moved(s.external_damping)};
}

std::vector<std::string> header_lines(const RunConfig& cfg, const strip::StripModel& model, int steps) {
  std::vector<std::string> h = output_header(
      cfg,
      "pseudo-nonlinear strip theory: heave (m/m) and pitch (rad/m; amplitude_deg deg/m) per metre of wave "
      "amplitude, about the CoG",
      1);
  h.push_back(fmt::format(
      "the sections ({} stations) on the instantaneous waterline (the wave, the motions and their mean) at {} phase "
      "steps per encounter period: their added mass, damping (with the speed terms) and Haskind diffraction force "
      "averaged over the period, the Froude-Krylov and hydrostatic pressure rho g (eta Z(z_s) - z) (Wheeler "
      "stretching) integrated on the wetted hull; first harmonic of the motions by harmonic balance, mean = the "
      "waves' mean heave (m, + up) and pitch (rad, + bow down) (docs/strip.md)",
      model.stations().size(), steps));
  h.push_back(
      "wave_amplitude: m; amplitude, phase_deg, re, im: the motion's first harmonic per metre of wave "
      "amplitude, phase relative to the wave crest at the origin, exp(-i omega_e t); linear_*: the linear "
      "strip theory's RAO (the limit of a vanishing amplitude); converged: 1 when the iteration met its "
      "tolerances (an outer iteration changing the motions by less than 1e-4 of the amplitude)");
  return h;
}

/// The table's two rows (heave, pitch about the CoG) of one case.
void add_rows(CsvTable& t, const strip::PseudoNonlinearResponse& r, double heading_deg, double x_g,
              const std::vector<std::string>& names) {
  // About the CoG: heave_G = heave_0 - x_G pitch (the pitch the same).
  const cplx heave = r.rao(2) - x_g * r.rao(4), heave_lin = r.linear_rao(2) - x_g * r.linear_rao(4);
  const std::array<std::tuple<int, cplx, cplx, double>, 2> rows{
      std::tuple{2, heave, heave_lin, r.sinkage - x_g * r.trim}, std::tuple{4, r.rao(4), r.linear_rao(4), r.trim}};
  for (const auto& [dof, x, lin, mean] : rows) {
    const bool rot = is_rotation(dof);
    t.row({CsvTable::num(r.omega), CsvTable::num(r.omega_e), CsvTable::num(heading_deg), CsvTable::num(r.speed),
           CsvTable::num(r.amplitude), names[static_cast<std::size_t>(dof)], CsvTable::num(std::abs(x)),
           CsvTable::num(std::arg(x) / kDeg), CsvTable::num(x.real()), CsvTable::num(x.imag()), rot ? "rad/m" : "m/m",
           CsvTable::num((rot ? 1 / kDeg : 1.0) * std::abs(x)), CsvTable::num(std::abs(lin)),
           CsvTable::num(std::arg(lin) / kDeg), CsvTable::num(mean), rot ? "rad" : "m", r.converged ? "1" : "0",
           std::to_string(r.outer_iterations)});
  }
}

/// The head and following seas of the deck (a warning when it has others).
std::vector<double> head_and_following(const RunConfig& cfg, std::vector<std::string>& warnings) {
  std::vector<double> headings;
  for (const double h : cfg.headings_deg)
    if (std::abs(std::sin(h * kDeg)) < 1e-9) headings.push_back(h);
  if (headings.size() < cfg.headings_deg.size())
    warnings.push_back(
        "PNLA: the pseudo-nonlinear strip theory takes the head and following seas of DIRN (0 and 180 "
        "deg); the other headings are left out of pseudo_nonlinear.csv");
  return headings;
}

}  // namespace

PseudoNonlinearTable pseudo_nonlinear_table(const RunConfig& cfg, const PreparedBodies& bodies,
                                            const strip::StripModel& model, const MotionSystem& system,
                                            const std::vector<double>& omegas, std::vector<std::string>& warnings,
                                            const std::function<void(int, int, double)>& progress,
                                            const std::function<bool()>& stop) {
  const PreparedBody& body = bodies.bodies.front();
  strip::PseudoNonlinearOptions o;
  o.phase_steps = cfg.pseudo_nonlinear_steps;
  const strip::PseudoNonlinearStrip nl(model, body.all_zones, o);
  const OriginMatrices m = about_origin(system, body.cog);
  const auto names = dof_names(bodies.names());
  PseudoNonlinearTable out{CsvTable(header_lines(cfg, model, o.phase_steps),
                                    {"omega", "omega_e", "heading_deg", "speed", "wave_amplitude", "dof", "amplitude",
                                     "phase_deg", "re", "im", "unit", "amplitude_deg", "linear_amplitude",
                                     "linear_phase_deg", "mean", "mean_unit", "converged", "iterations"})};
  const std::vector<double> headings = head_and_following(cfg, warnings);
  out.total = static_cast<int>(omegas.size() * headings.size() * cfg.pseudo_nonlinear_amplitudes.size());
  int unconverged = 0, submerged = 0;
  for (const double w : omegas)
    for (const double h : headings)
      for (const double a : cfg.pseudo_nonlinear_amplitudes) {
        if (stop()) {
          out.interrupted = true;
          break;
        }
        try {
          const strip::PseudoNonlinearResponse r =
              nl.response(w, h * kDeg, cfg.speed, a, m.mass, m.stiffness, m.damping);
          unconverged += !r.converged;
          add_rows(out.table, r, h, body.cog.x(), names);
        } catch (const Error&) {
          ++submerged;  // the deck under water, or a wave keeping pace with the ship
        }
        progress(++out.solved, out.total, w);
      }
  if (unconverged)
    warnings.push_back(
        fmt::format("PNLA: {} of the pseudo-nonlinear responses did not converge (converged = 0 in "
                    "pseudo_nonlinear.csv)",
                    unconverged));
  if (submerged)
    warnings.push_back(
        fmt::format("PNLA: {} (frequency, heading, amplitude) cases left out: the deck goes under water "
                    "(the wave and the motions too large for the freeboard) or the encounter frequency "
                    "vanishes",
                    submerged));
  if (out.interrupted)
    out.table.add_header(
        fmt::format("interrupted after {} of {} (frequency, heading, amplitude) cases: the rows "
                    "are the cases solved before it",
                    out.solved, out.total));
  return out;
}

}  // namespace seabem::app
