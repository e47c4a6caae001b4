#include <vca/solver/shape.hpp>

namespace vca::solver {

// P1: N_i = l_i. P2: vertices N_i = l_i (2 l_i - 1), edges N_ij = 4 l_i l_j.
ShapeValues shape_functions(int order, double xi, double eta) {
  ShapeValues s;
  const double l0 = 1 - xi - eta, l1 = xi, l2 = eta;
  if (order == 1) {
    s.n = 3;
    s.N = {l0, l1, l2, 0, 0, 0};
    s.dxi = {-1, 1, 0, 0, 0, 0};
    s.deta = {-1, 0, 1, 0, 0, 0};
    return s;
  }
  s.n = 6;
  s.N = {l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), 4 * l0 * l1, 4 * l1 * l2, 4 * l2 * l0};
  // dl0/dxi = -1, dl1/dxi = 1, dl2/dxi = 0; dl0/deta = -1, dl1/deta = 0, dl2/deta = 1.
  s.dxi = {-(4 * l0 - 1), 4 * l1 - 1, 0, 4 * (l0 - l1), 4 * l2, -4 * l2};
  s.deta = {-(4 * l0 - 1), 0, 4 * l2 - 1, -4 * l1, 4 * l1, 4 * (l0 - l2)};
  return s;
}

}  // namespace vca::solver
