// Flux linkage and inductance (docs/theory.md 3.2): L_inc (Newton Jacobian, T2.27) and L_app
// (frozen permeability, T2.28) equal 2 W / I^2 for linear problems; L_inc is d psi / d I of the
// nonlinear solves; k_B = d psi_magnet / dx equals K = F / I at small current (energy
// conservation: dF/dI = d psi / dx, T3.8).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <vca/common/constants.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>
#include <vca/postproc/sweep.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

TEST(Inductance, LinearAirCoilBothEqualTwoWOverISquared) {
  // Coil 1 of the coaxial pair at 1.5 A, coil 2 open (zero current): no iron, no magnet.
  const test::CoaxialCoils cc;
  const double I = 1.5;
  const mesh::Problem pb = test::coaxial_problem(cc, I, 0.0, 0.8e-3);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  solver::MagnetostaticSolver sv(pb, m);
  const solver::Solution s = sv.solve();
  const PostprocOptions po;
  const SaturationAnalyzer sat(sv, po);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.A.size());
  const SweepRow row = evaluate_row(sv, s, zero, 0, 1.0, sat, free_air_elements(sv, 0), po);
  const double L_energy = 2 * s.energy_J / (I * I);
  std::printf("air coil: L_inc %.10e H, L_app %.10e H, 2W/I^2 %.10e H, psi/I %.10e H\n", row.L_inc, row.L_app,
              L_energy, row.psi / I);
  // Galerkin identities of a linear problem (one exact Newton step): round-off level.
  EXPECT_NEAR(row.L_inc, L_energy, 1e-9 * L_energy);
  EXPECT_NEAR(row.L_app, L_energy, 1e-9 * L_energy);
  EXPECT_NEAR(row.psi / I, L_energy, 1e-9 * L_energy);
  EXPECT_NEAR(s.coenergy_J, s.energy_J, 1e-9 * s.energy_J);
}

TEST(Inductance, LinearIronActuatorBothEqualTwoWOverISquared) {
  // The paper's actuator with linear iron (mu_r = 1000) and the magnet's remanence removed
  // (a linear mu_r = 1.0833 body): a linear problem with iron, on the sweep's band mesh.
  casefile::Case c = test::paper_case();
  mesh::MaterialSpec& steel = c.model.base.materials.at("steel_1010");
  steel.kind = mesh::MaterialKind::Linear;
  steel.mu_r = 1000;
  c.model.base.materials.at("ndfeb_n42").Br = 0;
  SweepOptions so;
  so.x = {20e-3, 45e-3};
  so.progress = false;
  const SweepResult r = run_sweep(c.model, so);
  for (const SweepRow& row : r.rows) {
    const double L_energy = 2 * row.energy / (row.I * row.I);
    std::printf("linear iron, x = %.1f mm: L_inc %.10e H, L_app %.10e H, 2W/I^2 %.10e H\n", row.x * 1e3, row.L_inc,
                row.L_app, L_energy);
    EXPECT_NEAR(row.L_inc, L_energy, 1e-9 * L_energy);
    EXPECT_NEAR(row.L_app, L_energy, 1e-9 * L_energy);
    EXPECT_NEAR(row.psi / row.I, L_energy, 1e-9 * L_energy);
    EXPECT_NEAR(row.psi_magnet, 0.0, 1e-12);  // no source but the coil
  }
}

TEST(Inductance, IncrementalIsTheDerivativeOfTheNonlinearFluxLinkage) {
  // Paper case (steel 1010 saturating, magnet on), x = 20 mm: three currents I - d, I, I + d in
  // one sweep; L_inc(I) against the central difference of psi (O(d^2) ~ 1e-8 relative, Newton
  // tolerance ~1e-11 psi / d ~ 1e-7): 1e-5. L_app (secant, frozen) differs: the iron saturates.
  const double I = test::paper_case().model.cvca->current(), d = 1e-3 * I;
  SweepOptions so;
  so.x = {20e-3};
  so.currents = {I - d, I, I + d};
  so.progress = false;
  const SweepResult r = run_sweep(test::paper_case().model, so);
  ASSERT_EQ(r.rows.size(), 3u);
  const double fd = (r.row(2, 0).psi - r.row(0, 0).psi) / (2 * d);
  const SweepRow& row = r.row(1, 0);
  std::printf("x = 20 mm, I = %.4f A: L_inc %.8e H, d psi/d I %.8e H, L_app %.8e H\n", I, row.L_inc, fd, row.L_app);
  EXPECT_NEAR(row.L_inc, fd, 1e-5 * fd);
  EXPECT_GT(std::abs(row.L_app - row.L_inc), 1e-5 * row.L_inc);
  // The multi-current table: one block of rows per current.
  EXPECT_DOUBLE_EQ(sweep_table(r, 2).rows[0][1], I + d);
}

TEST(BackEmf, KEqualsKBAtSmallCurrent) {
  // Energy conservation: dF/dI = d psi/dx (the mixed derivatives of the coenergy), so at I -> 0
  // K = F/I -> d psi_magnet/dx = k_B. At I = 1 % of the rated current, positions 0.5 mm apart:
  //   |K - k_B| <= 1.5 [ c h^2 |k_B''| + |I| |L'| / 2 ] + 1e-4 |K|
  // with c = 1/6 (central) or 1/3 (one-sided ends) the three-point truncation (T3.6), L' from the
  // sweep's L_inc (the first correction in I, T3.8), and 1e-4 for the discretisation noise.
  const double I = 0.01 * test::paper_case().model.cvca->current();
  for (const std::vector<double>& xs : {std::vector<double>{0.0, 0.5e-3, 1.0e-3, 1.5e-3}, {32.0e-3, 32.5e-3, 33.0e-3}}) {
    SweepOptions so;
    so.x = xs;
    so.currents = {I};
    so.progress = false;
    const SweepResult r = run_sweep(test::paper_case().model, so);
    const std::size_t n = xs.size();
    const double h = xs[1] - xs[0];
    // Second derivative of k_B from the exact derivative kB_exact (T3.8).
    const double kBpp = std::abs(r.rows[0].kB_exact - 2 * r.rows[1].kB_exact + r.rows[2].kB_exact) / (h * h);
    for (std::size_t i = 0; i < n; ++i) {
      const SweepRow& row = r.rows[i];
      const double c = (i == 0 || i + 1 == n) ? 1.0 / 3 : 1.0 / 6;
      const double Lp = std::abs(r.rows[std::min(i + 1, n - 1)].L_inc - r.rows[i > 0 ? i - 1 : 0].L_inc) /
                        (r.rows[std::min(i + 1, n - 1)].x - r.rows[i > 0 ? i - 1 : 0].x);
      const double tol = 1.5 * (c * h * h * kBpp + std::abs(I) * Lp / 2) + 1e-4 * std::abs(row.K);
      std::printf("x = %5.2f mm, I = %.4f A: K %.6f N/A, k_B %.6f V s/m, k_B exact %.6f, |K - k_B| %.2e (tol %.2e)\n",
                  row.x * 1e3, I, row.K, row.kB, row.kB_exact, std::abs(row.K - row.kB), tol);
      EXPECT_NEAR(row.K, row.kB, tol);
      // The differences against the exact derivative: truncation only.
      EXPECT_NEAR(row.kB, row.kB_exact, 1.5 * c * h * h * kBpp + 1e-6 * std::abs(row.kB_exact));
    }
  }
}

TEST(BackEmf, ZeroCurrentRowTakesTheLimit) {
  // At I = 0 the table's K is lim F/I = the unit-current Lorentz force in the zero-current field,
  // which is exactly d psi_magnet/dx (T3.8); psi = psi_magnet.
  SweepOptions so;
  so.x = {10e-3, 10.5e-3};
  so.currents = {0.0};
  so.progress = false;
  const SweepResult r = run_sweep(test::paper_case().model, so);
  for (const SweepRow& row : r.rows) {
    EXPECT_EQ(row.F_lorentz, 0.0);
    EXPECT_DOUBLE_EQ(row.K, row.kB_exact);
    EXPECT_NEAR(row.psi, row.psi_magnet, 1e-10 * std::abs(row.psi_magnet));
    // The field is the zero-current one up to the Newton tolerance (~1e-11 relative) against
    // stress-tensor terms of ~100 N.
    EXPECT_NEAR(row.F_stress, 0.0, 1e-9);
  }
}
