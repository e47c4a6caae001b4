#include <vca/postproc/nodal_field.hpp>

#include <vca/common/assert.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/shape.hpp>

#include <cmath>
#include <vector>

namespace vca::postproc {

namespace {
// Reference coordinates of the local nodes v0 v1 v2 m01 m12 m20.
constexpr double node_xi[6] = {0, 1, 0, 0.5, 0.5, 0};
constexpr double node_eta[6] = {0, 0, 1, 0, 0.5, 0.5};
}  // namespace

std::vector<Eigen::Vector2d> element_node_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A) {
  const int nb = mesh.order == 2 ? 6 : 3;
  VCA_ASSERT(static_cast<std::size_t>(A.size()) == mesh.nodes.size(), "A has one value per mesh node");
  std::vector<Eigen::Vector2d> out(mesh.num_triangles() * static_cast<std::size_t>(nb));
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < nb; ++k)
      out[t * static_cast<std::size_t>(nb) + static_cast<std::size_t>(k)] =
          solver::flux_density_at(mesh, A, solver::ElementPoint{t, node_xi[k], node_eta[k]});
  return out;
}

// (T3.14) volume-weighted nodal averaging.
NodalB recover_nodal_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A) {
  const int nb = mesh.order == 2 ? 6 : 3;
  const std::vector<Eigen::Vector2d> eB = element_node_B(mesh, A);
  std::vector<Eigen::Vector2d> sum(mesh.nodes.size(), Eigen::Vector2d(0, 0));
  std::vector<double> wsum(mesh.nodes.size(), 0.0);
  int nodes[solver::max_nodes] = {};
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    solver::element_nodes(mesh, t, nodes);
    const double V = mesh.volume(t);  // V_e of the straight vertex triangle (T1.1)
    for (int k = 0; k < nb; ++k) {
      const auto n = static_cast<std::size_t>(nodes[k]);
      sum[n] += V * eB[t * static_cast<std::size_t>(nb) + static_cast<std::size_t>(k)];
      wsum[n] += V;
    }
  }
  NodalB out;
  out.B.resize(mesh.nodes.size(), Eigen::Vector2d(0, 0));
  out.B_abs.resize(mesh.nodes.size(), 0.0);
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    if (wsum[n] > 0) out.B[n] = sum[n] / wsum[n];
    out.B_abs[n] = out.B[n].norm();
  }
  return out;
}

// (T3.14) per region: the node's weighted sum is kept per (region, node) pair. The pairs of a
// node are a short chain (a node touches few regions) instead of a map: the sums are added in
// triangle order either way, so the result is the same to the last bit, without the map's
// allocations (a few ms per call on the paper mesh, once per frame of `vca sweep --render`).
std::vector<Eigen::Vector2d> region_recovered_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A) {
  const int nb = mesh.order == 2 ? 6 : 3;
  const std::vector<Eigen::Vector2d> eB = element_node_B(mesh, A);
  struct Slot {
    int region;
    int next;  ///< next slot of the same node, -1 at the end
    Eigen::Vector2d sum;
    double weight;
  };
  std::vector<int> head(mesh.nodes.size(), -1);
  std::vector<Slot> slots;
  slots.reserve(mesh.nodes.size() + mesh.nodes.size() / 4);
  std::vector<int> slot_of(eB.size());
  int nodes[solver::max_nodes] = {};
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    solver::element_nodes(mesh, t, nodes);
    const double V = mesh.volume(t);
    const int region = mesh.tri_region[t];
    VCA_ASSERT(region >= 0 && static_cast<std::size_t>(region) < mesh.regions.size(), "region index out of range");
    for (int k = 0; k < nb; ++k) {
      const auto n = static_cast<std::size_t>(nodes[k]);
      int s = head[n];
      while (s >= 0 && slots[static_cast<std::size_t>(s)].region != region) s = slots[static_cast<std::size_t>(s)].next;
      if (s < 0) {
        s = static_cast<int>(slots.size());
        slots.push_back({region, head[n], Eigen::Vector2d(0, 0), 0.0});
        head[n] = s;
      }
      Slot& a = slots[static_cast<std::size_t>(s)];
      const std::size_t i = t * static_cast<std::size_t>(nb) + static_cast<std::size_t>(k);
      a.sum += V * eB[i];
      a.weight += V;
      slot_of[i] = s;
    }
  }
  std::vector<Eigen::Vector2d> out(eB.size());
  for (std::size_t i = 0; i < eB.size(); ++i) {
    const Slot& a = slots[static_cast<std::size_t>(slot_of[i])];
    out[i] = a.sum / a.weight;
  }
  return out;
}

std::vector<double> flux_function(const mesh::TriMesh& mesh, const Eigen::VectorXd& A) {
  VCA_ASSERT(static_cast<std::size_t>(A.size()) == mesh.nodes.size(), "A has one value per mesh node");
  std::vector<double> out(mesh.nodes.size());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) out[n] = mesh.nodes[n].x() * A[static_cast<Eigen::Index>(n)];
  return out;
}

}  // namespace vca::postproc
