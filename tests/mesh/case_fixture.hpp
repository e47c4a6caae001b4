#pragma once
// Helpers for tests that need a case file on disk.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <vca/common/error.hpp>
#include <vca/casefile/case.hpp>

namespace vca::test {

/// Write @p text to a fresh file in the test temp dir and return its path.
inline std::filesystem::path write_case(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(p) << text;
  return p;
}

/// Load a case expecting an InputError; returns it (fails the test if none is thrown).
inline common::InputError expect_case_error(const std::string& name, const std::string& text) {
  const auto p = write_case(name, text);
  try {
    casefile::load_case(p);
  } catch (const common::InputError& e) {
    EXPECT_EQ(e.file(), p.string()) << e.what();
    return e;
  }
  ADD_FAILURE() << "expected an InputError for " << name;
  return common::InputError("", "", 0, "none");
}

/// A minimal valid generic case: an iron block and a coil in air.
inline const char* generic_case = R"(
[[region]]
name = "core"
material = "steel_1010"
rect_mm = [0, 10, 0, 20]

[[region]]
name = "winding"
material = "copper"
rect_mm = [12, 15, 5, 15]

[[coil]]
region = "winding"
turns = 100
current_A = 2.0
)";

inline std::string paper_case_path() { return std::string(VCA_SOURCE_DIR) + "/cases/paper_cvca.toml"; }

}  // namespace vca::test
