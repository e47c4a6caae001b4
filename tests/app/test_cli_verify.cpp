// `vca verify` (issue 12): the case's own design and pareto.csv rows, exit codes, outputs,
// bad options exit 2 and write nothing.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_fixture.hpp"

using namespace vca::test;

TEST(CliVerify, CaseDesignAndParetoRowsWriteTheIssueOutputs) {
  const auto dir = fresh_dir("cli_verify_case");
  auto r = run_vca("verify " + source("cases/paper_cvca.toml") + " --positions 4 -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;  // verified (it fails the requirement, but it was verified)
  for (const char* f : {"verification.csv", "verify.json", "candidates/0/cvca.toml"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream csv(dir / "verification.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* c : {"verdict", "reasons", "F_min_N", "F_max_N", "x_F_min_mm", "K_min_N_per_A", "K_max_N_per_A",
                        "K_ripple_pct", "F_reluctance_max_N", "sat_fraction_max", "sat_region", "sat_x_mm",
                        "B_avg_max_iron_T", "B_magnet_min_T", "demag_margin", "P_fea_W", "F_fea_over_analytic",
                        "B_g_fea_T", "L_min_mH", "L_max_mH", "newton_iterations", "status", "wall_s"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  const auto j = read_json(dir / "verify.json");
  EXPECT_EQ(j["counts"]["verified"].get<int>(), 1);
  EXPECT_TRUE(j["counts"].contains("fail_by_reason"));

  // Rows of a pareto.csv (a three-row front written as vca optimize writes it).
  const auto front_dir = fresh_dir("cli_verify_front");
  std::filesystem::create_directories(front_dir);
  const auto front = front_dir / "pareto.csv";
  write_small_front(front);
  const auto dir2 = fresh_dir("cli_verify_rows");
  r = run_vca("verify " + source("cases/paper_cvca.toml") + " --pareto " + front.string() +
              " --rows 0,2 --positions 4 --threads 2 -o " + dir2.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir2 / "verified_front.png"));
  EXPECT_TRUE(std::filesystem::exists(dir2 / "candidates/2/cvca.toml"));
  EXPECT_EQ(read_json(dir2 / "verify.json")["counts"]["candidates"].get<int>(), 2);
}

TEST(CliVerify, BadOptionsExitTwoAndWriteNothing) {
  const auto dir = fresh_dir("cli_verify_bad");
  EXPECT_EQ(run_vca("verify " + source("cases/paper_cvca.toml") + " --rows 3 -o " + dir.string()).code, 2);
  EXPECT_EQ(run_vca("verify " + source("cases/paper_cvca.toml") + " --positions 1 -o " + dir.string()).code, 2);
  EXPECT_EQ(run_vca("verify " + source("cases/paper_cvca.toml") + " --pareto /nonexistent.csv -o " + dir.string()).code, 2);
  EXPECT_EQ(run_vca("verify " + source("cases/examples/iron_sphere.toml") + " -o " + dir.string()).code, 2);
  expect_no_output(dir);
}
