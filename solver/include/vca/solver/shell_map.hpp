#pragma once
// Open boundary by a spherical shell transformation (docs/theory.md (T2.15)-(T2.18)).
//
// The shell R_in < rho < R_out around the centre (0, z_c) on the axis, rho = |(r, z - z_c)|, is
// the image of the whole exterior R_in < rho' < infinity under the radial map
//   rho' = f(rho) = c / (R_out - rho),  c = R_in (R_out - R_in)                      (T2.15)
// (f(R_in) = R_in, f -> infinity at R_out). The flux function u = r A is invariant under the map,
// and the axisymmetric energy 2 pi int nu |grad u|^2 / r dr dz transforms into
//   int B . N B dV (computational B and dV = 2 pi r dr dz) with
//   N = nu (r / r') J^T J / det J = nu [ (R_out - rho)^2 / c (I - e e^T) + rho^2 / c e e^T ]   (T2.17)
// e = (r, z - z_c) / rho. A = 0 on rho = R_out (the point at infinity).
#include <Eigen/Core>

namespace vca::solver {

struct ShellMap {
  double z_c = 0, r_in = 0, r_out = 0;  ///< [m]

  /// N / nu at (r, z) (dimensionless, symmetric positive definite for rho < R_out).
  Eigen::Matrix2d tensor(double r, double z) const;
  /// Physical point (r', z') of the computational point (r, z) in the shell [m].
  Eigen::Vector2d map(double r, double z) const;
  /// Computational point (r, z) in the shell of the physical point (r', z'), rho' > R_in [m]:
  /// x - c0 = s(rho') e, s = R_out - c / rho' (the inverse of T2.15).
  Eigen::Vector2d inverse(double r_phys, double z_phys) const;
  /// Physical flux density at map(r, z) from the computational B at (r, z) in the shell [T] (T2.29):
  /// u = r A is invariant, so grad' u = J^T grad u with J = d x / d x' = s' e e^T + (s / rho')
  /// (I - e e^T), s' = c / rho'^2; then B' = (-du/dz', du/dr') / r' and grad u = r (B_z, -B_r).
  Eigen::Vector2d physical_B(double r, double z, const Eigen::Vector2d& B) const;
};

}  // namespace vca::solver
