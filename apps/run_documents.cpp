// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON documents, the database files' record, the panel pressures and the printed summary of a
// run (run_outputs.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "run_outputs.hpp"
#include "seabem/core/dofs.hpp"
#include "seabem/core/waves.hpp"
#include "seabem/green/green.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/json_matrix.hpp"
#include "seabem/io/vtk.hpp"
#include "seabem/version.hpp"

namespace seabem::app {
namespace {

using io::matrix_json;

nlohmann::json body_json(const RunConfig& cfg, const PreparedBody& b) {
  const auto& h = b.hydro;
  return {{"name", b.spec.name},
          {"panels", b.wetted.panel_count()},
          {"volume", h.volume},
          {"volume_spread", h.volume_spread},
          {"displacement", cfg.rho * h.volume},
          {"mass", b.mass},
          {"cog", {b.cog(0), b.cog(1), b.cog(2)}},
          {"centre_of_buoyancy", {h.centre_of_buoyancy(0), h.centre_of_buoyancy(1), h.centre_of_buoyancy(2)}},
          {"waterplane_area", h.waterplane_area},
          {"centre_of_flotation", {h.centre_of_flotation(0), h.centre_of_flotation(1)}},
          {"waterline_length", h.waterline_length},
          {"waterline_breadth", h.waterline_breadth},
          {"draft", h.draft},
          {"bm_transverse", h.bm_transverse},
          {"bm_longitudinal", h.bm_longitudinal},
          {"gm_transverse", h.gm_transverse},
          {"gm_longitudinal", h.gm_longitudinal},
          {"hydrostatic_stiffness", matrix_json(h.stiffness)},
          {"hydrostatic_stiffness_source", kStiffnessSource},
          {"inertia_matrix", matrix_json(b.mass_matrix)},
          {"inertia_matrix_source", "rigid-body mass matrix about the CoG from " + b.mass_source},
          {"fixed", b.spec.fixed},
          {"warnings", h.warnings}};
}

nlohmann::json reference_points_json(const RunConfig& cfg, const PreparedBodies& bodies) {
  nlohmann::json r = nlohmann::json::array();
  for (std::size_t b = 0; b < bodies.bodies.size(); ++b) {
    const auto& spec = cfg.bodies[b];
    const Eigen::Vector3d p = spec.reference_point.value_or(bodies.bodies[b].cog);
    r.push_back({{"body", spec.name},
                 {"point", {p.x(), p.y(), p.z()}},
                 {"axes_yaw_deg", spec.reference_yaw_deg},
                 {"source", spec.reference_point ? "REFP (or the WAMIT body origin)" : "the CoG"},
                 {"applies_to",
                  "coefficients.csv, excitation.csv, rao.csv, rao_nondimensional.csv, rao_peak here, the WAMIT and "
                  "NetCDF files; natural periods and the motion_system matrices are about the CoG"}});
  }
  return r;
}

nlohmann::json nullable(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

/// The damping and speed the natural frequencies of summary.json hold for.
std::string natural_period_condition(const RunConfig& cfg, const FrequencyDatabase& db) {
  if (cfg.speed <= 0) return "undamped (no B, no B_ext), zero speed: omega_n is a wave frequency";
  if (db.plan)
    return fmt::format(
        "undamped (no B, no B_ext), at the speed U = {:g} m/s: A(omega_e) of the forward-speed panel solution "
        "(FSCO PANEL), omega_n is an encounter frequency",
        cfg.speed);
  return fmt::format(
      "undamped (no B, no B_ext), zero-speed added mass (FSCO STF / NONE at U = {:g} m/s): omega_n is the "
      "encounter frequency of the resonance",
      cfg.speed);
}

/// The Green function's settings (every line) at the run's lowest wave frequency.
std::string green_function_text(const RunConfig& cfg, const solver::Solver& solver, double omega) {
  green::GreenSettings gs;
  gs.omega = omega;
  gs.g = cfg.g;
  gs.depth = cfg.depth;
  gs.far_field_ratio = solver.settings().far_field_ratio;
  // The built-in function's settings: a factory given for a test (RunOptions::green_factory) may count
  // or wrap the solves, and a description is not one.
  const auto gf = green::make_green_function(gs);
  return gf ? gf->settings() : std::string("unknown");
}

const char* frequency_unit_name(FrequencyUnit u) {
  switch (u) {
    case FrequencyUnit::Period:
      return "PERD (s)";
    case FrequencyUnit::Hertz:
      return "HRTZ (Hz)";
    case FrequencyUnit::WavelengthOverLength:
      return "WLEN (lambda/L)";
    default:
      return "FREQ (rad/s)";
  }
}

nlohmann::json motion_system_json(const MotionSystem& s) {
  const auto entry = [](const Eigen::MatrixXd& m, const std::string& source) {
    return nlohmann::json{{"matrix", matrix_json(m)}, {"source", source}};
  };
  return {{"equation", "[-w^2 (M + A) - i w (B + B_ext) + C + C_ext] X = F (docs/motions.md)"},
          {"M", entry(s.mass, s.mass_source)},
          {"C", entry(s.stiffness, s.stiffness_source)},
          {"B_ext", entry(s.external_damping, s.damping_source)},
          {"C_ext", entry(s.external_stiffness, s.external_stiffness_source)}};
}

}  // namespace

nlohmann::json hydrostatics_json(const RunConfig& cfg, const PreparedBodies& bodies) {
  nlohmann::json j;
  j["seabem_version"] = kVersion;
  j["conventions"] =
      "SI; x forward, y port, z up, origin on the mean free surface; stiffness about each body's CoG (WAMIT/AQWA "
      "form)";
  j["bodies"] = nlohmann::json::array();
  for (const auto& b : bodies.bodies) j["bodies"].push_back(body_json(cfg, b));
  return j;
}

nlohmann::json summary_json(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& db,
                            const WavePairs& pairs, const MotionSystem& s, const Motions& m) {
  nlohmann::json j;
  j["seabem_version"] = kVersion;
  j["seabem_revision"] = revision();
  j["provenance"] = provenance(cfg);
  std::error_code ec;  // the whole deck file's (null for a configuration made without one)
  j["deck_hash"] = std::filesystem::is_regular_file(cfg.deck, ec)
                       ? nlohmann::json(io::content_hash(io::read_file(cfg.deck)))
                       : nlohmann::json();
  j["dofs"] = nlohmann::json::array();
  const auto names = dof_names(bodies.names());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double wn = s.natural_frequencies[i];
    j["dofs"].push_back({{"dof", names[i]},
                         {"natural_frequency", nullable(wn)},
                         {"natural_period", nullable(2 * std::numbers::pi / wn)},
                         {"rao_peak", m.peaks[i].amplitude},
                         {"rao_peak_omega", m.peaks[i].omega},
                         {"rao_peak_heading_deg", m.peaks[i].heading_deg}});
  }
  j["natural_frequency_definition"] =
      "root of C_ii + C_ext_ii - omega^2 (M_ii + A_ii(omega)), A linearly interpolated between solved frequencies "
      "(rad/s)";
  j["natural_period_condition"] = natural_period_condition(cfg, db);
  j["reference_length"] = bodies.reference_length;
  j["speed"] = cfg.speed;
  j["froude_number"] = froude_number(cfg.speed, cfg.g, bodies.reference_length);
  j["forward_speed_corrections"] = pairs.method == PairMethod::EncounterStf ? "STF" : "NONE";
  j["forward_speed_method"] = pairs.speed_method_name;
  j["motion_system"] = motion_system_json(s);
  j["added_mass_limits"] = {{"zero_frequency", db.zero_frequency.has_value()},
                            {"infinite_frequency", db.infinite_frequency.has_value()}};
  int iterations = 0;
  double residual = 0;
  for (const auto& r : db.results) {
    if (!r.ok) continue;
    if (!j.contains("solver"))
      j["solver"] = {{"unknowns", r.unknowns}, {"symmetry_classes", r.systems}, {"method", r.method}};
    iterations = std::max(iterations, r.iterations);
    residual = std::max(residual, r.residual);
  }
  if (j.contains("solver") && iterations > 0) {
    j["solver"]["largest_gmres_iterations"] = iterations;
    j["solver"]["largest_relative_residual"] = residual;
  }
  j["failed_frequencies"] = db.failed();
  const auto& dc = db.damping_check;
  j["damping_semi_definite"] = {
      {"checked", dc.checked},
      {"smallest_scaled_eigenvalue", dc.checked ? nlohmann::json(dc.smallest_eigenvalue) : nlohmann::json(nullptr)},
      {"at_omega", dc.checked ? nlohmann::json(dc.omega) : nlohmann::json(nullptr)},
      {"frequencies_not_semi_definite", dc.frequencies_not_psd},
      {"definition", fmt::format("smallest eigenvalue of D^-1/2 (B + B^T)/2 D^-1/2, D = |diag B|; below -{:g} counts "
                                 "as not semi-definite",
                                 kDampingTolerance)}};
  j["reference_points"] = reference_points_json(cfg, bodies);
  return j;
}

nlohmann::json run_json(const RunConfig& cfg, const PreparedBodies& bodies, const solver::Solver& solver,
                        const std::vector<double>& omegas, const LidChoice& lid) {
  nlohmann::json j;
  j["deck"] = cfg.deck.string();
  j["job"] = cfg.job;
  j["title"] = cfg.title;
  j["bodies"] = nlohmann::json::array();
  for (const auto& b : bodies.bodies) {
    nlohmann::json files = nlohmann::json::array();
    for (const auto& m : b.spec.meshes) files.push_back(m.file.string());
    j["bodies"].push_back({{"name", b.spec.name}, {"meshes", files}, {"wetted_panels", b.wetted.panel_count()}});
  }
  const Mesh& solved = solver.solved_mesh();
  const Symmetry sym = solver.symmetry();
  j["solved_panels"] = solved.panel_count();
  j["lid_panels"] = solved.panels_in(Zone::Lid).size();
  j["symmetry"] = sym.xz && sym.yz ? "xz+yz" : sym.xz ? "xz" : sym.yz ? "yz" : "none";
  j["symmetry_card"] = cfg.symmetry;
  j["lid"] = {{"on", lid.on}, {"reason", lid.reason}};
  j["rho"] = cfg.rho;
  j["g"] = cfg.g;
  j["depth"] = std::isinf(cfg.depth) ? nlohmann::json(nullptr) : nlohmann::json(cfg.depth);
  j["speed"] = cfg.speed;
  j["headings_deg"] = cfg.headings_deg;
  j["frequencies"] = {
      {"omega", omegas}, {"given_as", frequency_unit_name(cfg.frequency_unit)}, {"values", cfg.frequency_values}};
  j["green_function"] = omegas.empty() ? std::string() : green_function_text(cfg, solver, omegas.front());
  return j;
}

void add_warnings(nlohmann::json& summary, const std::vector<std::string>& warnings) {
  nlohmann::json& list = summary["warnings"];
  if (list.is_null()) list = nlohmann::json::array();
  if (!list.is_array()) list = nlohmann::json::array({list});  // a single entry put there before: kept
  for (const auto& w : warnings)
    if (std::find(list.begin(), list.end(), nlohmann::json(w)) == list.end()) list.push_back(w);
}

namespace {

/// FSCO PANEL at speed: one entry per wave frequency (its excitation rows per heading) and the
/// pairs' coefficients at their encounter frequencies (HydroDatabase::speed_pairs).
void speed_layout(const RunConfig& cfg, const WavePairs& pairs, io::HydroDatabase& db) {
  const std::size_t nh = cfg.headings_deg.size();
  const auto n = static_cast<Eigen::Index>(db.dof_count());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  db.results.assign(pairs.frequencies, {});
  db.speed_pairs.assign(pairs.frequencies * nh, {});
  for (const WavePair& p : pairs.pairs) {
    solver::FrequencyResult& r = db.results[p.frequency];
    if (r.froude_krylov.size() == 0) {
      r.omega = p.omega;
      r.wavenumber = p.wavenumber;
      r.speed = cfg.speed;
      r.ok = true;
      r.added_mass = r.damping = Eigen::MatrixXd::Constant(n, n, nan);
      r.froude_krylov = r.diffraction = r.excitation =
          Eigen::MatrixXcd::Constant(static_cast<Eigen::Index>(nh), n, nan);
    }
    io::HydroDatabase::SpeedPair& q = db.speed_pairs[p.frequency * nh + p.heading];
    q.encounter_omega = p.omega_e;
    if (p.left_out) continue;
    q.ok = true;
    q.added_mass = p.added_mass;
    q.damping = p.damping;
    const auto h = static_cast<Eigen::Index>(p.heading);
    r.froude_krylov.row(h) = p.panels->froude_krylov.row(p.row);
    r.diffraction.row(h) = p.panels->diffraction.row(p.row);
    r.excitation.row(h) = p.excitation;
  }
}

}  // namespace

io::HydroDatabase hydro_database(const RunConfig& cfg, const PreparedBodies& bodies, const FrequencyDatabase& fdb,
                                 const WavePairs& pairs, const MotionSystem& s, const Motions& m) {
  io::HydroDatabase db;
  db.title = cfg.job;
  db.provenance = provenance(cfg);
  db.rho = cfg.rho;
  db.g = cfg.g;
  db.depth = cfg.depth;
  db.forward_speed = cfg.speed;
  db.headings_deg = cfg.headings_deg;
  db.body_names = bodies.names();
  db.reference_points = bodies.reference_points();
  if (fdb.plan) {
    speed_layout(cfg, pairs, db);
  } else {
    db.results = fdb.results;
    for (auto& r : db.results) {  // the writers need no panel values
      r.radiation_potential.resize(0, 0);
      r.diffraction_potential.resize(0, 0);
      r.incident_potential.resize(0, 0);
      r.radiation_pressure.resize(0, 0);
      r.incident_pressure.resize(0, 0);
      r.diffraction_pressure.resize(0, 0);
      r.radiation_m_pressure.resize(0, 0);
      r.diffraction_m_pressure.resize(0, 0);
    }
  }
  db.hydrostatic_stiffness = s.stiffness;
  db.mass_matrix = s.mass;
  db.external_stiffness = s.external_stiffness;
  db.ulen = cfg.wamit_ulen;
  db.raos = m.frequency_rao;
  db.zero_frequency = fdb.zero_frequency;
  db.infinite_frequency = fdb.infinite_frequency;
  return db;
}

void write_pressure_files(const RunConfig& cfg, const PreparedBodies& bodies, const solver::Solver& solver,
                          const FrequencyDatabase& db, const Motions& m) {
  const auto& results = db.results;
  for (double wq : cfg.pressure_vtk_omegas) {
    std::size_t best = results.size();
    for (std::size_t k = 0; k < results.size(); ++k)
      if (results[k].ok && results[k].radiation_potential.size() &&
          (best == results.size() || std::abs(results[k].omega - wq) < std::abs(results[best].omega - wq)))
        best = k;
    if (best == results.size()) continue;
    for (std::size_t h = 0; h < cfg.headings_deg.size(); ++h)
      io::write_pressure_vtk(cfg.output_dir / fmt::format("pressure_omega{:.4f}_heading{:g}.vtk", results[best].omega,
                                                          cfg.headings_deg[h]),
                             solver.hull_mesh(), solver.hull_body(), results[best], static_cast<int>(h),
                             m.frequency_rao[best], bodies.reference_points(), cfg.rho, cfg.g);
  }
}

std::string motion_system_text(const MotionSystem& s) {
  return fmt::format("  motions: M from {}\n           C from {}\n           B_ext: {}\n           C_ext: {}\n",
                     s.mass_source, s.stiffness_source, s.damping_source, s.external_stiffness_source);
}

std::string summary_text(const RunConfig& cfg, const PreparedBodies& bodies, const MotionSystem& s, const Motions& m) {
  std::string out = fmt::format("\n  results in {}\n", cfg.output_dir.string());
  for (const auto& b : bodies.bodies)
    out += fmt::format(
        "  body '{}': {} wetted panels, volume {:.5g} m^3, mass {:.6g} kg, GM_T {:.4g} m, GM_L {:.4g} m\n", b.spec.name,
        b.wetted.panel_count(), b.hydro.volume, b.mass, b.hydro.gm_transverse, b.hydro.gm_longitudinal);
  out += "  DOF        natural period (s)   RAO peak (at omega rad/s, heading deg)\n";
  const auto names = dof_names(bodies.names());
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i < s.fixed.size() && s.fixed[i]) {
      out += fmt::format("  {:<10} held fixed (FIXD): no motion\n", names[i]);
      continue;
    }
    const double wn = s.natural_frequencies[i];
    const bool rot = is_rotation(static_cast<int>(i));
    const auto& p = m.peaks[i];
    out += fmt::format("  {:<10} {:>12}        {:>10.4g} {} (omega {:.3f}, heading {:g})\n", names[i],
                       std::isnan(wn) ? std::string("-") : fmt::format("{:.3f}", 2 * std::numbers::pi / wn),
                       rot ? p.amplitude * 180 / std::numbers::pi : p.amplitude, rot ? "deg/m" : "m/m  ", p.omega,
                       p.heading_deg);
  }
  return out;
}

}  // namespace seabem::app
