// SPDX-License-Identifier: GPL-3.0-or-later
// seabem::loads without the BEM solve: exact panel splitting, mass distributions, the restoring
// matrix against compute_hydrostatics, load identities on a made-up pressure field (equation of
// motion satisfied by construction) and the box barge's quasi-static Froude-Krylov VBM against a
// hand calculation. Tolerances and references at each test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "loads_test_support.hpp"
#include "seabem/loads/loads.hpp"
#include "seabem/mesh/geometry.hpp"
#include "seabem/mesh/hydrostatics.hpp"

namespace {

using namespace seabem;
using namespace seabem::loads;
using cplx = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr double rho = 1025.0, g = 9.81;

Mesh wigley(int resolution) {
  HullSpec s;
  s.kind = HullKind::Wigley;
  s.length = 20;
  s.breadth = 2;
  s.draft = 1.25;
  s.resolution = resolution;
  return generate_hull(s);
}

Mesh box(double L, double B, double T, int resolution) {
  HullSpec s;
  s.kind = HullKind::Box;
  s.length = L;
  s.breadth = B;
  s.draft = T;
  s.resolution = resolution;
  return generate_hull(s);
}

MassProperties solid_box(double L, double B, double T) {
  MassProperties p;
  p.mass = rho * L * B * T;
  p.cog = Vec3(0, 0, -T / 2);
  p.inertia = (p.mass / 12.0 * Eigen::Vector3d(B * B + T * T, L * L + T * T, L * L + B * B)).asDiagonal();
  return p;
}

Eigen::VectorXi zeros(const Mesh& m) { return Eigen::VectorXi::Zero(m.panel_count()); }

double max_abs(const Eigen::MatrixXcd& a) { return a.cwiseAbs().maxCoeff(); }

// Exact split (requirement: the pieces of every cut panel have its area to 1e-12): triangles of
// a Wigley mesh (warped quads) clipped at planes through vertices and between them.
TEST(LoadsGeometry, SplitPiecesKeepTheAreaTo1e12) {
  const Mesh m = wigley(6);
  int cut_panels = 0;
  for (double x : {-7.3, -5.0, 0.0, 0.123456789, 3.3333333333, 9.99}) {
    for (int f = 0; f < m.panel_count(); ++f) {
      const int nt = m.is_triangle(f) ? 1 : 2;
      for (int t = 0; t < nt; ++t) {
        const Polygon tri{m.vertex(f, 0), m.vertex(f, t + 1), m.vertex(f, t + 2)};
        Polygon below, above;
        clip_polygon(tri, 0, x, below, above);
        const double a = polygon_area(tri);
        if (!below.empty() && !above.empty()) ++cut_panels;
        EXPECT_NEAR(polygon_area(below) + polygon_area(above), a, 1e-12 * a);
        for (const Vec3& p : below) EXPECT_LE(p.x(), x);
        for (const Vec3& p : above) EXPECT_GE(p.x(), x);
      }
    }
  }
  EXPECT_GT(cut_panels, 20);

  // The dynamic-pressure weights of the two sides add up to each panel's stored area and its
  // generalised normal (1e-12 relative).
  MassDistribution mass;
  mass.lumped.push_back({1.0, Vec3::Zero(), Eigen::Matrix3d::Zero(), "m"});
  Cut cut;
  cut.position = 0.123456789;
  cut.moment_point = Vec3(0.1, 0, 0);
  LoadSettings sn, sp;
  sp.side = Side::Positive;
  const LoadModel neg(m, zeros(m), 0, Vec3::Zero(), mass, {cut}, sn),
      pos(m, zeros(m), 0, Vec3::Zero(), mass, {cut}, sp);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(m.panel_count(), 6);
  for (const auto* model : {&neg, &pos}) {
    const auto& s = model->sections()[0];
    for (std::size_t i = 0; i < s.panels.size(); ++i)
      sum.row(s.panels[i]) += s.weighted_normals.row(static_cast<Eigen::Index>(i));
  }
  const Eigen::MatrixXd expect = test::generalised_normals(m, *cut.moment_point).array().colwise() * m.areas.array();
  EXPECT_LT((sum - expect).cwiseAbs().maxCoeff(), 1e-12 * expect.cwiseAbs().maxCoeff());
}

// Split mass distributions sum to the body (mass, first moment, inertia about the origin; 1e-12).
TEST(LoadsMass, PartsOfACutSumToTheWhole) {
  MassDistribution d;
  Eigen::Matrix3d own;
  own << 3, 0.2, 0.1, 0.2, 4, -0.3, 0.1, -0.3, 5;
  d.lumped.push_back({100.0, Vec3(1.0, 0.5, -0.2), own, "engine"});
  d.lumped.push_back({50.0, Vec3(-2.0, 0.0, 1.0), own, "on the plane y = 0"});
  d.lumped.push_back({30.0, Vec3(2.5, -1.0, 0.3), Eigen::Matrix3d::Zero(), "on the plane x = 2.5"});
  d.strips.push_back({-5.0, 0.0, 20.0, 0.0, -0.5, 0.8, 0.4});
  d.strips.push_back({0.0, 6.0, 35.0, 0.1, -0.4, 0.7, 0.5});
  d.strips.push_back({-3.0, 4.0, 10.0, -2.0, -0.3, 0.2, 0.2});
  const MassProperties all = mass_properties(d);
  auto to_origin = [](const MassProperties& p) {
    return Eigen::Matrix3d(p.inertia +
                           p.mass * (p.cog.squaredNorm() * Eigen::Matrix3d::Identity() - p.cog * p.cog.transpose()));
  };
  for (Cut::Kind kind : {Cut::Kind::Transverse, Cut::Kind::Longitudinal})
    for (double pos : {-4.0, 0.0, 2.5, 1.234}) {
      Cut c;
      c.kind = kind;
      c.position = pos;
      const MassProperties a = mass_properties(d, c, Side::Negative), b = mass_properties(d, c, Side::Positive);
      EXPECT_NEAR(a.mass + b.mass, all.mass, 1e-12 * all.mass);
      EXPECT_LT((a.mass * a.cog + b.mass * b.cog - all.mass * all.cog).norm(), 1e-12 * all.mass * 6);
      EXPECT_LT((to_origin(a) + to_origin(b) - to_origin(all)).norm(), 1e-12 * to_origin(all).norm());
    }
}

// Default model (c) on a box with the mass of the solid box: the sectional area is uniform, so the
// strips must reproduce the solid box exactly (mass, CoG, the whole inertia tensor; 1e-9).
TEST(LoadsMass, SectionalAreaSpreadReproducesASolidBox) {
  const double L = 20, B = 4, T = 2;
  const Mesh m = box(L, B, T, 4);
  const MassProperties body = solid_box(L, B, T);
  const MassDistribution d = mass_from_sectional_area(m, body, 16);
  EXPECT_TRUE(d.warnings.empty());
  ASSERT_EQ(d.strips.size(), 16u);
  for (const auto& s : d.strips) EXPECT_NEAR(s.mass_per_metre, rho * B * T, 1e-9 * rho * B * T);
  const MassCheck c = check_mass(d, body, 0.01, L);
  EXPECT_LT(c.mass_error, 1e-9);
  EXPECT_LT(c.cog_error, 1e-9);
  EXPECT_LT(c.inertia_error, 1e-9);
  EXPECT_TRUE(c.ok());
  // A wrong body mass is reported beyond 1 %.
  MassProperties heavy = body;
  heavy.mass *= 1.05;
  EXPECT_FALSE(check_mass(d, heavy).ok());
}

// Catamaran: one strip per slice and demihull, at the demihull's centre of buoyancy y (+-2.25 m for
// the usvcat form); total mass, CoG and Ixx, Iyy match the body (1e-9); Izz follows from the model.
TEST(LoadsMass, CatamaranStripsSitOnTheDemihulls) {
  const HullSpec s = usv_catamaran_spec(4);
  const Mesh m = generate_hull(s);
  const Hydrostatics h = compute_hydrostatics(m);
  MassProperties body;
  body.mass = rho * h.volume;
  body.cog = Vec3(h.centre_of_buoyancy.x(), 0, 0.3);
  body.inertia = (body.mass * Eigen::Vector3d(2.4 * 2.4, 3.0 * 3.0, 3.6 * 3.6)).asDiagonal();
  const MassDistribution d = mass_from_sectional_area(m, body, 20);
  ASSERT_EQ(d.strips.size(), 40u);
  for (const auto& st : d.strips) EXPECT_NEAR(std::abs(st.y), 2.25, 0.05);
  const MassProperties p = mass_properties(d);
  EXPECT_NEAR(p.mass, body.mass, 1e-9 * body.mass);
  EXPECT_LT(std::abs(p.cog.y()), 1e-9);
  EXPECT_NEAR(p.cog.z(), 0.3, 1e-12);
  EXPECT_NEAR(p.inertia(0, 0), body.inertia(0, 0), 1e-9 * body.inertia(0, 0));
  EXPECT_NEAR(p.inertia(1, 1), body.inertia(1, 1) + body.mass * (p.cog.x() - body.cog.x()) * (p.cog.x() - body.cog.x()),
              1e-6 * body.inertia(1, 1));
  // The centreplane cut splits the mass in halves.
  Cut c;
  c.kind = Cut::Kind::Longitudinal;
  EXPECT_NEAR(mass_properties(d, c, Side::Negative).mass, body.mass / 2, 1e-9 * body.mass);
}

/// The Wigley hull of wigley(resolution) with every vertex below z = 0 moved by a deterministic
/// pseudo-random offset of up to a tenth of the panel size in each direction: strongly warped quads
/// (waterline vertices stay on z = 0, so the surface stays closed by the waterplane).
Mesh jittered_wigley(int resolution) {
  Mesh m = wigley(resolution);
  const double h = m.sizes.mean();
  unsigned state = 12345u;
  const auto next = [&state] {  // uniform in [-1, 1]
    state = state * 1664525u + 1013904223u;
    return 2.0 * (state >> 8) / double(1u << 24) - 1.0;
  };
  for (int v = 0; v < m.vertex_count(); ++v) {
    const double dx = next(), dy = next(), dz = next();
    if (m.vertices(v, 2) < -1e-9) m.vertices.row(v) += 0.1 * h * Eigen::RowVector3d(dx, dy, dz);
  }
  update_geometry(m);
  return m;
}

/// Largest angle (rad) between the normals of the two triangles (v0 v1 v2), (v0 v2 v3) of a quad.
double largest_warp(const Mesh& m) {
  double w = 0;
  for (int f = 0; f < m.panel_count(); ++f) {
    if (m.is_triangle(f)) continue;
    const Vec3 a = (m.vertex(f, 1) - m.vertex(f, 0)).cross(m.vertex(f, 2) - m.vertex(f, 0));
    const Vec3 b = (m.vertex(f, 2) - m.vertex(f, 0)).cross(m.vertex(f, 3) - m.vertex(f, 0));
    w = std::max(w, std::atan2(a.cross(b).norm(), a.dot(b)));
  }
  return w;
}

// The restoring matrix of the load model (the hydrostatic pressure -rho g dz integrated exactly over
// every panel's triangles (v0 v1 v2), (v0 v2 v3), plus the weight in body axes) against
// compute_hydrostatics' stiffness (WAMIT form, exact polyhedral integrals on the same triangles) for
// a body in equilibrium (m = rho V, x_G = x_B, y_G = y_B), reference point off the CoG: the two are
// the same integrals over the closed polyhedron (divergence theorem), so the whole 6 x 6 matrices
// agree to rounding, 1e-12 of the largest entry (measured 1e-15 .. 1e-14), on flat panels (box),
// warped ones (Wigley, the catamaran, a jittered Wigley with quads warped by up to 0.8 rad) and a
// closed Wigley hull cut at the waterline by split_at_waterline (cut panels, triangles).
TEST(LoadsHydrostatics, RestoringMatrixMatchesComputeHydrostatics) {
  HullSpec closed;
  closed.kind = HullKind::Wigley;
  closed.length = 20;
  closed.breadth = 2;
  closed.draft = 1.25;
  closed.resolution = 5;
  closed.closed = true;
  closed.freeboard = 0.7;
  SplitOptions cut_off;
  cut_off.keep_above = false;
  const std::vector<std::pair<const char*, Mesh>> meshes{
      {"box 3", box(20, 4, 2, 3)},
      {"box 6", box(20, 4, 2, 6)},
      {"Wigley 3", wigley(3)},
      {"Wigley 6", wigley(6)},
      {"catamaran", generate_hull(usv_catamaran_spec(4))},
      {"jittered Wigley", jittered_wigley(4)},
      {"split closed Wigley", wetted_part(split_at_waterline(generate_hull(closed), cut_off).mesh)}};
  for (const auto& [label, m] : meshes) {
    const Hydrostatics h0 = compute_hydrostatics(m);
    EXPECT_LT(h0.volume_spread, 1e-12) << label << ": the surface must be closed by the waterplane";
    HydroInput in;
    in.mass = rho * h0.volume;
    in.cog = Vec3(h0.centre_of_buoyancy.x(), h0.centre_of_buoyancy.y(), 0.4);
    in.reference_point = in.cog + Vec3(0.3, -0.2, -0.1);
    const Hydrostatics h = compute_hydrostatics(m, in);
    MassDistribution d;
    d.lumped.push_back({in.mass, in.cog, Eigen::Matrix3d::Identity(), "all"});
    const LoadModel model(m, zeros(m), 0, in.reference_point, d, {});
    const Matrix6 C = model.restoring_matrix(), H = h.stiffness;
    const double scale = H.cwiseAbs().maxCoeff(), err = (C - H).cwiseAbs().maxCoeff() / scale;
    std::printf("[ measured ] %s (%d panels, largest warp %.2g rad): max |C_loads - C_hyd| / max |C_hyd| = %.3g\n",
                label, m.panel_count(), largest_warp(m), err);
    EXPECT_LT(err, 1e-12) << label << ": loads:\n" << C << "\nhydrostatics:\n" << H;
  }
  EXPECT_GT(largest_warp(meshes[3].second), 1e-2);  // the Wigley quads are warped
  EXPECT_GT(largest_warp(meshes[5].second), 0.3);   // the jittered ones strongly
}

// The hydrostatic term of a part is exact too: aft part of a box (x < x_c, the cut through the
// middle of a row of panels), load per unit pitch about r0 = (x0, 0, z0), moments about
// c = (x_c, 0, z_c). By hand (dz = -theta_y (x - x0); bottom n = -e_z, transom n = -e_x):
//   Fx = -rho g (L/2 + x0) B T,  Fz = rho g B int_{-L/2}^{x_c} (x - x0) dx,
//   My = -rho g B int_{-L/2}^{x_c} (x - x0)(x - x_c) dx + rho g (L/2 + x0) B T (T/2 + z_c),
// and per unit heave Fx = -rho g B T, Fz = -rho g B (x_c + L/2),
// My = -rho g B (x_c + L/2)^2 / 2 + rho g B T (T/2 + z_c) (1e-12 relative;
// the centroid rule misses B sum dx^3 / 12 in My). The two sides of the cut add up to the whole body
// (moments moved to c; 1e-12).
TEST(LoadsHydrostatics, PartOfABoxIntegratedExactly) {
  const double L = 20, B = 4, T = 2, xc = -3.25, zc = -0.6, x0 = 0.7, z0 = -0.9;
  const Mesh m = box(L, B, T, 2);
  MassDistribution d;
  d.lumped.push_back({1.0, Vec3::Zero(), Eigen::Matrix3d::Zero(), "m"});
  Cut cut;
  cut.position = xc;
  cut.moment_point = Vec3(xc, 0, zc);
  LoadSettings sp;
  sp.side = Side::Positive;
  const Vec3 r0(x0, 0, z0);
  const LoadModel aft(m, zeros(m), 0, r0, d, {cut}), fwd(m, zeros(m), 0, r0, d, {cut}, sp);
  const Matrix6& H = aft.sections()[0].hydrostatic;
  const double a = -L / 2, rg = rho * g;
  const auto integral = [&](double p) { return (std::pow(xc, p) - std::pow(a, p)) / p; };  // int_a^xc x^(p-1) dx
  const double fz = rg * B * (integral(2) - x0 * integral(1));
  const double my = -rg * B * (integral(3) - (x0 + xc) * integral(2) + x0 * xc * integral(1)) +
                    rg * (L / 2 + x0) * B * T * (T / 2 + zc);
  const double scale = rg * B * L * L * L;
  EXPECT_NEAR(H(0, 4), -rg * (L / 2 + x0) * B * T, 1e-12 * scale);
  EXPECT_NEAR(H(2, 4), fz, 1e-12 * scale);
  EXPECT_NEAR(H(4, 4), my, 1e-12 * scale);
  EXPECT_NEAR(H(0, 2), -rg * B * T, 1e-12 * scale);
  EXPECT_NEAR(H(2, 2), -rg * B * (xc - a), 1e-12 * scale);
  EXPECT_NEAR(H(4, 2), -rg * B * (xc - a) * (xc - a) / 2 + rg * B * T * (T / 2 + zc), 1e-12 * scale);
  for (int i : {1, 3, 5}) EXPECT_NEAR(H(i, 4), 0.0, 1e-12 * scale) << i;
  // Sides add up to the whole body about c (the whole body's load about r0, moments moved to c).
  const Matrix6 both = H + fwd.sections()[0].hydrostatic;
  Cut outside;
  outside.position = 2 * L;
  outside.moment_point = r0;
  const Matrix6 all = LoadModel(m, zeros(m), 0, r0, d, {outside}).sections()[0].hydrostatic;
  Matrix6 whole = all;
  for (int j = 0; j < 6; ++j) whole.col(j).tail<3>() += (r0 - *cut.moment_point).cross(Vec3(all.col(j).head<3>()));
  EXPECT_LT((both - whole).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

struct Synthetic {
  Mesh mesh;
  Vec3 ref;
  MassDistribution mass;
  solver::FrequencyResult result;
  Eigen::MatrixXcd rao;
  std::vector<double> headings{pi, 0.75 * pi, 0.5 * pi};
};

/// A made-up radiation/diffraction field on a hull, the incident wave, the solver's force formulas,
/// the mass and stiffness of the load model, and RAOs solving the equation of motion.
Synthetic synthetic(const Mesh& m, const MassDistribution& mass, const Vec3& ref, double omega) {
  Synthetic s{m, ref, mass, {}, {}};
  const double L = 20;
  const auto phi_i = test::incident_potential(m, omega, g, s.headings);
  const auto phi_r = test::smooth_field(m, 6, 0.3, L);
  const auto phi_d = test::smooth_field(m, 3, 0.5, L);
  s.result = test::result_from_potentials(m, ref, omega, rho, phi_r, phi_i, phi_d);
  const LoadModel model(m, zeros(m), 0, ref, mass, {});
  s.rao = solver::motion_rao(s.result, model.mass_matrix(), model.restoring_matrix());
  return s;
}

// Made-up pressure field, RAOs from the equation of motion: a cut outside the body carries no
// load (whole-body residual; 1e-6 of the midship peak required, expected ~1e-12); the two sides of
// a cut give equal and opposite loads (1e-9 relative). Body axes on a Wigley hull (default mass
// model); body and earth axes on a uniform box (in exact equilibrium, where both frames must
// balance: the earth-axes loads differ by theta x the part's still-water load, which sums to zero).
void check_identities(const char* label, const Mesh& m, const MassDistribution& d, const Vec3& ref, double x_outside,
                      Frame frame) {
  const Synthetic s = synthetic(m, d, ref, 1.7);
  std::vector<Cut> cuts(4);
  cuts[0].position = 0.0;
  cuts[1].position = -3.777;
  cuts[2].position = x_outside;
  cuts[3].kind = Cut::Kind::Longitudinal;
  cuts[3].position = 0.0;
  LoadSettings sn, sp;
  sn.frame = sp.frame = frame;
  sp.side = Side::Positive;
  const FrequencyLoads a = LoadModel(m, zeros(m), 0, ref, d, cuts, sn).evaluate(s.result, s.rao);
  const FrequencyLoads b = LoadModel(m, zeros(m), 0, ref, d, cuts, sp).evaluate(s.result, s.rao);
  const double peak = max_abs(a.cuts[0].load);
  ASSERT_GT(peak, 0);
  const double whole = std::max(max_abs(a.cuts[2].load), max_abs(b.cuts[2].load));
  EXPECT_LT(whole, 1e-6 * peak) << "a cut outside the body must carry nothing";
  EXPECT_EQ(std::min(max_abs(a.cuts[2].load), max_abs(b.cuts[2].load)), 0.0);  // the empty side
  for (int c : {0, 1, 3}) EXPECT_LT(max_abs(a.cuts[c].load + b.cuts[c].load), 1e-9 * peak) << "cut " << c;
  std::printf("[ measured ] %s, %s axes: |outside cut| / |midship peak| = %.3g, max |L_neg + L_pos| / peak = %.3g\n",
              label, frame == Frame::Body ? "body" : "earth", whole / peak,
              std::max({max_abs(a.cuts[0].load + b.cuts[0].load), max_abs(a.cuts[1].load + b.cuts[1].load),
                        max_abs(a.cuts[3].load + b.cuts[3].load)}) /
                  peak);
  // The earth-axes variant is the body-axes load plus theta x still-water load, written out by hand
  // component by component (no conjugation: Eigen's cross conjugates complex vectors, which made the
  // frame-rotation term come out complex-conjugated), and it is the whole earth-minus-body difference.
  if (frame == Frame::Inertial) {
    LoadSettings body_axes = sn;
    body_axes.frame = Frame::Body;
    const FrequencyLoads lb = LoadModel(m, zeros(m), 0, ref, d, cuts, body_axes).evaluate(s.result, s.rao);
    const auto hand_cross = [](const Eigen::Vector3cd& t, const Vector6& w, int o) {
      const double x = w(o), y = w(o + 1), z = w(o + 2);
      return Eigen::Vector3cd(t(1) * z - t(2) * y, t(2) * x - t(0) * z, t(0) * y - t(1) * x);
    };
    for (int c : {0, 1, 3})
      for (int row = 0; row < s.rao.rows(); ++row) {
        const Eigen::Vector3cd t = s.rao.row(row).segment<3>(3).transpose();
        const Eigen::VectorXcd diff = (a.cuts[c].load.row(row) - lb.cuts[c].load.row(row)).transpose();
        EXPECT_LT((diff.head<3>() - hand_cross(t, a.cuts[c].still_water, 0)).norm(), 1e-12 * peak) << c << " " << row;
        EXPECT_LT((diff.tail<3>() - hand_cross(t, a.cuts[c].still_water, 3)).norm(), 1e-12 * peak) << c << " " << row;
      }
  }
}

TEST(LoadsIdentities, OutsideCutZeroAndSidesOppositeOnASyntheticField) {
  const Mesh m = wigley(5);
  const Hydrostatics h = compute_hydrostatics(m);
  MassProperties body;
  body.mass = rho * h.volume;
  body.cog = Vec3(h.centre_of_buoyancy.x(), 0, 0.2);
  body.inertia = (body.mass * Eigen::Vector3d(0.8 * 0.8, 5.0 * 5.0, 5.1 * 5.1)).asDiagonal();
  check_identities("Wigley", m, mass_from_sectional_area(m, body, 24), body.cog, 10.5, Frame::Body);
  const double L = 20, B = 4, T = 2;
  const Mesh b = box(L, B, T, 3);
  const MassDistribution d = mass_from_sectional_area(b, solid_box(L, B, T), 12);
  for (Frame f : {Frame::Body, Frame::Inertial}) check_identities("box", b, d, Vec3(0.5, 0, -0.3), -10.01, f);
}

// Still water: a box with the mass of the solid box (uniform, buoyancy = weight at every x) has no
// still-water shear at any cut (1e-9 of rho g V), while the end pressure compresses it:
// Fx = rho g B T^2 / 2 on the aft part (hydrostatic force on the transom; 1e-9 relative).
TEST(LoadsIdentities, UniformBoxStillWaterShearVanishes) {
  const double L = 20, B = 4, T = 2;
  const Mesh m = box(L, B, T, 4);
  const MassDistribution d = mass_from_sectional_area(m, solid_box(L, B, T), 10);
  std::vector<Cut> cuts(3);
  cuts[0].position = 0.0;
  cuts[1].position = -4.3;
  cuts[2].position = 7.77;
  const LoadModel model(m, zeros(m), 0, Vec3(0, 0, -T / 2), d, cuts);
  const auto omega = 1.0;
  const Synthetic s = synthetic(m, d, Vec3(0, 0, -T / 2), omega);
  const FrequencyLoads fl = model.evaluate(s.result, s.rao);
  const double W = rho * g * L * B * T;
  for (const auto& c : fl.cuts) {
    EXPECT_LT(std::abs(c.still_water(2)), 1e-9 * W) << c.cut.position;
    EXPECT_NEAR(c.still_water(0), rho * g * B * T * T / 2, 1e-9 * W);
  }
}

// Box barge, quasi-static Froude-Krylov theory (no diffraction, no radiation: a hand-made result
// with A = B = 0) in a long head wave (lambda = 4 L). Hand calculation: the bottom carries the
// Froude-Krylov load q(x) = rho g A B e^{-kT} e^{-ikx} per metre (beta = pi); the heave and pitch
// reaction (hydrostatic restoring and inertia of the uniform mass) is linear in x, so equilibrium
// makes it the projection of q on {1, x} over [-L/2, L/2]: alpha = sin(k l)/(k l),
// beta = -3 i (sin(kl)/k^2 - l cos(kl)/k) / l^3, l = L/2. Midship moment of the aft part about the
// CoG height (0, 0, -T/2): My = -int_{-l}^{0} x (q - alpha - beta x) dx.
// Neglected in the hand formula: the horizontal Froude-Krylov force on the transom about z = -T/2
// (~ k T^3/12, 0.3 % here), the strips' own pitch inertia (~(T/L)^2), the piecewise-constant
// pressure of the panels (~(k dx)^2/24): tolerance 2 %.
TEST(LoadsVerification, BoxBargeQuasiStaticVbmMatchesHandCalculation) {
  const double L = 100, B = 10, T = 5;
  const Mesh m = box(L, B, T, 2);
  const MassDistribution d = mass_from_sectional_area(m, solid_box(L, B, T), 20);
  const Vec3 ref(0, 0, -T / 2);
  const double lambda = 4 * L, k = 2 * pi / lambda, omega = std::sqrt(g * k);
  const std::vector<double> headings{pi};
  const auto phi_i = test::incident_potential(m, omega, g, headings);
  const int n = m.panel_count();
  const auto r = test::result_from_potentials(m, ref, omega, rho, Eigen::MatrixXcd::Zero(n, 6), phi_i,
                                              Eigen::MatrixXcd::Zero(n, 1));
  Cut mid;
  mid.position = 0;
  mid.moment_point = ref;
  const LoadModel model(m, zeros(m), 0, ref, d, {mid});
  const Eigen::MatrixXcd rao = solver::motion_rao(r, model.mass_matrix(), model.restoring_matrix());
  const CutLoads c = model.evaluate(r, rao).cuts[0];

  const double l = L / 2;
  const cplx I(0, 1), a = -I * k;
  const cplx alpha = std::sin(k * l) / (k * l);
  const cplx beta = -3.0 * I * (std::sin(k * l) / (k * k) - l * std::cos(k * l) / k) / (l * l * l);
  const cplx J = -1.0 / (a * a) - std::exp(-a * l) * (-l / a - 1.0 / (a * a));  // int_{-l}^0 x e^{ax} dx
  const cplx hand = rho * g * B * std::exp(-k * T) * (-J + alpha * (-l * l / 2) + beta * (l * l * l / 3));
  const cplx vbm = c.load(0, 4);
  std::printf("[ measured ] box VBM %.6g%+.6gi N m/m, hand %.6g%+.6gi, relative difference %.3g\n", vbm.real(),
              vbm.imag(), hand.real(), hand.imag(), std::abs(vbm - hand) / std::abs(hand));
  EXPECT_LT(std::abs(vbm - hand), 0.02 * std::abs(hand));
  // The vertical shear at midship comes from the odd part of q alone, a small difference
  // (O(kL)^3), more sensitive to the neglected pitch terms: against Q = int_{-l}^0 (q - alpha -
  // beta x) dx with 5 %.
  const cplx K0 = (1.0 - std::exp(-a * l)) / a;  // int_{-l}^0 e^{ax} dx
  const cplx hand_q = rho * g * B * std::exp(-k * T) * (K0 - alpha * l + beta * (l * l / 2));
  std::printf("[ measured ] box midship shear %.6g%+.6gi N/m, hand %.6g%+.6gi, relative difference %.3g\n",
              c.load(0, 2).real(), c.load(0, 2).imag(), hand_q.real(), hand_q.imag(),
              std::abs(c.load(0, 2) - hand_q) / std::abs(hand_q));
  EXPECT_LT(std::abs(c.load(0, 2) - hand_q), 0.05 * std::abs(hand_q));
}

}  // namespace

namespace {

// Cut helpers and output records: fractions of the waterline length from its aft end, evenly
// spaced stations, the default moment point (section centroid y, neutral-axis z), the
// nondimensional forms SF L / (rho g V A), BM / (rho g V A), and the CSV text (exact values).
TEST(LoadsOutput, CutsNondimensionalAndCsv) {
  const Mesh m = box(20, 4, 2, 2);
  const Cut c = transverse_cut_at_fraction(m, 0.25);
  EXPECT_DOUBLE_EQ(c.position, -5.0);
  const std::vector<Cut> cuts = evenly_spaced_cuts(m, 4);
  ASSERT_EQ(cuts.size(), 4u);
  EXPECT_DOUBLE_EQ(cuts[0].position, -7.5);
  EXPECT_DOUBLE_EQ(cuts[3].position, 7.5);

  MassDistribution d;
  d.lumped.push_back({rho * 160, Vec3(0, 0, -1), Eigen::Matrix3d::Identity(), "all"});
  LoadSettings s;
  s.neutral_axis_z = -0.7;
  Cut lon;
  lon.kind = Cut::Kind::Longitudinal;
  const LoadModel model(m, zeros(m), 0, Vec3(0, 0, -1), d, {cuts[1], lon}, s);
  EXPECT_LT((*model.cuts()[0].moment_point - Vec3(-2.5, 0, -0.7)).norm(), 1e-12);
  EXPECT_LT((*model.cuts()[1].moment_point - Vec3(0, 0, -0.7)).norm(), 1e-12);
  EXPECT_EQ(component_names(Cut::Kind::Transverse)[4], "vertical bending moment");
  EXPECT_EQ(component_names(Cut::Kind::Longitudinal)[1], "transverse (split) force");

  Eigen::MatrixXcd L(1, 6);
  L << cplx(1, 2), 3, 4, 5, 6, 7;
  const double V = 160, len = 20;
  const Eigen::MatrixXcd nd = nondimensional(L, rho, g, V, len);
  EXPECT_NEAR(std::abs(nd(0, 0) - cplx(1, 2) * len / (rho * g * V)), 0, 1e-15);
  EXPECT_NEAR(std::abs(nd(0, 4) - 6.0 / (rho * g * V)), 0, 1e-15);

  FrequencyLoads fl;
  fl.omega = 0.5;
  CutLoads cl;
  cl.cut = model.cuts()[0];
  cl.cut.name = "x/L=0.375";
  cl.load = L;
  fl.cuts.push_back(cl);
  const std::vector<double> headings{pi};
  const std::string csv = loads_csv(std::span(&fl, 1), headings);
  EXPECT_NE(csv.find("omega,heading_deg,cut,kind,position,component,re,im,abs,phase_deg\n"), std::string::npos);
  EXPECT_NE(csv.find("0.5,180,\"x/L=0.375\",transverse,-2.5,\"longitudinal force\",1,2,"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3 + 6);
}

}  // namespace

// The default mass model on a catamaran whose roll radius of gyration (1.68 m, the reference
// study's 0.28 B) is smaller than the demihull offset (2.25 m): part of the mass must lie between
// the hulls. The distribution then reproduces the mass, CoG and roll and pitch inertia exactly
// (mass 1e-12, CoG 1e-9 L through the linear x tilt of the weights, roll and pitch inertia 1e-9);
// the yaw inertia follows from the strip model and is only reported.
TEST(MassModel, CatamaranRollInertiaBelowHullOffsetIsMatched) {
  const HullSpec s = usv_catamaran_spec(4);
  const Mesh hull = generate_hull(s);
  const Hydrostatics h = compute_hydrostatics(hull, HydroInput{});
  MassProperties body;
  body.mass = 1025 * h.volume;
  body.cog = Vec3(h.centre_of_buoyancy.x() - 0.355, 0.0, 0.45);  // LCG 0.36 m aft of the LCB, as the study's
  body.inertia = body.mass * Eigen::Vector3d(1.68 * 1.68, 2.9775 * 2.9775, 2.9775 * 2.9775).asDiagonal();
  const MassDistribution d = mass_from_sectional_area(hull, body, 40);
  const MassProperties p = mass_properties(d);
  EXPECT_NEAR(p.mass, body.mass, 1e-12 * body.mass);
  EXPECT_NEAR(p.cog.x(), body.cog.x(), 1e-9 * s.length);
  EXPECT_NEAR(p.cog.y(), 0.0, 1e-9 * s.length);
  EXPECT_NEAR(p.cog.z(), body.cog.z(), 1e-12);
  EXPECT_NEAR(p.inertia(0, 0), body.inertia(0, 0), 1e-9 * body.inertia(0, 0));  // roll
  EXPECT_NEAR(p.inertia(1, 1), body.inertia(1, 1), 1e-9 * body.inertia(1, 1));  // pitch
  bool centre_strip = false;
  for (const auto& st : d.strips) centre_strip = centre_strip || (st.y == 0.0 && st.mass_per_metre > 0);
  EXPECT_TRUE(centre_strip);
}
