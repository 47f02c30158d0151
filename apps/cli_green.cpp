// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem green eval`: the point-source Green function and its gradient, split into parts.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "seabem/error.hpp"
#include "seabem/green/green.hpp"
#include "seabem/version.hpp"

namespace seabem::app {
namespace {

Vec3 parse_point(const std::string& s, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InputError("command line", what + ": expected three numbers x,y,z but found '" + s + "'");
    }
  }
  if (v.size() != 3) throw InputError("command line", what + ": expected three numbers x,y,z but found '" + s + "'");
  return {v[0], v[1], v[2]};
}

double parse_depth(const std::string& s) {
  if (s == "inf" || s == "INF" || s == "infinite") return std::numeric_limits<double>::infinity();
  try {
    std::size_t used = 0;
    const double h = std::stod(s, &used);
    if (used != s.size() || !(h > 0)) throw std::invalid_argument("bad");
    return h;
  } catch (const std::exception&) {
    throw InputError("command line", "--depth: expected 'inf' or a positive depth in metres but found '" + s + "'");
  }
}

nlohmann::json cjson(green::cplx c) { return {c.real(), c.imag()}; }
nlohmann::json vjson(const Eigen::Vector3cd& v) { return {cjson(v(0)), cjson(v(1)), cjson(v(2))}; }

struct GreenOptions {
  std::string depth = "inf";
  double omega = 1.0;
  double g = 9.81;
  std::vector<std::string> fields;
  std::string source;
  bool json = false;
};

/// `seabem green eval`: text or JSON output of the Green function at the field points.
int run_green_eval(const GreenOptions& opt) {
  green::GreenSettings s;
  s.omega = opt.omega;
  s.g = opt.g;
  s.depth = parse_depth(opt.depth);
  if (!(s.omega > 0)) throw InputError("command line", "--omega: expected a positive frequency in rad/s");
  const Vec3 xi = parse_point(opt.source, "--source");
  auto gf = green::make_green_function(s);
  const double K = s.omega * s.omega / s.g;
  nlohmann::json out;
  out["conventions"] =
      "G = 1/r + image + wave (no 1/(4 pi)); time dependence exp(-i omega t); z up, z=0 free surface; "
      "gradient w.r.t. the field point; complex numbers as [re, im]";
  out["settings"] = gf->settings();
  out["omega"] = s.omega;
  out["g"] = s.g;
  out["K"] = K;
  out["depth"] = std::isinf(s.depth) ? nlohmann::json("inf") : nlohmann::json(s.depth);
  out["source"] = {xi(0), xi(1), xi(2)};
  out["points"] = nlohmann::json::array();
  for (const auto& f : opt.fields) {
    const Vec3 x = parse_point(f, "--field");
    const green::PointGreen p = gf->point(x, xi);
    out["points"].push_back({{"field", {x(0), x(1), x(2)}},
                             {"rankine", cjson(p.rankine)},
                             {"image", cjson(p.image)},
                             {"wave", cjson(p.wave)},
                             {"total", cjson(p.total)},
                             {"grad_rankine", vjson(p.grad_rankine)},
                             {"grad_image", vjson(p.grad_image)},
                             {"grad_wave", vjson(p.grad_wave)},
                             {"grad_total", vjson(p.grad_total)}});
  }
  if (opt.json) {
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "# seabem " << kVersion << " green eval: " << out["conventions"].get<std::string>() << "\n";
  {  // every line of the (multi-line) settings as a comment
    std::string settings = gf->settings();
    for (std::size_t pos = settings.find('\n'); pos != std::string::npos; pos = settings.find('\n', pos + 3))
      settings.replace(pos, 1, "\n# ");
    std::cout << "# " << settings << "\n";
  }
  std::cout << fmt::format("# omega = {} rad/s, g = {} m/s^2, K = {} 1/m, depth = {}\n", s.omega, s.g, K, opt.depth);
  auto c = [](green::cplx v) { return fmt::format("{:+.10e} {:+.10e}i", v.real(), v.imag()); };
  for (const auto& f : opt.fields) {
    const Vec3 x = parse_point(f, "--field");
    const green::PointGreen p = gf->point(x, xi);
    std::cout << fmt::format("field ({}, {}, {})  source ({}, {}, {})\n", x(0), x(1), x(2), xi(0), xi(1), xi(2));
    std::cout << "  G        rankine " << c(p.rankine) << "\n  G        image   " << c(p.image)
              << "\n  G        wave    " << c(p.wave) << "\n  G        total   " << c(p.total) << "\n";
    const char* axis[3] = {"dG/dx", "dG/dy", "dG/dz"};
    for (int k = 0; k < 3; ++k)
      std::cout << fmt::format("  {:<8} rankine {}\n  {:<8} image   {}\n  {:<8} wave    {}\n  {:<8} total   {}\n",
                               axis[k], c(p.grad_rankine(k)), axis[k], c(p.grad_image(k)), axis[k], c(p.grad_wave(k)),
                               axis[k], c(p.grad_total(k)));
  }
  return 0;
}

}  // namespace

void register_green_commands(CLI::App& app, Runner& runner) {
  auto* green_cmd = app.add_subcommand("green", "Free-surface Green function tools");
  green_cmd->require_subcommand(1);
  auto* eval = green_cmd->add_subcommand(
      "eval", "Point-source Green function G = 1/r + ... (no 1/(4 pi)) and its gradient w.r.t. the field point");
  auto opt = std::make_shared<GreenOptions>();
  eval->add_option("--depth", opt->depth, "Water depth in metres, or inf")->default_val("inf");
  eval->add_option("--omega", opt->omega, "Wave frequency, rad/s")->required();
  eval->add_option("--g", opt->g, "Gravity, m/s^2")->default_val(9.81);
  eval->add_option("--field", opt->fields, "Field point x,y,z in metres (repeatable)")->required();
  eval->add_option("--source", opt->source, "Source point x,y,z in metres")->required();
  eval->add_flag("--json", opt->json, "JSON output");
  eval->callback([&runner, opt] { runner = [opt] { return run_green_eval(*opt); }; });
}

}  // namespace seabem::app
