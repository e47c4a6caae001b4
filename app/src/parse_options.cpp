#include "parse_options.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include <vca/common/error.hpp>

namespace vca::app {

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t b = item.find_first_not_of(" \t");
    const std::size_t e = item.find_last_not_of(" \t");
    const std::string t = b == std::string::npos ? std::string() : item.substr(b, e - b + 1);
    if (t.empty())
      throw common::InputError("", option, 0,
                               fmt::format("'{}': item {} is empty (give numbers separated by commas)",
                                           common::clip(text), out.size() + 1));
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == nullptr || *end != '\0')
      throw common::InputError("", option, 0, fmt::format("'{}' is not a number", common::clip(t)));
    if (!std::isfinite(v)) throw common::InputError("", option, 0, fmt::format("'{}' is not a finite number", common::clip(t)));
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void check_positive_option(double v, const std::string& option, const std::string& unit) {
  if (!std::isfinite(v) || !(v > 0))
    throw common::InputError("", option, 0, fmt::format("must be a finite positive number of {} (got {})", unit, v));
}

}  // namespace vca::app
