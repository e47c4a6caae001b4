// Force three ways (docs/theory.md 3.1, docs/validation.md "Post-processing"): Lorentz (T3.1),
// weighted Maxwell stress tensor (T3.2)-(T3.4) and virtual work (T3.5)-(T3.6), against the exact
// force between two coaxial coils (Maxwell's filament formula differentiated by hand, integrated
// over both cross-sections by Gauss-Legendre quadrature) and against each other on the paper case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <vca/mesh/mesher.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>
#include <vca/postproc/sweep.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

TEST(Derivative3pt, ExactForQuadraticsOnNonUniformGrids) {
  const std::vector<double> x = {0.0, 0.3, 0.45, 1.0, 1.2, 2.0};
  std::vector<double> y;
  for (double t : x) y.push_back(2 - 3 * t + 0.7 * t * t);
  const auto d = derivative_3pt(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(d[i], -3 + 1.4 * x[i], 1e-12) << i;
  // Two points: the first-order difference; one point: NaN.
  const auto d2 = derivative_3pt({0.0, 2.0}, {1.0, 5.0});
  EXPECT_DOUBLE_EQ(d2[0], 2.0);
  EXPECT_DOUBLE_EQ(d2[1], 2.0);
  EXPECT_TRUE(std::isnan(derivative_3pt({1.0}, {1.0})[0]));
}

TEST(Derivative3pt, SecondOrderInsideAndAtTheEnds) {
  // Error of y = sin(x) on [0, 1] with n and 2n points: ratio ~ 4 everywhere (ends included).
  auto max_err = [](int n, double& end_err) {
    std::vector<double> x, y;
    for (int i = 0; i <= n; ++i) x.push_back(static_cast<double>(i) / n), y.push_back(std::sin(x.back()));
    const auto d = derivative_3pt(x, y);
    double e = 0;
    for (std::size_t i = 1; i + 1 < x.size(); ++i) e = std::max(e, std::abs(d[i] - std::cos(x[i])));
    end_err = std::max(std::abs(d.front() - 1.0), std::abs(d.back() - std::cos(1.0)));
    return e;
  };
  double e1, e2;
  const double i1 = max_err(16, e1), i2 = max_err(32, e2);
  EXPECT_NEAR(std::log2(i1 / i2), 2.0, 0.1);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1);
}

TEST(CoaxialReference, FilamentDerivativeMatchesDifferences) {
  // The hand-derived dM/dd against a central difference of M (h = 1e-6 m: truncation ~1e-10).
  for (double d : {0.002, 0.006, 0.010, 0.030}) {
    const double h = 1e-6;
    const double fd = (test::filament_M(0.011, 0.013, d + h) - test::filament_M(0.011, 0.013, d - h)) / (2 * h);
    EXPECT_NEAR(test::filament_dM_dd(0.011, 0.013, d), fd, 1e-6 * std::abs(fd)) << d;
  }
}


TEST(CoaxialCoils, ForceThreeWaysAgreeWithTheExactForce) {
  const test::CoaxialCoils cc;
  // The reference is converged: 8 and 12 Gauss points per coordinate agree to 1e-9.
  const double ref12 = test::thick_integral(cc.c1, cc.N1, cc.c2, cc.N2, 12, test::filament_dM_dd);
  const double ref8 = test::thick_integral(cc.c1, cc.N1, cc.c2, cc.N2, 8, test::filament_dM_dd);
  EXPECT_NEAR(ref8, ref12, 1e-9 * std::abs(ref12));
  EXPECT_LT(ref12, 0);  // same current direction: coil 2 (above) is pulled down
  // Mesh 0.4 mm (P2) in the coils and the band. Tolerances (measured at 0.8 / 0.4 / 0.2 mm):
  //   Lorentz 1e-3: the window cuts the band's elements, and the coil's own field (~0.06 T, whose
  //     exact net force is zero) is integrated with its kinks inside elements: -1.9e-3 / 5.0e-4 /
  //     4.5e-5, converging at order ~2-3;
  //   stress tensor 1e-4: 2.6e-5 / 6e-7 / -5e-7 (the band lies in smooth air);
  //   virtual work 1e-3: central difference over +-0.25 mm, O(h^2) ~ 1e-4, plus the position
  //     noise of the coil's self-energy L22 I2^2 / 2 (2e-4 J against F dz = 5e-6 J): 3.9e-4 /
  //     2.9e-4 / 3.6e-4, not falling with the mesh.
  const test::CoaxialForces f = test::coaxial_forces(0.4e-3);
  EXPECT_NEAR(f.lorentz, f.exact, 1e-3 * std::abs(f.exact));
  EXPECT_NEAR(f.stress, f.exact, 1e-4 * std::abs(f.exact));
  EXPECT_NEAR(f.virtual_work, f.exact, 1e-3 * std::abs(f.exact));
}

TEST(CoaxialCoils, ConformingCoilLorentzAndStressTensor) {
  // Coil 2 as a region of its own (the conforming model): the weight is 1 on its elements.
  const test::CoaxialCoils cc;
  const double I1 = 1.0, I2 = 2.0, h = 0.4e-3;
  const double exact = I1 * I2 * test::thick_integral(cc.c1, cc.N1, cc.c2, cc.N2, 12, test::filament_dM_dd);
  auto problem = [&](double i2) { return test::conforming_coaxial_problem(cc, I1, i2, h); };
  const mesh::Problem pb = problem(I2);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  solver::MagnetostaticSolver sv(pb, m), sv0(problem(0.0), m);
  const solver::Solution s = sv.solve(), s0 = sv0.solve();
  const PostprocOptions po;
  const SaturationAnalyzer sat(sv, po);
  const SweepRow row = evaluate_row(sv, s, s0.A, 1, 1.0, sat, free_air_elements(sv, 1), po);
  std::printf("conforming coil 2: exact %.8e N, Lorentz %.8e (%.2e), stress %.8e (%.2e)\n", exact, row.F_lorentz,
              row.F_lorentz / exact - 1, row.F_stress, row.F_stress / exact - 1);
  // Lorentz: the current density is element-wise constant here, so the self-force cancels far
  // better than in the band (1e-4); the stress tensor as in the band case (1e-4).
  EXPECT_NEAR(row.F_lorentz, exact, 1e-4 * std::abs(exact));
  EXPECT_NEAR(row.F_stress, exact, 1e-4 * std::abs(exact));
}

TEST(PaperCase, ForceThreeWaysAgreeOnTheBandMesh) {
  // Reduced sweeps at both ends of the stroke (0.5 mm apart, the default step): the first and
  // last positions use the one-sided virtual-work formula, the middle ones the central one.
  for (const std::vector<double>& xs : {std::vector<double>{0.0, 0.5e-3, 1.0e-3}, {64.0e-3, 64.5e-3, 65.0e-3}}) {
    SweepOptions so;
    so.x = xs;
    so.progress = false;
    const SweepResult r = run_sweep(test::paper_case().model, so);
    for (const SweepRow& row : r.rows) {
      std::printf("paper x = %5.2f mm: Lorentz %.6f N, stress %.6f N (%.2e), virtual %.6f N (%.2e)\n", row.x * 1e3,
                  row.F_lorentz, row.F_stress, row.F_stress / row.F_lorentz - 1, row.F_virtual,
                  row.F_virtual / row.F_lorentz - 1);
      EXPECT_NEAR(row.F_stress, row.F_lorentz, 1e-3 * std::abs(row.F_lorentz));
      EXPECT_NEAR(row.F_virtual, row.F_lorentz, 2e-3 * std::abs(row.F_lorentz));
    }
  }
}
