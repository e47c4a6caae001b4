// Force on any body (postproc/body_force.hpp, docs/theory.md (T3.19); docs/validation.md "Force on
// any body"): against closed forms (two coaxial coils: Maxwell's filament formula; two coaxial
// magnets: their mantle current sheets), Newton's third law (the force on a body and on the rest,
// the paper's stator against the coil), and the virtual work of a deformed mesh against the
// weighted stress tensor (the same force two ways).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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
  auto problem = [&](double i2) {
    mesh::Problem pb = test::coaxial_problem(cc, I1, i2, h);
    pb.regions[1] = test::rect_region("coil2", "copper", cc.c2);
    pb.coils[1].window.reset();
    pb.coils[1].moves = false;
    pb.finalise("coaxial");
    return pb;
  };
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
