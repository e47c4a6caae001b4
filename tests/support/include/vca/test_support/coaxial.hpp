#pragma once
// Independent references for coaxial coils (tests/solver, tests/postproc, docs/validation.md):
// Maxwell's filament formula for the mutual inductance, its derivative along the axis by hand,
// and the integral over two thick (uniform current density) rectangular cross-sections.
#include <cmath>
#include <cstddef>

#include <vca/common/constants.hpp>
#include <vca/mesh/problem.hpp>
#include <vca/solver/quadrature.hpp>

namespace vca::test {

/// Mutual inductance of coaxial filaments of radii a, b at axial distance d (Maxwell):
///   M = mu0 sqrt(a b) [(2/k - k) K(k) - (2/k) E(k)],  k^2 = 4 a b / ((a + b)^2 + d^2).
inline double filament_M(double a, double b, double d) {
  const double k = std::sqrt(4 * a * b / ((a + b) * (a + b) + d * d));
  return common::constants::mu0 * std::sqrt(a * b) * ((2 / k - k) * std::comp_ellint_1(k) - 2 / k * std::comp_ellint_2(k));
}

/// dM/dd of filament_M, differentiated by hand:
///   dM/dk = mu0 sqrt(a b) [ (2 - k^2) E / (k^2 (1 - k^2)) - 2 K / k^2 ],  dk/dd = -d k / S,
///   S = (a + b)^2 + d^2  (using dK/dk = E/(k(1-k^2)) - K/k, dE/dk = (E - K)/k).
inline double filament_dM_dd(double a, double b, double d) {
  const double S = (a + b) * (a + b) + d * d;
  const double k = std::sqrt(4 * a * b / S), k2 = k * k;
  const double K = std::comp_ellint_1(k), E = std::comp_ellint_2(k);
  const double dM_dk = common::constants::mu0 * std::sqrt(a * b) * ((2 - k2) * E / (k2 * (1 - k2)) - 2 * K / k2);
  return dM_dk * (-d * k / S);
}

/// Thick coils with uniform current density: N1 N2 / (A1 A2) int int f dA1 dA2 by n-point
/// Gauss-Legendre in each of the four coordinates (f = filament_M or filament_dM_dd of z2 - z1).
/// The cross-sections must not overlap (the integrand is singular where the filaments meet).
template <class F>
double thick_integral(const mesh::Box& c1, double N1, const mesh::Box& c2, double N2, int n, F f) {
  const solver::LineRule g = solver::gauss_legendre(n);
  double s = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = 0; j < g.x.size(); ++j)
      for (std::size_t k = 0; k < g.x.size(); ++k)
        for (std::size_t l = 0; l < g.x.size(); ++l) {
          const double r1 = 0.5 * (c1.r0 + c1.r1) + 0.5 * (c1.r1 - c1.r0) * g.x[i];
          const double z1 = 0.5 * (c1.z0 + c1.z1) + 0.5 * (c1.z1 - c1.z0) * g.x[j];
          const double r2 = 0.5 * (c2.r0 + c2.r1) + 0.5 * (c2.r1 - c2.r0) * g.x[k];
          const double z2 = 0.5 * (c2.z0 + c2.z1) + 0.5 * (c2.z1 - c2.z0) * g.x[l];
          s += g.w[i] * g.w[j] * g.w[k] * g.w[l] * f(r1, r2, z2 - z1);
        }
  return N1 * N2 * s / 16;  // the half-width Jacobians cancel against 1 / (A1 A2)
}

/// Mutual inductance of two thick coaxial coils (thick_integral of filament_M).
inline double thick_M(const mesh::Box& c1, double N1, const mesh::Box& c2, double N2, int n) {
  return thick_integral(c1, N1, c2, N2, n, filament_M);
}

}  // namespace vca::test
