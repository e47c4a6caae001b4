#pragma once
// CGAL constrained Delaunay meshing of a Problem (docs/theory.md, "Mesh").
#include <vca/mesh/problem.hpp>
#include <vca/mesh/tri_mesh.hpp>

namespace vca::mesh {

struct MeshStats {
  std::size_t triangles = 0, nodes = 0, vertices = 0;
  double min_angle_deg = 0;
  double seconds = 0;
};

/// Mesh the problem's regions plus the background air out to the far boundary (and the shell for
/// an open boundary). Every triangle carries its region index (TriMesh::regions: the problem's
/// regions in order, then "air" (Background), then "shell" (Shell) if present).
/// Order 2 adds mid-edge nodes. Throws InputError for overlapping or self-intersecting regions.
TriMesh generate_mesh(const Problem& problem, MeshStats* stats = nullptr);

}  // namespace vca::mesh
