// Sample statistics (T7.3-T7.5): type-7 quantiles, Wilson's interval, SRC of an exactly linear
// response, Spearman's rho of monotone data.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/uncertainty/latin_hypercube.hpp>
#include <vca/uncertainty/statistics.hpp>

using namespace vca::uncertainty;

TEST(Statistics, Type7QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v = {4, 1, 3, 2, 5};  // sorted 1..5, h = 4 q
  EXPECT_DOUBLE_EQ(quantile(v, 0), 1);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3);
  EXPECT_DOUBLE_EQ(quantile(v, 0.1), 1.4);
  EXPECT_DOUBLE_EQ(quantile(v, 1), 5);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(Statistics, WilsonIntervalOfKnownProportions) {
  // k = 0: hi = z^2 / (n + z^2); k = n: lo = n / (n + z^2).
  const double z2 = 1.959963984540054 * 1.959963984540054;
  EXPECT_NEAR(wilson_interval(0, 16).hi, z2 / (16 + z2), 1e-15);
  EXPECT_EQ(wilson_interval(0, 16).lo, 0.0);
  EXPECT_NEAR(wilson_interval(20, 20).lo, 20 / (20 + z2), 1e-15);
  // 50 of 100: 0.5 -+ 0.0971 (textbook value 0.4038..0.5962).
  EXPECT_NEAR(wilson_interval(50, 100).lo, 0.4038, 1e-4);
  EXPECT_NEAR(wilson_interval(50, 100).hi, 0.5962, 1e-4);
}

TEST(Statistics, RegressionRecoversAnExactlyLinearResponse) {
  // y = 1 + 2 x0 - 3 x1 + 0 x2 on LHS points in [-1, 1]^3: b exact (to round-off), R^2 = 1.
  const std::size_t n = 64, d = 3;
  const auto u = latin_hypercube(n, d, 5);
  std::vector<double> X(n * d), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < d; ++j) X[i * d + j] = 2 * u[i * d + j] - 1;
    y[i] = 1 + 2 * X[i * d] - 3 * X[i * d + 1];
  }
  const Regression r = regress(X, d, y);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.b[0], 2, 1e-12);
  EXPECT_NEAR(r.b[1], -3, 1e-12);
  EXPECT_NEAR(r.b[2], 0, 1e-12);
  EXPECT_NEAR(r.r2, 1, 1e-12);
  // SRC_j = b_j s(x_j) / s(y) with the sample standard deviations.
  auto sd = [&](auto value) {
    double m = 0, ss = 0;
    for (std::size_t i = 0; i < n; ++i) m += value(i) / double(n);
    for (std::size_t i = 0; i < n; ++i) ss += (value(i) - m) * (value(i) - m);
    return std::sqrt(ss / double(n - 1));
  };
  const double sy = sd([&](std::size_t i) { return y[i]; });
  EXPECT_NEAR(r.src[0], 2 * sd([&](std::size_t i) { return X[i * d]; }) / sy, 1e-12);
  EXPECT_NEAR(r.src[1], -3 * sd([&](std::size_t i) { return X[i * d + 1]; }) / sy, 1e-12);
  // LHS makes s(x_j) = 1/sqrt 3 to O(1/n): SRC near 2/sqrt 13 and -3/sqrt 13 up to the sample
  // correlation of the two columns (O(1/sqrt n)).
  EXPECT_NEAR(r.src[0], 2 / std::sqrt(13.0), 0.1);
  EXPECT_NEAR(r.src[1], -3 / std::sqrt(13.0), 0.1);
  EXPECT_GT(std::abs(r.src[1]), std::abs(r.src[0]));
  EXPECT_FALSE(regress(X, d, std::vector<double>(y.begin(), y.begin() + 4)).ok);  // n < d + 2
}

TEST(Statistics, SpearmanIsOneForMonotoneDataAndHandlesTies) {
  const std::vector<double> x = {1, 2, 3, 4, 5}, y = {1, 8, 27, 64, 125};
  EXPECT_NEAR(spearman(x, y), 1, 1e-15);
  const std::vector<double> yr(y.rbegin(), y.rend());
  EXPECT_NEAR(spearman(x, yr), -1, 1e-15);
  EXPECT_EQ(spearman(x, std::vector<double>(5, 2.0)), 0.0);  // constant
  // Ties at mean rank: x = (1, 2, 2, 3) -> ranks (1, 2.5, 2.5, 4) against y ranks (1, 2, 3, 4):
  // rho = 4.5 / sqrt(4.5 * 5) = 0.9487.
  EXPECT_NEAR(spearman({1, 2, 2, 3}, {1, 2, 3, 4}), 4.5 / std::sqrt(4.5 * 5), 1e-15);
}
