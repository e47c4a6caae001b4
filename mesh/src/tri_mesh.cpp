#include <vca/mesh/tri_mesh.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <vca/common/assert.hpp>

namespace vca::mesh {

double TriMesh::area(std::size_t t) const {
  VCA_ASSERT(t < tri.size(), "triangle index out of range");
  const Point& a = nodes[tri[t][0]];
  const Point& b = nodes[tri[t][1]];
  const Point& c = nodes[tri[t][2]];
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
}

double TriMesh::volume(std::size_t t) const { return 2 * std::numbers::pi * std::abs(area(t)) * centroid(t).x(); }

Point TriMesh::centroid(std::size_t t) const {
  VCA_ASSERT(t < tri.size(), "triangle index out of range");
  return (nodes[tri[t][0]] + nodes[tri[t][1]] + nodes[tri[t][2]]) / 3.0;
}

void make_order2(TriMesh& mesh) {
  if (mesh.order == 2) return;
  mesh.nodes.resize(mesh.num_vertices);
  std::map<std::pair<int, int>, int> edge_node;
  auto mid = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = edge_node.find(key);
    if (it != edge_node.end()) return it->second;
    const int id = static_cast<int>(mesh.nodes.size());
    mesh.nodes.push_back(0.5 * (mesh.nodes[a] + mesh.nodes[b]));
    edge_node.emplace(key, id);
    return id;
  };
  mesh.tri_mid.resize(mesh.tri.size());
  for (std::size_t t = 0; t < mesh.tri.size(); ++t) {
    const auto& v = mesh.tri[t];
    mesh.tri_mid[t] = {mid(v[0], v[1]), mid(v[1], v[2]), mid(v[2], v[0])};
  }
  for (auto& e : mesh.boundary) e.mid = edge_node.at(std::minmax(e.v[0], e.v[1]));
  mesh.order = 2;
}

TriMesh tensor_product_mesh(const std::vector<double>& rl, const std::vector<double>& zl,
                            const std::string& region_name, const std::string& material) {
  TriMesh m;
  const int nr = static_cast<int>(rl.size()) - 1, nz = static_cast<int>(zl.size()) - 1;
  auto id = [&](int i, int j) { return j * (nr + 1) + i; };
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nr; ++i) m.nodes.emplace_back(rl[static_cast<std::size_t>(i)], zl[static_cast<std::size_t>(j)]);
  m.num_vertices = m.nodes.size();
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nr; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.tri.push_back({a, b, c});
        m.tri.push_back({a, c, d});
      } else {
        m.tri.push_back({a, b, d});
        m.tri.push_back({b, c, d});
      }
    }
  m.tri_region.assign(m.tri.size(), 0);
  m.regions.push_back({region_name, material, RegionKind::Normal});
  const BoundaryTag left = rl[0] == 0.0 ? BoundaryTag::Axis : BoundaryTag::Outer;
  for (int i = 0; i < nr; ++i) {
    m.boundary.push_back({{id(i, 0), id(i + 1, 0)}, -1, BoundaryTag::Outer});
    m.boundary.push_back({{id(i + 1, nz), id(i, nz)}, -1, BoundaryTag::Outer});
  }
  for (int j = 0; j < nz; ++j) {
    m.boundary.push_back({{id(nr, j), id(nr, j + 1)}, -1, BoundaryTag::Outer});
    m.boundary.push_back({{id(0, j + 1), id(0, j)}, -1, left});
  }
  return m;
}

TriMesh structured_rectangle(const Box& box, int nr, int nz, const std::string& region_name,
                             const std::string& material) {
  std::vector<double> rl, zl;
  for (int i = 0; i <= nr; ++i) rl.push_back(box.r0 + (box.r1 - box.r0) * i / nr);
  for (int j = 0; j <= nz; ++j) zl.push_back(box.z0 + (box.z1 - box.z0) * j / nz);
  return tensor_product_mesh(rl, zl, region_name, material);
}

double min_angle_deg(const TriMesh& mesh) {
  double best = 180.0;
  for (const auto& t : mesh.tri) {
    for (int k = 0; k < 3; ++k) {
      const Point& p = mesh.nodes[t[k]];
      const Point u = mesh.nodes[t[(k + 1) % 3]] - p;
      const Point v = mesh.nodes[t[(k + 2) % 3]] - p;
      const double c = u.dot(v) / (u.norm() * v.norm());
      best = std::min(best, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi);
    }
  }
  return best;
}

}  // namespace vca::mesh
