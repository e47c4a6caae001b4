// Front polishing (T5.39) against the exact fronts: on the CVCA problem at the paper's settings
// the polished front holds >= 99.9 % of the exact front's hypervolume (NSGA-II alone: 98.3-99.5 %),
// every point is feasible and on the exact front to the solver's tolerance; on ZDT1 (2
// objectives, a convex curve) the same; the result is the same bit for bit for 1 and 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vca/design/cvca_front.hpp>
#include <vca/design/cvca_problem.hpp>
#include <vca/design/front_polish.hpp>
#include <vca/design/hypervolume.hpp>
#include <vca/design/nsga2.hpp>
#include <vca/design/settings.hpp>
#include <vca/design/test_problems.hpp>

using namespace vca::design;

namespace {

// The paper's NSGA-II settings (Table 2, cases/paper_cvca.toml [design]) on the default problem.
Nsga2Options paper_options(std::uint64_t seed) {
  Nsga2Options o;  // population 1000, function tolerance 1e-5
  o.crossover_fraction = 0.75;
  o.hv_reference = {50e-3, 50e-3, 50e-3};
  o.seed = seed;
  o.threads = 1;
  return o;
}

// The paper case's problem: DesignSettings' defaults with the working point at the magnet line's
// maximum-energy point, as cases/paper_cvca.toml (and test_optimize).
const CvcaProblem& cvca() {
  static const CvcaProblem p = [] {
    DesignSettings s;
    const auto wp = max_energy_point(s.line);
    s.spec.H_m = wp.H_m;
    s.spec.B_m = wp.B_m;
    return CvcaProblem(s.spec, s.bounds, s.limits);
  }();
  return p;
}

double cvca_exact_hv() {
  // 20 000 samples: the sampled HV is within ~1e-5 of the exact one (CvcaFront test).
  static const double hv = hypervolume(cvca_reference_front(cvca().spec(), cvca().bounds(), cvca().limits(), 20000),
                                       {50e-3, 50e-3, 50e-3});
  return hv;
}

}  // namespace

class PolishCvca : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(PolishCvca, ReachesTheExactFront) {
  const auto o = paper_options(GetParam());
  const auto nsga = run_nsga2(cvca(), o);
  FrontPolishOptions po;
  po.constraint_tolerance = o.constraint_tolerance;
  const auto pr = polish_front(cvca(), nsga, nsga.front, po);
  const double exact = cvca_exact_hv(), hv0 = nsga.hv_history.back(), hv = hypervolume(pr.f, o.hv_reference);
  std::printf("[ seed %llu ] HV/exact: NSGA-II %.5f (%zu points) -> polished %.5f (%zu points, %zu solves, %zu evaluations)\n",
              static_cast<unsigned long long>(GetParam()), hv0 / exact, nsga.front.size(), hv / exact,
              pr.f.size() / 3, pr.solves, pr.evaluations);
  EXPECT_GE(hv, 0.999 * exact);
  EXPECT_LE(hv, exact * (1 + 1e-4));  // the sampled exact HV is low by ~1e-5
  EXPECT_GE(hv, hv0);
  EXPECT_EQ(pr.f.size() / 3, nsga.front.size());  // target size = the NSGA-II front's

  // Every point feasible, and on the exact front at its gap: never below it beyond what the
  // constraint tolerance allows (a feasible point may violate g6-g8 by 1e-6 normalised, which
  // moves r and r_m by about as much), and above it by little: the excess over the exact front,
  // max(r/r* , r_m/r_m*) - 1, has its median below 1e-4 and its 90th percentile below 1 %
  // (COBYLA's 400 evaluations leave a few points short where the power limit switches on).
  std::vector<double> excess;
  for (std::size_t i = 0; i < pr.f.size() / 3; ++i) {
    double f[3], g[6];
    EXPECT_LE(cvca().evaluate_constraints(&pr.x[4 * i], f, g), po.constraint_tolerance);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(f[k], pr.f[3 * i + static_cast<std::size_t>(k)]);
    const auto fp = cvca_front_point(cvca().spec(), cvca().bounds(), pr.f[3 * i + 1]);
    ASSERT_TRUE(fp);
    EXPECT_GE(pr.f[3 * i], fp->r * (1 - 1e-5));
    EXPECT_GE(pr.f[3 * i + 2], fp->r_m * (1 - 1e-5));
    excess.push_back(std::max(pr.f[3 * i] / fp->r, pr.f[3 * i + 2] / fp->r_m) - 1);
  }
  std::sort(excess.begin(), excess.end());
  auto quantile = [&](double q) { return excess[static_cast<std::size_t>(q * static_cast<double>(excess.size() - 1))]; };
  std::printf("[ seed %llu ] excess over the exact front: median %.2g, 90 %% %.2g, 99 %% %.2g, max %.2g\n",
              static_cast<unsigned long long>(GetParam()), quantile(0.5), quantile(0.9), quantile(0.99), excess.back());
  EXPECT_LT(quantile(0.5), 1e-4);
  EXPECT_LT(quantile(0.9), 1e-2);
}

INSTANTIATE_TEST_SUITE_P(Seeds, PolishCvca, ::testing::Values(1u, 2u, 3u));

TEST(FrontPolish, SameForOneAndTwoThreads) {
  Nsga2Options o = paper_options(4);
  o.population = 200;
  const auto nsga = run_nsga2(cvca(), o);
  FrontPolishOptions po;
  po.threads = 1;
  const auto a = polish_front(cvca(), nsga, nsga.front, po);
  po.threads = 2;
  const auto b = polish_front(cvca(), nsga, nsga.front, po);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(FrontPolish, Zdt1ReachesTheOptimalFront) {
  // A short NSGA-II run (not converged), then polishing: the optimum has g = 1 (x_2..x_n = 0),
  // f2 = 1 - sqrt(f1). 10 variables keep COBYLA's linear algebra cheap.
  const Zdt z(1, 10);
  Nsga2Options o;
  o.population = 100;
  o.max_generations = 100;
  o.function_tolerance = 0;
  o.crossover_fraction = 0.9;
  o.hv_reference = {1.1, 1.1};
  o.threads = 1;
  const auto nsga = run_nsga2(z, o);
  FrontPolishOptions po;
  po.evaluations_per_solve = 1000;  // 11 variables with t
  const auto pr = polish_front(z, nsga, nsga.front, po);
  const double exact = hypervolume(zdt_reference_front(1, 200001), o.hv_reference);
  // A finite set cannot reach the continuous optimum: n points leave about half of
  // sum df1 df2 ~ 1/(2n) of it (0.6 % for 100), so the measure is n points spread along the
  // exact front (uniform in f1).
  const std::size_t n = pr.f.size() / 2;
  const double spread = hypervolume(zdt_reference_front(1, n), o.hv_reference);
  const double hv0 = nsga.hv_history.back(), hv = hypervolume(pr.f, o.hv_reference);
  std::printf("[ ZDT1 ] HV/optimum: NSGA-II %.5f -> polished %.5f (%zu points; %zu points on the optimal front: %.5f)\n",
              hv0 / exact, hv / exact, n, n, spread / exact);
  EXPECT_GE(hv, hv0);
  EXPECT_GE(hv, 0.999 * spread);
  EXPECT_LE(hv, exact * (1 + 1e-4));
  // Near the optimal front: f2 - (1 - sqrt(f1)) = (g - 1)(1 - sqrt(f1/g)) <= g - 1. COBYLA stops
  // the last digits short (1000 evaluations in 11 dimensions): median below 1e-4, all below 1e-2.
  std::vector<double> d;
  for (std::size_t i = 0; i < n; ++i) d.push_back(pr.f[2 * i + 1] - (1 - std::sqrt(pr.f[2 * i])));
  std::sort(d.begin(), d.end());
  std::printf("[ ZDT1 ] distance above the optimal front: median %.2g, max %.2g\n", d[n / 2], d.back());
  EXPECT_GE(d.front(), -1e-12);
  EXPECT_LT(d[n / 2], 1e-4);
  EXPECT_LT(d.back(), 1e-2);
}

TEST(FrontPolish, EmptyFrontThrows) {
  const Nsga2Result none;
  EXPECT_THROW(polish_front(cvca(), none, {}, FrontPolishOptions{}), std::invalid_argument);
}
