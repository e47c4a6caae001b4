// All-or-nothing output: nothing appears unless commit() runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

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

namespace {
void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}
std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

// Issue 13.6: a rerun into the same directory replaces the outputs of the same command as a whole:
// its stale files (listed in its manifest) go, the files of other commands and the user's stay.
TEST(OutputDir, RerunDropsStaleFilesOfTheSameCommandOnly) {
  const fs::path dir = fs::path(::testing::TempDir()) / "od_rerun";
  fs::remove_all(dir);
  vca::common::OutputDir::set_default_owner("sweep");
  {
    vca::common::OutputDir out(dir);
    out.write_text("table.csv", "1");
    out.write_text("table_I2.csv", "2");
    out.write_text("frames/f0.txt", "f");
    out.commit();
  }
  write(dir / "notes.txt", "mine");
  vca::common::OutputDir::set_default_owner("simulate");
  {
    vca::common::OutputDir out(dir);
    out.write_text("sim.json", "{}");
    out.commit();
  }
  vca::common::OutputDir::set_default_owner("sweep");
  {
    vca::common::OutputDir out(dir);
    out.write_text("table.csv", "new");
    out.commit();
    EXPECT_EQ(out.written(), std::vector<std::string>{"table.csv"});
  }
  vca::common::OutputDir::set_default_owner("vca");
  EXPECT_EQ(read(dir / "table.csv"), "new");
  EXPECT_FALSE(fs::exists(dir / "table_I2.csv"));  // stale: the earlier sweep's
  EXPECT_FALSE(fs::exists(dir / "frames" / "f0.txt"));
  EXPECT_EQ(read(dir / "notes.txt"), "mine");  // the user's
  EXPECT_TRUE(fs::exists(dir / "sim.json"));   // another command's
  EXPECT_EQ(read(dir / ".vca-sweep.files"), "table.csv\n");
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".od_rerun."), std::string::npos) << e.path();
}

// A failed run leaves neither the staging directory nor the parents it had to create; a staging
// directory of a killed run (its process gone) is removed by the next run into the target.
TEST(OutputDir, FailedRunLeavesNoParentsAndOrphansAreRemoved) {
  const fs::path root = fs::path(::testing::TempDir()) / "od_parents";
  fs::remove_all(root);
  { vca::common::OutputDir out(root / "a" / "b" / "out"); }
  EXPECT_FALSE(fs::exists(root / "a"));
  fs::create_directories(root);
  const fs::path orphan = root / ".out.staging-2147483000.0";  // no such process
  write(orphan / "x.txt", "x");
  {
    vca::common::OutputDir out(root / "out");
    out.write_text("y.txt", "y");
    out.commit();
  }
  EXPECT_FALSE(fs::exists(orphan));
  EXPECT_TRUE(fs::exists(root / "out" / "y.txt"));
  {
    vca::common::OutputDir out((root / "out").string() + "/");  // a trailing separator names the same directory
    out.write_text("z.txt", "z");
    out.commit();
  }
  EXPECT_TRUE(fs::exists(root / "out" / "z.txt"));
  EXPECT_FALSE(fs::exists(root / "out" / "y.txt"));  // the same owner's earlier output: stale
  fs::remove_all(root);
}

// A target that is a mount point (a container volume) cannot be exchanged with a sibling: the
// staging is made inside it and the files are moved in one by one (issue 13.6: EXDEV after all the
// work). /dev/shm is a mount point where it exists as its own tmpfs (as in Docker); else skipped.
TEST(OutputDir, MountPointTargetIsFilledInPlace) {
  struct stat a {}, b {};
  if (::stat("/dev/shm", &a) != 0 || ::stat("/dev", &b) != 0 || a.st_dev == b.st_dev || ::access("/dev/shm", W_OK) != 0)
    GTEST_SKIP() << "/dev/shm is not a writable mount point here";
  const fs::path dir = "/dev/shm";
  const std::string name = "vca_test_od_" + std::to_string(::getpid());
  vca::common::OutputDir::set_default_owner(name);
  {
    vca::common::OutputDir out(dir);
    out.write_text(name + "_a.txt", "a");
    out.write_text(name + "_b.txt", "b");
    out.commit();
  }
  {
    vca::common::OutputDir out(dir);
    out.write_text(name + "_a.txt", "a2");
    out.commit();
  }
  vca::common::OutputDir::set_default_owner("vca");
  EXPECT_EQ(read(dir / (name + "_a.txt")), "a2");
  EXPECT_FALSE(fs::exists(dir / (name + "_b.txt")));  // stale, removed
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".vca-staging-"), std::string::npos) << e.path();
  std::error_code ec;
  fs::remove(dir / (name + "_a.txt"), ec);
  fs::remove(dir / (".vca-" + name + ".files"), ec);
}
