// The CVCA builder against the reference table of shared/cases/paper_cvca.md ("The paper case in
// numbers"): R_A = 25, L_A = 78, L_c = 71, coil r [16, 19], z [7 + x, 78 + x], steel and magnet boxes.
#include <gtest/gtest.h>

#include <vca/mesh/cvca.hpp>

using namespace vca::mesh;

namespace {
void expect_box(const Problem& p, const std::string& name, Box ref_mm, const std::string& material) {
  const int k = p.region_index(name);
  ASSERT_GE(k, 0) << name;
  const Region& r = p.regions[static_cast<std::size_t>(k)];
  const Box b = r.boundary.bounding_box();
  const double tol = 1e-12;
  EXPECT_NEAR(b.r0, ref_mm.r0 * 1e-3, tol) << name;
  EXPECT_NEAR(b.r1, ref_mm.r1 * 1e-3, tol) << name;
  EXPECT_NEAR(b.z0, ref_mm.z0 * 1e-3, tol) << name;
  EXPECT_NEAR(b.z1, ref_mm.z1 * 1e-3, tol) << name;
  EXPECT_EQ(r.boundary.vertices.size(), 4u) << name;
  EXPECT_EQ(r.material, material) << name;
}
}  // namespace

TEST(Cvca, PaperDerivedDimensions) {
  const CvcaParams p;  // defaults are the paper's design
  EXPECT_NEAR(p.R_A(), 25e-3, 1e-15);
  EXPECT_NEAR(p.L_A(), 78e-3, 1e-15);
  EXPECT_NEAR(p.L_c(), 71e-3, 1e-15);
  EXPECT_NEAR(p.coil_r0(), 16e-3, 1e-15);
  EXPECT_NEAR(p.coil_r1(), 19e-3, 1e-15);
  // J = 6 A/mm^2 over 3 x 71 mm^2 = 1278 ampere-turns; I = 1278 / 710 = 1.8 A.
  EXPECT_NEAR(p.N * p.current(), 1278.0, 1e-9);
  EXPECT_NEAR(p.current(), 1.8, 1e-12);
}

TEST(Cvca, RegionsAtZeroMatchReferenceTable) {
  const Problem p = build_cvca(CvcaParams{}, 0.0);
  expect_box(p, "bottom_plate", {0, 25, 0, 6}, "steel_1010");
  expect_box(p, "lower_yoke", {0, 15, 6, 12}, "steel_1010");
  expect_box(p, "magnet", {0, 15, 12, 72}, "ndfeb_n42");
  expect_box(p, "pole", {0, 15, 72, 78}, "steel_1010");
  expect_box(p, "shell", {20, 25, 6, 78}, "steel_1010");
  expect_box(p, "coil", {16, 19, 7, 78}, "copper");
  EXPECT_LT(p.region_index("magnet_ring"), 0);  // r_m = r: no ring
  ASSERT_EQ(p.magnets.size(), 1u);
  EXPECT_NEAR(p.magnets[0].direction, M_PI / 2, 1e-15);  // +z
  ASSERT_EQ(p.coils.size(), 1u);
  EXPECT_NEAR(p.coils[0].current, 1.8, 1e-12);
  EXPECT_EQ(p.coils[0].turns, 710);
}

TEST(Cvca, CoilMovesWithPosition) {
  for (double x_mm : {0.0, 0.5, 32.5, 65.0}) {
    const Problem p = build_cvca(CvcaParams{}, x_mm * 1e-3);
    expect_box(p, "coil", {16, 19, 7 + x_mm, 78 + x_mm}, "copper");
  }
  // At x = s the coil bottom is level with the pole's lower face (z = 72): the pole stays covered.
  const Problem p = build_cvca(CvcaParams{}, 65e-3);
  EXPECT_NEAR(p.regions[static_cast<std::size_t>(p.region_index("coil"))].boundary.bounding_box().z0, 72e-3, 1e-15);
}

TEST(Cvca, BandModelHasWindowAtPosition) {
  const Problem p = build_cvca(CvcaParams{}, 10e-3, CoilModel::Band);
  expect_box(p, "coil_band", {16, 19, 7, 143}, "copper");
  ASSERT_TRUE(p.coils[0].window.has_value());
  EXPECT_NEAR(p.coils[0].window->z0, 17e-3, 1e-15);
  EXPECT_NEAR(p.coils[0].window->z1, 88e-3, 1e-15);
}

TEST(Cvca, MagnetRingWhenMagnetIsNarrower) {
  CvcaParams q;
  q.r_m = 12e-3;
  const Problem p = build_cvca(q, 0.0);
  expect_box(p, "magnet", {0, 12, 12, 72}, "ndfeb_n42");
  expect_box(p, "magnet_ring", {12, 15, 12, 72}, "air");
}
