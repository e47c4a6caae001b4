#pragma once
// Quadrature on the reference triangle {xi >= 0, eta >= 0, xi + eta <= 1} (area 1/2) and on [-1, 1].
// docs/theory.md (T2.9): which rule the assembly uses and why it is enough.
#include <vector>

namespace vca::solver {

/// One quadrature point on the reference triangle; weights of a rule sum to 1/2.
struct QuadPoint {
  double xi = 0, eta = 0, w = 0;
};

/// A rule exact for all polynomials of total degree <= degree.
struct TriangleRule {
  int degree = 0;
  std::vector<QuadPoint> points;
};

/// Symmetric Gauss rules with positive weights and interior points (never on an edge, so never
/// on the axis r = 0): degree 1 (1 point), 2 (3), 4 (6, Dunavant), 5 (7, Radon), 6 (12, Dunavant).
/// A requested degree without its own rule gets the next higher one (3 -> 4). Degrees above 6
/// use the collapsed Gauss-Legendre product rule. Throws std::invalid_argument for degree < 1.
const TriangleRule& triangle_rule(int degree);

/// Gauss-Legendre rule with @p n points on [-1, 1] (nodes ascending), exact to degree 2n - 1.
struct LineRule {
  std::vector<double> x, w;
};
LineRule gauss_legendre(int n);

/// Collapsed (Duffy) product of two n-point Gauss-Legendre rules: exact to degree 2n - 2 on the
/// triangle, all points interior. Used for error norms and reference integrals in tests.
TriangleRule collapsed_rule(int n);

}  // namespace vca::solver
