#pragma once
// Run the vca executable and inspect its exit code and output directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace vca::test {

struct RunResult {
  int code = -1;
  std::string output;  ///< stdout + stderr
};

/// Run a shell command line, stdout and stderr captured.
inline RunResult run_command(const std::string& cmd) {
  // One log per process: ctest runs tests in parallel (scripts/test-all), each in its own process.
  const std::string log = ::testing::TempDir() + "/vca_cli_output_" + std::to_string(::getpid()) + ".txt";
  const int status = std::system((cmd + " > " + log + " 2>&1").c_str());
  RunResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), {});
  return r;
}

inline RunResult run_vca(const std::string& args) { return run_command(std::string(VCA_EXE) + " " + args); }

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

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// A CSV file without its last column (wall_s in tolerance.csv and verification.csv).
inline std::string csv_without_last_column(const std::filesystem::path& p) {
  std::istringstream in(read_text(p));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

/// A pareto.csv as vca optimize writes it, with three rows of the paper's problem (row 0 its
/// Table 3 design, selected) and @p extra_rows appended.
inline void write_small_front(const std::filesystem::path& file, const std::string& extra_rows = "") {
  std::ofstream f(file);
  f << "B_g_T,J_A_per_mm2,l_m_mm,l_mm,r_mm,g_mm,r_m_mm,F_N,P_W,i_w_A,V_V,R_ohm,g6_P_minus_P_max_W,"
       "g7_r_m_minus_r_mm,g7_minus_r_m_mm,g8_c_minus_g_mm,violation,Phi_Wb,x1_mm,x2_mm,x3_mm,R_A_mm,L_A_mm,selected\n"
       "1.46,6,60,6,15,5,15,15,14,1.8,13,7.5,-26,0,-15,-3,0,0.0009,6.5,4.4,6.5,24.4,79,1\n"
       "1.2,6,40,4,12,6,12,15,20,2,15,7.5,-20,0,-12,-4,0,0.0006,5.2,3.5,25,21.5,73.2,0\n"
       "1.0,6,30,3,10,8,10,15,25,2,15,7.5,-15,0,-10,-6,0,0.0004,4.4,2.6,35,20.6,72.4,0\n"
    << extra_rows;
}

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
