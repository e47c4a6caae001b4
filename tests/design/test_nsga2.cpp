// NSGA-II validation (docs/validation.md, design): the hypervolume reached on ZDT1-3 and on the
// constrained BNH and SRN is within 1 % of the hypervolume of the known optimal front, computed
// here numerically from the analytic front; determinism bit for bit across thread counts; the
// convergence rule.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <vca/design/hypervolume.hpp>
#include <vca/design/nsga2.hpp>
#include <vca/design/test_problems.hpp>

using namespace vca::design;

namespace {

// Reference fronts sampled at 200001 points: the sampled HV approaches the exact one from below
// with an error O(1/n) (about 1e-5 relative here), negligible against the 1 % criterion.
constexpr std::size_t ref_samples = 200001;

Nsga2Options options(std::size_t pop, std::size_t gens, std::vector<double> ref, std::uint64_t seed = 1) {
  Nsga2Options o;
  o.population = pop;
  o.max_generations = gens;
  o.crossover_fraction = 0.9;  // Deb et al. (2002) for the test suite
  o.hv_reference = std::move(ref);
  o.function_tolerance = 0;  // run all generations
  o.seed = seed;
  o.threads = 1;
  return o;
}

struct Case {
  const char* name;
  std::shared_ptr<MooProblem> problem;
  std::vector<double> front;
  std::vector<double> ref;
};

void expect_within_one_percent(const Case& c, std::size_t pop, std::size_t gens) {
  const double exact = hypervolume(c.front, c.ref);
  const auto r = run_nsga2(*c.problem, options(pop, gens, c.ref));
  const double hv = r.hv_history.back();
  EXPECT_GT(hv, 0.99 * exact) << c.name << ": HV " << hv << " vs optimum " << exact;
  EXPECT_LE(hv, exact * (1 + 1e-4)) << c.name << ": more than the optimum?";
  // Every member of the returned front is feasible and non-dominated among themselves.
  for (std::size_t i : r.front) EXPECT_LE(r.violation[i], 1e-6);
  std::printf("[ %s ] HV %.6f / optimum %.6f = %.4f (pop %zu, %zu generations)\n", c.name, hv, exact,
              hv / exact, pop, gens);
}

}  // namespace

// Reference point (1.1, 1.1) for ZDT, the usual choice: it contains the whole front (ZDT3's
// f2 reaches -0.77, f1 <= 0.852) and weights its ends.
TEST(Nsga2, Zdt1WithinOnePercentOfOptimalHypervolume) {
  expect_within_one_percent({"ZDT1", std::make_shared<Zdt>(1), zdt_reference_front(1, ref_samples), {1.1, 1.1}}, 200, 300);
}
TEST(Nsga2, Zdt2WithinOnePercentOfOptimalHypervolume) {
  expect_within_one_percent({"ZDT2", std::make_shared<Zdt>(2), zdt_reference_front(2, ref_samples), {1.1, 1.1}}, 200, 300);
}
TEST(Nsga2, Zdt3WithinOnePercentOfOptimalHypervolume) {
  expect_within_one_percent({"ZDT3", std::make_shared<Zdt>(3), zdt_reference_front(3, ref_samples), {1.1, 1.1}}, 200, 300);
}
// BNH: f1 in [0, 136], f2 in [4, 50] on the front; reference (140, 55).
TEST(Nsga2, BnhWithinOnePercentOfOptimalHypervolume) {
  expect_within_one_percent({"BNH", std::make_shared<Bnh>(), bnh_reference_front(ref_samples), {140, 55}}, 100, 100);
}
// SRN: f1 in [24.5, 224], f2 in [-218, -24.75] on the front; reference (250, 0). Both
// constraints are active on it (x1 - 3 x2 + 10 <= 0 at its upper end, the circle along the arc).
TEST(Nsga2, SrnWithinOnePercentOfOptimalHypervolume) {
  expect_within_one_percent({"SRN", std::make_shared<Srn>(), srn_reference_front(ref_samples), {250, 0}}, 200, 150);
}

TEST(Nsga2, SrnFrontIncludesTheCircleArc) {
  // The candidates of srn_reference_front: the arc of x1^2 + x2^2 = 225 beyond x1 = -2.5 is on
  // the front (f2 below -212.7, the end of the line piece) and the optimiser finds it.
  const auto front = srn_reference_front(20001);
  double f2_min = 0;
  for (std::size_t i = 0; i < front.size() / 2; ++i) f2_min = std::min(f2_min, front[2 * i + 1]);
  const double line_end = 9 * -2.5 - (std::sqrt(225 - 6.25) - 1) * (std::sqrt(225 - 6.25) - 1);
  EXPECT_LT(f2_min, line_end - 4.0);
  const auto r = run_nsga2(Srn(), options(200, 150, {250, 0}));
  double found = 0;
  for (std::size_t i : r.front) found = std::min(found, r.f[2 * i + 1]);
  EXPECT_LT(found, line_end - 3.0);
}

TEST(Nsga2, BitForBitIndependentOfThreadCount) {
  const Zdt z(1);
  auto o = options(60, 40, {1.1, 1.1}, 12345);
  o.threads = 1;
  const auto a = run_nsga2(z, o);
  o.threads = 2;
  const auto b = run_nsga2(z, o);
  o.threads = 7;
  const auto c = run_nsga2(z, o);
  EXPECT_EQ(a.x, b.x);  // exact comparison of every double
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.hv_history, b.hv_history);
  EXPECT_EQ(a.x, c.x);
  // Another seed gives another run.
  o.seed = 12346;
  EXPECT_NE(run_nsga2(z, o).x, a.x);
}

TEST(Nsga2, ConvergenceRuleStopsWhenHypervolumeStalls) {
  // (T5.27): stop at k when |HV_k - HV_{k-W}| <= tol W HV_k. Check the stopping generation
  // satisfies it and the one before did not.
  auto o = options(100, 2000, {1.1, 1.1});
  o.function_tolerance = 1e-4;
  o.stall_generations = 20;
  const auto r = run_nsga2(Zdt(1), o);
  ASSERT_TRUE(r.converged) << r.stop_reason;
  const std::size_t k = r.generations, W = o.stall_generations;
  ASSERT_GE(k, W);
  const auto& h = r.hv_history;
  EXPECT_LE(std::abs(h[k] - h[k - W]), o.function_tolerance * W * h[k]);
  EXPECT_GT(std::abs(h[k - 1] - h[k - 1 - W]), o.function_tolerance * W * h[k - 1]);
  EXPECT_EQ(r.evaluations, (k + 1) * o.population);
  EXPECT_EQ(r.evaluations_history.back(), r.evaluations);
}

TEST(Nsga2, EliteNeverLost) {
  // Elitism: the HV of the feasible non-dominated set can only fall when the first front is
  // larger than the population and crowding truncates it; with a small front it never falls.
  auto o = options(40, 60, {140, 55});
  const auto r = run_nsga2(Bnh(), o);
  for (std::size_t k = 1; k < r.hv_history.size(); ++k)
    if (r.hv_history[k] < r.hv_history[k - 1]) {
      // Only allowed once the whole population is non-dominated.
      EXPECT_EQ(r.front.size(), o.population);
    }
}

TEST(Nsga2, RejectsBadOptions) {
  auto o = options(3, 10, {});
  EXPECT_THROW(run_nsga2(Zdt(1), o), std::invalid_argument);
  o = options(10, 10, {1.1});
  EXPECT_THROW(run_nsga2(Zdt(1), o), std::invalid_argument);
  o = options(10, 10, {});
  o.crossover_fraction = 1.5;
  EXPECT_THROW(run_nsga2(Zdt(1), o), std::invalid_argument);
}
