// Convergence studies (label slow; docs/validation.md "Post-processing"):
// 1. the force between two coaxial coils three ways at h = 0.8, 0.4, 0.2 mm against the exact one;
// 2. the saturation verdict under refinement. An iron body with a re-entrant 270-degree corner in a uniform axial field:
// a cylinder r < 10 mm, -10 < z < 0 mm with a neck r < 5 mm, 0 < z < 10 mm (linear iron,
// mu_r = 1000, so that the corner singularity is not softened by saturation), B0 = 0.25 T at the
// far boundary (A = B0 r / 2 on a semicircle of 60 mm). The neck collects the flux: |B| passes the
// 1.5 T knee in part of it. Meshes of uniform size h = 1, 0.5, 0.25, 0.125 mm in and around the iron.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <vca/mesh/mesher.hpp>
#include <vca/postproc/saturation.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

namespace {

struct Verdict {
  std::size_t dofs = 0;
  double B_max = 0, B_avg_max = 0, fraction = 0;
};

Verdict solve_corner(double h) {
  mesh::Problem pb;
  pb.name = "corner";
  pb.materials = casefile::material_library();
  mesh::MaterialSpec iron;
  iron.name = "iron";
  iron.mu_r = 1000;
  pb.materials["iron"] = iron;
  mesh::Region r;
  r.name = "iron";
  r.material = "iron";
  r.boundary.vertices = {{0, -0.010}, {0.010, -0.010}, {0.010, 0}, {0.005, 0}, {0.005, 0.010}, {0, 0.010}};
  pb.regions.push_back(r);
  pb.boundary.kind = mesh::BoundaryKind::UniformField;
  pb.boundary.shape = mesh::DomainShape::Semicircle;
  pb.boundary.radius = 0.060;
  pb.boundary.center_z = 0.0;
  pb.boundary.B0 = 0.25;
  pb.mesh.size = h;
  pb.mesh.max_size = 0.006;
  pb.mesh.order = 2;
  pb.mesh.refine.push_back({{0, 0.012, -0.012, 0.012}, h});
  pb.finalise("corner");
  const mesh::TriMesh m = mesh::generate_mesh(pb);
  solver::MagnetostaticSolver sv(pb, m);
  const solver::Solution s = sv.solve();
  const SaturationReport rep = SaturationAnalyzer(sv, PostprocOptions{}).analyze(s.A);
  Verdict v{sv.dofs(), rep.B_max_iron_T, rep.B_avg_max_iron_T, rep.sat_fraction};
  std::printf("h = %.3f mm: %7zu unknowns, pointwise max %.4f T (at r %.3f z %.3f mm), disc-averaged max %.5f T, "
              "fraction above 1.5 T %.5f\n",
              h * 1e3, v.dofs, v.B_max, rep.iron[0].B_max_at.x() * 1e3, rep.iron[0].B_max_at.y() * 1e3, v.B_avg_max,
              v.fraction);
  return v;
}

}  // namespace

TEST(SaturationConvergence, VerdictConvergesWhilePointwiseMaximumGrows) {
  std::vector<Verdict> v;
  for (double h : {1.0e-3, 0.5e-3, 0.25e-3, 0.125e-3}) v.push_back(solve_corner(h));
  const Verdict& f = v.back();
  // The pointwise maximum (quadrature points next to the corner) grows like h^(-1/3), the corner
  // singularity of a 270-degree iron corner with mu_r >> 1 (measured 5.06, 6.10, 7.56, 10.6 T):
  // at least 15 % per halving of h, doubling over the four meshes.
  for (std::size_t k = 1; k < v.size(); ++k) EXPECT_GT(v[k].B_max, 1.15 * v[k - 1].B_max) << k;
  EXPECT_GT(f.B_max, 2.0 * v.front().B_max);
  // The verdict quantities settle (measured: disc-averaged max 3.265, 3.322, 3.305, 3.316 T;
  // fraction 0.22055, 0.22100, 0.22094, 0.22119): every mesh within 2 % (disc) and 0.5 %
  // (fraction) of the finest, the last halving within 0.5 % and 0.2 %, and the deviation from
  // the finest shrinks with refinement. Errors of the disc average fall like h^(2/3) (the L2 error
  // of B near the singularity) with mesh-topology noise of a few 1e-3 on top.
  for (const Verdict& w : v) {
    EXPECT_NEAR(w.B_avg_max, f.B_avg_max, 0.02 * f.B_avg_max);
    EXPECT_NEAR(w.fraction, f.fraction, 0.005 * f.fraction);
    EXPECT_GT(w.fraction, 0.1);  // the knee is crossed in a good part of the iron
    EXPECT_LT(w.B_avg_max, 0.5 * f.B_max);
  }
  EXPECT_NEAR(v[2].B_avg_max, f.B_avg_max, 0.005 * f.B_avg_max);
  EXPECT_NEAR(v[2].fraction, f.fraction, 0.002 * f.fraction);
  EXPECT_LT(std::abs(v[2].B_avg_max - f.B_avg_max), std::abs(v[0].B_avg_max - f.B_avg_max));
}

TEST(CoaxialConvergence, ForceThreeWaysConvergeToTheExactForce) {
  // The coaxial pair of test_force.cpp at h = 0.8, 0.4, 0.2 mm (measured errors: Lorentz
  // -1.9e-3, 5.0e-4, 4.5e-5; stress 2.6e-5, 6e-7, -5e-7; virtual 3.9e-4, 2.9e-4, 3.6e-4).
  std::vector<test::CoaxialForces> f;
  for (double h : {0.8e-3, 0.4e-3, 0.2e-3}) f.push_back(test::coaxial_forces(h));
  auto err = [](double v, double ref) { return std::abs(v / ref - 1); };
  // Lorentz converges at order >= 1.3 per halving (a factor 2.5).
  EXPECT_LT(err(f[1].lorentz, f[1].exact), err(f[0].lorentz, f[0].exact) / 2.5);
  EXPECT_LT(err(f[2].lorentz, f[2].exact), err(f[1].lorentz, f[1].exact) / 2.5);
  for (const auto& g : f) {
    EXPECT_LT(err(g.stress, g.exact), 1e-4);
    EXPECT_LT(err(g.virtual_work, g.exact), 1e-3);  // difference truncation + self-energy noise
  }
}
