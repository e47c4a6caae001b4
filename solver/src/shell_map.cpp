#include <vca/solver/shell_map.hpp>

#include <cmath>

namespace vca::solver {

// (T2.17): N/nu = (R_out - rho)^2 / c (I - e e^T) + rho^2 / c e e^T.
Eigen::Matrix2d ShellMap::tensor(double r, double z) const {
  const double dz = z - z_c;
  const double rho2 = r * r + dz * dz;
  const double rho = std::sqrt(rho2);
  const double c = r_in * (r_out - r_in);
  const double t = (r_out - rho) * (r_out - rho) / c;  // tangential
  const double n = rho2 / c;                           // radial
  Eigen::Matrix2d ee;
  ee << r * r, r * dz, r * dz, dz * dz;
  ee /= rho2;
  return t * (Eigen::Matrix2d::Identity() - ee) + n * ee;
}

// (T2.15): x' - c0 = f(rho) / rho (x - c0).
Eigen::Vector2d ShellMap::map(double r, double z) const {
  const double dz = z - z_c;
  const double rho = std::hypot(r, dz);
  const double f = r_in * (r_out - r_in) / (r_out - rho);
  return {r * f / rho, z_c + dz * f / rho};
}

}  // namespace vca::solver
