// The coupled model's analytic Jacobian against finite differences, in every mode.
#include <gtest/gtest.h>

#include <random>

#include <vca/dynamics/model.hpp>

#include "helpers.hpp"

using namespace vca::dynamics;

namespace {
void compare(const ActuatorModel& m, const State& y) {
  State f0, ft1, ft2;
  m.rhs(0.1, y, f0);
  Eigen::Matrix<double, kStates, kStates> Ja, Jf;
  m.jacobian(0.1, y, f0, Ja, ft1);
  m.jacobian_fd(0.1, y, f0, Jf, ft2);
  // Forward differences with increment sqrt(eps)*scale are accurate to ~1e-7 of the column's
  // magnitude (truncation ~ h |f''|, round-off ~ eps |f| / h): compare per column.
  for (int j = 0; j < kDynamicStates; ++j) {
    const double colmax = std::max(Ja.col(j).cwiseAbs().maxCoeff(), 1e-300);
    for (int i = 0; i < kStates; ++i)
      EXPECT_NEAR(Ja(i, j), Jf(i, j), 2e-5 * colmax + 1e-9) << "row " << i << " col " << j;
  }
}
}  // namespace

TEST(Model, AnalyticJacobianMatchesFiniteDifferences) {
  const ActuatorTables tab = test::synthetic_tables();
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const EmfModel emf : {EmfModel::Paper, EmfModel::EnergyConsistent})
    for (const AmplifierModel am : {AmplifierModel::Circuit, AmplifierModel::Ideal})
      for (const bool constant_kB : {false, true})
        for (const StopMode mode : {StopMode::Free, StopMode::AtMax}) {
          DynamicsParams p = DynamicsParams::paper_defaults();
          p.emf = emf;
          p.amp.model = am;
          if (constant_kB) p.mech.k_B = 3.0;
          ActuatorModel m(p, tab);
          m.set_mode(mode);
          for (int trial = 0; trial < 5; ++trial) {
            State y = m.initial_state();
            y[idx::V1] = 1.5 * u(gen);
            y[idx::vC7] = 0.5 * u(gen);
            y[idx::I] = 1.5 * u(gen);
            y[idx::x] = 0.0325 + 0.03 * u(gen);
            y[idx::v] = 0.4 * u(gen);
            y[idx::T] = 310 + 20 * u(gen);
            m.set_command(u(gen));
            compare(m, y);
          }
        }
}

TEST(Model, AnalyticJacobianWithSaturatedStage2) {
  const ActuatorTables tab = test::synthetic_tables();
  DynamicsParams p = DynamicsParams::paper_defaults();
  ActuatorModel m(p, tab);
  State y = m.initial_state();
  y[idx::V1] = -1.8;
  y[idx::vC7] = 12.0;  // V2 far beyond the 13.5 V rail
  y[idx::I] = 0.2;
  y[idx::x] = 0.02;
  y[idx::v] = 0.1;
  y[idx::T] = 320.0;  // away from T_inf: there dq/dT's finite difference is poor (Ra^(1/6))
  ASSERT_TRUE(solve_amplifier(p.amp, y[idx::V1], y[idx::vC7], y[idx::I]).stage2_saturated);
  m.set_command(1.1);
  compare(m, y);
}
