// A verdict travels between ranks as bytes (issue 18): every field survives bit for bit, NaN
// included, and a truncated message is an error, not a wrong verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <vca/design/verify.hpp>

using namespace vca::design;

TEST(VerdictBytes, RoundTripIsBitExact) {
  CandidateVerdict v;
  v.pass = false;
  v.reasons = {"force_below_requirement", "saturated"};
  v.details = {"F = 10.48 N < 15 N", "bottom_plate: 14 %"};
  v.status = "positions_failed";
  v.failure = "1 of 14 positions failed";
  v.sat_region = "bottom_plate";
  v.newton_iterations = 97;
  v.F_min = 10.476260091733792;
  v.K_ripple_pct = 1.0 / 3.0;
  v.demag_margin = std::numeric_limits<double>::quiet_NaN();
  v.L_max = -0.0;
  v.wall_s = 1.25;
  const std::string b = verdict_bytes(v);
  const CandidateVerdict w = verdict_from_bytes(b);
  // Writing what was read gives the same bytes: every field came back into its own member.
  EXPECT_EQ(verdict_bytes(w), b);
  EXPECT_EQ(w.reasons, v.reasons);
  EXPECT_EQ(w.failure, v.failure);
  EXPECT_EQ(w.newton_iterations, 97);
  EXPECT_EQ(std::memcmp(&w.F_min, &v.F_min, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&w.K_ripple_pct, &v.K_ripple_pct, sizeof(double)), 0);
  EXPECT_TRUE(std::isnan(w.demag_margin));
  EXPECT_TRUE(std::signbit(w.L_max));
  EXPECT_THROW(verdict_from_bytes(b.substr(0, b.size() - 3)), std::runtime_error);
}
