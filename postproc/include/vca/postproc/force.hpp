#pragma once
// Axial force on the moving part three ways (docs/theory.md section 3.1, (T3.1)-(T3.6)):
//   Lorentz        F_z = -int_coil J_phi B_r dV                     (T3.1) solver::coil_force_z
//   stress tensor  F_z = -int_air (T_rz dg/dr + T_zz dg/dz) dV      (T3.2), weight g (T3.3)-(T3.4)
//   virtual work   F_z = dW'/dx at constant current                 (T3.5)-(T3.6)
// dV = 2 pi r dr dz; T = nu0 (B B^T - |B|^2 I / 2) is Maxwell's stress tensor in air.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/tri_mesh.hpp>
#include <vca/solver/coil_quadrature.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/material_law.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

namespace vca::postproc {

/// Per element: 1 if any point of @p q (a coil's exact cross-section quadrature, window
/// clipped) lies in it. In band mode these are the band elements the window cuts or covers.
std::vector<char> covered_elements(const mesh::TriMesh& mesh, const solver::CoilQuadrature& q);

/// Per element: 1 if the element is "free air" for the stress tensor: a linear law with
/// mu_r = 1 (air, copper, a coil band), no current from any coil of @p sv other than
/// @p driven_coil (whose elements stress_weight() takes as the moving part), not the
/// open-boundary shell (whose fields are the mapped ones). (T3.3)
std::vector<char> free_air_elements(const solver::MagnetostaticSolver& sv, std::size_t driven_coil);

/// The weight function g of the weighted stress tensor (T3.3)-(T3.4): P1 on the mesh vertices,
/// g = 1 on every vertex of the moving part's elements, g = 0 on the vertices of every other
/// non-free element (iron, magnets, other coils, shell), on the outer boundary and farther than
/// the band thickness from the moving part; harmonic (planar Laplace) on the remaining vertices.
struct StressWeight {
  std::vector<double> g;            ///< per mesh vertex [-] (mid-nodes: g is P1 on the vertex triangle)
  std::vector<std::size_t> band;    ///< elements where grad g != 0 (all free air)
  std::size_t free_vertices = 0;    ///< unknowns of the Laplace problem
  bool valid = true;                ///< false if the moving part touches non-air material
  std::string reason;               ///< why not valid
};

/// @param moving elements of the moving part (1 = moving), e.g. covered_elements(driven coil)
/// @param free   free_air_elements()
/// @param band   band thickness [m] (distance from the moving part's bounding box beyond which
///               g = 0); 0 = unlimited (all connected free air, as FEMM)
StressWeight stress_weight(const mesh::TriMesh& mesh, const std::vector<char>& moving, const std::vector<char>& free,
                           double band);

/// (T3.2) F_z = -sum_e in band sum_q dV_q [T_rz(B_q) dg/dr + T_zz(B_q) dg/dz] [N], with the
/// element rule of @p geo (the solver's). NaN if @p w is not valid.
double stress_tensor_force_z(const mesh::TriMesh& mesh, const solver::GeometryCache& geo, const StressWeight& w,
                             const Eigen::VectorXd& A);

/// (T3.6) dy/dx at every x by three-point Lagrange formulas on a non-uniform grid: central
/// (second order) inside, one-sided second order at the two ends; two points: the first-order
/// difference at both; one point: NaN. x strictly increasing.
std::vector<double> derivative_3pt(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace vca::postproc
