#pragma once
// Shared set-ups of the post-processing tests: the paper case, two coaxial coils (one moving as a
// window in a band). The independent references (Maxwell's filament formulas) are in
// tests/support (vca/test_support/coaxial.hpp), shared with tests/solver.
#include <cmath>
#include <string>

#include <vca/common/constants.hpp>
#include <vca/casefile/case.hpp>
#include <vca/mesh/problem.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/evaluate.hpp>
#include <vca/postproc/force.hpp>
#include <vca/test_support/coaxial.hpp>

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

/// coaxial_problem() with coil 2 as a region of its own (the conforming model: no window, fixed).
inline mesh::Problem conforming_coaxial_problem(const CoaxialCoils& cc, double I1, double I2, double h) {
  mesh::Problem pb = coaxial_problem(cc, I1, I2, h);
  pb.regions[1] = rect_region("coil2", "copper", cc.c2);
  pb.coils[1].window.reset();
  pb.coils[1].moves = false;
  pb.finalise("coaxial");
  return pb;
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
