#pragma once
// Nodal fields for plots and the renderer (docs/theory.md (T3.14)).
//   recovered B at every node (vertices and P2 mid-nodes): the volume-weighted mean, over the
//     elements sharing the node, of each element's own value of B_h at that node,
//       B_n = sum_e V_e B_h|e(x_n) / sum_e V_e,   V_e = 2 pi int_e r dA,
//     a smooth (continuous) field for colouring; across material interfaces it averages the
//     jump of the tangential B (use element_node_B for region-wise colouring);
//   flux function r A_phi at every node [Wb/rad]: constant along field lines; its contours are the
//     flux lines (2 pi r A is the flux through the circle of radius r at that height).
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/tri_mesh.hpp>

namespace vca::postproc {

struct NodalB {
  std::vector<Eigen::Vector2d> B;  ///< (B_r, B_z) per node [T]
  std::vector<double> B_abs;       ///< |B| per node (norm of the recovered vector) [T]
};

/// Recovered nodal B (T3.14) for every node of @p mesh (P1 or P2).
NodalB recover_nodal_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A);

/// B_h of element t evaluated at its own local nodes: out[t * nb + k], nb = 3 (P1) or 6 (P2),
/// local order v0 v1 v2 m01 m12 m20 [T]. Discontinuous across elements.
std::vector<Eigen::Vector2d> element_node_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A);

/// Region-wise recovery (T3.14) per element node, in element_node_B's layout (t * nb + k): at
/// node k of element t the volume-weighted mean of B_h at that node over the elements of t's
/// region sharing it. Continuous inside each region, discontinuous across regions (B_t jumps by
/// mu_r at iron surfaces): what the renderer colours.
std::vector<Eigen::Vector2d> region_recovered_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A);

/// psi = r A_phi at every node [Wb/rad] (T3.14).
std::vector<double> flux_function(const mesh::TriMesh& mesh, const Eigen::VectorXd& A);

}  // namespace vca::postproc
