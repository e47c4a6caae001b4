// Case-file parsing: conversions to SI, defaults, and every class of mistake reported with file,
// key, line and reason (issue 2).
#include <gtest/gtest.h>

#include <vca/common/constants.hpp>
#include <vca/common/units.hpp>

#include "case_fixture.hpp"

using namespace vca;
using vca::test::expect_case_error;
using vca::test::write_case;

TEST(CaseFile, GenericCaseConvertsToSI) {
  const auto c = casefile::load_case(write_case("generic.toml", test::generic_case));
  ASSERT_EQ(c.model.base.regions.size(), 2u);
  EXPECT_DOUBLE_EQ(c.model.base.regions[0].boundary.bounding_box().r1, 10e-3);
  ASSERT_EQ(c.model.base.coils.size(), 1u);
  EXPECT_DOUBLE_EQ(c.model.base.coils[0].current, 2.0);
  EXPECT_NEAR(c.model.base.coils[0].area, 3e-3 * 10e-3, 1e-18);
  // N I / A = 100 * 2 / 30 mm^2 = 6.667 A/mm^2.
  EXPECT_NEAR(c.model.base.coils[0].current_density(), 200.0 / 30e-6, 1e-6);
  // Automatic semicircle about the model's middle (z = 10 mm) with the default boundary (open,
  // since issue 14) and its padding factor 1.5: the shell's inner radius is 1.5 x the distance
  // to the farthest corner (15, 0) / (15, 20) mm.
  EXPECT_EQ(c.model.base.boundary.kind, mesh::BoundaryKind::Open);
  EXPECT_EQ(c.model.base.boundary.shape, mesh::DomainShape::Semicircle);
  EXPECT_NEAR(c.model.base.boundary.radius, 1.5 * std::hypot(15e-3, 10e-3), 1e-15);
}

TEST(CaseFile, GrossCurrentDensityGivesCurrentPerTurn) {
  const auto c = casefile::load_case(write_case("jcoil.toml", R"(
[[region]]
name = "w"
material = "copper"
rect_mm = [10, 12, 0, 5]
[[coil]]
region = "w"
turns = 50
J_A_per_mm2 = 4
direction = "-phi"
)"));
  // I = J A / N = 4e6 * 10e-6 / 50 = 0.8 A, negative direction.
  EXPECT_NEAR(c.model.base.coils[0].current, -0.8, 1e-12);
}

TEST(CaseFile, PaperCaseMatchesTable3) {
  const auto c = casefile::load_case(test::paper_case_path());
  ASSERT_TRUE(c.model.cvca.has_value());
  const auto& p = *c.model.cvca;
  EXPECT_DOUBLE_EQ(p.r, 15e-3);
  EXPECT_DOUBLE_EQ(p.g, 5e-3);
  EXPECT_DOUBLE_EQ(p.r_m, 15e-3);
  EXPECT_DOUBLE_EQ(p.l_m, 60e-3);
  EXPECT_DOUBLE_EQ(p.l, 6e-3);
  EXPECT_DOUBLE_EQ(p.J, 6e6);
  EXPECT_DOUBLE_EQ(p.N, 710);
  // Default sweep: the whole stroke in 0.5 mm steps = 131 positions (issue 4).
  ASSERT_EQ(c.sweep.x.size(), 131u);
  EXPECT_DOUBLE_EQ(c.sweep.x.front(), 0.0);
  EXPECT_NEAR(c.sweep.x.back(), 65e-3, 1e-15);
  EXPECT_EQ(c.model.base.materials.at("steel_1010").kind, mesh::MaterialKind::Nonlinear);
}

TEST(CaseFile, MaterialLibrary) {
  const auto lib = casefile::material_library();
  const auto& steel = lib.at("steel_1010");
  // FEMM's 1010 table as in shared/data/steel_1010_bh.csv: 23 points, (1591.5 A/m, 1.302 T).
  ASSERT_EQ(steel.bh_H.size(), 23u);
  EXPECT_DOUBLE_EQ(steel.bh_H[10], 1591.5);
  EXPECT_DOUBLE_EQ(steel.bh_B[10], 1.302);
  EXPECT_DOUBLE_EQ(steel.B_knee, 1.5);
  const auto& mag = lib.at("ndfeb_n42");
  EXPECT_EQ(mag.kind, mesh::MaterialKind::PermanentMagnet);
  EXPECT_DOUBLE_EQ(mag.Br, 1.3);
  // mu_r = Br / (mu0 Hcb) with Hcb = 955 kA/m.
  EXPECT_NEAR(mag.mu_r, 1.3 / (common::constants::mu0 * 955e3), 1e-4);
  EXPECT_DOUBLE_EQ(lib.at("copper").resistivity, 1.68e-8);
  EXPECT_DOUBLE_EQ(lib.at("air").mu_r, 1.0);
  EXPECT_DOUBLE_EQ(lib.at("aluminium").mu_r, 1.0);
}

TEST(CaseFile, CaseDefinedMaterialWithInlineTable) {
  const auto c = casefile::load_case(write_case("mat.toml", std::string(R"(
[materials.my_iron]
type = "nonlinear"
H_A_per_m = [0, 100, 200, 400, 1000]
B_T = [0, 0.5, 1.0, 1.4, 1.6]
[materials.my_magnet]
type = "magnet"
Br_T = 1.2
Hc_kA_per_m = 900
)") + test::generic_case));
  EXPECT_EQ(c.model.base.materials.at("my_iron").bh_B.back(), 1.6);
  EXPECT_NEAR(c.model.base.materials.at("my_magnet").mu_r, 1.2 / (common::constants::mu0 * 900e3), 1e-12);
}

// ---- errors: each names file, key, (line) and reason ----

TEST(CaseFileErrors, SyntaxError) {
  const auto e = expect_case_error("syntax.toml", "[cvca\nr_mm = 1\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_NE(e.reason().find("syntax"), std::string::npos);
}

TEST(CaseFileErrors, MissingKey) {
  const auto e = expect_case_error("missing.toml", R"([cvca]
r_mm = 15
g_mm = 5
l_m_mm = 60
l_mm = 6
c_mm = 2
s_mm = 65
N = 710
J_A_per_mm2 = 6
x1_mm = 6
x2_mm = 5
)");
  EXPECT_EQ(e.key(), "cvca.x3_mm");
  EXPECT_NE(e.reason().find("missing"), std::string::npos);
  EXPECT_EQ(e.line(), 1);
}

TEST(CaseFileErrors, UnknownKeyAndUnknownSection) {
  auto e = expect_case_error("unknown.toml", std::string(test::generic_case) + "[mesh]\nsize_mn = 2\n");
  EXPECT_EQ(e.key(), "mesh.size_mn");
  EXPECT_GT(e.line(), 15);
  EXPECT_NE(e.reason().find("unknown key"), std::string::npos);
  e = expect_case_error("unknown2.toml", std::string(test::generic_case) + "[meshing]\nsize_mm = 2\n");
  EXPECT_EQ(e.key(), "meshing");
}

TEST(CaseFileErrors, WrongType) {
  const auto e = expect_case_error("type.toml", R"([[region]]
name = "a"
material = "air"
rect_mm = [0, "ten", 0, 5]
)");
  EXPECT_EQ(e.key(), "region[0].rect_mm[1]");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.reason().find("expected a number"), std::string::npos);
}

TEST(CaseFileErrors, NegativeLength) {
  const std::string text = std::string(R"([cvca]
r_mm = 15
g_mm = -5
)");
  const auto e = expect_case_error("neg.toml", text);
  EXPECT_EQ(e.key(), "cvca.g_mm");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.reason().find("positive"), std::string::npos);
}

TEST(CaseFileErrors, OverlappingRegions) {
  const auto e = expect_case_error("overlap.toml", R"(
[[region]]
name = "a"
material = "steel_1010"
rect_mm = [0, 10, 0, 10]
[[region]]
name = "b"
material = "air"
rect_mm = [5, 15, 5, 15]
)");
  EXPECT_NE(std::string(e.what()).find("overlaps region 'a'"), std::string::npos) << e.what();
  EXPECT_EQ(e.key(), "region 'b'");
}

TEST(CaseFileErrors, ContainedAndIdenticalRegionsOverlap) {
  expect_case_error("contained.toml", R"(
[[region]]
name = "a"
material = "steel_1010"
rect_mm = [0, 10, 0, 10]
[[region]]
name = "b"
material = "air"
rect_mm = [2, 4, 2, 4]
)");
  expect_case_error("identical.toml", R"(
[[region]]
name = "a"
material = "steel_1010"
rect_mm = [0, 10, 0, 10]
[[region]]
name = "b"
material = "air"
rect_mm = [0, 10, 0, 10]
)");
}

TEST(CaseFileErrors, SharedEdgesAreNotOverlaps) {
  EXPECT_NO_THROW(casefile::load_case(write_case("touch.toml", R"(
[[region]]
name = "a"
material = "steel_1010"
rect_mm = [0, 10, 0, 10]
[[region]]
name = "b"
material = "air"
rect_mm = [0, 5, 10, 15]
[[region]]
name = "c"
material = "air"
polygon_mm = [[10, 0], [20, 0], [20, 10], [10, 10], [10, 0]]
)")));
}

TEST(CaseFileErrors, OpenPolygon) {
  const auto e = expect_case_error("open.toml", R"(
[[region]]
name = "tri"
material = "air"
polygon_mm = [[0, 0], [10, 0], [0, 10]]
)");
  EXPECT_EQ(e.key(), "region[0].polygon_mm");
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(e.reason().find("open"), std::string::npos);
}

TEST(CaseFileErrors, SelfIntersectingPolygon) {
  const auto e = expect_case_error("bowtie.toml", R"(
[[region]]
name = "bow"
material = "air"
polygon_mm = [[0, 0], [10, 10], [10, 0], [0, 10], [0, 0]]
)");
  EXPECT_NE(e.reason().find("self-intersecting"), std::string::npos) << e.what();
}

TEST(CaseFileErrors, CoilOutsideDomain) {
  const auto e = expect_case_error("outside.toml", std::string(test::generic_case) + R"(
[boundary]
type = "dirichlet"
radius_mm = 12
)");
  EXPECT_EQ(e.key(), "boundary.radius_mm");
  EXPECT_NE(e.reason().find("outside the domain"), std::string::npos) << e.what();
}

TEST(CaseFileErrors, CoilWindowOutsideBand) {
  const auto e = expect_case_error("window.toml", R"(
[[region]]
name = "band"
material = "copper"
rect_mm = [10, 12, 0, 50]
[[coil]]
region = "band"
current_A = 1
window_mm = [10, 12, 40, 60]
)");
  EXPECT_NE(e.reason().find("outside its band"), std::string::npos) << e.what();
}

TEST(CaseFileErrors, NonMonotoneBHTable) {
  const auto e = expect_case_error("bh.toml", std::string(R"(
[materials.bad_iron]
type = "nonlinear"
H_A_per_m = [0, 100, 200, 150, 1000]
B_T = [0, 0.5, 1.0, 1.4, 1.6]
)") + test::generic_case);
  EXPECT_EQ(e.key(), "materials.bad_iron.H_A_per_m");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.reason().find("not strictly increasing at point 4"), std::string::npos) << e.what();
}

TEST(CaseFileErrors, BHTableMustStartAtZeroAndHaveEnoughPoints) {
  auto e = expect_case_error("bh0.toml", std::string(R"(
[materials.i]
type = "nonlinear"
H_A_per_m = [10, 100, 200, 300, 1000]
B_T = [0.1, 0.5, 1.0, 1.4, 1.6]
)") + test::generic_case);
  EXPECT_NE(e.reason().find("start at H = 0"), std::string::npos);
  e = expect_case_error("bh1.toml", std::string(R"(
[materials.i]
type = "nonlinear"
H_A_per_m = [0, 100, 200]
B_T = [0, 0.5, 1.0]
)") + test::generic_case);
  EXPECT_NE(e.reason().find("at least 5"), std::string::npos);
}

TEST(CaseFileErrors, UnknownMaterialAndCoilRegion) {
  auto e = expect_case_error("mat.toml", R"(
[[region]]
name = "a"
material = "unobtainium"
rect_mm = [0, 10, 0, 10]
)");
  EXPECT_NE(e.reason().find("unknown material 'unobtainium'"), std::string::npos);
  e = expect_case_error("coilreg.toml", std::string(test::generic_case) + R"(
[[coil]]
region = "nowhere"
current_A = 1
)");
  EXPECT_EQ(e.key(), "coil[1].region");
}

TEST(CaseFileErrors, MagneticCoilAndMagnetWithoutDirection) {
  auto e = expect_case_error("ironcoil.toml", R"(
[[region]]
name = "w"
material = "steel_1010"
rect_mm = [10, 12, 0, 5]
[[coil]]
region = "w"
current_A = 1
)");
  EXPECT_NE(e.reason().find("non-magnetic"), std::string::npos);
  e = expect_case_error("magnodir.toml", R"(
[[region]]
name = "m"
material = "ndfeb_n42"
rect_mm = [0, 10, 0, 5]
)");
  EXPECT_NE(e.reason().find("[[magnet]]"), std::string::npos);
}

TEST(CaseFileErrors, CvcaConstraints) {
  const std::string base = R"([cvca]
r_mm = 15
g_mm = 5
l_m_mm = 60
l_mm = 6
s_mm = 65
N = 710
J_A_per_mm2 = 6
x1_mm = 6
x2_mm = 5
x3_mm = 6
)";
  auto e = expect_case_error("rm.toml", base + "c_mm = 2\nr_m_mm = 16\n");
  EXPECT_EQ(e.key(), "cvca.r_m_mm");
  e = expect_case_error("gc.toml", base + "c_mm = 5\n");
  EXPECT_EQ(e.key(), "cvca.c_mm");
  e = expect_case_error("stroke.toml", base + "c_mm = 2\nx_mm = 70\n");
  EXPECT_EQ(e.key(), "cvca.x_mm");
  e = expect_case_error("nan.toml", base + "c_mm = 2\nx_mm = nan\n");  // one stroke check: finite too
  EXPECT_EQ(e.key(), "cvca.x_mm");
  e = expect_case_error("both.toml", base + "c_mm = 2\nI_A = 1.8\n");
  EXPECT_EQ(e.key(), "cvca.I_A");
}

TEST(CaseFileErrors, SweepOutsideStroke) {
  std::string text;
  {
    std::ifstream in(test::paper_case_path());
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("x_stop_mm = 65"), 14, "x_stop_mm = 70");
  const auto e = expect_case_error("sweep.toml", text);
  EXPECT_NE(e.reason().find("outside the stroke"), std::string::npos);
}
