#include <vca/common/assert.hpp>

#include <fmt/format.h>

namespace vca::common::detail {

void assert_failed(const char* condition, std::string_view message, const char* file, int line) {
  throw InternalError(fmt::format("{}:{}: internal error: assertion '{}' failed: {}", file, line, condition, message));
}

}  // namespace vca::common::detail
