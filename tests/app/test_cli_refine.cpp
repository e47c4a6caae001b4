// `vca refine` (issue 17): bad options exit 2 and write nothing; [refine] keys are bounded.
#include <gtest/gtest.h>

#include <fstream>

#include <fmt/format.h>

#include "cli_fixture.hpp"

using namespace vca::test;

TEST(CliRefine, BadInputExitsTwoAndWritesNothing) {
  const auto dir = fresh_dir("cli_refine_bad");
  EXPECT_EQ(run_vca(fmt::format("refine {} --candidate /nonexistent.csv -o {}", source("cases/paper_cvca.toml"), dir.string())).code, 2);
  EXPECT_EQ(run_vca(fmt::format("refine {} -o {}", source("cases/examples/iron_sphere.toml"), dir.string())).code, 2);
  // An unbounded loop is refused before any work.
  const auto case_dir = fresh_dir("cli_refine_case");
  std::filesystem::create_directories(case_dir);
  for (const char* bad : {"stator_evaluations = 100000", "mapping_iterations = 0", "screening_positions = 1",
                          "force_margin = -0.1", "l_m_over_s_min = 2", "max_thickness_mm = 0.5", "typo_key = 1"}) {
    const auto file = case_dir / "bad.toml";
    {
      std::ifstream in(source("cases/paper_cvca.toml"));
      std::ofstream out(file);
      out << in.rdbuf() << fmt::format("\n[refine]\n{}\n", bad);
    }
    const auto r = run_vca(fmt::format("refine {} -o {}", file.string(), dir.string()));
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.output;
    EXPECT_NE(r.output.find("refine"), std::string::npos) << r.output;
  }
  expect_no_output(dir);
}
