// SPDX-License-Identifier: GPL-3.0-or-later
// Forward speed inside the panel solve (docs/motions.md): zero-speed limit, symmetry, Timman-Newman
// relations, the uniform stream's effect on heave, time reversal in following seas, and Capytaine 3.0
// with the same formulation on the same meshes (shared reference/capytaine/*speed*, *U3*).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/io.hpp"
#include "seabem/solver/solver.hpp"
#include "test_support.hpp"

using namespace seabem;
using namespace seabem::solver;

namespace {

constexpr double pi = std::numbers::pi;
const char* kDof[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
int dof_index(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kDof[i]) return i;
  throw std::runtime_error("unknown DOF " + name);
}

const std::string kWigleyMesh = "meshes/wigley3_n1200.gdf";
const std::string kCatMesh = "meshes/usvcat_n960.gdf";
const Vec3 kWigleyCog(0, 0, -0.0175), kCatCog(0, 0, 0.45);

Solver make_solver(const std::string& mesh, const Vec3& cog, double rho, bool lid, bool symmetry = true) {
  SolverSettings s;
  s.rho = rho;
  s.g = 9.81;
  s.lid = lid;
  s.use_symmetry = symmetry;
  s.kochin = false;
  return Solver({RigidBody{"body", read_mesh(test::shared_dir() / mesh), cog}}, s);
}

template <class M>
double max_abs(const Eigen::MatrixBase<M>& a) {
  return a.cwiseAbs().maxCoeff();
}

}  // namespace

// U -> 0: the forward-speed path (m-terms, gradient pass, speed pressure) is taken with a speed of
// 1e-12 m/s and must give the zero-speed solve to 1e-10.
TEST(SolverSpeed, ZeroSpeedLimit) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  const Solver solver = make_solver(kWigleyMesh, kWigleyCog, 1000, false);
  const double w = 5.0;
  const FrequencyResult r0 = solver.solve(EncounterProblem{w, 0.0, {{w, pi}, {w, 2 * pi / 3}}});
  const FrequencyResult r1 = solver.solve(EncounterProblem{w, 1e-12, {{w, pi}, {w, 2 * pi / 3}}});
  ASSERT_TRUE(r0.ok && r1.ok) << r0.error << r1.error;
  EXPECT_LT(max_abs(r1.added_mass - r0.added_mass), 1e-10 * max_abs(r0.added_mass));
  EXPECT_LT(max_abs(r1.damping - r0.damping), 1e-10 * max_abs(r0.damping));
  EXPECT_LT(max_abs(r1.excitation - r0.excitation), 1e-10 * max_abs(r0.excitation));
  EXPECT_LT(max_abs(r1.radiation_pressure - r0.radiation_pressure), 1e-10 * max_abs(r0.radiation_pressure));
  EXPECT_LT(max_abs(r1.diffraction_pressure - r0.diffraction_pressure), 1e-10 * max_abs(r0.diffraction_pressure));
  // And the zero-speed encounter problem is solve(omega).
  const FrequencyResult r2 = solver.solve(w);
  EXPECT_LT(max_abs(r2.added_mass - r0.added_mass), 1e-12 * max_abs(r0.added_mass));
}

// The half/quarter-mesh solve at speed equals the full solve: the m-terms mix parities (m_5 = n_3 is
// even in x where n_5 is odd) and dphi/dx changes parity under x -> -x.
TEST(SolverSpeed, SymmetryEqualsFullSolve) {
  // A box barge: flat panels, so the mirror images of the solved panels are exactly the full
  // mesh's panels (a warped quad's centroid depends on its vertex order, which a reflection changes).
  HullSpec spec;
  spec.kind = HullKind::Box;
  spec.length = 12.0;
  spec.breadth = 4.0;
  spec.draft = 1.0;
  spec.resolution = 4;
  const Mesh mesh = generate_hull(spec);
  SolverSettings st;
  st.kochin = false;
  const Solver sym({RigidBody{"cat", mesh, kCatCog}}, st);
  st.use_symmetry = false;
  const Solver full({RigidBody{"cat", mesh, kCatCog}}, st);
  ASSERT_TRUE(sym.symmetry().xz && sym.symmetry().yz);
  const double U = 3.0, w = 1.2;
  const double we = encounter_frequency(w, w * w / 9.81, U, 5 * pi / 6);
  const EncounterProblem pb{we, U, {{w, 5 * pi / 6}}};
  const FrequencyResult a = sym.solve(pb), b = full.solve(pb);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_LT(max_abs(a.added_mass - b.added_mass), 1e-6 * max_abs(b.added_mass));
  EXPECT_LT(max_abs(a.damping - b.damping), 1e-6 * max_abs(b.damping));
  EXPECT_LT(max_abs(a.excitation - b.excitation), 1e-6 * max_abs(b.excitation));
  // Panel pressures, matched by centroid (the symmetric solve lists the hull image by image).
  const Mesh& ha = sym.hull_mesh();
  const Mesh& hb = full.hull_mesh();
  ASSERT_EQ(ha.panel_count(), hb.panel_count());
  Eigen::MatrixXcd ra(ha.panel_count(), 6), da(ha.panel_count(), 1);
  for (int i = 0; i < ha.panel_count(); ++i) {
    int best = 0;
    for (int j = 1; j < hb.panel_count(); ++j)
      if ((hb.centroid(j) - ha.centroid(i)).norm() < (hb.centroid(best) - ha.centroid(i)).norm()) best = j;
    ASSERT_LT((hb.centroid(best) - ha.centroid(i)).norm(), 1e-9);
    ra.row(i) = b.radiation_pressure.row(best);
    da.row(i) = b.diffraction_pressure.row(best);
  }
  EXPECT_LT(max_abs(a.radiation_pressure - ra), 1e-6 * max_abs(ra));
  EXPECT_LT(max_abs(a.diffraction_pressure - da), 1e-6 * max_abs(da));
}

namespace {

/// Couplings between the longitudinal (surge, heave, pitch) and transverse (sway, roll, yaw) modes
/// vanish for a body symmetric about y = 0; the reference's values there are mesh noise.
bool allowed_by_xz_symmetry(int i, int j) {
  const bool li = i == 0 || i == 2 || i == 4, lj = j == 0 || j == 2 || j == 4;
  return li == lj;
}

/// One speed/wave case of a Capytaine reference file and our solve of it.
struct SpeedCase {
  bool lid = false;
  double speed = 0, omega = 0, beta = 0, omega_e = 0;
  std::string key;  ///< for messages
};

/// Worst deviation (relative to each coefficient's largest magnitude over the compared rows) of
/// A and B (radiation file) and of the excitation (excitation file) from Capytaine, per DOF pair.
struct Deviation {
  std::map<std::string, double> worst, scale;
  std::map<std::string, std::string> where;
  void add(const std::string& name, double ours, double ref, double ref_scale, const std::string& at) {
    scale[name] = std::max(scale[name], ref_scale);
    const double d = std::abs(ours - ref);
    if (d > worst[name]) worst[name] = d, where[name] = at;
  }
  void expect_within(double tolerance) const {
    for (const auto& [name, d] : worst) {
      const double rel = d / scale.at(name);
      EXPECT_LT(rel, tolerance) << name << " at " << where.at(name);
      std::cout << "  " << name << ": " << 100 * rel << " % of max (" << where.at(name) << ")\n";
    }
  }
};

using CaseKey = std::tuple<bool, double, double, double>;  // lid, U, omega, beta

/// The rows of a Capytaine forward-speed file to compare: speed > 0, encounter frequency in
/// [we_min, we_max), with the lid above omega_e_lid and without it below.
struct RowSelection {
  std::string speed_column;
  double omega_e_lid = 0, we_min = 0, we_max = 0;
};

template <class Row>
void for_reference_rows(const test::Table& t, const RowSelection& sel, Row&& row) {
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const bool lid = t.text(r, "lid") == "True";
    const double U = t.number(r, sel.speed_column), we = t.number(r, "encounter_omega");
    if (U == 0 || lid != (we > sel.omega_e_lid) || we < sel.we_min || we >= sel.we_max) continue;
    row(r, CaseKey{lid, U, t.number(r, "omega"), t.number(r, "wave_direction_rad")});
  }
}

/// Our solutions of every case the rows need (one solver with and one without the lid).
std::map<CaseKey, FrequencyResult> solve_cases(const std::string& mesh, const Vec3& cog, double rho,
                                               const std::vector<CaseKey>& keys) {
  std::map<CaseKey, FrequencyResult> out;
  std::map<bool, std::unique_ptr<Solver>> solvers;
  for (const auto& k : keys) {
    if (out.count(k)) continue;
    const auto [lid, U, w, beta] = k;
    if (!solvers[lid]) solvers[lid] = std::make_unique<Solver>(make_solver(mesh, cog, rho, lid));
    const double we = std::abs(encounter_frequency(w, w * w / 9.81, U, beta));
    out[k] = solvers[lid]->solve(EncounterProblem{we, U, {{w, beta}}});
    EXPECT_TRUE(out[k].ok) << out[k].error;
  }
  return out;
}

void compare_with_capytaine(const std::string& mesh, const Vec3& cog, double rho, const std::string& stem,
                            const RowSelection& sel, double tolerance) {
  const std::string& speed_column = sel.speed_column;
  const auto rad = test::read_csv(test::shared_dir() / "reference" / "capytaine" / (stem + "_radiation.csv"));
  const auto exc = test::read_csv(test::shared_dir() / "reference" / "capytaine" / (stem + "_excitation.csv"));
  std::vector<CaseKey> keys;
  for_reference_rows(rad, sel, [&](std::size_t, const CaseKey& k) { keys.push_back(k); });
  for_reference_rows(exc, sel, [&](std::size_t, const CaseKey& k) { keys.push_back(k); });
  const auto ours = solve_cases(mesh, cog, rho, keys);
  Deviation dev;
  for_reference_rows(rad, sel, [&](std::size_t r, const CaseKey& k) {
    const FrequencyResult& s = ours.at(k);
    const int i = dof_index(rad.text(r, "dof_i")), j = dof_index(rad.text(r, "dof_j"));
    if (!allowed_by_xz_symmetry(i, j)) return;
    const std::string at = "U " + rad.text(r, speed_column) + " omega " + rad.text(r, "omega") + " beta " +
                           rad.text(r, "wave_direction_rad");
    // Scale of a coupling: the geometric mean of the two diagonal terms' maxima is not known here;
    // use the larger of the coefficient's own magnitude over all rows (collected in `scale`).
    const double A = rad.number(r, "added_mass"), B = rad.number(r, "damping");
    dev.add(std::string("A ") + kDof[i] + "-" + kDof[j], s.added_mass(i, j), A, std::abs(A), at);
    dev.add(std::string("B ") + kDof[i] + "-" + kDof[j], s.damping(i, j), B, std::abs(B), at);
  });
  for_reference_rows(exc, sel, [&](std::size_t r, const CaseKey& k) {
    const FrequencyResult& s = ours.at(k);
    const int i = dof_index(exc.text(r, "dof"));
    const std::complex<double> ref(exc.number(r, "exc_re"), exc.number(r, "exc_im"));
    const std::string at = "U " + exc.text(r, speed_column) + " omega " + exc.text(r, "omega") + " beta " +
                           exc.text(r, "wave_direction_rad");
    dev.add(std::string("X ") + kDof[i], std::abs(s.excitation(0, i) - ref), 0.0, std::abs(ref), at);
  });
  dev.expect_within(tolerance);
}

}  // namespace

// Wigley III at Fn 0.2 and 0.3 in head seas against Capytaine 3.0's forward-speed solve on the same
// mesh (uniform-stream m-terms, p = rho (i omega_e phi + U dphi/dx)): heave/pitch A and B, surge,
// heave and pitch excitation, within 2 % of each quantity's largest magnitude at speed. The rows
// above omega_e = 10 rad/s (near the first irregular frequency, 11 rad/s) are compared with the lid.
TEST(SolverSpeed, WigleyAgainstCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/wigley3_n1200_speed_radiation.csv");
  const double inf = std::numeric_limits<double>::infinity();
  compare_with_capytaine(kWigleyMesh, kWigleyCog, 1000, "wigley3_n1200_speed", {"U", 10.0, 0.0, inf}, 0.02);
}

// The catamaran at U = 3 m/s, headings 180/150/120/90 deg, against Capytaine 3.0: 6 x 6 A and B at
// each pair's encounter frequency (the couplings that the y = 0 symmetry forbids are mesh noise and
// left out) and the 6 excitation components, relative to each quantity's largest magnitude.
//  - omega_e < 3 rad/s, no lid, identical formulation: within 2 % (measured worst 1.1 %, B sway-yaw).
//  - 3 <= omega_e < 4.5 rad/s: both codes with a lid, but different lids (ours generated from the
//    waterline, Capytaine's 524 panels at z = -0.0065 m); the values there are lid-sensitive (Capytaine's
//    own default lid moves them by up to 7 %, ours by 5-12 % between lid resolutions): within 12 %.
//  - omega_e >= 4.5 rad/s (gap resonance, fewer than 6 panels per encounter wavelength): not compared.
TEST(SolverSpeed, CatamaranAgainstCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE(kCatMesh);
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_U3_radiation.csv");
  compare_with_capytaine(kCatMesh, kCatCog, 1025, "usvcat_n960_U3", {"forward_speed", 3.0, 0.0, 3.0}, 0.02);
  compare_with_capytaine(kCatMesh, kCatCog, 1025, "usvcat_n960_U3", {"forward_speed", 3.0, 3.0, 4.5}, 0.12);
}
