// The sweep's error estimate (T3.17, issue 14.3) against the true error on the analytic coaxial
// coils: effectivity index = estimate / true error, per quantity with a closed-form reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <vca/postproc/sweep.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

namespace {

const QuantityErrorEstimate& quantity(const SweepErrorEstimate& e, const std::string& name) {
  for (const auto& q : e.quantities)
    if (q.name == name) return q;
  throw std::runtime_error("no quantity " + name);
}

// Coil 2 (2 A, a window in its band) swept over x = 0, 2, 4 mm above its rest position, coil 1
// fixed at 1 A; meshes of size h and h/2 in the coils. Exact: F = I1 I2 dM/dd (Maxwell's
// filament formula over both sections, 12^4 points: converged to 1e-9), K = F / I2,
// psi_magnet = I1 M (coil 2's flux linkage with its own current zero).
struct Effectivity {
  double F = 0, K = 0, psi_magnet = 0;      // estimate / true error, worst position of the true error
  double true_F = 0, true_psi_magnet = 0;  // max relative true error over the positions
  double est_F = 0, est_psi_magnet = 0;
};

Effectivity coaxial_effectivity(double h) {
  const test::CoaxialCoils cc;
  const double I1 = 1.0, I2 = 2.0;
  mesh::Model model;
  model.name = "coaxial";
  model.base = test::coaxial_problem(cc, I1, I2, h);
  SweepOptions so;
  so.x = {0.0, 2e-3, 4e-3};
  so.progress = false;
  so.error_estimate = true;
  so.error_positions = 3;
  const SweepResult r = run_sweep(model, so);
  EXPECT_TRUE(r.error_estimate.has_value());
  if (!r.error_estimate) return {};
  const SweepErrorEstimate& e = *r.error_estimate;
  Effectivity out;
  for (std::size_t i = 0; i < r.x.size(); ++i) {
    mesh::Box c2 = cc.c2;
    c2.z0 += r.x[i];
    c2.z1 += r.x[i];
    const double F = I1 * I2 * test::thick_integral(cc.c1, cc.N1, c2, cc.N2, 12, test::filament_dM_dd);
    const double M = test::thick_M(cc.c1, cc.N1, c2, cc.N2, 12);
    const SweepRow& row = r.row(0, i);
    out.true_F = std::max(out.true_F, std::abs(row.F_lorentz / F - 1));
    out.true_psi_magnet = std::max(out.true_psi_magnet, std::abs(row.psi_magnet / (I1 * M) - 1));
  }
  out.est_F = quantity(e, "F_lorentz").max_rel;
  out.est_psi_magnet = quantity(e, "psi_magnet").max_rel;
  out.F = out.est_F / out.true_F;
  out.K = quantity(e, "K").max_rel / out.true_F;  // K = F / I2: the same relative error
  out.psi_magnet = out.est_psi_magnet / out.true_psi_magnet;
  std::printf("coaxial coils, h = %.2f mm (%zu + %zu unknowns): F true %.2e est %.2e effectivity %.2f; K effectivity "
              "%.2f; psi_magnet true %.2e est %.2e effectivity %.2f\n",
              h * 1e3, e.dofs, e.dofs_fine, out.true_F, out.est_F, out.F, out.K, out.true_psi_magnet, out.est_psi_magnet,
              out.psi_magnet);
  return out;
}

}  // namespace

TEST(ErrorEstimate, EffectivityOnTheCoaxialCoils) {
  for (double h : {0.8e-3, 0.4e-3}) {
    const Effectivity e = coaxial_effectivity(h);
    // The pair estimate is |Q_h - Q_h/2| / |Q_h/2|: with the h/2 error a fraction 2^-p of the h
    // error, the effectivity is 1 - 2^-p .. 1 + 2^-p; the Lorentz force converges at p ~ 2-3 here
    // (docs/validation.md, CoaxialConvergence), the band [0.5, 2] leaves room for p = 1.
    EXPECT_GT(e.F, 0.5) << h;
    EXPECT_LT(e.F, 2.0) << h;
    EXPECT_NEAR(e.K, e.F, 1e-9 * e.F) << h;
  }
}
