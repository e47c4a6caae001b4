// Identification of G(s) (17) from synthetic chirp data with known parameters and noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <vca/dynamics/controller.hpp>
#include <vca/dynamics/identify.hpp>
#include <vca/dynamics/signal.hpp>
#include <vca/dynamics/simulate.hpp>

#include "helpers.hpp"

using namespace vca::dynamics;

namespace {
Signal chirp_command() {
  Signal s;
  s.kind = SignalKind::Chirp;
  s.offset = 0.15;  // V: x around 27 mm (G(0) = 181.5 mm/V)
  s.amplitude = 0.05;
  s.f0 = 0.2;
  s.f1 = 15.0;
  s.t_chirp = 8.0;
  return s;
}
}  // namespace

// Data from the exact ZOH discretisation of the paper's G(s) plus white noise sigma = 0.02 mm
// (the 12-bit ADC's LSB over 100 mm is 0.024 mm). The least-squares estimate is unbiased with the
// Gauss-Newton standard errors: asserted |error| < 4 standard errors for each parameter (a 4-sigma
// test fails by chance with probability 6e-5), and the standard errors themselves below 0.5 %.
TEST(Identify, RecoversPaperTransferFunctionFromNoisyChirp) {
  const double Ts = 1e-3;
  const Signal cmd = chirp_command();
  IdentData d;
  for (int k = 0; k < 8000; ++k) {
    d.t.push_back(k * Ts);
    d.V.push_back(cmd(k * Ts));
  }
  d.x = simulate_second_order(test::kG_num_mm, test::kG_a1, test::kG_a0, 0.0, d.V, Ts);
  GaussianNoise noise(42);
  for (double& x : d.x) x += 0.02 * noise.next();
  const IdentResult r = identify_second_order(d);
  std::printf("  K %.2f +- %.2f (18726.56), a1 %.4f +- %.4f (18.3664), a0 %.4f +- %.4f (103.1781), "
              "rms %.4f mm, fit %.2f %%, %d evaluations\n",
              r.K, r.se_K, r.a1, r.se_a1, r.a0, r.se_a0, r.rms_residual, r.fit_percent, r.evaluations);
  EXPECT_LT(std::abs(r.K - test::kG_num_mm), 4 * r.se_K);
  EXPECT_LT(std::abs(r.a1 - test::kG_a1), 4 * r.se_a1);
  EXPECT_LT(std::abs(r.a0 - test::kG_a0), 4 * r.se_a0);
  EXPECT_LT(r.se_K / r.K, 5e-3);
  EXPECT_LT(r.se_a1 / r.a1, 5e-3);
  EXPECT_LT(r.se_a0 / r.a0, 5e-3);
  EXPECT_NEAR(r.rms_residual, 0.02, 0.002);  // the noise level: nothing systematic left
}

// Data from the full time-domain model (amplifier circuit with rails out of reach, constant K, L,
// no back-EMF, thermal off) in open loop with the same chirp: the fit recovers the plant within
// 0.5 % (the amplifier's 3.5 us lag shifts the phase by < 0.02 degrees at 15 Hz).
TEST(Identify, RecoversPlantFromTimeDomainModel) {
  DynamicsParams p = test::gs_matched_params();
  p.amp.model = AmplifierModel::Circuit;
  p.amp.opamp_rail = p.amp.power_rail = 1e6;
  p.mech.k_B = 0.0;
  p.ctrl.closed_loop = false;
  p.input = chirp_command();
  p.sim.duration = 8.0;
  p.sim.rtol = 1e-7;
  const ActuatorTables tab = ActuatorTables::constant(test::gs_matched_K(p), 10e-3, -1.0, 1.0);
  const SimResult sim = simulate(p, tab);
  IdentData d;
  for (std::size_t k = 0; k + 1 < sim.samples.size(); ++k) {
    d.t.push_back(sim.samples[k].t);
    d.V.push_back(sim.samples[k].V_cmd);
    d.x.push_back(sim.samples[k].x * 1e3);
  }
  const IdentResult r = identify_second_order(d);
  std::printf("  from the model: K %.2f, a1 %.4f, a0 %.4f, rms %.2e mm\n", r.K, r.a1, r.a0, r.rms_residual);
  EXPECT_NEAR(r.K / test::kG_num_mm, 1.0, 5e-3);
  EXPECT_NEAR(r.a1 / test::kG_a1, 1.0, 5e-3);
  EXPECT_NEAR(r.a0 / test::kG_a0, 1.0, 5e-3);
}
