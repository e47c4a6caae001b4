// VCA_ASSERT switched off in this file whatever the build type: the condition is not evaluated.
#undef VCA_ENABLE_ASSERTS
#include <vca/common/assert.hpp>

#include <gtest/gtest.h>

namespace {

TEST(Assert, OffDoesNotEvaluateTheCondition) {
  static_assert(!vca::common::asserts_enabled);
  int calls = 0;
  auto never = [&] {
    ++calls;
    return false;
  };
  VCA_ASSERT(never(), "not checked");
  EXPECT_EQ(calls, 0);
}

}  // namespace
