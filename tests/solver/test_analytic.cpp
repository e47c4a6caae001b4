// Closed-form and semi-analytic checks on CGAL meshes (docs/validation.md, "Solver"), on the
// example case files themselves (cases/examples/*.toml, loaded as `vca solve` loads them; the
// numbers below are the files'). Every reference value is computed here, independently of the
// solver:
//   thick solenoid on its axis (closed form), open boundary and a large A = 0 domain;
//   mutual inductance of two coaxial thick coils (elliptic integrals, Gauss quadrature over both
//   cross-sections), with reciprocity and L = 2 W / I^2;
//   uniformly magnetised sphere (B inside = 2/3 Br, dipole outside, coenergy);
//   linear iron sphere in a uniform field imposed on a sphere of radius R (B inside, closed form
//   with the finite R).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include <vca/common/constants.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/magnetostatic_solver.hpp>
#include <vca/test_support/cases.hpp>
#include <vca/test_support/coaxial.hpp>

using namespace vca;
using namespace vca::solver;
using common::constants::mu0;
using std::numbers::pi;

namespace {

// Tolerances, relative (measured errors in docs/validation.md, "Solver"). The fields: the issue's
// 1e-3 target, met on the case files' meshes with a factor 5 (solenoid) to 40 (spheres) to spare.
// The magnet's coenergy: the 3-degree polygon has 6.9e-4 less volume than the ball, so against
// the ball's closed form 1e-3; against the closed form scaled by the mesh's own volume of the
// sphere 1e-4 (measured 1.7e-5).
constexpr double TOL_SOLENOID = 1e-3;
constexpr double TOL_MAGNET_INSIDE = 1e-3;
constexpr double TOL_MAGNET_OUTSIDE = 1e-3;
constexpr double TOL_MAGNET_ENERGY = 1e-3;
constexpr double TOL_MAGNET_ENERGY_SCALED = 1e-4;
constexpr double TOL_IRON = 1e-3;

// On-axis field of a thick solenoid (inner radius a, outer b, from z1 to z2, current density J):
//   B_z(z) = mu0 J / 2 [ xi ln((b + sqrt(b^2 + xi^2)) / (a + sqrt(a^2 + xi^2))) ]_{xi = z - z2}^{xi = z - z1}
double solenoid_axis_Bz(double J, double a, double b, double z1, double z2, double z) {
  auto F = [&](double xi) { return xi * std::log((b + std::hypot(b, xi)) / (a + std::hypot(a, xi))); };
  return 0.5 * mu0 * J * (F(z - z1) - F(z - z2));
}

struct SolenoidResult {
  double max_rel_err = 0;
  std::vector<double> z, Bz;
};

/// cases/examples/solenoid_air.toml, its boundary replaced by A = 0 on a semicircle of radius
/// @p dirichlet_radius if that is > 0. B_z on the axis at |z| <= 50 mm (the open boundary's shell
/// starts at 60 mm) against the closed form, relative to B(0).
SolenoidResult solenoid(double dirichlet_radius = 0) {
  mesh::Problem pb = test::case_problem("examples/solenoid_air.toml");
  if (dirichlet_radius > 0) {
    pb.boundary.kind = mesh::BoundaryKind::Dirichlet;
    pb.boundary.radius = dirichlet_radius;
    pb.mesh.max_size = dirichlet_radius / 8;
    pb.finalise("solenoid, large A = 0 domain");
  }
  const mesh::Box w = pb.regions.at(0).boundary.bounding_box();
  const mesh::Coil& c = pb.coils.at(0);
  const double J = c.turns * c.current / w.area();
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  const Solution s = solve(pb, m);
  const PointLocator loc(m);
  const double B0 = solenoid_axis_Bz(J, w.r0, w.r1, w.z0, w.z1, 0);
  SolenoidResult res;
  for (double z = -0.050; z <= 0.0501; z += 0.005) {
    const double Bz = flux_density_at(m, loc, s.A, {1e-6, z})[1];
    const double ref = solenoid_axis_Bz(J, w.r0, w.r1, w.z0, w.z1, z);
    res.z.push_back(z);
    res.Bz.push_back(Bz);
    if (std::getenv("VCA_DEBUG")) std::printf("  z %.4f Bz %.6e ref %.6e rel %.3e\n", z, Bz, ref, (Bz - ref) / B0);
    res.max_rel_err = std::max(res.max_rel_err, std::abs(Bz - ref) / B0);
  }
  return res;
}

}  // namespace

TEST(Analytic, ThickSolenoidOnAxisOpenBoundary) {
  // a = 10, b = 20 mm, 40 mm long, 1000 turns at 1 A; open boundary (shell from 60 mm, 1.5 x the
  // coil's bounding radius 28.3 mm x 1.4), mesh 2 mm in the winding; 21 points on the axis.
  const SolenoidResult r = solenoid();
  std::printf("solenoid on axis, open boundary: max |Bz - ref| / B(0) = %.3e\n", r.max_rel_err);
  EXPECT_LT(r.max_rel_err, TOL_SOLENOID);
}

TEST(Analytic, OpenBoundaryAgreesWithLargeDirichletDomain) {
  const SolenoidResult open = solenoid();
  // A = 0 at R = 1 m, 35 x the coil's bounding radius: the truncation error ~ (R_coil / R)^3 ~ 2e-5.
  const SolenoidResult box = solenoid(1.0);
  std::printf("solenoid on axis, A = 0 at R = 1 m: max |Bz - ref| / B(0) = %.3e\n", box.max_rel_err);
  EXPECT_LT(box.max_rel_err, TOL_SOLENOID);
  const std::size_t mid = open.z.size() / 2;
  ASSERT_NEAR(open.z[mid], 0.0, 1e-12);
  double diff = 0;
  for (std::size_t i = 0; i < open.Bz.size(); ++i) diff = std::max(diff, std::abs(open.Bz[i] - box.Bz[i]) / open.Bz[mid]);
  std::printf("open vs large box: max difference / B(0) = %.3e\n", diff);
  EXPECT_LT(diff, TOL_SOLENOID);
}

TEST(Analytic, MutualInductanceOfCoaxialThickCoils) {
  // cases/examples/coaxial_coils.toml: two coils 10-14 x 4 mm, 100 turns each, centres 10 mm
  // apart, coil 1 at 1 A, coil 2 at 0 A; open boundary of radius 40 mm, mesh 0.8 mm.
  mesh::Problem pb = test::case_problem("examples/coaxial_coils.toml");
  ASSERT_EQ(pb.coils.size(), 2u);
  const mesh::Box c1 = pb.regions.at(static_cast<std::size_t>(pb.coils[0].region)).boundary.bounding_box();
  const mesh::Box c2 = pb.regions.at(static_cast<std::size_t>(pb.coils[1].region)).boundary.bounding_box();
  const double N1 = pb.coils[0].turns, N2 = pb.coils[1].turns, I1 = pb.coils[0].current;
  ASSERT_EQ(pb.coils[1].current, 0.0);
  const double M_ref = test::thick_M(c1, N1, c2, N2, 12);
  EXPECT_NEAR(test::thick_M(c1, N1, c2, N2, 8), M_ref, 1e-9 * M_ref);  // the reference is converged

  const mesh::TriMesh m = mesh::generate_mesh(pb);
  MagnetostaticSolver s(pb, m);
  const Solution s1 = s.solve();
  const double psi21 = coil_flux_linkage(m, s.coil_quadrature(1), pb.coils[1], s1.A) / I1;
  const double psi11 = coil_flux_linkage(m, s.coil_quadrature(0), pb.coils[0], s1.A);
  std::printf("M: FE %.8e H, reference %.8e H, rel. err %.2e\n", psi21, M_ref, psi21 / M_ref - 1);
  EXPECT_NEAR(psi21, M_ref, 1e-3 * M_ref);
  // Linear: energy W = L1 I^2 / 2 = psi11 I / 2, and coenergy = energy.
  EXPECT_NEAR(s1.energy_J, 0.5 * psi11 * I1, 1e-9 * psi11 * I1);
  EXPECT_NEAR(s1.coenergy_J, s1.energy_J, 1e-9 * s1.energy_J);
  // Reciprocity M12 = M21 (exact for the Galerkin discretisation, to solver round-off).
  auto pb2 = pb;
  pb2.coils[0].current = 0;
  pb2.coils[1].current = 1;
  s.set_sources(pb2);
  const Solution s2 = s.solve();
  const double psi12 = coil_flux_linkage(m, s.coil_quadrature(0), pb.coils[0], s2.A);
  EXPECT_NEAR(psi12, psi21, 1e-9 * psi21);
  // The incremental response of a linear problem is the solution per unit current, also at zero
  // current (no load: the solve returns A = 0 with the Jacobian factorised).
  auto pb0 = pb;
  pb0.coils[0].current = 0;
  s.set_sources(pb0);
  const Solution s0 = s.solve();
  EXPECT_EQ(s0.A.cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd dA = s.incremental_response(0);
  EXPECT_NEAR(coil_flux_linkage(m, s.coil_quadrature(1), pb.coils[1], dA), psi21, 1e-9 * psi21);
}

TEST(Analytic, UniformlyMagnetisedSphere) {
  // cases/examples/magnet_sphere.toml: a = 10 mm, Br = 1 T along +z, mu_r = 1, 3 degree arcs,
  // mesh 1 mm, open boundary at 3 a. Inside B = 2/3 Br; outside the dipole of moment
  // m = Br V / mu0: on the axis B_z = (2/3) Br (a / z)^3.
  const mesh::Problem pb = test::case_problem("examples/magnet_sphere.toml");
  const mesh::MaterialSpec& pm = pb.materials.at(pb.regions.at(0).material);
  const double a = pb.regions.at(0).boundary.bounding_box().z1, Br = pm.Br;
  ASSERT_EQ(pm.mu_r, 1.0);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  const Solution s = solve(pb, m);
  const PointLocator loc(m);
  double err_in = 0, err_out = 0;
  for (const mesh::Point& p : {mesh::Point(1e-6, 0), mesh::Point(0.005, 0.003), mesh::Point(0.002, -0.007),
                               mesh::Point(0.008, 0.0)}) {
    const Eigen::Vector2d B = flux_density_at(m, loc, s.A, p);
    err_in = std::max(err_in, (B - Eigen::Vector2d(0, 2.0 / 3 * Br)).norm() / (2.0 / 3 * Br));
  }
  for (double z : {0.012, 0.015, 0.020, 0.025}) {
    const double Bz = flux_density_at(m, loc, s.A, {1e-6, z})[1];
    if (std::getenv("VCA_DEBUG")) std::printf("  z %.4f Bz %.6e ref %.6e\n", z, Bz, 2.0 / 3 * Br * std::pow(a / z, 3));
    err_out = std::max(err_out, std::abs(Bz - 2.0 / 3 * Br * std::pow(a / z, 3)) / (2.0 / 3 * Br));
  }
  // Volume average over the sphere region.
  Eigen::Vector2d avg(0, 0);
  double vol = 0;
  for (std::size_t t = 0; t < m.num_triangles(); ++t)
    if (m.tri_region[t] == 0) {
      const double v = m.area(t) * m.centroid(t).x();
      avg += v * element_average_B(m, s.A, t);
      vol += v;
    }
  avg /= vol;
  std::printf("magnetised sphere: max |B - 2/3 Br| / (2/3 Br) inside %.3e, outside dipole %.3e, average B_z %.6f T "
              "(2/3 Br = %.6f)\n", err_in, err_out, avg[1], 2.0 / 3 * Br);
  EXPECT_LT(err_in, TOL_MAGNET_INSIDE);
  EXPECT_LT(err_out, TOL_MAGNET_OUTSIDE);
  EXPECT_NEAR(avg[1], 2.0 / 3 * Br, TOL_MAGNET_INSIDE * Br);
  // Energies (T2.26): W' = int nu0 |B|^2 / 2 over all space = inside (2/3 Br)^2 / (2 mu0) V plus
  // the dipole's exterior energy mu0 m^2 / (12 pi a^3): W' = 4 pi a^3 Br^2 / (9 mu0) (the part
  // outside the shell's inner sphere is carried by the shell elements). And W + W' =
  // int B.H dV = 0 (B solenoidal, H curl-free, no current): discretely W + W' = a.R(a) = 0 at the
  // solution, a check of the energy bookkeeping of magnets and shell.
  const double Wc_ref = 4 * pi * a * a * a * Br * Br / (9 * mu0);
  std::printf("magnetised sphere: W' = %.6f J (reference %.6f J, rel. err %.2e), W + W' = %.3e J\n", s.coenergy_J,
              Wc_ref, s.coenergy_J / Wc_ref - 1, s.energy_J + s.coenergy_J);
  EXPECT_NEAR(s.coenergy_J, Wc_ref, TOL_MAGNET_ENERGY * Wc_ref);
  // The inscribed polygon body's volume (Pappus, exact for the straight-edged triangles) against
  // the ball's: W' of a uniformly magnetised body with mu_r = 1 is mu0 M^2 N V / 2, and the facets
  // leave the demagnetising factor N = 1/3 to higher order.
  const double V_ratio = 2 * pi * vol / (4.0 / 3 * pi * a * a * a);
  std::printf("magnetised sphere: V_polygon / V_ball - 1 = %.3e, W' / (W'_ref V_polygon / V_ball) - 1 = %.2e\n",
              V_ratio - 1, s.coenergy_J / (Wc_ref * V_ratio) - 1);
  EXPECT_NEAR(s.coenergy_J, Wc_ref * V_ratio, TOL_MAGNET_ENERGY_SCALED * Wc_ref);
  EXPECT_NEAR(s.energy_J + s.coenergy_J, 0.0, 1e-6 * Wc_ref);
}

TEST(Analytic, IronSphereInUniformField) {
  // cases/examples/iron_sphere.toml: linear iron a = 10 mm, mu_r = 100, A = B0 r / 2 (B0 = 0.1 T)
  // imposed on the semicircle R = 100 mm = 10 a, 3 degree arcs, mesh 1 mm. Fixing A on the sphere
  // R fixes the normal flux density B0 cos(theta) there, so the exact solution is the concentric
  // spheres' one: inside uniform B_in; between a and R, H = -grad Phi with
  // Phi = -(C rho - D / rho^2) cos(theta). Continuity of B_n and H_t at a and B_n = B0 cos(theta)
  // at R give D = a^3 C (mu_r - 1) / (mu_r + 2) and
  //   B_in = [3 mu_r B0 / (mu_r + 2)] / [1 + 2 (a/R)^3 (mu_r - 1) / (mu_r + 2)],
  // the textbook 3 mu_r B0 / (mu_r + 2) for R -> infinity (here 1.9e-3 above the finite-R value).
  const mesh::Problem pb = test::case_problem("examples/iron_sphere.toml");
  const double a = pb.regions.at(0).boundary.bounding_box().z1, R = pb.boundary.radius, B0 = pb.boundary.B0;
  const double mu_r = pb.materials.at(pb.regions.at(0).material).mu_r;
  ASSERT_EQ(pb.boundary.kind, mesh::BoundaryKind::UniformField);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  const Solution s = solve(pb, m);
  const PointLocator loc(m);
  const double B_inf = 3 * mu_r * B0 / (mu_r + 2);
  const double B_in = B_inf / (1 + 2 * std::pow(a / R, 3) * (mu_r - 1) / (mu_r + 2));
  double err = 0;
  for (const mesh::Point& p : {mesh::Point(1e-6, 0), mesh::Point(0.005, 0.003), mesh::Point(0.002, -0.007),
                               mesh::Point(0.008, 0.0)}) {
    const Eigen::Vector2d B = flux_density_at(m, loc, s.A, p);
    err = std::max(err, (B - Eigen::Vector2d(0, B_in)).norm() / B_in);
  }
  std::printf("iron sphere in uniform field: max |B - B_in| / B_in = %.3e (B_in = %.6f T; infinite domain %.6f T), "
              "B_max_iron_T %.6f\n", err, B_in, B_inf, s.B_max_iron_T);
  EXPECT_LT(err, TOL_IRON);
}
