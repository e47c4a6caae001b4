// Energy balance, end stops and the thermal model of the coupled simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <vca/common/csv.hpp>
#include <vca/common/error.hpp>
#include <vca/dynamics/simulate.hpp>
#include <vca/dynamics/thermal.hpp>

#include "helpers.hpp"

using namespace vca::dynamics;

namespace {
// Paper EMF: E I = R I^2 + F_A v + d(L I^2/2)/dt - L' v I^2/2 (the last term is W_rel).
// Energy-consistent EMF: the same without the W_rel term.
double electrical_residual(const EnergyAccount& e, bool paper) {
  return e.W_in - e.W_joule - e.W_act - e.dW_mag + (paper ? e.W_rel : 0.0);
}
double mechanical_residual(const EnergyAccount& e) {
  return e.W_act - e.dW_kin - e.dW_spring - e.W_damp - e.W_load - e.W_impact;
}
}  // namespace

// Energy-consistent EMF with k_B = K(x): E I = R I^2 + F_A v + d(L I^2/2)/dt holds exactly in the
// ODE, so the integrated balance closes to the integration error. With rtol = 1e-9 the quadratures
// and stored energies are each accurate to ~1e-9 relative; asserted 1e-7 of the input energy.
// Includes an upper-stop contact (reference beyond x_max) and a 2 N load force.
TEST(Energy, BalanceClosesWithEnergyConsistentEmf) {
  const ActuatorTables tab = test::synthetic_tables();
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.emf = EmfModel::EnergyConsistent;
  p.input.amplitude = 80e-3;  // pushes into the upper stop
  p.load.constant = 2.0;
  p.sim.duration = 0.6;
  p.sim.rtol = 1e-9;
  const SimResult r = simulate(p, tab);
  const EnergyAccount& e = r.energy;
  std::printf("  W_in %.6f J, Joule %.6f J, mech %.6f J, impact %.3e J; residuals %.3e / %.3e J\n",
              e.W_in, e.W_joule, e.W_act, e.W_impact, electrical_residual(e, false), mechanical_residual(e));
  ASSERT_GE(r.events.size(), 1u);
  EXPECT_GT(e.W_impact, 0.0);
  EXPECT_LT(std::abs(electrical_residual(e, false)), 1e-7 * e.W_in);
  EXPECT_LT(std::abs(mechanical_residual(e)), 1e-7 * e.W_in);
  // Thermal: C_T dT = int R I^2 - int q.
  EXPECT_NEAR(e.dW_heat, e.W_joule - e.W_conv, 1e-7 * e.W_joule);
}

// The paper's (22) as printed omits L'(x) v I from the EMF (and (24) the reluctance force): then
// the balance is short by exactly int L'(x) v I^2 / 2 (W_rel). Asserted: with W_rel the residual
// closes to 1e-7; without it, it does not (W_rel is > 1e-4 of the input).
TEST(Energy, PaperEmfMissesTheReluctanceTerm) {
  const ActuatorTables tab = test::synthetic_tables();
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.sim.duration = 0.6;
  p.sim.rtol = 1e-9;
  const SimResult r = simulate(p, tab);
  const EnergyAccount& e = r.energy;
  EXPECT_LT(std::abs(electrical_residual(e, true)), 1e-7 * e.W_in);
  EXPECT_GT(std::abs(electrical_residual(e, false)), 1e-4 * e.W_in);
}

// Upper stop: a 80 mm reference drives the mover into x_max = 65 mm. x never exceeds x_max on any
// accepted step (not even by round-off: the contact state is set exactly), the velocity is
// exactly 0 while at the stop, and the stop holds while the net force pushes into it.
// Then the reference drops to 30 mm: the mover leaves when the net force turns (release event
// with F_net within 1e-6 N of zero... on the away side) and settles near 30 mm.
TEST(EndStops, UpperStopHoldsAndReleases) {
  const ActuatorTables tab = test::synthetic_tables();
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.input.kind = SignalKind::Piecewise;
  p.input.t = {0.0, 0.6, 0.6001, 2.0};
  p.input.v = {80e-3, 80e-3, 30e-3, 30e-3};
  p.sim.duration = 1.5;
  double x_max_seen = -1;
  SimHooks hooks;
  hooks.on_step = [&](double, const State& y) { x_max_seen = std::max(x_max_seen, y[idx::x]); };
  const SimResult r = simulate(p, tab, hooks);
  EXPECT_LE(x_max_seen, p.mech.x_max);
  ASSERT_GE(r.events.size(), 2u);
  const auto hit = std::find_if(r.events.begin(), r.events.end(), [](const StopEvent& e) { return e.upper && e.contact; });
  const auto rel = std::find_if(r.events.begin(), r.events.end(), [](const StopEvent& e) { return e.upper && !e.contact; });
  ASSERT_NE(hit, r.events.end());
  ASSERT_NE(rel, r.events.end());
  EXPECT_GT(hit->v_before, 0.0);
  EXPECT_GT(rel->t, 0.6);
  EXPECT_LT(rel->F_net, 0.0);       // points away from the upper stop
  EXPECT_GT(rel->F_net, -1e-6);     // located at the zero crossing
  for (const auto& s : r.samples)
    if (s.stop == 1) {
      EXPECT_EQ(s.x, p.mech.x_max);
      EXPECT_EQ(s.v, 0.0);
      EXPECT_GE(s.F - p.mech.k_s * s.x - s.F_E, 0.0);  // the net force pushes into the stop
    }
  EXPECT_NEAR(r.samples.back().x, 30e-3, 6e-3);  // proportional loop: a few mm steady-state error
}

// Free fall onto the lower stop: from x0 = 30 mm with no command, the spring pulls the mover to
// x_min = 0. The contact time must be that of the damped oscillator m x'' + c x' + k_s x = 0,
// x(0) = x0, v(0) = 0 (closed form, root by bisection): agreement to 1e-9 s.
TEST(EndStops, ContactTimeMatchesClosedForm) {
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.ctrl.closed_loop = false;
  p.input.kind = SignalKind::Step;
  p.input.initial = p.input.amplitude = 0.0;
  p.x0 = 30e-3;
  p.thermal.enabled = false;
  p.amp.model = AmplifierModel::Ideal;  // I = 0 exactly (the circuit would pass a tiny back-EMF current)
  p.sim.duration = 0.5;
  p.sim.rtol = 1e-10;
  const ActuatorTables tab = test::synthetic_tables();
  const SimResult r = simulate(p, tab);
  ASSERT_GE(r.events.size(), 1u);
  const double w0 = std::sqrt(p.mech.k_s / p.mech.m), zeta = p.mech.c / (2 * std::sqrt(p.mech.k_s * p.mech.m));
  const double wd = w0 * std::sqrt(1 - zeta * zeta);
  auto x = [&](double t) {
    return p.x0 * std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta * w0 / wd * std::sin(wd * t));
  };
  double a = 0, b = M_PI / wd;  // x(0) > 0, x(pi/wd) < 0
  for (int i = 0; i < 200; ++i) (x(0.5 * (a + b)) > 0 ? a : b) = 0.5 * (a + b);
  std::printf("  contact at %.12f s (closed form %.12f s), v = %.6f m/s\n", r.events[0].t, a, r.events[0].v_before);
  EXPECT_FALSE(r.events[0].upper);
  EXPECT_NEAR(r.events[0].t, a, 1e-9);
  EXPECT_EQ(r.samples.back().x, 0.0);
  EXPECT_EQ(r.samples.back().stop, -1);
}

// Resting on the lower stop with the spring pulling down and no current: it stays there.
TEST(EndStops, RestingOnLowerStopStays) {
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.ctrl.closed_loop = false;
  p.input.kind = SignalKind::Step;
  p.input.initial = -0.2;  // pushes down: -0.34 A
  p.input.amplitude = 0.0;
  p.sim.duration = 0.2;
  const SimResult r = simulate(p, test::synthetic_tables());
  for (const auto& s : r.samples) {
    EXPECT_EQ(s.x, 0.0);
    EXPECT_EQ(s.stop, -1);
  }
}

TEST(Thermal, CompiledAirTableEqualsTheShippedCsv) {
  const auto csv = vca::common::read_csv(std::string(VCA_SOURCE_DIR) + "/cases/materials/air_properties.csv");
  const auto T = csv.values("T_K", "air"), nu = csv.values("nu_m2_s", "air"),
             k = csv.values("k_W_mK", "air"), al = csv.values("alpha_m2_s", "air"), Pr = csv.values("Pr", "air");
  ASSERT_EQ(T.size(), air_table().size());
  for (std::size_t i = 0; i < T.size(); ++i) {
    EXPECT_DOUBLE_EQ(air_table()[i].T_K, T[i]);
    EXPECT_DOUBLE_EQ(air_table()[i].nu_m2_s, nu[i]);
    EXPECT_DOUBLE_EQ(air_table()[i].k_W_mK, k[i]);
    EXPECT_DOUBLE_EQ(air_table()[i].alpha_m2_s, al[i]);
    EXPECT_DOUBLE_EQ(air_table()[i].Pr, Pr[i]);
  }
  EXPECT_THROW(air_properties(600.0), vca::common::SolverError);
}

// Churchill-Chu (31) computed separately (Python, double precision) at Ra = 1e4, Pr = 0.7:
//   (0.559/0.7)^(9/16) = 0.881153, [1.881153]^(8/27) = 1.205899, Ra^(1/6) = 4.641589,
//   Nu = (0.6 + 0.387 * 4.641589 / 1.205899)^2 = 4.366387.
// And the conduction limit Ra -> 0: Nu -> 0.36.
TEST(Thermal, ChurchillChuHandValues) {
  EXPECT_NEAR(churchill_chu_nusselt(1e4, 0.7), 4.366387, 2e-6);
  EXPECT_NEAR(churchill_chu_nusselt(0.0, 0.7), 0.36, 1e-15);
  // h = k Nu / D with the film properties: at T_c = 75 C, T_inf = 25 C, D = 38 mm, by hand
  // T_f = 323.15 K: k = 0.0280131, nu = 1.821889e-5, alpha = 2.59262e-5, Pr = 0.703759 (linear
  // between 300 and 350 K), beta = 1/323.15, Ra = 9.80665 * 50 * 0.038^3 / (T_f alpha nu)
  // = 1.762692e5, Nu = 9.024343, h = k Nu / D = 6.652627 W/(m^2 K).
  ThermalParams th;
  th.T_inf = 298.15;
  th.D = 38e-3;
  EXPECT_NEAR(convection_coefficient(th, 348.15), 6.652627, 2e-6);
}

// The memoised correlation (PrandtlFactor, SixthRoot: Taylor expansions with an O(e^3) < 1e-18
// remainder) against the direct formula, along a slowly heating coil (1e-7 K steps, as between
// integrator stages) with jumps (a new reference point): within 5e-15 relative. The direct
// formula itself carries a few ulp of rounding in pow, sqrt and cbrt (the Taylor value starts
// from a differently rounded reference), doubled by Nu = s^2: ~1.4e-15 is observed.
// The analytic (T - T_inf) dh/dT against a central difference of h (dT = 1e-3 K, O(dT^2)
// truncation on the kelvin scale of h: 1e-6 relative asserted, absolute 1e-9 near T = T_inf).
TEST(Thermal, MemoisedCorrelationAndAnalyticSlope) {
  ThermalParams th;
  th.T_inf = 298.15;
  th.D = 38e-3;
  ConvectionMemo memo;
  double worst = 0;
  for (double T0 : {298.15, 298.2, 305.0, 330.0, 373.15, 420.0})
    for (int i = 0; i < 2000; ++i) {
      const double T = T0 + 1e-7 * i;
      const double exact = convection_coefficient(th, T);
      if (exact > 0) worst = std::max(worst, std::abs(convection_coefficient(th, T, memo) / exact - 1));
    }
  EXPECT_LT(worst, 5e-15);
  for (double T : {298.15, 298.16, 300.0, 323.15, 348.15, 400.0, 450.0}) {
    double DT_dh = 0;
    const double h = convection_coefficient(th, T, DT_dh);
    EXPECT_EQ(h, convection_coefficient(th, T));
    const double dT = 1e-3;
    const double fd = (T - th.T_inf) *
                      (convection_coefficient(th, T + dT) - convection_coefficient(th, T - dT)) / (2 * dT);
    if (T - th.T_inf > 0.1)
      EXPECT_NEAR(DT_dh, fd, 1e-6 * std::abs(fd)) << T;
    else
      EXPECT_NEAR(DT_dh, T == th.T_inf ? 0.0 : fd, 1e-3 * h) << T;
  }
}

// A held coil: open loop, the ideal amplifier pushing the mover down onto the lower stop at
// x = x_min = 30 mm (so 30 mm of coil are exposed), constant R (alpha_R = 0). Then
// C_T dT/dt = P - q(T) is a scalar ODE; the simulation must agree with an independent RK4
// integration of it (1 s steps over 2000 s, error ~1e-8 K) to 1e-5 K, and head for the root of
// P = q(T).
TEST(Thermal, HeldCoilFollowsScalarHeatEquation) {
  DynamicsParams p = DynamicsParams::paper_defaults();
  p.ctrl.closed_loop = false;
  p.ctrl.Ts = 0.5;
  p.amp.model = AmplifierModel::Ideal;
  p.input.kind = SignalKind::Step;
  p.input.initial = -0.6;  // -1.02 A: 7.8 W into the coil, force into the lower stop
  p.input.amplitude = 0.0;
  p.mech.x_min = 30e-3;
  p.x0 = 30e-3;
  p.thermal.alpha_R = 0.0;
  p.sim.duration = 2000;
  p.sim.output_every = 200;
  const SimResult r = simulate(p, test::synthetic_tables());
  const double P = p.thermal.R0 * 1.02 * 1.02;
  auto f = [&](double T) { return (P - convective_heat(p.thermal, T, 30e-3)) / p.thermal.C_T; };
  double T = p.T0;
  std::size_t next = 0;
  for (int k = 0; k <= 2000; ++k) {
    while (next < r.samples.size() && std::abs(r.samples[next].t - k) < 1e-9) {
      EXPECT_NEAR(r.samples[next].T, T, 1e-5) << "t = " << k;
      ++next;
    }
    const double h = 1.0, k1 = f(T), k2 = f(T + 0.5 * h * k1), k3 = f(T + 0.5 * h * k2), k4 = f(T + h * k3);
    T += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_EQ(next, r.samples.size());
  std::printf("  T(2000 s) = %.4f C\n", r.samples.back().T - 273.15);
  EXPECT_GT(r.samples.back().T - p.T0, 50.0);
}
