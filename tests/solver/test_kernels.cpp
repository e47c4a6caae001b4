// Element kernels (docs/theory.md (T2.11)-(T2.14)): residual = d(energy)/da and
// Jacobian = d(residual)/da by central differences, on random states in the linear and the
// saturated range of steel 1010, for every kind of law, P1 and P2, away from and on the axis.
// Patch test: A = B0 r / 2 on the whole boundary is reproduced to round-off on any mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include <vca/common/constants.hpp>
#include <vca/solver/element_geometry.hpp>
#include <vca/solver/element_kernels.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

#include "test_meshes.hpp"

using namespace vca;
using namespace vca::solver;

namespace {

mesh::TriMesh one_triangle(const mesh::Point& a, const mesh::Point& b, const mesh::Point& c, int order) {
  mesh::TriMesh m;
  m.nodes = {a, b, c};
  m.num_vertices = 3;
  m.tri = {{0, 1, 2}};
  m.tri_region = {0};
  m.regions = {{"x", "x", mesh::RegionKind::Normal}};
  if (order == 2) {
    mesh::make_order2(m);
    // Curve one edge slightly (isoparametric elements are supported).
    m.nodes[3] += 0.05 * (b - a).norm() * mesh::Point(-(b - a).y(), (b - a).x()).normalized();
  }
  return m;
}

std::vector<MaterialLaw> all_laws() {
  std::vector<MaterialLaw> laws;
  MaterialLaw lin;
  lin.kind = LawKind::Linear;
  lin.nu = common::constants::nu0 / 7.5;
  laws.push_back(lin);
  MaterialLaw nl;
  nl.kind = LawKind::Nonlinear;
  const auto s = test::steel_1010();
  nl.curve = std::make_shared<const BHCurve>(s.bh_H, s.bh_B);
  laws.push_back(nl);
  MaterialLaw mag;
  mag.kind = LawKind::Magnet;
  mag.nu = common::constants::nu0 / 1.0833;
  mag.Br = 1.3 * Eigen::Vector2d(std::cos(1.2), std::sin(1.2));
  laws.push_back(mag);
  MaterialLaw sh;
  sh.kind = LawKind::Shell;
  sh.nu = common::constants::nu0;
  sh.shell = {0.0, 0.02, 0.03};
  laws.push_back(sh);
  return laws;
}

struct Case {
  const char* name;
  mesh::Point a, b, c;
};

void check_consistency(const mesh::TriMesh& m, const MaterialLaw& law, double B_scale, std::mt19937& rng) {
  const GeometryCache geo(m, triangle_rule(4));
  const ElementGeometry g = geo.element(0);
  const double h = std::sqrt(m.area(0));
  std::uniform_real_distribution<double> u(-1, 1);
  double a[6];
  for (int i = 0; i < g.nb; ++i) a[i] = B_scale * h * u(rng);
  // Residual vs energy.
  double r[6], K[36];
  element_residual(g, law, a, r);
  element_jacobian(g, law, a, K);
  double rmax = 0, Kmax = 0;
  for (int i = 0; i < g.nb; ++i) rmax = std::max(rmax, std::abs(r[i]));
  for (int k = 0; k < g.nb * g.nb; ++k) Kmax = std::max(Kmax, std::abs(K[k]));
  const double eps = 1e-5 * B_scale * h;
  for (int i = 0; i < g.nb; ++i) {
    double ap[6], am[6];
    std::copy(a, a + 6, ap);
    std::copy(a, a + 6, am);
    ap[i] += eps;
    am[i] -= eps;
    const double fd = (element_energy(g, law, ap) - element_energy(g, law, am)) / (2 * eps);
    EXPECT_NEAR(r[i], fd, 1e-6 * rmax) << "residual " << i;
    double rp[6], rm[6];
    element_residual(g, law, ap, rp);
    element_residual(g, law, am, rm);
    for (int j = 0; j < g.nb; ++j) EXPECT_NEAR(K[j * g.nb + i], (rp[j] - rm[j]) / (2 * eps), 1e-6 * Kmax) << "K " << j << "," << i;
  }
  // Symmetric positive definite (the 1-element matrix has no constraint: semi-definite is allowed
  // only along the null space, which is empty for the axisymmetric form away from r = 0).
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Km(K, g.nb, g.nb);
  EXPECT_LT((Km - Km.transpose()).cwiseAbs().maxCoeff(), 1e-12 * Kmax);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Km);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-10 * Kmax);
}

}  // namespace

TEST(ElementKernels, FiniteDifferenceConsistencyAllLawsLinearAndSaturated) {
  std::mt19937 rng(12345);
  const Case cases[] = {
      {"off axis", {0.020, 0.010}, {0.023, 0.011}, {0.021, 0.0135}},
      {"edge on axis", {0.0, 0.0}, {0.002, 0.0005}, {0.0, 0.003}},
      {"vertex on axis", {0.0, 0.0}, {0.003, 0.001}, {0.001, 0.003}},
  };
  const auto laws = all_laws();
  for (int order : {1, 2})
    for (const auto& c : cases) {
      const mesh::TriMesh m = one_triangle(c.a, c.b, c.c, order);
      for (std::size_t l = 0; l < laws.size(); ++l) {
        if (laws[l].kind == LawKind::Shell && c.a.x() == 0.0) continue;  // the test shell is off axis
        for (double B_scale : {0.5, 1.6, 2.6}) {  // linear range, knee, saturated
          SCOPED_TRACE(::testing::Message() << c.name << " P" << order << " law " << l << " B ~ " << B_scale);
          for (int rep = 0; rep < 3; ++rep) check_consistency(m, laws[l], B_scale, rng);
        }
      }
    }
}

TEST(ShellMap, TensorEqualsTransformedReluctivity) {
  // (T2.17) N/nu = (r / r') J^T J / det J, J = d(r', z')/d(r, z) by central differences of map().
  const ShellMap s{0.01, 0.05, 0.08};
  for (const auto& p : {mesh::Point(0.03, 0.05), mesh::Point(0.06, 0.0), mesh::Point(0.002, 0.08), mesh::Point(0.05, 0.07)}) {
    const double h = 1e-7;
    const Eigen::Vector2d x = s.map(p.x(), p.y());
    Eigen::Matrix2d J;
    J.col(0) = (s.map(p.x() + h, p.y()) - s.map(p.x() - h, p.y())) / (2 * h);
    J.col(1) = (s.map(p.x(), p.y() + h) - s.map(p.x(), p.y() - h)) / (2 * h);
    const Eigen::Matrix2d expected = (p.x() / x.x()) * J.transpose() * J / J.determinant();
    const Eigen::Matrix2d N = s.tensor(p.x(), p.y());
    EXPECT_LT((N - expected).cwiseAbs().maxCoeff(), 1e-6 * N.norm()) << p.transpose();
  }
  // The inner sphere maps onto itself; the outer one to infinity.
  const Eigen::Vector2d on_inner = s.map(0.03, 0.01 + 0.04);
  EXPECT_NEAR(std::hypot(on_inner.x(), on_inner.y() - 0.01), 0.05, 1e-15);
}

namespace {
// Patch test driver: layers in z with different permeabilities (B_z is normal to every interface,
// so a uniform B_z is the exact solution), nodes jittered, UniformField boundary values.
void patch_test(int order, bool nonlinear, double r0) {
  std::mt19937 rng(7);
  const double B0 = nonlinear ? 1.7 : 0.3;
  auto pb = test::make_problem({{"low", nonlinear ? "steel_1010" : "iron", {r0, 0.04, 0.0, 0.012}},
                                {"high", "air", {r0, 0.04, 0.012, 0.03}}},
                               {test::linear_material("iron", 850.0), test::steel_1010()});
  pb.boundary.kind = mesh::BoundaryKind::UniformField;
  pb.boundary.B0 = B0;
  pb.finalise("patch");
  std::vector<double> rl, zl;
  for (int i = 0; i <= 9; ++i) rl.push_back(r0 + (0.04 - r0) * i / 9);
  for (int j = 0; j <= 10; ++j) zl.push_back(0.03 * j / 10);
  zl[4] = 0.012;  // the interface is a mesh line
  mesh::TriMesh m = test::tensor_mesh(rl, zl, 1);
  // Jitter interior vertices, except along the interface line (kept straight).
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    auto& p = m.nodes[i];
    const bool boundary = p.x() <= r0 + 1e-12 || p.x() >= 0.04 - 1e-12 || p.y() <= 1e-12 || p.y() >= 0.03 - 1e-12;
    if (boundary) continue;
    p.x() += u(rng) * (0.04 - r0) / 9;
    if (std::abs(p.y() - 0.012) > 1e-12) p.y() += u(rng) * 0.003 * 0.8;
  }
  if (order == 2) mesh::make_order2(m);
  test::assign_regions(m, pb);
  SolverOptions opt;  // iterate to round-off: the test is about the discretisation, not Newton
  opt.newton.rtol_update = 1e-14;
  opt.newton.rtol_residual = 1e-12;
  const Solution s = solve(pb, m, opt);
  double err_A = 0, err_B = 0;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) err_A = std::max(err_A, std::abs(s.A[static_cast<Eigen::Index>(i)] - 0.5 * B0 * m.nodes[i].x()));
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    for (const auto& q : triangle_rule(4).points) {
      const Eigen::Vector2d B = flux_density_at(m, s.A, {t, q.xi, q.eta});
      err_B = std::max(err_B, (B - Eigen::Vector2d(0, B0)).norm());
    }
  EXPECT_LT(err_A, 1e-13 * B0 * 0.04) << "P" << order;
  EXPECT_LT(err_B, 1e-9 * B0) << "P" << order;
}
}  // namespace

TEST(PatchTest, UniformFieldReproducedP1) { patch_test(1, false, 0.0); }
TEST(PatchTest, UniformFieldReproducedP2) { patch_test(2, false, 0.0); }
TEST(PatchTest, UniformFieldReproducedOffAxisP2) { patch_test(2, false, 0.01); }
TEST(PatchTest, UniformFieldInSaturatedSteelP2) { patch_test(2, true, 0.0); }
