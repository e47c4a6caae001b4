#include <vca/common/error.hpp>

#include <utility>

#include <fmt/format.h>

namespace vca::common {

namespace {
std::string compose(const std::string& file, const std::string& key, int line,
                    const std::string& reason) {
  // fmt rather than operator+ : GCC 12 warns falsely (-Wrestrict) on chained string appends.
  std::string msg;
  if (!file.empty()) msg = line > 0 ? fmt::format("{}:{}: ", file, line) : fmt::format("{}: ", file);
  if (!key.empty()) msg += fmt::format("key '{}': ", key);
  msg += reason;
  return msg;
}
}  // namespace

InputError::InputError(std::string file, std::string key, int line, std::string reason)
    : std::runtime_error(compose(file, key, line, reason)),
      file_(std::move(file)),
      key_(std::move(key)),
      reason_(std::move(reason)),
      line_(line) {}

}  // namespace vca::common
