// The analytic demo field of bench/demo_field.hpp (the docs' example images are made from it):
// Bulirsch's cel against the standard library's elliptic integrals, the loop potential against
// its on-axis field, and the solenoid sheet's closed-form B (Derby & Olbert) against the curl of
// its psi obtained by quadrature (independent formulas).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <vca/common/constants.hpp>

#include "demo_field.hpp"

namespace {

using vca::common::constants::mu0;

TEST(RenderDemoField, CelMatchesCompleteEllipticIntegrals) {
  for (double k : {0.0, 0.1, 0.5, 0.9, 0.999}) {
    const double kc = std::sqrt(1 - k * k);
    EXPECT_NEAR(vca::demo::cel(kc, 1, 1, 1), std::comp_ellint_1(k), 1e-13 * std::comp_ellint_1(k));
    EXPECT_NEAR(vca::demo::cel(kc, 1, 1, kc * kc), std::comp_ellint_2(k), 1e-13);
    for (double p : {0.3, 2.0})  // cel(kc, p, 1, 1) = Pi(nu = 1 - p, k)
      EXPECT_NEAR(vca::demo::cel(kc, p, 1, 1), std::comp_ellint_3(k, 1 - p), 1e-12 * std::comp_ellint_3(k, 1 - p));
  }
}

TEST(RenderDemoField, LoopPotentialMatchesTextbookFormAndAxisField) {
  const double a = 0.02;
  for (auto [r, z] : {std::pair{0.01, 0.005}, std::pair{0.019, 0.001}, std::pair{0.05, -0.03}}) {
    const double k2 = 4 * a * r / ((a + r) * (a + r) + z * z), k = std::sqrt(k2);
    const double A = mu0 / (std::numbers::pi * k) * std::sqrt(a / r) * ((1 - k2 / 2) * std::comp_ellint_1(k) - std::comp_ellint_2(k));
    EXPECT_NEAR(vca::demo::loop_A(a, r, z), A, 1e-11 * A);
  }
  // Near the axis A = B_z(0, z) r / 2 with B_z = mu0 a^2 / (2 (a^2 + z^2)^{3/2}) for 1 A.
  for (double z : {0.0, 0.01, 0.04}) {
    const double r = 1e-6 * a;
    const double Bz = mu0 * a * a / (2 * std::pow(a * a + z * z, 1.5));
    EXPECT_NEAR(2 * vca::demo::loop_A(a, r, z) / r, Bz, 1e-6 * Bz);
  }
}

// B = curl(A e_phi): B_z = (1/r) dpsi/dr, B_r = -(1/r) dpsi/dz (T2-style identity for psi = r A),
// central differences with step 10 um (truncation ~ (h/d)^2 ~ 1e-6 at >= 5 mm from the sheet).
TEST(RenderDemoField, SheetFieldIsTheCurlOfItsPotential) {
  const vca::demo::SheetSolenoid s{0.015, 0.012, 0.072, 1.0e6};
  const double h = 1e-5;
  for (auto [r, z] : {std::pair{0.005, 0.04}, std::pair{0.025, 0.05}, std::pair{0.010, 0.09}, std::pair{0.030, 0.0}}) {
    const Eigen::Vector2d B = s.B(r, z);
    const double Bz = (s.psi(r + h, z) - s.psi(r - h, z)) / (2 * h) / r;
    const double Br = -(s.psi(r, z + h) - s.psi(r, z - h)) / (2 * h) / r;
    const double scale = B.norm();
    EXPECT_NEAR(B.y(), Bz, 2e-5 * scale) << r << ", " << z;
    EXPECT_NEAR(B.x(), Br, 2e-5 * scale) << r << ", " << z;
  }
  // On the axis: B_z = (mu0 K / 2) [(z - z1) / sqrt((z - z1)^2 + a^2) - (z - z2) / sqrt((z - z2)^2 + a^2)].
  for (double z : {0.0, 0.03, 0.042, 0.1}) {
    const double want = 0.5 * mu0 * s.K * ((z - s.z1) / std::hypot(z - s.z1, s.a) - (z - s.z2) / std::hypot(z - s.z2, s.a));
    EXPECT_NEAR(s.B(0.0, z).y(), want, 1e-12 * std::abs(want) + 1e-15);
    EXPECT_NEAR(s.B(0.0, z).x(), 0.0, 1e-12);
  }
}

}  // namespace
