#pragma once
// Evaluation of the discrete potential and flux density (docs/theory.md (T2.2), (T2.20)).
//   A_h(x) = sum_i a_i phi_i(x),  B_h = (-dA_h/dz, dA_h/dr + A_h / r)
// On the axis (r = 0, where A_h = 0) the limit A_h / r -> dA_h/dr is used: B_z = 2 dA_h/dr.
// In the open-boundary shell the values are those of the computational (mapped) field, not the
// physical field at the image point.
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <vca/mesh/tri_mesh.hpp>

namespace vca::solver {

/// A point located in an element: element index and reference coordinates.
struct ElementPoint {
  std::size_t element = 0;
  double xi = 0, eta = 0;
};

/// A_h at reference point (xi, eta) of element @p t [Wb/m]. @p A holds all nodal values.
double potential_at(const mesh::TriMesh& mesh, const Eigen::VectorXd& A, const ElementPoint& p);
/// B_h = (B_r, B_z) at reference point (xi, eta) of element @p t [T].
Eigen::Vector2d flux_density_at(const mesh::TriMesh& mesh, const Eigen::VectorXd& A, const ElementPoint& p);
/// Physical point (r, z) of a reference point [m].
mesh::Point physical_point(const mesh::TriMesh& mesh, const ElementPoint& p);

/// Volume average (2 pi r weighted) of B_h over element t [T]: int_t B dV / int_t dV (T2.20),
/// by a degree-4 rule (exact for straight P1/P2 elements away from the axis; on elements
/// touching the axis the 1/r term is integrated to quadrature accuracy).
Eigen::Vector2d element_average_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A, std::size_t t);
/// element_average_B for every element.
std::vector<Eigen::Vector2d> element_average_B(const mesh::TriMesh& mesh, const Eigen::VectorXd& A);

/// Finds the element containing a physical point (bucket grid over element bounding boxes;
/// straight-sided element test, then a Newton inversion for curved P2 elements).
class PointLocator {
 public:
  explicit PointLocator(const mesh::TriMesh& mesh);
  /// The element containing @p x and its reference coordinates, or nothing if outside the mesh.
  std::optional<ElementPoint> locate(const mesh::Point& x) const;

 private:
  const mesh::TriMesh& mesh_;
  double r0_ = 0, z0_ = 0, dr_ = 1, dz_ = 1;
  int nr_ = 1, nz_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

/// Convenience: B_h at a physical point [T]; throws std::out_of_range if outside the mesh.
Eigen::Vector2d flux_density_at(const mesh::TriMesh& mesh, const PointLocator& locator,
                                const Eigen::VectorXd& A, const mesh::Point& x);

}  // namespace vca::solver
