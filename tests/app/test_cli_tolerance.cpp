// `vca tolerance` (issue 18): the outputs and their columns and keys, the same files for one and
// two threads, bad requests (no [tolerance], unknown or mis-unit parameters, absurd --samples,
// a study over the cost limit) exit 2 before any work and write nothing.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <utility>

#include "cli_fixture.hpp"

using namespace vca::test;

namespace {

/// The paper case with its [tolerance] section replaced by @p section.
std::filesystem::path paper_with(const std::string& name, const std::string& section) {
  std::string t = read_text(source("cases/paper_cvca.toml"));
  t = t.substr(0, t.find("[tolerance]")) + section;
  const auto dir = fresh_dir(name);
  std::filesystem::create_directories(dir);
  const auto f = dir / "case.toml";
  std::ofstream(f) << t;
  return f;
}

}  // namespace

TEST(CliTolerance, WritesTheIssueOutputsTheSameForOneAndTwoThreads) {
  const auto d1 = fresh_dir("cli_tol_1"), d2 = fresh_dir("cli_tol_2");
  const std::string args = "tolerance " + source("cases/paper_cvca.toml") + " --samples 3 --positions 2 --seed 5";
  auto r = run_vca(args + " --threads 1 -o " + d1.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("yield"), std::string::npos) << r.output;
  for (const char* f : {"tolerance.csv", "tolerance.json", "histograms.png", "tornado.png"})
    EXPECT_TRUE(std::filesystem::exists(d1 / f)) << f;
  std::istringstream csv(read_text(d1 / "tolerance.csv"));
  std::string header, line;
  std::getline(csv, header);
  for (const char* c : {"sample", "d_Br_pct", "d_bh_scale_pct", "d_g_mm", "d_coil_position_mm", "d_r_mm", "I_A",
                        "F_min_N", "K_min_N_per_A", "K_max_N_per_A", "K_ripple_pct", "L_min_mH", "L_max_mH",
                        "sat_fraction_max", "demag_margin", "verdict", "reasons", "status", "reason", "wall_s"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4);  // nominal + 3 samples
  const auto j = read_json(d1 / "tolerance.json");
  EXPECT_EQ(j["settings"]["samples"].get<int>(), 3);
  EXPECT_EQ(j["settings"]["seed"].get<int>(), 5);
  EXPECT_EQ(j["counts"]["samples"].get<int>(), 3);
  EXPECT_TRUE(j.contains("yield"));
  EXPECT_EQ(j["yield_ci95"].size(), 2u);
  EXPECT_TRUE(j["quantiles"]["F_min_N"].contains("p50"));
  EXPECT_NE(j["sensitivity"]["measure"].get<std::string>().find("standardized regression"), std::string::npos);
  // 3 samples are too few for a linear fit of 10 tolerances: no ranking, and the file says why.
  EXPECT_EQ(j["most_influential"]["parameters"].size(), 0u);
  EXPECT_TRUE(j["most_influential"].contains("note"));

  r = run_vca(args + " --threads 2 -o " + d2.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(csv_without_last_column(d1 / "tolerance.csv"), csv_without_last_column(d2 / "tolerance.csv"));
  auto j2 = read_json(d2 / "tolerance.json");
  auto j1 = j;
  for (auto* x : {&j1, &j2}) {
    x->erase("wall_s");
    (*x)["settings"].erase("threads");
  }
  EXPECT_EQ(j1.dump(), j2.dump());
  EXPECT_EQ(read_text(d1 / "tornado.png"), read_text(d2 / "tornado.png"));
}

TEST(CliTolerance, BadRequestsExitTwoAndWriteNothing) {
  const auto dir = fresh_dir("cli_tol_bad");
  const std::string paper = source("cases/paper_cvca.toml");
  for (const std::string a : {"--samples 0", "--samples 1000000", "--positions 1", "--seed -1"}) {
    const auto r = run_vca("tolerance " + paper + " " + a + " -o " + dir.string());
    EXPECT_EQ(r.code, 2) << a << ": " << r.output;
  }
  // Over the cost limit: refused with the estimate before any sweep.
  auto r = run_vca("tolerance " + paper + " --samples 100000 --positions 2000 -o " + dir.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("CPU hours"), std::string::npos) << r.output;
  EXPECT_EQ(run_vca("tolerance " + source("cases/examples/iron_sphere.toml") + " -o " + dir.string()).code, 2);
  r = run_vca("tolerance " + paper_with("cli_tol_none", "").string() + " -o " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no [tolerance]"), std::string::npos) << r.output;
  // Bad [tolerance] sections: each refused, the message naming the key.
  const std::pair<const char*, const char*> bad[] = {
      {"[tolerance]\n[tolerance.Hc]\nplus_minus_pct = 1\n", "Hc"},                 // no such parameter
      {"[tolerance]\n[tolerance.Br]\nplus_minus_mm = 1\n", "plus_minus_pct"},      // a relative one in mm
      {"[tolerance]\n[tolerance.g]\nplus_minus_mm = 2\n", "tolerance.g"},          // beyond the clearance
  };
  for (std::size_t k = 0; k < std::size(bad); ++k) {
    r = run_vca("tolerance " + paper_with("cli_tol_bad_case" + std::to_string(k), bad[k].first).string() + " -o " +
                dir.string());
    EXPECT_EQ(r.code, 2) << bad[k].first;
    EXPECT_NE(r.output.find(bad[k].second), std::string::npos) << r.output;
  }
  expect_no_output(dir);
}
