#pragma once
// Meshes and problems built in code for the solver tests (no CGAL): tensor-product meshes with
// arbitrary (graded) coordinate lines, regions assigned by element centroid.
#include <string>
#include <vector>

#include <vca/mesh/problem.hpp>
#include <vca/mesh/tri_mesh.hpp>

namespace vca::test {

/// Tensor mesh on the given coordinate lines (ascending), cells split along alternating diagonals.
/// Axis tag on r = 0 edges when r_lines[0] == 0, Outer on the rest of the boundary.
mesh::TriMesh tensor_mesh(const std::vector<double>& r_lines, const std::vector<double>& z_lines, int order);

/// Lines from a to b: uniform with spacing <= h inside every [lo, hi] of @p fine, and growing
/// geometrically by @p growth (capped at hmax) away from them. @p fine boundaries are lines.
std::vector<double> graded_lines(double a, double b, const std::vector<std::pair<double, double>>& fine, double h,
                                 double growth, double hmax);

/// mesh.regions = problem regions, then the background "air"; tri_region by centroid (first
/// region polygon containing it, else background).
void assign_regions(mesh::TriMesh& mesh, const mesh::Problem& problem);

/// A Problem with rectangular regions; materials: air (mu_r 1) plus @p extra.
struct BoxRegion {
  std::string name, material;
  mesh::Box box;
};
mesh::Problem make_problem(const std::vector<BoxRegion>& regions, const std::vector<mesh::MaterialSpec>& extra = {});

mesh::MaterialSpec linear_material(const std::string& name, double mu_r);
mesh::MaterialSpec magnet_material(const std::string& name, double Br, double mu_r);
/// FEMM's steel 1010 table (cases/materials/steel_1010_bh.csv).
mesh::MaterialSpec steel_1010();

}  // namespace vca::test
