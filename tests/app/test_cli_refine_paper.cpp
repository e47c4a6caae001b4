// `vca refine` on the paper case (issue 17, slow: ~15 s): the refined design passes `vca verify`,
// refine.json holds the history, the plots are PNGs, cvca.toml is a case file.
#include <gtest/gtest.h>

#include <fstream>

#include <fmt/format.h>

#include "cli_fixture.hpp"

using namespace vca::test;

TEST(CliRefine, PaperCaseEndsWithADesignThatPassesVerify) {
  const auto dir = fresh_dir("cli_refine_paper");
  auto r = run_vca(fmt::format("refine {} -o {}", source("cases/paper_cvca.toml"), dir.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"refine.json", "cvca.toml", "refine_history.png", "refine_front.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto j = read_json(dir / "refine.json");
  EXPECT_EQ(j["verdict"], "PASS");
  EXPECT_TRUE(j["space_mapping"]["converged"].get<bool>());
  EXPECT_GE(j["final"]["F_min_N"].get<double>(), 15.0);
  EXPECT_FALSE(j["final"]["saturated"].get<bool>());
  // The start: the paper's design misses the force and saturates its bottom plate (theory T3.16).
  EXPECT_EQ(j["history"][0]["phase"], "start");
  EXPECT_LT(j["history"][0]["F_min_N"].get<double>(), 15.0);
  EXPECT_TRUE(j["history"][0]["design"]["saturated"].get<bool>());
  // Stator sizing: feasible, bounded, with its constraint history.
  const auto& st = j["stator_sizing"];
  EXPECT_TRUE(st["feasible"].get<bool>());
  EXPECT_LE(st["iterations"].get<int>(), 40);
  EXPECT_EQ(st["constraint_history"].size(), st["iterations"].get<std::size_t>());
  EXPECT_GT(j["fea_evaluations"].get<int>(), 2);
  // The final cvca.toml verifies as PASS with the normal verify settings.
  const auto dir2 = fresh_dir("cli_refine_verify");
  r = run_vca(fmt::format("verify {} -o {}", (dir / "cvca.toml").string(), dir2.string()));
  ASSERT_EQ(r.code, 0) << r.output;
  const auto v = read_json(dir2 / "verify.json");
  EXPECT_EQ(v["counts"]["pass"].get<int>(), 1) << r.output;
  EXPECT_NEAR(v["candidates"][0]["F_min_N"].get<double>(), j["final"]["F_min_N"].get<double>(), 1e-6);
}
