// 1-2-5 ticks: step rule, fallback to a smaller step, decimals, signed zero, degenerate input,
// nearest_125, labels.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/raster/ticks.hpp>

using namespace vca::raster;

namespace {
void expect_values(const TickSet& t, const std::vector<double>& want) {
  ASSERT_EQ(t.values.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(t.values[i], want[i], 1e-12) << i;
}
}  // namespace

TEST(Ticks, SmallestStepAtLeastTheRawInterval) {
  // raw = 0.2 is itself a 1-2-5 step.
  const TickSet a = nice_ticks(0.0, 1.0, 5);
  expect_values(a, {0, 0.2, 0.4, 0.6, 0.8, 1.0});
  EXPECT_DOUBLE_EQ(a.step, 0.2);
  EXPECT_EQ(a.decimals, 1);
  // raw = 7/6 = 1.17 -> 2.
  const TickSet b = nice_ticks(0.0, 7.0, 6);
  expect_values(b, {0, 2, 4, 6});
  EXPECT_EQ(b.decimals, 0);
  // raw = 15.9/4 = 3.98 -> 5; ticks only inside the range.
  const TickSet c = nice_ticks(-3.7, 12.2, 4);
  expect_values(c, {0, 5, 10});
  EXPECT_FALSE(std::signbit(c.values[0]));  // ceil(-0.74) = -0: the tick is +0
  // raw = 2.5e-4 -> 5e-4: four decimals.
  const TickSet d = nice_ticks(0.001, 0.002, 4);
  expect_values(d, {0.001, 0.0015, 0.002});
  EXPECT_EQ(d.decimals, 4);
}

TEST(Ticks, FallsBackToASmallerStepForTwoTicks) {
  // raw = 0.8 -> 1: no multiple of 1 in [0.1, 0.9]; 0.5: one tick; 0.2: four.
  const TickSet t = nice_ticks(0.1, 0.9, 1);
  expect_values(t, {0.2, 0.4, 0.6, 0.8});
  EXPECT_DOUBLE_EQ(t.step, 0.2);
}

TEST(Ticks, DegenerateInputGivesNoTicks) {
  EXPECT_TRUE(nice_ticks(1.0, 1.0, 5).values.empty());
  EXPECT_TRUE(nice_ticks(2.0, 1.0, 5).values.empty());
  EXPECT_TRUE(nice_ticks(0.0, 1.0, 0).values.empty());
  EXPECT_TRUE(nice_ticks(0.0, std::nan(""), 5).values.empty());
  EXPECT_TRUE(nice_ticks(0.0, INFINITY, 5).values.empty());
}

TEST(Ticks, Nearest125InLogScale) {
  EXPECT_DOUBLE_EQ(nearest_125(1.4), 1.0);   // ln 1.4 = 0.34 < ln(2/1.4) = 0.36
  EXPECT_DOUBLE_EQ(nearest_125(3.0), 2.0);   // ln 1.5 = 0.41 < ln(5/3) = 0.51
  EXPECT_DOUBLE_EQ(nearest_125(8.0), 10.0);
  EXPECT_NEAR(nearest_125(0.0031), 0.002, 1e-15);
  EXPECT_NEAR(nearest_125(4.2e-6), 5e-6, 1e-20);
}

TEST(Ticks, Labels) {
  EXPECT_EQ(format_fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(format_fixed(-1.26, 1), "-1.3");
  EXPECT_EQ(format_fixed(12.0, 0), "12");
  const TickSet t = nice_ticks(-1.0, 1.0, 4);
  EXPECT_EQ(tick_label(t.values[0], t), "-1.0");
  EXPECT_EQ(tick_label(0.0, t), "0.0");
  const TickSet big = nice_ticks(0.0, 4e6, 4);
  EXPECT_EQ(tick_label(big.values[1], big), "1e+06");
  EXPECT_EQ(tick_label(0.0, big), "0");
  const TickSet tiny = nice_ticks(0.0, 4e-6, 4);
  EXPECT_EQ(tiny.decimals, 6);
  EXPECT_EQ(tick_label(tiny.values[2], tiny), "2e-06");
}
