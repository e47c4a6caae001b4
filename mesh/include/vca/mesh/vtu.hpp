#pragma once
// VTK XML unstructured grid (.vtu, ASCII) for ParaView: linear or quadratic triangles, with named
// point and cell fields. Coordinates are written in millimetres (r -> x, z -> y), as users view them.
#include <ostream>
#include <string>
#include <vector>

#include <vca/mesh/tri_mesh.hpp>

namespace vca::mesh {

struct VtuField {
  std::string name;
  int components = 1;          ///< 1 or 3
  std::vector<double> values;  ///< size = components x (nodes or cells)
};

/// @param point_fields one value per node (all nodes, including mid-nodes when order 2)
/// @param cell_fields  one value per triangle; "region" is always added
void write_vtu(std::ostream& out, const TriMesh& mesh, const std::vector<VtuField>& point_fields = {},
               const std::vector<VtuField>& cell_fields = {});

}  // namespace vca::mesh
