// Random numbers and the variation operators (T5.25)-(T5.26): bounds, and the statistics of the
// analytic SBX / polynomial densities when the bounds are far away.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <vca/design/rng.hpp>
#include <vca/design/variation.hpp>

using namespace vca::design;

TEST(Rng, ReproducibleAndPortable) {
  // mt19937_64 is fixed by the standard: its 10000th output from the default seed is
  // 9981545732273789042 ([rand.predef]); our uniform() is that draw's top 53 bits / 2^53.
  std::mt19937_64 ref;
  ref.discard(9999);
  EXPECT_EQ(ref(), 9981545732273789042ULL);
  Rng a(5489), b(5489);  // 5489 = mt19937_64's default seed
  for (int i = 0; i < 9999; ++i) a.uniform();
  EXPECT_EQ(a.uniform(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
  for (int i = 0; i < 9999; ++i) b.uniform();
  b.uniform();
  EXPECT_EQ(a.below(1000), b.below(1000));
}

TEST(Rng, UniformAndBelowAreUnbiased) {
  Rng r(1);
  const int n = 200000;
  double sum = 0;
  std::vector<int> counts(7, 0);
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ++counts[r.below(7)];
  }
  // Mean 1/2 with standard error sqrt(1/12/n) = 6.5e-4: 5 sigma.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  for (int c : counts) EXPECT_NEAR(c, n / 7.0, 5 * std::sqrt(n / 7.0));
}

TEST(Sbx, ChildrenInsideBounds) {
  Rng rng(3);
  const double lo[] = {0, -1}, hi[] = {1, 1};
  int changed = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double p1[] = {rng.uniform(), rng.uniform(-1, 1)}, p2[] = {rng.uniform(), rng.uniform(-1, 1)};
    double c1[2], c2[2];
    sbx_crossover(p1, p2, c1, c2, lo, hi, 2, 20.0, rng);
    for (int k = 0; k < 2; ++k) {
      ASSERT_GE(c1[k], lo[k]);
      ASSERT_LE(c1[k], hi[k]);
      ASSERT_GE(c2[k], lo[k]);
      ASSERT_LE(c2[k], hi[k]);
    }
    if (c1[0] != p1[0] || c2[0] != p2[0]) ++changed;
  }
  // Each variable is recombined with probability 1/2.
  EXPECT_NEAR(changed / double(n), 0.5, 5 * std::sqrt(0.25 / n));
}

TEST(Sbx, SpreadFactorFollowsTheSbxDensityFarFromBounds) {
  // Parents 0.49 and 0.51 in [0, 1]: alpha = 2 - beta^-(eta+1) = 2 to 1e-300, i.e. unbounded SBX,
  // whose spread factor beta = |c2 - c1| / |p2 - p1| has P(beta <= 1) = 1/2 and
  // E[beta | beta <= 1] = (eta+1)/(eta+2) (density 0.5 (eta+1) beta^eta on [0, 1]).
  Rng rng(9);
  const double eta = 20, lo = 0, hi = 1, p1 = 0.49, p2 = 0.51;
  int contracting = 0, recombined = 0;
  double sum_c = 0;
  for (int i = 0; i < 200000; ++i) {
    double c1, c2;
    sbx_crossover(&p1, &p2, &c1, &c2, &lo, &hi, 1, eta, rng);
    if (c1 == p1 && c2 == p2) continue;  // not recombined (probability 1/2)
    ++recombined;
    EXPECT_NEAR(c1 + c2, p1 + p2, 1e-12);  // unbounded SBX keeps the parents' mean
    const double beta = std::abs(c2 - c1) / (p2 - p1);
    if (beta <= 1) {
      ++contracting;
      sum_c += beta;
    }
  }
  EXPECT_NEAR(contracting / double(recombined), 0.5, 5 * std::sqrt(0.25 / recombined));
  EXPECT_NEAR(sum_c / contracting, (eta + 1) / (eta + 2), 0.002);
}

TEST(PolynomialMutation, BoundsAndDensity) {
  // Far from the bounds delta_q has density 0.5 (eta+1)(1 - |delta|)^eta, so
  // P(delta < 0) = 1/2 and E|delta| = 1/(eta+2).
  Rng rng(4);
  const double eta = 20, lo = -10, hi = 10;
  double sum_abs = 0;
  int neg = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double x = 0.0;
    polynomial_mutation(&x, &lo, &hi, 1, eta, 1.0, rng);
    ASSERT_GE(x, lo);
    ASSERT_LE(x, hi);
    const double d = x / (hi - lo);
    sum_abs += std::abs(d);
    neg += d < 0;
  }
  EXPECT_NEAR(neg / double(n), 0.5, 5 * std::sqrt(0.25 / n));
  EXPECT_NEAR(sum_abs / n, 1.0 / (eta + 2), 5e-4);
  // At a bound the child stays inside; pm = 0 changes nothing.
  for (int i = 0; i < 1000; ++i) {
    double x = hi;
    polynomial_mutation(&x, &lo, &hi, 1, eta, 1.0, rng);
    ASSERT_LE(x, hi);
    ASSERT_GE(x, lo);
  }
  double y = 3.0;
  polynomial_mutation(&y, &lo, &hi, 1, eta, 0.0, rng);
  EXPECT_EQ(y, 3.0);
}
