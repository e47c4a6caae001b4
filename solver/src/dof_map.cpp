#include "dof_map.hpp"

#include <algorithm>
#include <cmath>

namespace vca::solver {

DofMap build_dof_map(const mesh::TriMesh& mesh) {
  const std::size_t nn = mesh.nodes.size();
  DofMap d;
  std::vector<bool> fixed(nn, false);
  d.outer.assign(nn, false);
  double extent = 0;
  for (const auto& p : mesh.nodes) extent = std::max({extent, std::abs(p.x()), std::abs(p.y())});
  const double tol = 1e-12 * extent;
  for (std::size_t i = 0; i < nn; ++i)
    if (mesh.nodes[i].x() <= tol) fixed[i] = true;
  for (const auto& e : mesh.boundary) {
    for (const int v : {e.v[0], e.v[1], e.mid}) {
      if (v < 0) continue;
      const auto vs = static_cast<std::size_t>(v);
      fixed[vs] = true;
      if (e.tag == mesh::BoundaryTag::Outer) d.outer[vs] = true;
    }
  }
  d.dof.assign(nn, -1);
  for (std::size_t i = 0; i < nn; ++i)
    if (!fixed[i]) {
      d.dof[i] = static_cast<int>(d.node.size());
      d.node.push_back(static_cast<int>(i));
    }
  return d;
}

std::vector<double> boundary_values(const mesh::TriMesh& mesh, const DofMap& dofs, const mesh::BoundarySpec& boundary) {
  std::vector<double> g(mesh.nodes.size(), 0.0);
  if (boundary.kind == mesh::BoundaryKind::UniformField)
    for (std::size_t i = 0; i < g.size(); ++i)
      if (dofs.outer[i] && mesh.nodes[i].x() > 0) g[i] = 0.5 * boundary.B0 * mesh.nodes[i].x();
  return g;
}

}  // namespace vca::solver
