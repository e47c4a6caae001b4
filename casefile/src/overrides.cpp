// Command-line overrides of case-file keys: `vca --set section.key=value ...` (issue 13.8).
#include <vca/casefile/case.hpp>

#include <cctype>
#include <mutex>

#include <fmt/format.h>
#include <toml++/toml.h>

#include <vca/common/error.hpp>

#include "readers.hpp"

namespace vca::casefile {

namespace {
std::mutex& overrides_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& overrides_store() {
  static std::vector<std::string> v;
  return v;
}

/// A key path segment: letters, digits, '_' and '-' (TOML bare keys).
bool bare_key(const std::string& k) {
  if (k.empty()) return false;
  for (const char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}
}  // namespace

void set_default_overrides(std::vector<std::string> overrides) {
  for (const auto& o : overrides) parse_override(o);  // every one checked before any work
  std::lock_guard lock(overrides_mutex());
  overrides_store() = std::move(overrides);
}

std::vector<std::string> default_overrides() {
  std::lock_guard lock(overrides_mutex());
  return overrides_store();
}

// "a.b.c=value": the dotted path of bare keys, then the value as a TOML value (1.5, true, "x",
// [1, 2]); a value that is not valid TOML but a plain word (steel_1010) is taken as a string.
Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw common::InputError("", "--set", 0, fmt::format("'{}': expected section.key=value", text));
  Override o;
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!bare_key(part))
      throw common::InputError("", "--set", 0,
                               fmt::format("'{}': '{}' is not a key (letters, digits, '_', '-'; sections by '.')", text,
                                           part));
    o.path.push_back(part);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (value.empty()) throw common::InputError("", "--set", 0, fmt::format("'{}': no value after '='", text));
  o.value = value;
  bool valid = true;
  try {
    (void)toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    valid = false;
  }
  if (!valid) {
    bool word = true;
    for (const char c : value)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '+')) word = false;
    if (!word)
      throw common::InputError("", "--set " + path, 0,
                               fmt::format("'{}' is not a TOML value (numbers, true/false, \"text\", [1, 2])", value));
    o.value = fmt::format("\"{}\"", value);
  }
  return o;
}

// Insert every override into the parsed document: intermediate tables are created, an existing
// value of the key is replaced; a path through a value that is not a table is an error.
void detail::apply_overrides(toml::table& root, const std::vector<std::string>& overrides, const std::string& file) {
  for (const auto& text : overrides) {
    const Override o = parse_override(text);
    toml::table* t = &root;
    std::string dotted;
    for (std::size_t i = 0; i + 1 < o.path.size(); ++i) {
      dotted += (i ? "." : "") + o.path[i];
      toml::node* n = t->get(o.path[i]);
      if (n == nullptr) {
        t->insert(o.path[i], toml::table{});
        n = t->get(o.path[i]);
      }
      t = n->as_table();
      if (t == nullptr)
        throw common::InputError(file, dotted, 0,
                                 fmt::format("--set {}: '{}' is not a table in the case file", text, dotted));
    }
    toml::table parsed = toml::parse("v = " + o.value);
    t->insert_or_assign(o.path.back(), std::move(*parsed.get("v")));
  }
}

}  // namespace vca::casefile
