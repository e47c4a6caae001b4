// `vca sweep` (issue 4): table.csv and sweep.json on a reduced paper case, read back by
// `vca simulate --tables` (the dynamics stage consumes the sweep's table); strict [postproc].
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_fixture.hpp"

using namespace vca::test;

namespace {
// The paper case with 5 positions over the whole stroke (16.25 mm apart) and extra text appended.
std::filesystem::path reduced_case(const std::string& name, const std::string& extra = "") {
  std::ifstream in(source("cases/paper_cvca.toml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string step = "x_step_mm = 0.5";
  const auto pos = text.find(step);
  EXPECT_NE(pos, std::string::npos);
  text.replace(pos, step.size(), "x_step_mm = 16.25");
  const auto file = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(file) << text << extra;
  return file;
}
}  // namespace

TEST(CliSweep, WritesTableAndJsonThatSimulateReads) {
  const auto file = reduced_case("cli_sweep.toml");
  const auto dir = fresh_dir("cli_sweep");
  const auto r = run_vca("sweep " + file.string() + " -o " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream t(dir / "table.csv");
  std::string header;
  std::getline(t, header);
  for (const char* col : {"x_mm", "I_A", "F_lorentz_N", "F_stress_N", "F_virtual_N", "K_N_per_A", "psi_Wb", "L_inc_mH",
                          "L_app_mH", "kB_Vs_per_m", "B_max_iron_T", "B_avg_max_iron_T", "sat_fraction"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  int rows = 0;
  for (std::string line; std::getline(t, line);) rows += !line.empty();
  EXPECT_EQ(rows, 5);
  const auto j = read_json(dir / "sweep.json");
  EXPECT_EQ(j["positions"].get<int>(), 5);
  EXPECT_EQ(j["newton_iterations"][0].size(), 5u);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
  // The dynamics stage reads x_mm, K_N_per_A and L_inc_mH from it.
  const auto sim = fresh_dir("cli_sweep_sim");
  const auto s = run_vca("simulate " + file.string() + " --tables " + (dir / "table.csv").string() + " -o " +
                         sim.string());
  EXPECT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(std::filesystem::exists(sim / "sim.json")) << s.output;
}

TEST(CliSweep, UnknownPostprocKeyExitsTwoAndWritesNothing) {
  const auto file = reduced_case("cli_sweep_bad.toml", "\n[postproc]\ndisc_mm = 1\n");
  const auto dir = fresh_dir("cli_sweep_bad_out");
  const auto r = run_vca("sweep " + file.string() + " -o " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("postproc.disc_mm"), std::string::npos) << r.output;
  expect_no_output(dir);
}
