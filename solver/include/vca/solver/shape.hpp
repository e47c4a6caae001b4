#pragma once
// Lagrange shape functions on the reference triangle (docs/theory.md (T2.8)).
// Local node order as in mesh::TriMesh: v0 v1 v2 (P1), then m01 m12 m20 (P2).
// Barycentrics: l0 = 1 - xi - eta, l1 = xi, l2 = eta.
#include <array>

namespace vca::solver {

inline constexpr int max_nodes = 6;

/// Values and reference derivatives (d/dxi, d/deta) of the @p order (1 or 2) basis at (xi, eta).
struct ShapeValues {
  int n = 0;  ///< 3 or 6
  std::array<double, max_nodes> N{}, dxi{}, deta{};
};
ShapeValues shape_functions(int order, double xi, double eta);

}  // namespace vca::solver
