// All-or-nothing output: nothing appears unless commit() runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <vca/common/output_dir.hpp>

namespace fs = std::filesystem;

TEST(OutputDir, NothingLeftWithoutCommit) {
  const fs::path dir = fs::path(::testing::TempDir()) / "od_abort";
  fs::remove_all(dir);
  {
    vca::common::OutputDir out(dir);
    out.write_text("a.json", "{}");
    EXPECT_TRUE(fs::exists(out.staged("a.json")));
  }
  EXPECT_FALSE(fs::exists(dir / "a.json"));
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".od_abort.staging"), std::string::npos);
}

TEST(OutputDir, CommitMovesFiles) {
  const fs::path dir = fs::path(::testing::TempDir()) / "od_commit";
  fs::remove_all(dir);
  {
    vca::common::OutputDir out(dir);
    out.write_text("a.json", "{\"x\": 1}");
    out.write_text("frames/f0.txt", "0");
    out.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "a.json"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "f0.txt"));
}
