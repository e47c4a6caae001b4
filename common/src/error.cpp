#include <vca/common/error.hpp>

#include <utility>

#include <fmt/format.h>

namespace vca::common {

namespace {
std::string compose(const std::string& file, const std::string& key, int line,
                    const std::string& reason) {
  // fmt rather than operator+ : GCC 12 warns falsely (-Wrestrict) on chained string appends.
  // Every part is clipped: a message stays readable whatever the input holds.
  std::string msg;
  const std::string f = clip(file, 300);
  if (!f.empty()) msg = line > 0 ? fmt::format("{}:{}: ", f, line) : fmt::format("{}: ", f);
  if (!key.empty()) msg += fmt::format("key '{}': ", clip(key, 160));
  msg += clip(reason, 600);
  return msg;
}
}  // namespace

std::string clip(const std::string& s, std::size_t max) {
  if (s.size() <= max) return s;
  std::size_t n = max;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // not inside a UTF-8 sequence
  return fmt::format("{}... ({} characters)", s.substr(0, n), s.size());
}

InputError::InputError(std::string file, std::string key, int line, std::string reason)
    : std::runtime_error(compose(file, key, line, reason)),
      file_(std::move(file)),
      key_(std::move(key)),
      reason_(std::move(reason)),
      line_(line) {}

}  // namespace vca::common
