// Field probes (postproc/probe.hpp, docs/theory.md (T3.18), (T2.29); docs/validation.md "Probes"):
//   the shell's physical-field map against fields differentiated in physical coordinates
//   (a uniform field and a dipole, finite differences of u = r A);
//   probes on the thick solenoid's axis (cases/examples/solenoid_air.toml, open boundary) against
//   the closed form on three meshes, P1 and P2: the measured order of the pointwise B error is the
//   element order's (1 and 2);
//   the magnetised sphere's field far outside the shell's inner radius (mapped back from the
//   shell) against the dipole; H = nu_m (B - Br) inside the magnet; points outside the model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <vca/common/constants.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/probe.hpp>
#include <vca/solver/magnetostatic_solver.hpp>
#include <vca/solver/material_law.hpp>
#include <vca/solver/shell_map.hpp>
#include <vca/test_support/cases.hpp>

using namespace vca;
using common::constants::mu0;

namespace {

// Computational B at a shell point from u'(x') (the physical flux function), u(x) = u'(map(x)):
// B_r = -(1/r) du/dz, B_z = (1/r) du/dr by central differences.
template <class U>
Eigen::Vector2d computational_B(const solver::ShellMap& m, U u_phys, double r, double z) {
  auto u = [&](double rr, double zz) {
    const Eigen::Vector2d p = m.map(rr, zz);
    return u_phys(p[0], p[1]);
  };
  const double h = 1e-7;
  return {-(u(r, z + h) - u(r, z - h)) / (2 * h) / r, (u(r + h, z) - u(r - h, z)) / (2 * h) / r};
}
template <class U>
Eigen::Vector2d physical_B(U u_phys, double r, double z) {
  const double h = 1e-6;
  return {-(u_phys(r, z + h) - u_phys(r, z - h)) / (2 * h) / r, (u_phys(r + h, z) - u_phys(r - h, z)) / (2 * h) / r};
}

// On-axis field of a thick solenoid (as tests/solver/test_analytic.cpp, closed form).
double solenoid_axis_Bz(double J, double a, double b, double z1, double z2, double z) {
  auto F = [&](double xi) { return xi * std::log((b + std::hypot(b, xi)) / (a + std::hypot(a, xi))); };
  return 0.5 * mu0 * J * (F(z - z1) - F(z - z2));
}

/// RMS over 41 axis points |z| <= 50 mm of (B_z probe - closed form) / B(0), on the solenoid case
/// with its sizes scaled by @p scale (size 2 mm, axis 1 mm at scale 1), elements of @p order.
double solenoid_probe_error(double scale, int order) {
  mesh::Problem pb = test::case_problem("examples/solenoid_air.toml");
  pb.mesh.size *= scale;
  for (auto& r : pb.mesh.refine) r.size *= scale;
  pb.mesh.order = order;
  pb.finalise("solenoid probe study");
  const mesh::Box w = pb.regions.at(0).boundary.bounding_box();
  const mesh::Coil& c = pb.coils.at(0);
  const double J = c.turns * c.current / w.area();
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  const solver::Solution s = solver::solve(pb, m);
  const auto laws = solver::build_material_laws(pb, m);
  const postproc::Prober prober(m, laws);
  const postproc::ProbeLine axis{"axis", {0, -0.05}, {0, 0.05}, 41};
  const auto samples = prober.sample(s.A, postproc::line_points(axis));
  const double B0 = solenoid_axis_Bz(J, w.r0, w.r1, w.z0, w.z1, 0);
  double sum = 0;
  for (const auto& p : samples) {
    EXPECT_EQ(p.status, "ok");
    const double e = (p.B[1] - solenoid_axis_Bz(J, w.r0, w.r1, w.z0, w.z1, p.x[1])) / B0;
    sum += e * e;
    // On the axis B_r = 0; B_r,h vanishes in elements with an edge on the axis (A_h = 0 there) but
    // not in one touching it at a vertex only (a point at an axis vertex): the same O(h^p) error.
    EXPECT_LT(std::abs(p.B[0]), (order == 1 ? 0.1 : 0.01) * scale * scale * std::abs(B0));
  }
  const double rms = std::sqrt(sum / static_cast<double>(samples.size()));
  std::printf("solenoid axis probes: P%d, scale %.2f (%zu triangles): RMS error / B(0) = %.3e\n", order, scale,
              m.num_triangles(), rms);
  return rms;
}

}  // namespace

TEST(ShellMap, PhysicalFieldOfUniformAndDipoleFields) {
  const solver::ShellMap map{0.01, 0.05, 0.08};
  auto uniform = [](double r, double) { return 0.7 * r * r / 2; };  // B' = (0, 0.7)
  auto dipole = [&](double r, double z) { return r * r / std::pow(std::hypot(r, z - 0.01), 3); };
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.03, 0.06), Eigen::Vector2d(0.06, 0.0), Eigen::Vector2d(0.01, -0.055),
                                   Eigen::Vector2d(0.077, 0.012)}) {
    const Eigen::Vector2d xp = map.map(x[0], x[1]);
    EXPECT_LT((map.inverse(xp[0], xp[1]) - x).norm(), 1e-14);
    const Eigen::Vector2d Bu = map.physical_B(x[0], x[1], computational_B(map, uniform, x[0], x[1]));
    EXPECT_NEAR(Bu[0], 0.0, 1e-6);
    EXPECT_NEAR(Bu[1], 0.7, 1e-6);
    const Eigen::Vector2d Bd = map.physical_B(x[0], x[1], computational_B(map, dipole, x[0], x[1]));
    const Eigen::Vector2d ref = physical_B(dipole, xp[0], xp[1]);
    EXPECT_LT((Bd - ref).norm(), 1e-5 * ref.norm()) << "at (" << x[0] << ", " << x[1] << ")";
  }
}

TEST(Probe, LinePointsIncludeBothEnds) {
  const postproc::ProbeLine l{"l", {0, -1}, {2, 1}, 5};
  const auto p = postproc::line_points(l);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p.front(), l.a);
  EXPECT_EQ(p.back(), l.b);
  EXPECT_NEAR(p[2][0], 1.0, 1e-15);
  EXPECT_TRUE(postproc::valid_probe_name("gap_Br-1.5"));
  EXPECT_FALSE(postproc::valid_probe_name("../x"));
  EXPECT_FALSE(postproc::valid_probe_name(".hidden"));
  EXPECT_FALSE(postproc::valid_probe_name(""));
}

// Pointwise B of P1 elements converges as h, of P2 elements as h^2 (the gradient of the
// interpolation error; the axis points are generic points of the meshes). Three meshes, sizes
// halved: the measured orders within 0.35 of 1 and 2 (unstructured CGAL meshes do not halve
// exactly; measured in docs/validation.md "Probes").
TEST(Probe, SolenoidAxisFieldConvergesAtTheElementOrder) {
  for (int order : {1, 2}) {
    const double e0 = solenoid_probe_error(2.0, order), e1 = solenoid_probe_error(1.0, order),
                 e2 = solenoid_probe_error(0.5, order);
    const double p1 = std::log2(e0 / e1), p2 = std::log2(e1 / e2);
    std::printf("solenoid axis probes: P%d orders %.2f, %.2f\n", order, p1, p2);
    EXPECT_NEAR(0.5 * (p1 + p2), order, 0.35);
    EXPECT_LT(e2, order == 1 ? 2e-2 : 1e-3);
  }
}

TEST(Probe, MagnetSphereInsideAndFarOutsideThroughTheShell) {
  // cases/examples/magnet_sphere.toml: a = 10 mm, Br = 1 T (+z), mu_r = 1, shell from 30 mm.
  const mesh::Problem pb = test::case_problem("examples/magnet_sphere.toml");
  const double a = pb.regions.at(0).boundary.bounding_box().z1;
  const mesh::MaterialSpec& pm = pb.materials.at(pb.regions.at(0).material);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  ASSERT_TRUE(m.shell.present);
  const solver::Solution s = solver::solve(pb, m);
  const auto laws = solver::build_material_laws(pb, m);
  const postproc::Prober prober(m, laws);
  // Inside: B = 2/3 Br, H = (B - Br) / mu0 = -Br / (3 mu0).
  const postproc::ProbeSample in = prober.sample(s.A, {0.004, 0.002});
  EXPECT_EQ(in.region, pb.regions.at(0).name);
  EXPECT_NEAR(in.B[1], 2.0 / 3 * pm.Br, 1e-3 * pm.Br);
  EXPECT_NEAR(in.H[1], -pm.Br / (3 * mu0), 2e-3 * pm.Br / mu0);
  // Outside the shell's inner radius: the dipole B_z = (2/3) Br (a/z)^3 on the axis, and off the
  // axis B = (Br / 3) a^3 (3 (n.e_z) n - e_z) / rho^3 (the mapped field, T2.29).
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(0, 1.5 * m.shell.r_in), Eigen::Vector2d(0.03, 0.04),
                                   Eigen::Vector2d(0.05, -0.02)}) {
    const postproc::ProbeSample p = prober.sample(s.A, x);
    EXPECT_EQ(p.region, "exterior");
    EXPECT_EQ(p.status, "ok");
    const double rho = x.norm();
    const Eigen::Vector2d n = x / rho;
    const Eigen::Vector2d ref = pm.Br / 3 * std::pow(a / rho, 3) * (3 * n[1] * n - Eigen::Vector2d(0, 1));
    std::printf("magnet sphere exterior probe (%.0f, %.0f) mm: B (%.4e, %.4e) dipole (%.4e, %.4e) rel %.2e\n",
                x[0] * 1e3, x[1] * 1e3, p.B[0], p.B[1], ref[0], ref[1], (p.B - ref).norm() / ref.norm());
    EXPECT_LT((p.B - ref).norm(), 1e-2 * ref.norm());  // measured 0.9-3.7e-3
    EXPECT_NEAR(p.H[1], p.B[1] / mu0, 1e-9 * std::abs(p.B[1]) / mu0);
  }
  // Outside the model: r < 0 and non-finite points.
  EXPECT_EQ(prober.sample(s.A, {-0.001, 0}).status, "outside");
  EXPECT_TRUE(std::isnan(prober.sample(s.A, {-0.001, 0}).B[0]));
  EXPECT_EQ(prober.sample(s.A, {std::nan(""), 0}).status, "outside");
}
