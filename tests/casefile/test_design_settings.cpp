// The [design] section: paper defaults, units converted once, the working point from the
// magnet's line, strict keys with file/key/line in every error.
#include <gtest/gtest.h>

#include <string>

#include <toml++/toml.h>

#include <vca/common/constants.hpp>
#include <vca/common/error.hpp>
#include <vca/design/settings.hpp>

#include "readers.hpp"

using namespace vca::design;
using vca::common::InputError;

namespace {
std::map<std::string, vca::mesh::MaterialSpec> library() {
  std::map<std::string, vca::mesh::MaterialSpec> m;
  vca::mesh::MaterialSpec n42;
  n42.name = "ndfeb_n42";
  n42.kind = vca::mesh::MaterialKind::PermanentMagnet;
  n42.Br = 1.3;
  n42.mu_r = 1.0833;
  m[n42.name] = n42;
  vca::mesh::MaterialSpec steel;
  steel.name = "steel_1010";
  steel.kind = vca::mesh::MaterialKind::Nonlinear;
  steel.B_knee = 1.6;
  m[steel.name] = steel;
  return m;
}
DesignSettings read(const std::string& text, const vca::mesh::CvcaParams* cvca = nullptr) {
  const toml::table root = toml::parse(text);
  return vca::casefile::detail::read_design(root, "case.toml", library(), cvca);
}
std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const vca::common::InputError& e) {
    return e.key() + " @" + std::to_string(e.line()) + ": " + e.reason();
  }
  return "no error";
}
}  // namespace

TEST(DesignSettings, PaperDefaults) {
  const auto s = read("");  // no [design] at all
  EXPECT_DOUBLE_EQ(s.bounds.B_g.hi, 2.0);
  EXPECT_DOUBLE_EQ(s.bounds.J.hi, 6.5e6);
  EXPECT_DOUBLE_EQ(s.bounds.l_m.hi, 0.9);
  EXPECT_DOUBLE_EQ(s.bounds.l.hi, 0.09);
  EXPECT_DOUBLE_EQ(s.spec.F, 15.0);
  EXPECT_DOUBLE_EQ(s.spec.s, 65e-3);
  EXPECT_DOUBLE_EQ(s.spec.c, 2e-3);
  EXPECT_DOUBLE_EQ(s.spec.P_max, 40.0);
  EXPECT_DOUBLE_EQ(s.spec.N, 710.0);
  EXPECT_DOUBLE_EQ(s.spec.rho, 1.68e-8);
  EXPECT_EQ(s.nsga.population, 1000u);
  EXPECT_DOUBLE_EQ(s.nsga.crossover_fraction, 0.75);
  EXPECT_DOUBLE_EQ(s.nsga.function_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(s.nsga.constraint_tolerance, 1e-6);
  // Working point: the N42 line's maximum-energy point, not a typed constant.
  EXPECT_TRUE(s.working_point_from_line);
  EXPECT_DOUBLE_EQ(s.spec.H_m, -1.3 / (2 * vca::common::constants::mu0 * 1.0833));
  EXPECT_DOUBLE_EQ(s.spec.B_m, 0.65);
  // Iron limit from the core material's knee.
  EXPECT_DOUBLE_EQ(s.B_limit, 1.6);
  EXPECT_EQ(s.nsga.hv_reference, (std::vector<double>{50e-3, 50e-3, 50e-3}));
}

TEST(DesignSettings, UnitsAndOverrides) {
  const auto s = read(R"([design]
J_A_per_mm2_max = 5
l_mm_min = 1
s_mm = 40
H_m_kA_per_m = -400
B_m_T = 0.7
population = 100
seed = 7
objective_max_mm = [30, 20, 30]
hv_reference_mm = [40, 25, 40]
selection = "nearest"
select_near_mm = [15, 5, 15]
B_limit_T = 1.4
family_rule = "min_magnet"
)");
  EXPECT_DOUBLE_EQ(s.bounds.J.hi, 5e6);
  EXPECT_DOUBLE_EQ(s.bounds.l.lo, 1e-3);
  EXPECT_DOUBLE_EQ(s.spec.s, 40e-3);
  EXPECT_DOUBLE_EQ(s.spec.H_m, -400e3);
  EXPECT_DOUBLE_EQ(s.spec.B_m, 0.7);
  EXPECT_FALSE(s.working_point_from_line);
  EXPECT_EQ(s.nsga.population, 100u);
  EXPECT_EQ(s.nsga.seed, 7u);
  EXPECT_DOUBLE_EQ(s.limits.g, 20e-3);
  EXPECT_EQ(s.nsga.hv_reference, (std::vector<double>{40e-3, 25e-3, 40e-3}));
  EXPECT_EQ(s.selection, SelectionRule::Nearest);
  EXPECT_DOUBLE_EQ(s.B_limit, 1.4);
  EXPECT_EQ(s.family, FamilyRule::MinMagnet);
}

TEST(DesignSettings, CvcaCaseSuppliesNAndMaterials) {
  vca::mesh::CvcaParams p;
  p.N = 500;
  const auto s = read("", &p);
  EXPECT_DOUBLE_EQ(s.spec.N, 500);
  EXPECT_EQ(s.magnet_material, "ndfeb_n42");
  EXPECT_DOUBLE_EQ(read("[design]\nN = 300\n", &p).spec.N, 300);
}

TEST(DesignSettings, ErrorsNameKeyAndLine) {
  EXPECT_EQ(error_of("[design]\nF_N = 15\nJ_max = 6\n"),
            "design.J_max @3: unknown key (misspelt, or not valid in this section)");
  EXPECT_NE(error_of("[design]\nH_m_kA_per_m = -400\n").find("design.H_m_kA_per_m @2: give both"), std::string::npos);
  EXPECT_NE(error_of("[design]\nmagnet_material = \"unobtainium\"\n").find("'unobtainium' is not defined"),
            std::string::npos);
  EXPECT_NE(error_of("[design]\nmagnet_material = \"steel_1010\"\n").find("not a permanent magnet"), std::string::npos);
  EXPECT_NE(error_of("[design]\nB_g_T_min = 2\nB_g_T_max = 1\n").find("design.B_g_T_max"), std::string::npos);
  EXPECT_NE(error_of("[design]\nselection = \"best\"\n").find("design.selection @2: 'best' is not one of"),
            std::string::npos);
  EXPECT_NE(error_of("[design]\nobjective_max_mm = [1, 2]\n").find("expected 3 values"), std::string::npos);
  EXPECT_NE(error_of("[design]\npopulation = 2\n").find("must be >= 4"), std::string::npos);
  EXPECT_NE(error_of("[design]\ncrossover_fraction = 1.2\n").find("must lie in [0, 1]"), std::string::npos);
  EXPECT_NE(error_of("design = 3\n").find("must be a table"), std::string::npos);
  EXPECT_NE(error_of("[design]\nP_max_W = -1\n").find("must be positive"), std::string::npos);
}
