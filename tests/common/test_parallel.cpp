#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include <vca/common/parallel.hpp>

TEST(ParallelFor, EveryItemOnceAndInItsSlot) {
  std::vector<int> out(1000, -1);
  vca::common::parallel_for(out.size(), [&](std::size_t i) { out[i] = static_cast<int>(i * i % 97); }, 2);
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], static_cast<int>(i * i % 97));
}

TEST(ParallelFor, RethrowsFirstException) {
  EXPECT_THROW(vca::common::parallel_for(10, [](std::size_t i) { if (i == 3) throw std::runtime_error("x"); }, 2),
               std::runtime_error);
}
