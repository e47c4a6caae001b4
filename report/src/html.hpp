#pragma once
// Pieces of HTML: escaping, numbers, tables, embedded PNGs. Private to vca_report.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace vca::report::html {

/// &, <, >, " escaped.
std::string esc(std::string_view s);
/// RFC 4648 base64 (with padding).
std::string base64(std::string_view bytes);

/// Width and height of a PNG from its IHDR chunk (the first chunk, PNG spec 11.2.2); nullopt if
/// the bytes are not a PNG.
struct PngSize {
  int width = 0, height = 0;
};
std::optional<PngSize> png_size(std::string_view bytes);

/// A JSON number as text with @p digits significant digits ("n/a" for null/missing/not a number);
/// booleans as yes/no, strings escaped.
std::string num(const nlohmann::json* v, int digits = 4);
std::string num(double v, int digits = 4);

/// The value at a JSON pointer ("/a/b/0"), or nullptr when any step is missing: the defensive
/// read of every key (other issues add and move keys).
const nlohmann::json* at(const nlohmann::json& j, std::string_view pointer);

/// <p class="na">what: not available</p>
std::string not_available(std::string_view what);

/// A table: header cells and rows of already-escaped HTML cells.
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  std::string_view css_class = "");

}  // namespace vca::report::html
