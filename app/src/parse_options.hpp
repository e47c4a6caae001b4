#pragma once
// Strict parsing of list-valued command-line options (CLI11's delimiter silently drops empty items
// and accepts nan/inf): the same rules as the case file's arrays.
#include <string>
#include <vector>

namespace vca::app {

/// "1,2.5,-3" -> {1, 2.5, -3}. Every item must be a finite number; an empty item ("1,,2"), a
/// trailing comma or an empty list is an InputError naming @p option.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

/// A finite number > 0 given as @p option (e.g. --gain-A-per-V); InputError otherwise.
void check_positive_option(double v, const std::string& option, const std::string& unit);

}  // namespace vca::app
