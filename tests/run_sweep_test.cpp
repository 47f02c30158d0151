// SPDX-License-Identifier: GPL-3.0-or-later
// `seabem sweep` (apps/sweep.hpp): the hulls keep the displacement and take the parameter's value;
// the strip sweep of the demihull spacing moves the roll resonance up, as the roll restoring grows
// with the square of the spacing and the deck's roll inertia stays.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "run_test_support.hpp"
#include "seabem/mesh/hydrostatics.hpp"
#include "sweep.hpp"

namespace seabem::test {
namespace {

// Every parameter: the generated hull's displaced volume is the target (1e-9, the generator's Newton
// on the panelled hydrostatics), its centre of buoyancy at midship, and the parameter has its value
// with the product the sweep keeps (b T, L b) unchanged.
TEST(RunSweep, HullsKeepTheDisplacementAndTakeTheValue) {
  const HullSpec base = usv_catamaran_spec(4);
  const double volume = 15.67;
  for (const auto p : {app::SweepSpec::Parameter::Spacing, app::SweepSpec::Parameter::BeamDraft,
                       app::SweepSpec::Parameter::LengthBeam})
    for (const double value : p == app::SweepSpec::Parameter::Spacing     ? std::vector<double>{3.5, 5.5}
                              : p == app::SweepSpec::Parameter::BeamDraft ? std::vector<double>{1.8, 2.8}
                                                                          : std::vector<double>{7.0, 9.0}) {
      const HullSpec h = app::swept_hull(base, p, value, volume);
      HydroInput in;
      in.cog = Eigen::Vector3d::Zero();
      const Hydrostatics hs = compute_hydrostatics(generate_hull(h), in);
      EXPECT_NEAR(hs.volume, volume, 1e-9 * volume) << app::sweep_parameter_name(p) << " " << value;
      EXPECT_NEAR(hs.centre_of_buoyancy.x(), 0.0, 1e-6 * h.length) << value;
      if (p == app::SweepSpec::Parameter::Spacing) {
        EXPECT_EQ(h.separation, value);
        EXPECT_EQ(h.breadth, base.breadth);
      } else if (p == app::SweepSpec::Parameter::BeamDraft) {
        EXPECT_NEAR(h.breadth / h.draft, value, 1e-12 * value);
        EXPECT_NEAR(h.breadth * h.draft, base.breadth * base.draft, 1e-12);
      } else {
        EXPECT_NEAR(h.length / h.breadth, value, 1e-12 * value);
        EXPECT_NEAR(h.length * h.breadth, base.length * base.breadth, 1e-12);
      }
    }
  EXPECT_THROW(app::swept_hull(base, app::SweepSpec::Parameter::Spacing, -1.0, volume), InputError);
  EXPECT_THROW(app::sweep_parameter("draft"), InputError);
}

// The strip sweep of the spacing 3.5, 4.5, 5.5 m on the USV catamaran's demihulls at zero speed:
// sweep.csv has the roll peak of every run, and its frequency rises with the spacing (beam seas).
TEST(RunSweep, StripSpacingSweepMovesTheRollResonanceUp) {
  const auto dir = fresh_dir("sweep");
  std::vector<double> omegas;
  for (int k = 0; k <= 30; ++k) omegas.push_back(1.5 + 0.1 * k);
  auto cfg = make_config(dir, dir / "unused.gdf", Eigen::Vector3d(0, 0, 0.45), Eigen::Vector3d(1.68, 2.98, 2.98),
                         omegas, {90.0});
  cfg.bodies.front().mass = 16062;
  app::SweepSpec spec;
  spec.values = {3.5, 4.5, 5.5};
  spec.base = usv_catamaran_spec(4);
  ASSERT_EQ(app::run_sweep(cfg, spec, quiet_options()), 0);
  const Table t = read_csv(dir / "out" / "sweep" / "sweep.csv");
  std::map<double, double> roll_peak_omega;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.text(r, "dof") == "Roll" && t.text(r, "kind") == "peak")
      roll_peak_omega[t.number(r, "value")] = t.number(r, "omega");
  ASSERT_EQ(roll_peak_omega.size(), 3u);
  EXPECT_LT(roll_peak_omega.at(3.5), roll_peak_omega.at(4.5));
  EXPECT_LT(roll_peak_omega.at(4.5), roll_peak_omega.at(5.5));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "sweep" / "sweep_Roll.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "sweep" / "spacing_4.5" / "strip" / "rao.csv"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace seabem::test
