#include "html.hpp"

#include <cmath>

#include <fmt/format.h>

namespace vca::report::html {

std::string esc(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  return o;
}

// Three bytes -> four characters of the 64-letter alphabet; '=' pads the last group.
std::string base64(std::string_view bytes) {
  static constexpr char abc[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((bytes.size() + 2) / 3 * 4);
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
    o += abc[v >> 18], o += abc[(v >> 12) & 63], o += abc[(v >> 6) & 63], o += abc[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest) {
    const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (rest == 2 ? std::uint32_t(p[i + 1]) << 8 : 0);
    o += abc[v >> 18], o += abc[(v >> 12) & 63];
    o += rest == 2 ? abc[(v >> 6) & 63] : '=';
    o += '=';
  }
  return o;
}

std::optional<PngSize> png_size(std::string_view b) {
  static constexpr unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24) return std::nullopt;
  for (int i = 0; i < 8; ++i)
    if (static_cast<unsigned char>(b[i]) != sig[i]) return std::nullopt;
  if (b.substr(12, 4) != "IHDR") return std::nullopt;
  const auto be32 = [&](std::size_t o) {
    const auto* p = reinterpret_cast<const unsigned char*>(b.data() + o);
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
  };
  return PngSize{static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  if (v == 0) return "0";
  const double a = std::abs(v);
  // A whole number (a count, a requirement as written: 15, 710) as such, not as 15.00.
  if (a < 1e6 && v == std::round(v)) return fmt::format("{:.0f}", v);
  if (a >= 1e-3 && a < 1e6) {
    // Fixed notation with `digits` significant digits.
    const int lead = static_cast<int>(std::floor(std::log10(a)));
    const int dec = std::max(0, digits - 1 - lead);
    // Trailing zeros dropped (0.1000 -> 0.1, 1.800 -> 1.8): the digits shown are the value's.
    std::string t = fmt::format("{:.{}f}", v, dec);
    if (t.find('.') != std::string::npos) {
      t.erase(t.find_last_not_of('0') + 1);
      if (t.back() == '.') t.pop_back();
    }
    return t;
  }
  return fmt::format("{:.{}e}", v, digits - 1);
}

std::string num(const nlohmann::json* v, int digits) {
  if (!v || v->is_null()) return "n/a";
  if (v->is_boolean()) return v->get<bool>() ? "yes" : "no";
  if (v->is_number_integer() || v->is_number_unsigned()) return fmt::format("{}", v->get<long long>());
  if (v->is_number()) return num(v->get<double>(), digits);
  if (v->is_string()) return esc(v->get<std::string>());
  return esc(v->dump());
}

const nlohmann::json* at(const nlohmann::json& j, std::string_view pointer) {
  const nlohmann::json* cur = &j;
  std::size_t pos = 0;
  while (pos < pointer.size()) {
    if (pointer[pos] != '/') return nullptr;
    const std::size_t next = pointer.find('/', pos + 1);
    const std::string key(pointer.substr(pos + 1, next == std::string_view::npos ? std::string_view::npos : next - pos - 1));
    if (cur->is_object()) {
      const auto it = cur->find(key);
      if (it == cur->end()) return nullptr;
      cur = &*it;
    } else if (cur->is_array()) {
      if (key.empty() || key.find_first_not_of("0123456789") != std::string::npos) return nullptr;
      const std::size_t i = std::stoul(key);
      if (i >= cur->size()) return nullptr;
      cur = &(*cur)[i];
    } else {
      return nullptr;
    }
    if (next == std::string_view::npos) break;
    pos = next;
  }
  return cur;
}

std::string not_available(std::string_view what) {
  return fmt::format("<p class=\"na\">{}: not available</p>\n", esc(what));
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                  std::string_view css_class) {
  std::string o = css_class.empty() ? "<table>\n" : fmt::format("<table class=\"{}\">\n", css_class);
  if (!header.empty()) {
    o += "<thead><tr>";
    for (const auto& h : header) o += fmt::format("<th>{}</th>", h);
    o += "</tr></thead>\n";
  }
  o += "<tbody>\n";
  for (const auto& r : rows) {
    o += "<tr>";
    for (const auto& c : r) o += fmt::format("<td>{}</td>", c);
    o += "</tr>\n";
  }
  o += "</tbody></table>\n";
  return o;
}

}  // namespace vca::report::html
