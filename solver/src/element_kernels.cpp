#include <vca/solver/element_kernels.hpp>

namespace vca::solver {

// (T2.11): sum_q dV_q w(B_q).
double element_energy(const ElementGeometry& g, const MaterialLaw& law, const double* a) {
  double W = 0;
  for (int q = 0; q < g.nq; ++q) {
    const Eigen::Vector2d B = flux_density_qp(g, a, q);
    W += g.dV[q] * evaluate(law, B, g.r[q], g.z[q]).w;
  }
  return W;
}

// (T2.12): r_i = sum_q dV_q H(B_q) . G_iq.
void element_residual(const ElementGeometry& g, const MaterialLaw& law, const double* a, double* r) {
  for (int i = 0; i < g.nb; ++i) r[i] = 0;
  for (int q = 0; q < g.nq; ++q) {
    const Eigen::Vector2d B = flux_density_qp(g, a, q);
    const Eigen::Vector2d H = g.dV[q] * evaluate(law, B, g.r[q], g.z[q]).H;
    const double* G = g.G + static_cast<std::ptrdiff_t>(q) * g.nb * 2;
    for (int i = 0; i < g.nb; ++i) r[i] += H[0] * G[2 * i] + H[1] * G[2 * i + 1];
  }
}

// (T2.13): K_ij = sum_q dV_q G_iq . D_q G_jq.
void element_jacobian(const ElementGeometry& g, const MaterialLaw& law, const double* a, double* K) {
  const int nb = g.nb;
  for (int k = 0; k < nb * nb; ++k) K[k] = 0;
  for (int q = 0; q < g.nq; ++q) {
    const Eigen::Vector2d B = flux_density_qp(g, a, q);
    const Eigen::Matrix2d D = g.dV[q] * evaluate(law, B, g.r[q], g.z[q]).D;
    const double* G = g.G + static_cast<std::ptrdiff_t>(q) * nb * 2;
    double DG[2 * 6];
    for (int j = 0; j < nb; ++j) {
      DG[2 * j] = D(0, 0) * G[2 * j] + D(0, 1) * G[2 * j + 1];
      DG[2 * j + 1] = D(1, 0) * G[2 * j] + D(1, 1) * G[2 * j + 1];
    }
    for (int i = 0; i < nb; ++i)
      for (int j = i; j < nb; ++j) K[i * nb + j] += G[2 * i] * DG[2 * j] + G[2 * i + 1] * DG[2 * j + 1];
  }
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < i; ++j) K[i * nb + j] = K[j * nb + i];
}

// (T2.22): frozen reluctivity nu_q per quadrature point, no 2 nu' B B^T term, no remanence.
void element_frozen_matrix(const ElementGeometry& g, const MaterialLaw& law, const double* nu_q, double* K) {
  const int nb = g.nb;
  for (int k = 0; k < nb * nb; ++k) K[k] = 0;
  for (int q = 0; q < g.nq; ++q) {
    Eigen::Matrix2d D;
    if (law.kind == LawKind::Shell)
      D = law.nu * law.shell.tensor(g.r[q], g.z[q]);
    else
      D = nu_q[q] * Eigen::Matrix2d::Identity();
    D *= g.dV[q];
    const double* G = g.G + static_cast<std::ptrdiff_t>(q) * nb * 2;
    for (int i = 0; i < nb; ++i)
      for (int j = i; j < nb; ++j) {
        const double dg0 = D(0, 0) * G[2 * j] + D(0, 1) * G[2 * j + 1];
        const double dg1 = D(1, 0) * G[2 * j] + D(1, 1) * G[2 * j + 1];
        K[i * nb + j] += G[2 * i] * dg0 + G[2 * i + 1] * dg1;
      }
  }
  for (int i = 0; i < nb; ++i)
    for (int j = 0; j < i; ++j) K[i * nb + j] = K[j * nb + i];
}

}  // namespace vca::solver
