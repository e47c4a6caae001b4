// The CVCA optimisation problem against its exact Pareto front (T5.29), derived from the model
// independently of the optimiser: front points are feasible and tight, no design beats them,
// and NSGA-II approaches them.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/design/cvca_front.hpp>
#include <vca/design/cvca_problem.hpp>
#include <vca/design/hypervolume.hpp>
#include <vca/design/nsga2.hpp>
#include <vca/design/rng.hpp>

using namespace vca::design;

TEST(CvcaFront, PointsAreFeasibleAndTight) {
  const CircuitSpec spec;
  const CvcaBounds bounds;
  int active = 0, inactive = 0;
  for (double g_mm = 2.05; g_mm < 60; g_mm *= 1.07) {
    const auto fp = cvca_front_point(spec, bounds, g_mm * 1e-3);
    ASSERT_TRUE(fp) << g_mm;
    const auto d = evaluate_circuit(spec, fp->var);
    ASSERT_TRUE(d.defined);
    EXPECT_NEAR(d.g, fp->g, 1e-12 * fp->g);
    EXPECT_NEAR(d.r, fp->r, 1e-9 * fp->r);
    EXPECT_NEAR(d.r_m, d.r, 1e-9 * d.r);  // g7 active
    EXPECT_NEAR(fp->r_m, fp->r, 1e-9 * d.r);
    EXPECT_NEAR(d.F, spec.F, 1e-9 * spec.F);
    EXPECT_LE(d.violation, 1e-9);
    if (fp->power_active) {
      EXPECT_NEAR(d.P, spec.P_max, 1e-9 * spec.P_max);  // g6 active
      EXPECT_DOUBLE_EQ(d.var.B_g, bounds.B_g.hi);
      ++active;
    } else {
      EXPECT_NEAR(d.var.J, bounds.J.hi, 1e-9 * bounds.J.hi);  // J at its bound
      ++inactive;
    }
  }
  EXPECT_GT(active, 5);
  EXPECT_GT(inactive, 5);
}

TEST(CvcaFront, NoSampledDesignBeatsIt) {
  // (T5.29) claims: for every feasible design, r >= r*(g) and r_m >= r_m*(g) at its own gap g.
  // Test it on random designs and on random perturbations of front designs (the hard cases).
  const CircuitSpec spec;
  const CvcaBounds bounds;
  Rng rng(2024);
  int feasible = 0;
  auto check = [&](const DesignVariables& v) {
    const auto d = evaluate_circuit(spec, v);
    if (!d.defined || d.violation > 0) return;
    ++feasible;
    const auto fp = cvca_front_point(spec, bounds, d.g);
    ASSERT_TRUE(fp) << "g = " << d.g << " B_g " << v.B_g << " J " << v.J << " l_m " << v.l_m << " l " << v.l << " P " << d.P;
    EXPECT_GE(d.r, fp->r * (1 - 1e-9)) << "g = " << d.g;
    EXPECT_GE(d.r_m, fp->r_m * (1 - 1e-9)) << "g = " << d.g;
  };
  for (int i = 0; i < 200000; ++i)
    check({rng.uniform(0.0, 2.0), rng.uniform(0.0, 6.5e6), rng.uniform(0.0, 0.1), rng.uniform(0.0, 0.02)});
  for (int i = 0; i < 100000; ++i) {
    const auto fp = cvca_front_point(spec, bounds, rng.uniform(2.1e-3, 50e-3));
    ASSERT_TRUE(fp);
    auto v = fp->var;
    const double e = std::pow(10.0, rng.uniform(-6, -1));  // relative perturbations 1e-6 .. 0.1
    v.B_g = std::min(bounds.B_g.hi, v.B_g * (1 + e * rng.uniform(-1, 1)));
    v.J = std::min(bounds.J.hi, v.J * (1 + e * rng.uniform(-1, 1)));
    v.l_m *= 1 + e * rng.uniform(-1, 1);
    v.l *= 1 + e * rng.uniform(-1, 1);
    check(v);
  }
  EXPECT_GT(feasible, 20000);
}

TEST(CvcaProblem, NsgaApproachesTheExactFront) {
  // Population 200 (the paper's 1000 is measured in bench/), the paper's other settings. The
  // 3-objective front is a curve on the constraint r_m = r, approached slowly where the power
  // limit is active (docs/validation.md); 97 % of the exact front's HV after 300 generations.
  const CvcaProblem p(CircuitSpec{}, CvcaBounds{});
  Nsga2Options o;
  o.population = 200;
  o.max_generations = 300;
  o.function_tolerance = 0;
  o.hv_reference = {50e-3, 50e-3, 50e-3};
  o.threads = 1;
  const auto r = run_nsga2(p, o);
  const double exact = hypervolume(cvca_reference_front(p.spec(), p.bounds(), p.limits(), 20000), o.hv_reference);
  const double hv = r.hv_history.back();
  std::printf("[ CVCA ] HV %.6g / exact front %.6g = %.4f (pop 200, 300 generations)\n", hv, exact, hv / exact);
  EXPECT_GT(hv, 0.97 * exact);
  EXPECT_LT(hv, exact * (1 + 1e-4));
  // No optimiser point beats the exact front at its gap.
  for (std::size_t i : r.front) {
    const auto fp = cvca_front_point(p.spec(), p.bounds(), r.f[3 * i + 1]);
    ASSERT_TRUE(fp);
    EXPECT_GE(r.f[3 * i], fp->r * (1 - 1e-9));
    EXPECT_GE(r.f[3 * i + 2], fp->r_m * (1 - 1e-9));
  }
}

TEST(CvcaFront, ReferenceHypervolumeConvergesWithSampling) {
  // The sampled curve's HV rises to the exact value as O(1/n): 20000 samples are within 1e-4.
  const CircuitSpec spec;
  const CvcaBounds bounds;
  const ObjectiveLimits lim;
  const std::vector<double> ref = {lim.r, lim.g, lim.r_m};
  const double h1 = hypervolume(cvca_reference_front(spec, bounds, lim, 20000), ref);
  const double h2 = hypervolume(cvca_reference_front(spec, bounds, lim, 80000), ref);
  EXPECT_LE(h1, h2);
  EXPECT_LT((h2 - h1) / h2, 1e-4);
}
