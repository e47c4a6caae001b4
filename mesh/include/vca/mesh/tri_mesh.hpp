#pragma once
// The mesh handed to the solver: plain data, no CGAL types.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <vca/mesh/geometry.hpp>

namespace vca::mesh {

enum class BoundaryTag { Axis, Outer };

/// An edge on the domain boundary: vertex ids, mid-node id (order 2, else -1), tag.
struct BoundaryEdge {
  std::array<int, 2> v{};
  int mid = -1;
  BoundaryTag tag = BoundaryTag::Outer;
};

struct MeshRegion {
  std::string name;
  std::string material;
  RegionKind kind = RegionKind::Normal;
};

/// Parameters of the open-boundary shell (BoundaryKind::Open), centred at (0, z_c).
struct ShellGeometry {
  bool present = false;
  double z_c = 0, r_in = 0, r_out = 0;  ///< [m]
};

/// Triangle mesh of the r-z half plane.
/// Nodes: vertices first [0, num_vertices), then edge mid-nodes when order == 2.
/// Local node order of a 6-node triangle: v0 v1 v2, m01 m12 m20 (tri6 = tri + tri_mid).
struct TriMesh {
  std::vector<Point> nodes;                  ///< (r, z) [m]
  std::size_t num_vertices = 0;
  int order = 1;
  std::vector<std::array<int, 3>> tri;       ///< vertex ids, counter-clockwise
  std::vector<std::array<int, 3>> tri_mid;   ///< order 2: mid-nodes of (v0v1, v1v2, v2v0)
  std::vector<int> tri_region;               ///< index into regions
  std::vector<MeshRegion> regions;           ///< Problem regions, then background, then shell
  std::vector<BoundaryEdge> boundary;
  ShellGeometry shell;

  std::size_t num_triangles() const { return tri.size(); }
  std::array<int, 6> tri6(std::size_t t) const {
    return {tri[t][0], tri[t][1], tri[t][2], tri_mid[t][0], tri_mid[t][1], tri_mid[t][2]};
  }
  double area(std::size_t t) const;    ///< [m^2], positive for CCW
  Point centroid(std::size_t t) const;
  /// 2 pi int r dA of the vertex triangle [m^3]: 2 pi |area| r_centroid (Pappus, T1.1).
  double volume(std::size_t t) const;
};

/// Add edge mid-nodes (order 2) to an order-1 mesh; straight-sided elements.
void make_order2(TriMesh& mesh);

/// Tensor-product mesh on the lines r_lines x z_lines (strictly increasing) [m]: each cell split in
/// two triangles with alternating diagonals, one region. Axis tag on r = 0 edges if
/// r_lines[0] == 0, Outer elsewhere.
TriMesh tensor_product_mesh(const std::vector<double>& r_lines, const std::vector<double>& z_lines,
                            const std::string& region_name = "domain", const std::string& material = "air");

/// Structured mesh of a rectangle (for tests): nr x nz cells, each split in two triangles
/// (alternating diagonals), one region. Axis tag on r = 0 edges if r0 == 0, Outer elsewhere.
TriMesh structured_rectangle(const Box& box, int nr, int nz, const std::string& region_name = "domain",
                             const std::string& material = "air");

/// Minimum interior angle over all triangles [deg].
double min_angle_deg(const TriMesh& mesh);

}  // namespace vca::mesh
