#pragma once
// Shared set-ups of the post-processing tests: the paper case, two coaxial coils (one moving as a
// window in a band), and the independent references (Maxwell's filament formulas).
#include <cmath>
#include <string>

#include <vca/common/constants.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/problem.hpp>
#include <vca/solver/quadrature.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>

#include <cstdio>
#include <vector>

namespace vca::test {

inline const casefile::Case& paper_case() {
  static const casefile::Case c = casefile::load_case(std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml");
  return c;
}

inline mesh::Region rect_region(const std::string& name, const std::string& mat, const mesh::Box& b) {
  mesh::Region r;
  r.name = name;
  r.material = mat;
  r.boundary = mesh::Polygon::rectangle(b);
  return r;
}

/// Coil 1 (fixed, a region) and coil 2 (a window moving in a band region), both 10-14 mm x 4 mm,
/// 100 turns, centres at z = -5 and +5 mm (cases/examples/coaxial_coils.toml with coil 2 in a
/// band), open boundary of radius 40 mm about z = 0. Mesh size @p h in the regions.
struct CoaxialCoils {
  mesh::Box c1{0.010, 0.014, -0.007, -0.003}, c2{0.010, 0.014, 0.003, 0.007};
  mesh::Box band{0.010, 0.014, 0.001, 0.013};
  double N1 = 100, N2 = 100;
};

inline mesh::Problem coaxial_problem(const CoaxialCoils& cc, double I1, double I2, double h, double dz = 0) {
  mesh::Problem pb;
  pb.name = "coaxial";
  pb.materials = casefile::material_library();
  pb.boundary.kind = mesh::BoundaryKind::Open;
  pb.boundary.shape = mesh::DomainShape::Semicircle;
  pb.boundary.radius = 0.040;
  pb.boundary.center_z = 0.0;
  pb.mesh.size = h;
  pb.mesh.max_size = 0.005;
  pb.mesh.order = 2;
  pb.regions.push_back(rect_region("coil1", "copper", cc.c1));
  pb.regions.push_back(rect_region("band2", "copper", cc.band));
  mesh::Coil a;
  a.name = "coil1";
  a.region = 0;
  a.turns = cc.N1;
  a.current = I1;
  mesh::Coil b;
  b.name = "coil2";
  b.region = 1;
  b.turns = cc.N2;
  b.current = I2;
  b.window = mesh::Box{cc.c2.r0, cc.c2.r1, cc.c2.z0 + dz, cc.c2.z1 + dz};
  b.moves = true;
  pb.coils = {a, b};
  pb.finalise("coaxial");
  return pb;
}

/// Mutual inductance of coaxial filaments of radii a, b at axial distance d (Maxwell):
///   M = mu0 sqrt(a b) [(2/k - k) K(k) - (2/k) E(k)],  k^2 = 4 a b / ((a + b)^2 + d^2).
inline double filament_M(double a, double b, double d) {
  const double k = std::sqrt(4 * a * b / ((a + b) * (a + b) + d * d));
  return constants::mu0 * std::sqrt(a * b) * ((2 / k - k) * std::comp_ellint_1(k) - 2 / k * std::comp_ellint_2(k));
}

/// dM/dd of filament_M, differentiated by hand:
///   dM/dk = mu0 sqrt(a b) [ (2 - k^2) E / (k^2 (1 - k^2)) - 2 K / k^2 ],  dk/dd = -d k / S,
///   S = (a + b)^2 + d^2  (using dK/dk = E/(k(1-k^2)) - K/k, dE/dk = (E - K)/k).
inline double filament_dM_dd(double a, double b, double d) {
  const double S = (a + b) * (a + b) + d * d;
  const double k = std::sqrt(4 * a * b / S), k2 = k * k;
  const double K = std::comp_ellint_1(k), E = std::comp_ellint_2(k);
  const double dM_dk = constants::mu0 * std::sqrt(a * b) * ((2 - k2) * E / (k2 * (1 - k2)) - 2 * K / k2);
  return dM_dk * (-d * k / S);
}

/// Thick coils with uniform current density: N1 N2 / (A1 A2) int int f dA1 dA2 by n-point
/// Gauss-Legendre in each of the four coordinates (f = filament_M or filament_dM_dd of z2 - z1).
template <class F>
double thick_integral(const mesh::Box& c1, double N1, const mesh::Box& c2, double N2, int n, F f) {
  const solver::LineRule g = solver::gauss_legendre(n);
  double s = 0;
  for (std::size_t i = 0; i < g.x.size(); ++i)
    for (std::size_t j = 0; j < g.x.size(); ++j)
      for (std::size_t k = 0; k < g.x.size(); ++k)
        for (std::size_t l = 0; l < g.x.size(); ++l) {
          const double r1 = 0.5 * (c1.r0 + c1.r1) + 0.5 * (c1.r1 - c1.r0) * g.x[i];
          const double z1 = 0.5 * (c1.z0 + c1.z1) + 0.5 * (c1.z1 - c1.z0) * g.x[j];
          const double r2 = 0.5 * (c2.r0 + c2.r1) + 0.5 * (c2.r1 - c2.r0) * g.x[k];
          const double z2 = 0.5 * (c2.z0 + c2.z1) + 0.5 * (c2.z1 - c2.z0) * g.x[l];
          s += g.w[i] * g.w[j] * g.w[k] * g.w[l] * f(r1, r2, z2 - z1);
        }
  return N1 * N2 * s / 16;  // the half-width Jacobians cancel against 1 / (A1 A2)
}

/// F_z on coil 2 with I1 = 1 A, I2 = 2 A: the exact I1 I2 dM/dz2 and the FE value three ways
/// (Lorentz, stress tensor, virtual work over +-0.25 mm) on one band mesh of size @p h_mesh.
struct CoaxialForces {
  double exact = 0, lorentz = 0, stress = 0, virtual_work = 0;
};

inline CoaxialForces coaxial_forces(double h_mesh) {
  const CoaxialCoils cc;
  const double I1 = 1.0, I2 = 2.0;
  CoaxialForces f;
  f.exact = I1 * I2 * thick_integral(cc.c1, cc.N1, cc.c2, cc.N2, 12, filament_dM_dd);
  const mesh::Problem pb = coaxial_problem(cc, I1, I2, h_mesh);
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  solver::MagnetostaticSolver sv(pb, m);
  const solver::Solution s = sv.solve();
  solver::MagnetostaticSolver sv0(coaxial_problem(cc, I1, 0.0, h_mesh), m);
  const solver::Solution s0 = sv0.solve();
  const postproc::PostprocOptions po;
  const postproc::SaturationAnalyzer sat(sv, po);
  const postproc::SweepRow row = postproc::evaluate_row(sv, s, s0.A, 1, 1.0, sat, postproc::free_air_elements(sv, 1), po);
  f.lorentz = row.F_lorentz;
  f.stress = row.F_stress;
  // Virtual work: W' at the window moved by -dz, 0, +dz on the same mesh (T3.5), (T3.6).
  const double dz = 0.25e-3;
  std::vector<double> x = {-dz, 0.0, dz}, W;
  for (double d : x) {
    sv.set_sources(coaxial_problem(cc, I1, I2, h_mesh, d));
    W.push_back(sv.solve(&s).coenergy_J);
  }
  f.virtual_work = postproc::derivative_3pt(x, W)[1];
  std::printf("coaxial coils, h = %.2f mm: exact %.8e N, Lorentz %.8e (%.2e), stress %.8e (%.2e), virtual %.8e (%.2e)\n",
              h_mesh * 1e3, f.exact, f.lorentz, f.lorentz / f.exact - 1, f.stress, f.stress / f.exact - 1,
              f.virtual_work, f.virtual_work / f.exact - 1);
  return f;
}

}  // namespace vca::test
