// Force on any body (postproc/body_force.hpp, docs/theory.md (T3.19); docs/validation.md "Force on
// any body"): against closed forms (two coaxial coils: Maxwell's filament formula; two coaxial
// magnets: their mantle current sheets), Newton's third law (the force on a body and on the rest,
// the paper's stator against the coil), and the virtual work of a deformed mesh against the
// weighted stress tensor (the same force two ways).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include <vca/casefile/case.hpp>
#include <vca/common/constants.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/body_force.hpp>
#include <vca/postproc/solve_at.hpp>
#include <vca/solver/quadrature.hpp>
#include <vca/test_support/cases.hpp>
#include <vca/test_support/coaxial.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;
using common::constants::mu0;

namespace {

/// Force on the upper of two coaxial, equal, ideal (mu_r = 1) magnets of radius a magnetised +z,
/// the lower on [z0, z1], the upper on [z2, z3]: each is the current sheet K = Br / mu0 on its
/// mantle, so F_z = K^2 int int dM/dd(a, a, zu - zl) dzl dzu (n-point Gauss-Legendre per length;
/// the sheets do not overlap in z, the integrand is smooth).
double magnet_pair_force(double a, double Br, double z0, double z1, double z2, double z3, int n) {
  const solver::LineRule g = solver::gauss_legendre(n);
  const double K = Br / mu0;
  double s = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = 0; j < g.x.size(); ++j) {
      const double zl = 0.5 * (z0 + z1) + 0.5 * (z1 - z0) * g.x[i];
      const double zu = 0.5 * (z2 + z3) + 0.5 * (z3 - z2) * g.x[j];
      s += g.w[i] * g.w[j] * test::filament_dM_dd(a, a, zu - zl);
    }
  return K * K * s * 0.25 * (z1 - z0) * (z3 - z2);
}

}  // namespace

TEST(BodyForce, TwoCoaxialMagnetsAgainstTheirCurrentSheets) {
  // cases/examples/magnet_pair.toml: a = 10 mm, 10 mm long, 4 mm apart, Br = 1.2 T.
  const double ref = magnet_pair_force(0.010, 1.2, -0.012, -0.002, 0.002, 0.012, 24);
  EXPECT_NEAR(magnet_pair_force(0.010, 1.2, -0.012, -0.002, 0.002, 0.012, 16), ref, 1e-9 * std::abs(ref));
  EXPECT_LT(ref, 0);  // attraction: the upper magnet is pulled down
  const mesh::Problem pb = test::case_problem("examples/magnet_pair.toml");
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  solver::MagnetostaticSolver sv(pb, m);
  const solver::Solution s = sv.solve();
  const BodyForce up = body_force(sv, s, {"upper", {"upper"}}), lo = body_force(sv, s, {"lower", {"lower"}});
  std::printf("magnet pair: reference %.6f N; upper stress %.6f (%.2e), virtual %.6f; lower stress %.6f (%.2e)\n", ref,
              up.F_stress, up.F_stress / ref - 1, up.F_virtual, lo.F_stress, -lo.F_stress / ref - 1);
  ASSERT_TRUE(up.valid && lo.valid) << up.reason << lo.reason;
  EXPECT_FALSE(up.subtracted);  // both sides hold a magnet: no zero-current reference applies
  // Measured on the case's 1 mm mesh: 8.5e-4 and -3.0e-5 (docs/validation.md); the edges of the
  // sheets are log-singular, so the band's field converges slowly.
  EXPECT_NEAR(up.F_stress, ref, 2e-3 * std::abs(ref));
  EXPECT_NEAR(lo.F_stress, -ref, 2e-3 * std::abs(ref));
  // Virtual work of the deformed mesh is the derivative of the discrete coenergy: it equals the
  // weighted stress tensor of the same field up to the central difference (O(delta^2)) and the
  // solver tolerance.
  EXPECT_NEAR(up.F_virtual, up.F_stress, 1e-6 * std::abs(ref));
  EXPECT_NEAR(lo.F_virtual, lo.F_stress, 1e-6 * std::abs(ref));
}

TEST(BodyForce, CoaxialCoilsBothWaysAndNewtonsThirdLaw) {
  // The coaxial coils as regions of their own (conforming), coil 2 at 2 A, coil 1 at 1 A.
  const test::CoaxialCoils cc;
  const double I1 = 1.0, I2 = 2.0, h = 0.4e-3;
  const double exact = I1 * I2 * test::thick_integral(cc.c1, cc.N1, cc.c2, cc.N2, 12, test::filament_dM_dd);
  auto problem = [&](double i2) { return test::conforming_coaxial_problem(cc, I1, i2, h); };
  const mesh::Problem pb = problem(I2);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  solver::MagnetostaticSolver sv(pb, m), sv0(problem(0.0), m);
  const solver::Solution s = sv.solve(), s0 = sv0.solve();
  const ZeroCurrentReference zero{&s0, 1};
  const std::string c1 = pb.coils[0].name, c2 = pb.coils[1].name;
  const BodyForce f2 = body_force(sv, s, {"two", {c2}}, {}, zero), f1 = body_force(sv, s, {"one", {c1}}, {}, zero);
  std::printf("coaxial coils: exact %.8e N; on coil 2 stress %.8e (%.2e, raw %.2e), virtual %.8e; on coil 1 %.8e\n",
              exact, f2.F_stress, f2.F_stress / exact - 1, f2.F_stress_raw / exact - 1, f2.F_virtual, f1.F_stress);
  // Both sides are passive in B_0 (coil 2 off): the subtraction applies for either body.
  EXPECT_TRUE(f2.subtracted);
  EXPECT_TRUE(f1.subtracted);
  EXPECT_NEAR(f2.F_stress, exact, 1e-4 * std::abs(exact));
  EXPECT_NEAR(f1.F_stress, -exact, 1e-4 * std::abs(exact));
  EXPECT_NEAR(f2.F_virtual, f2.F_stress, 1e-6 * std::abs(exact));
  EXPECT_NEAR(f1.F_stress + f2.F_stress, 0.0, 1e-4 * std::abs(exact));
  // A name that is neither a region nor a coil is an input error naming it.
  EXPECT_THROW(body_elements(sv, {"bad", {"no_such_region"}}), common::InputError);
}

TEST(BodyForce, PaperStatorAgainstTheCoil) {
  // Newton's third law on the paper case at x = 0 (the sweep's band mesh): the stator (every iron
  // region and the magnet) against the coil. Measured: F_stator + F_lorentz = -1.1e-2 N (1.0e-3
  // of F) on the default mesh, 1.9e-3 N ([mesh] size 0.5 mm: 86 802 unknowns).
  const casefile::Case& c = test::paper_case();
  SolveAtOptions o;
  o.solver = c.solver;
  o.post = c.post;
  const SolveAt at = solve_at(c.model, 0.0, o);
  const ZeroCurrentReference zero{&at.zero.solution, at.setup.coil};
  const BodySpec stator{"stator", {"bottom_plate", "lower_yoke", "magnet", "pole", "shell"}};
  const BodyForce fs = body_force(at.solver(), at.solution, stator, {}, zero);
  const BodyForce fc = body_force(at.solver(), at.solution, {"coil", {"coil"}}, {}, zero);
  std::printf("paper x = 0: Lorentz %.6f N, coil F_stress %.6f N, stator %.6f N (raw %.6f), virtual %.6f N\n",
              at.row.F_lorentz, fc.F_stress, fs.F_stress, fs.F_stress_raw, fs.F_virtual);
  ASSERT_TRUE(fs.valid) << fs.reason;
  EXPECT_TRUE(fs.subtracted);
  // The coil as a body is the driven coil's own weighted stress tensor (T3.2): the same number.
  EXPECT_NEAR(fc.F_stress, at.row.F_stress, 1e-9 * std::abs(at.row.F_stress));
  EXPECT_NEAR(fs.F_stress, -at.row.F_lorentz, 3e-3 * std::abs(at.row.F_lorentz));
  EXPECT_NEAR(fs.F_virtual, fs.F_stress, 1e-6 * std::abs(at.row.F_lorentz));
  // A body in contact with another (the magnet on the lower yoke) has no air band: not valid.
  const BodyForce fm = body_force(at.solver(), at.solution, {"magnet", {"magnet"}}, {}, zero);
  EXPECT_FALSE(fm.valid);
  EXPECT_TRUE(std::isnan(fm.F_stress));
  EXPECT_NE(fm.reason.find("no air band"), std::string::npos) << fm.reason;
}

namespace {
// On-axis field of a thick solenoid (inner radius a, outer b, from z1 to z2, current density J).
double solenoid_Bz(double J, double a, double b, double z1, double z2, double z) {
  auto F = [&](double xi) { return xi * std::log((b + std::hypot(b, xi)) / (a + std::hypot(a, xi))); };
  return 0.5 * mu0 * J * (F(z - z1) - F(z - z2));
}

/// The force on a linear iron sphere (radius a mm, mu_r 1000) centred on the axis at z0 = 30 mm
/// beyond the centre of cases/examples/solenoid_air.toml's coil, by the body's stress tensor.
struct SphereForce {
  double F = 0, F_dipole = 0;
};
SphereForce iron_sphere_in_gradient(double a_mm, double size_mm) {
  const auto p = std::filesystem::path(::testing::TempDir()) / "sphere_gradient.toml";
  {
    std::ofstream f(p);
    f << "[case]\nname = \"sphere_gradient\"\n"
         "[materials.iron_mu1000]\ntype = \"linear\"\nmu_r = 1000\nsource = \"test\"\n"
         "[[region]]\nname = \"winding\"\nmaterial = \"copper\"\nrect_mm = [10, 20, -20, 20]\n"
         "[[coil]]\nregion = \"winding\"\nturns = 1000\ncurrent_A = 1.0\n"
         "[[region]]\nname = \"sphere\"\nmaterial = \"iron_mu1000\"\n"
      << fmt::format("polygon_mm = [[0, {0}], [0, {1}], [0, {0}]]\n", 30 + a_mm, 30 - a_mm)
      << "arcs = [{edge = 2, angle_deg = 180}]\n"
      << fmt::format("mesh_size_mm = {}\n", size_mm)
      << "[boundary]\ntype = \"open\"\ncenter_z_mm = 0\nradius_mm = 60\n[mesh]\nsize_mm = 2\nmax_segment_deg = 3\n";
  }
  const casefile::Case c = casefile::load_case(p);
  SolveAtOptions o;
  o.solver = c.solver;
  o.post = c.post;
  const SolveAt at = solve_at(c.model, 0.0, o);
  const ZeroCurrentReference zero{&at.zero.solution, at.setup.coil};
  const BodyForce f = body_force(at.solver(), at.solution, {"sphere", {"sphere"}}, {}, zero);
  EXPECT_TRUE(f.valid) << f.reason;
  // The induced dipole m = 4 pi a^3 (mu_r - 1) / (mu_r + 2) H0 in the coil's field B0(z) on the
  // axis: F_z = m dB0/dz = 4 pi a^3 / mu0 (mu_r - 1) / (mu_r + 2) B0 dB0/dz at the centre; the
  // sphere's finite size adds O((a / L)^2), L the scale of the field's variation.
  const double J = 1000 * 1.0 / (0.010 * 0.040), z0 = 0.030, h = 1e-6, a = a_mm * 1e-3, mur = 1000;
  const double B0 = solenoid_Bz(J, 0.010, 0.020, -0.020, 0.020, z0);
  const double dB = (solenoid_Bz(J, 0.010, 0.020, -0.020, 0.020, z0 + h) - solenoid_Bz(J, 0.010, 0.020, -0.020, 0.020, z0 - h)) / (2 * h);
  SphereForce s;
  s.F = f.F_stress;
  s.F_dipole = 4 * std::numbers::pi * a * a * a / mu0 * (mur - 1) / (mur + 2) * B0 * dB;
  std::printf("iron sphere a = %.1f mm in the solenoid's gradient: F %.6e N, dipole %.6e N, ratio - 1 = %.3e "
              "(virtual %.6e N)\n", a_mm, s.F, s.F_dipole, s.F / s.F_dipole - 1, f.F_virtual);
  return s;
}
}  // namespace

TEST(BodyForce, IronSphereInAFieldGradientApproachesTheDipoleForce) {
  const SphereForce big = iron_sphere_in_gradient(3.0, 0.3), small = iron_sphere_in_gradient(1.5, 0.15);
  EXPECT_LT(big.F, 0);  // pulled towards the coil (the field grows towards z = 0)
  const double e_big = big.F / big.F_dipole - 1, e_small = small.F / small.F_dipole - 1;
  // The finite-size term is O((a / L)^2): halving a divides the deviation by ~4.
  EXPECT_LT(std::abs(e_small), 0.02);
  EXPECT_NEAR(e_big / e_small, 4.0, 1.0);
}
