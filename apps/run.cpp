// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem run DECK`: the naval architect's run from deck to result files.
#include "run.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "forward_speed.hpp"
#include "mesh_pipeline.hpp"
#include "report.hpp"
#include "statistics.hpp"
#include "seabem/error.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/io/files.hpp"
#include "seabem/io/frequency_cache.hpp"
#include "seabem/io/hydro_database.hpp"
#include "seabem/io/json_matrix.hpp"
#include "seabem/io/netcdf.hpp"
#include "seabem/io/vtk.hpp"
#include "seabem/io/wamit.hpp"
#include "seabem/loads/loads.hpp"
#include "seabem/solver/solver.hpp"

namespace seabem::app {
namespace {

using io::atomic_write;
using io::CsvTable;
using io::matrix_json;

const char* kDofNames[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted = true; }

std::string dof_name(int k, int bodies, const std::vector<BodySpec>& specs) {
  const std::string n = kDofNames[k % 6];
  return bodies > 1 ? specs[static_cast<std::size_t>(k / 6)].name + "." + n : n;
}

/// Everything known about a body before any solve.
struct PreparedBody {
  BodySpec spec;
  Mesh wetted;
  Mesh all_zones;
  Hydrostatics hydro;
  double mass = 0;
  Vec3 cog = Vec3::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  solver::Matrix6 mass_matrix = solver::Matrix6::Zero();
};

/// A fingerprint of everything that determines the hydrodynamic solution of a frequency (mesh files
/// and their transforms, reference points, environment, headings, lid, symmetry, forward-speed
/// independent), so that --resume never mixes results of different inputs, while changing
/// post-processing cards (mass, GYRA, FIDP, CUTS, SEAS, ...) reuses the solved frequencies.
std::string fingerprint(const RunConfig& cfg) {
  std::string all = fmt::format("rho={:.17g} g={:.17g} depth={:.17g} zlwl={:.17g} lid={} symm={} ", cfg.rho, cfg.g,
                                cfg.depth, cfg.waterline_z, static_cast<int>(cfg.lid), cfg.symmetry);
  for (double h : cfg.headings_deg) all += fmt::format("dirn={:.17g} ", h);
  for (const auto& b : cfg.bodies) {
    all += "body=" + b.name +
           " cog=" + (b.cog ? fmt::format("{:.17g},{:.17g},{:.17g}", b.cog->x(), b.cog->y(), b.cog->z()) : "cob") + " ";
    for (const auto& m : b.meshes) {
      all += fmt::format(
          "mesh={} fmt={} scale={:.17g} move={:.17g},{:.17g},{:.17g} rota={:.17g},{:.17g} draft={:.17g} split={} ",
          m.file.string(), m.format, m.length_scale, m.translation.x(), m.translation.y(), m.translation.z(),
          m.heel_deg, m.trim_deg, m.draft, m.split_at_waterline);
      all += io::read_file(m.file);
    }
  }
  return fmt::format("{:016x}", std::hash<std::string>{}(all));
}

std::vector<std::string> convention_header(const RunConfig& cfg, const std::string& what) {
  return {
      fmt::format("seabem {} — job '{}' {}", what, cfg.job, cfg.title.empty() ? "" : "(" + cfg.title + ")"),
      fmt::format("deck: {}", cfg.deck.string()),
      "units: SI (kg, m, s, N, rad); headings in degrees = direction of wave PROPAGATION (0 = along +x, 180 = head "
      "seas, 90 = towards +y)",
      "axes: x forward, y port, z up, origin on the mean free surface; DOFs surge sway heave roll pitch yaw about each "
      "body's CoG",
      "time dependence: exp(-i omega t) (phases are lags, as Capytaine); phase reference: incident wave crest at the "
      "origin (0,0,0)",
      fmt::format("rho = {} kg/m^3, g = {} m/s^2, depth = {}", cfg.rho, cfg.g,
                  std::isinf(cfg.depth) ? std::string("inf") : fmt::format("{} m", cfg.depth)),
  };
}

/// Linear interpolation of a per-frequency matrix at omega (clamped to the solved range).
Eigen::MatrixXd interpolate(const std::vector<solver::FrequencyResult>& rs, double omega, bool damping) {
  std::vector<const solver::FrequencyResult*> ok;
  for (const auto& r : rs)
    if (r.ok) ok.push_back(&r);
  const auto pick = [damping](const solver::FrequencyResult* r) -> const Eigen::MatrixXd& {
    return damping ? r->damping : r->added_mass;
  };
  if (omega <= ok.front()->omega) return pick(ok.front());
  if (omega >= ok.back()->omega) return pick(ok.back());
  for (std::size_t i = 0; i + 1 < ok.size(); ++i)
    if (omega <= ok[i + 1]->omega) {
      const double t = (omega - ok[i]->omega) / (ok[i + 1]->omega - ok[i]->omega);
      return (1 - t) * pick(ok[i]) + t * pick(ok[i + 1]);
    }
  return pick(ok.back());
}

class ProgressBar {
 public:
  ProgressBar(int total, bool enabled) : total_(total), enabled_(enabled && ::isatty(2)), start_(clock::now()) {}
  void update(int done, double omega, const std::string& stage) {
    if (!enabled_) return;
    const double el = std::chrono::duration<double>(clock::now() - start_).count();
    const double eta = done > 0 ? el / done * (total_ - done) : 0.0;
    const int width = 30, filled = total_ ? width * done / total_ : width;
    std::cerr << fmt::format("\r[{}{}] frequency {}/{} omega {:.3f} rad/s {:<14} elapsed {:.1f} s ETA {:.1f} s  ",
                             std::string(static_cast<std::size_t>(filled), '#'),
                             std::string(static_cast<std::size_t>(width - filled), '.'), done, total_, omega, stage, el,
                             eta)
              << std::flush;
  }
  void finish() {
    if (enabled_) std::cerr << "\n";
  }

 private:
  using clock = std::chrono::steady_clock;
  int total_;
  bool enabled_;
  clock::time_point start_;
};

PreparedBody prepare_body(const RunConfig& cfg, const BodySpec& spec) {
  PreparedBody b;
  b.spec = spec;
  bool first = true;
  for (const auto& ms : spec.meshes) {
    PrepareOptions po;
    po.length_scale = ms.length_scale;
    po.rotation = heel_trim_rotation(ms.heel_deg, ms.trim_deg);
    po.translation = ms.translation - Vec3(0, 0, cfg.waterline_z);
    po.split = ms.split_at_waterline;
    po.g = cfg.g;
    if (!std::isnan(ms.draft)) po.draft = ms.draft;
    if (!cfg.frequency_values.empty() && cfg.frequency_unit == FrequencyUnit::RadPerSecond)
      po.omega_max = *std::max_element(cfg.frequency_values.begin(), cfg.frequency_values.end());
    PreparedMesh p;
    try {
      p = prepare_mesh(ms.file, po);
    } catch (const InputError& e) {
      throw InputError(e.file(), e.line(), e.column(),
                       e.message() + fmt::format(" (mesh of the MESH card at {}:{})", cfg.deck.string(), ms.line));
    }
    b.wetted = first ? p.wetted : concatenate(b.wetted, p.wetted);
    b.all_zones = first ? p.mesh : concatenate(b.all_zones, p.mesh);
    first = false;
  }
  HydroInput hi;
  hi.rho = cfg.rho;
  hi.g = cfg.g;
  hi.mass = std::isnan(spec.mass) ? 0.0 : spec.mass;
  // Without COG: the centre of buoyancy's x, y on the waterline (stated as a warning below).
  Hydrostatics h0 = compute_hydrostatics(b.wetted, hi);
  b.cog = spec.cog ? *spec.cog : Vec3(h0.centre_of_buoyancy(0), h0.centre_of_buoyancy(1), 0.0);
  hi.cog = b.cog;
  hi.reference_point = b.cog;
  b.hydro = compute_hydrostatics(b.wetted, hi);
  b.mass = b.hydro.mass;
  if (spec.inertia) {
    b.inertia = *spec.inertia;
  } else {
    Vec3 k;
    if (spec.radii_of_gyration) {
      k = *spec.radii_of_gyration;
    } else {
      // Typical ship values (e.g. ITTC): kxx = 0.35 B, kyy = kzz = 0.25 L.
      k = Vec3(0.35 * b.hydro.waterline_breadth, 0.25 * b.hydro.waterline_length, 0.25 * b.hydro.waterline_length);
      b.hydro.warnings.push_back(
          fmt::format("body '{}': no GYRA/INER card: radii of gyration kxx = 0.35 B = {:.3f} m, kyy = kzz = 0.25 L = "
                      "{:.3f} m assumed",
                      spec.name, k(0), k(1)));
    }
    b.inertia = b.mass * k.cwiseProduct(k).asDiagonal();
  }
  if (!spec.cog)
    b.hydro.warnings.push_back(
        fmt::format("body '{}': no COG card: CoG taken at the centre of buoyancy's x, y on the waterline", spec.name));
  b.mass_matrix = solver::rigid_body_mass_matrix(b.mass, b.cog, b.inertia, b.cog);
  return b;
}

}  // namespace

int run_config(const RunConfig& cfg, const RunOptions& opt) {
  auto say = [&](const std::string& s) {
    if (!opt.quiet) std::cout << s << std::flush;
  };
  say(fmt::format("seabem run: job '{}' ({})\n", cfg.job, cfg.deck.string()));
  for (const auto& w : cfg.warnings) std::cerr << "seabem: warning: " << w << "\n";

  // ---- bodies, hydrostatics, physical checks (all before any solve)
  std::vector<PreparedBody> bodies;
  for (const auto& spec : cfg.bodies) bodies.push_back(prepare_body(cfg, spec));
  std::vector<std::string> warnings;
  for (const auto& b : bodies) {
    warnings.insert(warnings.end(), b.hydro.warnings.begin(), b.hydro.warnings.end());
    const double disp = cfg.rho * b.hydro.volume;
    if (std::abs(b.mass - disp) > 0.10 * disp)
      throw InputError(
          cfg.deck.string(),
          fmt::format("body '{}': MASS {:.6g} kg is far from the displacement rho V = {:.6g} kg ({:+.1f} %): "
                      "the body would not float at this waterline",
                      b.spec.name, b.mass, disp, 100 * (b.mass - disp) / disp));
    const double L = std::max(b.hydro.waterline_length, 1e-9);
    if (std::abs(b.cog(0) - b.hydro.centre_of_buoyancy(0)) > 0.01 * L ||
        std::abs(b.cog(1) - b.hydro.centre_of_buoyancy(1)) > 0.01 * L)
      warnings.push_back(fmt::format(
          "body '{}': CoG ({:.3f}, {:.3f}) is {:.2f} m from the centre of buoyancy ({:.3f}, {:.3f}) horizontally: "
          "the body is not in equilibrium at this waterline (the linear analysis goes on)",
          b.spec.name, b.cog(0), b.cog(1),
          std::hypot(b.cog(0) - b.hydro.centre_of_buoyancy(0), b.cog(1) - b.hydro.centre_of_buoyancy(1)),
          b.hydro.centre_of_buoyancy(0), b.hydro.centre_of_buoyancy(1)));
    if (std::isfinite(cfg.depth) && cfg.depth <= b.hydro.draft)
      throw InputError(cfg.deck.string(), fmt::format("DPTH {} m is not deeper than the draft {:.4g} m of body '{}'",
                                                      cfg.depth, b.hydro.draft, b.spec.name));
  }
  for (const auto& w : warnings) std::cerr << "seabem: warning: " << w << "\n";

  const double L = std::isnan(cfg.reference_length) ? bodies.front().hydro.waterline_length : cfg.reference_length;
  const std::vector<double> omegas = frequencies_rad_s(cfg, L);
  if (cfg.speed > 0) {
    const double fn = froude_number(cfg.speed, cfg.g, L);
    if (fn > 0.4)
      std::cerr << fmt::format(
          "seabem: warning: Froude number U/sqrt(g L) = {:.3f} > 0.4 (U = {} m/s, L = {:.4g} m): the zero-speed "
          "coefficients{} are outside their range of validity (docs/motions.md)\n",
          fn, cfg.speed, L, cfg.speed_method == RunConfig::SpeedMethod::Stf ? " with the STF corrections" : " at the encounter frequency");
  }
  std::vector<double> headings_rad;
  for (double d : cfg.headings_deg) headings_rad.push_back(d * std::numbers::pi / 180.0);
  const int nb = static_cast<int>(bodies.size());
  const int ndof = 6 * nb;

  std::filesystem::create_directories(cfg.output_dir);

  // ---- hydrostatics.json
  {
    nlohmann::json j;
    j["conventions"] =
        "SI; x forward, y port, z up, origin on the mean free surface; stiffness about each body's CoG (WAMIT/AQWA "
        "form)";
    j["bodies"] = nlohmann::json::array();
    for (const auto& b : bodies) {
      const auto& h = b.hydro;
      j["bodies"].push_back(
          {{"name", b.spec.name},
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
           {"inertia_matrix", matrix_json(b.mass_matrix)},
           {"warnings", h.warnings}});
    }
    atomic_write(cfg.output_dir / "hydrostatics.json", j.dump(2) + "\n");
  }

  // ---- the solver
  std::vector<solver::RigidBody> rb;
  for (const auto& b : bodies) rb.push_back({b.spec.name, b.wetted, b.cog});
  solver::SolverSettings ss;
  ss.rho = cfg.rho;
  ss.g = cfg.g;
  ss.depth = cfg.depth;
  ss.headings = headings_rad;
  ss.lid = cfg.lid == RunConfig::LidMode::On;  // Auto: off until the irregular-frequency estimate is wired in
  ss.use_symmetry = cfg.symmetry != "none";
  ss.detect_symmetry = true;
  if (cfg.symmetry == "xz" || cfg.symmetry == "yz") ss.allowed_planes = {cfg.symmetry == "xz", cfg.symmetry == "yz"};
  const bool want_loads = !cfg.cuts.empty() || cfg.distribution_cuts > 0;
  ss.keep_panel_values = want_loads || !cfg.pressure_vtk_omegas.empty();
  ss.kochin = false;
  const solver::Solver solver(rb, ss);
  const std::string fp = fingerprint(cfg);

  std::vector<solver::FrequencyResult> results;
  ProgressBar bar(static_cast<int>(omegas.size()), !opt.quiet);
  std::signal(SIGINT, on_sigint);
  int reused = 0;
  const auto write_tables = [&]() {
    CsvTable coef(convention_header(cfg, "added mass and radiation damping"),
                  {"omega", "wavenumber", "dof_i", "dof_j", "added_mass", "damping"});
    CsvTable exc(convention_header(cfg, "wave excitation force per metre of wave amplitude (force row dof)"),
                 {"omega", "wavenumber", "heading_deg", "dof", "re", "im", "abs", "phase_deg", "fk_re", "fk_im",
                  "diff_re", "diff_im"});
    for (const auto& r : results) {
      if (!r.ok) continue;
      for (int i = 0; i < ndof; ++i)
        for (int j = 0; j < ndof; ++j)
          coef.row({CsvTable::num(r.omega), CsvTable::num(r.wavenumber), dof_name(i, nb, cfg.bodies),
                    dof_name(j, nb, cfg.bodies), CsvTable::num(r.added_mass(i, j)), CsvTable::num(r.damping(i, j))});
      for (std::size_t h = 0; h < headings_rad.size(); ++h)
        for (int i = 0; i < ndof; ++i) {
          const auto hh = static_cast<Eigen::Index>(h);
          const std::complex<double> x = r.froude_krylov(hh, i) + r.diffraction(hh, i);
          exc.row({CsvTable::num(r.omega), CsvTable::num(r.wavenumber), CsvTable::num(cfg.headings_deg[h]),
                   dof_name(i, nb, cfg.bodies), CsvTable::num(x.real()), CsvTable::num(x.imag()),
                   CsvTable::num(std::abs(x)), CsvTable::num(std::arg(x) * 180 / std::numbers::pi),
                   CsvTable::num(r.froude_krylov(hh, i).real()), CsvTable::num(r.froude_krylov(hh, i).imag()),
                   CsvTable::num(r.diffraction(hh, i).real()), CsvTable::num(r.diffraction(hh, i).imag())});
        }
    }
    coef.write(cfg.output_dir / "coefficients.csv");
    exc.write(cfg.output_dir / "excitation.csv");
  };

  for (std::size_t f = 0; f < omegas.size(); ++f) {
    solver::FrequencyResult r;
    if (auto cached = opt.resume ? io::load_frequency(cfg.output_dir, fp, omegas[f], ss.keep_panel_values)
                                 : std::nullopt) {
      r = std::move(*cached);
      ++reused;
    } else {
      bar.update(static_cast<int>(f), omegas[f], "solving");
      r = solver.solve(omegas[f]);
      io::save_frequency(cfg.output_dir, fp, r);
    }
    results.push_back(std::move(r));
    write_tables();
    bar.update(static_cast<int>(f + 1), omegas[f], "done");
    if (g_interrupted) {
      bar.finish();
      std::cerr << fmt::format(
          "seabem: interrupted after {} of {} frequencies; the finished ones are saved in {}; "
          "continue with: seabem run {} --resume\n",
          f + 1, omegas.size(), cfg.output_dir.string(), cfg.deck.string());
      return 130;
    }
  }
  bar.finish();
  if (reused) say(fmt::format("seabem: {} frequencies reused from an earlier run (--resume)\n", reused));

  // ---- motions
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(ndof, ndof), C = M, Bext = M, Cext = M;
  for (int b = 0; b < nb; ++b) {
    M.block<6, 6>(6 * b, 6 * b) = bodies[static_cast<std::size_t>(b)].mass_matrix;
    C.block<6, 6>(6 * b, 6 * b) = bodies[static_cast<std::size_t>(b)].hydro.stiffness;
    Bext.block<6, 6>(6 * b, 6 * b) = cfg.bodies[static_cast<std::size_t>(b)].extra_damping;
    Cext.block<6, 6>(6 * b, 6 * b) = cfg.bodies[static_cast<std::size_t>(b)].extra_stiffness;
  }
  // ---- load model (body 0): its mass distribution and the SAME panel integrals for the restoring
  // matrix as the loads, so that the equation-of-motion residual over the whole body is zero and no
  // spurious load (C_used - C_panels) X appears at the ends (docs/loads.md).
  std::unique_ptr<loads::LoadModel> load_model;
  if (want_loads) {
    const PreparedBody& b0 = bodies.front();
    loads::MassProperties body_mass{b0.mass, b0.cog, b0.inertia};
    loads::MassDistribution dist;
    if (!cfg.lumped_masses.empty() || !cfg.mass_strips.empty()) {
      for (const auto& pm : cfg.lumped_masses) {
        loads::LumpedMass lm;
        lm.mass = pm.mass;
        lm.position = pm.position;
        lm.inertia = pm.inertia.asDiagonal();
        dist.lumped.push_back(lm);
      }
      for (const auto& ms : cfg.mass_strips)
        dist.strips.push_back({ms.x0, ms.x1, ms.mass_per_metre, ms.y, ms.z, ms.k_y, ms.k_z});
    } else {
      std::vector<int> panels;
      for (int i = 0; i < solver.hull_mesh().panel_count(); ++i)
        if (solver.hull_body()(i) == 0) panels.push_back(i);
      dist = loads::mass_from_sectional_area(solver.hull_mesh(), body_mass, 40, panels);
    }
    const loads::MassCheck check = loads::check_mass(dist, body_mass, 0.01, b0.hydro.waterline_length);
    for (const auto& w : dist.warnings) std::cerr << "seabem: warning: mass distribution: " << w << "\n";
    for (const auto& w : check.warnings) std::cerr << "seabem: warning: mass distribution: " << w << "\n";
    std::vector<loads::Cut> cuts;
    std::vector<int> panels0;
    for (int i = 0; i < solver.hull_mesh().panel_count(); ++i)
      if (solver.hull_body()(i) == 0) panels0.push_back(i);
    for (const auto& c : cfg.cuts) {
      loads::Cut cut;
      if (c.kind == CutSpec::Kind::Fraction) {
        cut = loads::transverse_cut_at_fraction(solver.hull_mesh(), c.value, panels0);
        cut.name = fmt::format("x/L={:g}", c.value);
      } else if (c.kind == CutSpec::Kind::Metres) {
        cut.kind = loads::Cut::Kind::Transverse;
        cut.position = c.value;
        cut.name = fmt::format("x={:g}m", c.value);
      } else {
        cut.kind = loads::Cut::Kind::Longitudinal;
        cut.position = 0.0;
        cut.name = "centreplane";
      }
      cuts.push_back(cut);
    }
    if (cfg.distribution_cuts > 0)
      for (auto c : loads::load_distribution_cuts(solver.hull_mesh(), cfg.distribution_cuts, panels0)) {
        c.name = "dist:" + c.name;
        cuts.push_back(c);
      }
    loads::LoadSettings ls;
    ls.rho = cfg.rho;
    ls.g = cfg.g;
    ls.neutral_axis_z = cfg.neutral_axis_z;
    ls.frame = cfg.load_frame_inertial ? loads::Frame::Inertial : loads::Frame::Body;
    {
      loads::Cut whole;  // everything aft of a plane ahead of the bow: the whole body
      whole.kind = loads::Cut::Kind::Transverse;
      whole.position = solver.hull_mesh().vertices.col(0).maxCoeff() + 1.0;
      whole.moment_point = b0.cog;
      whole.name = "__whole_body__";
      cuts.push_back(whole);
    }
    load_model = std::make_unique<loads::LoadModel>(solver, 0, b0.cog, dist, cuts, ls);
    // One consistent set of panel integrals for the motions and the loads (docs/loads.md): for a body
    // floating in equilibrium at its CoG (weight = buoyancy, CoG above the CoB, both within 1 %) the
    // load model's mass and restoring matrices replace the deck's in the motion solve, so that the
    // loads of the whole body vanish and no spurious (C_used - C_panels) X appears at the ends. Out of
    // equilibrium the body-axes restoring terms differ from the (inertial) WAMIT form that the motion
    // equations need, so the deck's matrices are kept and the residual is reported in loads.csv.
    const double disp = cfg.rho * b0.hydro.volume;
    const double Lb = std::max(b0.hydro.waterline_length, 1e-9);
    const bool equilibrium = std::abs(b0.mass - disp) <= 0.01 * disp &&
                             std::hypot(b0.cog.x() - b0.hydro.centre_of_buoyancy.x(),
                                        b0.cog.y() - b0.hydro.centre_of_buoyancy.y()) <= 0.01 * Lb;
    if (equilibrium) {
      M.block<6, 6>(0, 0) = load_model->mass_matrix();
      C.block<6, 6>(0, 0) = load_model->restoring_matrix();
    }
  }

  // Natural frequencies: roots of f(omega) = C_ii - omega^2 (M_ii + A_ii(omega)). The first sign change
  // over the solved frequencies is interpolated; without one, a fixed point with A clamped at the
  // nearest end of the solved range (which may then lie outside it).
  std::vector<double> natural(static_cast<std::size_t>(ndof), std::numeric_limits<double>::quiet_NaN());
  bool any_ok = false;
  for (const auto& r : results) any_ok = any_ok || r.ok;
  if (any_ok)
    for (int i = 0; i < ndof; ++i) {
      const double c = C(i, i) + Cext(i, i);
      if (c <= 0) continue;
      double prev_w = 0, prev_f = 0;
      bool found = false;
      for (const auto& r : results) {
        if (!r.ok) continue;
        const double f = c - r.omega * r.omega * (M(i, i) + r.added_mass(i, i));
        if (prev_w > 0 && prev_f > 0 && f <= 0) {
          // Root of C - w^2 (M + A(w)) with A linearly interpolated between the two solved
          // frequencies (the same interpolation as the motions), by bisection.
          double lo = prev_w, hi = r.omega;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            const double fm = c - mid * mid * (M(i, i) + interpolate(results, mid, false)(i, i));
            (fm > 0 ? lo : hi) = mid;
          }
          natural[static_cast<std::size_t>(i)] = 0.5 * (lo + hi);
          found = true;
          break;
        }
        prev_w = r.omega;
        prev_f = f;
      }
      if (found) continue;
      double w = std::sqrt(c / M(i, i));
      for (int it = 0; it < 50 && std::isfinite(w); ++it) {
        const double m = M(i, i) + interpolate(results, w, false)(i, i);
        w = m > 0 ? std::sqrt(c / m) : std::numeric_limits<double>::quiet_NaN();
      }
      natural[static_cast<std::size_t>(i)] = w;
    }
  // Roll damping as a fraction of critical: B44 = 2 zeta sqrt(C44 (I44 + A44(omega_n))).
  for (int b = 0; b < nb; ++b) {
    const double zeta = cfg.bodies[static_cast<std::size_t>(b)].roll_damping_fraction;
    const int i = 6 * b + 3;
    if (zeta > 0 && !std::isnan(natural[static_cast<std::size_t>(i)]))
      Bext(i, i) += 2 * zeta *
                    std::sqrt((C(i, i) + Cext(i, i)) *
                              (M(i, i) + interpolate(results, natural[static_cast<std::size_t>(i)], false)(i, i)));
  }
  std::vector<std::string> rao_header =
      convention_header(cfg, "motion RAOs (translations m/m, rotations rad/m; amplitude_deg in deg/m for rotations)");
  if (cfg.speed > 0)
    rao_header.push_back(fmt::format(
        "forward speed U = {} m/s (Fn = {:.4f}, L = {:.4g} m): omega_e = omega - k U cos(heading); added mass and "
        "damping "
        "interpolated linearly in omega over the solved zero-speed frequencies at |omega_e| (clamped at the ends), "
        "excitation at the wave frequency omega{} (docs/motions.md)",
        cfg.speed, froude_number(cfg.speed, cfg.g, L), L,
        cfg.speed_method == RunConfig::SpeedMethod::Stf
            ? "; Salvesen-Tuck-Faltinsen (1970) corrections of A, B and the diffraction force (FSCO STF)"
            : "; no STF corrections (FSCO NONE)"));
  CsvTable rao(rao_header, {"omega", "omega_e", "heading_deg", "speed", "dof", "amplitude", "phase_deg", "re", "im",
                            "unit", "amplitude_deg"});
  std::vector<double> peak(static_cast<std::size_t>(ndof), 0.0), peak_w(static_cast<std::size_t>(ndof), 0.0),
      peak_h(static_cast<std::size_t>(ndof), 0.0);
  int failed = 0;
  std::vector<Eigen::MatrixXcd> raos;  // per result: n_headings x 6Nb (zeros for a failed frequency)
  // Nondimensional RAOs (docs/motions.md): translations / A, rotations / (k A), versus omega and lambda/L.
  std::vector<std::string> nd_header = convention_header(cfg, "nondimensional motion RAOs");
  nd_header.push_back(
      fmt::format("forms: surge/A, sway/A, heave/A, roll/(k A), pitch/(k A), yaw/(k A); k = wavenumber (1/m), lambda = "
                  "2 pi / k, L = {:.6g} m ({})",
                  L, std::isnan(cfg.reference_length) ? "waterline length of the first body" : "LENG"));
  CsvTable rao_nd(nd_header, {"omega", "omega_e", "lambda_over_L", "heading_deg", "speed", "dof", "form",
                              "nd_amplitude", "phase_deg"});
  double solved_min = std::numeric_limits<double>::infinity(), solved_max = 0;
  for (const auto& r : results)
    if (r.ok) {
      solved_min = std::min(solved_min, r.omega);
      solved_max = std::max(solved_max, r.omega);
    }
  int outside = 0;
  double outside_min = std::numeric_limits<double>::infinity(), outside_max = 0;
  const bool stf = cfg.speed_method == RunConfig::SpeedMethod::Stf && cfg.speed > 0;
  for (const auto& r : results) {
    raos.push_back(Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(headings_rad.size()), ndof));
    if (!r.ok) {
      ++failed;
      continue;
    }
    for (std::size_t h = 0; h < headings_rad.size(); ++h) {
      // Encounter frequency (docs/conventions.md); coefficients interpolated at omega_e.
      const double we = r.omega - r.wavenumber * cfg.speed * std::cos(headings_rad[h]);
      solver::FrequencyResult re = r;
      re.omega = std::abs(we) > 1e-9 ? std::abs(we) : r.omega;
      if (cfg.speed > 0) {
        if (re.omega < solved_min * (1 - 1e-12) || re.omega > solved_max * (1 + 1e-12)) {
          ++outside;
          outside_min = std::min(outside_min, re.omega);
          outside_max = std::max(outside_max, re.omega);
        }
        re.added_mass = interpolate(results, re.omega, false);
        re.damping = interpolate(results, re.omega, true);
      }
      Eigen::MatrixXcd diffraction = r.diffraction.row(static_cast<Eigen::Index>(h));
      if (stf)  // Salvesen, Tuck & Faltinsen (1970), Table 1, each body's own 6 x 6 block (docs/motions.md)
        for (int b = 0; b < nb; ++b) {
          stf_correct_coefficients(re.added_mass, re.damping, cfg.speed, re.omega, 6 * b);
          stf_correct_diffraction(diffraction, cfg.speed, re.omega, 6 * b);
        }
      re.excitation = r.froude_krylov.row(static_cast<Eigen::Index>(h)) + diffraction;
      const Eigen::MatrixXcd X = solver::motion_rao(re, M, C, Bext, Cext);
      raos.back().row(static_cast<Eigen::Index>(h)) = X.row(0);
      for (int i = 0; i < ndof; ++i) {
        const std::complex<double> x = X(0, i);
        const bool rot = i % 6 >= 3;
        rao.row({CsvTable::num(r.omega), CsvTable::num(we), CsvTable::num(cfg.headings_deg[h]),
                 CsvTable::num(cfg.speed), dof_name(i, nb, cfg.bodies), CsvTable::num(std::abs(x)),
                 CsvTable::num(std::arg(x) * 180 / std::numbers::pi), CsvTable::num(x.real()), CsvTable::num(x.imag()),
                 rot ? "rad/m" : "m/m", CsvTable::num(rot ? std::abs(x) * 180 / std::numbers::pi : std::abs(x))});
        static const char* kForms[6] = {"surge/A", "sway/A", "heave/A", "roll/(kA)", "pitch/(kA)", "yaw/(kA)"};
        rao_nd.row({CsvTable::num(r.omega), CsvTable::num(we), CsvTable::num(2 * std::numbers::pi / r.wavenumber / L),
                    CsvTable::num(cfg.headings_deg[h]), CsvTable::num(cfg.speed), dof_name(i, nb, cfg.bodies),
                    kForms[i % 6], CsvTable::num(rot ? std::abs(x) / r.wavenumber : std::abs(x)),
                    CsvTable::num(std::arg(x) * 180 / std::numbers::pi)});
        if (std::abs(x) > peak[static_cast<std::size_t>(i)]) {
          peak[static_cast<std::size_t>(i)] = std::abs(x);
          peak_w[static_cast<std::size_t>(i)] = r.omega;
          peak_h[static_cast<std::size_t>(i)] = cfg.headings_deg[h];
        }
      }
    }
  }
  rao.write(cfg.output_dir / "rao.csv");
  rao_nd.write(cfg.output_dir / "rao_nondimensional.csv");
  if (outside)
    std::cerr << fmt::format(
        "seabem: warning: {} (frequency, heading) pairs have an encounter frequency outside the solved range "
        "{:.4g}..{:.4g} rad/s (omega_e {:.4g}..{:.4g}): their coefficients are those of the nearest end of the range\n",
        outside, solved_min, solved_max, outside_min, outside_max);

  // ---- sectional loads (zero-speed hydrodynamics at the wave frequency: the forward-speed
  // encounter approximation of the motions is not applied to the loads, so that pressure and
  // inertia balance exactly; stated in the file header)
  if (load_model) {
    std::vector<std::string> header = convention_header(
        cfg, "sectional loads per metre of wave amplitude (N/m, N m/m), load of the part on the aft / starboard side");
    header.push_back(
        fmt::format("frame: {}; moments about the cut's moment point (on the cut plane, z = {} m); nd = SF L/(rho g V "
                    "A) for forces, BM/(rho g V A) for moments, L = {:.4g} m, V = {:.5g} m^3",
                    cfg.load_frame_inertial ? "earth-fixed axes" : "body-fixed axes", cfg.neutral_axis_z, L,
                    bodies.front().hydro.volume));
    if (cfg.speed > 0)
      header.push_back(
          "forward speed: loads use the zero-speed solution at the wave frequency (motions in rao.csv use the "
          "encounter frequency)");
    std::vector<std::vector<std::string>> table_rows;
    double max_force = 0, max_moment = 0, res_force = 0, res_moment = 0;
    const double V = bodies.front().hydro.volume;
    for (const auto& r : results) {
      if (!r.ok || r.radiation_potential.size() == 0) continue;
      const Eigen::MatrixXcd X = solver::motion_rao(r, M, C, Bext, Cext);
      const loads::FrequencyLoads fl = load_model->evaluate(r, X);
      for (const auto& cl : fl.cuts) {
        const auto& names = loads::component_names(cl.cut.kind);
        const bool whole = cl.cut.name == "__whole_body__";
        for (Eigen::Index h = 0; h < cl.load.rows(); ++h)
          for (int k = 0; k < 6; ++k) {
            const std::complex<double> v = cl.load(h, k);
            double& worst = whole ? (k < 3 ? res_force : res_moment) : (k < 3 ? max_force : max_moment);
            worst = std::max(worst, std::abs(v));
            if (whole) continue;
            const double nd = std::abs(v) / (cfg.rho * cfg.g * V) * (k < 3 ? L : 1.0);
            table_rows.push_back({CsvTable::num(r.omega), CsvTable::num(cfg.headings_deg[static_cast<std::size_t>(h)]),
                                  cl.cut.name,
                                  cl.cut.kind == loads::Cut::Kind::Transverse ? "transverse" : "longitudinal",
                                  CsvTable::num(cl.cut.position), names[static_cast<std::size_t>(k)],
                                  CsvTable::num(v.real()), CsvTable::num(v.imag()), CsvTable::num(std::abs(v)),
                                  CsvTable::num(std::arg(v) * 180 / std::numbers::pi), CsvTable::num(nd)});
          }
      }
    }
    const double rf = max_force > 0 ? res_force / max_force : 0.0, rm = max_moment > 0 ? res_moment / max_moment : 0.0;
    header.push_back(fmt::format(
        "whole-body check (equation-of-motion residual of the load model over the whole body): {:.3g} % of the "
        "largest sectional force, {:.3g} % of the largest moment; nonzero when the body does not float in "
        "equilibrium at its CoG or the mass distribution differs from the deck's mass properties (see the warnings)",
        100 * rf, 100 * rm));
    if (std::max(rf, rm) > 0.01)
      std::cerr << fmt::format(
          "seabem: warning: loads: the whole-body residual is {:.2g} % of the largest sectional force and {:.2g} % "
          "of the largest moment (loads.csv header): check the mass distribution and the equilibrium\n",
          100 * rf, 100 * rm);
    CsvTable lt(header, {"omega", "heading_deg", "cut", "kind", "position", "component", "re", "im", "abs", "phase_deg",
                         "nd_abs"});
    for (const auto& row : table_rows) lt.row(row);
    lt.write(cfg.output_dir / "loads.csv");
  }

  // ---- sea-state statistics and the HTML report (docs/report.md)
  {
    const StatisticsSummary stats = write_statistics(cfg, cfg.output_dir);  // no SEAS: writes nothing
    for (const auto& w : stats.warnings) std::cerr << "seabem: warning: " << w << "\n";
  }
  const auto make_report = [&] {
    if (opt.no_report) return;
    try {
      const ReportResult rep = write_report(cfg.output_dir);
      for (const auto& w : rep.warnings) std::cerr << "seabem: warning: " << w << "\n";
      if (!opt.quiet) std::cout << "  report: " << rep.html.string() << "\n";
    } catch (const Error& e) {
      std::cerr << "seabem: warning: no report: " << e.what() << "\n";  // e.g. no matplotlib: the results stand
    }
  };

  // ---- hydrodynamic database: WAMIT numeric files and Capytaine-style NetCDF
  {
    io::HydroDatabase db;
    db.title = cfg.job;
    db.rho = cfg.rho;
    db.g = cfg.g;
    db.depth = cfg.depth;
    db.forward_speed = cfg.speed;
    db.headings_deg = cfg.headings_deg;
    for (const auto& b : bodies) {
      db.body_names.push_back(b.spec.name);
      db.reference_points.push_back(b.cog);
    }
    db.results = results;
    for (auto& r : db.results) {  // the writers need no panel values
      r.radiation_potential.resize(0, 0);
      r.diffraction_potential.resize(0, 0);
      r.incident_potential.resize(0, 0);
    }
    db.hydrostatic_stiffness = C;
    db.mass_matrix = M;
    db.raos = raos;
    // The limits of the added mass (finite depth: the infinite-frequency one only); a failed limit
    // is left out of the files with a warning.
    auto limit = [&](green::Kind kind, const char* name) -> std::optional<solver::FrequencyResult> {
      try {
        solver::FrequencyResult r = solver.solve_limit(kind);
        if (r.ok) return r;
        std::cerr << "seabem: warning: " << name << " added mass not computed: " << r.error << "\n";
      } catch (const Error& e) {
        std::cerr << "seabem: warning: " << name << " added mass not computed: " << e.what() << "\n";
      }
      return std::nullopt;
    };
    if (std::isinf(cfg.depth)) db.zero_frequency = limit(green::Kind::ZeroFrequency, "zero-frequency");
    db.infinite_frequency = limit(green::Kind::InfiniteFrequency, "infinite-frequency");
    io::write_wamit(db, cfg.output_dir / cfg.job);
    io::write_netcdf(db, cfg.output_dir / (cfg.job + ".nc"));
  }
  // ---- panel pressures for ParaView (PVTK): the solved frequency nearest to each requested one
  for (double wq : cfg.pressure_vtk_omegas) {
    std::size_t best = results.size();
    for (std::size_t k = 0; k < results.size(); ++k)
      if (results[k].ok && results[k].radiation_potential.size() &&
          (best == results.size() || std::abs(results[k].omega - wq) < std::abs(results[best].omega - wq)))
        best = k;
    if (best == results.size()) continue;
    std::vector<Eigen::Vector3d> refs;
    for (const auto& b : bodies) refs.push_back(b.cog);
    for (std::size_t h = 0; h < headings_rad.size(); ++h)
      io::write_pressure_vtk(cfg.output_dir / fmt::format("pressure_omega{:.4f}_heading{:g}.vtk", results[best].omega,
                                                      cfg.headings_deg[h]),
                         solver.hull_mesh(), solver.hull_body(), results[best], static_cast<int>(h), raos[best], refs,
                         cfg.rho, cfg.g);
  }

  // ---- summary (also as summary.json for scripts and tests)
  {
    nlohmann::json j;
    j["dofs"] = nlohmann::json::array();
    for (int i = 0; i < ndof; ++i) {
      const double wn = natural[static_cast<std::size_t>(i)];
      j["dofs"].push_back(
          {{"dof", dof_name(i, nb, cfg.bodies)},
           {"natural_frequency", std::isnan(wn) ? nlohmann::json(nullptr) : nlohmann::json(wn)},
           {"natural_period", std::isnan(wn) ? nlohmann::json(nullptr) : nlohmann::json(2 * std::numbers::pi / wn)},
           {"rao_peak", peak[static_cast<std::size_t>(i)]},
           {"rao_peak_omega", peak_w[static_cast<std::size_t>(i)]},
           {"rao_peak_heading_deg", peak_h[static_cast<std::size_t>(i)]}});
    }
    j["natural_frequency_definition"] =
        "root of C_ii + C_ext_ii - omega^2 (M_ii + A_ii(omega)), A linearly interpolated between solved frequencies "
        "(rad/s)";
    j["reference_length"] = L;
    j["speed"] = cfg.speed;
    j["froude_number"] = froude_number(cfg.speed, cfg.g, L);
    j["forward_speed_corrections"] = cfg.speed_method == RunConfig::SpeedMethod::Stf ? "STF" : "NONE";
    j["failed_frequencies"] = failed;
    atomic_write(cfg.output_dir / "summary.json", j.dump(2) + "\n");
  }
  if (!opt.quiet) {
    std::cout << fmt::format("\n  results in {}\n", cfg.output_dir.string());
    for (const auto& b : bodies)
      std::cout << fmt::format(
          "  body '{}': {} wetted panels, volume {:.5g} m^3, mass {:.6g} kg, GM_T {:.4g} m, GM_L {:.4g} m\n",
          b.spec.name, b.wetted.panel_count(), b.hydro.volume, b.mass, b.hydro.gm_transverse, b.hydro.gm_longitudinal);
    std::cout << "  DOF        natural period (s)   RAO peak (at omega rad/s, heading deg)\n";
    for (int i = 0; i < ndof; ++i) {
      const double wn = natural[static_cast<std::size_t>(i)];
      const bool rot = i % 6 >= 3;
      std::cout << fmt::format(
          "  {:<10} {:>12}        {:>10.4g} {} (omega {:.3f}, heading {:g})\n", dof_name(i, nb, cfg.bodies),
          std::isnan(wn) ? std::string("-") : fmt::format("{:.3f}", 2 * std::numbers::pi / wn),
          rot ? peak[static_cast<std::size_t>(i)] * 180 / std::numbers::pi : peak[static_cast<std::size_t>(i)],
          rot ? "deg/m" : "m/m  ", peak_w[static_cast<std::size_t>(i)], peak_h[static_cast<std::size_t>(i)]);
    }
  }
  make_report();
  if (failed) {
    std::cerr << fmt::format("seabem: {} frequencies failed:\n", failed);
    for (const auto& r : results)
      if (!r.ok) std::cerr << fmt::format("  omega {:.4f}: {}\n", r.omega, r.error);
    return 3;
  }
  return 0;
}

}  // namespace seabem::app
