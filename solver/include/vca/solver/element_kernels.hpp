#pragma once
// Element kernels of the axisymmetric magnetostatic energy (pure functions; the assembler loops
// and scatters). docs/theory.md (T2.10)-(T2.14).
//
//   Unknown A = A_phi(r, z) [Wb/m]; B(A) = (-dA/dz, (1/r) d(rA)/dr) [T]                 (T2.2)
//   Element energy   W_e(a)   = int_e w(B) dV,  dV = 2 pi r dr dz                       (T2.11)
//   Element residual r_i(a)   = dW_e/da_i = int_e H(B) . G_i dV                         (T2.12)
//   Element Jacobian K_ij(a)  = d r_i/da_j = int_e G_i . D(B) G_j dV,                   (T2.13)
//        D = nu I + 2 nu'(|B|^2) B B^T for a B-H law (symmetric; SPD for a monotone law) (T2.14)
// The sources (coil current density, body source) are not part of these kernels: the total
// residual is R(a) = sum_e r_e(a) - F with F_i = int J phi_i dV (T2.12). The magnet term
// -int nu_m Br d . G_i dV is inside H = nu_m (B - Br d).
// Quadrature: the rule held by the GeometryCache (T2.9).
#include <Eigen/Core>

#include <vca/solver/element_geometry.hpp>
#include <vca/solver/material_law.hpp>

namespace vca::solver {

/// B at quadrature point q of an element with nodal values @p a [T].
inline Eigen::Vector2d flux_density_qp(const ElementGeometry& g, const double* a, int q) {
  const double* G = g.G + static_cast<std::ptrdiff_t>(q) * g.nb * 2;
  double br = 0, bz = 0;
  for (int i = 0; i < g.nb; ++i) {
    br += a[i] * G[2 * i];
    bz += a[i] * G[2 * i + 1];
  }
  return {br, bz};
}

/// (T2.11) [J]
double element_energy(const ElementGeometry& g, const MaterialLaw& law, const double* a);
/// (T2.12) @p r: nb entries [A]
void element_residual(const ElementGeometry& g, const MaterialLaw& law, const double* a, double* r);
/// (T2.13) @p K: nb x nb, row-major [A m / Wb]
void element_jacobian(const ElementGeometry& g, const MaterialLaw& law, const double* a, double* K);
/// (T2.13) with a fixed per-quadrature-point reluctivity nu_q (frozen permeability (T2.22)):
/// K_ij = int nu_q G_i . G_j dV; Shell elements keep their tensor.
void element_frozen_matrix(const ElementGeometry& g, const MaterialLaw& law, const double* nu_q, double* K);

}  // namespace vca::solver
