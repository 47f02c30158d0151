// SPDX-License-Identifier: GPL-3.0-or-later
// The CSV tables of a run (run_outputs.hpp).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "reference_point.hpp"
#include "run_outputs.hpp"
#include "seabem/core/dofs.hpp"
#include "database.hpp"
#include "seabem/version.hpp"

namespace seabem::app {
namespace {

using io::CsvTable;
/// Degrees of an angle in radians, rounded as the tables always were.
double degrees(double rad) { return rad * 180 / std::numbers::pi; }

}  // namespace

std::string provenance(const RunConfig& cfg) {
  std::string inputs = "unavailable (a mesh file could not be read)";
  try {
    inputs = fingerprint(cfg);
  } catch (const std::exception&) {
  }
  if (cfg.method == RunConfig::Method::Strip)
    return fmt::format(
        "provenance: {}; method: strip theory (2-D close-fit sections{} with an interior lid, the {} 2-D Green "
        "function, Salvesen-Tuck-Faltinsen speed terms; docs/strip.md); hydrodynamic inputs fingerprint {}",
        build_id(), cfg.strip_lewis ? " on Lewis forms" : "", std::isinf(cfg.depth) ? "deep-water" : "finite-depth",
        inputs);
  return fmt::format(
      "provenance: {}; Green function: {} water (free-surface wave term, Rankine part with its images); solver: "
      "SOLV {} (compression tolerance {:g}), ILID {}, SYMM {}, FSFL {}, speed pressure {}; hydrodynamic inputs "
      "fingerprint {} (deck and meshes, the --resume key)",
      build_id(), std::isinf(cfg.depth) ? "deep" : "finite-depth", deck_word(cfg.operator_mode),
      cfg.compression_tolerance, deck_word(cfg.lid), cfg.symmetry, deck_word(cfg.steady_flow),
      deck_word(cfg.speed_pressure), inputs);
}

std::vector<std::string> output_title(const RunConfig& cfg, const std::string& what) {
  return {fmt::format("{} {} — job '{}' {}", build_id(), what, cfg.job, cfg.title.empty() ? "" : "(" + cfg.title + ")"),
          fmt::format("deck: {}", cfg.deck.string()), provenance(cfg)};
}

std::vector<std::string> output_header(const RunConfig& cfg, const std::string& what, int bodies) {
  std::vector<std::string> h = output_title(cfg, what);
  h.insert(h.end(),
           {"units: SI (kg, m, s, N, rad); headings in degrees = direction of wave PROPAGATION (0 = along +x, 180 = "
            "head seas, 90 = towards +y)",
            "axes: x forward, y port, z up, origin on the mean free surface; DOFs surge sway heave roll pitch yaw " +
                reference_description(cfg),
            "time dependence: exp(-i omega t) (phases are lags, as Capytaine); phase reference: incident wave crest at "
            "the origin (0,0,0)",
            fmt::format("rho = {} kg/m^3, g = {} m/s^2, depth = {}", cfg.rho, cfg.g,
                        std::isinf(cfg.depth) ? std::string("inf") : fmt::format("{} m", cfg.depth))});
  if (panel_speed(cfg))
    h.push_back(fmt::format(
        "forward speed U = {} m/s along +x: axes moving with the ship; each (omega, heading) row is a complex "
        "amplitude for exp(-i omega_e t), omega_e = omega - k U cos(heading) (signed), phase reference the incident "
        "wave elevation at the moving origin",
        cfg.speed));
  if (bodies > 1)
    h.push_back(fmt::format("DOF names: <body>{}Surge .. <body>{}Yaw for the {} bodies (docs/conventions.md)",
                            kDofSeparator, kDofSeparator, bodies));
  return h;
}

std::vector<std::string> fixed_body_lines(const PreparedBodies& bodies) {
  std::vector<std::string> out;
  for (const auto& b : bodies.bodies)
    if (b.spec.fixed)
      out.push_back(fmt::format(
          "body '{}' is held fixed (FIXD): it has no motion DOFs, its rows are zero by constraint (not a computed "
          "motion); it still diffracts and radiates, so the other bodies' RAOs include its presence",
          b.spec.name));
  return out;
}

namespace {

/// A row source of the coefficient and excitation tables: the wave of a pair (or, at zero speed and
/// for FSCO STF / NONE, of a frequency), its encounter frequency and the row of its solution.
struct TableRow {
  const solver::FrequencyResult* result = nullptr;
  double omega = 0, wavenumber = 0, omega_e = 0, heading_deg = 0;
  int row = 0;
  std::size_t heading = 0;
};

/// FSCO PANEL at speed: one entry per solved pair (A, B and F at its own encounter frequency);
/// otherwise one per successful frequency (heading -1: all), the zero-speed solution.
std::vector<TableRow> table_rows(const RunConfig& cfg, const FrequencyDatabase& db, bool per_heading) {
  std::vector<TableRow> out;
  if (db.plan) {
    for (const auto& q : db.plan->pairs) {
      const auto k = static_cast<std::size_t>(q.problem);
      if (q.problem < 0 || k >= db.results.size() || !db.results[k].ok) continue;
      out.push_back({&db.results[k], q.omega, q.wavenumber, q.omega_e, cfg.headings_deg[q.heading], q.row, q.heading});
    }
    return out;
  }
  for (const auto& r : db.results) {
    if (!r.ok) continue;
    for (std::size_t h = 0; h < (per_heading ? cfg.headings_deg.size() : 1); ++h)
      out.push_back(
          {&r, r.omega, r.wavenumber, r.omega, per_heading ? cfg.headings_deg[h] : 0.0, static_cast<int>(h), h});
  }
  return out;
}

}  // namespace

io::CsvTable coefficients_table(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& db) {
  const int nb = static_cast<int>(bodies.bodies.size()), n = bodies.dof_count();
  const auto names = dof_names(bodies.names());
  const bool speed = db.plan.has_value();
  std::vector<std::string> header = output_header(cfg, "added mass and radiation damping", nb);
  header.push_back(
      speed ? "forward speed (FSCO PANEL): one block per (omega, heading), the coefficients of its encounter frequency "
              "encounter_omega (|omega - k U cos(heading)|-solved, the sign of omega_e given)"
            : "zero speed: one block per wave frequency (encounter_omega = omega, forward_speed = 0; FSCO STF / NONE "
              "runs interpolate these at |omega_e|, see rao.csv)");
  std::vector<std::string> columns{"omega", "wavenumber"};
  if (speed) columns.push_back("heading_deg");
  columns.insert(columns.end(), {"forward_speed", "encounter_omega", "dof_i", "dof_j", "added_mass", "damping"});
  CsvTable t(header, columns);
  for (const TableRow& w : table_rows(cfg, db, speed)) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        std::vector<std::string> row{CsvTable::num(w.omega), CsvTable::num(w.wavenumber)};
        if (speed) row.push_back(CsvTable::num(w.heading_deg));
        row.insert(row.end(), {CsvTable::num(w.result->speed), CsvTable::num(w.omega_e),
                               names[static_cast<std::size_t>(i)], names[static_cast<std::size_t>(j)],
                               CsvTable::num(w.result->added_mass(i, j)), CsvTable::num(w.result->damping(i, j))});
        t.row(row);
      }
  }
  return t;
}

io::CsvTable excitation_table(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& db) {
  const int nb = static_cast<int>(bodies.bodies.size()), n = bodies.dof_count();
  const auto names = dof_names(bodies.names());
  CsvTable t(output_header(cfg, "wave excitation force per metre of wave amplitude (force row dof)", nb),
             {"omega", "wavenumber", "heading_deg", "forward_speed", "encounter_omega", "dof", "re", "im", "abs",
              "phase_deg", "fk_re", "fk_im", "diff_re", "diff_im"});
  for (const TableRow& w : table_rows(cfg, db, true))
    for (int i = 0; i < n; ++i) {
      const std::complex<double> fk = w.result->froude_krylov(w.row, i), d = w.result->diffraction(w.row, i),
                                 x = fk + d;
      t.row({CsvTable::num(w.omega), CsvTable::num(w.wavenumber), CsvTable::num(w.heading_deg),
             CsvTable::num(w.result->speed), CsvTable::num(w.omega_e), names[static_cast<std::size_t>(i)],
             CsvTable::num(x.real()), CsvTable::num(x.imag()), CsvTable::num(std::abs(x)),
             CsvTable::num(degrees(std::arg(x))), CsvTable::num(fk.real()), CsvTable::num(fk.imag()),
             CsvTable::num(d.real()), CsvTable::num(d.imag())});
    }
  return t;
}

io::CsvTable rao_table(const RunConfig& cfg, const PreparedBodies& bodies, const WavePairs& pairs,
                       const Motions& motions) {
  const int nb = static_cast<int>(bodies.bodies.size()), n = bodies.dof_count();
  const auto names = dof_names(bodies.names());
  std::vector<std::string> header =
      output_header(cfg, "motion RAOs (translations m/m, rotations rad/m; amplitude_deg in deg/m for rotations)", nb);
  header.insert(header.end(), pairs.header.begin(), pairs.header.end());
  for (const auto& line : fixed_body_lines(bodies)) header.push_back(line);
  CsvTable t(header, {"omega", "omega_e", "heading_deg", "speed", "dof", "amplitude", "phase_deg", "re", "im", "unit",
                      "amplitude_deg"});
  for (std::size_t p = 0; p < pairs.pairs.size(); ++p) {
    const WavePair& w = pairs.pairs[p];
    if (w.left_out) continue;
    for (int i = 0; i < n; ++i) {
      const std::complex<double> x = motions.pair_rao[p](i);
      const bool rot = is_rotation(i);
      t.row({CsvTable::num(w.omega), CsvTable::num(w.omega_e), CsvTable::num(w.heading_deg), CsvTable::num(cfg.speed),
             names[static_cast<std::size_t>(i)], CsvTable::num(std::abs(x)), CsvTable::num(degrees(std::arg(x))),
             CsvTable::num(x.real()), CsvTable::num(x.imag()), rot ? "rad/m" : "m/m",
             CsvTable::num(rot ? degrees(std::abs(x)) : std::abs(x))});
    }
  }
  return t;
}

io::CsvTable rao_nondimensional_table(const RunConfig& cfg, const PreparedBodies& bodies, const WavePairs& pairs,
                                      const Motions& motions) {
  static const char* kForms[6] = {"surge/A", "sway/A", "heave/A", "roll/(kA)", "pitch/(kA)", "yaw/(kA)"};
  const int nb = static_cast<int>(bodies.bodies.size()), n = bodies.dof_count();
  const double L = bodies.reference_length;
  const auto names = dof_names(bodies.names());
  // Nondimensional RAOs (docs/motions.md): translations / A, rotations / (k A), versus omega and lambda/L.
  std::vector<std::string> header = output_header(cfg, "nondimensional motion RAOs", nb);
  for (const auto& line : fixed_body_lines(bodies)) header.push_back(line);
  header.push_back(
      fmt::format("forms: surge/A, sway/A, heave/A, roll/(k A), pitch/(k A), yaw/(k A); k = wavenumber (1/m), lambda = "
                  "2 pi / k, L = {:.6g} m ({})",
                  L, std::isnan(cfg.reference_length) ? "waterline length of the first body" : "LENG"));
  CsvTable t(header,
             {"omega", "omega_e", "lambda_over_L", "heading_deg", "speed", "dof", "form", "nd_amplitude", "phase_deg"});
  for (std::size_t p = 0; p < pairs.pairs.size(); ++p) {
    const WavePair& w = pairs.pairs[p];
    if (w.left_out) continue;
    for (int i = 0; i < n; ++i) {
      const std::complex<double> x = motions.pair_rao[p](i);
      t.row({CsvTable::num(w.omega), CsvTable::num(w.omega_e), CsvTable::num(2 * std::numbers::pi / w.wavenumber / L),
             CsvTable::num(w.heading_deg), CsvTable::num(cfg.speed), names[static_cast<std::size_t>(i)], kForms[i % 6],
             CsvTable::num(is_rotation(i) ? std::abs(x) / w.wavenumber : std::abs(x)),
             CsvTable::num(degrees(std::arg(x)))});
    }
  }
  return t;
}

io::CsvTable loads_table(const RunConfig& cfg, const PreparedBodies& bodies, const SectionalLoads& loads,
                         const std::vector<std::string>& method_lines) {
  const double L = bodies.reference_length, V = bodies.bodies.front().hydro.volume;
  std::vector<std::string> header = output_header(
      cfg, "sectional loads per metre of wave amplitude (N/m, N m/m), load of the part on the aft / starboard side");
  header.push_back(fmt::format(
      "frame: {}; moments about the cut's moment point (on the cut plane, z = {} m); nd = SF L/(rho g V A) for forces, "
      "BM/(rho g V A) for moments, L = {:.4g} m, V = {:.5g} m^3",
      cfg.load_frame_inertial ? "earth-fixed axes" : "body-fixed axes", cfg.neutral_axis_z, L, V));
  if (!method_lines.empty())
    header.insert(header.end(), method_lines.begin(), method_lines.end());
  else if (cfg.speed > 0 && panel_speed(cfg))
    header.push_back(
        "forward speed (FSCO PANEL): loads from the forward-speed panel pressures of each (omega, heading) at its "
        "encounter frequency and the RAOs of rao.csv, inertia at omega_e; complex amplitudes for exp(-i omega_e t)");
  else if (cfg.speed > 0)
    header.push_back(
        "forward speed (FSCO STF / NONE): loads use the zero-speed solution and motions at the wave frequency (motions "
        "in rao.csv use the encounter frequency): use FSCO PANEL for loads at speed");
  header.push_back("mass distribution: " + loads.mass_distribution);
  if (loads.body_fixed)
    header.push_back(fmt::format(
        "body held fixed (FIXD): zero motions, so no inertia or motion terms; the whole-body load (the load its "
        "restraint carries) is {:.3g} % of the largest sectional force and {:.3g} % of the largest moment",
        100 * loads.residual_force, 100 * loads.residual_moment));
  else
    header.push_back(fmt::format(
        "whole-body check (equation-of-motion residual of the load model over the whole body): {:.3g} % of the "
        "largest sectional force, {:.3g} % of the largest moment; round-off for a body floating in equilibrium at its "
        "CoG (external damping and stiffness, FIDP and FISK, are spread over the parts like the inertia), nonzero "
        "when it does not or when the wetted surface is not closed by z = 0 (docs/loads.md)",
        100 * loads.residual_force, 100 * loads.residual_moment));
  for (const auto& w : loads.warnings) header.push_back("warning: " + w);
  CsvTable t(header, {"omega", "heading_deg", "cut", "kind", "position", "component", "re", "im", "abs", "phase_deg",
                      "nd_abs"});
  for (const auto& fl : loads.frequencies)
    for (const auto& cl : fl.cuts) {
      const auto& names = loads::component_names(cl.cut.kind);
      for (Eigen::Index h = 0; h < cl.load.rows(); ++h)
        for (int k = 0; k < 6; ++k) {
          const std::complex<double> v = cl.load(h, k);
          if (!std::isfinite(std::abs(v))) continue;  // a pair left out (wave_pairs.hpp)
          const double nd = std::abs(v) / (cfg.rho * cfg.g * V) * (k < 3 ? L : 1.0);
          t.row({CsvTable::num(fl.omega), CsvTable::num(cfg.headings_deg[static_cast<std::size_t>(h)]), cl.cut.name,
                 cl.cut.kind == loads::Cut::Kind::Transverse ? "transverse" : "longitudinal",
                 CsvTable::num(cl.cut.position), names[static_cast<std::size_t>(k)], CsvTable::num(v.real()),
                 CsvTable::num(v.imag()), CsvTable::num(std::abs(v)), CsvTable::num(degrees(std::arg(v))),
                 CsvTable::num(nd)});
        }
    }
  return t;
}

}  // namespace seabem::app
