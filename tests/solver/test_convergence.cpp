// Manufactured solution (docs/validation.md "Solver", docs/theory.md (T2.12)):
//   A = r (1 - r^2) sin(pi z) on [0, 1] m x [0, 1] m, uniform nu = 1/mu0, A = 0 on the boundary,
//   J_phi = -nu (d2A/dr2 + (1/r) dA/dr - A/r^2 + d2A/dz2) = nu (8 r + pi^2 r (1 - r^2)) sin(pi z).
// Measured orders on 4 structured meshes (alternating diagonals: elements with an edge on the
// axis and elements with only a vertex there): |A - A_h|_L2 ~ h^(p+1), |B - B_h|_L2 ~ h^p,
// asserted within +-0.2 of theory, with the default quadrature (T2.9).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <vca/common/constants.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/magnetostatic_solver.hpp>
#include <vca/solver/quadrature.hpp>

#include "test_meshes.hpp"

using namespace vca;
using namespace vca::solver;
using std::numbers::pi;

namespace {

double A_exact(double r, double z) { return r * (1 - r * r) * std::sin(pi * z); }
Eigen::Vector2d B_exact(double r, double z) {
  return {-pi * r * (1 - r * r) * std::cos(pi * z), (2 - 4 * r * r) * std::sin(pi * z)};
}

struct Errors {
  double A = 0, B = 0;
};

Errors solve_and_measure(int order, int n, int qdeg) {
  auto pb = test::make_problem({{"domain", "air", {0, 1, 0, 1}}});
  pb.finalise("mms");
  mesh::TriMesh m = mesh::structured_rectangle({0, 1, 0, 1}, n, n);
  if (order == 2) mesh::make_order2(m);
  test::assign_regions(m, pb);
  SolverOptions opt;
  opt.quadrature_degree = qdeg;
  MagnetostaticSolver s(pb, m, opt);
  const double nu = common::constants::nu0;
  s.set_body_source([nu](double r, double z) { return nu * (8 * r + pi * pi * r * (1 - r * r)) * std::sin(pi * z); });
  const Solution sol = s.solve();
  // Error norms with a degree-14 collapsed rule, dV = 2 pi r dA.
  const TriangleRule& rule = collapsed_rule(8);
  Errors e;
  for (std::size_t t = 0; t < m.num_triangles(); ++t) {
    const double area = m.area(t);
    for (const auto& q : rule.points) {
      const ElementPoint p{t, q.xi, q.eta};
      const mesh::Point x = physical_point(m, p);
      const double dV = q.w * 2 * area * 2 * pi * x.x();
      e.A += dV * std::pow(potential_at(m, sol.A, p) - A_exact(x.x(), x.y()), 2);
      e.B += dV * (flux_density_at(m, sol.A, p) - B_exact(x.x(), x.y())).squaredNorm();
    }
  }
  e.A = std::sqrt(e.A);
  e.B = std::sqrt(e.B);
  return e;
}

void check_orders(int order, const std::vector<int>& ns, int qdeg) {
  std::vector<Errors> errs;
  for (int n : ns) errs.push_back(solve_and_measure(order, n, qdeg));
  for (std::size_t k = 0; k < ns.size(); ++k)
    std::printf("P%d q%d n = %3d  |A - Ah| = %.4e  |B - Bh| = %.4e\n", order, qdeg, ns[k], errs[k].A, errs[k].B);
  // Least-squares slope of log(err) against log(h) over the last three meshes.
  auto slope = [&](auto get) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const std::size_t k0 = ns.size() - 3;
    for (std::size_t k = k0; k < ns.size(); ++k) {
      const double x = std::log(1.0 / ns[k]), y = std::log(get(errs[k]));
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    return (3 * sxy - sx * sy) / (3 * sxx - sx * sx);
  };
  const double pA = slope([](const Errors& e) { return e.A; });
  const double pB = slope([](const Errors& e) { return e.B; });
  std::printf("P%d q%d measured orders: A %.3f (theory %d), B %.3f (theory %d)\n", order, qdeg, pA, order + 1, pB, order);
  EXPECT_NEAR(pA, order + 1, 0.2);
  EXPECT_NEAR(pB, order, 0.2);
}

}  // namespace

TEST(ManufacturedSolution, ConvergenceOrdersP1) { check_orders(1, {8, 16, 32, 64}, 0); }
TEST(ManufacturedSolution, ConvergenceOrdersP2) { check_orders(2, {4, 8, 16, 32}, 0); }

TEST(ManufacturedSolution, DefaultQuadratureIsNotTheLimitingError) {
  // (T2.9): a higher-degree rule changes the errors by a negligible fraction.
  for (int order : {1, 2}) {
    const int n = order == 1 ? 32 : 16;
    const Errors d = solve_and_measure(order, n, 0), h = solve_and_measure(order, n, 6);
    std::printf("P%d n = %d: |A - Ah| default %.6e, degree 6 %.6e; |B - Bh| %.6e, %.6e\n", order, n, d.A, h.A, d.B, h.B);
    EXPECT_NEAR(d.A, h.A, 1e-3 * h.A);
    EXPECT_NEAR(d.B, h.B, 1e-3 * h.B);
  }
}
