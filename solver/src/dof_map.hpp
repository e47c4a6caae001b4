#pragma once
// Degrees of freedom and boundary values (docs/theory.md (T2.1), (T2.4)).
//   Axis: A = 0 on every node of an Axis edge and every node with r = 0.
//   Outer: Dirichlet / Open: A = 0;  UniformField: A = B0 r / 2 (uniform B_z = B0).
// Free nodes are numbered in node order (deterministic).
#include <vector>

#include <vca/mesh/problem.hpp>
#include <vca/mesh/tri_mesh.hpp>

namespace vca::solver {

struct DofMap {
  std::vector<int> dof;             ///< per node: free index, or -1 if constrained
  std::vector<int> node;            ///< per free index: node id
  std::vector<bool> outer;          ///< per node: on the outer boundary (value from BoundarySpec)
  std::size_t num_free() const { return node.size(); }
};

DofMap build_dof_map(const mesh::TriMesh& mesh);

/// Prescribed nodal values for @p boundary (0 on free nodes) [Wb/m].
std::vector<double> boundary_values(const mesh::TriMesh& mesh, const DofMap& dofs, const mesh::BoundarySpec& boundary);

}  // namespace vca::solver
