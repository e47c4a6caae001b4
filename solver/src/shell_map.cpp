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

// Inverse of (T2.15): rho = R_out - c / rho'.
Eigen::Vector2d ShellMap::inverse(double r_phys, double z_phys) const {
  const double dz = z_phys - z_c;
  const double rho_p = std::hypot(r_phys, dz);
  const double s = r_out - r_in * (r_out - r_in) / rho_p;
  return {r_phys * s / rho_p, z_c + dz * s / rho_p};
}

// (T2.29), see the header.
Eigen::Vector2d ShellMap::physical_B(double r, double z, const Eigen::Vector2d& B) const {
  const double dz = z - z_c;
  const double rho = std::hypot(r, dz);
  const double c = r_in * (r_out - r_in);
  const double rho_p = c / (r_out - rho);
  const Eigen::Vector2d e(r / rho, dz / rho);
  const double ds = c / (rho_p * rho_p);  // s'(rho') = (R_out - rho)^2 / c
  const double s_over = rho / rho_p;      // s / rho'
  const Eigen::Matrix2d J = ds * e * e.transpose() + s_over * (Eigen::Matrix2d::Identity() - e * e.transpose());
  const Eigen::Vector2d grad_u = r * Eigen::Vector2d(B[1], -B[0]);
  const Eigen::Vector2d grad_p = J.transpose() * grad_u;
  const double r_p = r * rho_p / rho;
  return {-grad_p[1] / r_p, grad_p[0] / r_p};
}

}  // namespace vca::solver
