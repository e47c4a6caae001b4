// Nodal fields for the renderer (docs/theory.md (T3.14)): the recovered nodal B reproduces
// fields of the discrete space exactly, and the flux function is r A.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <vca/postproc/nodal_field.hpp>

using namespace vca;
using namespace vca::postproc;

namespace {
mesh::TriMesh jittered_p2_mesh() {
  mesh::TriMesh m = mesh::structured_rectangle({0, 0.02, -0.01, 0.01}, 8, 8);
  // Move interior vertices off the grid (deterministic), then add straight mid-nodes.
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    auto& p = m.nodes[n];
    if (p.x() > 1e-9 && p.x() < 0.02 - 1e-9 && std::abs(p.y()) < 0.01 - 1e-9)
      p += 0.3e-3 * mesh::Point(std::sin(3.0 * static_cast<double>(n)), std::cos(5.0 * static_cast<double>(n)));
  }
  mesh::make_order2(m);
  return m;
}
}  // namespace

TEST(NodalField, RecoveryIsExactForFieldsOfTheSpace) {
  const mesh::TriMesh m = jittered_p2_mesh();
  // A = c r^2 + B0 r / 2: B = (0, 3 c r + B0), linear, in the P2 space: every element's value at
  // a node is exact, so is any weighted mean of them, on the axis included (B_z = 2 dA/dr there).
  const double c = 40.0, B0 = 0.3;
  Eigen::VectorXd A(static_cast<Eigen::Index>(m.nodes.size()));
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    A[static_cast<Eigen::Index>(n)] = c * m.nodes[n].x() * m.nodes[n].x() + 0.5 * B0 * m.nodes[n].x();
  const NodalB nb = recover_nodal_B(m, A);
  ASSERT_EQ(nb.B.size(), m.nodes.size());
  double err = 0;
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const Eigen::Vector2d ref(0, 3 * c * m.nodes[n].x() + B0);
    err = std::max(err, (nb.B[n] - ref).norm());
    EXPECT_NEAR(nb.B_abs[n], ref.norm(), 1e-9);
  }
  EXPECT_LT(err, 1e-9);
  const auto eB = element_node_B(m, A);
  ASSERT_EQ(eB.size(), 6 * m.num_triangles());
  const auto rB = region_recovered_B(m, A);
  ASSERT_EQ(rB.size(), eB.size());
  for (std::size_t i = 0; i < rB.size(); ++i) EXPECT_LT((rB[i] - eB[i]).norm(), 1e-9);
  const auto psi = flux_function(m, A);
  for (std::size_t n = 0; n < m.nodes.size(); ++n) EXPECT_DOUBLE_EQ(psi[n], m.nodes[n].x() * A[static_cast<Eigen::Index>(n)]);
}

TEST(NodalField, RecoveryAveragesAJumpWithVolumeWeights) {
  // One nonzero nodal value on a P1 mesh: B jumps between the elements around that node, and the
  // recovered value there is the mean of the elements' values with weights V_e = 2 pi A_e r_e.
  mesh::TriMesh m = mesh::structured_rectangle({0.01, 0.02, 0, 0.01}, 2, 2);
  Eigen::VectorXd A = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.nodes.size()));
  A[4] = 1e-3;  // the centre node
  const NodalB nb = recover_nodal_B(m, A);
  const auto eB = element_node_B(m, A);
  Eigen::Vector2d sum(0, 0);
  double w = 0;
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k)
      if (m.tri[t][static_cast<std::size_t>(k)] == 4) {
        const mesh::Point c = m.centroid(t);
        const double V = std::abs(m.area(t)) * c.x();
        sum += V * eB[t * 3 + static_cast<std::size_t>(k)];
        w += V;
      }
  EXPECT_LT((nb.B[4] - sum / w).norm(), 1e-12 * (sum / w).norm());
}

TEST(NodalField, RegionRecoveryIsContinuousInsideAndJumpsAcrossRegions) {
  // Two regions (r < 15 mm and r > 15 mm) on a P1 mesh, a P1 field with kinks everywhere: at a
  // node on the interface each side gets the mean of its own elements only; inside a region all
  // elements around a node get the same value.
  mesh::TriMesh m = mesh::structured_rectangle({0.01, 0.02, 0, 0.01}, 4, 4);
  m.regions.push_back({"right", "air", mesh::RegionKind::Normal});
  for (std::size_t t = 0; t < m.num_triangles(); ++t) m.tri_region[t] = m.centroid(t).x() > 0.015 ? 1 : 0;
  Eigen::VectorXd A(static_cast<Eigen::Index>(m.nodes.size()));
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    A[static_cast<Eigen::Index>(n)] = 1e-3 * std::sin(300.0 * m.nodes[n].x()) * std::cos(200.0 * m.nodes[n].y());
  const auto rB = region_recovered_B(m, A);
  std::map<std::pair<int, int>, Eigen::Vector2d> seen;
  bool jump = false;
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const auto key = std::make_pair(m.tri_region[t], m.tri[t][k]);
      const auto it = seen.find(key);
      if (it == seen.end()) seen.emplace(key, rB[t * 3 + k]);
      else EXPECT_LT((it->second - rB[t * 3 + k]).norm(), 1e-15);
    }
  for (const auto& [key, b] : seen) {
    const auto other = seen.find({1 - key.first, key.second});
    if (other != seen.end() && (other->second - b).norm() > 1e-6) jump = true;
  }
  EXPECT_TRUE(jump);
}
