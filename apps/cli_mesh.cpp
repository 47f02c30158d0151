// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem mesh info|convert|repair|remesh|split|generate`.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "mesh_pipeline.hpp"
#include "seabem/error.hpp"
#include "seabem/io/json_matrix.hpp"
#include "seabem/mesh/remesh.hpp"
#include "seabem/mesh/repair.hpp"
#include "seabem/version.hpp"

namespace seabem::app {
namespace {

nlohmann::json vec(const Vec3& v) { return {v(0), v(1), v(2)}; }

nlohmann::json quality_json(const QualityReport& q) {
  return {{"panels", q.panels},
          {"triangles", q.triangles},
          {"quads", q.quads},
          {"size_min", q.size_min},
          {"size_median", q.size_median},
          {"size_max", q.size_max},
          {"aspect_min", q.aspect_min},
          {"aspect_median", q.aspect_median},
          {"aspect_max", q.aspect_max},
          {"degenerate", q.degenerate},
          {"boundary_edges", q.boundary_edges},
          {"boundary_edges_off_waterline", q.boundary_edges_off_waterline},
          {"non_manifold_edges", q.non_manifold_edges},
          {"inconsistent_edges", q.inconsistent_edges},
          {"diffracting_above_waterline", q.diffracting_above_waterline},
          {"panels_too_large", q.panels_too_large},
          {"wavelength", q.wavelength},
          {"errors", q.errors}};
}

Vec3 parse_vec3(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 3) throw InputError("command line", what + ": expected three numbers");
  return {v[0], v[1], v[2]};
}

struct InfoOptions {
  std::string file;
  bool json = false;
  double scale = 1.0, rho = 1025.0, g = 9.81, mass = 0.0, omega_max = 0.0;
  std::vector<double> cog{0, 0, 0}, ref;
  std::vector<double> move;
  double heel = 0, trim = 0;
};

nlohmann::json info_json(const InfoOptions& o, const PreparedMesh& p, const HydroInput& hi, const Hydrostatics& h,
                         const std::vector<std::string>& warnings) {
  nlohmann::json j;
  j["file"] = o.file;
  j["conventions"] =
      "SI units; x forward, y port, z up, z=0 mean free surface; normals out of the body; "
      "stiffness about reference_point, WAMIT/AQWA form";
  j["closed_input"] = p.was_closed;
  j["hulls"] = p.hulls;
  j["panels"] = {{"total", p.mesh.panel_count()},
                 {"diffracting", p.wetted.panel_count()},
                 {"non_diffracting", p.mesh.panel_count() - p.wetted.panel_count()},
                 {"split", p.split_info.panels_split}};
  j["quality"] = quality_json(p.wetted_quality);
  j["volume"] = h.volume;
  j["volumes_xyz"] = vec(h.volumes);
  j["volume_spread"] = h.volume_spread;
  j["displacement"] = o.rho * h.volume;
  j["wetted_area"] = h.wetted_area;
  j["centre_of_buoyancy"] = vec(h.centre_of_buoyancy);
  j["waterplane_area"] = h.waterplane_area;
  j["centre_of_flotation"] = vec(h.centre_of_flotation);
  j["waterline_length"] = h.waterline_length;
  j["waterline_breadth"] = h.waterline_breadth;
  j["draft"] = h.draft;
  j["i_transverse"] = h.i_transverse;
  j["i_longitudinal"] = h.i_longitudinal;
  j["bm_transverse"] = h.bm_transverse;
  j["bm_longitudinal"] = h.bm_longitudinal;
  j["mass"] = h.mass;
  j["cog"] = vec(hi.cog);
  j["reference_point"] = vec(hi.reference_point);
  j["gm_transverse"] = h.gm_transverse;
  j["gm_longitudinal"] = h.gm_longitudinal;
  j["hydrostatic_stiffness"] = io::matrix_json(h.stiffness);
  j["rho"] = o.rho;
  j["g"] = o.g;
  j["warnings"] = warnings;
  return j;
}

void print_info(const InfoOptions& o, const PreparedMesh& p, const HydroInput& hi, const Hydrostatics& h,
                const std::vector<std::string>& warnings) {
  std::cout << fmt::format("seabem mesh info: {}\n", o.file);
  std::cout << fmt::format("  input: {} ({} panels{}), {} hull(s)\n",
                           p.was_closed ? "closed hull, split at z = 0" : "wetted surface", p.mesh.panel_count(),
                           p.was_closed ? fmt::format(", {} cut", p.split_info.panels_split) : "", p.hulls);
  const auto& q = p.wetted_quality;
  const int lid = static_cast<int>(p.wetted.panels_in(Zone::Lid).size());
  std::cout << fmt::format(
      "  wetted panels {} ({} quads, {} triangles): diffracting {}, interior free surface (lid) {}; non-diffracting "
      "{}\n",
      q.panels, q.quads, q.triangles, q.panels - lid, lid, p.mesh.panel_count() - p.wetted.panel_count());
  std::cout << fmt::format("  panel size min/median/max {:.4g} / {:.4g} / {:.4g} m, aspect max {:.3g}, degenerate {}\n",
                           q.size_min, q.size_median, q.size_max, q.aspect_max, q.degenerate);
  std::cout << fmt::format(
      "  volume {:.6g} m^3 (x/y/z forms {:.6g} {:.6g} {:.6g}, spread {:.2e}), displacement {:.6g} kg\n", h.volume,
      h.volumes(0), h.volumes(1), h.volumes(2), h.volume_spread, o.rho * h.volume);
  std::cout << fmt::format("  centre of buoyancy ({:.5g}, {:.5g}, {:.5g}) m, wetted area {:.6g} m^2\n",
                           h.centre_of_buoyancy(0), h.centre_of_buoyancy(1), h.centre_of_buoyancy(2), h.wetted_area);
  std::cout << fmt::format(
      "  waterplane area {:.6g} m^2, centre of flotation ({:.5g}, {:.5g}), Lwl {:.5g} m, Bwl {:.5g} m, T {:.5g} "
      "m\n",
      h.waterplane_area, h.centre_of_flotation(0), h.centre_of_flotation(1), h.waterline_length, h.waterline_breadth,
      h.draft);
  std::cout << fmt::format(
      "  BM_T {:.5g} m, BM_L {:.5g} m, GM_T {:.5g} m, GM_L {:.5g} m (mass {:.6g} kg, CoG z {:.4g} m)\n",
      h.bm_transverse, h.bm_longitudinal, h.gm_transverse, h.gm_longitudinal, h.mass, hi.cog(2));
  std::cout << "  hydrostatic stiffness (N/m, N, N m) about the reference point:\n";
  for (int r = 0; r < 6; ++r) {
    std::cout << "   ";
    for (int k = 0; k < 6; ++k) std::cout << fmt::format(" {:12.5e}", h.stiffness(r, k));
    std::cout << "\n";
  }
  for (const auto& w : warnings) std::cout << "  warning: " << w << "\n";
}

int run_info(const InfoOptions& o) {
  PrepareOptions po;
  po.length_scale = o.scale;
  po.rotation = heel_trim_rotation(o.heel, o.trim);
  if (!o.move.empty()) po.translation = parse_vec3(o.move, "--move");
  po.omega_max = o.omega_max;
  po.g = o.g;
  const PreparedMesh p = prepare_mesh(o.file, po);
  HydroInput hi;
  hi.rho = o.rho;
  hi.g = o.g;
  hi.mass = o.mass;
  hi.cog = parse_vec3(o.cog, "--cog");
  hi.reference_point = o.ref.empty() ? hi.cog : parse_vec3(o.ref, "--ref");
  const Hydrostatics h = compute_hydrostatics(p.wetted, hi);
  std::vector<std::string> warnings = p.warnings;
  warnings.insert(warnings.end(), h.warnings.begin(), h.warnings.end());
  if (o.json)
    std::cout << info_json(o, p, hi, h, warnings).dump(2) << "\n";
  else
    print_info(o, p, hi, h, warnings);
  return 0;
}

void register_info(CLI::App& mesh_cmd, Runner& runner) {
  auto* info = mesh_cmd.add_subcommand("info", "Quality report and hydrostatics of a hull mesh");
  auto o = std::make_shared<InfoOptions>();
  info->add_option("file", o->file, "Mesh file (.gdf .dat .pnl .stl .obj .ply .off ...)")->required();
  info->add_flag("--json", o->json, "JSON output (stable keys)");
  info->add_option("--scale", o->scale, "Length scale (1e-3 for a file in millimetres)");
  info->add_option("--rho", o->rho, "Water density, kg/m^3")->default_val(1025.0);
  info->add_option("--g", o->g, "Gravity, m/s^2")->default_val(9.81);
  info->add_option("--mass", o->mass, "Mass, kg (default: displaced mass)");
  info->add_option("--cog", o->cog, "Centre of gravity x y z, m")->expected(3);
  info->add_option("--ref", o->ref, "Reference point of the stiffness matrix x y z (default: CoG)")->expected(3);
  info->add_option("--move", o->move, "Translate the mesh by dx dy dz, m")->expected(3);
  info->add_option("--heel", o->heel, "Heel, degrees (about x)");
  info->add_option("--trim", o->trim, "Trim, degrees (about y, positive bow down)");
  info->add_option("--omega-max", o->omega_max, "Highest frequency, rad/s (lambda/6 panel check)");
  info->callback([&runner, o] { runner = [o] { return run_info(*o); }; });
}

void register_convert(CLI::App& mesh_cmd, Runner& runner) {
  auto* convert = mesh_cmd.add_subcommand("convert", "Convert a mesh between formats (by extension)");
  auto in = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  auto scale = std::make_shared<double>(1.0);
  convert->add_option("input", *in, "Input mesh")->required();
  convert->add_option("output", *out, "Output mesh (.gdf .dat .vtk .vtp .stl .obj)")->required();
  convert->add_option("--scale", *scale, "Length scale applied on reading (1e-3 for millimetres)");
  convert->callback([&runner, in, out, scale] {
    runner = [in, out, scale] {
      ReadOptions ro;
      ro.length_scale = *scale;
      const Mesh m = read_mesh(*in, ro);
      write_mesh(m, *out);
      std::cout << fmt::format("seabem: wrote {} ({} panels)\n", *out, m.panel_count());
      return 0;
    };
  });
}

struct RepairCommand {
  std::string in, out;
  double scale = 1.0;
  RepairOptions options;
};

/// `seabem mesh repair IN OUT`: the repaired mesh and a line per change; exit 1 (and OUT still
/// written) when panels cross one another, which repair does not change.
int run_repair(const RepairCommand& o) {
  ReadOptions ro;
  ro.length_scale = o.scale;
  const RepairResult r = repair_mesh(read_mesh(o.in, ro), o.options);
  write_mesh(r.mesh, o.out);
  std::cout << fmt::format("seabem mesh repair: {} -> {}\n", o.in, o.out);
  for (const auto& line : r.report.lines()) std::cout << "  " << line << "\n";
  if (r.report.self_intersecting_pairs > 0) {
    std::cerr << fmt::format("seabem: warning: {}: {} pairs of panels cross one another; fix them in the CAD model\n",
                             o.out, r.report.self_intersecting_pairs);
    return 1;
  }
  return 0;
}

void register_repair(CLI::App& mesh_cmd, Runner& runner) {
  auto* cmd = mesh_cmd.add_subcommand(
      "repair",
      "Repair a CAD export (CGAL): weld, remove degenerate and duplicate panels, orient out of the body, "
      "fill holes (the waterline opening stays), report self-intersections (docs/meshing.md)");
  auto o = std::make_shared<RepairCommand>();
  cmd->add_option("input", o->in, "Input mesh")->required();
  cmd->add_option("output", o->out, "Repaired mesh (.gdf .dat .vtk .vtp .stl .obj)")->required();
  cmd->add_option("--scale", o->scale, "Length scale applied on reading (1e-3 for millimetres)");
  cmd->add_option("--weld", o->options.weld_tolerance, "Weld vertices closer than this x the bounding-box diagonal")
      ->check(CLI::Range(0.0, 1e-2));
  cmd->add_option("--max-hole-edges", o->options.max_hole_edges, "Fill openings of at most this many edges")
      ->check(CLI::Range(3, 100000));
  cmd->callback([&runner, o] { runner = [o] { return run_repair(*o); }; });
}

struct RemeshCommand {
  std::string in, out;
  double scale = 1.0, omega_max = 0.0, per_wavelength = 6.0, g = 9.81;
  RemeshOptions options;
};

/// `seabem mesh remesh IN OUT --size h | --omega-max w`: the remeshed hull and its edge statistics.
int run_remesh(RemeshCommand o) {
  if (o.options.target_size <= 0 && o.omega_max <= 0)
    throw InputError(o.in, "give the target panel size (--size h, m) or the highest frequency (--omega-max, rad/s)");
  if (o.options.target_size <= 0) o.options.target_size = target_size_for_frequency(o.omega_max, o.g, o.per_wavelength);
  ReadOptions ro;
  ro.length_scale = o.scale;
  const RemeshResult r = remesh(read_mesh(o.in, ro), o.options);
  for (const auto& w : r.warnings) std::cerr << "seabem: warning: " << w << "\n";
  write_mesh(r.mesh, o.out);
  std::cout << fmt::format(
      "seabem mesh remesh: {} -> {}\n  target {:.4g} m: {} panels in, {} triangles out; edges median {:.4g} m, 90 % "
      "below {:.4g} m, shortest {:.4g} m; {} feature edges kept (sharp at {:g} deg, waterline, borders); largest turn "
      "between neighbouring panels {:.1f} deg{}\n",
      o.in, o.out, o.options.target_size, r.input_panels, r.mesh.panel_count(), r.median_edge, r.p90_edge,
      r.shortest_edge, r.feature_edges, o.options.feature_angle_deg, r.largest_turn_deg,
      o.options.max_turn_deg > 0
          ? fmt::format(" ({} finer sizes for --max-turn {:g})", r.curvature_passes, o.options.max_turn_deg)
          : "");
  return 0;
}

void register_remesh(CLI::App& mesh_cmd, Runner& runner) {
  auto* cmd = mesh_cmd.add_subcommand(
      "remesh",
      "Remesh a hull to a target panel size (CGAL isotropic remeshing; sharp edges and the waterline kept; "
      "docs/meshing.md)");
  auto o = std::make_shared<RemeshCommand>();
  cmd->add_option("input", o->in, "Input mesh (a manifold surface: run mesh repair first if needed)")->required();
  cmd->add_option("output", o->out, "Remeshed hull (.gdf .dat .vtk .vtp .stl .obj)")->required();
  cmd->add_option("--size", o->options.target_size, "Target edge length, m")->check(CLI::PositiveNumber);
  cmd->add_option("--omega-max", o->omega_max, "Highest frequency, rad/s: size = lambda / per-wavelength")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--per-wavelength", o->per_wavelength, "Panels per shortest wavelength (default 6)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--feature-angle", o->options.feature_angle_deg, "Dihedral angle of a sharp edge, deg (30)")
      ->check(CLI::Range(1.0, 179.0));
  cmd->add_option("--max-turn", o->options.max_turn_deg,
                  "Curvature: smaller panels (down to size/8) where neighbouring panels would turn by more, deg "
                  "(default 0: uniform size)")
      ->check(CLI::Range(2.0, 60.0));
  cmd->add_option("--iterations", o->options.iterations, "Remeshing iterations (5)")->check(CLI::Range(1, 100));
  cmd->add_option("--scale", o->scale, "Length scale applied on reading (1e-3 for millimetres)");
  cmd->callback([&runner, o] { runner = [o] { return run_remesh(*o); }; });
}

int run_split(const std::string& in, const std::string& prefix, const std::string& ext) {
  PrepareOptions po;
  const PreparedMesh p = prepare_mesh(in, po);
  std::filesystem::path base =
      prefix.empty() ? std::filesystem::path(in).replace_extension("") : std::filesystem::path(prefix);
  const auto wet = base.string() + "_diffracting." + ext;
  const auto dry = base.string() + "_nondiffracting." + ext;
  write_mesh(p.wetted, wet);
  std::vector<int> above = p.mesh.panels_in(Zone::NonDiffracting);
  const Mesh dry_mesh = subset(p.mesh, above);
  if (dry_mesh.panel_count() > 0) write_mesh(dry_mesh, dry);
  if (ext != "vtk" && ext != "vtp") write_vtk(base.string() + "_zones.vtk", p.mesh);
  std::cout << fmt::format("seabem: {} diffracting panels -> {}\n", p.wetted.panel_count(), wet);
  std::cout << fmt::format("seabem: {} non-diffracting panels{}\n", dry_mesh.panel_count(),
                           dry_mesh.panel_count() > 0 ? " -> " + dry : " (none)");
  std::cout << fmt::format("seabem: {} panels cut at the waterline, {} hull(s)\n", p.split_info.panels_split, p.hulls);
  for (const auto& w : p.warnings) std::cout << "warning: " << w << "\n";
  return 0;
}

void register_split(CLI::App& mesh_cmd, Runner& runner) {
  auto* split =
      mesh_cmd.add_subcommand("split", "Cut a hull at z = 0 and write the diffracting and non-diffracting zones");
  auto in = std::make_shared<std::string>(), prefix = std::make_shared<std::string>(),
       ext = std::make_shared<std::string>("gdf");
  split->add_option("input", *in, "Input mesh (closed hull or wetted surface)")->required();
  split->add_option("--prefix", *prefix, "Output path prefix (default: input without extension)");
  split->add_option("--format", *ext, "Output format extension: gdf, dat, vtk, vtp, stl, obj")->default_val("gdf");
  split->callback([&runner, in, prefix, ext] { runner = [in, prefix, ext] { return run_split(*in, *prefix, *ext); }; });
}

struct GenerateOptions {
  std::string kind, out;
  double radius = 1, length = 1, breadth = 1, draft = 1, separation = 4.5, freeboard = 0.5;
  double bow_exponent = 4, stern_exponent = 4, transom = 0, volume = 0, lcb = 0;
  bool lcb_given = false;
  int resolution = 8;
  bool closed = false;
};

int run_generate(const GenerateOptions& o) {
  HullSpec s;
  if (o.kind == "hemisphere")
    s.kind = HullKind::Hemisphere;
  else if (o.kind == "cylinder")
    s.kind = HullKind::Cylinder;
  else if (o.kind == "box")
    s.kind = HullKind::Box;
  else if (o.kind == "wigley")
    s.kind = HullKind::Wigley;
  else if (o.kind == "catamaran")
    s.kind = HullKind::Catamaran;
  else
    throw InputError(
        "command line",
        "mesh generate: expected hemisphere, cylinder, box, wigley or catamaran but found '" + o.kind + "'");
  s.radius = o.radius;
  s.length = o.length;
  s.breadth = o.breadth;
  s.draft = o.draft;
  s.separation = o.separation;
  s.resolution = o.resolution;
  s.closed = o.closed;
  s.freeboard = o.freeboard;
  s.bow_exponent = o.bow_exponent;
  s.stern_exponent = o.stern_exponent;
  s.transom = o.transom;
  if ((o.volume > 0) != o.lcb_given)
    throw InputError("command line",
                     "mesh generate: --volume and --lcb go together (the exponents are solved for both)");
  s.target_volume = o.volume;
  s.target_lcb = o.lcb;
  s = solve_catamaran_shape(s);
  const Mesh m = generate_hull(s);
  WriteOptions wo;
  std::string shape;
  if (s.kind == HullKind::Catamaran)
    shape = fmt::format("bow exponent {:.12g} stern exponent {:.12g} transom {:.6g}", s.bow_exponent, s.stern_exponent,
                        s.transom);
  wo.header = fmt::format("seabem {} mesh generate {} (resolution {}{}){}{}", kVersion, o.kind, o.resolution,
                          o.closed ? ", closed" : "", shape.empty() ? "" : " ", shape);
  write_mesh(m, o.out, wo);
  std::cout << fmt::format("seabem: wrote {} ({} panels{}{})\n", o.out, m.panel_count(), shape.empty() ? "" : "; ",
                           shape);
  return 0;
}

void register_generate(CLI::App& mesh_cmd, Runner& runner) {
  auto* gen = mesh_cmd.add_subcommand("generate", "Generate an analytical hull mesh");
  auto o = std::make_shared<GenerateOptions>();
  gen->add_option("kind", o->kind, "hemisphere | cylinder | box | wigley | catamaran")->required();
  gen->add_option("output", o->out, "Output mesh file")->required();
  gen->add_option("--radius", o->radius, "Radius, m (hemisphere, cylinder)");
  gen->add_option("--length", o->length, "Length, m (box, wigley, catamaran demihull)");
  gen->add_option("--breadth", o->breadth, "Breadth, m (box, wigley, catamaran demihull)");
  gen->add_option("--draft", o->draft, "Draft, m");
  gen->add_option("--separation", o->separation, "Catamaran demihull centreline spacing, m");
  gen->add_option("--resolution", o->resolution, "Panels along the draft");
  gen->add_flag("--closed", o->closed, "Closed hull with a deck (exercises the waterline split)");
  gen->add_option("--freeboard", o->freeboard, "Deck height above z = 0 for --closed, m");
  gen->add_option("--bow-exponent", o->bow_exponent, "Catamaran: waterline exponent forward of midship (default 4)");
  gen->add_option("--stern-exponent", o->stern_exponent, "Catamaran: waterline exponent aft of midship (default 4)");
  gen->add_option("--transom", o->transom, "Catamaran: transom breadth / demihull breadth, 0 <= t < 1 (default 0)");
  gen->add_option("--volume", o->volume,
                  "Catamaran: displaced volume of both demihulls, m^3 (with --lcb: the exponents are solved)");
  gen->add_option("--lcb", o->lcb, "Catamaran: centre of buoyancy x from midship, m, + forward (with --volume)")
      ->each([o](const std::string&) { o->lcb_given = true; });
  gen->callback([&runner, o] { runner = [o] { return run_generate(*o); }; });
}

}  // namespace

void register_mesh_commands(CLI::App& app, Runner& runner) {
  auto* mesh_cmd = app.add_subcommand("mesh", "Mesh import, conversion, waterline split and hydrostatics");
  mesh_cmd->require_subcommand(1);
  register_info(*mesh_cmd, runner);
  register_convert(*mesh_cmd, runner);
  register_repair(*mesh_cmd, runner);
  register_remesh(*mesh_cmd, runner);
  register_split(*mesh_cmd, runner);
  register_generate(*mesh_cmd, runner);
}

}  // namespace seabem::app
