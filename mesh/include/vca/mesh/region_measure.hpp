#pragma once
// Area and volume of revolution of each mesh region, summed over its triangles.
#include <vector>

#include <vca/mesh/tri_mesh.hpp>

namespace vca::mesh {

struct RegionMeasure {
  std::size_t triangles = 0;
  double area = 0;    ///< [m^2]
  double volume = 0;  ///< 2 pi int r dA [m^3]
};

/// Per region of @p mesh (same indexing as TriMesh::regions). For a straight-sided triangle
/// int r dA = A (r0 + r1 + r2) / 3 exactly (r is linear), so volumes of straight-edged regions
/// are exact up to round-off.
std::vector<RegionMeasure> measure_regions(const TriMesh& mesh);

}  // namespace vca::mesh
