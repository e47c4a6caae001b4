// Closed-form and semi-analytic checks on CGAL meshes (docs/validation.md, "Solver"). Every
// reference value is computed here, independently of the solver:
//   thick solenoid on its axis (closed form), open boundary and a large A = 0 domain;
//   mutual inductance of two coaxial thick coils (elliptic integrals, Gauss quadrature over both
//   cross-sections), with reciprocity and L = 2 W / I^2;
//   uniformly magnetised sphere (B inside = 2/3 Br, dipole outside);
//   linear iron sphere in a uniform field (B inside = 3 mu_r B0 / (mu_r + 2)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include <vca/common/constants.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/solver/field.hpp>
#include <vca/solver/magnetostatic_solver.hpp>
#include <vca/solver/quadrature.hpp>

#include "test_meshes.hpp"

using namespace vca;
using namespace vca::solver;
using constants::mu0;
using std::numbers::pi;

namespace {

mesh::Region rect_region(const std::string& name, const std::string& mat, const mesh::Box& b) {
  mesh::Region r;
  r.name = name;
  r.material = mat;
  r.boundary = mesh::Polygon::rectangle(b);
  return r;
}

/// Half disc of radius a about (0, zc), bounded by the axis (arc discretised at @p seg_deg).
mesh::Region sphere_region(const std::string& name, const std::string& mat, double zc, double a, double seg_deg) {
  mesh::Region r;
  r.name = name;
  r.material = mat;
  const mesh::Point p0(0, zc - a), p1(0, zc + a);
  r.boundary.vertices.push_back(p0);
  for (const auto& p : mesh::discretise_arc(p0, p1, pi, seg_deg * pi / 180)) r.boundary.vertices.push_back(p);
  r.boundary.vertices.push_back(p1);
  r.has_arcs = true;
  return r;
}

mesh::Problem base_problem(mesh::BoundaryKind kind, double radius, double zc, double size, double max_size) {
  mesh::Problem pb;
  pb.name = "analytic";
  pb.materials["air"] = test::linear_material("air", 1.0);
  pb.boundary.kind = kind;
  pb.boundary.shape = mesh::DomainShape::Semicircle;
  pb.boundary.radius = radius;
  pb.boundary.center_z = zc;
  pb.boundary.shell_ratio = 1.5;
  pb.mesh.size = size;
  pb.mesh.max_size = max_size;
  pb.mesh.grading = 0.25;
  pb.mesh.order = 2;
  return pb;
}

// On-axis field of a thick solenoid (inner radius a, outer b, from z1 to z2, current density J):
//   B_z(z) = mu0 J / 2 [ xi ln((b + sqrt(b^2 + xi^2)) / (a + sqrt(a^2 + xi^2))) ]_{xi = z - z2}^{xi = z - z1}
double solenoid_axis_Bz(double J, double a, double b, double z1, double z2, double z) {
  auto F = [&](double xi) { return xi * std::log((b + std::hypot(b, xi)) / (a + std::hypot(a, xi))); };
  return 0.5 * mu0 * J * (F(z - z1) - F(z - z2));
}

// Mutual inductance of two coaxial filaments of radii ra, rb, axial distance d (Maxwell):
//   M = mu0 sqrt(ra rb) [(2/k - k) K(k) - (2/k) E(k)], k^2 = 4 ra rb / ((ra + rb)^2 + d^2).
double filament_M(double ra, double rb, double d) {
  const double k = std::sqrt(4 * ra * rb / ((ra + rb) * (ra + rb) + d * d));
  return mu0 * std::sqrt(ra * rb) * ((2 / k - k) * std::comp_ellint_1(k) - 2 / k * std::comp_ellint_2(k));
}

// Thick coils (uniform current density): M = N1 N2 / (A1 A2) int_A1 int_A2 M_fil dA1 dA2,
// by n-point Gauss-Legendre in each of the four coordinates.
double thick_M(const mesh::Box& c1, double N1, const mesh::Box& c2, double N2, int n) {
  const LineRule g = gauss_legendre(n);
  double s = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = 0; j < g.x.size(); ++j)
      for (std::size_t k = 0; k < g.x.size(); ++k)
        for (std::size_t l = 0; l < g.x.size(); ++l) {
          const double r1 = 0.5 * (c1.r0 + c1.r1) + 0.5 * (c1.r1 - c1.r0) * g.x[i];
          const double z1 = 0.5 * (c1.z0 + c1.z1) + 0.5 * (c1.z1 - c1.z0) * g.x[j];
          const double r2 = 0.5 * (c2.r0 + c2.r1) + 0.5 * (c2.r1 - c2.r0) * g.x[k];
          const double z2 = 0.5 * (c2.z0 + c2.z1) + 0.5 * (c2.z1 - c2.z0) * g.x[l];
          s += g.w[i] * g.w[j] * g.w[k] * g.w[l] * filament_M(r1, r2, z2 - z1);
        }
  return N1 * N2 * s / 16;  // the Jacobians (half widths) cancel against 1 / (A1 A2)
}

struct SolenoidResult {
  double max_rel_err = 0;
  std::vector<double> Bz;
};

SolenoidResult solenoid(mesh::BoundaryKind kind, double radius) {
  const double a = 0.010, b = 0.015, z1 = -0.020, z2 = 0.020, N = 500, I = 2.0;
  auto pb = base_problem(kind, radius, 0.0, 1.0e-3, radius / 8);
  pb.regions.push_back(rect_region("coil", "air", {a, b, z1, z2}));
  mesh::MeshControls::Refine axis;  // the axis, where the field is compared
  axis.box = {0, 0.004, -0.045, 0.045};
  axis.size = 1.0e-3;
  pb.mesh.refine.push_back(axis);
  mesh::Coil c;
  c.name = "coil";
  c.region = 0;
  c.turns = N;
  c.current = I;
  pb.coils.push_back(c);
  pb.finalise("solenoid");
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  const Solution s = solve(pb, m);
  const PointLocator loc(m);
  const double J = N * I / ((b - a) * (z2 - z1));
  const double B0 = solenoid_axis_Bz(J, a, b, z1, z2, 0);
  SolenoidResult res;
  for (double z = -0.035; z <= 0.0351; z += 0.005) {  // inside the shell's inner radius (37.5 mm)
    const double Bz = flux_density_at(m, loc, s.A, {1e-6, z})[1];
    const double ref = solenoid_axis_Bz(J, a, b, z1, z2, z);
    res.Bz.push_back(Bz);
    if (std::getenv("VCA_DEBUG")) std::printf("  z %.4f Bz %.6e ref %.6e rel %.3e\n", z, Bz, ref, (Bz - ref) / B0);
    res.max_rel_err = std::max(res.max_rel_err, std::abs(Bz - ref) / B0);
  }
  return res;
}

}  // namespace

TEST(Analytic, ThickSolenoidOnAxisOpenBoundary) {
  // Open boundary with the shell just outside the coil's bounding sphere x 1.5.
  const SolenoidResult r = solenoid(mesh::BoundaryKind::Open, 1.5 * std::hypot(0.015, 0.020));
  std::printf("solenoid on axis, open boundary: max |Bz - ref| / B(0) = %.3e\n", r.max_rel_err);
  EXPECT_LT(r.max_rel_err, 1e-3);
}

TEST(Analytic, OpenBoundaryAgreesWithLargeDirichletDomain) {
  const SolenoidResult open = solenoid(mesh::BoundaryKind::Open, 1.5 * std::hypot(0.015, 0.020));
  // A = 0 at 40 x the coil size: the truncation error ~ (R_coil / R)^3 ~ 2e-5.
  const SolenoidResult box = solenoid(mesh::BoundaryKind::Dirichlet, 1.0);
  std::printf("solenoid on axis, A = 0 at R = 1 m: max |Bz - ref| / B(0) = %.3e\n", box.max_rel_err);
  EXPECT_LT(box.max_rel_err, 1e-3);
  double diff = 0;
  for (std::size_t i = 0; i < open.Bz.size(); ++i) diff = std::max(diff, std::abs(open.Bz[i] - box.Bz[i]) / open.Bz[8]);
  std::printf("open vs large box: max difference / B(0) = %.3e\n", diff);
  EXPECT_LT(diff, 1e-3);
}

TEST(Analytic, MutualInductanceOfCoaxialThickCoils) {
  const mesh::Box c1{0.010, 0.014, 0.000, 0.010}, c2{0.020, 0.026, 0.015, 0.030};
  const double N1 = 100, N2 = 200;
  const double M_ref = thick_M(c1, N1, c2, N2, 12);
  EXPECT_NEAR(thick_M(c1, N1, c2, N2, 8), M_ref, 1e-9 * M_ref);  // the reference is converged

  auto pb = base_problem(mesh::BoundaryKind::Open, 0.06, 0.015, 1.0e-3, 0.06 / 8);
  pb.regions.push_back(rect_region("coil1", "air", c1));
  pb.regions.push_back(rect_region("coil2", "air", c2));
  for (int k = 0; k < 2; ++k) {
    mesh::Coil c;
    c.name = k == 0 ? "coil1" : "coil2";
    c.region = k;
    c.turns = k == 0 ? N1 : N2;
    c.current = k == 0 ? 1.0 : 0.0;
    pb.coils.push_back(c);
  }
  pb.finalise("coils");
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  MagnetostaticSolver s(pb, m);
  const Solution s1 = s.solve();
  const double psi21 = coil_flux_linkage(m, s.coil_quadrature(1), pb.coils[1], s1.A);
  const double psi11 = coil_flux_linkage(m, s.coil_quadrature(0), pb.coils[0], s1.A);
  std::printf("M: FE %.8e H, reference %.8e H, rel. err %.2e\n", psi21, M_ref, psi21 / M_ref - 1);
  EXPECT_NEAR(psi21, M_ref, 1e-3 * M_ref);
  // Linear: energy W = L1 I^2 / 2 = psi11 I / 2, and coenergy = energy.
  EXPECT_NEAR(s1.energy_J, 0.5 * psi11, 1e-9 * psi11);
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

namespace {
struct SphereSetup {
  mesh::Problem pb;
  mesh::TriMesh m;
};
}  // namespace

TEST(Analytic, UniformlyMagnetisedSphere) {
  // Br along +z, mu_r = 1: inside B = 2/3 Br; outside the dipole of moment m = Br V / mu0:
  // on the axis B_z = (2/3) Br (a / z)^3.
  const double a = 0.010, Br = 1.2;
  auto pb = base_problem(mesh::BoundaryKind::Open, 0.025, 0.0, 0.8e-3, 0.025 / 8);
  pb.materials["pm"] = test::magnet_material("pm", Br, 1.0);
  pb.regions.push_back(sphere_region("sphere", "pm", 0.0, a, 1.0));
  pb.magnets.push_back({0, pi / 2});
  mesh::MeshControls::Refine axis;  // the axis above the sphere, where the dipole field is compared
  axis.box = {0, 0.003, 0.0, 0.022};
  axis.size = 0.5e-3;
  pb.mesh.refine.push_back(axis);
  pb.finalise("sphere");
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  const Solution s = solve(pb, m);
  const PointLocator loc(m);
  double err_in = 0, err_out = 0;
  for (const mesh::Point& p : {mesh::Point(1e-6, 0), mesh::Point(0.005, 0.003), mesh::Point(0.002, -0.007),
                               mesh::Point(0.008, 0.0)}) {
    const Eigen::Vector2d B = flux_density_at(m, loc, s.A, p);
    err_in = std::max(err_in, (B - Eigen::Vector2d(0, 2.0 / 3 * Br)).norm() / (2.0 / 3 * Br));
  }
  for (double z : {0.012, 0.015, 0.020}) {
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
  EXPECT_LT(err_in, 1e-3);
  EXPECT_LT(err_out, 1e-3);
  EXPECT_NEAR(avg[1], 2.0 / 3 * Br, 1e-3 * Br);
  // Energies (T2.26): W' = int nu0 |B|^2 / 2 over all space = inside (2/3 Br)^2 / (2 mu0) V plus
  // the dipole's exterior energy mu0 m^2 / (12 pi a^3): W' = 4 pi a^3 Br^2 / (9 mu0) (the part
  // outside the shell's inner sphere is carried by the shell elements). And W + W' =
  // int B.H dV = 0 (B solenoidal, H curl-free, no current): discretely W + W' = a.R(a) = 0 at the
  // solution, a check of the energy bookkeeping of magnets and shell.
  const double Wc_ref = 4 * pi * a * a * a * Br * Br / (9 * mu0);
  std::printf("magnetised sphere: W' = %.6f J (reference %.6f J), W + W' = %.3e J\n", s.coenergy_J, Wc_ref,
              s.energy_J + s.coenergy_J);
  EXPECT_NEAR(s.coenergy_J, Wc_ref, 1e-3 * Wc_ref);
  EXPECT_NEAR(s.energy_J + s.coenergy_J, 0.0, 1e-6 * Wc_ref);
}

TEST(Analytic, IronSphereInUniformField) {
  // Linear iron mu_r = 1000 in B0 = 0.1 T: B inside = 3 mu_r B0 / (mu_r + 2). The imposed field
  // A = B0 r / 2 sits at 25 a, where the sphere's dipole is (1/25)^3 = 6e-5 of B0.
  const double a = 0.010, B0 = 0.1, mu_r = 1000;
  auto pb = base_problem(mesh::BoundaryKind::UniformField, 25 * a, 0.0, 0.8e-3, 25 * a / 8);
  pb.boundary.B0 = B0;
  pb.materials["iron"] = test::linear_material("iron", mu_r);
  pb.regions.push_back(sphere_region("sphere", "iron", 0.0, a, 1.0));
  pb.finalise("iron sphere");
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  const Solution s = solve(pb, m);
  const PointLocator loc(m);
  const double B_in = 3 * mu_r * B0 / (mu_r + 2);
  double err = 0;
  for (const mesh::Point& p : {mesh::Point(1e-6, 0), mesh::Point(0.005, 0.003), mesh::Point(0.002, -0.007)}) {
    const Eigen::Vector2d B = flux_density_at(m, loc, s.A, p);
    err = std::max(err, (B - Eigen::Vector2d(0, B_in)).norm() / B_in);
  }
  std::printf("iron sphere in uniform field: max |B - B_in| / B_in = %.3e (B_in = %.6f T)\n", err, B_in);
  EXPECT_LT(err, 1e-3);
}
