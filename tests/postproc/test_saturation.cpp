// Saturation map and magnet operating point (docs/theory.md 3.3): the sampling lattice, disc
// averages, knee fraction and the demagnetisation check against manufactured fields with known
// answers; and (label slow) the convergence of the verdict quantities under refinement while the
// pointwise maximum at a re-entrant iron corner grows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <vca/common/constants.hpp>
#include <vca/mesh/mesher.hpp>
#include <vca/postproc/saturation.hpp>
#include <vca/postproc/sweep.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

#include "fixtures.hpp"

using namespace vca;
using namespace vca::postproc;

namespace {

mesh::MaterialSpec linear(const std::string& name, double mu_r) {
  mesh::MaterialSpec m;
  m.name = name;
  m.mu_r = mu_r;
  return m;
}

// A structured P2 mesh of [0, 20] x [0, 20] mm (1 mm cells) with an iron block r in [5, 15],
// z in [5, 10] mm and a magnet block r in [5, 15], z in [12, 18] mm (magnetised +z), air
// elsewhere. No solve: the tests impose A.
struct Blocks {
  mesh::Problem pb;
  mesh::TriMesh m;
  Blocks(double H_knee = -800e3) {
    m = mesh::structured_rectangle({0, 0.020, 0, 0.020}, 20, 20, "air", "air");
    m.regions = {{"iron", "iron", mesh::RegionKind::Normal},
                 {"magnet", "pm", mesh::RegionKind::Normal},
                 {"air", "air", mesh::RegionKind::Background}};
    for (std::size_t t = 0; t < m.num_triangles(); ++t) {
      const mesh::Point c = m.centroid(t);
      const bool in_r = c.x() > 0.005 && c.x() < 0.015;
      m.tri_region[t] = in_r && c.y() > 0.005 && c.y() < 0.010 ? 0 : (in_r && c.y() > 0.012 && c.y() < 0.018 ? 1 : 2);
    }
    mesh::make_order2(m);
    pb.materials["air"] = linear("air", 1.0);
    pb.materials["iron"] = linear("iron", 1000.0);  // is_iron(); B_knee 1.5 T (default)
    mesh::MaterialSpec pm;
    pm.name = "pm";
    pm.kind = mesh::MaterialKind::PermanentMagnet;
    pm.Br = 1.2;
    pm.mu_r = 1.05;
    pm.H_knee = H_knee;
    pb.materials["pm"] = pm;
    pb.magnets.push_back({1, std::numbers::pi / 2});
  }
};

// A = c r^2: B = (0, 3 c r), in the P2 space (exact at every point).
Eigen::VectorXd quadratic_A(const mesh::TriMesh& m, double c) {
  Eigen::VectorXd A(static_cast<Eigen::Index>(m.nodes.size()));
  for (std::size_t n = 0; n < m.nodes.size(); ++n) A[static_cast<Eigen::Index>(n)] = c * m.nodes[n].x() * m.nodes[n].x();
  return A;
}

}  // namespace

TEST(FieldSampler, LinearFieldAndDiscAverages) {
  const Blocks b;
  const double c = 50.0;  // B_z = 150 r: 1.5 T at r = 10 mm
  const Eigen::VectorXd A = quadratic_A(b.m, c);
  const FieldSampler fs(b.m, {0, 1}, 0.125e-3);
  ASSERT_EQ(fs.lattices().size(), 2u);
  // 10 x 5 mm at 0.125 mm: 80 x 40 cells, all inside the block.
  EXPECT_EQ(fs.lattices()[0].samples.size(), 80u * 40u);
  std::vector<Eigen::Vector2d> B;
  fs.evaluate_B(A, B);
  double err = 0;
  for (std::size_t s = 0; s < fs.size(); ++s)
    err = std::max(err, (B[s] - Eigen::Vector2d(0, 3 * c * fs.point(s).x())).norm());
  EXPECT_LT(err, 1e-12);
  // Disc average of a linear field over a symmetric (unclipped) lattice disc = the centre value.
  const RegionLattice& L = fs.lattices()[0];
  std::vector<double> v;
  for (std::size_t s : L.samples) v.push_back(B[s][1]);
  const double R = 0.5e-3;
  const auto avg = fs.disc_average(L, v, R);
  double err_in = 0;
  std::size_t interior = 0;
  for (std::size_t i = 0; i < avg.size(); ++i) {
    const mesh::Point& p = fs.point(L.samples[i]);
    if (p.x() > 0.005 + R && p.x() < 0.015 - R && p.y() > 0.005 + R && p.y() < 0.010 - R) {
      err_in = std::max(err_in, std::abs(avg[i] - 3 * c * p.x()));
      ++interior;
    } else {
      // Clipped by the region: the mean of the samples inside, within the disc's range.
      EXPECT_GE(avg[i], 3 * c * (p.x() - R) - 1e-12);
      EXPECT_LE(avg[i], 3 * c * (p.x() + R) + 1e-12);
    }
  }
  EXPECT_GT(interior, 2000u);
  EXPECT_LT(err_in, 1e-12);
  // The single-centre version agrees with the prefix-sum one (clipped discs included).
  for (std::size_t i : {std::size_t{0}, std::size_t{37}, std::size_t{1500}, avg.size() - 1})
    EXPECT_NEAR(fs.disc_average_at(L, v, R, i), avg[i], 1e-12) << i;
}

TEST(Saturation, KneeFractionMaximaAndElementMap) {
  const Blocks b;
  const double c = 50.0;
  solver::MagnetostaticSolver sv(b.pb, b.m);
  const SaturationAnalyzer an(sv, PostprocOptions{});
  const SaturationReport rep = an.analyze(quadratic_A(b.m, c));
  ASSERT_EQ(rep.iron.size(), 1u);
  const IronRegionReport& ir = rep.iron[0];
  // |B| = 150 r > 1.5 T for r > 10 mm: volume fraction (15^2 - 10^2) / (15^2 - 5^2) = 0.625. The
  // knee lies on a lattice cell boundary and the r-weighted midpoint rule is exact for the
  // linear weight: exact to round-off.
  EXPECT_NEAR(ir.fraction_above_knee, 0.625, 1e-12);
  EXPECT_NEAR(rep.sat_fraction, 0.625, 1e-12);
  EXPECT_NEAR(ir.volume_m3, common::constants::pi * (0.015 * 0.015 - 0.005 * 0.005) * 0.005, 1e-12 * ir.volume_m3);
  // Mean |B| = 150 int r^2 dr / int r dr over [5, 15] mm.
  const double mean = 150 * (2.0 / 3) * (std::pow(0.015, 3) - std::pow(0.005, 3)) / (0.015 * 0.015 - 0.005 * 0.005);
  EXPECT_NEAR(ir.B_mean_T, mean, 1e-4 * mean);  // midpoint rule on r^2: O(delta^2)
  // Pointwise maximum: the largest quadrature-point r below 15 mm; disc maximum within R of the edge.
  EXPECT_LT(ir.B_max_T, 150 * 0.015);
  EXPECT_GT(ir.B_max_T, 150 * 0.0145);
  EXPECT_LT(ir.B_avg_max_T, 150 * 0.015);
  EXPECT_GT(ir.B_avg_max_T, 150 * (0.015 - 0.5e-3));
  EXPECT_NEAR(ir.B_avg_max_at.x(), 0.015, 0.5e-3);
  // A knee override in [postproc].
  PostprocOptions po;
  po.B_knee = 0.75;  // r > 5 mm: all of it
  EXPECT_NEAR(SaturationAnalyzer(sv, po).analyze(quadratic_A(b.m, c)).sat_fraction, 1.0, 1e-12);
  // Element map: the element mean of 150 r, NaN outside iron.
  const auto eB = an.iron_element_B(quadratic_A(b.m, c));
  for (std::size_t t = 0; t < b.m.num_triangles(); ++t) {
    if (b.m.tri_region[t] != 0) {
      EXPECT_TRUE(std::isnan(eB[t]));
      continue;
    }
    EXPECT_NEAR(eB[t], 150 * b.m.centroid(t).x(), 150 * 0.5e-3);
  }
}

// Issue 13.2: the disc-averaged maximum never exceeds the pointwise maximum (both over the same
// lattice samples, the pointwise one over the quadrature points too), in every iron region of the
// paper case over a short sweep and at a field with a steep gradient.
TEST(Saturation, DiscAverageNeverExceedsThePointwiseMaximum) {
  SweepOptions so;
  so.x = {0.0, 32.5e-3, 65e-3};
  so.progress = false;
  const SweepResult r = run_sweep(test::paper_case().model, so);
  for (const SweepRow& row : r.rows) {
    EXPECT_LE(row.sat.B_avg_max_iron_T, row.sat.B_max_iron_T) << row.x;
    for (const IronRegionReport& ir : row.sat.iron) EXPECT_LE(ir.B_avg_max_T, ir.B_max_T) << ir.region << " " << row.x;
  }
  const Blocks b;
  solver::MagnetostaticSolver sv(b.pb, b.m);
  const SaturationReport rep = SaturationAnalyzer(sv, PostprocOptions{}).analyze(quadratic_A(b.m, 50.0));
  for (const IronRegionReport& ir : rep.iron) EXPECT_LE(ir.B_avg_max_T, ir.B_max_T);
}

TEST(Saturation, MagnetOperatingPointAndDemagnetisationCheck) {
  // B.d = B_z = 3 c r in the magnet (r in [5, 15] mm); H.d = nu_m (B.d - Br). Choose c so that
  // the disc-averaged minimum (near r = 5 mm) gives H.d between H_knee and 0.9 H_knee.
  const double c = 2.0;  // B_z = 6 r: 0.03 T at 5 mm
  const double nu_m = common::constants::nu0 / 1.05;
  const Eigen::VectorXd A = quadratic_A(Blocks().m, c);
  // H.d at B.d ~ 0.03..0.033 T: nu_m (0.031 - 1.2) ~ -886 kA/m. Knee -950 kA/m: passes without a
  // margin (-886 > -950), fails with 10 % (-886 < -855).
  const Blocks b(-950e3);
  solver::MagnetostaticSolver sv(b.pb, b.m);
  PostprocOptions po;
  po.demag_margin = 0.0;
  const SaturationReport ok = SaturationAnalyzer(sv, po).analyze(A);
  ASSERT_EQ(ok.magnets.size(), 1u);
  const MagnetReport& mr = ok.magnets[0];
  EXPECT_NEAR(mr.direction[1], 1.0, 1e-15);
  EXPECT_GE(mr.Bd_avg_min_T, 6 * 0.005 - 1e-12);
  EXPECT_LE(mr.Bd_avg_min_T, 6 * 0.0055);
  EXPECT_NEAR(mr.Bd_avg_min_at.x(), 0.005, 0.5e-3);
  EXPECT_NEAR(mr.Hd_at_min_A_per_m, nu_m * (mr.Bd_avg_min_T - 1.2), 1e-9 * nu_m);
  EXPECT_LT(mr.Bd_min_T, mr.Bd_avg_min_T);  // pointwise below the average
  EXPECT_TRUE(mr.has_knee);
  EXPECT_TRUE(mr.demag_ok);
  EXPECT_TRUE(ok.demag_ok);
  EXPECT_DOUBLE_EQ(ok.Bm_min_T, mr.Bd_avg_min_T);
  po.demag_margin = 0.1;
  const SaturationReport bad = SaturationAnalyzer(sv, po).analyze(A);
  EXPECT_NEAR(bad.magnets[0].Hd_limit_A_per_m, 0.9 * -950e3, 1e-6);
  EXPECT_FALSE(bad.magnets[0].demag_ok);
  EXPECT_FALSE(bad.demag_ok);
  // Without a knee in the material there is nothing to check against.
  const Blocks none(0.0);
  solver::MagnetostaticSolver sv2(none.pb, none.m);
  const SaturationReport nk = SaturationAnalyzer(sv2, po).analyze(A);
  EXPECT_FALSE(nk.magnets[0].has_knee);
  EXPECT_TRUE(nk.demag_ok);
}
