// From a Pareto design to a buildable [cvca]: stator sizing (T5.30) checked by recomputing the
// flux densities, the family rule (T5.32) keeps the objectives, selection rules (T5.31) on a
// front with a known knee, manufacturing rounding (T5.33) checked by the forward circuit.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/common/constants.hpp>
#include <vca/design/candidate.hpp>
#include <vca/design/cvca_front.hpp>

using namespace vca::design;
using vca::common::constants::pi;

namespace {
DesignSettings settings() {
  DesignSettings s;  // paper defaults, N42 line, working point at its maximum-energy point
  const auto wp = max_energy_point(s.line);
  s.spec.H_m = wp.H_m;
  s.spec.B_m = wp.B_m;
  s.B_limit = 1.5;
  return s;
}
}  // namespace

TEST(StatorSizing, FluxDensitiesEqualTheLimit) {
  const auto s = settings();
  const CircuitGeometry geo{15e-3, 5e-3, 15e-3, 60e-3, 6e-3, 6e6};
  const double Phi = stator_flux(s, geo.r_m, 0.65);
  EXPECT_DOUBLE_EQ(Phi, 1.3 * pi * 15e-3 * 15e-3);  // remanence flux
  const auto st = size_stator(s, geo, Phi, false);
  // Plate: Phi through the cylinder 2 pi r x1; shell: Phi through pi (R_A^2 - (r+g)^2).
  EXPECT_NEAR(Phi / (2 * pi * geo.r * st.x1), s.B_limit, 1e-12);
  EXPECT_NEAR(Phi / (pi * (st.R_A * st.R_A - (geo.r + geo.g) * (geo.r + geo.g))), s.B_limit, 1e-9);
  EXPECT_DOUBLE_EQ(st.x3, std::max(st.x1, s.spec.s - geo.l_m));
  EXPECT_NEAR(st.B_core, 1.3, 1e-12);  // r_m = r: the core carries B_r
  // Table 3 numbers (docs/theory.md 5.6): x1 = 6.50 mm, x2 = 4.39 mm, x3 = 6.50 mm.
  EXPECT_NEAR(st.x1, 6.5e-3, 1e-6);
  EXPECT_NEAR(st.x2, 4.393e-3, 1e-6);
  // Rounded up to whole mm for manufacture, never down.
  const auto up = size_stator(s, geo, Phi, true);
  EXPECT_DOUBLE_EQ(up.x1, 7e-3);
  EXPECT_DOUBLE_EQ(up.x2, 5e-3);
  EXPECT_DOUBLE_EQ(up.x3, 7e-3);
  EXPECT_DOUBLE_EQ(up.L_A, up.x1 + up.x3 + geo.l_m + geo.l);
}

TEST(FamilyRule, KeepsObjectivesAndMovesOnlyBg) {
  auto s = settings();
  const DesignVariables v{1.0, 6.5e6, 11.25e-3, 4e-3};  // g = 6.75 mm, P = 28 W
  const auto d0 = evaluate_circuit(s.spec, v);
  ASSERT_TRUE(d0.defined);
  ASSERT_LE(d0.violation, 0.0);
  for (FamilyRule rule : {FamilyRule::MinPower, FamilyRule::MinMagnet}) {
    s.family = rule;
    const auto w = apply_family_rule(s, v);
    const auto d = evaluate_circuit(s.spec, w);
    EXPECT_NEAR(d.r, d0.r, 1e-12 * d0.r);
    EXPECT_NEAR(d.g, d0.g, 1e-12 * d0.g);
    EXPECT_NEAR(d.r_m, d0.r_m, 1e-12 * d0.r_m);
    EXPECT_DOUBLE_EQ(w.J, v.J);
    EXPECT_NEAR(w.l * w.B_g, v.l * v.B_g, 1e-15);
    EXPECT_LE(d.P, s.spec.P_max * (1 + 1e-12));
    if (rule == FamilyRule::MinPower) {
      EXPECT_DOUBLE_EQ(w.B_g, s.B_limit);  // capped at the iron limit
      EXPECT_LT(d.P, d0.P);
    } else {
      EXPECT_NEAR(d.P, s.spec.P_max, 1e-9 * s.spec.P_max);  // shortest magnet: P at its limit
      EXPECT_LT(w.l_m, v.l_m);
    }
  }
  s.family = FamilyRule::None;
  EXPECT_DOUBLE_EQ(apply_family_rule(s, v).B_g, v.B_g);
}

TEST(Selection, KneeCompromiseNearestOnAKnownFront) {
  // Front r = r_m = 1/g-like in mm: points (r, g, r) with r = 100/g on g in [2, 50]: the knee
  // (min of 2 rhat + ghat) follows from d/dg: with rhat = (100/g - 2)/(50 - 2) and
  // ghat = (g - 2)/48, 2 rhat + ghat is minimal at g = sqrt(200) = 14.1.
  auto s = settings();
  std::vector<double> f;
  for (double g = 2; g <= 50.0001; g += 0.01) f.insert(f.end(), {100 / g * 1e-3, g * 1e-3, 100 / g * 1e-3});
  s.selection = SelectionRule::Knee;
  EXPECT_NEAR(f[3 * select_index(s, f) + 1], std::sqrt(200.0) * 1e-3, 0.02e-3);
  // Compromise: min (rhat^2 + ghat^2 + rhat^2): 2 rhat rhat' + ghat ghat' = 0, solved numerically.
  s.selection = SelectionRule::Compromise;
  double best = 1e9, g_best = 0;
  for (double g = 2; g <= 50.0001; g += 0.01) {
    const double rh = (100 / g - 2) / 48, gh = (g - 2) / 48;
    if (2 * rh * rh + gh * gh < best) best = 2 * rh * rh + gh * gh, g_best = g;
  }
  EXPECT_NEAR(f[3 * select_index(s, f) + 1], g_best * 1e-3, 0.011e-3);
  s.selection = SelectionRule::Nearest;
  s.select_near = {20e-3, 5e-3, 20e-3};
  EXPECT_NEAR(f[3 * select_index(s, f) + 1], 5e-3, 0.011e-3);
}

TEST(Rounding, ForwardCircuitGivesTheForce) {
  const auto s = settings();
  const auto fp = cvca_front_point(s.spec, s.bounds, 5.3e-3);
  ASSERT_TRUE(fp);
  const auto d = evaluate_circuit(s.spec, fp->var);
  const auto rd = round_design(s, d);
  for (double x : {rd.geo.r, rd.geo.g, rd.geo.r_m, rd.geo.l, rd.geo.l_m})
    EXPECT_NEAR(x / 1e-3, std::round(x / 1e-3), 1e-9);
  EXPECT_LE(rd.geo.r_m, rd.geo.r);
  EXPECT_GT(rd.geo.g, s.spec.c);
  // J_required is rounded up to 0.1 A/mm^2, so F >= 15 N and within one step of it.
  EXPECT_GE(rd.at_required_J.F, s.spec.F * (1 - 1e-12));
  EXPECT_LT(rd.at_required_J.F, s.spec.F * (rd.J_required / (rd.J_required - 0.1e6)));
  EXPECT_NEAR(rd.at_required_J.F, lorentz_force(rd.geo.r, rd.geo.g, rd.geo.l, s.spec.c, rd.J_required, rd.at_required_J.B_g), 1e-12);
  // Without rounding the forward circuit returns the design itself (F = 15 N at the design J).
  auto s2 = s;
  s2.round_to_mm = false;
  const auto ex = round_design(s2, d);
  EXPECT_NEAR(ex.at_design_J.F, s.spec.F, 1e-8);
  EXPECT_NEAR(ex.J_required, d.var.J, 1e-6 * d.var.J);
}

TEST(CvcaConversion, ProducesAValidGeometry) {
  const auto s = settings();
  for (double g_mm : {2.5, 5.0, 11.0, 30.0}) {
    const auto fp = cvca_front_point(s.spec, s.bounds, g_mm * 1e-3);
    ASSERT_TRUE(fp);
    const auto d = evaluate_circuit(s.spec, fp->var);
    const auto geo = geometry_of(d);
    const auto st = size_stator(s, geo, stator_flux(s, d.r_m, s.spec.B_m), false);
    const auto p = to_cvca_params(s, geo, st);
    EXPECT_NO_THROW(p.validate("test")) << g_mm;
    EXPECT_DOUBLE_EQ(p.current(), d.i_w);  // (T5.11) = CvcaParams' J (g - c)(l + s) / N
    EXPECT_DOUBLE_EQ(p.N, s.spec.N);
    EXPECT_DOUBLE_EQ(p.R_A(), st.R_A);
    EXPECT_DOUBLE_EQ(p.L_A(), st.L_A);
  }
}
