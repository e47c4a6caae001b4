// The B-H law of docs/theory.md (T2.5)-(T2.7): interpolation, monotonicity, continuity, the
// extrapolation slope mu0, the energy integral and the reluctivity derivative.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/common/constants.hpp>
#include <vca/solver/bh_curve.hpp>
#include <vca/solver/quadrature.hpp>

#include "test_meshes.hpp"

using namespace vca::solver;
using vca::common::constants::mu0;
using vca::common::constants::nu0;

namespace {
BHCurve steel() {
  const auto s = vca::test::steel_1010();
  return BHCurve(s.bh_H, s.bh_B);
}
}  // namespace

TEST(BHCurve, InterpolatesTheTable) {
  const auto s = vca::test::steel_1010();
  const BHCurve c(s.bh_H, s.bh_B);
  for (std::size_t i = 0; i < s.bh_B.size(); ++i) EXPECT_NEAR(c.H(s.bh_B[i]), s.bh_H[i], 1e-9 * (1 + s.bh_H[i]));
}

TEST(BHCurve, MonotoneAndPositiveReluctivityOnADenseSample) {
  const BHCurve c = steel();
  double prev = -1;
  for (int i = 0; i <= 60000; ++i) {
    const double B = 6.0 * i / 60000;
    const double H = c.H(B);
    EXPECT_GT(H, prev) << "B = " << B;
    EXPECT_GT(c.dH_dB(B), 0) << "B = " << B;
    prev = H;
  }
}

TEST(BHCurve, ContinuousSlopeAtKnotsAndMu0PastTheEnd) {
  const BHCurve c = steel();
  const auto& B = c.table_B();
  for (std::size_t i = 1; i + 1 < B.size(); ++i) {
    const double e = 1e-9 * B[i];
    EXPECT_NEAR(c.H(B[i] - e), c.H(B[i] + e), 1e-6 * c.H(B[i]));
    EXPECT_NEAR(c.dH_dB(B[i] - e), c.dH_dB(B[i] + e), 1e-5 * c.dH_dB(B[i]));
  }
  // FEMM's table ends with a secant of exactly mu0, so the end slope is 1/mu0 (C1 extension).
  EXPECT_NEAR(c.end_slope(), nu0, 1e-9 * nu0);
  EXPECT_NEAR(c.dH_dB(B.back() + 1.0), nu0, 1e-9 * nu0);
  EXPECT_NEAR(c.H(B.back() + 2.0) - c.H(B.back() + 1.0), nu0, 1e-6 * nu0);
}

TEST(BHCurve, OddAtZeroReluctivityLinearInB2) {
  // H''(0) = 0 (T2.5): nu(b2) = m0 + c3 b2 on the first interval.
  const BHCurve c = steel();
  const double b1 = 0.05, b2 = 0.1;
  const ReluctivityEval e0 = c.eval(0), e1 = c.eval(b1 * b1), e2 = c.eval(b2 * b2);
  EXPECT_NEAR((e1.nu - e0.nu) / (b1 * b1), (e2.nu - e0.nu) / (b2 * b2), 1e-9 * e0.nu);
  EXPECT_GT(e0.nu, 0);
  EXPECT_NEAR(e0.nu, c.dH_dB(0), 1e-9 * e0.nu);
}

TEST(BHCurve, EnergyIsTheIntegralOfH) {
  // w(B) = int_0^B H db, by 20-point Gauss-Legendre per table interval (H is a cubic there).
  const BHCurve c = steel();
  const LineRule g = gauss_legendre(20);
  const auto& Bt = c.table_B();
  for (double Bend : {0.1, 0.7, 1.45, 1.9, 2.3, 3.0, 5.0}) {
    double w = 0, a = 0;
    for (std::size_t k = 1; k <= Bt.size() && a < Bend; ++k) {
      const double b = k < Bt.size() ? std::min(Bt[k], Bend) : Bend;
      for (std::size_t i = 0; i < g.x.size(); ++i) {
        const double B = 0.5 * (a + b) + 0.5 * (b - a) * g.x[i];
        w += 0.5 * (b - a) * g.w[i] * c.H(B);
      }
      a = b;
    }
    EXPECT_NEAR(c.energy(Bend), w, 1e-12 * w) << "B = " << Bend;
    EXPECT_NEAR(c.eval(Bend * Bend).w, w, 1e-12 * w) << "B = " << Bend;
  }
}

TEST(BHCurve, ReluctivityDerivativeMatchesFiniteDifferences) {
  const BHCurve c = steel();
  for (double B : {0.05, 0.3, 1.0, 1.5, 1.75, 2.1, 3.5}) {
    const double b2 = B * B, h = 1e-6 * b2;
    const double fd = (c.eval(b2 + h).nu - c.eval(b2 - h).nu) / (2 * h);
    EXPECT_NEAR(c.eval(b2).dnu_db2, fd, 1e-5 * std::abs(fd) + 1e-3) << "B = " << B;
    // dw/db2 = nu / 2 (T2.7)
    const double dw = (c.eval(b2 + h).w - c.eval(b2 - h).w) / (2 * h);
    EXPECT_NEAR(dw, 0.5 * c.eval(b2).nu, 1e-6 * c.eval(b2).nu) << "B = " << B;
  }
}

TEST(BHCurve, RejectsInvalidTables) {
  EXPECT_THROW(BHCurve({0, 1, 1}, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(BHCurve({1, 2}, {0, 1}), std::invalid_argument);
}
