#pragma once
// Strict reading of TOML case files: every key that is read is remembered, and finish() reports
// any key that nobody asked for (a misspelt key is an error, not silently ignored). Every error
// names the file, the dotted key path and the source line.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace vca::casefile {

class TomlReader {
 public:
  /// @param file  the file name used in messages
  /// @param table the table to read (must outlive the reader)
  /// @param path  dotted key path of @p table ("" at the top level)
  TomlReader(std::string file, const toml::table& table, std::string path = "");

  /// Parse a whole file; throws InputError (with the parser's line) on a syntax error.
  static toml::table parse_file(const std::filesystem::path& file);

  bool has(const std::string& key) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const toml::table& table() const { return table_; }
  std::string key_path(const std::string& key) const;
  int line_of(const std::string& key) const;  ///< 0 if unknown

  // Scalars. Integers are accepted where a float is expected.
  double get_double(const std::string& key);
  double get_double(const std::string& key, double fallback);
  std::optional<double> get_double_opt(const std::string& key);
  long long get_int(const std::string& key);
  long long get_int(const std::string& key, long long fallback);
  bool get_bool(const std::string& key, bool fallback);
  std::string get_string(const std::string& key);
  std::string get_string(const std::string& key, const std::string& fallback);
  /// A string that must be one of @p allowed.
  std::string get_choice(const std::string& key, const std::vector<std::string>& allowed,
                         const std::string& fallback);

  // Checked numbers.
  double get_positive(const std::string& key);
  double get_positive(const std::string& key, double fallback);
  double get_nonnegative(const std::string& key);
  double get_nonnegative(const std::string& key, double fallback);

  // Arrays.
  std::vector<double> get_double_array(const std::string& key);
  std::vector<std::string> get_string_array(const std::string& key);
  std::vector<std::vector<double>> get_double_matrix(const std::string& key);  ///< [[a,b],...]

  /// A sub-table; it becomes a reader of its own (call its finish()).
  TomlReader sub(const std::string& key);
  std::optional<TomlReader> sub_opt(const std::string& key);
  /// An array of tables ([[name]]); empty if absent.
  std::vector<TomlReader> sub_array(const std::string& key);

  /// Mark a key as known without reading it (e.g. a section handled elsewhere).
  void accept(const std::string& key);

  /// Throws InputError for the first key that was never read or accepted.
  void finish() const;

  /// An error at @p key of this table.
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

 private:
  const toml::node* node(const std::string& key) const;
  const toml::node& require(const std::string& key);

  std::string file_;
  const toml::table& table_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace vca::casefile
