// SPDX-License-Identifier: GPL-3.0-or-later
// Strip theory against experiment: Wigley III (Journee 1992, Delft report 909) in head seas, heave
// and pitch at Fn 0 (Table 10-III, lambda/L >= 1) and heave at Fn 0.2 and 0.3 (Table 8-III), as
// transcribed in the shared folder's reference/analytic/wigley_journee1992_spot_values.csv.
// Zero-speed strip coefficients at the encounter frequency with the Salvesen-Tuck-Faltinsen speed
// terms; heave and pitch free (as the model was), CoG and k_yy of the report, fresh water.
// Tolerance 15 % of the measured value (linear potential theory against a model test, the 3-D
// panel method's bound in run_wigley_test); measured differences: heave 1-11 %, pitch 8-12 %, the
// Fn 0.3 resonance peak (lambda/L 1.25) 1.38 against 1.28.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seabem/solver/solver.hpp"
#include "seabem/strip/hull.hpp"
#include "test_support.hpp"
#include "wigley3.hpp"

namespace seabem::test {
namespace {

/// The comparison with close-fit sections (lewis false) or Lewis forms.
void compare_with_journee(bool lewis) {
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/wigley_journee1992_spot_values.csv");
  const Table ref = read_csv(shared_dir() / "reference/analytic/wigley_journee1992_spot_values.csv");
  const double L = 3.0, g = 9.81, rho = 1000.0;  // fresh water
  const Mesh hull = wigley3_mesh(32, 6);
  const Eigen::Vector3d cog(0, 0, 0.170 - 0.1875);  // KG 0.170 m above the keel
  strip::StripOptions o;
  o.rho = rho, o.lewis = lewis;
  const strip::StripHydrostatics h = strip::strip_hydrostatics(hull, cog, rho, g);
  const double m = rho * h.volume, kyy = 0.25 * L;
  const Eigen::Matrix3d inertia = (Eigen::Vector3d(0.1, kyy, kyy).array().square() * m).matrix().asDiagonal();
  const Eigen::Matrix<double, 6, 6> mass = solver::rigid_body_mass_matrix(m, cog, inertia, Eigen::Vector3d::Zero());
  const strip::StripModel model(hull, o);
  int compared = 0;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    if (ref.text(r, "hull") != "III") continue;
    const std::string table = ref.text(r, "table"), quantity = ref.text(r, "quantity");
    const double fn = ref.number(r, "Fn"), lol = ref.number(r, "x"), measured = ref.number(r, "value");
    if (!(table == "8-III" || (table == "10-III" && lol >= 1.0))) continue;
    const bool heave = quantity.rfind("heave", 0) == 0;
    const double omega = std::sqrt(2 * std::numbers::pi * g / (lol * L));
    const strip::StripResponse s =
        model.response(omega, std::numbers::pi, fn * std::sqrt(g * L), mass, h.stiffness, {2, 4});
    const double value = heave ? std::abs(s.rao(2)) : std::abs(s.rao(4)) * L / (2 * std::numbers::pi);
    std::printf("%s Fn %.1f lambda/L %.3f %s: measured %.2f strip %.3f\n", lewis ? "Lewis" : "close-fit", fn, lol,
                heave ? "heave" : "pitch", measured, value);
    EXPECT_NEAR(value, measured, 0.15 * measured) << "Fn " << fn << " lambda/L " << lol << " " << quantity;
    EXPECT_LT(s.energy_mismatch, 0.03) << "Fn " << fn << " lambda/L " << lol;  // the 2-D solutions' own check
    ++compared;
  }
  EXPECT_EQ(compared, 17);
}

TEST(StripWigley, HeaveAndPitchAgainstJournee1992) { compare_with_journee(false); }

// The cheap option, each section's Lewis form (its breadth, draft and area; the pointed ends keep
// their own contours): the same 17 values within the same 15 %.
TEST(StripWigley, LewisSectionsAgainstJournee1992) { compare_with_journee(true); }

}  // namespace
}  // namespace seabem::test
