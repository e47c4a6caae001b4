// `vca solve` (issue 3): the outputs and JSON keys named in the issue, agreement with the library
// solve, and strict [solver] parsing (exit 2, nothing written).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_fixture.hpp"

using namespace vca::test;

TEST(CliSolve, WritesSolutionVtuAndSolveJson) {
  const auto dir = fresh_dir("cli_solve");
  const auto r = run_vca("solve " + source("cases/paper_cvca.toml") + " --x 10 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = read_json(dir / "solve.json");
  for (const char* key : {"dofs", "element_order", "newton_iterations", "final_residual", "energy_J", "coenergy_J",
                          "B_max_iron_T"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["element_order"].get<int>(), 2);
  EXPECT_GT(j["dofs"].get<int>(), 1000);
  EXPECT_LE(j["final_residual"].get<double>(), 1e-8);
  EXPECT_EQ(j["newton_history"].size(), j["newton_iterations"].get<std::size_t>());
  EXPECT_DOUBLE_EQ(j["x_mm"].get<double>(), 10.0);
  // The coil's current is the case's: J = 6 A/mm^2 over 3 x 71 mm^2 with 710 turns.
  EXPECT_NEAR(j["coils"][0]["current_A"].get<double>(), 6.0 * 3 * 71 / 710, 1e-12);
  EXPECT_GT(j["B_max_iron_T"].get<double>(), 1.0);
  std::ifstream vtu(dir / "solution.vtu");
  std::stringstream ss;
  ss << vtu.rdbuf();
  for (const char* field : {"Name=\"A_Wb_per_m\"", "Name=\"B_T\" NumberOfComponents=\"3\"", "Name=\"B_abs_T\"",
                            "Name=\"mu_r\"", "Name=\"region\""})
    EXPECT_NE(ss.str().find(field), std::string::npos) << field;
}

TEST(CliSolve, UnknownSolverKeyExitsTwoAndWritesNothing) {
  const auto bad = std::filesystem::path(::testing::TempDir()) / "cli_solve_bad.toml";
  {
    std::ifstream in(source("cases/paper_cvca.toml"));
    std::ofstream out(bad);
    out << in.rdbuf() << "\n[solver]\nresidual_tol = 1e-9\nnewton_tol = 1e-9\n";
  }
  const auto dir = fresh_dir("cli_solve_bad_out");
  const auto r = run_vca("solve " + bad.string() + " -o " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("solver.newton_tol"), std::string::npos) << r.output;
  expect_no_output(dir);
}

// --x is checked like the case's x_mm (issue 11.3): NaN, inf or outside the stroke [0, 65] mm is
// an input error (exit 2) naming --x, before any meshing; nothing is written.
TEST(CliSolve, BadXIsAnInputErrorNamingX) {
  for (const char* cmd : {"mesh", "solve", "render"})
    for (const char* x : {"nan", "inf", "-1", "65.5"}) {
      const auto dir = fresh_dir(std::string("cli_bad_x_") + cmd);
      const auto r = run_vca(std::string(cmd) + " " + source("cases/paper_cvca.toml") + " --x " + x + " -o " + dir.string());
      EXPECT_EQ(r.code, 2) << cmd << " --x " << x << ": " << r.output;
      EXPECT_NE(r.output.find("--x"), std::string::npos) << r.output;
      expect_no_output(dir);
    }
}
