#pragma once
// Quadrature over a coil's cross-section (docs/theory.md (T2.19), (T2.21)).
// A coil without a window covers its region's elements; a coil with a window (a box inside a
// band region) covers the exact intersection polygons of the band's triangles with the box
// (Sutherland-Hodgman clipping, fan triangulation, a Gauss rule on each piece). Integrals of
// polynomials of degree <= rule degree - 1 in the element (times r) are exact on straight
// elements: with the default degree 4, the P2 load int J phi_i dV, the flux linkage
// int 2 pi r A dA and the force int J B_r dV are all exact.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/problem.hpp>
#include <vca/mesh/tri_mesh.hpp>
#include <vca/solver/field.hpp>

namespace vca::solver {

struct CoilPoint {
  ElementPoint at;  ///< element and reference coordinates
  double dV = 0;    ///< weight incl. 2 pi r [m^3]
};

struct CoilQuadrature {
  std::vector<CoilPoint> points;
  double area = 0;    ///< sum of the covered cross-section [m^2] (= window or region area)
  double volume = 0;  ///< sum of dV = 2 pi int r dA [m^3]
};

/// The coil rule's degree for elements of order @p order: max(4, order + 2), exact for the P2 load,
/// flux linkage and force (T2.19). The one rule: the solver's coil loads and the sweep's
/// zero-current linkages (psi_magnet, k_B exact) both use it.
int coil_quadrature_degree(int order);

/// Throws vca::SolverError if a window cuts a curved (non-affine) element.
CoilQuadrature coil_quadrature(const mesh::TriMesh& mesh, const mesh::Coil& coil, int degree = 4);

/// Intersection of a triangle with a box (convex polygon, CCW; empty if disjoint) [m].
std::vector<mesh::Point> clip_triangle(const mesh::Point& a, const mesh::Point& b, const mesh::Point& c,
                                       const mesh::Box& box);

/// Flux linkage psi = N / A_coil int_coil 2 pi r A dA [Wb] (T2.21).
double coil_flux_linkage(const mesh::TriMesh& mesh, const CoilQuadrature& q, const mesh::Coil& coil,
                         const Eigen::VectorXd& A);
/// Lorentz force F_z = -int_coil J_phi B_r dV [N], J_phi = N I / A_coil (e_phi x e_r = -e_z) (T2.21).
double coil_force_z(const mesh::TriMesh& mesh, const CoilQuadrature& q, const mesh::Coil& coil,
                    const Eigen::VectorXd& A);

}  // namespace vca::solver
