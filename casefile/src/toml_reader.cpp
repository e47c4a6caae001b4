#include "toml_reader.hpp"

#include <vca/common/error.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>
#include <fmt/format.h>

namespace vca::casefile {

TomlReader::TomlReader(std::string file, const toml::table& table, std::string path)
    : file_(std::move(file)), table_(table), path_(std::move(path)) {}

namespace {
// TOML 1.0 allows non-ASCII characters only in strings and comments. toml++ 3.3 (Debian 12)
// classifies a non-ASCII character met elsewhere through tables that reach
// __builtin_unreachable() for some code points (U+00C8 in a key: undefined behaviour, found by
// tests/fuzz/fuzz_case). So such a character is refused here, before toml++ sees the text, with
// its line: a small scanner that skips comments and the four kinds of strings.
void check_ascii_outside_strings(const std::string& text, const std::string& file) {
  int line = 1;
  std::size_t i = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;  // a UTF-8 byte-order mark
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line, ++i;
    } else if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
    } else if ((c == '"' || c == '\'') && text.compare(i, 3, std::string(3, c)) == 0) {
      const std::string close(3, c);  // multi-line string
      i += 3;
      while (i < n && text.compare(i, 3, close) != 0) {
        if (text[i] == '\n') ++line;
        if (c == '"' && text[i] == '\\' && i + 1 < n) ++i;
        ++i;
      }
      i += 3;
    } else if (c == '"' || c == '\'') {
      ++i;
      while (i < n && text[i] != c && text[i] != '\n') {
        if (c == '"' && text[i] == '\\' && i + 1 < n) ++i;
        ++i;
      }
      ++i;
    } else if (static_cast<unsigned char>(c) >= 0x80) {
      throw common::InputError(file, "", line,
                               "a non-ASCII character outside a string or a comment (TOML keys and values other "
                               "than strings are ASCII; quote the text)");
    } else {
      ++i;
    }
  }
}
}  // namespace

toml::table TomlReader::parse_file(const std::filesystem::path& file) {
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw common::InputError(file.string(), "", 0, fmt::format("cannot open the file: {}", ec.message()));
  if (!std::filesystem::exists(st)) throw common::InputError(file.string(), "", 0, "file not found");
  if (std::filesystem::is_directory(st))
    throw common::InputError(file.string(), "", 0, "is a directory, not a case file (give the .toml file)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw common::InputError(file.string(), "", 0, "cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  check_ascii_outside_strings(text, file.string());
  try {
    return toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    throw common::InputError(file.string(), "", static_cast<int>(e.source().begin.line),
                     fmt::format("TOML syntax error: {}", e.description()));
  }
}

bool TomlReader::has(const std::string& key) const { return table_.contains(key); }

std::string TomlReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int TomlReader::line_of(const std::string& key) const {
  const toml::node* n = node(key);
  if (n == nullptr) return static_cast<int>(table_.source().begin.line);
  return static_cast<int>(n->source().begin.line);
}

namespace {
/// Levenshtein distance between @p a and @p b (insertions, deletions, substitutions).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// The candidate nearest to @p word if it is a plausible misspelling: at most 2 edits, and at
/// most a third of the word's length (so "r_mm" does not suggest "g_mm" for "x"). "" if none.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 3;
  for (const auto& c : candidates) {
    if (c == word) continue;
    const std::size_t d = edit_distance(word, c);
    if (d < best_d && 3 * d <= std::max(word.size(), c.size())) {
      best_d = d;
      best = c;
    }
  }
  return best;
}
}  // namespace

const toml::node* TomlReader::node(const std::string& key) const { return table_.get(key); }

void TomlReader::fail(const std::string& key, const std::string& reason) const {
  throw common::InputError(file_, key_path(key), line_of(key), reason);
}

const toml::node& TomlReader::require(const std::string& key) {
  used_.insert(key);
  const toml::node* n = node(key);
  if (n == nullptr) {
    // A misspelt required key: report the misspelling, not only the absence.
    std::vector<std::string> unknown;
    for (const auto& [k, v] : table_)
      if (!used_.count(std::string(k.str()))) unknown.emplace_back(k.str());
    // Short keys one letter apart are usually siblings (x1_mm / x2_mm, r_m_mm / l_m_mm), not typos.
    std::string typo = nearest(key, unknown);
    if (typo.size() == key.size() && key.size() <= 6 && edit_distance(typo, key) == 1) typo.clear();
    if (!typo.empty())
      throw common::InputError(file_, key_path(typo), line_of(typo),
                               fmt::format("unknown key '{}' \u2014 did you mean '{}'? (required key '{}' is missing)",
                                           typo, key, key));
    // Point at the table header line when the key is missing.
    throw common::InputError(file_, key_path(key), static_cast<int>(table_.source().begin.line),
                     "missing required key");
  }
  return *n;
}

namespace {
const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}
}  // namespace

double TomlReader::get_double(const std::string& key) {
  const toml::node& n = require(key);
  double v = 0;
  if (auto f = n.as_floating_point())
    v = f->get();
  else if (auto i = n.as_integer())
    v = static_cast<double>(i->get());
  else
    fail(key, fmt::format("expected a number, got {}", type_name(n)));
  if (!std::isfinite(v)) fail(key, "must be a finite number");
  return v;
}

double TomlReader::get_double(const std::string& key, double fallback) {
  used_.insert(key);
  return has(key) ? get_double(key) : fallback;
}

std::optional<double> TomlReader::get_double_opt(const std::string& key) {
  used_.insert(key);
  if (!has(key)) return std::nullopt;
  return get_double(key);
}

long long TomlReader::get_int(const std::string& key) {
  const toml::node& n = require(key);
  if (auto i = n.as_integer()) return i->get();
  if (auto f = n.as_floating_point()) {
    const double v = f->get();
    if (std::isfinite(v) && v == std::round(v) && std::abs(v) < 9e15) return static_cast<long long>(v);
  }
  fail(key, fmt::format("expected an integer, got {}", type_name(n)));
}

long long TomlReader::get_int(const std::string& key, long long fallback) {
  used_.insert(key);
  return has(key) ? get_int(key) : fallback;
}

bool TomlReader::get_bool(const std::string& key, bool fallback) {
  used_.insert(key);
  if (!has(key)) return fallback;
  const toml::node& n = require(key);
  if (auto b = n.as_boolean()) return b->get();
  fail(key, fmt::format("expected true or false, got {}", type_name(n)));
}

std::string TomlReader::get_string(const std::string& key) {
  const toml::node& n = require(key);
  if (auto s = n.as_string()) return s->get();
  fail(key, fmt::format("expected a string, got {}", type_name(n)));
}

std::string TomlReader::get_string(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  return has(key) ? get_string(key) : fallback;
}

std::string TomlReader::get_choice(const std::string& key, const std::vector<std::string>& allowed,
                                   const std::string& fallback) {
  const std::string v = get_string(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("'" + a + "'");
  fail(key, fmt::format("'{}' is not one of {}", v, list));
}

double TomlReader::get_positive(const std::string& key) {
  const double v = get_double(key);
  if (!(v > 0)) fail(key, fmt::format("must be positive (got {})", v));
  return v;
}

double TomlReader::get_positive(const std::string& key, double fallback) {
  used_.insert(key);
  return has(key) ? get_positive(key) : fallback;
}

double TomlReader::get_nonnegative(const std::string& key) {
  const double v = get_double(key);
  if (v < 0) fail(key, fmt::format("must not be negative (got {})", v));
  return v;
}

double TomlReader::get_nonnegative(const std::string& key, double fallback) {
  used_.insert(key);
  return has(key) ? get_nonnegative(key) : fallback;
}

std::vector<std::string> TomlReader::get_string_array(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (a == nullptr) fail(key, fmt::format("expected an array of strings, got {}", type_name(n)));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const auto* sv = e.as_string();
    if (sv == nullptr)
      throw common::InputError(file_, fmt::format("{}[{}]", key_path(key), i), static_cast<int>(e.source().begin.line),
                               fmt::format("expected a string, got {}", type_name(e)));
    out.push_back(sv->get());
  }
  return out;
}

std::vector<double> TomlReader::get_double_array(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (a == nullptr) fail(key, fmt::format("expected an array of numbers, got {}", type_name(n)));
  std::vector<double> out;
  out.reserve(a->size());
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (auto f = e.as_floating_point())
      out.push_back(f->get());
    else if (auto iv = e.as_integer())
      out.push_back(static_cast<double>(iv->get()));
    else
      throw common::InputError(file_, fmt::format("{}[{}]", key_path(key), i),
                       static_cast<int>(e.source().begin.line),
                       fmt::format("expected a number, got {}", type_name(e)));
    if (!std::isfinite(out.back()))
      throw common::InputError(file_, fmt::format("{}[{}]", key_path(key), i),
                       static_cast<int>(e.source().begin.line), "must be a finite number");
  }
  return out;
}

std::vector<std::vector<double>> TomlReader::get_double_matrix(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (a == nullptr) fail(key, fmt::format("expected an array of arrays, got {}", type_name(n)));
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& row = *a->get(i);
    const toml::array* ra = row.as_array();
    const std::string kp = fmt::format("{}[{}]", key_path(key), i);
    const int line = static_cast<int>(row.source().begin.line);
    if (ra == nullptr) throw common::InputError(file_, kp, line, "expected an array of numbers");
    std::vector<double> r;
    for (std::size_t j = 0; j < ra->size(); ++j) {
      const toml::node& e = *ra->get(j);
      if (auto f = e.as_floating_point())
        r.push_back(f->get());
      else if (auto iv = e.as_integer())
        r.push_back(static_cast<double>(iv->get()));
      else
        throw common::InputError(file_, kp, line, fmt::format("expected a number, got {}", type_name(e)));
      if (!std::isfinite(r.back())) throw common::InputError(file_, kp, line, "must be a finite number");
    }
    out.push_back(std::move(r));
  }
  return out;
}

TomlReader TomlReader::sub(const std::string& key) {
  const toml::node& n = require(key);
  const toml::table* t = n.as_table();
  if (t == nullptr) fail(key, fmt::format("expected a table, got {}", type_name(n)));
  return TomlReader(file_, *t, key_path(key));
}

std::optional<TomlReader> TomlReader::sub_opt(const std::string& key) {
  used_.insert(key);
  if (!has(key)) return std::nullopt;
  return sub(key);
}

std::vector<TomlReader> TomlReader::sub_array(const std::string& key) {
  used_.insert(key);
  std::vector<TomlReader> out;
  if (!has(key)) return out;
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (a == nullptr || !a->is_array_of_tables())
    fail(key, fmt::format("expected an array of tables ([[{}]]), got {}", key, type_name(n)));
  for (std::size_t i = 0; i < a->size(); ++i)
    out.emplace_back(file_, *a->get(i)->as_table(), fmt::format("{}[{}]", key_path(key), i));
  return out;
}

void TomlReader::accept(const std::string& key) { used_.insert(key); }

void TomlReader::finish() const {
  for (const auto& [k, v] : table_) {
    const std::string key(k.str());
    if (used_.count(key)) continue;
    const std::string guess = nearest(key, std::vector<std::string>(used_.begin(), used_.end()));
    throw common::InputError(file_, key_path(key), static_cast<int>(v.source().begin.line),
                             guess.empty() ? std::string("unknown key (misspelt, or not valid in this section)")
                                           : fmt::format("unknown key '{}' \u2014 did you mean '{}'?", key, guess));
  }
}

}  // namespace vca::casefile
