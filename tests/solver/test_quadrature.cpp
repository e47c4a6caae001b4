// Quadrature rules: exactness monomial by monomial (int_T xi^a eta^b = a! b! / (a + b + 2)!),
// interior points (never on the axis), positive weights.
#include <gtest/gtest.h>

#include <cmath>

#include <vca/solver/quadrature.hpp>
#include <vca/solver/shape.hpp>

using namespace vca::solver;

namespace {
double exact_monomial(int a, int b) { return std::tgamma(a + 1) * std::tgamma(b + 1) / std::tgamma(a + b + 3); }
}  // namespace

class RuleExactness : public ::testing::TestWithParam<int> {};

TEST_P(RuleExactness, IntegratesEveryMonomialUpToItsDegree) {
  const int degree = GetParam();
  const TriangleRule& rule = triangle_rule(degree);
  EXPECT_GE(rule.degree, degree);
  for (const auto& q : rule.points) {
    EXPECT_GT(q.w, 0);
    EXPECT_GT(q.xi, 0);
    EXPECT_GT(q.eta, 0);
    EXPECT_LT(q.xi + q.eta, 1);
  }
  for (int a = 0; a <= rule.degree; ++a)
    for (int b = 0; a + b <= rule.degree; ++b) {
      double s = 0;
      for (const auto& q : rule.points) s += q.w * std::pow(q.xi, a) * std::pow(q.eta, b);
      EXPECT_NEAR(s, exact_monomial(a, b), 1e-15) << "xi^" << a << " eta^" << b;
    }
}
INSTANTIATE_TEST_SUITE_P(Degrees, RuleExactness, ::testing::Values(1, 2, 3, 4, 5, 6, 8, 12));

TEST(RuleExactness, Degree6RuleIsNotExactForDegree7) {
  // Guards against a test that could not fail: some degree-7 monomial is missed.
  const TriangleRule& rule = triangle_rule(6);
  double worst = 0;
  for (int a = 0; a <= 7; ++a) {
    double s = 0;
    for (const auto& q : rule.points) s += q.w * std::pow(q.xi, a) * std::pow(q.eta, 7 - a);
    worst = std::max(worst, std::abs(s - exact_monomial(a, 7 - a)));
  }
  EXPECT_GT(worst, 1e-8);
}

TEST(GaussLegendre, ExactToDegree2nMinus1) {
  for (int n = 1; n <= 12; ++n) {
    const LineRule g = gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0;
      for (std::size_t i = 0; i < g.x.size(); ++i) s += g.w[i] * std::pow(g.x[i], k);
      const double exact = k % 2 ? 0.0 : 2.0 / (k + 1);
      EXPECT_NEAR(s, exact, 1e-14) << "n = " << n << " k = " << k;
    }
  }
}

TEST(ShapeFunctions, PartitionOfUnityAndNodalProperty) {
  const double nodes[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  for (int order : {1, 2}) {
    const int nb = order == 1 ? 3 : 6;
    for (int k = 0; k < nb; ++k) {
      const ShapeValues s = shape_functions(order, nodes[k][0], nodes[k][1]);
      for (int i = 0; i < nb; ++i) EXPECT_NEAR(s.N[static_cast<std::size_t>(i)], i == k ? 1.0 : 0.0, 1e-15);
    }
    const ShapeValues s = shape_functions(order, 0.23, 0.41);
    double sum = 0, dx = 0, dy = 0;
    for (int i = 0; i < nb; ++i) {
      sum += s.N[static_cast<std::size_t>(i)];
      dx += s.dxi[static_cast<std::size_t>(i)];
      dy += s.deta[static_cast<std::size_t>(i)];
    }
    EXPECT_NEAR(sum, 1, 1e-15);
    EXPECT_NEAR(dx, 0, 1e-14);
    EXPECT_NEAR(dy, 0, 1e-14);
    // Derivatives against central differences.
    const double h = 1e-6;
    const ShapeValues sp = shape_functions(order, 0.23 + h, 0.41), sm = shape_functions(order, 0.23 - h, 0.41);
    const ShapeValues tp = shape_functions(order, 0.23, 0.41 + h), tm = shape_functions(order, 0.23, 0.41 - h);
    for (std::size_t i = 0; i < static_cast<std::size_t>(nb); ++i) {
      EXPECT_NEAR(s.dxi[i], (sp.N[i] - sm.N[i]) / (2 * h), 1e-8);
      EXPECT_NEAR(s.deta[i], (tp.N[i] - tm.N[i]) / (2 * h), 1e-8);
    }
  }
}
