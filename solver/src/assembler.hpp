#pragma once
// Global assembly of the Newton Jacobian and the internal force (docs/theory.md (T2.12)-(T2.13)).
// The sparsity pattern (upper triangle, compressed columns, free dofs only) and the position of
// every element-matrix entry in it are computed once per mesh; linear elements keep their element
// matrix (it does not change between Newton steps, sweep positions or currents); only nonlinear
// elements are re-evaluated. No allocation in the element loops. Serial: deterministic.
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/tri_mesh.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/material_law.hpp>

#include "dof_map.hpp"

namespace vca::solver {

class Assembler {
 public:
  Assembler(const mesh::TriMesh& mesh, const std::vector<MaterialLaw>& laws, const GeometryCache& geo,
            const DofMap& dofs);

  int n() const { return static_cast<int>(dofs_.num_free()); }
  const std::vector<int>& colptr() const { return colptr_; }
  const std::vector<int>& rowind() const { return rowind_; }
  std::size_t nnz() const { return rowind_.size(); }
  bool all_linear() const { return nonlinear_.empty(); }

  /// Jacobian K(A) (T2.13) into @p values (nnz entries). @p A: nodal values (all nodes).
  void jacobian(const Eigen::VectorXd& A, std::vector<double>& values) const;
  /// Frozen matrix (T2.22): linear elements as they are, nonlinear elements with nu_q given per
  /// quadrature point (element-major, nq per element; only nonlinear elements are read).
  void frozen_matrix(const std::vector<double>& nu_q, std::vector<double>& values) const;
  /// Internal force f_i = sum_e r_e(A) (T2.12) for all nodes, magnet remanence EXCLUDED (it is in
  /// the load vector, see magnet_load()).
  void internal_force(const Eigen::VectorXd& A, Eigen::VectorXd& f) const;
  /// Remanence load int nu_m Br d . G_i dV (nodal).
  Eigen::VectorXd magnet_load() const;
  /// Recompute the cached element matrices of the linear elements after the geometry (the
  /// GeometryCache held by reference) changed; the pattern is kept.
  void refresh_linear_elements();

 private:
  const mesh::TriMesh& mesh_;
  const std::vector<MaterialLaw>& laws_;
  const GeometryCache& geo_;
  const DofMap& dofs_;
  int nb_ = 3;
  std::vector<int> colptr_, rowind_;
  std::vector<int> nodes_;              ///< nb per element
  std::vector<int> pos_;                ///< nb*nb per element: value index of (a, b), -1 if not stored
  std::vector<std::size_t> linear_, nonlinear_;
  std::vector<double> Ke_;              ///< nb*nb per element (linear elements only; others unused)
};

}  // namespace vca::solver
