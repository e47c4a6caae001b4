#pragma once
// Precomputed quadrature data of every element (docs/theory.md (T2.8)-(T2.10)).
// For quadrature point q of element t and basis function phi_i:
//   (r_q, z_q) the physical point, dV_q = w_q |det J_q| 2 pi r_q  [m^3]
//   G_iq = B(phi_i e_phi) = (-d phi_i/dz, d phi_i/dr + phi_i / r)  [1/m]       (T2.2)
// so that B(A)(q) = sum_i a_i G_iq. Elements are isoparametric (P2 geometry for a P2 mesh), so
// curved mid-nodes are allowed. Quadrature points are interior: r_q > 0 always.
#include <cstddef>
#include <vector>

#include <vca/mesh/tri_mesh.hpp>
#include <vca/solver/quadrature.hpp>

namespace vca::solver {

/// Read-only view of one element's quadrature data.
struct ElementGeometry {
  int nb = 0;                 ///< basis functions (3 or 6)
  int nq = 0;                 ///< quadrature points
  const double* r = nullptr;  ///< [nq] r_q [m]
  const double* z = nullptr;  ///< [nq] z_q [m]
  const double* dV = nullptr; ///< [nq] weights incl. 2 pi r [m^3]
  const double* N = nullptr;  ///< [nq * nb] shape values (same for every element)
  const double* G = nullptr;  ///< [nq * nb * 2] (G_r, G_z) of basis i at q: G[(q*nb + i)*2 + c]
};

class GeometryCache {
 public:
  /// Throws vca::SolverError naming the element when an element is inverted or degenerate
  /// (det J <= 0 at a quadrature point).
  GeometryCache(const mesh::TriMesh& mesh, const TriangleRule& rule);

  std::size_t size() const { return n_elem_; }
  int nb() const { return nb_; }
  int nq() const { return nq_; }
  const TriangleRule& rule() const { return rule_; }
  ElementGeometry element(std::size_t t) const;
  /// Volume of element t, sum_q dV_q = 2 pi int r dA [m^3] (exact for straight P1/P2 elements).
  double volume(std::size_t t) const;

 private:
  TriangleRule rule_;
  std::size_t n_elem_ = 0;
  int nb_ = 0, nq_ = 0;
  std::vector<double> r_, z_, dV_, N_, G_;
};

/// Node ids of element t in local basis order (3 for P1, 6 for P2).
inline int element_nodes(const mesh::TriMesh& mesh, std::size_t t, int* out) {
  for (int k = 0; k < 3; ++k) out[k] = mesh.tri[t][static_cast<std::size_t>(k)];
  if (mesh.order == 1) return 3;
  for (int k = 0; k < 3; ++k) out[3 + k] = mesh.tri_mid[t][static_cast<std::size_t>(k)];
  return 6;
}

}  // namespace vca::solver
