// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem sweep DECK`: the catamaran generator's hull varied at constant displacement (sweep.hpp).
#include "sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <tuple>

#include "seabem/error.hpp"
#include "seabem/io/csv_table.hpp"
#include "seabem/io/files.hpp"
#include "run_outputs.hpp"
#include "strip_run.hpp"

namespace seabem::app {
namespace {

using Key = std::tuple<std::string, double, int>;  // DOF, heading, sea state (0: the RAO peak)

struct Value {
  double value = 0, omega = 0;
  std::string unit;
};

double cell(const io::Table& t, const std::vector<std::string>& row, const char* column) {
  return std::stod(row.at(t.column(column)));
}
const std::string& text(const io::Table& t, const std::vector<std::string>& row, const char* column) {
  return row.at(t.column(column));
}

/// Per (DOF, heading): the largest RAO amplitude (rotations in deg/m) and its wave frequency.
void rao_peaks(const io::Table& t, std::map<Key, Value>& out) {
  for (const auto& row : t.rows) {
    const bool rotation = text(t, row, "unit") == "rad/m";
    const double a = cell(t, row, rotation ? "amplitude_deg" : "amplitude");
    Value& v = out[{text(t, row, "dof"), cell(t, row, "heading_deg"), 0}];
    v.unit = rotation ? "deg/m" : "m/m";
    if (a > v.value) v.value = a, v.omega = cell(t, row, "omega");
  }
}

/// Per (DOF, heading, sea state): the significant amplitude of the motion at the CoG, long-crested.
void significant(const io::Table& t, std::map<Key, Value>& out) {
  for (const auto& row : t.rows) {
    if (text(t, row, "quantity") != "motion" || text(t, row, "location") != "CoG" || text(t, row, "crest") != "long")
      continue;
    Value& v = out[{text(t, row, "component"), cell(t, row, "heading_deg"), std::stoi(text(t, row, "sea_state"))}];
    v.value = cell(t, row, "significant_amplitude"), v.unit = text(t, row, "unit");
  }
}

/// A line plot as SVG: one polyline per series (x ascending), axes with their ranges, a legend.
std::string svg_plot(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                     const std::map<std::string, std::vector<std::pair<double, double>>>& series) {
  const double w = 560, h = 360, left = 70, right = 150, top = 30, bottom = 50;
  double x0 = 1e300, x1 = -1e300, y1 = 0;
  for (const auto& [name, pts] : series)
    for (const auto& [x, y] : pts) x0 = std::min(x0, x), x1 = std::max(x1, x), y1 = std::max(y1, y);
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > 0)) y1 = 1;
  const auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * (w - left - right); };
  const auto py = [&](double y) { return h - bottom - y / (1.05 * y1) * (h - top - bottom); };
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" font-family=\"sans-serif\" "
      "font-size=\"11\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"18\" font-size=\"13\">{3}</text>\n",
      w, h, left, title);
  s += fmt::format("<path d=\"M{} {} V{} H{}\" stroke=\"black\" fill=\"none\"/>\n", left, top, h - bottom, w - right);
  for (int k = 0; k <= 4; ++k) {
    const double x = x0 + (x1 - x0) * k / 4, y = 1.05 * y1 * k / 4;
    s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{:.4g}</text>\n", px(x), h - bottom + 16, x);
    s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{:.3g}</text>\n", left - 6, py(y) + 4, y);
    s += fmt::format("<path d=\"M{} {} H{}\" stroke=\"#ddd\"/>\n", left, py(y), w - right);
  }
  s +=
      fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", (left + w - right) / 2, h - 12, xlabel);
  s += fmt::format("<text x=\"14\" y=\"{}\" transform=\"rotate(-90 14 {})\" text-anchor=\"middle\">{}</text>\n",
                   (top + h - bottom) / 2, (top + h - bottom) / 2, ylabel);
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
  int k = 0;
  for (const auto& [name, pts] : series) {
    const char* c = colours[k % 8];
    std::string d;
    for (const auto& [x, y] : pts) d += fmt::format("{}{:.2f} {:.2f} ", d.empty() ? "M" : "L", px(x), py(y));
    s += fmt::format("<path d=\"{}\" stroke=\"{}\" stroke-width=\"2\" fill=\"none\"/>\n", d, c);
    for (const auto& [x, y] : pts)
      s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", px(x), py(y), c);
    s += fmt::format("<text x=\"{}\" y=\"{}\" fill=\"{}\">{}</text>\n", w - right + 10, top + 16 * (k + 1), c, name);
    ++k;
  }
  return s + "</svg>\n";
}

}  // namespace

SweepSpec::Parameter sweep_parameter(const std::string& name) {
  if (name == "spacing") return SweepSpec::Parameter::Spacing;
  if (name == "beam-draft") return SweepSpec::Parameter::BeamDraft;
  if (name == "length-beam") return SweepSpec::Parameter::LengthBeam;
  throw InputError("seabem sweep", "--vary must be spacing, beam-draft or length-beam, not '" + name + "'");
}

std::string sweep_parameter_name(SweepSpec::Parameter p) {
  return p == SweepSpec::Parameter::Spacing     ? "spacing"
         : p == SweepSpec::Parameter::BeamDraft ? "beam-draft"
                                                : "length-beam";
}

HullSpec swept_hull(const HullSpec& base, SweepSpec::Parameter p, double value, double volume) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError("seabem sweep",
                     fmt::format("the {} values must be positive (got {:g})", sweep_parameter_name(p), value));
  HullSpec h = base;
  h.kind = HullKind::Catamaran;
  if (p == SweepSpec::Parameter::Spacing) {
    h.separation = value;
  } else if (p == SweepSpec::Parameter::BeamDraft) {
    const double bt = base.breadth * base.draft;  // the section scale kept
    h.breadth = std::sqrt(value * bt), h.draft = std::sqrt(bt / value);
  } else {
    const double lb = base.length * base.breadth;  // the waterplane scale kept
    h.breadth = std::sqrt(lb / value), h.length = value * h.breadth;
  }
  h.target_volume = volume, h.target_lcb = 0.0;
  return h;
}

int run_sweep(const RunConfig& cfg, const SweepSpec& spec, const RunOptions& opt) {
  if (cfg.bodies.size() != 1)
    throw deck_error(cfg, "BODY", "seabem sweep varies one body (the catamaran it generates)");
  if (spec.values.empty()) throw InputError("seabem sweep", "--values: give at least one value");
  const BodySpec& body = cfg.bodies.front();
  if (!std::isfinite(body.mass))
    throw deck_error(cfg, "MASS", "seabem sweep keeps the displacement MASS / rho: the deck must give MASS");
  const double volume = body.mass / cfg.rho;
  const std::string name = sweep_parameter_name(spec.parameter);
  const std::filesystem::path dir = cfg.output_dir / "sweep";
  std::filesystem::create_directories(dir);
  std::map<double, std::map<Key, Value>> results;
  std::map<double, HullSpec> hulls;
  int worst = kExitOk;
  for (const double value : spec.values) {
    HullSpec h = swept_hull(spec.base, spec.parameter, value, volume);
    try {
      h = solve_catamaran_shape(h);
    } catch (const Error& e) {
      throw InputError("seabem sweep",
                       fmt::format("{} {:g}: no catamaran of the generator has the displacement {:.6g} m^3 ({})", name,
                                   value, volume, e.what()));
    }
    RunConfig c = cfg;
    MeshSpec mesh;
    mesh.file = dir / fmt::format("{}_{:g} (generated catamaran)", name, value);
    mesh.panels = std::make_shared<const Mesh>(generate_hull(h));
    c.bodies.front().meshes = {mesh};
    c.bodies.front().cog = Eigen::Vector3d(0, 0, body.cog ? body.cog->z() : 0.0);
    c.output_dir = dir / fmt::format("{}_{:g}", name, value);
    RunRecords records;
    RunOptions o = opt;
    o.records = &records, o.no_report = true, o.quiet = true;
    if (!opt.quiet)
      std::cout << fmt::format("seabem sweep: {} = {:g} (L {:.4g} m, b {:.4g} m, T {:.4g} m, spacing {:.4g} m), {}\n",
                               name, value, h.length, h.breadth, h.draft, h.separation,
                               spec.strip ? "strip theory" : "panel method")
                << std::flush;
    worst = std::max(worst, spec.strip ? run_strip(c, o) : run_config(c, o));
    const auto& tables = records.report.tables;
    if (tables.count("rao")) rao_peaks(tables.at("rao"), results[value]);
    if (tables.count("statistics")) significant(tables.at("statistics"), results[value]);
    hulls[value] = h;
  }
  std::vector<std::string> header = output_header(cfg, fmt::format("seabem sweep: the catamaran's {} varied", name));
  header.push_back(fmt::format(
      "each row: one value of {} ({}), the hull generated at the displacement {:.6g} m^3 with the centre of buoyancy "
      "at midship and the CoG above it; peak = the largest RAO over the frequencies (rotations in deg/m) and its "
      "omega; significant = 2 sqrt(m0) of the motion at the CoG in the sea state, long-crested; runs in "
      "sweep/{}_<value>/",
      name, spec.strip ? "strip theory" : "panel method", volume, name));
  io::CsvTable t(header, {"parameter", "value", "length", "breadth", "draft", "spacing", "method", "kind", "dof",
                          "heading_deg", "sea_state", "result", "unit", "omega"});
  std::map<std::string, std::map<std::string, std::vector<std::pair<double, double>>>> figures;  // dof -> series
  for (const auto& [value, rows] : results) {
    const HullSpec& h = hulls.at(value);
    for (const auto& [key, v] : rows) {
      const auto& [dof, heading, sea] = key;
      t.row({name, io::CsvTable::num(value), io::CsvTable::num(h.length), io::CsvTable::num(h.breadth),
             io::CsvTable::num(h.draft), io::CsvTable::num(h.separation), spec.strip ? "strip" : "panel",
             sea == 0 ? "peak" : "significant", dof, io::CsvTable::num(heading), std::to_string(sea),
             io::CsvTable::num(v.value), v.unit, sea == 0 ? io::CsvTable::num(v.omega) : ""});
      if (sea == 0) figures[dof + " (" + v.unit + ")"][fmt::format("{:g} deg", heading)].emplace_back(value, v.value);
    }
  }
  t.write(dir / "sweep.csv");
  for (const auto& [dof, series] : figures) {
    const std::string stem = dof.substr(0, dof.find(' '));
    io::atomic_write(dir / fmt::format("sweep_{}.svg", stem),
                     svg_plot(fmt::format("Peak {} RAO against {} ({})", stem, name, spec.strip ? "strip" : "panel"),
                              name, "peak |RAO| " + dof.substr(dof.find(' ') + 1), series));
  }
  if (!opt.quiet)
    std::cout << fmt::format("seabem sweep: {} runs; sweep.csv and one figure per DOF in {}\n", spec.values.size(),
                             dir.string());
  return worst;
}

}  // namespace seabem::app
