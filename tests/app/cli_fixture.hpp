#pragma once
// Run the vca executable and inspect its exit code and output directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace vca::test {

struct RunResult {
  int code = -1;
  std::string output;  ///< stdout + stderr
};

inline RunResult run_vca(const std::string& args) {
  // One log per process: ctest runs tests in parallel (scripts/test-all), each in its own process.
  const std::string log = ::testing::TempDir() + "/vca_cli_output_" + std::to_string(::getpid()) + ".txt";
  const std::string cmd = std::string(VCA_EXE) + " " + args + " > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), {});
  return r;
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(d);
  return d;
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

inline std::string source(const std::string& rel) { return std::string(VCA_SOURCE_DIR) + "/" + rel; }

/// Nothing of a failed run may be left: neither the directory nor a staging directory beside it.
inline void expect_no_output(const std::filesystem::path& dir) {
  EXPECT_FALSE(std::filesystem::exists(dir)) << dir;
  std::string staging = ".";  // appended, not an operator+ chain (GCC 12's false -Wrestrict)
  staging += dir.filename().string();
  staging += ".staging";
  for (const auto& e : std::filesystem::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(staging), std::string::npos) << e.path();
}

}  // namespace vca::test
