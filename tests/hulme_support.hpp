// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// Test-only: the Hulme (1982) floating-hemisphere table of the shared references and the solver's
/// nondimensional heave and surge coefficients on a hemisphere mesh, in the table's form.
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "seabem/solver/solver.hpp"
#include "test_support.hpp"

namespace seabem::test {

/// A / (rho 2/3 pi R^3) and B / (rho omega 2/3 pi R^3) of surge (11) and heave (33), R = 1.
struct HemiValues {
  double A11, B11, A33, B33;
};

/// reference/analytic/hulme1982_hemisphere.csv: per mode ("heave", "surge"), K -> (A, B), and the
/// largest |A| and |B| over K (the scale of the tests' tolerances).
struct HulmeTable {
  std::map<std::string, std::map<double, std::pair<double, double>>> values;
  std::map<std::string, std::pair<double, double>> max;
};

inline HulmeTable read_hulme_table() {
  const auto csv = read_csv(shared_dir() / "reference/analytic/hulme1982_hemisphere.csv");
  HulmeTable t;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    if (csv.text(i, "kind") != "table") continue;
    const std::string mode = csv.text(i, "mode");
    const double A = csv.number(i, "A_nd"), B = csv.number(i, "B_nd");
    t.values[mode][csv.number(i, "K")] = {A, B};
    t.max[mode].first = std::max(t.max[mode].first, std::abs(A));
    t.max[mode].second = std::max(t.max[mode].second, std::abs(B));
  }
  return t;
}

/// The solver's coefficients of a unit hemisphere mesh at K = omega^2 R / g (rho 1025, g 9.81).
inline std::map<double, HemiValues> solve_hemisphere(const Mesh& mesh, const std::vector<double>& Ks,
                                                     bool lid = false) {
  constexpr double rho = 1025.0, g = 9.81;
  solver::SolverSettings s;
  s.rho = rho;
  s.g = g;
  s.lid = lid;
  solver::Solver solver({solver::RigidBody{"hemisphere", mesh, Vec3::Zero()}}, s);
  std::map<double, HemiValues> out;
  const double nd = rho * 2.0 / 3.0 * std::numbers::pi;
  for (double K : Ks) {
    const double w = std::sqrt(K * g);
    const solver::FrequencyResult r = solver.solve(w);
    EXPECT_TRUE(r.ok) << r.error;
    out[K] = {r.added_mass(0, 0) / nd, r.damping(0, 0) / (nd * w), r.added_mass(2, 2) / nd, r.damping(2, 2) / (nd * w)};
  }
  return out;
}

}  // namespace seabem::test
