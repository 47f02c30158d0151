// SPDX-License-Identifier: GPL-3.0-or-later
// Forward speed inside the panel solve (docs/motions.md): zero-speed limit, symmetry, Timman-Newman
// relations, the uniform stream's effect on heave, time reversal in following seas, and Capytaine 3.0
// with the same formulation on the same meshes (shared reference/capytaine/*speed*, *U3*).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <array>
#include <map>
#include <numbers>
#include <tuple>

#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"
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

Solver make_solver(const std::string& mesh, const Vec3& cog, double rho, bool lid, bool symmetry = true,
                   double lid_panel_size = 0.0) {
  SolverSettings s;
  s.lid_panel_size = lid_panel_size;
  s.rho = rho;
  s.g = 9.81;
  s.lid = lid;
  s.use_symmetry = symmetry;
  s.kochin = false;
  return Solver({RigidBody{"body", read_mesh(test::shared_dir() / mesh), cog}}, s);
}

/// A 12 x 4 x 1 m box barge, 4 panels along the draft.
Mesh box_barge() {
  HullSpec spec;
  spec.kind = HullKind::Box;
  spec.length = 12.0;
  spec.breadth = 4.0;
  spec.draft = 1.0;
  spec.resolution = 4;
  return generate_hull(spec);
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
  const Mesh mesh = box_barge();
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
  double lid_panel_size = 0;  ///< m (0: the solver's default)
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
                                               const std::vector<CaseKey>& keys, double lid_panel_size) {
  std::map<CaseKey, FrequencyResult> out;
  std::map<bool, std::unique_ptr<Solver>> solvers;
  for (const auto& k : keys) {
    if (out.count(k)) continue;
    const auto [lid, U, w, beta] = k;
    if (!solvers[lid]) solvers[lid] = std::make_unique<Solver>(make_solver(mesh, cog, rho, lid, true, lid_panel_size));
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
  const auto ours = solve_cases(mesh, cog, rho, keys, sel.lid_panel_size);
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
//  - 3 <= omega_e < 4.5 rad/s: both codes with a lid of about the same resolution (ours generated from
//    the waterline with 0.21 m panels, Capytaine's 524 panels of radius 0.15 m at z = -0.0065 m); the
//    values there are lid-sensitive (Capytaine's own default lid moves them by up to 7 %; our default
//    lid, the waterline panels' size, is 8.2 % away): within 6 % (measured 5.1 %, A pitch-heave).
//  - omega_e >= 4.5 rad/s (gap resonance, fewer than 6 panels per encounter wavelength): not compared.
TEST(SolverSpeed, CatamaranAgainstCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE(kCatMesh);
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/usvcat_n960_U3_radiation.csv");
  compare_with_capytaine(kCatMesh, kCatCog, 1025, "usvcat_n960_U3", {"forward_speed", 3.0, 0.0, 3.0}, 0.02);
  compare_with_capytaine(kCatMesh, kCatCog, 1025, "usvcat_n960_U3", {"forward_speed", 3.0, 3.0, 4.5, 0.21}, 0.06);
}

namespace {

/// Heave/pitch-only equations of motion of the Wigley model (other DOFs restrained, as in Journee's
/// experiments): mass rho V at the CoG with k_yy = 0.75 m, hydrostatic stiffness of the mesh.
struct WigleyHeavePitch {
  Eigen::Matrix2d M, C;
  double volume = 0;
  explicit WigleyHeavePitch(const Mesh& mesh) {
    HydroInput hi;
    hi.rho = 1000;
    hi.g = 9.81;
    hi.cog = kWigleyCog;
    hi.reference_point = kWigleyCog;
    const Hydrostatics h = compute_hydrostatics(mesh, hi);
    volume = h.volume;
    const double m = 1000 * h.volume;
    M << m, 0, 0, m * 0.75 * 0.75;
    C << h.stiffness(2, 2), h.stiffness(2, 4), h.stiffness(4, 2), h.stiffness(4, 4);
  }
  /// Heave (m/m) and pitch (rad/m) of excitation row `row` of r.
  Eigen::RowVector2cd rao(const FrequencyResult& r, int row) const {
    const int d[2] = {2, 4};
    Eigen::Matrix2d A, B;
    Eigen::RowVector2cd F;
    for (int a = 0; a < 2; ++a) {
      F(a) = r.excitation(row, d[a]);
      for (int b = 0; b < 2; ++b) A(a, b) = r.added_mass(d[a], d[b]), B(a, b) = r.damping(d[a], d[b]);
    }
    return motion_response(r.encounter_omega[static_cast<std::size_t>(row)], A, B, F, M, C);
  }
};

FrequencyResult wigley_at(const Solver& s, double lambda_over_L, double fn, double beta = pi) {
  const double w = std::sqrt(9.81 * 2 * pi / (lambda_over_L * 3.0)), U = fn * std::sqrt(9.81 * 3.0);
  const double we = encounter_frequency(w, w * w / 9.81, U, beta);
  return s.solve(EncounterProblem{std::abs(we), U, {{w, beta}}});
}

}  // namespace

// Timman & Newman (1962): A_ij(U) = A_ji(-U) and B_ij(U) = B_ji(-U) for the uniform stream. The
// Tuck form of the speed terms satisfies them to the reciprocity of the zero-speed collocation
// solve (measured 4e-4 to 1.1e-3 of sqrt(A33 A55) on Wigley III, bound 3e-3); the direct integration of U dphi/dx over
// the panels (Capytaine's form) does not: it carries the waterline integrals and the non-tangency of the uniform stream
// that Tuck's theorem drops, and its heave-pitch couplings are far from antisymmetric (measured A35(U) = -55.0, A53(-U)
// = -4.5 kg m at omega_e = 3 rad/s, Fn 0.3; Capytaine's own file has A35 = -52.8, A53 = +10.0 at omega_e 3.75, i.e. the
// same asymmetry).
TEST(SolverSpeed, TimmanNewmanRelations) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  const double U = 0.3 * std::sqrt(9.81 * 3.0);
  for (SpeedPressure form : {SpeedPressure::Tuck, SpeedPressure::Direct}) {
    SolverSettings st;
    st.rho = 1000;
    st.kochin = false;
    st.speed_pressure = form;
    const Solver solver({RigidBody{"wigley", read_mesh(test::shared_dir() / kWigleyMesh), kWigleyCog}}, st);
    for (double we : {3.0, 5.0, 8.0}) {
      const FrequencyResult p = solver.solve(EncounterProblem{we, U, {}});
      const FrequencyResult n = solver.solve(EncounterProblem{we, -U, {}});
      ASSERT_TRUE(p.ok && n.ok);
      const double sa = std::sqrt(p.added_mass(2, 2) * p.added_mass(4, 4));
      const double sb = std::sqrt(std::abs(p.damping(2, 2) * p.damping(4, 4)));
      const double dA = (p.added_mass - n.added_mass.transpose()).cwiseAbs().maxCoeff() / sa;
      const double dB = (p.damping - n.damping.transpose()).cwiseAbs().maxCoeff() / sb;
      std::cout << "  " << (form == SpeedPressure::Tuck ? "Tuck" : "direct") << " omega_e " << we << ": A35(U) "
                << p.added_mass(2, 4) << " A53(-U) " << n.added_mass(4, 2) << "; max |A(U) - A(-U)^T| / sqrt(A33 A55) "
                << dA << ", B: " << dB << "\n";
      if (form == SpeedPressure::Tuck) {
        EXPECT_LT(dA, 3e-3) << we;
        EXPECT_LT(dB, 3e-3) << we;
      } else {
        EXPECT_GT(dA, 0.1) << we;  // the documented violation: if this changes, so must docs/motions.md
      }
      // The speed terms are there: the cross terms change sign with U.
      EXPECT_GT(std::abs(p.added_mass(2, 4) - n.added_mass(2, 4)), 0.05 * sa) << we;
    }
  }
}

// Heave has no m-term and the hull is fore-aft symmetric, so A33 and B33 at speed equal the
// zero-speed values at the same omega_e (the U dphi_3/dx n_3 integral cancels; full mesh, no
// symmetry used: the mesh's own fore-aft asymmetry is ~1e-5).
TEST(SolverSpeed, HeaveUnchangedByTheUniformStream) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  const Solver solver = make_solver(kWigleyMesh, kWigleyCog, 1000, false, false);
  const FrequencyResult a = solver.solve(EncounterProblem{6.0, 1.6, {}});
  const FrequencyResult b = solver.solve(6.0);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_LT(std::abs(a.added_mass(2, 2) - b.added_mass(2, 2)), 1e-4 * b.added_mass(2, 2));
  EXPECT_LT(std::abs(a.damping(2, 2) - b.damping(2, 2)), 1e-4 * b.damping(2, 2));
  EXPECT_GT(std::abs(a.added_mass(4, 4) - b.added_mass(4, 4)), 1e-3 * b.added_mass(4, 4));  // pitch does change
}

// Following seas with the ship overtaking the waves (omega_e < 0): the problem is solved at
// |omega_e| time-reversed (complex conjugate). As omega_e -> 0 from either side the free surface
// becomes rigid for the disturbance, so the excitation must be continuous through omega_e = 0:
// omega_e = +-0.05 rad/s give the same force within 3 % of its magnitude. Without the time
// reversal the diffraction part would change its imaginary part's sign (tens of per cent).
TEST(SolverSpeed, FollowingSeasContinuousThroughZeroEncounterFrequency) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  const Solver solver = make_solver(kWigleyMesh, kWigleyCog, 1000, false);
  const double w = 4.0, k = w * w / 9.81, eps = 0.05;
  const FrequencyResult plus = solver.solve(EncounterProblem{eps, (w - eps) / k, {{w, 0.0}}});
  const FrequencyResult minus = solver.solve(EncounterProblem{eps, (w + eps) / k, {{w, 0.0}}});
  ASSERT_TRUE(plus.ok && minus.ok);
  EXPECT_NEAR(plus.encounter_omega[0], eps, 1e-12);
  EXPECT_NEAR(minus.encounter_omega[0], -eps, 1e-12);
  for (int i : {0, 2, 4}) {
    const double scale = std::abs(plus.excitation(0, i));
    std::cout << "  " << kDof[i] << ": F(+) " << plus.excitation(0, i) << " F(-) " << minus.excitation(0, i)
              << " diffraction(+) " << plus.diffraction(0, i) << " (-) " << minus.diffraction(0, i) << "\n";
    EXPECT_LT(std::abs(plus.excitation(0, i) - minus.excitation(0, i)), 0.03 * scale) << kDof[i];
  }
}

// Long head waves at speed: heave/A -> 1 and pitch/(k A) -> 1 (the hull follows the wave). The
// approach is slow (pitch/(kA) - 1 = 2.4 % at lambda/L = 30, Fn 0.3); the speed must not change it:
// at Fn 0.3 both ratios are within 0.5 % of the zero-speed ones and within 3 % of 1.
TEST(SolverSpeed, LongHeadWavesAtSpeed) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  const Solver solver = make_solver(kWigleyMesh, kWigleyCog, 1000, false);
  const WigleyHeavePitch eq(read_mesh(test::shared_dir() / kWigleyMesh));
  for (double lol : {30.0, 100.0}) {
    const double k = 2 * pi / (lol * 3.0);
    const Eigen::RowVector2cd x = eq.rao(wigley_at(solver, lol, 0.3), 0);
    const Eigen::RowVector2cd x0 = eq.rao(wigley_at(solver, lol, 0.0), 0);
    std::cout << "  lambda/L " << lol << ": heave " << std::abs(x(0)) << " (Fn 0: " << std::abs(x0(0))
              << "), pitch/(kA) " << std::abs(x(1)) / k << " (Fn 0: " << std::abs(x0(1)) / k << ")\n";
    EXPECT_NEAR(std::abs(x(0)), 1.0, 0.03) << lol;
    EXPECT_NEAR(std::abs(x(1)) / k, 1.0, 0.03) << lol;
    EXPECT_NEAR(std::abs(x(0)), std::abs(x0(0)), 0.005) << lol;
    EXPECT_NEAR(std::abs(x(1)) / k, std::abs(x0(1)) / k, 0.005) << lol;
  }
}

// Wigley III heave and pitch (free in heave and pitch only) in head seas against Capytaine's RAOs from
// its coefficients on the same mesh (direct form), within 2 % of each RAO's largest value at that Fn.
TEST(SolverSpeed, WigleyMotionsAgainstCapytaine) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  SEABEM_REQUIRE_SHARED_FILE("reference/capytaine/wigley3_n1200_speed_rao.csv");
  const auto ref = test::read_csv(test::shared_dir() / "reference/capytaine/wigley3_n1200_speed_rao.csv");
  const Solver plain = make_solver(kWigleyMesh, kWigleyCog, 1000, false);
  const Solver lid = make_solver(kWigleyMesh, kWigleyCog, 1000, true);
  const WigleyHeavePitch eq(read_mesh(test::shared_dir() / kWigleyMesh));
  std::map<std::pair<double, std::string>, double> worst, scale;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    const bool with_lid = ref.text(r, "lid") == "True";
    const double we = ref.number(r, "encounter_omega"), fn = ref.number(r, "Fn");
    if (with_lid != (we > 10.0)) continue;
    const FrequencyResult s = wigley_at(with_lid ? lid : plain, ref.number(r, "lambda_over_L"), fn);
    ASSERT_TRUE(s.ok);
    const int d = ref.text(r, "dof") == "Heave" ? 0 : 1;
    const std::complex<double> x = eq.rao(s, 0)(d), xr(ref.number(r, "re"), ref.number(r, "im"));
    const auto key = std::make_pair(fn, ref.text(r, "dof"));
    worst[key] = std::max(worst[key], std::abs(x - xr));
    scale[key] = std::max(scale[key], std::abs(xr));
  }
  ASSERT_FALSE(worst.empty());
  for (const auto& [key, w] : worst) {
    std::cout << "  Fn " << key.first << " " << key.second << ": " << 100 * w / scale[key] << " % of max\n";
    EXPECT_LT(w, 0.02 * scale[key]) << key.first << " " << key.second;
  }
}

// Wigley III against Journee's experiments (1992; shared reference/analytic): heave z_a/zeta_a at
// Fn 0.2 and 0.3 (Table 8-III), forced-heave A33 and B33 at Fn 0.3 (Table 2-III) and the wave loads
// on the restrained hull at Fn 0.3 (Table 6-III), for both forms of the speed terms. They are
// experiments with linear potential theory on a 1200-panel mesh: the bounds below are the measured
// errors rounded up (printed), so that a regression shows, and the Tuck form's heave error near the
// heave-pitch resonance (Fn 0.3, lambda/L 1.25: direct +36 %, Tuck +11 %) is recorded.
TEST(SolverSpeed, WigleyAgainstJournee1992) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  SEABEM_REQUIRE_SHARED_FILE("reference/analytic/wigley_journee1992_spot_values.csv");
  const auto ref = test::read_csv(test::shared_dir() / "reference/analytic/wigley_journee1992_spot_values.csv");
  const Mesh mesh = read_mesh(test::shared_dir() / kWigleyMesh);
  const WigleyHeavePitch eq(mesh);
  const double L = 3.0, rho = 1000, g = 9.81, V = eq.volume;
  for (SpeedPressure form : {SpeedPressure::Direct, SpeedPressure::Tuck}) {
    SolverSettings st;
    st.rho = rho;
    st.kochin = false;
    st.speed_pressure = form;
    const Solver solver({RigidBody{"wigley", mesh, kWigleyCog}}, st);
    const bool tuck = form == SpeedPressure::Tuck;
    double worst_heave = 0, worst_coef = 0, worst_load = 0;
    for (std::size_t r = 0; r < ref.rows.size(); ++r) {
      if (ref.text(r, "hull") != "III") continue;
      const double fn = ref.number(r, "Fn"), x = ref.number(r, "x"), v = ref.number(r, "value");
      const std::string table = ref.text(r, "table"), q = ref.text(r, "quantity");
      double ours = 0;
      if (table == "8-III") {
        ours = std::abs(eq.rao(wigley_at(solver, x, fn), 0)(0));
        worst_heave = std::max(worst_heave, std::abs(ours - v) / v);
      } else if (table == "2-III") {
        const FrequencyResult s = solver.solve(EncounterProblem{x / std::sqrt(L / g), fn * std::sqrt(g * L), {}});
        ours = q.rfind("A33", 0) == 0 ? s.added_mass(2, 2) / (rho * V) : s.damping(2, 2) / (rho * V) * std::sqrt(L / g);
        worst_coef = std::max(worst_coef, std::abs(ours - v) / v);
      } else if (table == "6-III") {
        const FrequencyResult s = wigley_at(solver, x, fn);
        const double k = 2 * pi / (x * L);
        ours = q.rfind("|F3|", 0) == 0 ? std::abs(s.excitation(0, 2)) / eq.C(0, 0)
                                       : std::abs(s.excitation(0, 4)) / (k * eq.C(1, 1));
        worst_load = std::max(worst_load, std::abs(ours - v) / v);
      } else {
        continue;
      }
      std::cout << "  " << (tuck ? "Tuck  " : "direct") << " Fn " << fn << " " << q << " at " << x << ": " << ours
                << " (measured " << v << ", " << std::showpos << 100 * (ours - v) / v << std::noshowpos << " %)\n";
    }
    EXPECT_LT(worst_heave, tuck ? 0.16 : 0.37);
    EXPECT_LT(worst_coef, 0.25);  // worst at the lowest omega_e sqrt(L/g) = 2.22: +22 %
    EXPECT_LT(worst_load, 0.15);
  }
}

// The encounter-frequency problems of a run: zero speed gives one problem per frequency with every
// heading; at speed every pair has its own signed omega_e, equal |omega_e| are solved once, a bound on
// the count widens the tolerance, and pairs keeping pace with the waves are left out.
TEST(SolverSpeed, EncounterPlan) {
  const std::vector<double> w{0.5, 1.0, 1.5}, b{pi, pi / 2, 0.0};
  const EncounterPlan zero = plan_encounter_problems(w, b, 0.0, 9.81, std::numeric_limits<double>::infinity());
  ASSERT_EQ(zero.problems.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(zero.problems[i].omega_e, w[i]);
    ASSERT_EQ(zero.problems[i].waves.size(), 3u);
    for (std::size_t h = 0; h < 3; ++h) EXPECT_EQ(zero.problems[i].waves[h].beta, b[h]);
  }
  const double U = 4.0;
  const EncounterPlan p = plan_encounter_problems(w, b, U, 9.81, std::numeric_limits<double>::infinity());
  ASSERT_EQ(p.pairs.size(), 9u);
  for (const auto& q : p.pairs) {
    EXPECT_NEAR(q.omega_e, q.omega - q.omega * q.omega / 9.81 * U * std::cos(q.beta), 1e-12);
    if (q.problem < 0) continue;
    const auto& pb = p.problems[static_cast<std::size_t>(q.problem)];
    EXPECT_NEAR(pb.omega_e, std::abs(q.omega_e), 1e-6 * pb.omega_e);
    EXPECT_EQ(pb.waves[static_cast<std::size_t>(q.row)].omega, q.omega);
  }
  // Following seas, omega = 1.5: omega_e = 1.5 - 0.229 * 4 * 1.5 = 0.124 > 0; omega = 1.0: 0.592;
  // beam seas omega_e = omega: 0.5, 1.0, 1.5 (each once); all 9 pairs distinct here -> 9 problems.
  EXPECT_EQ(p.problems.size(), 9u);
  EXPECT_TRUE(p.left_out.empty());
  const EncounterPlan bounded =
      plan_encounter_problems(w, b, U, 9.81, std::numeric_limits<double>::infinity(), 1e-6, 5);
  EXPECT_LE(bounded.problems.size(), 5u);
  EXPECT_GT(bounded.tolerance, 1e-6);
  std::size_t rows = 0;
  for (const auto& pb : bounded.problems) rows += pb.waves.size();
  EXPECT_EQ(rows, 9u);  // every pair still solved, in fewer systems
  // A following wave whose crest keeps pace with the ship: omega = g / U, omega_e = 0.
  const std::vector<double> pace{9.81 / U};
  const EncounterPlan qd =
      plan_encounter_problems(pace, std::vector<double>{0.0}, U, 9.81, std::numeric_limits<double>::infinity());
  EXPECT_EQ(qd.left_out.size(), 1u);
  EXPECT_TRUE(qd.problems.empty());
}

// First irregular frequency from the waterplane: exact for a box barge (the interior Dirichlet
// sloshing mode k = pi sqrt(1/L^2 + 1/B^2), omega^2 = g k coth kT), below the observed one for the
// rounder waterplanes (Wigley III: observed ~11.0 rad/s) and within 5 % of the catamaran's (usvcat_n960:
// observed ~4.8 rad/s).
TEST(SolverSpeed, FirstIrregularFrequencyEstimate) {
  const double k = pi * std::sqrt(1 / 144.0 + 1 / 16.0);
  EXPECT_NEAR(first_irregular_frequency(box_barge(), 9.81), std::sqrt(9.81 * k / std::tanh(k)), 1e-9);
  SEABEM_REQUIRE_SHARED_FILE(kCatMesh);
  const double wc = first_irregular_frequency(read_mesh(test::shared_dir() / kCatMesh), 9.81);
  const double ww = first_irregular_frequency(read_mesh(test::shared_dir() / kWigleyMesh), 9.81);
  std::cout << "  estimates: catamaran " << wc << " rad/s, Wigley III " << ww << " rad/s\n";
  EXPECT_GT(wc, 0.95 * 4.8);  // Capytaine's own estimate on this mesh: 4.85
  EXPECT_LT(wc, 1.05 * 4.8);
  EXPECT_GT(ww, 9.5);
  EXPECT_LT(ww, 11.0);
}

// The double-body steady flow (FSFL DOUBLEBODY): a hemisphere at the free surface with a rigid lid is
// a sphere in an unbounded stream, W = -(3/2) (e_x - n_x n) on it, and its m-terms are
// m_1..3 = -(n . grad) W = (4.5 n_x n - 1.5 e_x) / a, m_4..6 = 0 about the centre (a rotating sphere
// does not disturb the stream). Measured (256 / 1024 / 4096 panels): W within 3.2 / 1.6 / 0.8 % of
// its largest value (first order), the m-terms (a normal derivative, by differences along the
// normal) within 13 / 10 / 10 % (mean 8.1 / 6.1 / 5.7 %): they do not converge further with this
// difference scheme (docs/motions.md).
TEST(SolverSpeed, DoubleBodyFlowAboutASphere) {
  const std::map<int, std::array<double, 4>> bounds{{8, {0.035, 0.15, 0.09, 0.08}}, {16, {0.018, 0.12, 0.07, 0.07}}};
  for (const auto& [res, bound] : bounds) {
    HullSpec spec;
    spec.kind = HullKind::Hemisphere;
    spec.radius = 1.0;
    spec.resolution = res;
    SolverSettings st;
    st.steady_flow = SteadyFlow::DoubleBody;
    st.kochin = false;
    const Solver s({RigidBody{"sphere", generate_hull(spec), Vec3::Zero()}}, st);
    const Mesh& hull = s.hull_mesh();
    const Points& W = s.steady_velocity();
    const Eigen::MatrixXd& m = s.m_terms();
    double ew = 0, em = 0, er = 0, mean_m = 0;
    for (int f = 0; f < hull.panel_count(); ++f) {
      const Vec3 n = hull.centroid(f).normalized(), ex(1, 0, 0);
      const Vec3 w_exact = -1.5 * (ex - n.x() * n), m_exact = 4.5 * n.x() * n - 1.5 * ex;
      ew = std::max(ew, (Vec3(W.row(f).transpose()) - w_exact).norm() / 1.5);
      const double emf = (Vec3(m.block<1, 3>(f, 0).transpose()) - m_exact).norm() / 4.5;
      em = std::max(em, emf);
      mean_m += emf / hull.panel_count();
      er = std::max(er, m.block<1, 3>(f, 3).norm() / 4.5);
    }
    std::cout << "  " << hull.panel_count() << " panels: |W - W_exact| " << 100 * ew << " %, |m - m_exact| " << 100 * em
              << " % (mean " << 100 * mean_m << " %), |m_4..6| " << 100 * er << " % of the largest\n";
    EXPECT_LT(ew, bound[0]) << res;
    EXPECT_LT(em, bound[1]) << res;
    EXPECT_LT(mean_m, bound[2]) << res;
    EXPECT_LT(er, bound[3]) << res;
  }
}

// The double-body flow on Wigley III at Fn 0.3: W tangent to the hull makes Tuck's theorem apply, so
// the direct pressure integral and the Tuck form nearly agree (heave RAO within 4 % at lambda/L
// 1.25-2.0; with the uniform stream they differ by up to 23 %) and the direct form nearly satisfies
// Timman-Newman (A35(U) = -26.3 against A53(-U) = -22.1 kg m at omega_e = 5 rad/s; uniform stream:
// -34.9 against -10.1). Against Journee's measured heave (1.28, 1.11, 1.01, 0.99): within 18 %
// (direct; the uniform stream's direct form: +36 %).
TEST(SolverSpeed, DoubleBodyFlowOnWigley) {
  SEABEM_REQUIRE_SHARED_FILE(kWigleyMesh);
  const Mesh mesh = read_mesh(test::shared_dir() / kWigleyMesh);
  const WigleyHeavePitch eq(mesh);
  const std::vector<double> lols{1.25, 1.384, 1.5, 2.0}, measured{1.28, 1.11, 1.01, 0.99};
  std::map<SpeedPressure, std::vector<double>> heave;
  for (SpeedPressure form : {SpeedPressure::Direct, SpeedPressure::Tuck}) {
    SolverSettings st;
    st.rho = 1000;
    st.kochin = false;
    st.speed_pressure = form;
    st.steady_flow = SteadyFlow::DoubleBody;
    const Solver solver({RigidBody{"wigley", mesh, kWigleyCog}}, st);
    for (double lol : lols) heave[form].push_back(std::abs(eq.rao(wigley_at(solver, lol, 0.3), 0)(0)));
    const FrequencyResult p = solver.solve(EncounterProblem{5.0, 1.627, {}});
    const FrequencyResult n = solver.solve(EncounterProblem{5.0, -1.627, {}});
    ASSERT_TRUE(p.ok && n.ok);
    std::cout << "  double body, " << (form == SpeedPressure::Tuck ? "Tuck" : "direct") << ": A35(U) "
              << p.added_mass(2, 4) << ", A53(-U) " << n.added_mass(4, 2) << "\n";
    EXPECT_LT(std::abs(p.added_mass(2, 4) - n.added_mass(4, 2)), 0.2 * std::abs(p.added_mass(2, 4)));
  }
  for (std::size_t i = 0; i < lols.size(); ++i) {
    const double d = heave[SpeedPressure::Direct][i], t = heave[SpeedPressure::Tuck][i];
    std::cout << "  lambda/L " << lols[i] << ": heave direct " << d << ", Tuck " << t << ", measured " << measured[i]
              << "\n";
    EXPECT_LT(std::abs(d - t), 0.04 * t);
    EXPECT_LT(std::abs(d - measured[i]), 0.18 * measured[i]);
  }
}
