// VCA_ASSERT switched on in this file whatever the build type (test_assert_off.cpp: switched off).
#ifndef VCA_ENABLE_ASSERTS
#define VCA_ENABLE_ASSERTS
#endif
#include <vca/common/assert.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

int checked_at(const std::vector<int>& v, std::size_t i) {
  VCA_ASSERT(i < v.size(), "index " + std::to_string(i) + " of " + std::to_string(v.size()));
  return v[i];
}

TEST(Assert, OnPassesWhenTheConditionHolds) {
  static_assert(vca::common::asserts_enabled);
  const std::vector<int> v{1, 2, 3};
  EXPECT_EQ(checked_at(v, 2), 3);
}

TEST(Assert, OnThrowsInternalErrorNamingFileLineAndCondition) {
  const std::vector<int> v{1, 2, 3};
  try {
    checked_at(v, 3);
    FAIL() << "no exception";
  } catch (const vca::common::InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test_assert.cpp:15:"), std::string::npos) << what;
    EXPECT_NE(what.find("assertion 'i < v.size()' failed"), std::string::npos) << what;
    EXPECT_NE(what.find("index 3 of 3"), std::string::npos) << what;
  }
  // An InternalError is no InputError or SolverError: main() maps it to exit 4.
  EXPECT_THROW(checked_at(v, 7), std::logic_error);
}

}  // namespace
