// The analytic circuit (T5.1)-(T5.19), (T5.28): every derived formula checked against the
// definitions it comes from, the paper's printed (14), (16) against the corrected ones, the
// working point against the N42 line, and the Table 3 numbers of docs/theory.md 5.3.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/common/constants.hpp>
#include <vca/design/circuit.hpp>
#include <vca/design/cvca_problem.hpp>
#include <vca/design/paper_check.hpp>
#include <vca/design/rng.hpp>

using namespace vca::design;
using vca::common::constants::mu0;
using vca::common::constants::pi;

namespace {
CircuitSpec paper_spec() { return CircuitSpec{}; }
// Random designs in Table 1's ranges that the model can evaluate (g > c, r > 0).
std::vector<CircuitDesign> sample_designs(int n, std::uint64_t seed, const CircuitSpec& spec = paper_spec()) {
  Rng rng(seed);
  std::vector<CircuitDesign> out;
  while (static_cast<int>(out.size()) < n) {
    DesignVariables v{rng.uniform(0.05, 2.0), rng.uniform(0.5e6, 6.5e6), rng.uniform(1e-3, 0.2),
                      rng.uniform(1e-3, 0.09)};
    const auto d = evaluate_circuit(spec, v);
    if (d.g > spec.c && d.r > 0) out.push_back(d);
  }
  return out;
}
}  // namespace

TEST(Circuit, ForceEquationFromItsParts) {
  // (T5.4) = (T5.1) with (T5.2) and (T5.3): F = i_w l_w B_g, l_w = 2 pi N_w (r + g/2),
  // i_w = l (g - c) J / N_w, for any N_w.
  const double r = 0.015, g = 0.005, l = 0.006, c = 0.002, J = 6e6, B = 1.1;
  for (double Nw : {1.0, 60.0, 123.4}) {
    const double iw = l * (g - c) * J / Nw, lw = 2 * pi * Nw * (r + g / 2);
    EXPECT_NEAR(lorentz_force(r, g, l, c, J, B), iw * lw * B, 1e-12 * iw * lw * B);
  }
}

TEST(Circuit, InverseModelSatisfiesEveryDefinition) {
  const auto spec = paper_spec();
  for (const auto& d : sample_designs(500, 42)) {
    const auto& v = d.var;
    // (T5.4): the force recomputed from r, g, l, J, B_g is the required one.
    EXPECT_NEAR(lorentz_force(d.r, d.g, v.l, spec.c, v.J, v.B_g), spec.F, 1e-9 * spec.F);
    // (T5.5): Ampere gives back the working field.
    EXPECT_NEAR(magnet_field_from_ampere(d.g, v.l_m, v.B_g), spec.H_m, 1e-9 * std::abs(spec.H_m));
    if (d.defined) {
      // (T5.6): Gauss gives back the working flux density.
      EXPECT_NEAR(magnet_flux_density_from_gauss(d.r, v.l, d.r_m, v.B_g), spec.B_m, 1e-9);
      // (T5.16) in closed form equals r_m^2 = 2 r l B_g / B_m.
      EXPECT_NEAR(magnet_radius_squared(spec, v), d.r_m * d.r_m, 1e-9 * d.r_m * d.r_m);
      // (T5.7)-(T5.10): R = rho L_w / A with L_w = 2 pi N (r + g/2), A = (g - c)(l + s)/N.
      const double Lw = 2 * pi * spec.N * (d.r + d.g / 2), A = (d.g - spec.c) * (v.l + spec.s) / spec.N;
      EXPECT_NEAR(d.R, spec.rho * Lw / A, 1e-12 * d.R);
      // (T5.11): N i_w = J (g - c)(l + s): the ampere-turns fill the coil window.
      EXPECT_NEAR(spec.N * d.i_w, v.J * (d.g - spec.c) * (v.l + spec.s), 1e-12 * spec.N * d.i_w);
      // (T5.12): V = i_w R; (T5.13): P = i_w V = i_w^2 R; (T5.17): P = rho J F (l + s)/(l B_g).
      EXPECT_NEAR(d.V, d.i_w * d.R, 1e-12 * d.V);
      EXPECT_NEAR(d.P, d.i_w * d.V, 1e-9 * d.P);
      EXPECT_NEAR(d.P, d.i_w * d.i_w * d.R, 1e-9 * d.P);
      EXPECT_NEAR(coil_power(spec.rho, v.J, d.r, d.g, spec.c, v.l, spec.s), d.P, 1e-9 * d.P);
      // Magnet flux = gap flux (no leakage).
      EXPECT_NEAR(d.Phi, v.B_g * 2 * pi * d.r * v.l, 1e-9 * d.Phi);
    }
  }
}

TEST(Circuit, PrintedEquations14And16DifferFromTheDerivation) {
  // docs/theory.md 5.3, items 3 and 4: the printed (14) has c where c B_g belongs (it agrees
  // only at B_g = 1 T); the printed (16) also lacks the factor l in its second term (agrees only
  // at B_g = 1 T and l = 1 m). Both are dimensionally inconsistent otherwise.
  const auto spec = paper_spec();
  DesignVariables v{1.0, 6e6, 0.012, 0.004};
  EXPECT_NEAR(core_radius_as_printed(spec, v), core_radius(spec, v), 1e-12);
  v.B_g = 1.4;
  EXPECT_GT(std::abs(core_radius_as_printed(spec, v) - core_radius(spec, v)), 1e-4);
  DesignVariables w{1.0, 6e6, 0.012, 1.0};
  EXPECT_NEAR(magnet_radius_squared_as_printed(spec, w), magnet_radius_squared(spec, w),
              1e-9 * std::abs(magnet_radius_squared(spec, w)));
  w.l = 0.004;
  EXPECT_GT(std::abs(magnet_radius_squared_as_printed(spec, w) - magnet_radius_squared(spec, w)),
            0.1 * std::abs(magnet_radius_squared(spec, w)));
}

TEST(Circuit, MaximumEnergyPointOfN42Line) {
  // data/ndfeb_n42.md: Br = 1.3 T, mu_r = 1.0833 -> Hcb = 955 kA/m, (-Hc/2, Br/2) =
  // (-477.5 kA/m, 0.65 T), the paper's g1, g2.
  const MagnetLine n42{1.3, 1.0833};
  EXPECT_NEAR(n42.Hc(), 955e3, 0.5e3);
  const auto wp = max_energy_point(n42);
  EXPECT_NEAR(wp.H_m, -477.5e3, 0.1e3);
  EXPECT_DOUBLE_EQ(wp.B_m, 0.65);
  // It is on the line and maximises -B H along it.
  EXPECT_NEAR(wp.B_m, n42.Br + mu0 * n42.mu_r * wp.H_m, 1e-12);
  auto energy = [&](double H) { return -(n42.Br + mu0 * n42.mu_r * H) * H; };
  EXPECT_GT(energy(wp.H_m), energy(wp.H_m * 1.01));
  EXPECT_GT(energy(wp.H_m), energy(wp.H_m * 0.99));
}

TEST(Circuit, ForwardModelRecoversTheInverseModel) {
  // A design evaluated at the line's maximum-energy point, rebuilt and solved forward with the
  // magnet on that line (T5.28), has the same B_g, H_m, B_m and F = 15 N.
  const MagnetLine n42{1.3, 1.0833};
  auto spec = paper_spec();
  const auto wp = max_energy_point(n42);
  spec.H_m = wp.H_m;
  spec.B_m = wp.B_m;
  for (const auto& d : sample_designs(200, 7, spec)) {
    if (!d.defined) continue;
    const auto fr = forward_circuit(spec, n42, {d.r, d.g, d.r_m, d.var.l_m, d.var.l, d.var.J});
    EXPECT_NEAR(fr.B_g, d.var.B_g, 1e-9 * d.var.B_g);
    EXPECT_NEAR(fr.H_m, spec.H_m, 1e-6 * std::abs(spec.H_m));
    EXPECT_NEAR(fr.B_m, spec.B_m, 1e-9);
    EXPECT_NEAR(fr.F, spec.F, 1e-8 * spec.F);
    EXPECT_NEAR(fr.P, d.P, 1e-9 * d.P);
    // The load line: B_m = -mu0 P_c H_m with the permeance coefficient.
    EXPECT_NEAR(fr.B_m, -mu0 * fr.permeance_coefficient * fr.H_m, 1e-9);
  }
}

TEST(Circuit, UndefinedDesignsAreInfeasible) {
  const auto spec = paper_spec();
  // g <= c: B_g large, l_m small -> g = 0.6 T*m/m * 2e-3 / 2 = 0.6 mm < c.
  auto d = evaluate_circuit(spec, {2.0, 6e6, 2e-3, 5e-3});
  EXPECT_FALSE(d.defined);
  EXPECT_GT(d.violation, 1.0);
  // r <= 0: large l J B_g product makes F/(2 pi l J (g-c) B_g) < g/2.
  d = evaluate_circuit(spec, {0.1, 6.5e6, 0.9, 0.09});
  EXPECT_LE(d.r, 0.0);
  EXPECT_FALSE(d.defined);
  EXPECT_GT(d.violation, 1.0);
  // Variables at Table 1's lower bound 0.
  EXPECT_FALSE(evaluate_circuit(spec, {0.0, 6e6, 0.06, 0.006}).defined);
  EXPECT_GE(evaluate_circuit(spec, {1.0, 0.0, 0.06, 0.006}).violation, 1e6);
}

TEST(Circuit, Table3IsInconsistentWithTheStatedWorkingPoint) {
  // docs/theory.md 5.3, item 6: with r = 15, g = 5, r_m = 15, J = 6, l_m = 60, l = 6 (mm, A/mm^2)
  //   (T5.4), F = 15 N:            B_g = 15 / (2 pi 0.0175 0.006 0.003 6e6) = 1.263 T
  //   (T5.5), H_m = -477.5 kA/m:   B_g = mu0 477.5e3 0.06 / 0.005          = 7.2005 T
  //   (T5.6), B_m = 0.65 T:        B_g = 0.65 0.015^2 / (2 0.015 0.006)    = 0.8125 T
  //   (T5.13):                     P = 2 pi rho J^2 (r + g/2)(g - c)(l + s) = 14.16 W
  //   (T5.28) on the N42 line:     B_g = 1.3 / (0.8 + 1.0833 / 12)          = 1.460 T, F = 17.34 N
  const auto t = check_table3(paper_spec(), MagnetLine{1.3, 1.0833}, CvcaBounds{});
  EXPECT_NEAR(t.B_g_from_force, 15.0 / (2 * pi * 0.0175 * 0.006 * 0.003 * 6e6), 1e-12);
  EXPECT_NEAR(t.B_g_from_force, 1.2631, 1e-4);
  EXPECT_NEAR(t.B_g_from_ampere, 4e-7 * pi * 477.5e3 * 0.06 / 0.005, 1e-12);
  EXPECT_NEAR(t.B_g_from_ampere, 7.2005, 1e-4);
  EXPECT_NEAR(t.B_g_from_gauss, 0.8125, 1e-12);
  EXPECT_NEAR(t.P, 14.1648, 1e-4);
  EXPECT_NEAR(t.forward.B_g, 1.3 / (0.8 + 1.0833 * 5.0 / 60.0), 1e-12);
  EXPECT_NEAR(t.forward.F, 17.340, 1e-3);
  EXPECT_NEAR(t.forward.H_m, -96.83e3, 0.01e3);
  EXPECT_NEAR(t.forward.B_m, 1.1682, 1e-4);
  EXPECT_NEAR(t.forward.permeance_coefficient, 9.6, 1e-12);
  // For F = 15 N at this geometry the magnet would have to work at H = -83.8 kA/m (5) and
  // B = 1.01 T (6); at the stated point l_m = 10.5 mm would do, and r_m <= r would need r >= 23.3 mm.
  EXPECT_NEAR(t.H_m_needed, -83.76e3, 0.01e3);
  EXPECT_NEAR(t.B_m_needed, 1.0105, 1e-4);
  EXPECT_NEAR(t.l_m_needed, 10.526e-3, 1e-6);
  EXPECT_NEAR(t.r_needed_for_rm_le_r, 23.319e-3, 1e-6);
  // The exact front at g = 5 mm has r = r_m = 18.2 mm (> 15 mm).
  EXPECT_NEAR(t.front_r_at_g, 18.2e-3, 0.05e-3);
}
