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
  {
    std::ofstream f(front);
    f << "B_g_T,J_A_per_mm2,l_m_mm,l_mm,r_mm,g_mm,r_m_mm,F_N,P_W,i_w_A,V_V,R_ohm,g6_P_minus_P_max_W,"
         "g7_r_m_minus_r_mm,g7_minus_r_m_mm,g8_c_minus_g_mm,violation,Phi_Wb,x1_mm,x2_mm,x3_mm,R_A_mm,L_A_mm,selected\n"
         "1.46,6,60,6,15,5,15,15,14,1.8,13,7.5,-26,0,-15,-3,0,0.0009,6.5,4.4,6.5,24.4,79,1\n"
         "1.2,6,40,4,12,6,12,15,20,2,15,7.5,-20,0,-12,-4,0,0.0006,5.2,3.5,25,21.5,73.2,0\n"
         "1.0,6,30,3,10,8,10,15,25,2,15,7.5,-15,0,-10,-6,0,0.0004,4.4,2.6,35,20.6,72.4,0\n";
  }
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
