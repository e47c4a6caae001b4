// The Latin hypercube (T7.1): one point per stratum in every dimension, reproducible for a seed,
// different for another; the normal quantile against tabulated values; deviations of both
// distributions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <vca/uncertainty/latin_hypercube.hpp>
#include <vca/uncertainty/tolerance_spec.hpp>

using namespace vca::uncertainty;

TEST(LatinHypercube, EveryStratumOfEveryDimensionHoldsExactlyOnePoint) {
  for (std::size_t n : {1u, 2u, 7u, 64u, 1000u}) {
    const std::size_t d = 5;
    const std::vector<double> u = latin_hypercube(n, d, 42);
    ASSERT_EQ(u.size(), n * d);
    for (std::size_t j = 0; j < d; ++j) {
      std::vector<int> hits(n, 0);
      for (std::size_t i = 0; i < n; ++i) {
        const double v = u[i * d + j];
        ASSERT_GT(v, 0.0);
        ASSERT_LT(v, 1.0);
        ++hits[static_cast<std::size_t>(v * static_cast<double>(n))];
      }
      EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; })) << "n " << n << " dim " << j;
    }
  }
}

TEST(LatinHypercube, ASeedGivesTheSamePointsAnotherSeedOthers) {
  const auto a = latin_hypercube(50, 4, 7), b = latin_hypercube(50, 4, 7), c = latin_hypercube(50, 4, 8);
  EXPECT_EQ(a, b);  // bit for bit
  EXPECT_NE(a, c);
  // The columns are independent permutations: dimension 0 and 1 are not in the same order.
  std::size_t same = 0;
  for (std::size_t i = 0; i < 50; ++i)
    same += static_cast<std::size_t>(a[i * 4] * 50) == static_cast<std::size_t>(a[i * 4 + 1] * 50) ? 1 : 0;
  EXPECT_LT(same, 10u);
  EXPECT_THROW(latin_hypercube(0, 3, 1), std::invalid_argument);
}

TEST(LatinHypercube, SampleMeanOfAUniformColumnIsExactToOneOverN) {
  // Stratification: the mean of u over n points lies within 1/(2n) of 1/2 (each stratum's point
  // deviates from its midpoint by at most 1/(2n)); plain Monte Carlo would scatter by 0.29/sqrt n.
  const std::size_t n = 200;
  const auto u = latin_hypercube(n, 1, 3);
  double m = 0;
  for (double v : u) m += v / static_cast<double>(n);
  EXPECT_NEAR(m, 0.5, 0.5 / static_cast<double>(n));
}

TEST(NormalQuantile, MatchesTabulatedValuesToRoundOff) {
  // Phi^-1 at 0.5, 0.975, 0.999 and 1e-10 (Abramowitz & Stegun 26.2; R qnorm to 16 digits).
  EXPECT_EQ(normal_quantile(0.5), 0.0);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(normal_quantile(0.999), 3.090232306167814, 1e-13);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-12);
  EXPECT_NEAR(normal_quantile(0.2), -normal_quantile(0.8), 1e-15);
  EXPECT_THROW(normal_quantile(0.0), std::domain_error);
  EXPECT_THROW(normal_quantile(1.0), std::domain_error);
}

TEST(Tolerance, DeviationIsTheInverseCdfOfItsDistribution) {
  Tolerance t;
  t.plus_minus = 0.03;
  EXPECT_DOUBLE_EQ(t.deviation(0.5), 0.0);
  EXPECT_DOUBLE_EQ(t.deviation(0.75), 0.015);
  EXPECT_DOUBLE_EQ(t.deviation(0.0), -0.03);
  t.distribution = Distribution::Normal;  // sigma = t / 3
  EXPECT_NEAR(t.deviation(0.975), 0.01 * 1.959963984540054, 1e-16);
  EXPECT_EQ(t.column(), "d_Br_pct");
  EXPECT_DOUBLE_EQ(t.to_case_units(0.03), 3.0);
  Tolerance g;
  g.parameter = Parameter::Gap;
  EXPECT_EQ(g.column(), "d_g_mm");
  EXPECT_DOUBLE_EQ(g.to_case_units(5e-5), 0.05);
}
