// `vca optimize`: the outputs of issue 6 on the paper case, and bad [design] input.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_fixture.hpp"

using namespace vca::test;

TEST(CliOptimize, PaperCaseWritesCsvJsonPng) {
  const auto dir = fresh_dir("cli_optimize");
  const auto r = run_vca("optimize " + source("cases/paper_cvca.toml") + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"pareto.csv", "optimize.json", "pareto.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto j = read_json(dir / "optimize.json");
  for (const char* k : {"generations", "evaluations", "hypervolume", "hypervolume_history", "seed", "wall_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["seed"].get<int>(), 1);
  EXPECT_EQ(j["population"].get<int>(), 1000);
  // At the paper's settings the front reaches > 97 % of the exact front's hypervolume
  // (docs/validation.md, design: 98.3-99.5 % over seeds).
  EXPECT_GT(j["hypervolume_ratio_to_analytic"].get<double>(), 0.97);
  std::ifstream csv(dir / "pareto.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("B_g_T,J_A_per_mm2,l_m_mm,l_mm,r_mm,g_mm,r_m_mm,F_N,P_W,i_w_A,V_V,R_ohm,", 0), 0u) << header;
  // --seed overrides the case.
  const auto dir2 = fresh_dir("cli_optimize_seed");
  ASSERT_EQ(run_vca("optimize " + source("cases/paper_cvca.toml") + " --seed 3 -o " + dir2.string()).code, 0);
  EXPECT_EQ(read_json(dir2 / "optimize.json")["seed"].get<int>(), 3);
}

TEST(CliOptimize, BadDesignKeyExitsTwoAndWritesNothing) {
  const auto bad = std::filesystem::path(::testing::TempDir()) / "cli_bad_design.toml";
  std::ifstream paper(source("cases/paper_cvca.toml"));
  std::string text((std::istreambuf_iterator<char>(paper)), {});
  text = text.substr(0, text.find("[design]")) + "[design]\npopulation = 100\nJ_max_A_per_mm2 = 6\n";
  std::ofstream(bad) << text;
  const auto dir = fresh_dir("cli_bad_design_out");
  const auto r = run_vca("optimize " + bad.string() + " -o " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("design.J_max_A_per_mm2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown key"), std::string::npos) << r.output;
  expect_no_output(dir);
}
