// Servo amplifier: the time-domain circuit linearises to the paper's (18); DC gain and bandwidth
// of the chosen component values; continuity at the op-amp rails.
#include <gtest/gtest.h>

#include <complex>

#include <Eigen/Dense>

#include <vca/dynamics/amplifier.hpp>
#include <vca/dynamics/model.hpp>

#include "helpers.hpp"

using namespace vca::dynamics;

TEST(Amplifier, DcGainIsExactly1p7AmperePerVolt) {
  const AmplifierParams a;
  EXPECT_NEAR(a.dc_gain(), 1.7, 1e-12);
  // (18) at s -> 0 agrees (Z2 -> infinity removes R and L from the DC gain).
  EXPECT_NEAR(std::abs(amplifier_transfer(a, {0.0, 1e-6}, 7.5, 10e-3)), 1.7, 1e-9);
}

// The requirement: bandwidth above 10 kHz over the L(x) range (design range 1-50 mH) with
// the 1 ohm sense resistor, also with a hot coil (R = 1.5 R0).
TEST(Amplifier, BandwidthAbove10kHzOverInductanceRange) {
  const AmplifierParams a;
  for (double L : {1e-3, 5e-3, 10e-3, 20e-3, 50e-3})
    for (double R : {7.5, 11.25}) {
      const double bw = amplifier_bandwidth_Hz(a, R, L);
      EXPECT_GT(bw, 10e3) << "L = " << L << " H, R = " << R;
      EXPECT_LT(bw, 1e6);
    }
}

// Linearisation of the time-domain model (states V1, v_C7, I with x, v, T frozen: mover on a
// stop, thermal off) gives H(s) = e_I^T (sI - A)^-1 b; it must equal (18) evaluated directly.
// Agreement to 1e-9 relative: both are exact linear algebra on the same component values.
TEST(Amplifier, TimeDomainCircuitLinearisesToEquation18) {
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.thermal.enabled = false;
  for (double L : {2e-3, 10e-3, 40e-3}) {
    const ActuatorTables tab = ActuatorTables::constant(5.0, L, 0.0, 0.065);
    ActuatorModel m(p, tab);
    m.set_mode(StopMode::AtMin);
    State y = m.initial_state(), f0, f1, ft;
    Eigen::Matrix<double, kStates, kStates> J;
    m.set_command(0.0);
    m.rhs(0, y, f0);
    m.jacobian(0, y, f0, J, ft);
    m.set_command(1.0);
    m.rhs(0, y, f1);
    const Eigen::Matrix3d A = J.topLeftCorner<3, 3>();
    const Eigen::Vector3d b = (f1 - f0).head<3>();  // linear in V: exact
    for (double f : {10.0, 1e3, 1e4, 5e4, 2e5}) {
      const std::complex<double> s(0.0, 2 * M_PI * f);
      const Eigen::Matrix3cd M = s * Eigen::Matrix3cd::Identity() - A.cast<std::complex<double>>();
      const Eigen::Vector3cd xs = M.partialPivLu().solve(b.cast<std::complex<double>>());
      const std::complex<double> H18 = amplifier_transfer(p.amp, s, p.thermal.R0, L);
      EXPECT_LT(std::abs(xs[2] - H18), 1e-9 * std::abs(H18)) << "L = " << L << ", f = " << f;
    }
  }
}

// At the stage 2 rail the saturated solution (node off virtual ground) meets the linear one.
TEST(Amplifier, RailSaturationIsContinuous) {
  const AmplifierParams a;
  // Find vC7 such that the linear-mode V2 equals the rail for V1 = -0.3, I = 0.1.
  const double V1 = -0.3, I = 0.1;
  AmplifierParams wide = a;
  wide.opamp_rail = wide.power_rail = 1e9;  // the unclamped linear-mode V2
  const AmplifierNodes lin = solve_amplifier(wide, V1, 0.0, I);
  const double vC7 = a.opamp_rail - lin.V2;
  const AmplifierNodes below = solve_amplifier(a, V1, vC7 - 1e-9, I);
  const AmplifierNodes above = solve_amplifier(a, V1, vC7 + 1e-9, I);
  EXPECT_FALSE(below.stage2_saturated);
  EXPECT_TRUE(above.stage2_saturated);
  EXPECT_NEAR(below.V_A, above.V_A, 1e-9);
  EXPECT_NEAR(below.i_f, above.i_f, 1e-12);
  EXPECT_NEAR(below.V2, above.V2, 1e-8);
  EXPECT_DOUBLE_EQ(above.V_o, a.power_rail);  // G * 13.5 V > 27 V
  EXPECT_TRUE(above.power_saturated);
}
