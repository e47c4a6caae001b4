// Closed loop against an independent discrete-time reference: the paper's G(s) (17) discretised
// exactly with a zero-order hold (matrix exponential), in feedback with the difference equation of
// C(z) and the +-1.1 V saturation. Also: tolerance convergence of the full model, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <unsupported/Eigen/MatrixFunctions>

#include <vca/dynamics/simulate.hpp>

#include "helpers.hpp"

using namespace vca::dynamics;

namespace {

// x_{k+1} = Phi x_k + Gamma u_k for G(s) = b/(s^2 + a1 s + a0) in mm/V, state (y, y') in mm,
// mm/s. Phi, Gamma from exp([[A, B], [0, 0]] Ts) (Van Loan). Controller exactly as the paper:
// u_k = p u_{k-1} + K (e_k - z e_{k-1}), V_k = sat(u_k), e in mm.
std::vector<double> reference_response(double step_mm, int n, double Ts = 1e-3) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0, 1) = 1.0;
  M(1, 0) = -test::kG_a0;
  M(1, 1) = -test::kG_a1;
  M(1, 2) = test::kG_num_mm;
  const Eigen::Matrix3d E = (M * Ts).exp();
  const Eigen::Matrix2d Phi = E.topLeftCorner<2, 2>();
  const Eigen::Vector2d Gam = E.block<2, 1>(0, 2);
  Eigen::Vector2d z(0, 0);
  double u_prev = 0, e_prev = 0;
  std::vector<double> y;
  for (int k = 0; k <= n; ++k) {
    y.push_back(z[0]);
    const double e = step_mm - z[0];
    const double u = 0.4212 * u_prev + 2.5372 * (e - 0.9882 * e_prev);
    u_prev = u, e_prev = e;
    const double V = std::clamp(u, -1.1, 1.1);
    z = Phi * z + Gam * V;
  }
  return y;
}

double max_deviation_mm(const SimResult& r, const std::vector<double>& ref) {
  double d = 0;
  for (std::size_t k = 0; k < r.samples.size() && k < ref.size(); ++k)
    d = std::max(d, std::abs(r.samples[k].x * 1e3 - ref[k]));
  return d;
}

SimResult run_gs_matched(double step_mm, AmplifierModel amp, double duration, double rtol,
                         double rail = 0) {
  DynamicsParams p = test::gs_matched_params();
  if (rail > 0) p.amp.opamp_rail = p.amp.power_rail = rail;
  p.amp.model = amp;
  p.input.amplitude = step_mm * 1e-3;
  p.sim.duration = duration;
  p.sim.rtol = rtol;
  static const ActuatorTables tab = ActuatorTables::constant(test::gs_matched_K(p), 10e-3, -1.0, 1.0);
  if (amp == AmplifierModel::Circuit) p.mech.k_B = 0.0;  // no back-EMF: G(s) has none
  return simulate(p, tab);
}

}  // namespace

// Linear regime (0.2 mm step: |u| <= 0.51 V, no saturation) and the paper's 50 mm step (the
// command saturates at 1.1 V for the first ~25 ms). With the ideal 1.7 A/V amplifier the model
// IS G(s) under ZOH, so the only difference is the integrator's: rtol = 1e-10 on a 1 ms interval
// gives ~1e-10 relative; asserted 1e-8 of the step height.
TEST(ClosedLoop, IdealAmplifierMatchesDiscreteReference) {
  for (double step : {0.2, 50.0}) {
    const SimResult r = run_gs_matched(step, AmplifierModel::Ideal, 1.0, 1e-10);
    const auto ref = reference_response(step, 1000);
    const double d = max_deviation_mm(r, ref);
    std::printf("  step %5.1f mm: max |x - x_ref| = %.3e mm, final %.6f mm (ref %.6f)\n", step, d,
                r.samples.back().x * 1e3, ref.back());
    EXPECT_LT(d, 1e-8 * step);
  }
}

// The linearised circuit (op-amp rails out of reach): the current loop (bandwidth ~45 kHz at
// 10 mH) makes the current lag each 1 ms ZOH jump by tau ~ 1/(2 pi 45 kHz) = 3.5 us, so each
// sample's force impulse is short by at most ~tau/Ts = 0.35 % of its change; that 0.35 % of the
// step height is the bound; measured 0.03 %: asserted 0.1 %.
TEST(ClosedLoop, LinearisedCircuitMatchesWithinItsLag) {
  for (double step : {0.2, 50.0}) {
    const SimResult r = run_gs_matched(step, AmplifierModel::Circuit, 1.0, 1e-8, 1e6);
    const auto ref = reference_response(step, 1000);
    const double d = max_deviation_mm(r, ref);
    std::printf("  circuit, step %5.1f mm: max |x - x_ref| = %.3e mm (%.3f %% of the step)\n", step,
                d, 100 * d / step);
    EXPECT_LT(d, 1e-3 * step);
  }
}

// With the real rails (27 V at the power stage) a 0.86 A jump in a 10 mH coil slews at
// (27 V - R I)/L ~ 2 A/ms, a third of a sample: the response is slower than G(s) predicts by a
// few per cent of a small step. This is physics the transfer function leaves out; the test pins
// that the rails are active (deviation > 1 %) and bounded (< 10 %).
TEST(ClosedLoop, PowerRailSlewingSlowsSmallSteps) {
  const SimResult r = run_gs_matched(0.2, AmplifierModel::Circuit, 1.0, 1e-8);
  const double d = max_deviation_mm(r, reference_response(0.2, 1000));
  std::printf("  27 V rail, step 0.2 mm: max |x - x_ref| = %.3e mm (%.2f %%), peak V_o %.2f V\n", d,
              100 * d / 0.2, r.peak_amplifier_voltage);
  EXPECT_GT(d, 0.01 * 0.2);
  EXPECT_LT(d, 0.10 * 0.2);
  EXPECT_NEAR(r.peak_amplifier_voltage, 27.0, 1e-9);
}

// Tolerance convergence of the full nonlinear model (circuit amplifier, K(x), L(x), thermal, the
// paper's 50 mm step, 0.3 s): the error against an rtol = 1e-11 run falls with rtol. Asserted:
// each error below 20 x rtol x (stroke, 1 A scale), and a 1000-fold tighter tolerance gives at
// least a 100-fold smaller error.
TEST(ClosedLoop, ToleranceConvergence) {
  const ActuatorTables tab = test::synthetic_tables();
  auto run = [&](double rtol) {
    DynamicsParams p = DynamicsParams::paper_defaults();
    p.sim.duration = 0.3;
    p.sim.rtol = rtol;
    return simulate(p, tab);
  };
  const SimResult ref = run(1e-11);
  std::vector<double> ex, eI;
  for (double rtol : {1e-4, 1e-5, 1e-6, 1e-7}) {
    const SimResult r = run(rtol);
    double dx = 0, dI = 0;
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      dx = std::max(dx, std::abs(r.samples[k].x - ref.samples[k].x));
      dI = std::max(dI, std::abs(r.samples[k].I - ref.samples[k].I));
    }
    std::printf("  rtol %.0e: max |dx| = %.3e m, max |dI| = %.3e A, steps %ld (+%ld rejected)\n", rtol,
                dx, dI, r.stats.steps, r.stats.rejected);
    EXPECT_LT(dx, 20 * rtol * 0.065);
    EXPECT_LT(dI, 20 * rtol * 1.0);
    ex.push_back(dx), eI.push_back(dI);
  }
  EXPECT_GT(ex.front() / ex.back(), 100.0);
  EXPECT_GT(eI.front() / eI.back(), 100.0);
}

// Seeded sensor noise and quantisation: the same seed gives the same run bit for bit, another
// seed a different one.
TEST(ClosedLoop, NoiseIsDeterministic) {
  const ActuatorTables tab = test::synthetic_tables();
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.sim.duration = 0.2;
  p.ctrl.noise_sigma = 0.05e-3;
  p.ctrl.adc_bits = 12;
  p.ctrl.dac_bits = 12;
  const SimResult a = simulate(p, tab), b = simulate(p, tab);
  p.ctrl.seed = 2;
  const SimResult c = simulate(p, tab);
  bool same = true, differs = false;
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    same = same && a.samples[k].x == b.samples[k].x && a.samples[k].V_cmd == b.samples[k].V_cmd;
    differs = differs || a.samples[k].V_cmd != c.samples[k].V_cmd;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  // ADC: the measured position is a multiple of 100 mm / 4095.
  const double lsb = 0.1 / 4095;
  for (const auto& s : a.samples) EXPECT_NEAR(std::remainder(s.x_meas, lsb), 0.0, 1e-12);
}
